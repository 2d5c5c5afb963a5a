/* phf_verify.c -- certified curvature, speed and turn-rate checks on PH segments. */
#include <stddef.h>
#include "phf/phf_verify.h"
#include "phf_internal_ph.h"
#include "phf_internal_verify.h"

/* Pieces one sign question may examine: bounded work per check. */
#define MAX_PIECES 512
/* A verdict's limit is loosened by this fraction of itself, where it is
 * tested, so that a UAV exactly at its limit passes; the rounding has its
 * own bound on top (enclose). */
#define REL_SLACK PHF_R(1e-12)
/* w is scaled by a power of two (exact) to a largest component in
 * [1 / UNIT_BIG, UNIT_BIG] (phf_ph_unit_scale): see "Scale" below. */
#define UNIT_BIG PHF_R(0x1p8)
/* A product of nonzero magnitudes at least this (the two smallest nonzero
 * |coefficients| of a product's operands, a scalar times the smallest of
 * its operand's) cannot underflow: see "Underflow" below. */
#define UNDERFLOW_GUARD PHF_R(0x1p-990)
/* v_f and a nonzero speed_min (m/s): their squares stay normal numbers
 * (a square that rounded to 0 would ask a looser question; an upper
 * limit's may, sign_question). */
#define ARG_MIN PHF_R(0x1p-500)
#define ARG_MAX PHF_R(0x1p500)
/* The largest |s| max|B| a question's limit side is asked with (sign_question). */
#define LIMIT_SIDE_MAX PHF_R(0x1p1000)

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

/* The power of two c that scales w to unit size (Scale below). */
static phf_real unit_scale(const phf_vec2 w[3])
{
    return phf_ph_unit_scale(w, UNIT_BIG);
}

/* A speed (m/s) the questions can square. */
static int in_range(phf_real x)
{
    return x >= ARG_MIN && x <= ARG_MAX;
}

/* ---- The polynomials, each with an a-priori bound on its rounding --------
 *
 * Every polynomial the questions use is computed from the exact doubles w
 * (u = Re w, v = Im w, degree 2; below, N is the polynomial the code
 * builds, 2 (u v' - v u'), which is phf_verify.h's 2N) by phf_bpoly_mul, phf_bpoly_lincomb and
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
 * enclose turns that into coefficientwise bounds for the sign questions.
 *
 * Scale: every question is asked of the segment scaled to unit size, w ->
 * c w with c = 2^k (phf_ph_unit_scale: c = 1 for a largest component of w
 * within 2^-8 .. 2^8, nearly always; else c w's is in [1, 2)): the curve
 * scales by L = c^2, so the slot (km) is scaled by L, curvature and turn
 * rate (1/km, rad/s) by 1 / L and their limits with them, speeds not at
 * all (the UAV's speed is V_f times a ratio of lengths).  Every operation
 * below is homogeneous, so a product by a power of two commutes with its
 * rounding: the questions and their answers are those of the unscaled
 * segment bit for bit wherever neither overflows or underflows; unscaled,
 * sigma^2 D ~ |w|^12 leaves the range of doubles for segments below
 * ~1e-50 km or beyond ~1e50 km.  The slot and the limits are multiplied
 * by c (or divided) twice, so that L itself need not be representable.
 *
 * Underflow: the (1 + d) model above fails for a result in the subnormal
 * range, where the error is absolute (<= 2^-1075).  It is covered by the
 * same bound whenever the exact ABS value of that operation is >= 2^-1021
 * (then 2^-1075 <= u_r times it, one factor (1 + d) per term as before).
 * The ABS builders make sure of it (built.tiny): a product whose operands'
 * smallest nonzero |coefficients| multiply to less than UNDERFLOW_GUARD,
 * or a scalar times its operand's, could come within 2^-22 (binomial
 * weights) or 2^-25 (degree elevation) of that range, and marks the
 * polynomial; so does a scaled input (w, slot) that is not exact.  A
 * question on a marked polynomial is answered "undecided", never yes:
 * that takes a part of w ~2^-495 of its largest component, or a slot
 * ~2^-495 of the segment's size (km / km), or a limit whose scaled value
 * is subnormal.  sign_question checks its own lincomb the same way, and
 * asks an upper limit too large for it as a smaller one (stricter).  What
 * the guard does not cover: phf_bpoly_max's subdivision of the question
 * polynomial f, whose coefficients may cancel to any size; there an
 * underflow adds at most ~2^-1069 to a bound, which can only matter for
 * an f whose positive part stays below that (a limit met to ~1e-300 of
 * unit size).  A zero from underflow in a scaled curvature or turn-rate
 * limit asks a stricter question (a yes still holds); speeds are not
 * scaled, and the squares of v_f and speed_min stay normal (ARG_MIN ..
 * ARG_MAX). */

enum { VALUE = 0, ABS = 1 };   /* build mode */

typedef struct built {
    phf_bpoly p;
    int m;      /* rounding depth: at most m factors (1 + d) on any term of p's coefficients */
    int tiny;   /* ABS mode: 1 when a product on the way could have underflowed (no bound) */
} built;

/* The smallest nonzero |coefficient| of p; 1e300 when all are 0. */
static phf_real min_nonzero(const phf_bpoly *p)
{
    phf_real m = PHF_R(1e300);
    int i;
    for (i = 0; i <= p->degree; ++i) {
        phf_real a = phf_fabs(p->c[i]);
        if (a > PHF_R(0.0) && a < m) m = a;
    }
    return m;
}

/* Could s p underflow somewhere (s != 0, Underflow above)? */
static int scaled_tiny(phf_real s, const phf_bpoly *p)
{
    return (s < PHF_R(0.0) || s > PHF_R(0.0)) && phf_fabs(s) * min_nonzero(p) < UNDERFLOW_GUARD;
}

static int differs(phf_real a, phf_real b) { return a < b || a > b; }

/* The largest |coefficient| of p. */
static phf_real max_abs(const phf_bpoly *p)
{
    phf_real m = PHF_R(0.0);
    int i;
    for (i = 0; i <= p->degree; ++i) m = phf_max(m, phf_fabs(p->c[i]));
    return m;
}

/* Depth added by raising a degree from `from` to `to` (phf_bpoly_elevate). */
static int elevation_depth(int from, int to)
{
    int j, m = 0;
    for (j = from; j < to; ++j) m += j + 4;
    return m;
}

static int imax(int a, int b) { return a > b ? a : b; }

/* out may be a or b in these three.  The underflow guard is that of the
 * ABS run (the VALUE run's coefficients may cancel to any size). */
static phf_status b_mul(int mode, const built *a, const built *b, built *out)
{
    int m = a->m + b->m + (a->p.degree < b->p.degree ? a->p.degree : b->p.degree) + 5;
    int tiny = a->tiny || b->tiny ||
               (mode == ABS && min_nonzero(&a->p) * min_nonzero(&b->p) < UNDERFLOW_GUARD);
    phf_status st = phf_bpoly_mul(&a->p, &b->p, &out->p);
    out->m = m;
    out->tiny = tiny;
    return st;
}

static phf_status b_lincomb(int mode, phf_real sa, const built *a, phf_real sb, const built *b, built *out)
{
    int n = imax(a->p.degree, b->p.degree);
    int m = imax(a->m + elevation_depth(a->p.degree, n), b->m + elevation_depth(b->p.degree, n)) + 2;
    int tiny = a->tiny || b->tiny || (mode == ABS && (scaled_tiny(sa, &a->p) || scaled_tiny(sb, &b->p)));
    phf_status st;
    if (mode == ABS) { sa = phf_fabs(sa); sb = phf_fabs(sb); }
    st = phf_bpoly_lincomb(sa, &a->p, sb, &b->p, &out->p);
    out->m = m;
    out->tiny = tiny;
    return st;
}

static void b_deriv(int mode, const built *a, built *out)
{
    int n = a->p.degree, i;
    out->m = a->m + 2;
    out->tiny = a->tiny;   /* n (c[i+1] +- c[i]): exact in the subnormal range, n an integer <= 4 */
    if (mode == VALUE || n == 0) { phf_bpoly_deriv(&a->p, &out->p); return; }
    for (i = 0; i < n; ++i) out->p.c[i] = (phf_real)n * (a->p.c[i + 1] + a->p.c[i]);
    out->p.degree = n - 1;
}

/* For w = u + i v, scaled to unit size (c w, c = unit_scale(w)): sigma =
 * u^2 + v^2, n = 2 (u v' - v u') and, when sigma2 is not NULL, sigma2 =
 * sigma^2.  Always the same operations on the same numbers, so every
 * caller that rebuilds them gets the same bits. */
static NOINLINE phf_status build_polys(const phf_vec2 w[3], int mode, built *sigma, built *n, built *sigma2)
{
    built u, v, t;   /* no output aliases an input */
    phf_real c = unit_scale(w);
    phf_status st;
    int i;
    u.p.degree = v.p.degree = 2;
    u.m = v.m = 0;   /* the inputs are exact ... */
    u.tiny = v.tiny = 0;
    for (i = 0; i < 3; ++i) {
        u.p.c[i] = w[i].x * c;
        v.p.c[i] = w[i].y * c;
        if (mode == ABS) {   /* ... when their scaling is: not in the subnormal range */
            if (differs(u.p.c[i] / c, w[i].x) || differs(v.p.c[i] / c, w[i].y)) u.tiny = 1;
            u.p.c[i] = phf_fabs(u.p.c[i]);
            v.p.c[i] = phf_fabs(v.p.c[i]);
        }
    }
    if ((st = b_mul(mode, &u, &u, &t)) != PHF_OK) return st;
    if ((st = b_mul(mode, &v, &v, n)) != PHF_OK) return st;
    if ((st = b_lincomb(mode, PHF_R(1.0), &t, PHF_R(1.0), n, sigma)) != PHF_OK) return st;
    b_deriv(mode, &v, &t);                                                /* v' */
    if ((st = b_mul(mode, &u, &t, n)) != PHF_OK) return st;               /* u v' */
    b_deriv(mode, &u, &t);                                                /* u' */
    if ((st = b_mul(mode, &v, &t, &u)) != PHF_OK) return st;              /* v u' */
    if ((st = b_lincomb(mode, PHF_R(2.0), n, PHF_R(-2.0), &u, n)) != PHF_OK) return st;
    return sigma2 ? b_mul(mode, sigma, sigma, sigma2) : PHF_OK;
}

/* The slot (km) of the segment scaled to unit size: times c^2, c =
 * unit_scale(w). */
static NOINLINE phf_vec2 scaled_slot(const phf_vec2 w[3], phf_vec2 slot)
{
    phf_real c = unit_scale(w);
    phf_vec2 r;
    r.x = slot.x * c * c;
    r.y = slot.y * c * c;
    return r;
}

/* Is scaled_slot not exact? */
static NOINLINE int slot_rounds(const phf_vec2 w[3], phf_vec2 slot)
{
    phf_real c = unit_scale(w);
    phf_vec2 r = scaled_slot(w, slot);
    return differs(r.x / c / c, slot.x) || differs(r.y / c / c, slot.y);
}

/* The curvature question's polynomials: N into n, sigma^2 into s2. */
static NOINLINE phf_status curvature_polys(const phf_vec2 w[3], int mode, built *n, built *s2)
{
    built sigma;
    return build_polys(w, mode, &sigma, n, s2);
}

/* d = D = (sigma^2 - N y)^2 + (N x)^2 and s4 = sigma^4, the slot scaled
 * with the segment (D marked when that rounds: the turn rate's
 * polynomials, made from D, inherit it). */
static NOINLINE phf_status speed_polys(const phf_vec2 w[3], phf_vec2 slot, int mode, built *d, built *s4)
{
    built n, sigma2, x, y;   /* x holds sigma until it is no longer needed */
    phf_status st;
    int inexact = mode == ABS && slot_rounds(w, slot);
    slot = scaled_slot(w, slot);
    if ((st = build_polys(w, mode, &x, &n, &sigma2)) != PHF_OK) return st;
    if ((st = b_lincomb(mode, PHF_R(1.0), &sigma2, -slot.y, &n, &x)) != PHF_OK) return st;
    if ((st = b_mul(mode, &x, &x, &y)) != PHF_OK) return st;                  /* (sigma^2 - N y)^2 */
    if ((st = b_lincomb(mode, slot.x, &n, PHF_R(0.0), &n, &x)) != PHF_OK) return st;   /* N x */
    if ((st = b_mul(mode, &x, &x, s4)) != PHF_OK) return st;                  /* (N x)^2 */
    if ((st = b_lincomb(mode, PHF_R(1.0), &y, PHF_R(1.0), s4, d)) != PHF_OK) return st;
    if (inexact) d->tiny = 1;
    return b_mul(mode, &sigma2, &sigma2, s4);
}

/* From d = D: lead = N D + x (N' sigma - 2 N sigma') sigma^2 into d, and
 * s2d = sigma^2 D (the slot scaled with the segment). */
static NOINLINE phf_status turn_polys(const phf_vec2 w[3], phf_vec2 slot, int mode, built *d, built *s2d)
{
    built s, n, x, y;   /* s: sigma, then N D */
    phf_status st;
    slot = scaled_slot(w, slot);
    if ((st = build_polys(w, mode, &s, &n, NULL)) != PHF_OK) return st;
    b_deriv(mode, &n, &x);                                                    /* N' */
    if ((st = b_mul(mode, &x, &s, &y)) != PHF_OK) return st;                  /* N' sigma */
    b_deriv(mode, &s, &x);                                                    /* sigma' */
    if ((st = b_mul(mode, &n, &x, &x)) != PHF_OK) return st;                  /* N sigma' */
    if ((st = b_lincomb(mode, slot.x, &y, PHF_R(-2.0) * slot.x, &x, &x)) != PHF_OK) return st;
    if ((st = b_mul(mode, &s, &s, &y)) != PHF_OK) return st;                  /* sigma^2 */
    if ((st = b_mul(mode, &x, &y, &x)) != PHF_OK) return st;
    if ((st = b_mul(mode, &y, d, s2d)) != PHF_OK) return st;                  /* sigma^2 D */
    if ((st = b_mul(mode, &n, d, &s)) != PHF_OK) return st;                   /* N D */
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
    lo->tiny = hi->tiny;   /* (r may be subnormal: off by < 2^-1075, within the 8 spare units of g) */
}

/* A curvature or turn rate limit (1/km) of the segment scaled to unit size. */
static NOINLINE phf_real scaled_limit(const phf_vec2 w[3], phf_real k)
{
    phf_real c = unit_scale(w);
    return k / c / c;
}

/* The enclosure of a family of the segment scaled to unit size. */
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
 * polynomial is > 0; t set), -1 = undecided, <-1 status.  Undecided, t 0,
 * without asking, when a product could have underflowed (Underflow above:
 * the enclosure's, or this lincomb's).  A limit side s B whose scalar s <
 * 0 (an upper limit) is so large, in the scaled segment's units, that s B
 * would come near overflow (a limit that the scaling took beyond the
 * doubles, or kappa_max = 1e300 on a long segment) is asked with the
 * smaller |s| that LIMIT_SIDE_MAX allows: stricter, since B >= 0, so a yes
 * still holds. */
static int sign_question(phf_real sa, phf_real sb, const enclosure *e, phf_real rel_slack, phf_real *t_bad,
                         phf_status *st)
{
    phf_bpoly f;
    phf_bpoly_max_result r;
    phf_real s = sb - rel_slack * phf_fabs(sb);
    const phf_bpoly *pa = sa > PHF_R(0.0) ? &e->a_hi.p : &e->a_lo.p, *pb = s > PHF_R(0.0) ? &e->b_hi.p : &e->b_lo.p;
    if (s < PHF_R(0.0)) {
        /* cap < 0; s < 2 cap keeps the exact scalar, within its roundings of s, below cap */
        phf_real cap = -LIMIT_SIDE_MAX / phf_max(max_abs(pb), PHF_R(1.0));
        if (s < PHF_R(2.0) * cap) s = cap;
    }
    *st = PHF_OK;
    if (e->a_hi.tiny || e->b_hi.tiny || !phf_isfinite(sa) || !phf_isfinite(s) || scaled_tiny(sa, pa) ||
        scaled_tiny(s, pb)) {
        *t_bad = PHF_R(0.0);
        return -1;
    }
    *st = phf_bpoly_lincomb(sa, pa, s, pb, &f);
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

/* Runs one verdict's sign question (REL_SLACK): 0 when it is proven, 1
 * on a violation (out filled), or the status (< 0) the question
 * returned. */
static int check_one(phf_real sa, phf_real sb, const enclosure *e, phf_constraint which, phf_check *out)
{
    phf_real t = PHF_R(0.0);
    phf_status st;
    int r = sign_question(sa, sb, e, REL_SLACK, &t, &st);
    if (r == -2) return (int)st;
    if (r == 0) return 0;
    set_broken(out, which, t, r == 1);
    return 1;
}

/* kappa, speed and turn rate at t (inputs already checked), from the
 * segment scaled to unit size as the questions are (Scale above): kappa
 * and the turn rate scaled back by c^2. */
static NOINLINE phf_status eval_at(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real t,
                                   phf_real *kappa, phf_real *speed, phf_real *turn_rate)
{
    built sigma, np;
    phf_bpoly deriv;
    phf_real s, n, sd, nd, d, a, b, c = unit_scale(w);
    phf_status st;
    slot = scaled_slot(w, slot);   /* not certified here: the nearest scaled slot is as good as any */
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
    if (kappa) *kappa = n / (s * s) * c * c;
    if (speed) *speed = v_f * phf_sqrt(d) / (s * s);
    if (turn_rate) {
        if (!(d > PHF_R(0.0))) return PHF_E_DEGENERATE;
        *turn_rate = v_f / PHF_R(1000.0) * (n / (s * s) + slot.x * (nd * s - PHF_R(2.0) * n * sd) / d) * c * c;
    }
    return PHF_OK;
}

phf_status phf_verify_eval(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real t,
                           phf_real *kappa, phf_real *speed, phf_real *turn_rate)
{
    if (!w) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_v2_isfinite(slot) || !phf_isfinite(v_f) || !phf_isfinite(t))
        return PHF_E_NONFINITE;
    if (!(t >= PHF_R(0.0) && t <= PHF_R(1.0)) || !(v_f > PHF_R(0.0))) return PHF_E_BAD_ARG;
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

/* A status: out (if any) says what could not be proven, the constraint
 * whose question failed, undecided (phf_verify.h). */
static NOINLINE phf_status failed(phf_check *out, phf_status st, phf_constraint which, phf_real limit)
{
    if (out) {
        set_broken(out, which, PHF_R(0.0), 0);
        out->value = PHF_R(0.0);
        out->limit = limit;
    }
    return st;
}

phf_status phf_verify_curvature(const phf_vec2 w[3], phf_real kappa_max, phf_check *out)
{
    enclosure e;   /* N and sigma^2 */
    phf_vec2 centre = { PHF_R(0.0), PHF_R(0.0) };
    phf_real k;
    phf_status st;
    int r;
    if (!w || !out) return failed(out, PHF_E_NULL, PHF_CONSTRAINT_CURVATURE, kappa_max);
    if (!phf_isfinite(kappa_max) || !w_is_valid(w))
        return failed(out, PHF_E_NONFINITE, PHF_CONSTRAINT_CURVATURE, kappa_max);
    if (!(kappa_max >= PHF_R(0.0))) return failed(out, PHF_E_BAD_ARG, PHF_CONSTRAINT_CURVATURE, kappa_max);
    if ((st = family_enclosure(w, centre, FAMILY_CURVATURE, &e)) != PHF_OK)
        return failed(out, st, PHF_CONSTRAINT_CURVATURE, kappa_max);
    set_ok(out);
    /* |N| <= k sigma^2, k = kappa_max of the scaled segment */
    k = scaled_limit(w, kappa_max);
    if ((r = check_one(PHF_R(1.0), -k, &e, PHF_CONSTRAINT_CURVATURE, out)) == 0)
        r = check_one(PHF_R(-1.0), -k, &e, PHF_CONSTRAINT_CURVATURE, out);
    if (r < 0) return failed(out, (phf_status)r, PHF_CONSTRAINT_CURVATURE, kappa_max);
    if (r) {
        out->limit = kappa_max;
        report_value(w, centre, PHF_R(1.0), out);
    }
    return PHF_OK;
}

phf_status phf_verify_uav(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real speed_min,
                          phf_real speed_max, phf_real turn_rate_max, phf_check *out)
{
    enclosure e;   /* D and sigma^4, then the turn-rate lead and sigma^2 D */
    phf_real k;
    phf_status st;
    int r;
    if (!w || !out) return failed(out, PHF_E_NULL, PHF_CONSTRAINT_SPEED_MAX, speed_max);
    if (!phf_v2_isfinite(slot) || !phf_isfinite(v_f) || !phf_isfinite(speed_min) || !phf_isfinite(speed_max) ||
        !phf_isfinite(turn_rate_max) || !w_is_valid(w))
        return failed(out, PHF_E_NONFINITE, PHF_CONSTRAINT_SPEED_MAX, speed_max);
    if (!in_range(v_f) || !(speed_min >= PHF_R(0.0)) || (speed_min > PHF_R(0.0) && !in_range(speed_min)) ||
        !(speed_max > speed_min) || !(turn_rate_max > PHF_R(0.0)))
        return failed(out, PHF_E_BAD_ARG, PHF_CONSTRAINT_SPEED_MAX, speed_max);
    if ((st = family_enclosure(w, slot, FAMILY_SPEED, &e)) != PHF_OK)
        return failed(out, st, PHF_CONSTRAINT_SPEED_MAX, speed_max);
    set_ok(out);

    /* Speeds: V_f^2 D <= V_max^2 sigma^4 and V_min^2 sigma^4 <= V_f^2 D. */
    if ((r = check_one(v_f * v_f, -speed_max * speed_max, &e, PHF_CONSTRAINT_SPEED_MAX, out)) != 0) {
        if (r < 0) return failed(out, (phf_status)r, PHF_CONSTRAINT_SPEED_MAX, speed_max);
        out->limit = speed_max;
    } else if (speed_min > PHF_R(0.0) &&   /* speed >= 0 holds: no question (a computed sigma^4 may dip below 0) */
               (r = check_one(-v_f * v_f, speed_min * speed_min, &e, PHF_CONSTRAINT_SPEED_MIN, out)) != 0) {
        if (r < 0) return failed(out, (phf_status)r, PHF_CONSTRAINT_SPEED_MIN, speed_min);
        out->limit = speed_min;
    } else {
        /* Turn rate: +-(N D + x (N' sigma - 2 N sigma') sigma^2) <= k sigma^2 D,
         * k = 1000 omega_max / V_f in 1/km, of the scaled segment. */
        k = scaled_limit(w, PHF_R(1000.0) * turn_rate_max / v_f);
        if ((r = family_enclosure(w, slot, FAMILY_TURN, &e)) == PHF_OK &&
            (r = check_one(PHF_R(1.0), -k, &e, PHF_CONSTRAINT_TURN_RATE, out)) == 0)
            r = check_one(PHF_R(-1.0), -k, &e, PHF_CONSTRAINT_TURN_RATE, out);
        if (r < 0) return failed(out, (phf_status)r, PHF_CONSTRAINT_TURN_RATE, turn_rate_max);
        if (r) out->limit = turn_rate_max;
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
 * on the enclosure of the quantity's family (of the segment scaled by c). */
static int ext_question(const enclosure *e, int kind, phf_real v_f, phf_real c, phf_real lim, phf_real *t,
                        phf_status *st)
{
    int r;
    *st = PHF_OK;
    if (kind == EXT_SPEED_HI) return sign_question(v_f * v_f, -lim * lim, e, EXT_REL_SLACK, t, st);
    if (kind == EXT_SPEED_LO) {
        if (lim > PHF_R(0.0) && !(lim * lim > PHF_R(0.0))) { *t = PHF_R(0.0); return -1; }   /* lim^2 underflows */
        return lim <= PHF_R(0.0) ? 0 : sign_question(-v_f * v_f, lim * lim, e, EXT_REL_SLACK, t, st);
    }
    {
        phf_real k = PHF_R(1000.0) * lim / v_f / c / c;
        r = sign_question(PHF_R(1.0), -k, e, EXT_REL_SLACK, t, st);
        if (r != 0) return r;
        return sign_question(PHF_R(-1.0), -k, e, EXT_REL_SLACK, t, st);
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
 * (proven q <= *cert) falls with every proof.  The absolute tolerance of
 * the turn rate is EXT_ABS_TOL of the segment scaled by c (times c^2 in
 * rad/s), so that the search is the same at every scale. */
static phf_status ext_bisect(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real c, const enclosure *e,
                             int kind, phf_real rel_tol, phf_real *att, phf_real *t_att, phf_real *cert,
                             int *converged, int *questions)
{
    phf_real sgn = kind == EXT_SPEED_LO ? PHF_R(-1.0) : PHF_R(1.0);
    phf_real abs_tol = kind == EXT_TURN ? EXT_ABS_TOL * c * c : EXT_ABS_TOL;
    phf_real a = *att, b = EXT_UNBOUNDED, gap = PHF_R(0.5) * rel_tol * phf_fabs(*att) + abs_tol;
    int have_b = 0, it;
    phf_status st;
    for (it = 0; it < EXT_MAX_QUESTIONS; ++it) {
        phf_real lim, t = PHF_R(0.0), q;
        int r;
        if (have_b && b - *att <= rel_tol * phf_fabs(*att) + abs_tol) break;
        lim = have_b ? PHF_R(0.5) * (a + b) : a + gap;
        r = ext_question(e, kind, v_f, c, sgn * lim, &t, &st);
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
    if (!(have_b && b - *att <= rel_tol * phf_fabs(*att) + abs_tol)) *converged = 0;
    return PHF_OK;
}

phf_status phf_verify_uav_extrema(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real rel_tol,
                                  phf_uav_extrema *out)
{
    enclosure e;   /* of the speeds' family, then of the turn rate's */
    phf_real att[3], t_att[3], cert[3], c;
    phf_status st;
    int k, kind;
    if (!w || !out) return PHF_E_NULL;
    if (!w_is_valid(w) || !phf_v2_isfinite(slot) || !phf_isfinite(v_f) || !phf_isfinite(rel_tol))
        return PHF_E_NONFINITE;
    if (!in_range(v_f) || !(rel_tol > PHF_R(0.0))) return PHF_E_BAD_ARG;
    c = unit_scale(w);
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
        if ((st = ext_bisect(w, slot, v_f, c, &e, kind, rel_tol, &att[kind], &t_att[kind], &cert[kind],
                             &out->converged, &out->questions)) != PHF_OK)
            return st;
    }
    out->speed_hi = att[EXT_SPEED_HI];
    out->speed_hi_cert = cert[EXT_SPEED_HI];
    out->t_speed_hi = t_att[EXT_SPEED_HI];
    out->speed_lo = -att[EXT_SPEED_LO];
    /* speed >= 0 holds: a proof that reached only a negative bound (the
     * trivial questions at lim <= 0) is no better than 0 */
    out->speed_lo_cert = cert[EXT_SPEED_LO] >= EXT_UNBOUNDED ? PHF_R(0.0) : phf_max(PHF_R(0.0), -cert[EXT_SPEED_LO]);
    out->t_speed_lo = t_att[EXT_SPEED_LO];
    out->turn_rate = att[EXT_TURN];
    out->turn_rate_cert = cert[EXT_TURN];
    out->t_turn_rate = t_att[EXT_TURN];
    return PHF_OK;
}

size_t phf_sizeof_uav_extrema(void) { return sizeof(phf_uav_extrema); }

size_t phf_sizeof_check(void) { return sizeof(phf_check); }
