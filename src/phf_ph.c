/* phf_ph.c -- planar quintic Pythagorean-hodograph curves (see phf_ph.h):
 * construction, the Hermite choice and the total turning.  The module's
 * other files: phf_ph_eval.c (evaluation, subdivision), phf_ph_energy.c
 * and phf_ph_energy_closed.c (the bending energy), phf_ph_kmax.c (the
 * certified maximum curvature); what they share is in phf_internal_ph.h. */
#include "phf/phf_ph.h"
#include "phf_internal_complex.h"
#include "phf_internal_ph.h"

/* ---- Bernstein polynomials ----------------------------------------------- */

phf_real phf_ph5_bern_eval(const phf_real *c, int n, phf_real t)
{
    phf_real b[6];
    int i;
    for (i = 0; i <= n; ++i) b[i] = c[i];
    return phf_bern_casteljau(b, n, t, 0, NULL);
}

/* ---- Layout -------------------------------------------------------------- */

size_t phf_sizeof_ph5(void) { return sizeof(phf_ph5); }
size_t phf_sizeof_ph5_point(void) { return sizeof(phf_ph5_point); }
size_t phf_sizeof_ph5_kmax(void) { return sizeof(phf_ph5_kmax); }

/* ---- Construction -------------------------------------------------------- */

/* N = Im(conj(w) w') in Bernstein form (degree 2). */
static void knum_of(phf_vec2 w0, phf_vec2 w1, phf_vec2 w2, phf_real kn[3])
{
    kn[0] = PHF_R(2.0) * phf_v2_cross(w0, w1);
    kn[1] = phf_v2_cross(w0, w2);
    kn[2] = PHF_R(2.0) * phf_v2_cross(w1, w2);
}

static phf_status turning_of_w(const phf_vec2 w[3], const phf_real kn[3], phf_real arg02, phf_real *turning);

/* arg(conj(w0) w2) in (-pi, pi]: the change of arg w over [0, 1] modulo 2 pi. */
static phf_real arg_of_ends(const phf_vec2 w[3])
{
    return phf_atan2(phf_v2_cross(w[0], w[2]), phf_v2_dot(w[0], w[2]));
}


phf_status phf_ph5_from_preimage(phf_vec2 p0, phf_vec2 w0, phf_vec2 w1, phf_vec2 w2, phf_ph5 *out)
{
    phf_vec2 h[5];
    phf_real sum;
    int k;
    if (!out) return PHF_E_NULL;
    if (!phf_v2_isfinite(p0) || !phf_v2_finite3(w0, w1, w2)) return PHF_E_NONFINITE;
    if (!(phf_v2_dot(w0, w0) > PHF_R(0.0)) && !(phf_v2_dot(w1, w1) > PHF_R(0.0))
        && !(phf_v2_dot(w2, w2) > PHF_R(0.0)))
        return PHF_E_DEGENERATE;
    /* Hodograph r' = w^2 in degree-4 Bernstein form. */
    h[0] = phf_cx_mul(w0, w0);
    h[1] = phf_cx_mul(w0, w1);
    h[2] = phf_v2_scale(phf_v2_add(phf_v2_scale(phf_cx_mul(w1, w1), PHF_R(2.0)), phf_cx_mul(w0, w2)),
                        PHF_R(1.0) / PHF_R(3.0));
    h[3] = phf_cx_mul(w1, w2);
    h[4] = phf_cx_mul(w2, w2);
    out->w[0] = w0; out->w[1] = w1; out->w[2] = w2;
    out->p[0] = p0;
    for (k = 0; k < 5; ++k) out->p[k + 1] = phf_v2_add(out->p[k], phf_v2_scale(h[k], PHF_R(0.2)));
    /* sigma = |w|^2 and N = Im(conj(w) w') in Bernstein form. */
    out->sigma[0] = phf_v2_dot(w0, w0);
    out->sigma[1] = phf_v2_dot(w0, w1);
    out->sigma[2] = (PHF_R(2.0) * phf_v2_dot(w1, w1) + phf_v2_dot(w0, w2)) / PHF_R(3.0);
    out->sigma[3] = phf_v2_dot(w1, w2);
    out->sigma[4] = phf_v2_dot(w2, w2);
    knum_of(w0, w1, w2, out->knum);
    sum = PHF_R(0.0);
    out->s[0] = PHF_R(0.0);
    for (k = 0; k < 5; ++k) {
        sum += out->sigma[k];
        out->s[k + 1] = PHF_R(0.2) * sum;
    }
    out->length = out->s[5];
    if (!phf_isfinite(out->length) || !phf_v2_isfinite(out->p[5])) return PHF_E_NONFINITE;
    return PHF_OK;
}

phf_status phf_ph5_ends_check(phf_vec2 p0, phf_real theta0, phf_real m0, phf_vec2 p1, phf_real theta1, phf_real m1)
{
    phf_real scale;
    if (!phf_v2_isfinite(p0) || !phf_v2_isfinite(p1) || !phf_isfinite(theta0)
        || !phf_isfinite(theta1) || !phf_isfinite(m0) || !phf_isfinite(m1))
        return PHF_E_NONFINITE;
    if (!(m0 > PHF_R(0.0)) || !(m1 > PHF_R(0.0))) return PHF_E_BAD_ARG;
    /* Without a square root where the chord is clearly long enough: |dp| >=
     * its largest component, and max(1, |p0|, |p1|) <= 1 + |p0|_1 + |p1|_1
     * (the factor 2 covers the rounding of both tests). */
    if (phf_max(phf_fabs(p1.x - p0.x), phf_fabs(p1.y - p0.y))
        > PHF_R(2e-12) * (PHF_R(1.0) + phf_fabs(p0.x) + phf_fabs(p0.y) + phf_fabs(p1.x) + phf_fabs(p1.y)))
        return PHF_OK;
    scale = phf_max(PHF_R(1.0), phf_max(phf_v2_norm(p0), phf_v2_norm(p1)));
    if (!(phf_v2_norm(phf_v2_sub(p1, p0)) > PHF_R(1e-12) * scale)) return PHF_E_DEGENERATE;
    return PHF_OK;
}

/* What the four candidates have in common; root[i] is the square root of
 * the discriminant for w2 = +-sqrt(d1) (i = 0, 1), shared by roots + and -
 * (hermite_pick takes it only for a pair it examines). */
typedef struct hermite_base {
    phf_vec2 p0, p1, w0, sq1, base, root[2];
} hermite_base;

/* A Hermite end (phf_internal_ph.h): end[0] = d = m e^{i theta}, end[1]
 * its principal square root.  (sqrt(m) e^{i theta / 2} would save the
 * complex root, but its w0 and w2 are exactly parallel on straight data,
 * where a candidate that stops dead on the way then ties the straight
 * one on rounding noise; the ends are made once per waypoint anyway.) */
void phf_ph5_hermite_end(phf_real theta, phf_real m, phf_vec2 end[2])
{
    phf_real s, c;
    phf_sincos(theta, &s, &c);
    end[0] = phf_v2(m * c, m * s);
    end[1] = phf_cx_sqrt(end[0]);
}

/* The common part from the ends (checked data). */
static void hermite_join(phf_vec2 p0, const phf_vec2 e0[2], phf_vec2 p1, const phf_vec2 e1[2], hermite_base *h)
{
    phf_vec2 dp = phf_v2_sub(p1, p0);
    h->p0 = p0;
    h->p1 = p1;
    h->w0 = e0[1];
    h->sq1 = e1[1];
    /* 120 dp - 15 (d0 + d1), the part of the discriminant common to all. */
    h->base = phf_v2_sub(phf_v2_scale(dp, PHF_R(120.0)), phf_v2_scale(phf_v2_add(e0[0], e1[0]), PHF_R(15.0)));
}

/* w2 of pair i, and that pair's discriminant base + 10 w0 w2. */
static phf_vec2 hermite_w2(const hermite_base *h, int i)
{
    return i == 0 ? h->sq1 : phf_v2_scale(h->sq1, PHF_R(-1.0));
}

static phf_vec2 hermite_disc(const hermite_base *h, int i)
{
    return phf_v2_add(h->base, phf_v2_scale(phf_cx_mul(h->w0, hermite_w2(h, i)), PHF_R(10.0)));
}

static phf_status hermite_setup(phf_vec2 p0, phf_real theta0, phf_real m0,
                                phf_vec2 p1, phf_real theta1, phf_real m1, hermite_base *h)
{
    phf_vec2 e0[2], e1[2];
    phf_status st = phf_ph5_ends_check(p0, theta0, m0, p1, theta1, m1);
    if (st != PHF_OK) return st;
    phf_ph5_hermite_end(theta0, m0, e0);
    phf_ph5_hermite_end(theta1, m1, e1);
    hermite_join(p0, e0, p1, e1, h);
    return PHF_OK;
}

/* Preimage w of candidate k = 2 i + j: w2 = +-sqrt(d1) (i), root +- (j). */
static void hermite_w(const hermite_base *h, int k, phf_vec2 w[3])
{
    phf_vec2 w2 = hermite_w2(h, k / 2);
    phf_vec2 root = h->root[k / 2];
    phf_vec2 mid = phf_v2_scale(phf_v2_add(h->w0, w2), PHF_R(-3.0));
    w[0] = h->w0;
    w[1] = phf_v2_scale(k % 2 == 0 ? phf_v2_add(mid, root) : phf_v2_sub(mid, root), PHF_R(0.25));
    w[2] = w2;
}

/* Candidate k as a full segment. */
static phf_status hermite_one(const hermite_base *h, int k, phf_ph5 *o)
{
    phf_vec2 w[3];
    phf_status st;
    hermite_w(h, k, w);
    st = phf_ph5_from_preimage(h->p0, w[0], w[1], w[2], o);
    if (st != PHF_OK) return st;
    /* r(1) = p1 up to rounding; make the join exact. */
    o->p[5] = h->p1;
    return PHF_OK;
}

phf_status phf_ph5_hermite_candidates(phf_vec2 p0, phf_real theta0, phf_real m0,
                                      phf_vec2 p1, phf_real theta1, phf_real m1,
                                      phf_ph5 out[4])
{
    hermite_base h;
    phf_status st;
    int k;
    if (!out) return PHF_E_NULL;
    st = hermite_setup(p0, theta0, m0, p1, theta1, m1, &h);
    if (st != PHF_OK) return st;
    h.root[0] = phf_cx_sqrt(hermite_disc(&h, 0));
    h.root[1] = phf_cx_sqrt(hermite_disc(&h, 1));
    for (k = 0; k < 4 && st == PHF_OK; ++k) st = hermite_one(&h, k, &out[k]);
    return st;
}

/* Least total turning, then least bending energy, then the first.  An
 * unknown value (+inf: a cusp, a failed quadrature) ties only with another
 * unknown one: with inf <= inf, a plain relative test would tie it with
 * every finite value, and a degenerate candidate could then win on a
 * rounding-noise energy. */
static int close_rel(phf_real a, phf_real b, phf_real abs_tol)
{
    if (!phf_isfinite(a) || !phf_isfinite(b)) return !phf_isfinite(a) && !phf_isfinite(b);
    return phf_fabs(a - b) <= PHF_R(1e-9) * phf_max(phf_fabs(a), phf_fabs(b)) + abs_tol;
}

/* The bending energy of candidate k (made in *tmp), +inf when unknown;
 * scratch not NULL. */
static phf_real energy_or_huge(const hermite_base *h, int k, phf_ph5 *tmp, phf_ph5_energy_scratch *scratch)
{
    phf_real e = (phf_real)HUGE_VAL;
    phf_status st = hermite_one(h, k, tmp);   /* made once before: cannot fail now */
    if (st == PHF_OK) st = phf_ph5_bending_energy_ws(tmp, PHF_R(1e-10), &e, NULL, scratch);
    if (st != PHF_OK && !phf_isfinite(e)) e = (phf_real)HUGE_VAL;
    return e;
}

/* phf_ph5_from_preimage cannot fail on this preimage from a start point
 * p0: w0 is not zero (in its own test, |w0|^2 > 0) and every number it
 * forms stays finite, as all components of w are below 1e150 in
 * magnitude (products below 1e300, sums of a few of them) and p0 below
 * 1e300.  Then the segment need not be built to know its status. */
static int preimage_safe(phf_vec2 p0, const phf_vec2 w[3])
{
    const phf_real lim = PHF_R(1e150);
    int i;
    if (!(phf_v2_dot(w[0], w[0]) > PHF_R(0.0))) return 0;
    if (!(phf_fabs(p0.x) < PHF_R(1e300)) || !(phf_fabs(p0.y) < PHF_R(1e300))) return 0;
    for (i = 0; i < 3; ++i)
        if (!(phf_fabs(w[i].x) < lim) || !(phf_fabs(w[i].y) < lim)) return 0;
    return 1;
}

/* preimage_safe for all four candidates, known without their roots: with
 * the components of w0 and w2 below 1e15 and |disc| <= |disc|_1 below
 * 1e30 for both pairs, |root| < 1e15 and w1 = (-3 (w0 + w2) +- root) / 4
 * has components below 2e15 (finite products in float too).  0 does not
 * mean unsafe, only "build the candidates to know". */
static int pairs_safe(const hermite_base *h, const phf_vec2 disc[2])
{
    const phf_real lim = PHF_R(1e15);
    return phf_v2_dot(h->w0, h->w0) > PHF_R(0.0) && phf_cx_l1(h->w0) < lim && phf_cx_l1(h->sq1) < lim
        && phf_cx_l1(disc[0]) < lim * lim && phf_cx_l1(disc[1]) < lim * lim
        && phf_fabs(h->p0.x) < PHF_R(1e300) && phf_fabs(h->p0.y) < PHF_R(1e300);
}

/* How far the computed total turning of a candidate of pair i (w2, disc)
 * can fall below the floor 2 dist(arg(conj(w0) w2), 2 pi Z), rad.  The
 * exact value is the sum over monotone pieces of the line factors'
 * rotations (turning_of_w); the pieces telescope to arg of L1(1) L2(1) =
 * (a - q)(q - c) = q w2 minus that of L1(0) L2(0) = q w0, exact at t = 0
 * but at t = 1 off by the rounding of the root q and of the two
 * subtractions: relative errors of a few units of 1e-16 times (|a| + |q| +
 * |c|) / |w2|, with |a|, |b|, |q| bounded by a few |w_i|.  1e-11 (1 + sum
 * |w_i|^2 / min(|w0|^2, |w2|^2)) is that with a factor of more than 100 to
 * spare, and still far below any gap that matters (the floors differ by
 * ~2 pi).  Here |w1|^2 is bounded without the root, for both candidates
 * of the pair: |w1|^2 <= (|3 (w0 + w2)| + |root|)^2 / 16 <= (9 |w0 +
 * w2|^2 + |disc|_1) / 8, |root|^2 = |disc|; a larger margin is a lower
 * floor, still true.  (Where turning_by_signs decides, its changes add up
 * to the same arg(conj(w0) w2) plus multiples of 2 pi, to a few ulps of
 * 2 pi: far inside the margin.)  +inf (no floor) on overflow. */
static phf_real turning_floor_margin(phf_vec2 w0, phf_vec2 w2, phf_vec2 disc)
{
    phf_vec2 s = phf_v2_add(w0, w2);
    phf_real n0 = phf_v2_dot(w0, w0), n2 = phf_v2_dot(w2, w2);
    phf_real sum = n0 + (PHF_R(9.0) * phf_v2_dot(s, s) + phf_cx_l1(disc)) * PHF_R(0.125) + n2;
    phf_real m = PHF_R(2e-11) * (PHF_R(1.0) + sum / phf_min(n0, n2));
    return m < (phf_real)HUGE_VAL ? m : (phf_real)HUGE_VAL;
}

/* Where pairs_safe cannot vouch for every candidate's build, all four are
 * built first (preimage_safe), so that the statuses stay those of
 * building all four: the first failure, else PHF_OK with both pairs'
 * roots taken (rooted) and w[] made. */
static phf_status build_if_unvouched(hermite_base *h, const phf_vec2 disc[2], phf_vec2 w[4][3], int rooted[2],
                                     phf_ph5 *tmp)
{
    int k;
    if (pairs_safe(h, disc)) return PHF_OK;
    for (k = 0; k < 4; ++k) {
        phf_status st;
        h->root[k / 2] = phf_cx_sqrt(disc[k / 2]);
        hermite_w(h, k, w[k]);
        if (!preimage_safe(h->p0, w[k]) && (st = hermite_one(h, k, tmp)) != PHF_OK) return st;
    }
    rooted[0] = rooted[1] = 1;
    return PHF_OK;
}

/* The rule on the candidates whose turning is known (in their fixed
 * order): the least turning, ties (close_rel) to the least bending energy
 * (made in *tmp, each at most once), then the first.  The winner's index. */
static int hermite_rule(const hermite_base *h, const phf_real turn[4], const int known[4], phf_ph5 *tmp,
                        phf_ph5_energy_scratch *scratch)
{
    phf_real ebest = PHF_R(-1.0);
    int k, best = -1;
    for (k = 0; k < 4; ++k) {
        if (!known[k]) continue;
        if (best < 0) {
            best = k;
        } else if (close_rel(turn[k], turn[best], PHF_R(1e-12))) {
            phf_real ek = energy_or_huge(h, k, tmp, scratch);
            if (ebest < PHF_R(0.0)) ebest = energy_or_huge(h, best, tmp, scratch);
            if (ek < ebest && !close_rel(ek, ebest, PHF_R(0.0))) { best = k; ebest = ek; }
        } else if (turn[k] < turn[best]) {
            best = k;
            ebest = PHF_R(-1.0);
        }
    }
    return best;
}

/* The least total turning, then the least bending energy, then the first
 * (phf_ph5_hermite), with as few exact turnings as that rule allows.
 *
 * A floor first: r' = w^2 turns by 2 (arg change of w), which is 2 arg(conj(w0)
 * w2) up to a multiple of 4 pi, so the total turning is at least twice the
 * distance of arg(conj(w0) w2) to the nearest multiple of 2 pi: one atan2
 * for the pair w2 = +sqrt(d1), and pi minus that for the pair w2 = -sqrt(d1)
 * (one pair turns by about the heading change, the other by about 2 pi
 * minus it).  Exact turnings are then computed for the pair of the lower
 * floor, then for the other pair unless its floor (its margin subtracted)
 * exceeds the least exact value m so far by more than 1e-8 m + 1e-10; a
 * pair so skipped never has its discriminant's root taken.  Why that
 * keeps the rule: such a candidate turns more than every candidate within
 * 5e-9 m + 5e-11 of the final m (the set L), and by more than the tie
 * tolerance.  In the sequential rule, the best after the step of the least
 * candidate stays in L (each step moves it by at most one tolerance, three
 * steps); a candidate outside L meeting a best in L is neither tied nor
 * smaller, so it is passed over; one that is the best when the first of L
 * arrives is replaced by it, untied, with no energy kept.  So the winner
 * is that of the rule run on L alone, and likewise on the computed
 * candidates (a superset of L) in their fixed order, whatever the order in
 * which they were computed.  Where pairs_safe cannot vouch for every
 * candidate's build, all four are built first (preimage_safe), so that the
 * statuses stay those of building all four.  Same bits as the exhaustive
 * rule. */
static phf_status hermite_pick(hermite_base *h, phf_ph5 *out, phf_ph5_energy_scratch *scratch)
{
    phf_ph5 tmp;
    phf_vec2 w[4][3], disc[2];
    phf_real turn[4], cut = -(phf_real)HUGE_VAL, least = (phf_real)HUGE_VAL;
    phf_real dist, d0, arg02 = PHF_R(0.0);
    int known[4] = { 0, 0, 0, 0 }, rooted[2] = { 0, 0 };
    int i, j, k, pass, lead;
    phf_status st;
    disc[0] = hermite_disc(h, 0);
    disc[1] = hermite_disc(h, 1);
    if ((st = build_if_unvouched(h, disc, w, rooted, &tmp)) != PHF_OK) return st;
    d0 = phf_atan2(phf_v2_cross(h->w0, h->sq1), phf_v2_dot(h->w0, h->sq1));   /* arg_of_ends of pair 0 */
    dist = phf_fabs(d0);
    /* The pair of the lower floor (pair 0 on a tie) first, measured
     * without a floor (skipping is optional, and it never turns less than
     * its own floor); the other pair's floor only when it is tested. */
    lead = dist > PHF_HALF_PI;
    for (pass = 0; pass < 2; ++pass) {
        i = lead != (pass == 1);
        if (pass == 1) {
            phf_real margin = turning_floor_margin(h->w0, hermite_w2(h, i), disc[i]);
            cut = margin < (phf_real)HUGE_VAL
                ? PHF_R(2.0) * (i == 0 ? dist : PHF_PI - dist) - margin : -(phf_real)HUGE_VAL;
        }
        for (j = 0; j < 2; ++j) {
            phf_real kn[3];
            k = 2 * i + j;
            /* least only falls, so a candidate skipped here stays beyond it */
            if (cut > least * (PHF_R(1.0) + PHF_R(1e-8)) + PHF_R(1e-10)) continue;
            if (!rooted[i]) { h->root[i] = phf_cx_sqrt(disc[i]); rooted[i] = 1; }
            hermite_w(h, k, w[k]);
            /* both of a pair share w0 and w2; j = 1 is skipped if j = 0 is */
            if (j == 0) arg02 = i == 0 ? d0 : arg_of_ends(w[k]);
            knum_of(w[k][0], w[k][1], w[k][2], kn);
            if (turning_of_w(w[k], kn, arg02, &turn[k]) != PHF_OK) turn[k] = (phf_real)HUGE_VAL;
            known[k] = 1;
            if (turn[k] < least) least = turn[k];
        }
    }
    return hermite_one(h, hermite_rule(h, turn, known, &tmp, scratch), out);
}

phf_status phf_ph5_hermite(phf_vec2 p0, phf_real theta0, phf_real m0,
                           phf_vec2 p1, phf_real theta1, phf_real m1, phf_ph5 *out)
{
    phf_ph5_energy_scratch scratch;   /* for ties only; the planner passes its own */
    return phf_ph5_hermite_ws(p0, theta0, m0, p1, theta1, m1, out, &scratch);
}

phf_status phf_ph5_hermite_ws(phf_vec2 p0, phf_real theta0, phf_real m0,
                              phf_vec2 p1, phf_real theta1, phf_real m1, phf_ph5 *out,
                              phf_ph5_energy_scratch *scratch)
{
    hermite_base h;
    phf_status st;
    if (!out || !scratch) return PHF_E_NULL;
    if ((st = hermite_setup(p0, theta0, m0, p1, theta1, m1, &h)) != PHF_OK) return st;
    return hermite_pick(&h, out, scratch);
}

phf_status phf_ph5_hermite_ends_ws(phf_vec2 p0, phf_real theta0, phf_real m0, const phf_vec2 end0[2],
                                   phf_vec2 p1, phf_real theta1, phf_real m1, const phf_vec2 end1[2],
                                   phf_ph5 *out, phf_ph5_energy_scratch *scratch)
{
    hermite_base h;
    phf_status st;
    if (!out || !scratch || !end0 || !end1) return PHF_E_NULL;
    if ((st = phf_ph5_ends_check(p0, theta0, m0, p1, theta1, m1)) != PHF_OK) return st;
    hermite_join(p0, end0, p1, end1, &h);
    return hermite_pick(&h, out, scratch);
}

/* ---- Total turning ------------------------------------------------------- */

/* The rotation of the line L(t) = alpha t + beta from t = ta to t = tb
 * (ta < tb) as the complex number z = conj(L(ta)) L(tb) (its argument is
 * the change of arg L, in (-pi, pi]: a line turns by less than pi about a
 * point off it).  *quarter gets the octant count of that change, in units
 * of pi/4: 0 (none), +-1 (below pi/2), +-3 (above), 4 (pi), its sign that
 * of -cross(alpha, beta), which fixes the sense of rotation of the whole
 * line and is more accurate than the sign of z.y when the line passes
 * close to the origin (a change near +-pi).  Returns -1 if L vanishes at
 * an end or exactly inside (a zero of w: a cusp). */
static int line_rotation(phf_vec2 alpha, phf_vec2 beta, phf_real ta, phf_real tb, phf_vec2 *z, int *quarter)
{
    phf_vec2 la = phf_v2_add(phf_v2_scale(alpha, ta), beta);
    phf_vec2 lb = phf_v2_add(phf_v2_scale(alpha, tb), beta);
    phf_real na = phf_v2_dot(la, la), nb = phf_v2_dot(lb, lb), aa = phf_v2_dot(alpha, alpha);
    phf_real cr = phf_v2_cross(alpha, beta);
    if (!(na > PHF_R(0.0)) && !(nb > PHF_R(0.0))) {
        *z = phf_v2(PHF_R(1.0), PHF_R(0.0));
        *quarter = 0;
        return 0;
    }
    if (!(na > PHF_R(0.0)) || !(nb > PHF_R(0.0))) return -1;
    /* Passing exactly through 0 inside (the line through the origin). */
    if (aa > PHF_R(0.0) && !(cr < PHF_R(0.0)) && !(cr > PHF_R(0.0))) {
        phf_real tz = -phf_v2_dot(alpha, beta) / aa;
        if (tz >= ta && tz <= tb) return -1;
    }
    z->x = phf_v2_dot(la, lb);
    z->y = phf_v2_cross(la, lb);
    /* z.y = (ta - tb) cr: the line turns clockwise where cr > 0. */
    if (cr < PHF_R(0.0)) *quarter = z->x < PHF_R(0.0) ? 3 : 1;
    else if (cr > PHF_R(0.0)) *quarter = z->x < PHF_R(0.0) ? -3 : -1;
    else *quarter = z->x < PHF_R(0.0) ? 4 : 0;
    return 0;
}

/* The change of arg of w = L1 L2 / q over a piece where it is monotone,
 * from one atan2: arg(z1 z2) is the sum d1 + d2 of the two lines' changes
 * modulo 2 pi, and |d1 + d2| < 2 pi.  Each di is within pi/4 of its octant
 * centre quarter_i pi/4, so the sum is within pi/2 of (quarter_1 +
 * quarter_2) pi/4, while the other representatives are 3 pi/2 or more
 * away: the one within pi of it is the change (rounding moves either by
 * far less than the pi/2 of slack).  arg_near picks that representative
 * of d (an angle modulo 2 pi) near the centre of quarters pi/4. */
static phf_real arg_near(phf_real d, int quarters)
{
    phf_real centre = (phf_real)quarters * (PHF_PI / PHF_R(4.0));
    if (d - centre > PHF_PI) d -= PHF_TWO_PI;
    else if (d - centre < -PHF_PI) d += PHF_TWO_PI;
    return d;
}

static phf_real product_arg_change(phf_vec2 z1, int q1, phf_vec2 z2, int q2)
{
    phf_vec2 z = phf_cx_mul(z1, z2);
    return arg_near(phf_atan2(z.y, z.x), q1 + q2);
}

/* Real roots of the Bernstein quadratic c[0..2] strictly inside (0, 1),
 * ascending; returns their number. */
static int quad_roots_unit(const phf_real c[3], phf_real r[2])
{
    phf_real a = c[0] - PHF_R(2.0) * c[1] + c[2], b = PHF_R(2.0) * (c[1] - c[0]), cc = c[0];
    phf_real cand[2], disc, q;
    int n = 0, m = 0, i;
    if (!(phf_fabs(a) > PHF_R(0.0))) {
        if (phf_fabs(b) > PHF_R(0.0)) cand[n++] = -cc / b;
    } else {
        disc = b * b - PHF_R(4.0) * a * cc;
        if (disc >= PHF_R(0.0)) {
            /* Divide only for a quotient that can fall in (0, 1): the same
             * signs and a smaller numerator (the rounded quotient is below
             * 1 only if the exact one is). */
            q = -PHF_R(0.5) * (b + (b < PHF_R(0.0) ? -phf_sqrt(disc) : phf_sqrt(disc)));
            if ((q > PHF_R(0.0)) == (a > PHF_R(0.0)) && phf_fabs(q) < phf_fabs(a)) cand[n++] = q / a;
            if ((cc > PHF_R(0.0)) == (q > PHF_R(0.0)) && phf_fabs(cc) < phf_fabs(q)) cand[n++] = cc / q;
        }
    }
    for (i = 0; i < n; ++i)
        if (cand[i] > PHF_R(0.0) && cand[i] < PHF_R(1.0)) r[m++] = cand[i];
    if (m == 2 && r[1] < r[0]) { phf_real tmp = r[0]; r[0] = r[1]; r[1] = tmp; }
    return m;
}

/* w = a t^2 + b t + c = (a t - q)(q t - c) / q, q the root of larger
 * modulus of q^2 + b q + a c = 0: two linear factors, no division. */
void phf_ph5_w_factor(const phf_vec2 w[3], phf_vec2 *a, phf_vec2 *q, phf_vec2 *c)
{
    phf_vec2 b, disc, sq, bp, bm;
    *c = w[0];
    b = phf_v2_scale(phf_v2_sub(w[1], w[0]), PHF_R(2.0));
    *a = phf_v2_add(phf_v2_sub(w[0], phf_v2_scale(w[1], PHF_R(2.0))), w[2]);
    disc = phf_v2_sub(phf_cx_mul(b, b), phf_v2_scale(phf_cx_mul(*a, *c), PHF_R(4.0)));
    sq = phf_cx_sqrt(disc);
    bp = phf_v2_add(b, sq);
    bm = phf_v2_sub(b, sq);
    *q = phf_v2_scale(phf_v2_dot(bp, bp) >= phf_v2_dot(bm, bm) ? bp : bm, PHF_R(-0.5));
}

/* The complex zeros of w (q / a and c / q, those that exist); returns how
 * many.  They are the poles of kappa: where sharp curvature peaks sit. */
int phf_ph5_w_zeros(const phf_vec2 w[3], phf_vec2 z[2])
{
    phf_vec2 a, q, c;
    phf_real aa, qq;
    int n = 0;
    phf_ph5_w_factor(w, &a, &q, &c);
    aa = phf_v2_dot(a, a);
    qq = phf_v2_dot(q, q);
    /* u / v = u conj(v) / |v|^2 */
    if (aa > PHF_R(0.0)) z[n++] = phf_v2_scale(phf_v2(q.x * a.x + q.y * a.y, q.y * a.x - q.x * a.y), PHF_R(1.0) / aa);
    if (qq > PHF_R(0.0)) z[n++] = phf_v2_scale(phf_v2(c.x * q.x + c.y * q.y, c.y * q.x - c.x * q.y), PHF_R(1.0) / qq);
    return n;
}

/* Is w within rounding of a zero inside [0, 1] (a cusp)?  With w = alpha
 * (t - z1)(t - z2), z = x + i y, N = |alpha|^2 (y1 |t - z2|^2 + y2 |t -
 * z1|^2): an exactly real zero of w (y1 = 0) in [0, 1] is a double root
 * of N there, so only where N's discriminant is within 1e-6 of zero
 * (relative) and its vertex in [0, 1] are w's zeros found; a zero within
 * 1e-9 (relative) of the real segment [0, 1] counts as a cusp.  Without
 * this test the branch logic (or the factors' octants) turns rounding
 * noise at an exact cusp into a finite turning.  Not complete (see
 * phf_ph5_total_turning's known limit): nearly double zeros near the axis
 * are placed only to eps / |z1 - z2|. */
static int near_cusp(const phf_vec2 w[3], const phf_real kn[3])
{
    phf_real a = kn[0] - PHF_R(2.0) * kn[1] + kn[2], b = PHF_R(2.0) * (kn[1] - kn[0]);
    phf_real ac4 = PHF_R(4.0) * a * kn[0], disc = b * b - ac4, tv;
    phf_vec2 z[2];
    int n, i;
    if (!(phf_fabs(a) > PHF_R(0.0)) || !(phf_fabs(disc) <= PHF_R(1e-6) * (b * b + phf_fabs(ac4)))) return 0;
    tv = -b / (PHF_R(2.0) * a);
    if (!(tv >= PHF_R(-1e-6) && tv <= PHF_R(1.0) + PHF_R(1e-6))) return 0;
    n = phf_ph5_w_zeros(w, z);
    for (i = 0; i < n; ++i)
        if (phf_fabs(z[i].y) <= PHF_R(1e-9) * (PHF_R(1.0) + phf_fabs(z[i].x)) &&
            z[i].x >= PHF_R(-1e-9) && z[i].x <= PHF_R(1.0) + PHF_R(1e-9))
            return 1;
    return 0;
}

/* The change of arg w over a piece on which N has the sign of nm, from d,
 * its value modulo 2 pi in (-pi, pi]: the change has the sign of N and
 * |change| < 2 pi (two line factors, each turning by less than pi), so it
 * is d or d -+ 2 pi, unless d is within 1e-6 of 0, where rounding could
 * tell 0 from 2 pi wrongly (then 0: use the factors' octants). */
static int signed_change(phf_real d, phf_real nm, phf_real *change)
{
    if (!(phf_fabs(d) > PHF_R(1e-6))) return 0;
    if (nm > PHF_R(0.0)) *change = d > PHF_R(0.0) ? d : d + PHF_TWO_PI;
    else *change = d < PHF_R(0.0) ? d : d - PHF_TWO_PI;
    return 1;
}

/* The total turning over the pieces between knots[0..nk-1] (0 and the
 * roots of N) and 1 with no factoring of w: each piece's change of arg w
 * from arg(conj(w(ta)) w(tb)) (the last one's from arg02 minus the
 * others') and the sign of N at its midpoint (signed_change).  Returns 0,
 * undecided, where w vanishes at an end, N at a midpoint is within
 * rounding of 0 (1e-12 of its coefficients: a double root, real data) or
 * a change is within 1e-6 of a multiple of 2 pi. */
static int turning_by_signs(const phf_vec2 w[3], const phf_real kn[3], const phf_real *knots, int nk,
                            phf_real arg02, phf_real *turning)
{
    phf_vec2 wa = w[0];
    phf_real part = PHF_R(0.0), sum = PHF_R(0.0);
    phf_real tiny = PHF_R(1e-12) * (phf_fabs(kn[0]) + phf_fabs(kn[1]) + phf_fabs(kn[2]));
    int i;
    if (!(phf_v2_dot(w[0], w[0]) > PHF_R(0.0)) || !(phf_v2_dot(w[2], w[2]) > PHF_R(0.0))) return 0;
    for (i = 0; i < nk; ++i) {
        phf_real tb = i + 1 < nk ? knots[i + 1] : PHF_R(1.0), d, change;
        phf_real nm = phf_ph5_bern_eval(kn, 2, PHF_R(0.5) * (knots[i] + tb));
        if (!(phf_fabs(nm) > tiny)) return 0;
        if (i + 1 < nk) {
            phf_vec2 wb = phf_ph5_w_eval(w, tb, NULL);
            d = phf_atan2(phf_v2_cross(wa, wb), phf_v2_dot(wa, wb));
            wa = wb;
        } else if (i > 0) {                   /* arg02 - sum, reduced to (-pi, pi] */
            d = arg02 - sum;
            d -= PHF_TWO_PI * phf_floor(d * (PHF_R(1.0) / PHF_TWO_PI) + PHF_R(0.5));
        } else {
            d = arg02;
        }
        if (!signed_change(d, nm, &change)) return 0;
        sum += change;
        part += phf_fabs(change);
    }
    *turning = PHF_R(2.0) * part;
    return 1;
}

/* The total turning of the preimage w with N = kn (Bernstein); arg02 =
 * atan2(cross(w0, w2), dot(w0, w2)).  The sum over monotone pieces of
 * |change of arg w|: turning_by_signs where it can decide, else with the
 * line factors of w (product_arg_change), the last piece's change taken
 * as the whole change T minus the others' (one atan2 fewer): T is arg02
 * plus the multiple of 2 pi that the factors' rotations over [0, 1] fix
 * (L1(0) L2(0) = q w0 and L1(1) L2(1) = q w2, so arg02 is T modulo 2 pi,
 * up to the rounding of q that turning_floor_margin allows for).  The
 * whole interval's rotations also make the checks of L vanishing at 1 or
 * inside (a line through 0). */
static phf_status turning_of_w(const phf_vec2 w[3], const phf_real kn[3], phf_real arg02, phf_real *turning)
{
    phf_vec2 a, c, q, z1, z2, nq, nc;
    phf_real knots[3], part = PHF_R(0.0), sum = PHF_R(0.0), whole;
    int nk, i, q1, q2;
    if (near_cusp(w, kn)) return PHF_E_DEGENERATE;
    knots[0] = PHF_R(0.0);
    nk = 1 + quad_roots_unit(kn, &knots[1]);
    if (turning_by_signs(w, kn, knots, nk, arg02, turning)) return PHF_OK;
    phf_ph5_w_factor(w, &a, &q, &c);
    nq = phf_v2_scale(q, PHF_R(-1.0));
    nc = phf_v2_scale(c, PHF_R(-1.0));
    if (line_rotation(a, nq, PHF_R(0.0), PHF_R(1.0), &z1, &q1) != 0
        || line_rotation(q, nc, PHF_R(0.0), PHF_R(1.0), &z2, &q2) != 0)
        return PHF_E_DEGENERATE;
    whole = arg_near(arg02, q1 + q2);
    for (i = 0; i + 1 < nk; ++i) {            /* every piece but the last */
        phf_real d;
        if (line_rotation(a, nq, knots[i], knots[i + 1], &z1, &q1) != 0
            || line_rotation(q, nc, knots[i], knots[i + 1], &z2, &q2) != 0)
            return PHF_E_DEGENERATE;
        d = product_arg_change(z1, q1, z2, q2);
        sum += d;
        part += phf_fabs(d);
    }
    *turning = PHF_R(2.0) * (part + phf_fabs(whole - sum));
    return PHF_OK;
}

phf_status phf_ph5_total_turning(const phf_ph5 *seg, phf_real *turning)
{
    phf_status st;
    if (!seg || !turning) return PHF_E_NULL;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    return turning_of_w(seg->w, seg->knum, arg_of_ends(seg->w), turning);
}
