/* phf_verify.c -- certified curvature, speed and turn-rate checks on PH segments. */
#include <stddef.h>
#include "phf/phf_verify.h"
#include "phf_internal_verify.h"

/* Pieces one sign question may examine: bounded work per check. */
#define MAX_PIECES 512
/* A verdict's limit is loosened by this fraction of itself, where it is
 * tested, so that a UAV exactly at its limit passes; the rounding has its
 * own bound on top (enclose). */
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

/* ---- The polynomials, each with an a-priori bound on its rounding --------
 *
 * Every polynomial the questions use is computed from the exact doubles w
 * (u = Re w, v = Im w, degree 2) by phf_bpoly_mul, phf_bpoly_lincomb and
 * phf_bpoly_deriv, with scalars that are exact (+-1, +-2, slot.x, -slot.y,
 * -2 slot.x, 0).  Each builder runs twice: in VALUE mode on w, and in ABS
 * mode with the same operations on |u|, |v|, |scalars| and the derivative
 * n (c[i+1] + c[i]) in place of n (c[i+1] - c[i]) -- the same expression
 * with every sign made positive.
 *
 * Why that bounds the rounding (u_r = PHF_UNIT_ROUNDOFF, gamma_m =
 * m u_r / (1 - m u_r); IEEE round to nearest, no underflow): expand a
 * computed coefficient into terms, each a product of inputs and exact
 * constants (binomials, elevation weights k/(j+1)).  Every rounding on the
 * way multiplies the terms below it by some (1 + d), |d| <= u_r, so each
 * term carries at most m such factors, m the depth that struct built
 * counts, and lies within gamma_m of its exact value.  Hence, coefficient
 * by coefficient, |computed - exact| <= gamma_m A, where A (the exact ABS
 * polynomial) is the sum of the terms' magnitudes; the computed ABS
 * polynomial, a sum of nonnegative terms, is >= (1 - gamma_m) A.  The
 * depths (upper bounds, as the library code computes them):
 *   mul      ma + mb + min(da, db) + 5: a binomial times a, times a
 *            binomial, times b (the binomials are exact integers), at
 *            most min(da, db) + 1 terms summed, one division;
 *   lincomb  max over the operands of m + elevation_depth(d, n), + 2 (a
 *            product, a sum); raising degree j to j + 1 rounds w =
 *            k/(j+1) once, so 1 - w is (1 - k/(j+1))(1 + e) with |e| <=
 *            j u_r (j + 1 factors, as (j + 1)^2 u_r <= 2), rounded once
 *            more, then a product and a sum: j + 4;
 *   deriv    m + 2 (a difference, a product).
 * enclose turns that into coefficientwise bounds for the sign questions. */

enum { VALUE = 0, ABS = 1 };   /* build mode */

typedef struct built {
    phf_bpoly p;
    int m;   /* rounding depth: at most m factors (1 + d) on any term of p's coefficients */
} built;

/* Depth added by raising a degree from `from` to `to` (phf_bpoly_elevate). */
static int elevation_depth(int from, int to)
{
    int j, m = 0;
    for (j = from; j < to; ++j) m += j + 4;
    return m;
}

static int imax(int a, int b) { return a > b ? a : b; }

/* out may be a or b in these three. */
static phf_status b_mul(const built *a, const built *b, built *out)
{
    int m = a->m + b->m + (a->p.degree < b->p.degree ? a->p.degree : b->p.degree) + 5;
    phf_status st = phf_bpoly_mul(&a->p, &b->p, &out->p);
    out->m = m;
    return st;
}

static phf_status b_lincomb(int mode, phf_real sa, const built *a, phf_real sb, const built *b, built *out)
{
    int n = imax(a->p.degree, b->p.degree);
    int m = imax(a->m + elevation_depth(a->p.degree, n), b->m + elevation_depth(b->p.degree, n)) + 2;
    phf_status st;
    if (mode == ABS) { sa = phf_fabs(sa); sb = phf_fabs(sb); }
    st = phf_bpoly_lincomb(sa, &a->p, sb, &b->p, &out->p);
    out->m = m;
    return st;
}

static void b_deriv(int mode, const built *a, built *out)
{
    int n = a->p.degree, i;
    out->m = a->m + 2;
    if (mode == VALUE || n == 0) { phf_bpoly_deriv(&a->p, &out->p); return; }
    for (i = 0; i < n; ++i) out->p.c[i] = (phf_real)n * (a->p.c[i + 1] + a->p.c[i]);
    out->p.degree = n - 1;
}

/* For w = u + i v: sigma = u^2 + v^2, n = 2 (u v' - v u') and, when sigma2
 * is not NULL, sigma2 = sigma^2.  Always the same operations on the same
 * numbers, so every caller that rebuilds them gets the same bits. */
static NOINLINE phf_status build_polys(const phf_vec2 w[3], int mode, built *sigma, built *n, built *sigma2)
{
    built u, v, t;   /* no output aliases an input */
    phf_status st;
    int i;
    u.p.degree = v.p.degree = 2;
    u.m = v.m = 0;   /* the inputs are exact */
    for (i = 0; i < 3; ++i) {
        u.p.c[i] = mode == ABS ? phf_fabs(w[i].x) : w[i].x;
        v.p.c[i] = mode == ABS ? phf_fabs(w[i].y) : w[i].y;
    }
    if ((st = b_mul(&u, &u, &t)) != PHF_OK) return st;
    if ((st = b_mul(&v, &v, n)) != PHF_OK) return st;
    if ((st = b_lincomb(mode, PHF_R(1.0), &t, PHF_R(1.0), n, sigma)) != PHF_OK) return st;
    b_deriv(mode, &v, &t);                                                /* v' */
    if ((st = b_mul(&u, &t, n)) != PHF_OK) return st;                     /* u v' */
    b_deriv(mode, &u, &t);                                                /* u' */
    if ((st = b_mul(&v, &t, &u)) != PHF_OK) return st;                    /* v u' */
    if ((st = b_lincomb(mode, PHF_R(2.0), n, PHF_R(-2.0), &u, n)) != PHF_OK) return st;
    return sigma2 ? b_mul(sigma, sigma, sigma2) : PHF_OK;
}

/* The curvature question's polynomials: N into n, sigma^2 into s2. */
static NOINLINE phf_status curvature_polys(const phf_vec2 w[3], int mode, built *n, built *s2)
{
    built sigma;
    return build_polys(w, mode, &sigma, n, s2);
}

/* d = D = (sigma^2 - N y)^2 + (N x)^2 and s4 = sigma^4. */
static NOINLINE phf_status speed_polys(const phf_vec2 w[3], phf_vec2 slot, int mode, built *d, built *s4)
{
    built n, sigma2, x, y;   /* x holds sigma until it is no longer needed */
    phf_status st;
    if ((st = build_polys(w, mode, &x, &n, &sigma2)) != PHF_OK) return st;
    if ((st = b_lincomb(mode, PHF_R(1.0), &sigma2, -slot.y, &n, &x)) != PHF_OK) return st;
    if ((st = b_mul(&x, &x, &y)) != PHF_OK) return st;                        /* (sigma^2 - N y)^2 */
    if ((st = b_lincomb(mode, slot.x, &n, PHF_R(0.0), &n, &x)) != PHF_OK) return st;   /* N x */
    if ((st = b_mul(&x, &x, s4)) != PHF_OK) return st;                        /* (N x)^2 */
    if ((st = b_lincomb(mode, PHF_R(1.0), &y, PHF_R(1.0), s4, d)) != PHF_OK) return st;
    return b_mul(&sigma2, &sigma2, s4);
}

/* From d = D: lead = N D + x (N' sigma - 2 N sigma') sigma^2 into d, and
 * s2d = sigma^2 D. */
static NOINLINE phf_status turn_polys(const phf_vec2 w[3], phf_vec2 slot, int mode, built *d, built *s2d)
{
    built s, n, x, y;   /* s: sigma, then N D */
    phf_status st;
    if ((st = build_polys(w, mode, &s, &n, NULL)) != PHF_OK) return st;
    b_deriv(mode, &n, &x);                                                    /* N' */
    if ((st = b_mul(&x, &s, &y)) != PHF_OK) return st;                        /* N' sigma */
    b_deriv(mode, &s, &x);                                                    /* sigma' */
    if ((st = b_mul(&n, &x, &x)) != PHF_OK) return st;                        /* N sigma' */
    if ((st = b_lincomb(mode, slot.x, &y, PHF_R(-2.0) * slot.x, &x, &x)) != PHF_OK) return st;
    if ((st = b_mul(&s, &s, &y)) != PHF_OK) return st;                        /* sigma^2 */
    if ((st = b_mul(&x, &y, &x)) != PHF_OK) return st;
    if ((st = b_mul(&y, d, s2d)) != PHF_OK) return st;                        /* sigma^2 D */
    if ((st = b_mul(&n, d, &s)) != PHF_OK) return st;                         /* N D */
    return b_lincomb(mode, PHF_R(1.0), &s, PHF_R(1.0), &x, d);
}

/* The three families of questions, each "sa A + sb B <= 0" for two exact
 * polynomials: N and sigma^2 (curvature), D and sigma^4 (speeds), the
 * turn-rate lead and sigma^2 D (turn rate). */
enum { FAMILY_CURVATURE, FAMILY_SPEED, FAMILY_TURN };

static NOINLINE phf_status family_polys(const phf_vec2 w[3], phf_vec2 slot, int family, int mode, built *a,
                                        built *b)
{
    phf_status st;
    if (family == FAMILY_CURVATURE) return curvature_polys(w, mode, a, b);
    if ((st = speed_polys(w, slot, mode, a, b)) != PHF_OK || family == FAMILY_SPEED) return st;
    return turn_polys(w, slot, mode, a, b);
}

/* A sign question's scalars sa, sb are computed from the caller's doubles
 * (v_f, the limit, the slack) with at most this many roundings each. */
#define SCALAR_ROUNDINGS 4

/* Coefficientwise bounds of a family's exact A and B, wide enough for the
 * sign question's own lincomb too: sign_question combines a_hi or a_lo (as
 * sa > 0 or not) with b_hi or b_lo, and the computed result is >= the
 * exact sa A + sb B, coefficient by coefficient.  The `built` depths are
 * only used while they are made. */
typedef struct enclosure {
    built a_lo, a_hi, b_lo, b_hi;
} enclosure;

/* In place: lo = value - g A~ and hi = value + g A~ (on entry lo holds
 * the VALUE polynomial, hi the ABS one A~), g = (m + L + 8) u_r with L =
 * elevation_depth(d, n) + 2 + SCALAR_ROUNDINGS, the depth the question's
 * lincomb adds on this side (raising to the common degree n, a product, a
 * sum, the scalar's own roundings).  Why g suffices, per coefficient in
 * units of u_r A~ (times |sa|, or |sb| on the b side): the value is within
 * gamma_m / (1 - gamma_m) <= m + 0.01 of the exact coefficient (above);
 * the question's lincomb of the end it picks (|end| <= (1 + 1e-10) A~)
 * rounds by at most gamma_L (1 + 1e-10) <= L + 0.01; computing lo and hi
 * rounds by at most 1.01; in all < m + L + 2 for the depths here (m + L <
 * 2000).  So the computed question polynomial is >= the exact sa A + sb B
 * coefficient by coefficient. */
static void enclose(int n, built *lo, built *hi)
{
    int d = lo->p.degree, i;
    int m = imax(lo->m, hi->m) + elevation_depth(d, n) + 2 + SCALAR_ROUNDINGS + 8;
    phf_real g = (phf_real)m * PHF_UNIT_ROUNDOFF;
    for (i = 0; i <= d; ++i) {
        phf_real v = lo->p.c[i], r = g * hi->p.c[i];
        lo->p.c[i] = v - r;
        hi->p.c[i] = v + r;
    }
    hi->p.degree = d;
}

static NOINLINE phf_status family_enclosure(const phf_vec2 w[3], phf_vec2 slot, int family, enclosure *e)
{
    phf_status st;
    int n;
    if ((st = family_polys(w, slot, family, VALUE, &e->a_lo, &e->b_lo)) != PHF_OK) return st;
    if ((st = family_polys(w, slot, family, ABS, &e->a_hi, &e->b_hi)) != PHF_OK) return st;
    n = imax(e->a_lo.p.degree, e->b_lo.p.degree);
    enclose(n, &e->a_lo, &e->a_hi);
    enclose(n, &e->b_lo, &e->b_hi);
    return PHF_OK;
}

phf_status phf_verify_enclosure(const phf_vec2 w[3], phf_vec2 slot, int family, phf_bpoly out[4])
{
    enclosure e;
    phf_status st;
    if (!w || !out) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_v2_isfinite(slot)) return PHF_E_NONFINITE;
    if (family < FAMILY_CURVATURE || family > FAMILY_TURN) return PHF_E_BAD_ARG;
    if ((st = family_enclosure(w, slot, family, &e)) != PHF_OK) return st;
    out[0] = e.a_lo.p;
    out[1] = e.a_hi.p;
    out[2] = e.b_lo.p;
    out[3] = e.b_hi.p;
    return PHF_OK;
}

/* Is sa A + sb B <= 0 on [0, 1] for the exact A, B that e encloses?  sb B
 * is the limit's side (B >= 0 on [0, 1]: sigma^2, sigma^4 or sigma^2 D),
 * loosened by rel_slack of itself, pointwise: sa A + (sb - rel_slack |sb|) B
 * <= 0.  The polynomial asked is built from the enclosure's ends on the
 * side that makes it largest, so it is >= the exact one coefficient by
 * coefficient (enclose), and phf_bpoly_max bounds it with its own rounding
 * included: a yes is rigorous.  Near an interior slow point of sigma, where
 * the coefficients' rounding exceeds the quantity, the answer is no or
 * undecided, never a wrong yes.  0 = yes, 1 = no (a point where the bound
 * polynomial is > 0; t set), -1 = undecided, <-1 status. */
static int sign_question(phf_real sa, phf_real sb, const enclosure *e, phf_real rel_slack, phf_real *t_bad,
                         phf_status *st)
{
    phf_bpoly f;
    phf_bpoly_max_result r;
    phf_real s = sb - rel_slack * phf_fabs(sb);
    *st = phf_bpoly_lincomb(sa, sa > PHF_R(0.0) ? &e->a_hi.p : &e->a_lo.p, s,
                            s > PHF_R(0.0) ? &e->b_hi.p : &e->b_lo.p, &f);
    if (*st != PHF_OK) return -2;
    *st = phf_bpoly_max(&f, PHF_R(0.0), PHF_R(0.0), MAX_PIECES, &r);
    if (*st != PHF_OK) return -2;
    *t_bad = r.t_attained;
    if (r.upper <= PHF_R(0.0)) return 0;
    if (r.attained > PHF_R(0.0)) return 1;
    return -1;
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

/* Runs one verdict's sign question (REL_SLACK); on a violation fills out
 * and returns 1. */
static int check_one(phf_real sa, phf_real sb, const enclosure *e, phf_constraint which, phf_check *out,
                     phf_status *st)
{
    phf_real t = PHF_R(0.0);
    int r = sign_question(sa, sb, e, REL_SLACK, &t, st);
    if (r == 0 || r == -2) return r == -2;
    set_broken(out, which, t, r == 1);
    return 1;
}

/* kappa, speed and turn rate at t (inputs already checked). */
static NOINLINE phf_status eval_at(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real t,
                                   phf_real *kappa, phf_real *speed, phf_real *turn_rate)
{
    built sigma, np;
    phf_bpoly deriv;
    phf_real s, n, sd, nd, d, a, b;
    phf_status st;
    if ((st = build_polys(w, VALUE, &sigma, &np, NULL)) != PHF_OK) return st;
    s = phf_bpoly_eval(&sigma.p, t);
    n = phf_bpoly_eval(&np.p, t);
    phf_bpoly_deriv(&sigma.p, &deriv);
    sd = phf_bpoly_eval(&deriv, t);
    phf_bpoly_deriv(&np.p, &deriv);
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

/* A broken verdict's value at its t (out->which, out->limit set), and
 * decided kept at 1 only when that value is beyond the limit: a refusal
 * that the rounding bound made, not a value seen, is reported undecided. */
static void report_value(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_check *out)
{
    int curv = out->which == PHF_CONSTRAINT_CURVATURE, turn = out->which == PHF_CONSTRAINT_TURN_RATE;
    phf_real k = PHF_R(0.0), v = PHF_R(0.0), om = PHF_R(0.0), x;
    phf_status st = eval_at(w, slot, v_f, out->t, &k, curv ? NULL : &v, turn ? &om : NULL);
    if (st != PHF_OK) x = curv ? PHF_R(1e300) : PHF_R(0.0);   /* sigma (or D) is 0 at t */
    else x = curv ? k : turn ? om : v;
    out->value = x;
    if (curv || turn ? !(phf_fabs(x) > out->limit)
                     : out->which == PHF_CONSTRAINT_SPEED_MAX ? !(x > out->limit) : !(x < out->limit))
        out->decided = 0;
}

phf_status phf_verify_curvature(const phf_vec2 w[3], phf_real kappa_max, phf_check *out)
{
    enclosure e;   /* N and sigma^2 */
    phf_vec2 centre = { PHF_R(0.0), PHF_R(0.0) };
    phf_status st;
    if (!w || !out) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_isfinite(kappa_max)) return PHF_E_NONFINITE;
    if (!(kappa_max >= PHF_R(0.0))) return PHF_E_BAD_ARG;
    if ((st = family_enclosure(w, centre, FAMILY_CURVATURE, &e)) != PHF_OK) return st;
    set_ok(out);
    /* |N| <= kappa_max sigma^2 */
    if (check_one(PHF_R(1.0), -kappa_max, &e, PHF_CONSTRAINT_CURVATURE, out, &st) ||
        check_one(PHF_R(-1.0), -kappa_max, &e, PHF_CONSTRAINT_CURVATURE, out, &st)) {
        if (st != PHF_OK) return st;
        out->limit = kappa_max;
        report_value(w, centre, PHF_R(1.0), out);
    }
    return PHF_OK;
}

phf_status phf_verify_uav(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real speed_min,
                          phf_real speed_max, phf_real turn_rate_max, phf_check *out)
{
    enclosure e;   /* D and sigma^4, then the turn-rate lead and sigma^2 D */
    phf_real c;
    phf_status st = PHF_OK;
    if (!w || !out) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_v2_isfinite(slot) || !phf_isfinite(v_f) || !phf_isfinite(speed_min) ||
        !phf_isfinite(speed_max) || !phf_isfinite(turn_rate_max))
        return PHF_E_NONFINITE;
    if (!(v_f > PHF_R(0.0)) || !(speed_min >= PHF_R(0.0)) || !(speed_max > speed_min) ||
        !(turn_rate_max > PHF_R(0.0)))
        return PHF_E_BAD_ARG;
    if ((st = family_enclosure(w, slot, FAMILY_SPEED, &e)) != PHF_OK) return st;
    set_ok(out);

    /* Speeds: V_f^2 D <= V_max^2 sigma^4 and V_min^2 sigma^4 <= V_f^2 D. */
    if (check_one(v_f * v_f, -speed_max * speed_max, &e, PHF_CONSTRAINT_SPEED_MAX, out, &st)) {
        if (st != PHF_OK) return st;
        out->limit = speed_max;
    } else if (speed_min > PHF_R(0.0) &&   /* speed >= 0 holds: no question (a computed sigma^4 may dip below 0) */
               check_one(-v_f * v_f, speed_min * speed_min, &e, PHF_CONSTRAINT_SPEED_MIN, out, &st)) {
        if (st != PHF_OK) return st;
        out->limit = speed_min;
    } else {
        /* Turn rate: +-(N D + x (N' sigma - 2 N sigma') sigma^2) <= c sigma^2 D,
         * c = 1000 omega_max / V_f in 1/km. */
        if (st != PHF_OK) return st;
        c = PHF_R(1000.0) * turn_rate_max / v_f;
        if ((st = family_enclosure(w, slot, FAMILY_TURN, &e)) != PHF_OK) return st;
        if (check_one(PHF_R(1.0), -c, &e, PHF_CONSTRAINT_TURN_RATE, out, &st) ||
            check_one(PHF_R(-1.0), -c, &e, PHF_CONSTRAINT_TURN_RATE, out, &st)) {
            if (st != PHF_OK) return st;
            out->limit = turn_rate_max;
        }
    }
    if (!out->ok) report_value(w, slot, v_f, out);
    return PHF_OK;
}

/* ---- Certified extremes ---------------------------------------------------- */

/* Evaluations for the inner ends before the bisections start. */
#define EXT_SAMPLES 32
/* Sign questions one quantity's bisection may ask: bounded work. */
#define EXT_MAX_QUESTIONS 128
/* Absolute part of the tolerance (m/s, rad/s), for quantities that are ~0. */
#define EXT_ABS_TOL PHF_R(1e-12)
/* No slack on these proofs: the bounds are those of the exact questions. */
#define EXT_REL_SLACK PHF_R(0.0)
/* An outer end no proof reached. */
#define EXT_UNBOUNDED PHF_R(1e300)

enum { EXT_SPEED_HI = 0, EXT_SPEED_LO = 1, EXT_TURN = 2 };

/* Is quantity `kind` within the limit lim on the whole segment (speed <= lim,
 * speed >= lim, |turn rate| <= lim)?  The sign questions of phf_verify_uav,
 * on the enclosure of the quantity's family. */
static int ext_question(const enclosure *e, int kind, phf_real v_f, phf_real lim, phf_real *t, phf_status *st)
{
    int r;
    *st = PHF_OK;
    if (kind == EXT_SPEED_HI) return sign_question(v_f * v_f, -lim * lim, e, EXT_REL_SLACK, t, st);
    if (kind == EXT_SPEED_LO)
        return lim <= PHF_R(0.0) ? 0 : sign_question(-v_f * v_f, lim * lim, e, EXT_REL_SLACK, t, st);
    {
        phf_real c = PHF_R(1000.0) * lim / v_f;
        r = sign_question(PHF_R(1.0), -c, e, EXT_REL_SLACK, t, st);
        if (r != 0) return r;
        return sign_question(PHF_R(-1.0), -c, e, EXT_REL_SLACK, t, st);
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
static phf_status ext_bisect(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, const enclosure *e,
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
        r = ext_question(e, kind, v_f, sgn * lim, &t, &st);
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

phf_status phf_verify_uav_extrema(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real rel_tol,
                                  phf_uav_extrema *out)
{
    enclosure e;   /* of the speeds' family, then of the turn rate's */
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
    out->converged = 1;
    out->questions = 0;
    for (kind = 0; kind < 3; ++kind) {
        if ((kind == EXT_SPEED_HI || kind == EXT_TURN) &&
            (st = family_enclosure(w, slot, kind == EXT_TURN ? FAMILY_TURN : FAMILY_SPEED, &e)) != PHF_OK)
            return st;
        if ((st = ext_bisect(w, slot, v_f, &e, kind, rel_tol, &att[kind], &t_att[kind], &cert[kind],
                             &out->converged, &out->questions)) != PHF_OK)
            return st;
    }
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

size_t phf_sizeof_check(void) { return sizeof(phf_check); }
