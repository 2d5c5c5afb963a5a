/* phf_bernstein.c -- Bernstein-form polynomials and their certified maximum. */
#include <string.h>
#include "phf/phf_bernstein.h"
#include "phf_internal_bernstein.h"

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
    int n, k, i;
    if (!a || !out) return PHF_E_NULL;
    if (a->degree < 0 || a->degree > PHF_BPOLY_MAX_DEGREE || degree < a->degree) return PHF_E_BAD_ARG;
    if (degree > PHF_BPOLY_MAX_DEGREE) return PHF_E_CAPACITY;
    r = *a;
    for (n = a->degree; n < degree; ++n) {   /* one degree at a time */
        phf_real next[PHF_BPOLY_MAX_DEGREE + 1];
        next[0] = r.c[0];
        next[n + 1] = r.c[n];
        for (k = 1; k <= n; ++k) {
            phf_real w = (phf_real)k / (phf_real)(n + 1);
            next[k] = w * r.c[k - 1] + (PHF_R(1.0) - w) * r.c[k];
        }
        for (i = 0; i <= n + 1; ++i) r.c[i] = next[i];
        r.degree = n + 1;
    }
    *out = r;
    return PHF_OK;
}

phf_status phf_bpoly_lincomb(phf_real sa, const phf_bpoly *a, phf_real sb, const phf_bpoly *b,
                             phf_bpoly *out)
{
    phf_bpoly ea, eb;
    phf_status st;
    int n, i;
    if (!a || !b || !out) return PHF_E_NULL;
    if (a->degree < 0 || b->degree < 0) return PHF_E_BAD_ARG;
    n = a->degree > b->degree ? a->degree : b->degree;
    if ((st = phf_bpoly_elevate(a, n, &ea)) != PHF_OK) return st;
    if ((st = phf_bpoly_elevate(b, n, &eb)) != PHF_OK) return st;
    out->degree = n;
    for (i = 0; i <= n; ++i) out->c[i] = sa * ea.c[i] + sb * eb.c[i];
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
        phf_bpoly left, right;
        phf_real ul, ur;
        if (use_threshold && attained > threshold) { stack[top++] = pc; break; }  /* violation found */
        prune_at = attained + tol;
        if (use_threshold) prune_at = phf_max(prune_at, threshold);
        if (pc.upper <= prune_at) { set_aside = phf_max(set_aside, pc.upper); continue; }
        if (pieces + 2 > max_pieces || pc.depth >= MAX_DEPTH) { set_aside = phf_max(set_aside, pc.upper); continue; }
        mid = PHF_R(0.5) * (pc.t0 + pc.t1);
        phf_bpoly_restrict(p, pc.t0, mid, &left);
        phf_bpoly_restrict(p, mid, pc.t1, &right);
        pieces += 2;
        if (left.c[left.degree] > attained) { attained = left.c[left.degree]; t_att = mid; }
        ul = max_coeff(&left);
        ur = max_coeff(&right);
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
