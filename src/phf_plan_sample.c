/*
 * phf_plan_sample.c -- the stage-2 fitness's sampled terms
 * (phf_internal_plan.h): per-UAV limit excess and radar cost at the
 * N_p + 1 samples of a segment, evaluating only the samples that can add
 * something.
 *
 * The samples are cut into at most SAMPLE_PIECES runs of consecutive
 * samples (piece p: samples j0(p) .. j1(p), t in [j0 / N_p, j1 / N_p];
 * neighbours share their end sample).  A sample is evaluated
 *  - for the limits unless a certified coefficient screen proves every
 *    limit on the whole segment or on a piece holding the sample (its
 *    excess would be <= 0 and add nothing); a failing part's halves are
 *    screened with coefficients split from the part's (de Casteljau);
 *  - for the radar cost of a radar unless a piece holding it is proven out
 *    of that radar's reach (its radius + max |slot|: every UAV lies within
 *    max |slot| of the centre): the piece lies in the disc about the
 *    midpoint of its chord with radius half its arc length (an ellipse
 *    with the chord's ends as foci holds it).  Each piece keeps the set of
 *    radars it may reach; a sample tests its centre against those only,
 *    and its UAVs against the radars the centre is in reach of.
 * A sample's frame comes from the power form of w with one division (the
 * tangent only for the radar cost, dkappa/ds only for the limits).
 * The sums are those of evaluating every sample, in the same order, up to
 * rounding: the centre and w come from power forms (not de Casteljau), a
 * UAV's speed factor is sqrt(Q) and kappa, dkappa/ds share a reciprocal,
 * which round differently in the last bits, and a sampled excess the
 * screen proves <= 0 could round above 0.
 * One addition: a piece whose limits are sampled without any excess is
 * also searched between its samples (refine_limits), and the excess found
 * there is added.
 */
#include "phf_internal_plan.h"
#include "phf_internal_formation.h"
#include "phf_internal_ph.h"
#include "phf_internal_complex.h"

/* Pieces per segment: 2^SAMPLE_LEVELS, <= 32 (a bit mask). */
#define SAMPLE_LEVELS 3
#define SAMPLE_PIECES (1 << SAMPLE_LEVELS)

/* A set of a segment's near radars: bit q for c->near[q] (unsigned long
 * has at least 32 bits; phf_config.h keeps PHF_MAX_RADARS <= 32). */
typedef unsigned long radar_set;

/* Everything a sample is checked against. */
typedef struct sample_ctx {
    const phf_plan_scratch *x;
    const phf_ph5 *seg;
    const phf_sample_limits *L;         /* the tightened limits */
    int near[PHF_MAX_RADARS], n_near;   /* radars the segment may reach (map indices) */
    phf_real reach2[PHF_MAX_RADARS];    /* (radius + limits.slot_reach)^2 of near[q], km^2 */
    /* Power form of the position minus p[0] and of the arc length (set
     * when some radar may be reached): x(t) - p0.x = sum_k px[k] t^k, ... */
    phf_real px[6], py[6], ps[6];
    /* Power form of the preimage, w(t) = wp[0] + wp[1] t + wp[2] t^2 (set
     * before the first sample). */
    phf_vec2 wp[3];
} sample_ctx;

/* The limits tightened by `margin` (relative). */
static void tightened_limits(const phf_plan_scratch *x, phf_real margin, phf_sample_limits *L)
{
    const phf_formation *f = &x->sc->formation;
    int u;
    L->kappa_lim = x->kappa_max * (PHF_R(1.0) - margin);
    L->slot_reach = PHF_R(0.0);
    for (u = 0; u < f->n_slots; ++u) {
        const phf_uav_limits *in = &f->uav[u];
        phf_vec2 sl = f->slot[u];
        phf_real lo, hi;
        L->lim[u].speed_min = in->speed_min * (PHF_R(1.0) + margin * PHF_R(0.5));
        L->lim[u].speed_max = in->speed_max * (PHF_R(1.0) - margin * PHF_R(0.5));
        L->lim[u].turn_rate_max = in->turn_rate_max * (PHF_R(1.0) - margin);
        lo = L->lim[u].speed_min / f->speed;
        hi = L->lim[u].speed_max / f->speed;
        L->q_lo[u] = lo * lo;
        L->q_hi[u] = hi * hi;
        L->r2[u] = sl.x * sl.x + sl.y * sl.y;
        /* A slot at the centre: Q = 1 for every kappa. */
        L->q_vertex[u] = L->r2[u] > PHF_R(0.0) ? PHF_R(1.0) - sl.y * sl.y / L->r2[u] : PHF_R(1.0);
        L->kappa_vertex[u] = L->r2[u] > PHF_R(0.0) ? phf_fabs(sl.y) / L->r2[u] : PHF_R(0.0);
        L->slot_reach = phf_max(L->slot_reach, L->r2[u]);
    }
    /* A UAV is placed at c + x T + y N with |T| = |N| = 1 up to rounding
     * (a few eps): 1e-9 relative and km covers that and the rounding of
     * the positions. */
    L->slot_reach = phf_sqrt(L->slot_reach) * (PHF_R(1.0) + PHF_R(1e-9)) + PHF_R(1e-9);
}

void phf_plan_sample_setup(phf_plan_scratch *x)
{
    tightened_limits(x, PHF_PLAN_MARGIN, &x->limits);
    tightened_limits(x, PHF_R(0.5) * PHF_PLAN_MARGIN, &x->limits_between);
}

/* ---- Certified limit screen ---------------------------------------------------- */

/* Products in Bernstein form: (a b)_k = sum_{i+j=k} W_ij a_i b_j with
 * W_ij = C(m, i) C(n, j) / C(m + n, i + j) for degrees m, n. */
static const phf_real w14[2][5] = {   /* N' sigma */
    { PHF_R(1.0), PHF_R(4.0) / PHF_R(5.0), PHF_R(3.0) / PHF_R(5.0), PHF_R(2.0) / PHF_R(5.0), PHF_R(1.0) / PHF_R(5.0) },
    { PHF_R(1.0) / PHF_R(5.0), PHF_R(2.0) / PHF_R(5.0), PHF_R(3.0) / PHF_R(5.0), PHF_R(4.0) / PHF_R(5.0), PHF_R(1.0) },
};
static const phf_real w23[3][4] = {   /* N sigma' */
    { PHF_R(1.0), PHF_R(3.0) / PHF_R(5.0), PHF_R(3.0) / PHF_R(10.0), PHF_R(1.0) / PHF_R(10.0) },
    { PHF_R(2.0) / PHF_R(5.0), PHF_R(3.0) / PHF_R(5.0), PHF_R(3.0) / PHF_R(5.0), PHF_R(2.0) / PHF_R(5.0) },
    { PHF_R(1.0) / PHF_R(10.0), PHF_R(3.0) / PHF_R(10.0), PHF_R(3.0) / PHF_R(5.0), PHF_R(1.0) },
};

/* out[0 .. m + n] += s * (a b), W the m x n table above (row-major).  A
 * macro, so that every use has constant degrees and the compiler unrolls
 * it (this runs for every screened piece of every evaluation). */
#define BERN_MUL_ADD(a, m, b, n, w, s, out) do {                                   \
        int i_, j_;                                                               \
        for (i_ = 0; i_ <= (m); ++i_) {                                           \
            phf_real sa_ = (s) * (a)[i_];                                         \
            for (j_ = 0; j_ <= (n); ++j_) (out)[i_ + j_] += (w)[i_][j_] * sa_ * (b)[j_]; \
        }                                                                         \
    } while (0)

static phf_real max_abs(const phf_real *c, int n)
{
    phf_real m = PHF_R(0.0);
    int i;
    for (i = 0; i < n; ++i) m = phf_max(m, phf_fabs(c[i]));
    return m;
}

/* With |kappa| <= k (1/km) and |dkappa/ds| <= kp (1/km^2), is every UAV
 * surely within its limits?  Q = (1 - kappa y)^2 + (kappa x)^2 is convex
 * in kappa: its range over [-k, k] is at the ends and the vertex. */
static int uavs_within(const sample_ctx *c, const phf_sample_limits *L, phf_real k, phf_real kp)
{
    const phf_formation *f = &c->x->sc->formation;
    int u;
    if (!(k <= L->kappa_lim)) return 0;
    for (u = 0; u < f->n_slots; ++u) {
        phf_vec2 sl = f->slot[u];
        phf_real lin = PHF_R(2.0) * k * phf_fabs(sl.y), quad = k * k * L->r2[u];
        phf_real qmax = PHF_R(1.0) + lin + quad;                          /* Q(-+k), the larger */
        phf_real qmin = L->kappa_vertex[u] <= k ? L->q_vertex[u]          /* vertex inside [-k, k] */
                                                : PHF_R(1.0) - lin + quad;
        if (!(qmin > PHF_R(0.0))) return 0;
        /* turn rate V (k + |x| kp / qmin) / 1000 <= limit (V m/s, kappa 1/km), times qmin */
        if (!(qmin >= L->q_lo[u]) || !(qmax <= L->q_hi[u]) ||
            !(f->speed * (k * qmin + phf_fabs(sl.x) * kp) <= PHF_R(1000.0) * L->lim[u].turn_rate_max * qmin))
            return 0;
    }
    return 1;
}

/* The limit screen works on parts [a, b] of the segment, each given by the
 * Bernstein coefficients over it of sigma = |w|^2 (degree 4),
 * N = Im(conj(w) w_t) (2) and M = N_t sigma - 2 N sigma_t (5), all in the
 * segment's own parameter t: then kappa = 2 N / sigma^2 and
 * dkappa/ds = 2 M / sigma^4 with no power of the part's length, and a
 * part's halves get their coefficients from the part's by one de Casteljau
 * split (about a third of the work of restricting the preimage and forming
 * the products again). */
typedef struct part_coefs { phf_real s[5], n[3], m[6]; } part_coefs;

/* q->m from q->s and q->n, those of a part of length h (relative): N_t
 * = N_u / h, sigma_t = sigma_u / h. */
static void part_m(part_coefs *q, phf_real h)
{
    phf_real dn[2], ds[4], ih = PHF_R(1.0) / h;
    int i;
    for (i = 0; i < 2; ++i) dn[i] = PHF_R(2.0) * ih * (q->n[i + 1] - q->n[i]);
    for (i = 0; i < 4; ++i) ds[i] = PHF_R(4.0) * ih * (q->s[i + 1] - q->s[i]);
    for (i = 0; i < 6; ++i) q->m[i] = PHF_R(0.0);
    BERN_MUL_ADD(dn, 1, q->s, 4, w14, PHF_R(1.0), q->m);
    BERN_MUL_ADD(q->n, 2, ds, 3, w23, PHF_R(-2.0), q->m);
}

/* The coefficients of the part [a, a + h] from the preimage restricted
 * there (v(u) = w(a + h u), as w_restrict gives): with v, sigma is the
 * same, Im(conj(v) v_u) = h N and the M formed from v is h^2 M. */
static void part_from_preimage(const phf_vec2 v[3], phf_real h, part_coefs *q)
{
    phf_real ih = PHF_R(1.0) / h;
    q->s[0] = phf_v2_dot(v[0], v[0]);
    q->s[1] = phf_v2_dot(v[0], v[1]);
    q->s[2] = (PHF_R(2.0) * phf_v2_dot(v[1], v[1]) + phf_v2_dot(v[0], v[2])) / PHF_R(3.0);
    q->s[3] = phf_v2_dot(v[1], v[2]);
    q->s[4] = phf_v2_dot(v[2], v[2]);
    q->n[0] = PHF_R(2.0) * ih * phf_v2_cross(v[0], v[1]);
    q->n[1] = ih * phf_v2_cross(v[0], v[2]);
    q->n[2] = PHF_R(2.0) * ih * phf_v2_cross(v[1], v[2]);
    part_m(q, h);
}

/* The whole segment's: sigma and N are its own seg->sigma and seg->knum
 * (phf_ph.h), only M is formed. */
static void part_of_segment(const phf_ph5 *seg, part_coefs *q)
{
    int i;
    for (i = 0; i < 5; ++i) q->s[i] = seg->sigma[i];
    for (i = 0; i < 3; ++i) q->n[i] = seg->knum[i];
    part_m(q, PHF_R(1.0));
}

/* De Casteljau at r: lo holds a degree-d polynomial's coefficients on
 * entry, its part over [0, r] on return; hi gets the part over [r, 1]. */
static void bern_split(phf_real *lo, phf_real *hi, int d, phf_real r)
{
    int i, k;
    hi[d] = lo[d];
    for (k = 1; k <= d; ++k) {
        for (i = d; i >= k; --i) lo[i] = lo[i - 1] + r * (lo[i] - lo[i - 1]);
        hi[d - k] = lo[d];
    }
}

/* The part *p cut at r (relative) into *lo and *hi (hi may be p; lo not). */
static void part_split(const part_coefs *p, phf_real r, part_coefs *lo, part_coefs *hi)
{
    *lo = *p;
    bern_split(lo->s, hi->s, 4, r);
    bern_split(lo->n, hi->n, 2, r);
    bern_split(lo->m, hi->m, 5, r);
}

/* Coefficients scaled by the binomials (a_i C(m, i)): in that basis a
 * product is a plain convolution (its coefficients come scaled by
 * C(m + n, k)).  Macros, so that every use has constant degrees and the
 * compiler unrolls them.  SCALED_MUL: out = a b (degrees m, n);
 * SCALED_SQUARE: out = a^2 (degree m), each cross term once, doubled. */
#define SCALED_MUL(a, m, b, n, out) do {                                          \
        int i_, j_;                                                               \
        for (i_ = 0; i_ <= (m) + (n); ++i_) (out)[i_] = PHF_R(0.0);               \
        for (i_ = 0; i_ <= (m); ++i_)                                             \
            for (j_ = 0; j_ <= (n); ++j_) (out)[i_ + j_] += (a)[i_] * (b)[j_];    \
    } while (0)
#define SCALED_SQUARE(a, m, out) do {                                             \
        int i_, j_;                                                               \
        for (i_ = 0; i_ <= 2 * (m); ++i_) (out)[i_] = PHF_R(0.0);                 \
        for (i_ = 0; i_ <= (m); ++i_) {                                           \
            phf_real d_ = PHF_R(2.0) * (a)[i_];                                   \
            (out)[2 * i_] += (a)[i_] * (a)[i_];                                   \
            for (j_ = i_ + 1; j_ <= (m); ++j_) (out)[i_ + j_] += d_ * (a)[j_];    \
        }                                                                         \
    } while (0)

/* Coefficients compared by products (max_ratio) must lie within
 * [RATIO_MIN, RATIO_MAX] (or be a numerator 0), so that no product
 * overflows or underflows: the degree-16 coefficients grow like sigma^4 M,
 * and an overflowed product would keep the wrong `worst` (a bound too
 * small).  Outside that range the bound is HUGE_VAL (proves nothing: the
 * samples are evaluated). */
#define RATIO_MIN PHF_R(1e-150)
#define RATIO_MAX PHF_R(1e150)

/* max_k |num_k| / den_k over k = 0 .. d (every den_k > 0, else HUGE_VAL),
 * compared without dividing. */
static phf_real max_ratio(const phf_real *num, const phf_real *den, int d)
{
    int i, worst = 0;
    for (i = 0; i <= d; ++i) {
        phf_real a = phf_fabs(num[i]);
        if (!(den[i] >= RATIO_MIN && den[i] <= RATIO_MAX) || !(a <= RATIO_MAX) ||
            (a > PHF_R(0.0) && a < RATIO_MIN))
            return (phf_real)HUGE_VAL;
        if (a * den[worst] > phf_fabs(num[worst]) * den[i]) worst = i;
    }
    return phf_fabs(num[worst]) / den[worst];
}

/* The part within every limit by the tighter bounds, given the cheap ones
 * k, kp (which failed, for the curvature or, with `rate`, for the UAVs)?  These come from ratios of coefficients of one
 * degree: with every (sigma^2)_i > 0, |N| <= max_i |N^(8)_i| / (sigma^2)_i
 * sigma^2 (N raised to degree 8), so |kappa| <= 2 max_i |N^(8)_i| /
 * (sigma^2)_i, and likewise |dkappa/ds| <= 2 max_i |M^(16)_i| / (sigma^4)_i.
 * Unlike the cheap bounds they do not divide the largest numerator
 * coefficient by the smallest sigma_i to a power, which is 2x (pose 1) to
 * 600x (pose 4, where sigma varies along the segment) over the true
 * largest |dkappa/ds| of the segments the cheap rate bound fails.  The
 * rate bounds only with `rate`, and first a middle one that needs no
 * degree 16: |M| <= A sigma^2 with A = max_i |M^(8)_i| / (sigma^2)_i, and
 * sigma^2 >= min_i (sigma^2)_i.  The ratios are taken in the scaled basis
 * (SCALED_MUL), where the binomials of the common degree cancel; raising
 * a degree is multiplying by the constant 1, whose scaled coefficients
 * are the binomials. */
static int within_tight(const sample_ctx *c, const phf_sample_limits *L, const part_coefs *q, int rate, phf_real k,
                        phf_real kp)
{
    static const phf_real c3[4] = { PHF_R(1.0), PHF_R(3.0), PHF_R(3.0), PHF_R(1.0) };
    static const phf_real c4[5] = { PHF_R(1.0), PHF_R(4.0), PHF_R(6.0), PHF_R(4.0), PHF_R(1.0) };
    static const phf_real c5[6] = { PHF_R(1.0), PHF_R(5.0), PHF_R(10.0), PHF_R(10.0), PHF_R(5.0), PHF_R(1.0) };
    static const phf_real c6[7] = { PHF_R(1.0), PHF_R(6.0), PHF_R(15.0), PHF_R(20.0), PHF_R(15.0), PHF_R(6.0), PHF_R(1.0) };
    static const phf_real c11[12] = { PHF_R(1.0), PHF_R(11.0), PHF_R(55.0), PHF_R(165.0), PHF_R(330.0), PHF_R(462.0),
                                      PHF_R(462.0), PHF_R(330.0), PHF_R(165.0), PHF_R(55.0), PHF_R(11.0), PHF_R(1.0) };
    static const phf_real inv_c8[9] = { PHF_R(1.0), PHF_R(1.0) / PHF_R(8.0), PHF_R(1.0) / PHF_R(28.0),
                                        PHF_R(1.0) / PHF_R(56.0), PHF_R(1.0) / PHF_R(70.0), PHF_R(1.0) / PHF_R(56.0),
                                        PHF_R(1.0) / PHF_R(28.0), PHF_R(1.0) / PHF_R(8.0), PHF_R(1.0) };
    phf_real s[5], n[3], m[6], s2[9], s4[17], hi[17], s2min;
    int i;
    for (i = 0; i < 5; ++i) s[i] = c4[i] * q->s[i];
    n[0] = q->n[0]; n[1] = PHF_R(2.0) * q->n[1]; n[2] = q->n[2];
    SCALED_SQUARE(s, 4, s2);
    SCALED_MUL(n, 2, c6, 6, hi);
    k = phf_min(k, PHF_R(2.0) * max_ratio(hi, s2, 8));
    if (!(k <= L->kappa_lim)) return 0;   /* over the curvature limit: no need for the rate */
    if (!rate) return uavs_within(c, L, k, kp);
    s2min = s2[0];
    for (i = 1; i <= 8; ++i) s2min = phf_min(s2min, s2[i] * inv_c8[i]);
    if (!(s2min > PHF_R(0.0))) return 0;
    for (i = 0; i < 6; ++i) m[i] = c5[i] * q->m[i];
    SCALED_MUL(m, 5, c3, 3, hi);
    kp = phf_min(kp, PHF_R(2.0) * max_ratio(hi, s2, 8) / s2min);
    if (uavs_within(c, L, k, kp)) return 1;
    SCALED_SQUARE(s2, 8, s4);
    SCALED_MUL(m, 5, c11, 11, hi);
    return uavs_within(c, L, k, phf_min(kp, PHF_R(2.0) * max_ratio(hi, s4, 16)));
}

/* Within every limit on the part?  First the cheap bounds |kappa| <= 2 max
 * |N_i| / min sigma_i^2 and |dkappa/ds| <= 2 max |M_i| / min sigma_i^4;
 * where they fail, the tighter ones (within_tight) with `tight` = 1 where
 * the curvature failed, with `tight` = 2 also the tighter rate bounds
 * where the rate failed (only on the whole segment: its halves are
 * screened with the cheap bounds, and searched between the samples with
 * tighter curvature only, which costs less than it would save there). */
static int part_within_limits(const sample_ctx *c, const phf_sample_limits *L, const part_coefs *q, int tight)
{
    phf_real smin = q->s[0], inv, k, kp;
    int i;
    for (i = 1; i < 5; ++i) smin = phf_min(smin, q->s[i]);
    if (!(smin > PHF_R(0.0))) return 0;
    inv = PHF_R(1.0) / (smin * smin);   /* one division serves both bounds */
    k = PHF_R(2.0) * max_abs(q->n, 3) * inv;
    kp = PHF_R(2.0) * max_abs(q->m, 6) * inv * inv;
    if (k <= L->kappa_lim) {
        if (uavs_within(c, L, k, kp)) return 1;
        if (tight < 2) return 0;
    }
    return tight > 0 && within_tight(c, L, q, tight > 1, k, kp);
}

/* v = the quadratic w restricted to [a, b]: its blossom values w(a, a),
 * w(a, b), w(b, b). */
static void w_restrict(const phf_vec2 w[3], phf_real a, phf_real b, phf_vec2 v[3])
{
    phf_real ua = PHF_R(1.0) - a, ub = PHF_R(1.0) - b;
    phf_real c0[3], c1[3], c2[3];
    int i;
    c0[0] = ua * ua; c0[1] = PHF_R(2.0) * ua * a; c0[2] = a * a;
    c1[0] = ua * ub; c1[1] = ua * b + a * ub; c1[2] = a * b;
    c2[0] = ub * ub; c2[1] = PHF_R(2.0) * ub * b; c2[2] = b * b;
    v[0] = v[1] = v[2] = phf_v2(PHF_R(0.0), PHF_R(0.0));
    for (i = 0; i < 3; ++i) {
        v[0] = phf_v2_add(v[0], phf_v2_scale(w[i], c0[i]));
        v[1] = phf_v2_add(v[1], phf_v2_scale(w[i], c1[i]));
        v[2] = phf_v2_add(v[2], phf_v2_scale(w[i], c2[i]));
    }
}

/* Piece p of n_pieces: samples j0 .. j1 of np. */
static void piece_samples(int p, int n_pieces, int np, int *j0, int *j1)
{
    *j0 = p * np / n_pieces;
    *j1 = (p + 1) * np / n_pieces;
}

/* Bit p set: piece p needs its limits sampled.  The screen runs on the
 * whole segment, then on the halves of every part that failed, down to
 * the pieces (SAMPLE_PIECES = 2^k, each part a run of whole pieces),
 * depth first: the stack holds at most one part per level besides the
 * current one. */
static unsigned limit_pieces(const sample_ctx *c, int n_pieces)
{
    struct { part_coefs q; int first, width; } st[SAMPLE_LEVELS + 1];
    unsigned mask;
    int top = 1, np = c->x->np_seg;
    part_of_segment(c->seg, &st[0].q);
    /* The whole segment with the tighter bounds too (curvature and rate)
     * first: it settles most segments. */
    if (part_within_limits(c, c->L, &st[0].q, 2)) return 0u;
    mask = n_pieces >= 32 ? ~0u : (1u << n_pieces) - 1u;
    st[0].first = 0;
    st[0].width = n_pieces;
    while (top > 0) {
        int first, half, j0, jm, j1, unused, lo_in, hi_in;
        --top;
        first = st[top].first;
        half = st[top].width / 2;
        if (half == 0) continue;   /* a piece that failed: sampled */
        piece_samples(first, n_pieces, np, &j0, &unused);
        piece_samples(first + half, n_pieces, np, &jm, &unused);
        piece_samples(first + 2 * half - 1, n_pieces, np, &unused, &j1);
        /* lower half on top (st[top + 1]), upper half in the parent's place */
        part_split(&st[top].q, (phf_real)(jm - j0) / (phf_real)(j1 - j0), &st[top + 1].q, &st[top].q);
        st[top].first = first + half;
        st[top + 1].first = first;
        st[top].width = st[top + 1].width = half;
        lo_in = part_within_limits(c, c->L, &st[top + 1].q, 0);
        hi_in = part_within_limits(c, c->L, &st[top].q, 0);
        if (lo_in) mask &= ~(((1u << half) - 1u) << first);
        if (hi_in) mask &= ~(((1u << half) - 1u) << (first + half));
        if (!hi_in) ++top;                       /* keep the upper half */
        if (!lo_in) {
            if (hi_in) st[top] = st[top + 1];    /* the lower half in its place */
            ++top;
        }
    }
    return mask;
}

/* ---- Radar reach ---------------------------------------------------------------- */

/* The near radars whose reach comes within e of m (the disc about m with
 * radius e meets it). */
static radar_set disc_reach(const sample_ctx *c, phf_vec2 m, phf_real e)
{
    const phf_radar *radar = c->x->sc->map.radar;
    radar_set hit = 0u;
    int q;
    e += c->x->limits.slot_reach;
    for (q = 0; q < c->n_near; ++q) {
        phf_vec2 d = phf_v2_sub(m, radar[c->near[q]].center);
        phf_real reach = radar[c->near[q]].radius + e;
        if (phf_v2_dot(d, d) < reach * reach) hit |= (radar_set)1u << q;
    }
    return hit;
}

/* c[k] = coefficient of t^k of the degree-5 Bernstein polynomial b:
 * C(5, k) times its k-th forward difference at 0 (15 subtractions).  The
 * caller subtracts b_0 first, so that they cancel no more than the
 * curve's own differences do. */
static void power5(const phf_real b[6], phf_real c[6])
{
    phf_real a0 = b[1] - b[0], a1 = b[2] - b[1], a2 = b[3] - b[2], a3 = b[4] - b[3], a4 = b[5] - b[4];
    phf_real e0 = a1 - a0, e1 = a2 - a1, e2 = a3 - a2, e3 = a4 - a3;
    phf_real f0 = e1 - e0, f1 = e2 - e1, f2 = e3 - e2;
    phf_real g0 = f1 - f0, g1 = f2 - f1;
    c[0] = b[0];
    c[1] = PHF_R(5.0) * a0;
    c[2] = PHF_R(10.0) * e0;
    c[3] = PHF_R(10.0) * f0;
    c[4] = PHF_R(5.0) * g0;
    c[5] = g1 - g0;
}

static phf_real horner5(const phf_real c[6], phf_real t)
{
    return ((((c[5] * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0];
}

static void set_power_forms(sample_ctx *c)
{
    phf_real bx[6], by[6];
    int i;
    for (i = 0; i < 6; ++i) {
        bx[i] = c->seg->p[i].x - c->seg->p[0].x;
        by[i] = c->seg->p[i].y - c->seg->p[0].y;
    }
    power5(bx, c->px);
    power5(by, c->py);
    power5(c->seg->s, c->ps);
}

/* The centre at t (km), from the power form (rounding ~1e-15 of the
 * segment's extent). */
static phf_vec2 centre_at(const sample_ctx *c, phf_real t)
{
    return phf_v2(c->seg->p[0].x + horner5(c->px, t), c->seg->p[0].y + horner5(c->py, t));
}

/* A disc's radius from the arc length between its ends (sa, sb): half
 * of it, with slack 1e-9 (relative, and km) for the rounding of the ends
 * and the lengths. */
static phf_real half_arc(phf_real sa, phf_real sb)
{
    return PHF_R(0.5) * (sb - sa) * (PHF_R(1.0) + PHF_R(1e-9)) + PHF_R(1e-9);
}

/* c->near: the radars whose reach (radius + limits.slot_reach: a UAV
 * in the circle has its centre inside) meets both the disc about the middle
 * of p0 p5 with radius half the length and the box of the control polygon
 * (each holds the curve, neither the other; the box is formed only once
 * the disc reaches a radar); rmask[p]: those
 * piece p's disc (about the middle of its chord, radius half its arc)
 * meets.  Returns their union (and sets the power forms where it is not
 * empty). */
static radar_set radar_pieces(sample_ctx *c, int n_pieces, radar_set rmask[SAMPLE_PIECES])
{
    const phf_threat_map *map = &c->x->sc->map;
    const phf_vec2 *cp = c->seg->p;
    phf_real r = c->x->limits.slot_reach, e = half_arc(PHF_R(0.0), c->seg->length);
    phf_real xmin = PHF_R(0.0), xmax = PHF_R(0.0), ymin = PHF_R(0.0), ymax = PHF_R(0.0);
    phf_vec2 a, b, m = phf_v2_scale(phf_v2_add(cp[0], cp[5]), PHF_R(0.5));
    phf_real sa, sb;
    radar_set all = 0u;
    int p, q, j0, j1, np = c->x->np_seg, boxed = 0;
    c->n_near = 0;
    for (q = 0; q < map->n_radars; ++q) {
        const phf_radar *rd = &map->radar[q];
        phf_vec2 d = phf_v2_sub(m, rd->center);
        phf_real reach = rd->radius + r, far = reach + e, dx, dy;
        if (!(phf_v2_dot(d, d) < far * far)) continue;
        if (!boxed) {
            xmin = xmax = cp[0].x;
            ymin = ymax = cp[0].y;
            for (p = 1; p < 6; ++p) {
                xmin = phf_min(xmin, cp[p].x); xmax = phf_max(xmax, cp[p].x);
                ymin = phf_min(ymin, cp[p].y); ymax = phf_max(ymax, cp[p].y);
            }
            boxed = 1;
        }
        dx = phf_max(phf_max(xmin - rd->center.x, rd->center.x - xmax), PHF_R(0.0));
        dy = phf_max(phf_max(ymin - rd->center.y, rd->center.y - ymax), PHF_R(0.0));
        if (!(dx * dx + dy * dy < reach * reach)) continue;
        c->near[c->n_near] = q;
        c->reach2[c->n_near++] = reach * reach;
    }
    for (p = 0; p < SAMPLE_PIECES; ++p) rmask[p] = 0u;   /* a constant count: no memset call */
    if (c->n_near == 0) return 0u;
    set_power_forms(c);   /* for the piece ends and the samples */
    a = c->seg->p[0];
    sa = PHF_R(0.0);
    for (p = 0; p < n_pieces; ++p) {
        phf_real t1;
        piece_samples(p, n_pieces, np, &j0, &j1);
        t1 = (phf_real)j1 / (phf_real)np;
        b = centre_at(c, t1);
        sb = horner5(c->ps, t1);
        rmask[p] = disc_reach(c, phf_v2_scale(phf_v2_add(a, b), PHF_R(0.5)), half_arc(sa, sb));
        all |= rmask[p];
        a = b;
        sa = sb;
    }
    return all;
}

/* ---- One sample ----------------------------------------------------------------- */

static void add_violation(phf_sample_sums *out, phf_real v)
{
    out->violated = 1;
    out->violation += v;
}

/* Limits of UAV u at a sample with centre curvature kappa and rate dkappa;
 * 1 when it added an excess. */
static int uav_limits_at(const sample_ctx *c, int u, phf_real kappa, phf_real dkappa, phf_sample_sums *out)
{
    const phf_formation *f = &c->x->sc->formation;
    const phf_sample_limits *L = c->L;
    phf_vec2 sl = f->slot[u];
    phf_real q = phf_uav_q(sl, kappa), speed, turn, v;
    int which;
    /* Inside the limits, decided without a square root or a division (most
     * samples): speed V sqrt(Q) within [min, max] is Q within [q_lo, q_hi],
     * |V (kappa + x kappa' / Q) / 1000| <= limit is |kappa Q + x kappa'| V
     * <= 1000 limit Q; the excess (<= 0, adding nothing) is not needed. */
    if (q >= L->q_lo[u] && q <= L->q_hi[u] &&
        f->speed * phf_fabs(kappa * q + sl.x * dkappa) <= PHF_R(1000.0) * L->lim[u].turn_rate_max * q)
        return 0;
    if (!phf_uav_rates_unchecked(sl, f->speed, kappa, dkappa, &speed, &turn)) {
        add_violation(out, PHF_R(1.0));
        return 1;
    }
    if ((v = phf_uav_excess(&L->lim[u], speed, turn, &which)) > PHF_R(0.0)) {
        add_violation(out, v);
        return 1;
    }
    return 0;
}

/* Radar cost of UAV u at a sample (frame fr, trapezoid weight times sigma
 * wsig) from the radars hit[0 .. n_hit - 1] (map indices, those the centre
 * is in reach of): 1 / d^4 per radar whose circle holds it, times ds_uav =
 * sqrt(Q) sigma dt. */
static phf_real uav_radar_at(const sample_ctx *c, int u, const phf_ph5_frame *fr, phf_real wsig, const short *hit,
                             int n_hit)
{
    const phf_radar *radar = c->x->sc->map.radar;
    phf_vec2 sl = c->x->sc->formation.slot[u], pos;
    phf_real sf = PHF_R(-1.0), sum = PHF_R(0.0);   /* sqrt(Q), formed at the first circle that holds the UAV */
    int k;
    /* c + x T + y N, N = T turned left */
    pos.x = fr->pos.x + sl.x * fr->tangent.x - sl.y * fr->tangent.y;
    pos.y = fr->pos.y + sl.x * fr->tangent.y + sl.y * fr->tangent.x;
    for (k = 0; k < n_hit; ++k) {
        const phf_radar *rd = &radar[hit[k]];
        phf_vec2 d = phf_v2_sub(pos, rd->center);
        phf_real d2 = phf_v2_dot(d, d);
        if (d2 < rd->radius * rd->radius) {
            d2 = phf_max(d2, PHF_PLAN_RADAR_D_MIN * PHF_PLAN_RADAR_D_MIN);
            if (sf < PHF_R(0.0)) sf = phf_sqrt(phf_uav_q(sl, fr->kappa));   /* phf_uav_speed_factor */
            sum += wsig * sf / (d2 * d2);
        }
    }
    return sum;
}

/* The frame at t from the power form of w, with one division: the tangent
 * only when `tangent`, dkappa/ds only when `rate` (as
 * phf_ph5_frame_shape, up to rounding; a cusp, sigma = 0, is left to it). */
static void frame_at(const sample_ctx *c, phf_real t, int tangent, int rate, phf_ph5_frame *fr)
{
    const phf_vec2 *wp = c->wp;
    phf_vec2 w, dw;
    phf_real sig, inv, n;
    w = phf_v2_add(wp[0], phf_v2_scale(phf_v2_add(wp[1], phf_v2_scale(wp[2], t)), t));
    dw = phf_v2_add(wp[1], phf_v2_scale(wp[2], PHF_R(2.0) * t));
    sig = phf_v2_dot(w, w);
    if (!(sig > PHF_R(0.0))) {
        phf_vec2 pos = fr->pos;
        phf_ph5_frame_shape(c->seg, t, tangent, fr);
        fr->pos = pos;
        return;
    }
    inv = PHF_R(1.0) / sig;
    n = phf_v2_cross(w, dw);
    fr->sigma = sig;
    fr->kappa = PHF_R(2.0) * n * inv * inv;
    if (tangent) fr->tangent = phf_v2_scale(phf_cx_mul(w, w), inv);
    /* dkappa/ds = 2 (N' sigma - 2 N sigma') / sigma^4, N' = Im(conj(w) w''), w'' = 2 wp[2] */
    if (rate) {
        phf_real dn = PHF_R(2.0) * phf_v2_cross(w, wp[2]), dsig = PHF_R(2.0) * phf_v2_dot(w, dw);
        fr->dkappa_ds = PHF_R(2.0) * (dn * sig - PHF_R(2.0) * n * dsig) * (inv * inv) * (inv * inv);
    }
}

/* The radars of `radars` whose reach holds the centre at t (km), into
 * hit[] (map indices; every UAV lies within limits.slot_reach of the
 * centre, so only these can hold one); returns their number.  Done by
 * the caller before sample_point, so that a sample with no radar in reach
 * and no limits to check costs no call. */
static int centre_hits(const sample_ctx *c, phf_real t, radar_set radars, phf_vec2 *pos, short hit[PHF_MAX_RADARS])
{
    const phf_radar *radar = c->x->sc->map.radar;
    int q, n_hit = 0;
    *pos = centre_at(c, t);
    for (q = 0; q < c->n_near; ++q) {
        phf_vec2 d = phf_v2_sub(*pos, radar[c->near[q]].center);
        if ((radars >> q & 1u) && phf_v2_dot(d, d) < c->reach2[q]) hit[n_hit++] = (short)c->near[q];
    }
    return n_hit;
}

/* Sample t (trapezoid weight wt, centre pos when n_hit > 0): the limits
 * when `limits`, the radar cost from the radars hit[0 .. n_hit - 1]
 * (centre_hits).  Returns 1 when it added a limit excess. */
static int sample_point(const sample_ctx *c, phf_real t, phf_real wt, int limits, phf_vec2 pos, const short *hit,
                        int n_hit, phf_sample_sums *out)
{
    const phf_formation *f = &c->x->sc->formation;
    phf_ph5_frame fr;
    int u, exceeded = 0;
    fr.pos = pos;
    frame_at(c, t, n_hit > 0, limits, &fr);   /* the tangent places the UAVs */
    if (limits) {
        if (phf_fabs(fr.kappa) > c->L->kappa_lim) {
            add_violation(out, (phf_fabs(fr.kappa) - c->L->kappa_lim) / c->x->kappa_max);
            exceeded = 1;
        }
        for (u = 0; u < f->n_slots; ++u) exceeded |= uav_limits_at(c, u, fr.kappa, fr.dkappa_ds, out);
    }
    if (n_hit > 0) {
        /* summed here and added once: no chain of additions through *out */
        phf_real rad = PHF_R(0.0);
        for (u = 0; u < f->n_slots; ++u) rad += uav_radar_at(c, u, &fr, wt * fr.sigma, hit, n_hit);
        out->radar += rad;
    }
    return exceeded;
}

/* ---- Between the samples ---------------------------------------------------- */

/* A piece the screen could not prove and whose samples show no excess may
 * still exceed a limit between them: a sharp rate peak (a short G2 piece,
 * a UAV far ahead of the centre) fits between two samples.  Such a piece
 * is bisected: a part the screen proves within the limits tightened by
 * half the margin (x->limits_between: then it is within the true limits
 * with room to spare) is done, otherwise its midpoint is checked like a
 * sample (against the tightened limits), and the first excess found ends
 * the search (the penalty then has its direction).  A piece whose maximum
 * lies just under the tightened limits is proven quickly with the half
 * margin of slack, where the tightened limits would need the finest parts.
 * Parts down to 2^-REFINE_DEPTH of the piece; depth first, so the stack
 * holds at most REFINE_DEPTH + 1 parts. */
#define REFINE_DEPTH 2

static void refine_limits(const sample_ctx *c, phf_real t0, phf_real t1, phf_sample_sums *out)
{
    struct { part_coefs q; phf_real a, b; int depth; } st[REFINE_DEPTH + 1];
    phf_vec2 v[3];
    int top = 1;
    w_restrict(c->seg->w, t0, t1, v);
    part_from_preimage(v, t1 - t0, &st[0].q);
    st[0].a = t0; st[0].b = t1; st[0].depth = 0;
    while (top > 0) {
        phf_real a, b, m;
        int depth;
        --top;
        a = st[top].a; b = st[top].b; depth = st[top].depth;
        if (part_within_limits(c, &c->x->limits_between, &st[top].q, 1)) continue;
        m = PHF_R(0.5) * (a + b);
        if (sample_point(c, m, PHF_R(0.0), 1, phf_v2(PHF_R(0.0), PHF_R(0.0)), NULL, 0, out)) return;
        if (depth == REFINE_DEPTH) continue;
        /* the lower half on top: searched first */
        part_split(&st[top].q, PHF_R(0.5), &st[top + 1].q, &st[top].q);
        st[top].a = m; st[top].b = b; st[top].depth = depth + 1;
        st[top + 1].a = a; st[top + 1].b = m; st[top + 1].depth = depth + 1;
        top += 2;
    }
}

void phf_plan_sample_segment(const phf_plan_scratch *x, const phf_ph5 *seg, phf_sample_sums *out)
{
    sample_ctx c;
    unsigned lim_mask;
    radar_set rad_any, rmask[SAMPLE_PIECES];
    short hit[PHF_MAX_RADARS];
    int np = x->np_seg, n_pieces = SAMPLE_PIECES, p;
    phf_real w_in = PHF_R(1.0) / (phf_real)np, w_end = PHF_R(0.5) * w_in;   /* trapezoid weights */
    while (n_pieces > np) n_pieces /= 2;   /* a power of two, at most N_p pieces */
    c.x = x;
    c.seg = seg;
    c.L = &x->limits;
    lim_mask = limit_pieces(&c, n_pieces);
    rad_any = radar_pieces(&c, n_pieces, rmask);
    if (!(lim_mask | rad_any)) return;
    c.wp[0] = seg->w[0];
    c.wp[1] = phf_v2_scale(phf_v2_sub(seg->w[1], seg->w[0]), PHF_R(2.0));
    c.wp[2] = phf_v2_add(phf_v2_sub(seg->w[0], phf_v2_scale(seg->w[1], PHF_R(2.0))), seg->w[2]);
    for (p = 0; p < n_pieces; ++p) {
        int j, j0, j1, exceeded = 0;
        if (!(lim_mask >> p & 1u) && rmask[p] == 0u) continue;
        piece_samples(p, n_pieces, np, &j0, &j1);
        for (j = p == 0 ? j0 : j0 + 1; j <= j1; ++j) {
            /* The end sample is shared with the next piece: a proof for
             * either piece covers it (a radar out of either's reach). */
            int shared = j == j1 && p + 1 < n_pieces;
            unsigned here = shared ? (3u << p) : (1u << p);
            radar_set radars = shared ? rmask[p] & rmask[p + 1] : rmask[p];
            int limits = (lim_mask & here) == here;
            phf_real t = (phf_real)j / (phf_real)np;
            phf_vec2 pos = phf_v2(PHF_R(0.0), PHF_R(0.0));
            int n_hit = radars ? centre_hits(&c, t, radars, &pos, hit) : 0;
            if (limits || n_hit > 0)
                exceeded |= sample_point(&c, t, (j == 0 || j == np) ? w_end : w_in, limits, pos, hit, n_hit, out);
        }
        if ((lim_mask >> p & 1u) && !exceeded)
            refine_limits(&c, (phf_real)j0 / (phf_real)np, (phf_real)j1 / (phf_real)np, out);
    }
}
