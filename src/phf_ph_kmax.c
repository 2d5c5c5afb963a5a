/* phf_ph_kmax.c -- the certified maximum curvature of a planar quintic
 * PH curve (see phf_ph.h; the module's other files: see phf_ph.c). */
#include <string.h>
#include "phf/phf_ph.h"
#include "phf_internal_ph.h"

/* ---- Certified maximum curvature ----------------------------------------- */

#define PH_KMAX_DEPTH 48
#define PH_KMAX_MAX_INTERVALS 4096
/* Relative rounding margin on the subdivided coefficients (~ 64 ulp). */
#define PH_ROUND PHF_R(1.5e-14)

typedef struct ph_box {
    phf_real n[3], sg[5], t0, t1;
    int depth;
} ph_box;

/* C(2,i) C(6,k-i) / C(8,k) and C(4,i) C(4,k-i) / C(8,k): degree elevation
 * of N from 2 to 8 and the product sigma * sigma, in Bernstein form. */
static const phf_real elev28[9][3] = {
    { PHF_R(1.0), PHF_R(0.0), PHF_R(0.0) },
    { PHF_R(0.75), PHF_R(0.25), PHF_R(0.0) },
    { PHF_R(15.0) / PHF_R(28.0), PHF_R(12.0) / PHF_R(28.0), PHF_R(1.0) / PHF_R(28.0) },
    { PHF_R(20.0) / PHF_R(56.0), PHF_R(30.0) / PHF_R(56.0), PHF_R(6.0) / PHF_R(56.0) },
    { PHF_R(15.0) / PHF_R(70.0), PHF_R(40.0) / PHF_R(70.0), PHF_R(15.0) / PHF_R(70.0) },
    { PHF_R(6.0) / PHF_R(56.0), PHF_R(30.0) / PHF_R(56.0), PHF_R(20.0) / PHF_R(56.0) },
    { PHF_R(1.0) / PHF_R(28.0), PHF_R(12.0) / PHF_R(28.0), PHF_R(15.0) / PHF_R(28.0) },
    { PHF_R(0.0), PHF_R(0.25), PHF_R(0.75) },
    { PHF_R(0.0), PHF_R(0.0), PHF_R(1.0) } };
static const phf_real binom4[5] = { PHF_R(1.0), PHF_R(4.0), PHF_R(6.0), PHF_R(4.0), PHF_R(1.0) };
static const phf_real binom8[9] = { PHF_R(1.0), PHF_R(8.0), PHF_R(28.0), PHF_R(56.0), PHF_R(70.0),
                                    PHF_R(56.0), PHF_R(28.0), PHF_R(8.0), PHF_R(1.0) };

/* Upper bound of |kappa| = 2 |N| / sigma^2 on a box: with M, S the degree-8
 * Bernstein coefficients of N and sigma^2, K sigma^2 -+ 2 N has nonnegative
 * coefficients for K = max 2 |M_k| / S_k, so |kappa| <= K there.  The
 * coefficients of N and sigma carry absolute rounding errors below
 * PH_ROUND nscale (nscale = max |w_i|^2, their size on [0, 1]): N's are
 * widened and sigma's lowered by that much (S_k are those of the lowered
 * sigma, squared).  +inf if the lowered sigma is not positive. */
static phf_real box_bound(const ph_box *b, phf_real nscale, phf_real *sigma_hi)
{
    phf_real lo[5], ub = PHF_R(0.0), margin = PH_ROUND * nscale;
    int k, i;
    /* sigma - margin <= the exact sigma: if it is not positive, sigma may
     * vanish here (a cusp) and there is no finite bound. */
    *sigma_hi = PHF_R(0.0);
    for (i = 0; i < 5; ++i) {
        lo[i] = b->sg[i] - margin;
        if (lo[i] > *sigma_hi) *sigma_hi = lo[i];
    }
    for (i = 0; i < 5; ++i)
        if (!(lo[i] > PHF_R(0.0))) return (phf_real)HUGE_VAL;
    for (k = 0; k <= 8; ++k) {
        phf_real m = PHF_R(0.0), sq = PHF_R(0.0), r;
        for (i = 0; i < 3; ++i) m += elev28[k][i] * b->n[i];
        for (i = 0; i < 5; ++i)
            if (k - i >= 0 && k - i <= 4) sq += binom4[i] * binom4[k - i] * lo[i] * lo[k - i];
        sq = sq / binom8[k] * (PHF_R(1.0) - PH_ROUND);
        r = PHF_R(2.0) * (phf_fabs(m) + margin) / sq;
        if (r > ub) ub = r;
    }
    return ub;
}

/* |kappa| at the ends of a box (exact: the end coefficients are values). */
static void box_ends(const ph_box *b, phf_ph5_kmax *best)
{
    int e;
    for (e = 0; e < 2; ++e) {
        phf_real sg = e == 0 ? b->sg[0] : b->sg[4], n = e == 0 ? b->n[0] : b->n[2];
        if (sg > PHF_R(0.0)) {
            phf_real k = phf_fabs(PHF_R(2.0) * n / (sg * sg));
            if (k > best->value) { best->value = k; best->t_at = e == 0 ? b->t0 : b->t1; }
        }
    }
}

/* |kappa| at t from the stored Bernstein forms (what the bound is about). */
static void value_at(const phf_ph5 *seg, phf_real t, phf_ph5_kmax *best)
{
    phf_real sg = phf_ph5_bern_eval(seg->sigma, 4, t);
    if (sg > PHF_R(0.0)) {
        phf_real k = phf_fabs(PHF_R(2.0) * phf_ph5_bern_eval(seg->knum, 2, t) / (sg * sg));
        if (k > best->value) { best->value = k; best->t_at = t; }
    }
}

/* A good attained value before the search, so that pruning works from the
 * start: sharp peaks sit near the real parts of the zeros of w; add a
 * coarse grid for the rest. */
static void seed_values(const phf_ph5 *seg, phf_ph5_kmax *best)
{
    phf_vec2 z[2];
    int nz = phf_ph5_w_zeros(seg->w, z), i;
    for (i = 0; i < nz; ++i) value_at(seg, phf_clamp(z[i].x, PHF_R(0.0), PHF_R(1.0)), best);
    for (i = 1; i < 10; ++i) value_at(seg, (phf_real)i / PHF_R(10.0), best);
}

/* Halve b: lo over its left half, hi over its right half. */
static void box_halve(const ph_box *b, ph_box *lo, ph_box *hi)
{
    phf_real tm = PHF_R(0.5) * (b->t0 + b->t1);
    memcpy(hi->n, b->n, sizeof hi->n);
    memcpy(hi->sg, b->sg, sizeof hi->sg);
    (void)phf_bern_casteljau(hi->n, 2, PHF_R(0.5), 0, lo->n);
    (void)phf_bern_casteljau(hi->sg, 4, PHF_R(0.5), 0, lo->sg);
    lo->t0 = b->t0; lo->t1 = tm; hi->t0 = tm; hi->t1 = b->t1;
    lo->depth = hi->depth = b->depth + 1;
}

/* The box reached from the whole segment by the halvings path[0 .. depth-1]
 * (0 left, 1 right): the same operations on the same numbers as when it
 * was first made, so the same bits. */
static void box_at(const phf_ph5 *seg, const unsigned char *path, int depth, ph_box *b)
{
    ph_box lo, hi;
    int j;
    memcpy(b->n, seg->knum, sizeof b->n);
    memcpy(b->sg, seg->sigma, sizeof b->sg);
    b->t0 = PHF_R(0.0); b->t1 = PHF_R(1.0); b->depth = 0;
    for (j = 0; j < depth; ++j) {
        box_halve(b, &lo, &hi);
        *b = path[j] ? hi : lo;
    }
}

static phf_status kmax_args(const phf_ph5 *seg, phf_real rtol, const phf_ph5_kmax *out)
{
    phf_status st;
    if (!seg || !out) return PHF_E_NULL;
    if (!phf_isfinite(rtol)) return PHF_E_NONFINITE;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    if (!(rtol >= PHF_R(1e-12) && rtol <= PHF_R(1.0))) return PHF_E_BAD_ARG;
    if (!(seg->length > PHF_R(0.0))) return PHF_E_DEGENERATE;
    return PHF_OK;
}

/* How much (relative) the rounding margins alone inflate a box's bound
 * however small the box, shi the largest sigma on it (0: unknown): when
 * sigma is tiny all over it (a near-cusp) halving cannot help any more. */
static phf_real margin_floor(phf_real shi, phf_real nscale, phf_real value, phf_real atol, phf_real rtol)
{
    return shi > PHF_R(0.0)
        ? PHF_R(2.0) * PH_ROUND * nscale / shi + PHF_R(2.0) * PH_ROUND * nscale / (shi * shi * (value + atol))
        : PHF_R(2.0) * rtol;
}

/* The next box of the depth-first order after a leaf b: the right half of
 * the deepest left turn on its path (path and *pending updated, b
 * remade); 0 when there is none. */
static int next_right_half(const phf_ph5 *seg, unsigned char *path, int *pending, ph_box *b)
{
    int d = b->depth;
    while (d > 0 && path[d - 1]) --d;
    if (d == 0) return 0;
    path[d - 1] = 1;
    --*pending;
    box_at(seg, path, d, b);
    return 1;
}

/* Depth-first branch and bound over the bisection tree, left half first.
 * Only the current box and its path are kept: the right half of a box is
 * recomputed from the root when its turn comes (at most PH_KMAX_DEPTH
 * halvings), instead of a stack of PH_KMAX_DEPTH + 1 pending boxes. */
phf_status phf_ph5_max_curvature(const phf_ph5 *seg, phf_real rtol, phf_ph5_kmax *out)
{
    unsigned char path[PH_KMAX_DEPTH];
    ph_box b, lo, hi;
    phf_ph5_kmax r;
    phf_real nscale, atol;
    phf_status st;
    int pending, converged = 1, i;
    if ((st = kmax_args(seg, rtol, out)) != PHF_OK) return st;
    atol = rtol / seg->length;
    nscale = PHF_R(0.0);
    for (i = 0; i < 3; ++i) nscale = phf_max(nscale, phf_v2_dot(seg->w[i], seg->w[i]));
    r.bound = PHF_R(0.0); r.value = PHF_R(0.0); r.t_at = PHF_R(0.0); r.intervals = 0;
    memset(path, 0, sizeof path);
    box_at(seg, path, 0, &b);
    box_ends(&b, &r);
    seed_values(seg, &r);
    pending = 0;              /* right halves still to visit: one per 0 in path */
    for (;;) {                /* bounded: each box is visited once, < 4096 of them */
        phf_real shi, ub = box_bound(&b, nscale, &shi);
        ++r.intervals;
        if (!(ub <= r.value * (PHF_R(1.0) + rtol) + atol)) {     /* not pruned */
            if (b.depth < PH_KMAX_DEPTH && r.intervals + pending < PH_KMAX_MAX_INTERVALS
                && !(margin_floor(shi, nscale, r.value, atol, rtol) > rtol)) {
                box_halve(&b, &lo, &hi);                          /* halve, go left */
                box_ends(&lo, &r);
                path[b.depth] = 0;
                b = lo;
                ++pending;
                continue;
            }
            converged = 0;                                        /* give up on it */
        }
        if (ub > r.bound) r.bound = ub;
        if (!next_right_half(seg, path, &pending, &b)) break;
    }
    if (r.bound < r.value) r.bound = r.value;
    *out = r;
    return converged ? PHF_OK : PHF_E_NO_CONVERGENCE;
}
