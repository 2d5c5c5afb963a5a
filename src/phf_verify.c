/* phf_verify.c -- certified curvature, speed and turn-rate checks on PH segments. */
#include <stddef.h>
#include "phf/phf_verify.h"

/* Pieces one sign question may examine: bounded work per check. */
#define MAX_PIECES 512
/* A limit is loosened by this fraction of itself, where it is tested (it
 * holds the rounding of the polynomial coefficients except near an
 * interior slow point: sign_question_slack). */
#define REL_SLACK PHF_R(1e-12)

const char *phf_constraint_str(phf_constraint c)
{
    switch (c) {
    case PHF_CONSTRAINT_NONE: return "none";
    case PHF_CONSTRAINT_CURVATURE: return "curvature";
    case PHF_CONSTRAINT_SPEED_MAX: return "maximum speed";
    case PHF_CONSTRAINT_SPEED_MIN: return "minimum speed";
    case PHF_CONSTRAINT_TURN_RATE: return "turn rate";
    case PHF_CONSTRAINT_CLEARANCE: return "clearance";
    case PHF_CONSTRAINT_AREA: return "area";
    }
    return "unknown constraint";
}

/* Helpers that hold Bernstein temporaries (208 bytes each) are kept out of
 * line, so that their temporaries are on the stack only while they run,
 * not in the frames of the callers that go on into phf_bpoly_max. */
#if defined(__GNUC__) || defined(__clang__)
#define NOINLINE __attribute__((noinline))
#else
#define NOINLINE
#endif

static int w_is_valid(const phf_vec2 w[3])
{
    return phf_v2_isfinite(w[0]) && phf_v2_isfinite(w[1]) && phf_v2_isfinite(w[2]);
}

/* For w = u + i v: sigma = u^2 + v^2, n = 2 (u v' - v u') and, when sigma2
 * is not NULL, sigma2 = sigma^2.  Always the same operations on the same
 * numbers, so every caller that rebuilds them gets the same bits. */
static NOINLINE phf_status build_polys(const phf_vec2 w[3], phf_bpoly *sigma, phf_bpoly *n,
                                       phf_bpoly *sigma2)
{
    phf_bpoly u, v, t;   /* n doubles as a temporary; no output aliases an input */
    phf_status st;
    int i;
    u.degree = v.degree = 2;
    for (i = 0; i < 3; ++i) { u.c[i] = w[i].x; v.c[i] = w[i].y; }
    if ((st = phf_bpoly_mul(&u, &u, &t)) != PHF_OK) return st;
    if ((st = phf_bpoly_mul(&v, &v, n)) != PHF_OK) return st;
    if ((st = phf_bpoly_lincomb(PHF_R(1.0), &t, PHF_R(1.0), n, sigma)) != PHF_OK) return st;
    phf_bpoly_deriv(&v, &t);                                          /* v' */
    if ((st = phf_bpoly_mul(&u, &t, n)) != PHF_OK) return st;         /* u v' */
    phf_bpoly_deriv(&u, &t);                                          /* u' */
    if ((st = phf_bpoly_mul(&v, &t, &u)) != PHF_OK) return st;        /* v u' */
    if ((st = phf_bpoly_lincomb(PHF_R(2.0), n, PHF_R(-2.0), &u, &v)) != PHF_OK) return st;
    *n = v;
    return sigma2 ? phf_bpoly_mul(sigma, sigma, sigma2) : PHF_OK;
}

/* Is sa*a + sb*b <= 0 on [0, 1]?  sb*b is the limit's side (b >= 0 on
 * [0, 1] as an exact polynomial: sigma^2, sigma^4 or sigma^2 D; computed,
 * it may dip below 0 by rounding near a zero), loosened by rel_slack of
 * itself, pointwise: sa*a + (sb - rel_slack |sb|) b <= 0.  The slack so
 * scales with the limit where it is tested, also where sigma is small (a
 * slow end), where a slack relative to the largest coefficient (the
 * earlier rule) exceeded the quantity itself and passed turn rates 0.3 %
 * over their limit.  Not covered: near an interior slow point (sigma's
 * coefficients of mixed signs, max/min sigma over ~40 inside the segment)
 * the coefficients' rounding, ~1e-16 of the largest, can exceed 1e-12 of
 * the limit there (phf_verify.h).  0 = yes, 1 = no (t set), -1 =
 * undecided, <-1 status. */
static int sign_question_slack(phf_real sa, const phf_bpoly *a, phf_real sb, const phf_bpoly *b,
                               phf_real rel_slack, phf_real *t_bad, phf_status *st)
{
    phf_bpoly f;
    phf_bpoly_max_result r;
    *st = phf_bpoly_lincomb(sa, a, sb - rel_slack * phf_fabs(sb), b, &f);
    if (*st != PHF_OK) return -2;
    *st = phf_bpoly_max(&f, PHF_R(0.0), PHF_R(0.0), MAX_PIECES, &r);
    if (*st != PHF_OK) return -2;
    *t_bad = r.t_attained;
    if (r.upper <= PHF_R(0.0)) return 0;
    if (r.attained > PHF_R(0.0)) return 1;
    return -1;
}

/* The verdicts' question: REL_SLACK. */
static int sign_question(phf_real sa, const phf_bpoly *a, phf_real sb, const phf_bpoly *b,
                         phf_real *t_bad, phf_status *st)
{
    return sign_question_slack(sa, a, sb, b, REL_SLACK, t_bad, st);
}

static void set_broken(phf_check *out, phf_constraint which, phf_real t, int decided)
{
    out->ok = 0;
    out->which = which;
    out->t = t;
    out->decided = decided;
}

static void set_ok(phf_check *out)
{
    out->ok = 1;
    out->which = PHF_CONSTRAINT_NONE;
    out->t = PHF_R(0.0);
    out->value = PHF_R(0.0);
    out->limit = PHF_R(0.0);
    out->decided = 1;
}

/* Runs one sign question; on a violation fills out and returns 1. */
static int check_one(phf_real sa, const phf_bpoly *a, phf_real sb, const phf_bpoly *b,
                     phf_constraint which, phf_check *out, phf_status *st)
{
    phf_real t = PHF_R(0.0);
    int r = sign_question(sa, a, sb, b, &t, st);
    if (r == 0 || r == -2) return r == -2;
    set_broken(out, which, t, r == 1);
    return 1;
}

/* kappa, speed and turn rate at t (inputs already checked). */
static NOINLINE phf_status eval_at(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real t,
                                   phf_real *kappa, phf_real *speed, phf_real *turn_rate)
{
    phf_bpoly sigma, np, deriv;
    phf_real s, n, sd, nd, d, a, b;
    phf_status st;
    if ((st = build_polys(w, &sigma, &np, NULL)) != PHF_OK) return st;
    s = phf_bpoly_eval(&sigma, t);
    n = phf_bpoly_eval(&np, t);
    phf_bpoly_deriv(&sigma, &deriv);
    sd = phf_bpoly_eval(&deriv, t);
    phf_bpoly_deriv(&np, &deriv);
    nd = phf_bpoly_eval(&deriv, t);
    if (!(s > PHF_R(0.0))) return PHF_E_DEGENERATE;
    a = s * s - n * slot.y;
    b = n * slot.x;
    d = a * a + b * b;
    if (kappa) *kappa = n / (s * s);
    if (speed) *speed = v_f * phf_sqrt(d) / (s * s);
    if (turn_rate) {
        if (!(d > PHF_R(0.0))) return PHF_E_DEGENERATE;
        *turn_rate = v_f / PHF_R(1000.0) * (n / (s * s) + slot.x * (nd * s - PHF_R(2.0) * n * sd) / d);
    }
    return PHF_OK;
}

phf_status phf_verify_eval(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real t,
                           phf_real *kappa, phf_real *speed, phf_real *turn_rate)
{
    if (!w) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_v2_isfinite(slot) || !phf_isfinite(v_f) || !phf_isfinite(t))
        return PHF_E_NONFINITE;
    return eval_at(w, slot, v_f, t, kappa, speed, turn_rate);
}

phf_status phf_verify_curvature(const phf_vec2 w[3], phf_real kappa_max, phf_check *out)
{
    phf_bpoly sigma, n, sigma2;
    phf_status st;
    if (!w || !out) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_isfinite(kappa_max)) return PHF_E_NONFINITE;
    if (!(kappa_max >= PHF_R(0.0))) return PHF_E_BAD_ARG;
    if ((st = build_polys(w, &sigma, &n, &sigma2)) != PHF_OK) return st;
    set_ok(out);
    /* |N| <= kappa_max sigma^2 */
    if (check_one(PHF_R(1.0), &n, -kappa_max, &sigma2, PHF_CONSTRAINT_CURVATURE, out, &st) ||
        check_one(PHF_R(-1.0), &n, -kappa_max, &sigma2, PHF_CONSTRAINT_CURVATURE, out, &st)) {
        if (st != PHF_OK) return st;
        out->limit = kappa_max;
        {
            phf_real s = phf_bpoly_eval(&sigma, out->t);
            out->value = (s > PHF_R(0.0)) ? phf_bpoly_eval(&n, out->t) / (s * s) : PHF_R(1e300);
        }
    }
    return PHF_OK;
}

/* d = D = (sigma^2 - N y)^2 + (N x)^2 and s4 = sigma^4; out set ok once the
 * polynomials of w are built. */
static NOINLINE phf_status speed_polys(const phf_vec2 w[3], phf_vec2 slot, phf_check *out,
                                       phf_bpoly *d, phf_bpoly *s4)
{
    phf_bpoly sigma, n, sigma2, x, y;
    phf_status st;
    int i;
    if ((st = build_polys(w, &sigma, &n, &sigma2)) != PHF_OK) return st;
    set_ok(out);
    if ((st = phf_bpoly_lincomb(PHF_R(1.0), &sigma2, -slot.y, &n, &x)) != PHF_OK) return st;
    if ((st = phf_bpoly_mul(&x, &x, &y)) != PHF_OK) return st;          /* (sigma^2 - N y)^2 */
    x = n;
    for (i = 0; i <= x.degree; ++i) x.c[i] *= slot.x;
    if ((st = phf_bpoly_mul(&x, &x, s4)) != PHF_OK) return st;          /* (N x)^2 */
    if ((st = phf_bpoly_lincomb(PHF_R(1.0), &y, PHF_R(1.0), s4, d)) != PHF_OK) return st;
    return phf_bpoly_mul(&sigma2, &sigma2, s4);
}

/* From d = D: lead = N D + x (N' sigma - 2 N sigma') sigma^2 into d, and
 * s2d = sigma^2 D. */
static NOINLINE phf_status turn_polys(const phf_vec2 w[3], phf_vec2 slot, phf_bpoly *d, phf_bpoly *s2d)
{
    phf_bpoly sigma, n, sigma2, x, y;   /* sigma is reused once it is no longer needed */
    phf_status st;
    if ((st = build_polys(w, &sigma, &n, &sigma2)) != PHF_OK) return st;
    phf_bpoly_deriv(&n, &x);                                              /* N' */
    if ((st = phf_bpoly_mul(&x, &sigma, &y)) != PHF_OK) return st;        /* N' sigma */
    phf_bpoly_deriv(&sigma, &x);                                          /* sigma' */
    if ((st = phf_bpoly_mul(&n, &x, &sigma)) != PHF_OK) return st;        /* N sigma' */
    if ((st = phf_bpoly_lincomb(slot.x, &y, PHF_R(-2.0) * slot.x, &sigma, &x)) != PHF_OK) return st;
    if ((st = phf_bpoly_mul(&x, &sigma2, &y)) != PHF_OK) return st;
    if ((st = phf_bpoly_mul(&n, d, &x)) != PHF_OK) return st;            /* N D */
    if ((st = phf_bpoly_lincomb(PHF_R(1.0), &x, PHF_R(1.0), &y, &sigma)) != PHF_OK) return st;
    if ((st = phf_bpoly_mul(&sigma2, d, s2d)) != PHF_OK) return st;
    *d = sigma;
    return PHF_OK;
}

phf_status phf_verify_uav(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real speed_min,
                          phf_real speed_max, phf_real turn_rate_max, phf_check *out)
{
    phf_bpoly d, q;   /* D and sigma^4, then the turn-rate lead and sigma^2 D */
    phf_real c;
    phf_status st = PHF_OK;
    if (!w || !out) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_v2_isfinite(slot) || !phf_isfinite(v_f) || !phf_isfinite(speed_min) ||
        !phf_isfinite(speed_max) || !phf_isfinite(turn_rate_max))
        return PHF_E_NONFINITE;
    if (!(v_f > PHF_R(0.0)) || !(speed_min >= PHF_R(0.0)) || !(speed_max > speed_min) ||
        !(turn_rate_max > PHF_R(0.0)))
        return PHF_E_BAD_ARG;
    if ((st = speed_polys(w, slot, out, &d, &q)) != PHF_OK) return st;

    /* Speeds: V_f^2 D <= V_max^2 sigma^4 and V_min^2 sigma^4 <= V_f^2 D. */
    if (check_one(v_f * v_f, &d, -speed_max * speed_max, &q, PHF_CONSTRAINT_SPEED_MAX, out, &st)) {
        if (st != PHF_OK) return st;
        out->limit = speed_max;
    } else if (speed_min > PHF_R(0.0) &&   /* speed >= 0 holds: no question (a computed sigma^4 may dip below 0) */
               check_one(-v_f * v_f, &d, speed_min * speed_min, &q, PHF_CONSTRAINT_SPEED_MIN, out, &st)) {
        if (st != PHF_OK) return st;
        out->limit = speed_min;
    } else {
        /* Turn rate: +-(N D + x (N' sigma - 2 N sigma') sigma^2) <= c sigma^2 D,
         * c = 1000 omega_max / V_f in 1/km. */
        if (st != PHF_OK) return st;
        c = PHF_R(1000.0) * turn_rate_max / v_f;
        if ((st = turn_polys(w, slot, &d, &q)) != PHF_OK) return st;
        if (check_one(PHF_R(1.0), &d, -c, &q, PHF_CONSTRAINT_TURN_RATE, out, &st) ||
            check_one(PHF_R(-1.0), &d, -c, &q, PHF_CONSTRAINT_TURN_RATE, out, &st)) {
            if (st != PHF_OK) return st;
            out->limit = turn_rate_max;
        }
    }
    if (!out->ok) {
        phf_real k, v, om;
        phf_status est = eval_at(w, slot, v_f, out->t, &k, &v, &om);
        if (est != PHF_OK) { out->value = PHF_R(0.0); return PHF_OK; }
        out->value = (out->which == PHF_CONSTRAINT_TURN_RATE) ? om : v;
    }
    return PHF_OK;
}

/* ---- Certified extremes ---------------------------------------------------- */

/* Evaluations for the inner ends before the bisections start. */
#define EXT_SAMPLES 32
/* Sign questions one quantity's bisection may ask: bounded work. */
#define EXT_MAX_QUESTIONS 128
/* Absolute part of the tolerance (m/s, rad/s), for quantities that are ~0. */
#define EXT_ABS_TOL PHF_R(1e-12)
/* No slack on these proofs: the bounds are those of the exact questions
 * (up to the coefficients' rounding). */
#define EXT_REL_SLACK PHF_R(0.0)
/* An outer end no proof reached. */
#define EXT_UNBOUNDED PHF_R(1e300)

enum { EXT_SPEED_HI = 0, EXT_SPEED_LO = 1, EXT_TURN = 2 };

/* The polynomials of the three questions: D and sigma^4 (speeds), the
 * turn-rate lead and sigma^2 D (turn rate). */
typedef struct ext_polys {
    phf_bpoly d, s4, lead, s2d;
} ext_polys;

/* Is quantity `kind` within the limit lim on the whole segment (speed <= lim,
 * speed >= lim, |turn rate| <= lim)?  The sign questions of phf_verify_uav. */
static int ext_question(const ext_polys *p, int kind, phf_real v_f, phf_real lim, phf_real *t,
                        phf_status *st)
{
    int r;
    *st = PHF_OK;
    if (kind == EXT_SPEED_HI)
        return sign_question_slack(v_f * v_f, &p->d, -lim * lim, &p->s4, EXT_REL_SLACK, t, st);
    if (kind == EXT_SPEED_LO)
        return lim <= PHF_R(0.0) ? 0 : sign_question_slack(-v_f * v_f, &p->d, lim * lim, &p->s4, EXT_REL_SLACK, t, st);
    {
        phf_real c = PHF_R(1000.0) * lim / v_f;
        r = sign_question_slack(PHF_R(1.0), &p->lead, -c, &p->s2d, EXT_REL_SLACK, t, st);
        if (r != 0) return r;
        return sign_question_slack(PHF_R(-1.0), &p->lead, -c, &p->s2d, EXT_REL_SLACK, t, st);
    }
}

/* The quantity, signed so that its upper bound is sought: speed, -speed,
 * |turn rate|. */
static phf_status ext_value(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, int kind, phf_real t,
                            phf_real *q)
{
    phf_real v, om;
    phf_status st = eval_at(w, slot, v_f, t, NULL, &v, &om);
    if (st != PHF_OK) return st;
    *q = kind == EXT_SPEED_HI ? v : kind == EXT_SPEED_LO ? -v : phf_fabs(om);
    return PHF_OK;
}

/* Bisection on the limit for one quantity q (signed as in ext_value):
 * *att (attained, at *t_att) rises with every refutation's witness, *cert
 * (proven q <= *cert) falls with every proof. */
static phf_status ext_bisect(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, const ext_polys *p,
                             int kind, phf_real rel_tol, phf_real *att, phf_real *t_att, phf_real *cert,
                             int *converged, int *questions)
{
    phf_real sgn = kind == EXT_SPEED_LO ? PHF_R(-1.0) : PHF_R(1.0);
    phf_real a = *att, b = EXT_UNBOUNDED, gap = PHF_R(0.5) * rel_tol * phf_fabs(*att) + EXT_ABS_TOL;
    int have_b = 0, it;
    phf_status st;
    for (it = 0; it < EXT_MAX_QUESTIONS; ++it) {
        phf_real lim, t = PHF_R(0.0), q;
        int r;
        if (have_b && b - *att <= rel_tol * phf_fabs(*att) + EXT_ABS_TOL) break;
        lim = have_b ? PHF_R(0.5) * (a + b) : a + gap;
        r = ext_question(p, kind, v_f, sgn * lim, &t, &st);
        ++*questions;
        if (r == -2) return st;
        if (r == 0) {
            b = lim;
            have_b = 1;
            continue;
        }
        /* Refuted (r = 1) or undecided (r = -1): no proof at lim, and the
         * search's worst point is a value the UAV reaches. */
        if ((st = ext_value(w, slot, v_f, kind, t, &q)) != PHF_OK) return st;
        if (q > *att) { *att = q; *t_att = t; }
        a = phf_max(lim, *att);
        if (!have_b) gap *= PHF_R(2.0);
    }
    *cert = b;
    if (!(have_b && b - *att <= rel_tol * phf_fabs(*att) + EXT_ABS_TOL)) *converged = 0;
    return PHF_OK;
}

static NOINLINE phf_status ext_build(const phf_vec2 w[3], phf_vec2 slot, ext_polys *p)
{
    phf_check scratch;
    phf_status st = speed_polys(w, slot, &scratch, &p->d, &p->s4);
    if (st != PHF_OK) return st;
    p->lead = p->d;
    return turn_polys(w, slot, &p->lead, &p->s2d);
}

phf_status phf_verify_uav_extrema(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real rel_tol,
                                  phf_uav_extrema *out)
{
    ext_polys p;
    phf_real att[3], t_att[3], cert[3];
    phf_status st;
    int k, kind;
    if (!w || !out) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_v2_isfinite(slot) || !phf_isfinite(v_f) || !phf_isfinite(rel_tol))
        return PHF_E_NONFINITE;
    if (!(v_f > PHF_R(0.0)) || !(rel_tol > PHF_R(0.0))) return PHF_E_BAD_ARG;
    for (kind = 0; kind < 3; ++kind) { att[kind] = -EXT_UNBOUNDED; t_att[kind] = PHF_R(0.0); }
    for (k = 0; k <= EXT_SAMPLES; ++k) {
        phf_real t = (phf_real)k / EXT_SAMPLES;
        for (kind = 0; kind < 3; ++kind) {
            phf_real q;
            if ((st = ext_value(w, slot, v_f, kind, t, &q)) != PHF_OK) return st;
            if (q > att[kind]) { att[kind] = q; t_att[kind] = t; }
        }
    }
    if ((st = ext_build(w, slot, &p)) != PHF_OK) return st;
    out->converged = 1;
    out->questions = 0;
    for (kind = 0; kind < 3; ++kind)
        if ((st = ext_bisect(w, slot, v_f, &p, kind, rel_tol, &att[kind], &t_att[kind], &cert[kind],
                             &out->converged, &out->questions)) != PHF_OK)
            return st;
    out->speed_hi = att[EXT_SPEED_HI];
    out->speed_hi_cert = cert[EXT_SPEED_HI];
    out->t_speed_hi = t_att[EXT_SPEED_HI];
    out->speed_lo = -att[EXT_SPEED_LO];
    out->speed_lo_cert = cert[EXT_SPEED_LO] >= EXT_UNBOUNDED ? PHF_R(0.0) : -cert[EXT_SPEED_LO];
    out->t_speed_lo = t_att[EXT_SPEED_LO];
    out->turn_rate = att[EXT_TURN];
    out->turn_rate_cert = cert[EXT_TURN];
    out->t_turn_rate = t_att[EXT_TURN];
    return PHF_OK;
}

size_t phf_sizeof_uav_extrema(void) { return sizeof(phf_uav_extrema); }
