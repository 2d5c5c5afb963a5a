/* phf_bernstein.c -- Bernstein-form polynomials and their certified maximum. */
#include <string.h>
#include "phf/phf_bernstein.h"
#include "phf_internal_bernstein.h"

/* ---- De Casteljau on curves (phf_internal_bernstein.h) --------------------- */

phf_vec2 phf_bezier_eval(const phf_vec2 *p, int n, phf_real t, phf_vec2 *deriv)
{
    phf_vec2 w[PHF_GEOM_MAX_BEZIER_POINTS];
    memcpy(w, p, (size_t)n * sizeof *w);
    return phf_bezier_casteljau(w, n, t, NULL, deriv);
}

void phf_bezier_restrict(const phf_vec2 *p, int n, phf_real t0, phf_real t1, phf_vec2 *out)
{
    phf_vec2 w[PHF_GEOM_MAX_BEZIER_POINTS];
    memcpy(out, p, (size_t)n * sizeof *out);
    if (t1 < PHF_R(1.0)) {            /* out = the part over [0, t1] */
        memcpy(w, p, (size_t)n * sizeof *w);
        (void)phf_bezier_casteljau(w, n, t1, out, NULL);
    }
    (void)phf_bezier_casteljau(out, n, t0 / t1, NULL, NULL);   /* its part over [t0 / t1, 1] */
}

/* ---- Polynomials ------------------------------------------------------------ */

/* Depth at which an interval is no longer split (width 2^-40). */
#define MAX_DEPTH 40

/* A polynomial the void helpers may read: not NULL, degree in range. */
static int readable(const phf_bpoly *p)
{
    return p && p->degree >= 0 && p->degree <= PHF_BPOLY_MAX_DEGREE;
}

void phf_bpoly_const(phf_bpoly *p, phf_real v)
{
    if (!p) return;
    p->degree = 0;
    p->c[0] = v;
}

phf_real phf_bpoly_eval(const phf_bpoly *p, phf_real t)
{
    phf_real b[PHF_BPOLY_MAX_DEGREE + 1];
    if (!readable(p)) return (phf_real)NAN;
    memcpy(b, p->c, (size_t)(p->degree + 1) * sizeof b[0]);
    return phf_bern_casteljau(b, p->degree, t, 0, NULL);
}

/* Binomial coefficient as a real; exact for n <= 2 * PHF_BPOLY_MAX_DEGREE. */
static phf_real binomial(int n, int k)
{
    phf_real r = PHF_R(1.0);
    int i;
    if (k < 0 || k > n) return PHF_R(0.0);
    if (k > n - k) k = n - k;
    for (i = 1; i <= k; ++i) r = r * (phf_real)(n - k + i) / (phf_real)i;
    return r;
}

phf_status phf_bpoly_mul(const phf_bpoly *a, const phf_bpoly *b, phf_bpoly *out)
{
    phf_bpoly r;
    int m, n, i, j;
    if (!a || !b || !out) return PHF_E_NULL;
    m = a->degree; n = b->degree;
    if (m < 0 || n < 0 || m > PHF_BPOLY_MAX_DEGREE || n > PHF_BPOLY_MAX_DEGREE) return PHF_E_BAD_ARG;
    if (m + n > PHF_BPOLY_MAX_DEGREE) return PHF_E_CAPACITY;
    r.degree = m + n;
    for (i = 0; i <= m + n; ++i) r.c[i] = PHF_R(0.0);
    for (i = 0; i <= m; ++i) {
        phf_real bi = binomial(m, i) * a->c[i];
        for (j = 0; j <= n; ++j) r.c[i + j] += bi * binomial(n, j) * b->c[j];
    }
    for (i = 0; i <= m + n; ++i) r.c[i] /= binomial(m + n, i);
    *out = r;
    return PHF_OK;
}

phf_status phf_bpoly_elevate(const phf_bpoly *a, int degree, phf_bpoly *out)
{
    phf_bpoly r;
    int n, k;
    if (!a || !out) return PHF_E_NULL;
    if (a->degree < 0 || a->degree > PHF_BPOLY_MAX_DEGREE || degree < a->degree) return PHF_E_BAD_ARG;
    if (degree > PHF_BPOLY_MAX_DEGREE) return PHF_E_CAPACITY;
    r = *a;
    for (n = a->degree; n < degree; ++n) {   /* one degree at a time, in place from the top down */
        r.c[n + 1] = r.c[n];
        for (k = n; k >= 1; --k) {
            phf_real w = (phf_real)k / (phf_real)(n + 1);
            r.c[k] = w * r.c[k - 1] + (PHF_R(1.0) - w) * r.c[k];
        }
        r.degree = n + 1;
    }
    *out = r;
    return PHF_OK;
}

phf_status phf_bpoly_lincomb(phf_real sa, const phf_bpoly *a, phf_real sb, const phf_bpoly *b,
                             phf_bpoly *out)
{
    phf_bpoly low;   /* the operand of lower degree, raised (one temporary: a small frame) */
    const phf_bpoly *ea = a, *eb = b;
    phf_status st = PHF_OK;
    int n, i;
    if (!a || !b || !out) return PHF_E_NULL;
    if (a->degree < 0 || b->degree < 0 || a->degree > PHF_BPOLY_MAX_DEGREE || b->degree > PHF_BPOLY_MAX_DEGREE)
        return PHF_E_BAD_ARG;
    n = a->degree > b->degree ? a->degree : b->degree;
    if (a->degree < n) { st = phf_bpoly_elevate(a, n, &low); ea = &low; }
    else if (b->degree < n) { st = phf_bpoly_elevate(b, n, &low); eb = &low; }
    if (st != PHF_OK) return st;
    /* Element by element: out may be a or b. */
    out->degree = n;
    for (i = 0; i <= n; ++i) out->c[i] = sa * ea->c[i] + sb * eb->c[i];
    return PHF_OK;
}

void phf_bpoly_deriv(const phf_bpoly *p, phf_bpoly *out)
{
    int n, i;
    phf_bpoly r;
    if (!out) return;
    if (!readable(p)) { out->degree = -1; return; }
    n = p->degree;
    if (n == 0) { phf_bpoly_const(out, PHF_R(0.0)); return; }
    r.degree = n - 1;
    for (i = 0; i < n; ++i) r.c[i] = (phf_real)n * (p->c[i + 1] - p->c[i]);
    *out = r;
}

void phf_bpoly_restrict(const phf_bpoly *p, phf_real t0, phf_real t1, phf_bpoly *out)
{
    phf_bpoly r;
    if (!out) return;
    /* NaN fails every comparison, so it is refused with the rest. */
    if (!readable(p) || !(t0 >= PHF_R(0.0) && t0 <= t1 && t1 <= PHF_R(1.0))) { out->degree = -1; return; }
    r = *p;
    /* the part over [0, t1], then that part's over [t0 / t1, 1] */
    if (t1 < PHF_R(1.0)) (void)phf_bern_casteljau(r.c, r.degree, t1, 1, NULL);
    if (t0 > PHF_R(0.0) && t1 > PHF_R(0.0)) (void)phf_bern_casteljau(r.c, r.degree, t0 / t1, 0, NULL);
    *out = r;
}

static phf_real max_coeff(const phf_bpoly *p)
{
    phf_real m = p->c[0];
    int i;
    for (i = 1; i <= p->degree; ++i) m = phf_max(m, p->c[i]);
    return m;
}

/* Coefficients of an upper bound of p on an interval that contains
 * [t0, t1] (0 <= t0 < t1 <= 1, both multiples of 2^-40 as phf_bpoly_max
 * makes them), rounding included: for every j, out.c[j] >= the exact
 * Bernstein coefficient j of p on that interval, so max_j out.c[j] >= p(t)
 * for every t in [t0, t1].  Why it holds (u = PHF_UNIT_ROUNDOFF, n the
 * degree, R the exact restriction, |q| the polynomial of the |c_k|):
 *  - the two de Casteljau passes run on h_k = c_k + K'|c_k| (K' =
 *    (7n + 4) u; computed, h_k >= c_k + K|c_k| with K = (7n + 2) u, since
 *    the two roundings of the raise lose at most 2u |c_k|);
 *  - t1 is dyadic, so 1 - t1 is exact and the first pass's levels round
 *    3 times each (two products, a sum); the second pass runs at tau =
 *    fl(t0 / t1) lowered by 2 ulp, so tau t1 <= t0 exactly (the interval
 *    [tau t1, t1] contains [t0, t1]: no gap between neighbouring pieces),
 *    and 1 - tau rounds by at most u relative, one more per level;
 *  - a restricted coefficient is a sum over de Casteljau paths of c_k
 *    times weights >= 0, each path through at most n levels per pass, so
 *    it carries at most 7n factors (1 + d), |d| <= u, and the computed
 *    coefficient is within gamma_7n R(|h|)_j of R(h)_j (gamma_m =
 *    m u / (1 - m u));
 *  - R(h)_j >= R(p)_j + K R(|p|)_j and R(|h|)_j <= (1 + 2K) R(|p|)_j, so
 *    out.c[j] >= R(p)_j + (K - gamma_7n (1 + 2K)) R(|p|)_j >= R(p)_j.
 * Assumes no underflow (a subnormal intermediate breaks the (1 + d)
 * model). */
static void restrict_upper(const phf_bpoly *p, phf_real t0, phf_real t1, phf_bpoly *out)
{
    int n = p->degree, i;
    phf_real raise = (phf_real)(7 * n + 4) * PHF_UNIT_ROUNDOFF;
    out->degree = n;
    for (i = 0; i <= n; ++i) out->c[i] = p->c[i] + raise * phf_fabs(p->c[i]);
    if (t1 < PHF_R(1.0)) (void)phf_bern_casteljau(out->c, n, t1, 1, NULL);
    if (t0 > PHF_R(0.0))
        (void)phf_bern_casteljau(out->c, n, t0 / t1 * (PHF_R(1.0) - PHF_R(2.0) * PHF_UNIT_ROUNDOFF), 0, NULL);
}

typedef struct piece {
    phf_real t0, t1, upper;
    int depth;
} piece;

phf_status phf_bpoly_max(const phf_bpoly *p, phf_real tol, phf_real threshold, int max_pieces,
                         phf_bpoly_max_result *out)
{
    piece stack[MAX_DEPTH + 2];
    int top = 0, i, pieces = 1;
    int use_threshold;
    phf_real attained, t_att, set_aside;   /* set_aside: bound of pieces not split further */
    if (!p || !out) return PHF_E_NULL;
    if (p->degree < 0 || p->degree > PHF_BPOLY_MAX_DEGREE || max_pieces < 1) return PHF_E_BAD_ARG;
    if (!phf_isfinite(tol)) return PHF_E_NONFINITE;
    for (i = 0; i <= p->degree; ++i)
        if (!phf_isfinite(p->c[i])) return PHF_E_NONFINITE;
    if (!(tol >= PHF_R(0.0))) return PHF_E_BAD_ARG;
    use_threshold = phf_isfinite(threshold);

    /* The end coefficients are the values at t = 0 and t = 1. */
    attained = p->c[0]; t_att = PHF_R(0.0);
    if (p->c[p->degree] > attained) { attained = p->c[p->degree]; t_att = PHF_R(1.0); }
    set_aside = attained;
    stack[top].t0 = PHF_R(0.0); stack[top].t1 = PHF_R(1.0);
    stack[top].upper = max_coeff(p); stack[top].depth = 0; ++top;

    while (top > 0) {
        piece pc = stack[--top];
        phf_real mid, prune_at;
        phf_bpoly half;   /* one half at a time: a smaller frame */
        phf_real ul, ur;
        if (use_threshold && attained > threshold) { stack[top++] = pc; break; }  /* violation found */
        prune_at = attained + tol;
        if (use_threshold) prune_at = phf_max(prune_at, threshold);
        if (pc.upper <= prune_at) { set_aside = phf_max(set_aside, pc.upper); continue; }
        if (pieces + 2 > max_pieces || pc.depth >= MAX_DEPTH) { set_aside = phf_max(set_aside, pc.upper); continue; }
        mid = PHF_R(0.5) * (pc.t0 + pc.t1);
        restrict_upper(p, pc.t0, mid, &half);
        if (half.c[half.degree] > attained) { attained = half.c[half.degree]; t_att = mid; }
        ul = max_coeff(&half);
        restrict_upper(p, mid, pc.t1, &half);
        ur = max_coeff(&half);
        pieces += 2;
        /* Push the more promising half last, so it is examined first. */
        if (ul >= ur) {
            stack[top].t0 = mid; stack[top].t1 = pc.t1; stack[top].upper = ur; stack[top].depth = pc.depth + 1; ++top;
            stack[top].t0 = pc.t0; stack[top].t1 = mid; stack[top].upper = ul; stack[top].depth = pc.depth + 1; ++top;
        } else {
            stack[top].t0 = pc.t0; stack[top].t1 = mid; stack[top].upper = ul; stack[top].depth = pc.depth + 1; ++top;
            stack[top].t0 = mid; stack[top].t1 = pc.t1; stack[top].upper = ur; stack[top].depth = pc.depth + 1; ++top;
        }
    }
    /* Pieces left on the stack (early exit) still bound p from above. */
    for (i = 0; i < top; ++i) set_aside = phf_max(set_aside, stack[i].upper);
    out->upper = phf_max(set_aside, attained);
    out->attained = attained;
    out->t_attained = t_att;
    out->pieces = pieces;
    out->resolved = (out->upper - attained <= tol) ? 1 : 0;
    return PHF_OK;
}
