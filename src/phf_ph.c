/* phf_ph.c -- planar quintic Pythagorean-hodograph curves (see phf_ph.h). */
#include <string.h>
#include "phf/phf_ph.h"
#include "phf_internal_complex.h"
#include "phf_internal_ph.h"
#include "phf_internal_bernstein.h"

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

/* ---- Bernstein polynomials ----------------------------------------------- */

/* Value at t of the degree-n (n <= 5) Bernstein polynomial c[0..n]. */
static phf_real bern_eval(const phf_real *c, int n, phf_real t)
{
    phf_real b[6];
    int i;
    for (i = 0; i <= n; ++i) b[i] = c[i];
    return phf_bern_casteljau(b, n, t, NULL);
}

/* Complex quadratic Bernstein polynomial w at t, and its derivative. */
static phf_vec2 w_eval(const phf_vec2 w[3], phf_real t, phf_vec2 *dw)
{
    phf_real u = PHF_R(1.0) - t;
    phf_vec2 a = phf_v2_add(phf_v2_scale(w[0], u), phf_v2_scale(w[1], t));
    phf_vec2 b = phf_v2_add(phf_v2_scale(w[1], u), phf_v2_scale(w[2], t));
    if (dw) *dw = phf_v2_scale(phf_v2_sub(b, a), PHF_R(2.0));
    return phf_v2_add(phf_v2_scale(a, u), phf_v2_scale(b, t));
}

static int v2_finite3(phf_vec2 a, phf_vec2 b, phf_vec2 c)
{
    return phf_v2_isfinite(a) && phf_v2_isfinite(b) && phf_v2_isfinite(c);
}

static int t_in_unit(phf_real t) { return t >= PHF_R(0.0) && t <= PHF_R(1.0); }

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
    if (!phf_v2_isfinite(p0) || !v2_finite3(w0, w1, w2)) return PHF_E_NONFINITE;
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
    phf_real turn[4], cut = -(phf_real)HUGE_VAL, ebest = PHF_R(-1.0), least = (phf_real)HUGE_VAL;
    phf_real dist, d0, arg02 = PHF_R(0.0);
    int known[4] = { 0, 0, 0, 0 }, rooted[2] = { 0, 0 };
    int i, j, k, pass, lead, best = -1;
    disc[0] = hermite_disc(h, 0);
    disc[1] = hermite_disc(h, 1);
    if (!pairs_safe(h, disc)) {
        for (k = 0; k < 4; ++k) {
            phf_status st;
            h->root[k / 2] = phf_cx_sqrt(disc[k / 2]);
            hermite_w(h, k, w[k]);
            if (!preimage_safe(h->p0, w[k]) && (st = hermite_one(h, k, &tmp)) != PHF_OK) return st;
        }
        rooted[0] = rooted[1] = 1;
    }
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
    for (k = 0; k < 4; ++k) {                 /* the rule, on the computed ones */
        if (!known[k]) continue;
        if (best < 0) {
            best = k;
        } else if (close_rel(turn[k], turn[best], PHF_R(1e-12))) {
            phf_real ek = energy_or_huge(h, k, &tmp, scratch);
            if (ebest < PHF_R(0.0)) ebest = energy_or_huge(h, best, &tmp, scratch);
            if (ek < ebest && !close_rel(ek, ebest, PHF_R(0.0))) { best = k; ebest = ek; }
        } else if (turn[k] < turn[best]) {
            best = k;
            ebest = PHF_R(-1.0);
        }
    }
    return hermite_one(h, best, out);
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

/* ---- Evaluation ---------------------------------------------------------- */

static phf_vec2 bezier5_point(const phf_vec2 p[6], phf_real t)
{
    phf_vec2 b[6];
    int i;
    for (i = 0; i < 6; ++i) b[i] = p[i];
    return phf_bezier_casteljau(b, 6, t, NULL, NULL);
}

/* Every number of a caller's segment finite (their consistency, all
 * derived from w, is trusted: phf_ph.h). */
static phf_status seg_check(const phf_ph5 *seg)
{
    int i;
    if (!v2_finite3(seg->w[0], seg->w[1], seg->w[2]) || !phf_isfinite(seg->length))
        return PHF_E_NONFINITE;
    for (i = 0; i < 6; ++i)
        if (!phf_v2_isfinite(seg->p[i]) || !phf_isfinite(seg->s[i])) return PHF_E_NONFINITE;
    for (i = 0; i < 5; ++i)
        if (!phf_isfinite(seg->sigma[i])) return PHF_E_NONFINITE;
    for (i = 0; i < 3; ++i)
        if (!phf_isfinite(seg->knum[i])) return PHF_E_NONFINITE;
    return PHF_OK;
}

/* What a fitness function samples: no arc length, no heading (no atan2);
 * the position and the tangent only when asked (else 0). */
static void frame_unchecked(const phf_ph5 *seg, phf_real t, int with_pos, int with_tangent, phf_ph5_frame *o,
                            phf_vec2 *w_out, phf_vec2 *dw_out)
{
    phf_vec2 dw, w = w_eval(seg->w, t, &dw);
    phf_vec2 ddw = phf_v2_scale(phf_v2_add(phf_v2_sub(seg->w[0], phf_v2_scale(seg->w[1], PHF_R(2.0))),
                                           seg->w[2]), PHF_R(2.0));
    phf_real sig = phf_v2_dot(w, w);
    o->pos = with_pos ? bezier5_point(seg->p, t) : phf_v2(PHF_R(0.0), PHF_R(0.0));
    o->sigma = sig;
    if (sig > PHF_R(0.0)) {
        phf_real n = phf_v2_cross(w, dw), dn = phf_v2_cross(w, ddw);
        phf_real dsig = PHF_R(2.0) * phf_v2_dot(w, dw);
        o->tangent = with_tangent ? phf_v2_scale(phf_cx_mul(w, w), PHF_R(1.0) / sig) : phf_v2(PHF_R(0.0), PHF_R(0.0));
        o->kappa = PHF_R(2.0) * n / (sig * sig);
        o->dkappa_ds = PHF_R(2.0) * (dn * sig - PHF_R(2.0) * n * dsig) / (sig * sig * sig * sig);
    } else {
        /* A cusp: r' ~ w'^2 (t - t*)^2, so the tangent's limit is along w'^2. */
        phf_vec2 lim = phf_cx_mul(dw, dw);
        phf_real nl = phf_v2_norm(lim);
        o->tangent = nl > PHF_R(0.0) ? phf_v2_scale(lim, PHF_R(1.0) / nl) : phf_v2(PHF_R(0.0), PHF_R(0.0));
        o->kappa = PHF_R(0.0);
        o->dkappa_ds = PHF_R(0.0);
    }
    *w_out = w;
    *dw_out = dw;
}

static void eval_unchecked(const phf_ph5 *seg, phf_real t, phf_ph5_point *o)
{
    phf_ph5_frame f;
    phf_vec2 w, dw;
    frame_unchecked(seg, t, 1, 1, &f, &w, &dw);
    o->t = t;
    o->s = bern_eval(seg->s, 5, t);
    o->pos = f.pos;
    o->d1 = phf_cx_mul(w, w);
    o->d2 = phf_v2_scale(phf_cx_mul(w, dw), PHF_R(2.0));
    o->sigma = f.sigma;
    o->tangent = f.tangent;
    if (f.sigma > PHF_R(0.0)) {
        o->heading = phf_atan2(o->d1.y, o->d1.x);
    } else {
        phf_vec2 lim = phf_cx_mul(dw, dw);
        o->heading = phf_atan2(lim.y, lim.x);
    }
    o->kappa = f.kappa;
    o->dkappa_ds = f.dkappa_ds;
}

phf_status phf_ph5_eval_frame(const phf_ph5 *seg, phf_real t, phf_ph5_frame *out)
{
    phf_vec2 w, dw;
    phf_status st;
    if (!seg || !out) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = seg_check(seg)) != PHF_OK) return st;
    if (!t_in_unit(t)) return PHF_E_BAD_ARG;
    frame_unchecked(seg, t, 1, 1, out, &w, &dw);
    return PHF_OK;
}

phf_status phf_ph5_eval(const phf_ph5 *seg, phf_real t, phf_ph5_point *out)
{
    phf_status st;
    if (!seg || !out) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = seg_check(seg)) != PHF_OK) return st;
    if (!t_in_unit(t)) return PHF_E_BAD_ARG;
    eval_unchecked(seg, t, out);
    return PHF_OK;
}

phf_status phf_ph5_position(const phf_ph5 *seg, phf_real t, phf_vec2 *pos)
{
    phf_status st;
    if (!seg || !pos) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = seg_check(seg)) != PHF_OK) return st;
    if (!t_in_unit(t)) return PHF_E_BAD_ARG;
    *pos = bezier5_point(seg->p, t);
    return phf_v2_isfinite(*pos) ? PHF_OK : PHF_E_NONFINITE;
}

phf_status phf_ph5_arc_length(const phf_ph5 *seg, phf_real t, phf_real *s)
{
    phf_status st;
    if (!seg || !s) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = seg_check(seg)) != PHF_OK) return st;
    if (!t_in_unit(t)) return PHF_E_BAD_ARG;
    *s = bern_eval(seg->s, 5, t);
    return PHF_OK;
}

#define PH_NEWTON_MAX_ITER 100

phf_status phf_ph5_param_at_length(const phf_ph5 *seg, phf_real s, phf_real *t)
{
    phf_real len, lo = PHF_R(0.0), hi = PHF_R(1.0), x, tol;
    phf_status st;
    int it;
    if (!seg || !t) return PHF_E_NULL;
    if (!phf_isfinite(s)) return PHF_E_NONFINITE;
    if ((st = seg_check(seg)) != PHF_OK) return st;
    len = seg->length;
    if (!(len > PHF_R(0.0))) return PHF_E_DEGENERATE;
    tol = PHF_R(1e-12) * len;
    if (s < -tol || s > len + tol) return PHF_E_BAD_ARG;
    if (!(s > PHF_R(0.0))) { *t = PHF_R(0.0); return PHF_OK; }
    if (!(s < len)) { *t = PHF_R(1.0); return PHF_OK; }
    x = s / len;
    for (it = 0; it < PH_NEWTON_MAX_ITER; ++it) {
        phf_real f = bern_eval(seg->s, 5, x) - s;
        phf_real d, xn;
        if (phf_fabs(f) <= tol) { *t = x; return PHF_OK; }
        if (f > PHF_R(0.0)) hi = x; else lo = x;
        d = bern_eval(seg->sigma, 4, x);
        xn = d > PHF_R(0.0) ? x - f / d : lo;
        if (!(xn > lo && xn < hi)) xn = PHF_R(0.5) * (lo + hi);
        if (phf_fabs(xn - x) <= PHF_R(1e-12)) { *t = xn; return PHF_OK; }
        x = xn;
    }
    *t = x;
    return PHF_E_NO_CONVERGENCE;
}

phf_status phf_ph5_eval_at_length(const phf_ph5 *seg, phf_real s, phf_ph5_point *out)
{
    phf_real t;
    phf_status st;
    if (!out) return PHF_E_NULL;
    st = phf_ph5_param_at_length(seg, s, &t);
    if (st != PHF_OK) return st;
    eval_unchecked(seg, t, out);
    return PHF_OK;
}

/* ---- Total turning ------------------------------------------------------- */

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
static void w_factor(const phf_vec2 w[3], phf_vec2 *a, phf_vec2 *q, phf_vec2 *c)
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
static int w_zeros(const phf_vec2 w[3], phf_vec2 z[2])
{
    phf_vec2 a, q, c;
    phf_real aa, qq;
    int n = 0;
    w_factor(w, &a, &q, &c);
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
    n = w_zeros(w, z);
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
        phf_real nm = bern_eval(kn, 2, PHF_R(0.5) * (knots[i] + tb));
        if (!(phf_fabs(nm) > tiny)) return 0;
        if (i + 1 < nk) {
            phf_vec2 wb = w_eval(w, tb, NULL);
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
    w_factor(w, &a, &q, &c);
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
    if ((st = seg_check(seg)) != PHF_OK) return st;
    return turning_of_w(seg->w, seg->knum, arg_of_ends(seg->w), turning);
}

/* ---- Bending energy: adaptive Gauss-Kronrod (7, 15) ------------------------ */

/* Nodes and weights on [-1, 1] (QUADPACK qk15): xgk[1,3,5,7] are the
 * Gauss nodes, wg their weights; xgk[7] = 0. */
static const phf_real gk_x[8] = {
    PHF_R(0.991455371120812639206854697526329), PHF_R(0.949107912342758524526189684047851),
    PHF_R(0.864864423359769072789712788640926), PHF_R(0.741531185599394439863864773280788),
    PHF_R(0.586087235467691130294144845693013), PHF_R(0.405845151377397166906606412076961),
    PHF_R(0.207784955007898467600689403773245), PHF_R(0.0) };
static const phf_real gk_wk[8] = {
    PHF_R(0.022935322010529224963732008058970), PHF_R(0.063092092629978553290700663189204),
    PHF_R(0.104790010322250183839876322541518), PHF_R(0.140653259715525918745189590510238),
    PHF_R(0.169004726639267902826583426598550), PHF_R(0.190350578064785409913256402421014),
    PHF_R(0.204432940075298892414161999234649), PHF_R(0.209482141084727828012999174891714) };
static const phf_real gk_wg[4] = {
    PHF_R(0.129484966168869693270611432679082), PHF_R(0.279705391489276667901467771423780),
    PHF_R(0.381830050505118944950369775488975), PHF_R(0.417959183673469387755102040816327) };

/* The preimage as Taylor expansions about base points t0, w(t0 + u) =
 * (a u + b) u + w(t0) with b = w'(t0), and N(t0 + u) = Im(conj(w) w') =
 * (n2 u + dn) u + n0 with n0 = Im(conj(w(t0)) b), dn = 2 Im(conj(w(t0)) a)
 * (exactly quadratic: the t^3 term Im(conj(a) a) vanishes).  gk15 takes
 * the base nearest the panel.  The bases: the ends, where w(t0) and b
 * are the data w0 or w2 and a difference of two, and the real part of
 * each zero of w inside (0, 1) near the axis, where w(t0) and b are
 * evaluated in compensated arithmetic (energy_base_inside).  So near a
 * zero of w, where |w| is tiny but a power form about a distant point
 * cancels to its last bits (N to a few per cent for a peak at an end
 * from a nearly double zero just outside it), the density keeps the
 * data's own relative accuracy.  mw, mb, ma, mn: majorants of |w(t0)|,
 * |b|, |a| (a's rounding included) and |n2|, for gk15's estimate of the
 * density's rounding. */
typedef struct energy_base {
    phf_vec2 w, b;
    phf_real t0, n0, dn, mw, mb;
} energy_base;
/* kn: N's Bernstein coefficients 2 Im(conj(w0) w1), Im(conj(w0) w2),
 * 2 Im(conj(w1) w2), each to 1 ulp (cross_exact). */
typedef struct energy_poly {
    phf_vec2 a;
    phf_real kn[3], n2, ma, mn;
    int nb;
    energy_base base[4];
} energy_poly;

static void energy_base_set(energy_base *e, phf_real t0, phf_vec2 w, phf_vec2 b, phf_real n0, phf_real dn)
{
    e->t0 = t0;
    e->w = w;
    e->b = b;
    e->n0 = n0;
    e->dn = dn;
    e->mw = phf_v2_norm(w);
    e->mb = phf_v2_norm(b);
}

/* Error-free transformations (Knuth's two-sum, Dekker's product with
 * Veltkamp's split; exact in round-to-nearest without fused operations). */
static void two_sum(phf_real a, phf_real b, phf_real *s, phf_real *e)
{
    phf_real bb;
    *s = a + b;
    bb = *s - a;
    *e = (a - (*s - bb)) + (b - bb);
}

static void two_prod(phf_real a, phf_real b, phf_real *p, phf_real *e)
{
    phf_real ca = PHF_R(134217729.0) * a, cb = PHF_R(134217729.0) * b;
    phf_real ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
    *p = a * b;
    *e = ((ah * bh - *p) + ah * bl + al * bh) + al * bl;
}

/* sum_i (h_i + l_i) m_i, compensated: the error is about 1 ulp of the
 * result plus ~n ulp^2 of sum |h_i m_i|. */
static phf_real dd_dot(const phf_real *h, const phf_real *l, const phf_real *m, int n)
{
    phf_real s = PHF_R(0.0), c = PHF_R(0.0), p, e, t;
    int i;
    for (i = 0; i < n; ++i) {
        two_prod(h[i], m[i], &p, &e);
        c += e + l[i] * m[i];
        two_sum(s, p, &s, &t);
        c += t;
    }
    return s + c;
}

/* Im(conj(p) q) to about 1 ulp: both products kept exactly. */
static phf_real cross_exact(phf_vec2 p, phf_vec2 q)
{
    phf_real a, ea, b, eb, s, es;
    two_prod(p.x, q.y, &a, &ea);
    two_prod(p.y, q.x, &b, &eb);
    two_sum(a, -b, &s, &es);
    return s + (es + (ea - eb));
}

/* A base at t0 ~ x in (0, 1) (rounded to a multiple of 2^-52, so that 1 -
 * t0 is exact): w(t0) = (1 - t0)^2 w0 + 2 t0 (1 - t0) w1 + t0^2 w2 and
 * w'(t0) = 2 ((w1 - w0)(1 - t0) + (w2 - w1) t0), with the products of
 * the basis and the differences of the data kept exactly; N(t0) and
 * N'(t0) from those (N relative to |w| |w'|: near a zero of w far better
 * than from kn, whose own rounding is relative to |kn|).  0 if not finite
 * (no base then). */
static int energy_base_inside(energy_base *e, phf_real x, const phf_vec2 w[3], phf_vec2 a)
{
    phf_real t0 = (x + PHF_R(1.0)) - PHF_R(1.0), s = PHF_R(1.0) - t0;
    phf_real h[3], l[3], m[3], dh[2], dl[2], st[2], v[4];
    phf_vec2 wt, bt;
    int k;
    two_prod(s, s, &h[0], &l[0]);
    two_prod(t0, s, &h[1], &l[1]);
    h[1] *= PHF_R(2.0); l[1] *= PHF_R(2.0);
    two_prod(t0, t0, &h[2], &l[2]);
    st[0] = s; st[1] = t0;
    for (k = 0; k < 2; ++k) {
        m[0] = k ? w[0].y : w[0].x; m[1] = k ? w[1].y : w[1].x; m[2] = k ? w[2].y : w[2].x;
        v[k] = dd_dot(h, l, m, 3);
        two_sum(m[1], -m[0], &dh[0], &dl[0]);
        two_sum(m[2], -m[1], &dh[1], &dl[1]);
        v[2 + k] = PHF_R(2.0) * dd_dot(dh, dl, st, 2);
    }
    for (k = 0; k < 4; ++k)
        if (!phf_isfinite(v[k])) return 0;
    wt = phf_v2(v[0], v[1]);
    bt = phf_v2(v[2], v[3]);
    energy_base_set(e, t0, wt, bt, phf_v2_cross(wt, bt), PHF_R(2.0) * phf_v2_cross(wt, a));
    return 1;
}

/* The expansions about 0, 1 and the zeros z (nz of them) inside (0, 1)
 * with |Im z| < 0.25 (farther, the power form about an end is well
 * conditioned). */
static energy_poly energy_poly_of(const phf_vec2 w[3], const phf_vec2 *z, int nz)
{
    energy_poly e;
    phf_real *kn = e.kn;
    int i;
    e.a = phf_v2_add(phf_v2_sub(w[0], phf_v2_scale(w[1], PHF_R(2.0))), w[2]);
    kn[0] = PHF_R(2.0) * cross_exact(w[0], w[1]);
    kn[1] = cross_exact(w[0], w[2]);
    kn[2] = PHF_R(2.0) * cross_exact(w[1], w[2]);
    energy_base_set(&e.base[0], PHF_R(0.0), w[0], phf_v2_scale(phf_v2_sub(w[1], w[0]), PHF_R(2.0)), kn[0],
                    PHF_R(2.0) * (kn[1] - kn[0]));
    energy_base_set(&e.base[1], PHF_R(1.0), w[2], phf_v2_scale(phf_v2_sub(w[2], w[1]), PHF_R(2.0)), kn[2],
                    PHF_R(2.0) * (kn[2] - kn[1]));
    e.nb = 2;
    for (i = 0; i < nz; ++i)
        if (z[i].x > PHF_R(0.0) && z[i].x < PHF_R(1.0) && phf_fabs(z[i].y) < PHF_R(0.25))
            e.nb += energy_base_inside(&e.base[e.nb], z[i].x, w, e.a);
    /* |a| and a's rounding (2 ulp of the terms' moduli, counted as 1 of
     * PH_GK_ROUND's); n2 = N'' / 2 and its */
    e.ma = phf_v2_norm(e.a) + PHF_R(0.5) * (e.base[0].mw + PHF_R(2.0) * phf_v2_norm(w[1]) + e.base[1].mw);
    e.n2 = (kn[0] - PHF_R(2.0) * kn[1]) + kn[2];
    e.mn = phf_fabs(e.n2) + PHF_R(0.5) * (phf_fabs(kn[0]) + PHF_R(2.0) * phf_fabs(kn[1]) + phf_fabs(kn[2]));
    return e;
}

/* sigma and 4 N^2 / sigma^3 (-1 if sigma = 0) at a node; adds 1 / sigma^3
 * to *inv and keeps the least sigma in *smin, for gk15's rounding bound. */
static inline phf_real density_of(phf_real vx, phf_real vy, phf_real n, phf_real wt, phf_real *inv, phf_real *smin)
{
    phf_real sig = vx * vx + vy * vy, r;
    if (!(sig > PHF_R(0.0))) return PHF_R(-1.0);
    r = PHF_R(1.0) / (sig * sig * sig);
    *inv += wt * r;
    if (sig < *smin) *smin = sig;
    return PHF_R(4.0) * n * n * r;
}

/* The rounding of a node's w and N relative to their majorants below:
 * PH_GK_ROUND = 4 eps (eps = 2^-52), a first-order estimate, not a worst
 * case (a and b are rounded by a few eps, the Horner step and the pair's
 * expansion add a few more, of random signs that seldom align; the
 * majorants, taken at the panel's far end, already exceed the terms).
 * With four times as much, random segments at rtol 1e-12 whose error was
 * ~4e-15 were refused.  PH_GK_ARITH = 16 eps of K15: the rule's own sums. */
#define PH_GK_ROUND PHF_R(4.0 * 2.220446049250313e-16)
#define PH_GK_ARITH PHF_R(16.0 * 2.220446049250313e-16)

/* K15 and |K15 - G7| on [lo, hi] plus a bound of K15's rounding; -1 if
 * sigma vanished at a node.  In the coordinate u = t - t0 of the nearer
 * end (exact: lo - 1 for lo >= 1/2), with centre c and half width h, the
 * nodes come in pairs c -+ d, so w and N are expanded there once: w(c -+
 * d) = (w(c) + a d^2) -+ w'(c) d and likewise N, the even part shared by
 * the pair (5 products a pair for w and N instead of 12).  sigma is still
 * |w|^2 from w itself.  The rounding bound: each node's w is off by at
 * most dw = PH_GK_ROUND of ma r^2 + mb r + mw (r = |c| + h, every term of
 * the expansion by its majorant), so sigma = |w|^2 by a relative es <=
 * 2 rho + rho^2 (rho = dw / sqrt(min sigma)) and sigma^-3 by 3 es / (1 -
 * es)^4; N by dn = PH_GK_ROUND of its majorant, so 4 N^2 by at most 4 (2 |N|
 * dn + dn^2), whose weighted sum over the nodes Cauchy-Schwarz bounds by
 * the sum S of the weighted 1 / sigma^3 and K15 alone.  Where rho > 1/16
 * (a zero of w nearer a node than the data resolve, inside [0, 1]) the
 * values mean nothing: the bound is +inf. */
static int gk15(const energy_poly *e, phf_real lo, phf_real hi, phf_real *k15, phf_real *err, phf_real *rnd)
{
    const energy_base *p = &e->base[lo + hi > PHF_R(1.0)];
    phf_real ul, uh, mid = PHF_R(0.5) * (lo + hi);
    int j;
    for (j = 2; j < e->nb; ++j)
        if (phf_fabs(mid - e->base[j].t0) < phf_fabs(mid - p->t0)) p = &e->base[j];
    ul = lo - p->t0;
    uh = hi - p->t0;
    phf_real c = PHF_R(0.5) * (ul + uh), h = PHF_R(0.5) * (uh - ul);
    phf_real wx = (e->a.x * c + p->b.x) * c + p->w.x, wy = (e->a.y * c + p->b.y) * c + p->w.y;
    phf_real dx = PHF_R(2.0) * e->a.x * c + p->b.x, dy = PHF_R(2.0) * e->a.y * c + p->b.y;
    phf_real n = (e->n2 * c + p->dn) * c + p->n0, dn = PHF_R(2.0) * e->n2 * c + p->dn;
    phf_real si = PHF_R(0.0), smin = HUGE_VAL;
    phf_real fc = density_of(wx, wy, n, gk_wk[7], &si, &smin);
    phf_real sk, sg, r, dw, dnn, rho, es, rs;
    if (fc < PHF_R(0.0)) return -1;
    sk = gk_wk[7] * fc;
    sg = gk_wg[3] * fc;
    for (j = 0; j < 7; ++j) {
        phf_real d = h * gk_x[j], d2 = d * d;
        phf_real ex = wx + e->a.x * d2, ey = wy + e->a.y * d2, en = n + e->n2 * d2;
        phf_real ox = dx * d, oy = dy * d, on = dn * d;
        phf_real f1 = density_of(ex - ox, ey - oy, en - on, gk_wk[j], &si, &smin);
        phf_real f2 = density_of(ex + ox, ey + oy, en + on, gk_wk[j], &si, &smin);
        if (f1 < PHF_R(0.0) || f2 < PHF_R(0.0)) return -1;
        sk += gk_wk[j] * (f1 + f2);
        if (j % 2 == 1) sg += gk_wg[j / 2] * (f1 + f2);
    }
    *k15 = sk * h;
    *err = phf_fabs((sk - sg) * h);
    r = phf_fabs(c) + h;
    dw = PH_GK_ROUND * ((e->ma * r + p->mb) * r + p->mw);
    dnn = PH_GK_ROUND * ((e->mn * r + phf_fabs(p->dn)) * r + phf_fabs(p->n0));
    rho = dw / phf_sqrt(smin);
    if (!(rho <= PHF_R(0.0625))) { *err = *rnd = (phf_real)HUGE_VAL; return 0; }
    es = (PHF_R(2.0) + rho) * rho;
    rs = PHF_R(3.0) * es / ((PHF_R(1.0) - es) * (PHF_R(1.0) - es) * (PHF_R(1.0) - es) * (PHF_R(1.0) - es));
    si *= h;
    *rnd = (PHF_R(1.0) + rs) * PHF_R(4.0) * dnn * (phf_sqrt(si * *k15) + dnn * si) + (rs + PH_GK_ARITH) * *k15;
    *err += *rnd;
    return 0;
}

#define PH_GK_MAX_INTERVALS PHF_PH5_ENERGY_PANELS
/* Grading towards a zero of w: breakpoints 3^k rho from its nearest point
 * of [0, 1], k >= 0, at most this many per side (3^19 > 1e9: panels down
 * to rho = 1e-9 wide from an interval of width 1). */
#define PH_GK_GRADE_STEPS 19
/* The finest grading: a zero nearer [0, 1] than this makes a peak no
 * panel would see (the quadrature's *err is then +inf). */
#define PH_GK_RHO_MIN PHF_R(1e-9)

/* Breakpoints in (0, 1) of a mesh graded geometrically towards each zero
 * z = x + i y of w near [0, 1]: for x inside, x +- |y| 3^k; for x outside,
 * from the nearer end p inwards, p -+ |z - p| 3^k (the peak of a zero
 * just outside sits at the end, as wide as its distance).  Every panel
 * but the central one x +- |y| (whose pole lies on its Bernstein ellipse
 * of ratio 1 + sqrt(2): refinement takes over there) then has its centre
 * at least its width from the pole, so that the pole is outside the
 * ellipse of ratio 2 + sqrt(3) of the panel and K15 converges there from
 * the start (a first panel from the
 * end: 1.1 widths at worst, ratio 2.2 + 2).  Ascending; returns the count
 * (at most 4 (PH_GK_GRADE_STEPS + 1)); *fine = 0 if a zero is nearer [0,
 * 1] than PH_GK_RHO_MIN or than 4 dz[i], a bound of its rounding. */
static int graded_breaks(const phf_vec2 *z, int nz, const phf_real *dz, phf_real *bp, int *fine)
{
    int n = 0, i, j, side, k;
    *fine = 1;
    for (i = 0; i < nz; ++i) {
        phf_real x = z[i].x, p = phf_min(phf_max(x, PHF_R(0.0)), PHF_R(1.0));
        phf_real rho = phf_v2_norm(phf_v2(x - p, z[i].y));
        if (!(rho < PHF_R(0.5))) continue;   /* far from [0, 1] (or not finite) */
        /* a zero not resolved to a quarter of its distance: the graded
         * panels may miss its peak */
        if (rho < PH_GK_RHO_MIN || !(dz[i] <= PHF_R(0.25) * rho)) *fine = 0;
        if (rho < PH_GK_RHO_MIN) rho = PH_GK_RHO_MIN;
        for (side = -1; side <= 1; side += 2) {
            phf_real d = rho;
            for (k = 0; k <= PH_GK_GRADE_STEPS; ++k, d *= PHF_R(3.0)) {
                phf_real t = p + (phf_real)side * d;
                if (!(t > PHF_R(0.0) && t < PHF_R(1.0))) break;
                bp[n++] = t;
            }
        }
    }
    /* Insertion sort (n <= 80), then drop near-duplicates (of nearly
     * double zeros; far below the finest panel). */
    for (i = 1; i < n; ++i) {
        phf_real v = bp[i];
        for (j = i - 1; j >= 0 && bp[j] > v; --j) bp[j + 1] = bp[j];
        bp[j + 1] = v;
    }
    for (i = 0, j = 0; i < n; ++i)
        if (j == 0 || bp[i] - bp[j - 1] > PHF_R(1e-12)) bp[j++] = bp[i];
    return j;
}

/* The distance of z from [0, 1]. */
static phf_real unit_dist(phf_vec2 z)
{
    phf_real p = phf_min(phf_max(z.x, PHF_R(0.0)), PHF_R(1.0));
    return phf_v2_norm(phf_v2(z.x - p, z.y));
}

/* How far rounding may have moved the zeros dz[i] of w = a (t - z1)(t - z2)
 * (w_zeros, energy_closed), by the discriminant b^2 - 4 a c, which is
 * off by del ~ 4 ulp of |b|^2 + 4 |a c| (4 |w1 - w0|^2 + 4 |a| |w0|): its
 * root |a| |z1 - z2| and q (w_factor) by at most dq = min(del / |root|,
 * sqrt(del)), the zero q / a of larger modulus by dq / |a|, the other, c
 * / q, by its own modulus times dq / |q|; a factor 2 to spare.  Nearly
 * double zeros are resolved only to ~ sqrt(ulp); a far zero does not
 * disturb the near one. */
static void zeros_moved(const phf_vec2 w[3], phf_vec2 a, const phf_vec2 z[2], phf_real dz[2])
{
    /* l1 norms above, max norms below: no square root but where the pair
     * is nearly double (min by the comparison) */
    phf_vec2 d = phf_v2_sub(w[1], w[0]), s = phf_v2_sub(z[0], z[1]);
    phf_real na = phf_cx_l1(a), ra = phf_max(phf_fabs(a.x), phf_fabs(a.y)), rs = ra * phf_max(phf_fabs(s.x), phf_fabs(s.y));
    phf_real del = PHF_R(32.0 * 2.220446049250313e-16) * (phf_cx_l1(d) * phf_cx_l1(d) + na * phf_cx_l1(w[0]));
    phf_real zm = ra * phf_max(phf_max(phf_fabs(z[0].x), phf_fabs(z[0].y)), phf_max(phf_fabs(z[1].x), phf_fabs(z[1].y)));
    /* dz_i = dq |z_i| / (|a| max |z|), dq = min(del / rs, sqrt(del)): one division */
    phf_real k = (del > rs * rs ? phf_sqrt(del) * rs : del) / (rs * zm);
    dz[0] = k * phf_cx_l1(z[0]);
    dz[1] = k * phf_cx_l1(z[1]);
}

/* The zeros of w that grade the panels (w_zeros), and dz, how far
 * rounding may have moved them (zeros_moved).  Where that is coarser than
 * a quarter of their distance from [0, 1] but the pair, spread included,
 * lies within a quarter of that distance of its mean -b / 2a (accurate:
 * no cancellation), the mean stands for both: one peak. */
static int grading_zeros(const phf_vec2 w[3], phf_vec2 z[2], phf_real dz[2])
{
    phf_vec2 a = phf_v2_add(phf_v2_sub(w[0], phf_v2_scale(w[1], PHF_R(2.0))), w[2]), d = phf_v2_sub(w[1], w[0]), m;
    phf_real aa = phf_v2_dot(a, a), r0, r1;
    int nz = w_zeros(w, z);
    dz[0] = dz[1] = PHF_R(0.0);
    if (nz < 2) return nz;
    zeros_moved(w, a, z, dz);
    r0 = unit_dist(z[0]);
    r1 = unit_dist(z[1]);
    if ((r0 >= PHF_R(0.5) || dz[0] <= PHF_R(0.25) * r0) && (r1 >= PHF_R(0.5) || dz[1] <= PHF_R(0.25) * r1)) return 2;
    m = phf_v2_scale(phf_v2(d.x * a.x + d.y * a.y, d.y * a.x - d.x * a.y), -PHF_R(1.0) / aa);   /* -d / a */
    if (!(phf_v2_norm(phf_v2_sub(z[0], z[1])) + dz[0] + dz[1] <= PHF_R(0.25) * unit_dist(m))) return 2;
    z[0] = m;
    dz[0] = PHF_R(0.0);
    return 1;
}

PHF_STATIC_ASSERT(sizeof(((phf_ph5_energy_scratch *)0)->bp) >= 4 * (PH_GK_GRADE_STEPS + 1) * sizeof(phf_real),
                  energy_scratch_holds_the_breakpoints);

phf_status phf_ph5_bending_energy(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err)
{
    phf_ph5_energy_scratch scratch;
    if (!seg || !energy) return PHF_E_NULL;
    return phf_ph5_bending_energy_ws(seg, rtol, energy, err, &scratch);
}

/* The energy functions' argument checks; *floor_e = 1e-8 / length: the
 * energy of a curvature 1e-4 / length held over the whole segment,
 * negligible, the absolute part of their tolerance (it stops the
 * refinement on straight lines whose energy is rounding noise). */
static phf_status energy_args(const phf_ph5 *seg, phf_real rtol, const phf_real *energy,
                              const phf_ph5_energy_scratch *scratch, phf_real *floor_e)
{
    phf_status st;
    if (!seg || !energy || !scratch) return PHF_E_NULL;
    if (!phf_isfinite(rtol)) return PHF_E_NONFINITE;
    if ((st = seg_check(seg)) != PHF_OK) return st;
    if (!(rtol >= PHF_R(1e-14) && rtol <= PHF_R(1e-2))) return PHF_E_BAD_ARG;
    *floor_e = seg->length > PHF_R(0.0) ? PHF_R(1e-8) / seg->length : PHF_R(0.0);
    return PHF_OK;
}

static phf_status quad_unit(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err,
                            phf_ph5_energy_scratch *scratch)
{
    phf_real *lo, *hi, *val, *er;
    phf_real total, etotal, floor_e, rnd, r2, dz[2], rtot = PHF_R(0.0);
    energy_poly ep;
    phf_vec2 z[2];
    phf_status st;
    int n, nb, i, nz, fine;
    if ((st = energy_args(seg, rtol, energy, scratch, &floor_e)) != PHF_OK) return st;
    lo = scratch->lo; hi = scratch->hi; val = scratch->val; er = scratch->er;
    nz = grading_zeros(seg->w, z, dz);
    ep = energy_poly_of(seg->w, z, nz);
    nb = graded_breaks(z, nz, dz, scratch->bp, &fine);
    for (n = 0; n <= nb; ++n) {
        lo[n] = n == 0 ? PHF_R(0.0) : scratch->bp[n - 1];
        hi[n] = n == nb ? PHF_R(1.0) : scratch->bp[n];
        if (gk15(&ep, lo[n], hi[n], &val[n], &er[n], &rnd) != 0) return PHF_E_DEGENERATE;
        rtot += rnd;
    }
    for (;;) {
        int worst = 0;
        phf_real mid;
        total = PHF_R(0.0); etotal = PHF_R(0.0);
        for (i = 0; i < n; ++i) {
            total += val[i];
            etotal += er[i];
            if (er[i] > er[worst]) worst = i;
        }
        if (!fine) etotal = (phf_real)HUGE_VAL;
        if (!phf_isfinite(total)) {   /* inf <= rtol inf would pass the test below */
            *energy = total;
            if (err) *err = (phf_real)HUGE_VAL;
            return PHF_E_NO_CONVERGENCE;
        }
        if (etotal <= rtol * (total + floor_e)) break;
        /* Halving does not shrink the rounding (a property of where the
         * panels are): where that of the first panels, or of the two
         * newest, alone exceeds the tolerance, stop. */
        if (n >= PH_GK_MAX_INTERVALS || !fine || !(rtot <= rtol * (total + floor_e))) {
            *energy = total;
            if (err) *err = etotal;
            return PHF_E_NO_CONVERGENCE;
        }
        /* Halve the interval with the largest error estimate. */
        mid = PHF_R(0.5) * (lo[worst] + hi[worst]);
        lo[n] = mid; hi[n] = hi[worst];
        hi[worst] = mid;
        if (gk15(&ep, lo[worst], hi[worst], &val[worst], &er[worst], &rnd) != 0
            || gk15(&ep, lo[n], hi[n], &val[n], &er[n], &r2) != 0)
            return PHF_E_DEGENERATE;
        rtot = rnd + r2;
        ++n;
    }
    *energy = total;
    if (err) *err = etotal;
    return PHF_OK;
}

/* ---- Bending energy: closed form ----------------------------------------- */

static phf_vec2 cx_inv(phf_vec2 z)
{
    phf_real d = PHF_R(1.0) / phf_v2_dot(z, z);   /* one division, not two */
    return phf_v2(z.x * d, -z.y * d);
}

/* Terms of the series for I_n below: at most PH_NEAR_MAXM + 1. */
#define PH_NEAR_MAXM 12

/* The least m <= PH_NEAR_MAXM with (m + 1)^2 rho^(m + 1) <= 2^-56 (the
 * tail of a series of ratio rho whose terms grow like m^2; 2^-56 of its
 * majorant, well inside the 128 ulp of it counted for rounding), else
 * PH_NEAR_MAXM + 1. */
static int near_terms(phf_real rho)
{
    phf_real pw = rho;
    int m;
    for (m = 0; m <= PH_NEAR_MAXM; ++m, pw *= rho)
        if ((phf_real)((m + 1) * (m + 1)) * pw <= PHF_R(1.387778780781445675e-17)) break;
    return m;
}

/* A digit beta + alpha s of the P-adic expansions below. */
typedef struct near_digit { phf_real b, a; } near_digit;

/* (p + q s)(r + u s) = (pr - y^2 qu) + (pu + qr) s + qu P: the digit (mod P)
 * and in *carry the coefficient of P; sg = 1 for the value, -1 for the
 * majorant (all terms added). */
static near_digit near_mul(near_digit x, near_digit y, phf_real yy, phf_real sg, phf_real *carry)
{
    near_digit z;
    z.b = x.b * y.b - sg * yy * x.a * y.a;
    z.a = x.b * y.a + x.a * y.b;
    if (carry) *carry = x.a * y.a;
    return z;
}

/* h0 + h1 P + h2 P^2 = H mod P^3 (the digits of the P-adic expansion of
 * H, see energy_near_axis), from O = D + P, D = (e0 - y^2) + e1 s:
 * with n = |D|^2 mod P = (e0 - y^2)^2 + y^2 e1^2 and t = e1^2 / n,
 * 1 / D = (d0 = ((e0 - y^2) - e1 s) / n) (1 + t P + t^2 P^2) and
 * 1 / O = 1/D - P / D^2 + P^2 / D^3 mod P^3, arithmetic in R[s] / (P^3)
 * (s^2 = P - y^2): no division by y, no truncation.  sg: 1 for the
 * values, -1 for their majorant (absolute values throughout). */
static void near_digits(phf_real e0, phf_real e1, phf_real yy, phf_real cy, phf_real cx, phf_real cz,
                        phf_real sg, near_digit h[3])
{
    phf_real ar = e0 - yy, nn = ar * ar + yy * e1 * e1, t = e1 * e1 / nn, k2;
    near_digit d0, s0, c0, q0, q1, q2, w0, w1;
    if (sg < PHF_R(0.0)) ar = phf_fabs(ar);
    d0.b = ar / nn; d0.a = (sg < PHF_R(0.0) ? phf_fabs(e1) : -e1) / nn;
    /* 1/D^2 mod P^2 = d0^2 (1 + 2 t P): s0 + (carry + 2 t s0) P */
    s0 = near_mul(d0, d0, yy, sg, &k2);
    /* 1/D^3 mod P */
    c0 = near_mul(s0, d0, yy, sg, NULL);
    /* 1/O: q0 = d0, q1 = t d0 - (1/D^2)_0, q2 = t^2 d0 - (1/D^2)_1 + (1/D^3)_0 */
    q0 = d0;
    q1.b = t * d0.b - sg * s0.b; q1.a = t * d0.a - sg * s0.a;
    w1.b = k2 + PHF_R(2.0) * t * s0.b; w1.a = PHF_R(2.0) * t * s0.a;   /* (1/D^2)_1 */
    q2.b = t * t * d0.b - sg * w1.b + c0.b; q2.a = t * t * d0.a - sg * w1.a + c0.a;
    /* 1/O^2 mod P^2 = 1/D^2 - 2 P / D^3: w0 + (w1 - 2 c0) P; 1/O^3 mod P = c0 */
    w0 = s0;
    w1.b -= sg * PHF_R(2.0) * c0.b; w1.a -= sg * PHF_R(2.0) * c0.a;
    /* H = cx / O + cy P / O^2 + cz P^2 / O^3 */
    h[0].b = cx * q0.b; h[0].a = cx * q0.a;
    h[1].b = cx * q1.b + cy * w0.b; h[1].a = cx * q1.a + cy * w0.a;
    h[2].b = cx * q2.b + cy * w1.b + cz * c0.b; h[2].a = cx * q2.a + cy * w1.a + cz * c0.a;
}

/* The part of the energy from the poles z = x + i y and conj z of a zero
 * near the real axis outside [0, 1] (y^2 <= 0.01 d^2, d the distance of
 * x from [0, 1]), where the partial fractions of energy_closed cancel
 * (its terms ~ 1/y^3, the part ~ y^2 / d^5).  With P = |t - z|^2 =
 * s^2 + y^2 (s = t - x) and O = |t - o|^2 (o the other zero), N = sigma
 * (y / P + Im o / O), so the density is H / P^3 with H = 4 / |a|^2
 * (y^2 / O + 2 y Im o P / O^2 + Im o^2 P^2 / O^3), regular at z.  The
 * principal part at the pair is h0 / P^3 + h1 / P^2 + h2 / P, h_k =
 * beta_k + alpha_k s the digits of H mod P^3 (near_digits); its integral
 * needs K_n = int s / P^n (elementary) and I_n = int 1 / P^n, a series in
 * y^2 / (t - x)^2 <= y^2 / d^2 of J_p = int (t - x)^-p, whose terms all
 * have one sign; alpha_2 K_1 = alpha_2 ln(P(1) / P(0)) / 2 is left to
 * energy_closed, which joins the two pairs' logarithms (*al = alpha_2,
 * *ala its majorant, *lr = P(1) / P(0)).  Every step is also done on
 * absolute values: *sa gets that majorant.  -1 if not applicable. */
static int energy_near_axis(phf_vec2 z, phf_vec2 o, phf_real c, phf_real *e, phf_real *sa,
                            phf_real *al, phf_real *ala, phf_real *lr)
{
    phf_real yp[PH_NEAR_MAXM + 2], jp[2 * PH_NEAR_MAXM + 7];
    phf_real x = z.x, y = z.y, yy = y * y, d = phf_max(-x, x - PHF_R(1.0)), del = x - o.x;
    phf_real e0 = del * del + o.y * o.y, e1 = PHF_R(2.0) * del, g0, g1, sp, gp, p0, p1;
    phf_real cx = c * yy, cy = PHF_R(2.0) * c * y * o.y, cz = c * o.y * o.y;
    phf_real in[4] = { 0 }, ina[4] = { 0 }, kn[4], kna[4], tot = PHF_R(0.0), tota = PHF_R(0.0);
    near_digit h[3], ha[3];
    int mi, n, i, m, k;
    if (!(d > PHF_R(0.0)) || !(e0 > PHF_R(0.0)) || !(yy <= PHF_R(0.01) * d * d)) return -1;
    mi = near_terms(yy / (d * d));
    if (mi > PH_NEAR_MAXM) return -1;
    for (i = 0, yp[0] = PHF_R(1.0); i < mi; ++i) yp[i + 1] = yp[i] * yy;
    near_digits(e0, e1, yy, cy, cx, cz, PHF_R(1.0), h);
    near_digits(e0, e1, yy, phf_fabs(cy), cx, cz, -PHF_R(1.0), ha);
    /* J_p = g0 g1 S_p / (p - 1), S_p = sum_i g0^i g1^(p - 2 - i) */
    g0 = -PHF_R(1.0) / x; g1 = PHF_R(1.0) / (PHF_R(1.0) - x);
    sp = PHF_R(1.0); gp = PHF_R(1.0);   /* S_2, g0^0 */
    for (i = 2; i <= 6 + 2 * mi; ++i) {
        jp[i] = g0 * g1 * sp / (phf_real)(i - 1);
        gp *= g0;
        sp = gp + g1 * sp;
    }
    /* I_n = sum_m C(n + m - 1, m) (-y^2)^m J_(2n + 2m) */
    for (n = 1; n <= 3; ++n)
        for (m = 0; m <= mi; ++m) {
            phf_real cb = (n == 1 ? PHF_R(1.0) : n == 2 ? (phf_real)(m + 1) : PHF_R(0.5) * (phf_real)((m + 1) * (m + 2)))
                          * yp[m] * jp[2 * n + 2 * m];
            in[n] += m % 2 ? -cb : cb;
            ina[n] += phf_fabs(cb);
        }
    p1 = (PHF_R(1.0) - x) * (PHF_R(1.0) - x) + yy;
    p0 = x * x + yy;
    *lr = p1 / p0;
    p0 = PHF_R(1.0) / p0; p1 = PHF_R(1.0) / p1;
    kn[2] = PHF_R(0.5) * (p0 - p1); kna[2] = PHF_R(0.5) * (p0 + p1);
    kn[3] = PHF_R(0.25) * (p0 * p0 - p1 * p1); kna[3] = PHF_R(0.25) * (p0 * p0 + p1 * p1);
    for (k = 0; k < 2; ++k) {
        tot += h[k].b * in[3 - k] + h[k].a * kn[3 - k];
        tota += ha[k].b * ina[3 - k] + ha[k].a * kna[3 - k];
    }
    *e = tot + h[2].b * in[1];
    *sa = tota + ha[2].b * ina[1];
    *al = h[2].a;      /* alpha_2 K_1 = alpha_2 ln(P(1) / P(0)) / 2 is the caller's */
    *ala = ha[2].a;
    return 0;
}

/* The closed form's error bound per unit of the moduli sum: 16 ulp.  4
 * sufficed over the 39 000 segments of the paper plans of poses 1 and 4
 * (the error at most 0.38 of it), but nearly linear preimages reached
 * 1.43 times it (4 of 396 000 random ones, found in review); 16 leave a
 * factor of 2.8 over the worst seen.  tests/test_ph.c checks it against
 * the quadrature, those preimages included. */
#define PH_CLOSED_ERR PHF_R(16.0 * 2.220446049250313e-16)

/* With w = a (t - z1)(t - z2), the density on the real line is the rational
 * function 4 N^2 / sigma^3 = -(w' wb - w wb')^2 / (w wb)^3, wb(t) =
 * conj(a) (t - conj z1)(t - conj z2), with triple poles at z1, z2 and their
 * conjugates.  Its Laurent coefficients at p = z1 (o = z2), from w = (t - p)
 * a (t - o) and Taylor expansion of the rest to second order, come out in
 * the reciprocal distances A = 1/(p - o), u = 1/(p - conj p), v = 1/(p -
 * conj o) alone (k = A u v / |a|^2):
 *     c3 = -k,  c2 = -(A - 3 (u + v)) k,
 *     c1 = (2 A^2 + A (u + v) - 6 (u^2 + v^2) - 7 u v) k,
 * so no polynomial is evaluated at a complex point and the coefficients
 * keep full relative accuracy.  Over [0, 1] the pole gives
 *     -c3/2 (r1^2 - r0^2) - c2 (r1 - r0) + c1 Log((p - 1) / p),
 * r0 = -1/p, r1 = 1/(1 - p) (r1 - r0 = 1/(p (1 - p)), r1 + r0 = (2p - 1)
 * (r1 - r0)); the Log is continuous along [0, 1] because -p and 1 - p lie
 * in the same half plane.  The energy is twice the real part of the sum
 * over z1, z2; as the residues sum to zero, the logarithms of |(p - 1)/p|
 * combine into one.  Writes the energy and the sum of the absolute values
 * of its real terms (their rounding bounds the error; the result cancels
 * where they are large: poles near the real axis outside [0, 1], nearly
 * equal zeros, nearly straight curves).  -1 where it does not apply: w
 * not quadratic, a real zero (a cusp or an exactly straight piece) or one
 * much nearer the real axis than [0, 1] (below), or a non-finite value. */
static int energy_closed(const phf_vec2 w[3], int all_near, phf_real *energy, phf_real *sum_abs)
{
    phf_vec2 a, q, c, z[2], A, v;
    phf_real aa, ia, qq, total = PHF_R(0.0), sa = PHF_R(0.0), kap[2], kapa[2], lq[2], lg, tlog, ne[2], nsa[2], dz[2];
    int i, near[2];
    w_factor(w, &a, &q, &c);
    aa = phf_v2_dot(a, a);
    qq = phf_v2_dot(q, q);
    if (!(aa > PHF_R(0.0)) || !(qq > PHF_R(0.0))) return -1;
    ia = PHF_R(1.0) / aa;
    /* the zeros as in w_zeros: q / a and c / q */
    z[0] = phf_v2_scale(phf_v2(q.x * a.x + q.y * a.y, q.y * a.x - q.x * a.y), ia);
    z[1] = phf_v2_scale(phf_v2(c.x * q.x + c.y * q.y, c.y * q.x - c.x * q.y), PHF_R(1.0) / qq);
    /* A zero much nearer the real axis than [0, 1] (|y| < 0.01 (|y| +
     * dist(x, [0, 1]))): the terms below then cancel beyond what the bound
     * accepts (paper pose 4: 4121 of 4127 such segments refused), so its
     * pair goes to energy_near_axis, or, where that does not apply, the
     * quadrature is taken at once. */
    for (i = 0; i < 2; ++i) {
        phf_real y = phf_fabs(z[i].y), dx = phf_max(phf_max(-z[i].x, z[i].x - PHF_R(1.0)), PHF_R(0.0));
        near[i] = (all_near || !(y >= PHF_R(0.01) * (y + dx)))
                  && energy_near_axis(z[i], z[1 - i], PHF_R(4.0) * ia, &ne[i], &nsa[i], &kap[i], &kapa[i], &lq[i]) == 0;
        if (!near[i] && !(y >= PHF_R(0.01) * (y + dx))) return -1;
    }
    /* The second pole's reciprocal distances are the first's: 1 / (z1 -
     * z0) = -A, 1 / (z1 - conj z0) = -conj v (cx_inv commutes with the
     * exact negation and conjugation; bit for bit up to the sign of a zero
     * component, which no result depends on).  Made even where both poles
     * are near the axis (and neither uses them): two inversions fewer
     * wherever a pole is far. */
    A = cx_inv(phf_v2_sub(z[0], z[1]));
    v = cx_inv(phf_v2(z[0].x - z[1].x, z[0].y + z[1].y));
    for (i = 0; i < 2; ++i, A = phf_v2(-A.x, -A.y), v.x = -v.x) {
        phf_vec2 p = z[i], u, uv, k, s, c2, c1, r, rs, pq;
        phf_real t3, t2, th, nA, ns, nu, nv, nk, nr, mu, pp, nc1;
        if (near[i]) continue;
        if (!(phf_fabs(p.y) > PHF_R(0.0))) return -1;
        mu = PHF_R(-0.5) / p.y;                     /* u = i mu: its products by hand */
        u = phf_v2(PHF_R(0.0), mu);
        uv = phf_v2(-mu * v.y, mu * v.x);
        k = phf_v2_scale(phf_cx_mul(A, uv), ia);
        s = phf_v2(v.x, v.y + mu);
        c2 = phf_cx_mul(phf_v2_sub(A, phf_v2_scale(s, PHF_R(3.0))), k);      /* -c2 */
        c1 = phf_v2_add(phf_v2_scale(phf_cx_mul(A, A), PHF_R(2.0)), phf_cx_mul(A, s));
        c1 = phf_v2_sub(c1, phf_v2_scale(phf_v2_sub(phf_cx_mul(v, v), phf_v2(mu * mu, PHF_R(0.0))), PHF_R(6.0)));
        c1 = phf_cx_mul(phf_v2_sub(c1, phf_v2_scale(uv, PHF_R(7.0))), k);
        pq = phf_cx_mul(phf_v2(p.x - PHF_R(1.0), p.y), phf_v2(p.x, -p.y)); /* (p - 1) conj p */
        pp = phf_v2_dot(pq, pq);                   /* |p (1 - p)|^2 as well */
        r = phf_cx_mul(phf_v2(p.x, -p.y), phf_v2(PHF_R(1.0) - p.x, p.y));  /* 1 / (p (1 - p)) */
        r = phf_v2_scale(r, PHF_R(1.0) / pp);
        rs = phf_cx_mul(phf_v2(PHF_R(2.0) * p.x - PHF_R(1.0), PHF_R(2.0) * p.y), r);
        t3 = PHF_R(0.5) * phf_cx_mul(k, phf_cx_mul(r, rs)).x;                /* -c3/2 = k/2 */
        t2 = phf_cx_mul(c2, r).x;
        th = phf_atan2(pq.y, pq.x);
        total += t3 + t2 - c1.y * th;
        /* The rounding of each term is relative to the moduli of the
         * complex numbers it is made of, not to its real part (a large
         * product may have a small real part): |.|_1 bounds of those. */
        nA = phf_cx_l1(A); ns = phf_cx_l1(s); nu = phf_cx_l1(u); nv = phf_cx_l1(v); nk = phf_cx_l1(k); nr = phf_cx_l1(r);
        nc1 = nk * (PHF_R(2.0) * nA * nA + nA * ns + PHF_R(6.0) * (nu * nu + nv * nv) + PHF_R(7.0) * nu * nv);
        sa += nk * nr * (PHF_R(0.5) * phf_cx_l1(rs) + nA + PHF_R(3.0) * ns) + nc1 * phf_fabs(th);
        kap[i] = PHF_R(2.0) * c1.x;        /* the pair's coefficient of s / P */
        kapa[i] = PHF_R(2.0) * nc1;
        lq[i] = pp / (phf_v2_dot(p, p) * phf_v2_dot(p, p));   /* |(p - 1)/p|^2 */
    }
    /* The coefficients kap of s / P of the two pairs (2 Re c1 from the
     * partial fractions, alpha_2 from energy_near_axis) cancel, as the
     * density decays like t^-8: kap0 ln r0 / 2 + kap1 ln r1 / 2 with r =
     * P(1) / P(0) = |(p - 1) / p|^2 is one logarithm.  Its bound: the
     * coefficients' moduli (a near pair's majorant counting 8 times, as
     * below) times |ln| plus r's own rounding. */
    lg = phf_log(lq[0] / lq[1]);
    tlog = PHF_R(0.25) * (kap[0] - kap[1]) * lg;
    *energy = PHF_R(2.0) * total + tlog;
    /* The zeros themselves carry rounding errors of a few ulp of |z| + 1
     * in their imaginary parts, to which a pole close to [0, 1] makes the
     * energy (~ 1/|y|^5) sensitive: that term, with a factor to spare.  A
     * pair near the axis outside [0, 1] is as sensitive, relatively, as
     * its y (N has the term y / P: a nearly linear preimage's near zero
     * showed 1 / d too little).  The pair's majorant counts 128 ulp (8 x
     * 16: the series' chains of products and sums are a few dozen
     * operations deep). */
    sa = PHF_R(2.0) * sa;
    for (i = 0; i < 2; ++i)
        if (near[i]) { *energy += ne[i]; sa += PHF_R(8.0) * nsa[i]; kapa[i] *= PHF_R(8.0); }
    sa += PHF_R(0.25) * (kapa[0] + kapa[1]) * (phf_fabs(lg) + PHF_R(1.0));
    /* Nearly double zeros are much worse: rounding moves them by up to dz
     * (zeros_moved), the energy by ~5 dz / |y| of itself (dz has a factor
     * 8 over a first-order estimate, so 1 here; counted in units of the
     * 16 ulp of PH_CLOSED_ERR).  Without it, a pair 1.9e-6 apart at 1.4e-5
     * from the axis (tests/test_ph.c) had a bound 10x too small. */
    zeros_moved(w, a, z, dz);
    for (i = 0; i < 2; ++i)
        sa += phf_fabs(*energy) * (PHF_R(64.0) * (PHF_R(1.0) + phf_cx_l1(z[i])) + dz[i] / PH_CLOSED_ERR) / phf_fabs(z[i].y);
    *sum_abs = sa;
    return phf_isfinite(*energy) && phf_isfinite(*sum_abs) ? 0 : -1;
}

/* The closed form is used only where its bound is within this relative
 * accuracy (and within rtol); elsewhere the quadrature below.  1e-7: the
 * bound is truthful below 1e-6 (tests/test_ph.c), and 1e-9 sent 5 % more
 * of paper pose 1's segments to the quadrature for no gain at the
 * planner's rtol 1e-5. */
#define PH_CLOSED_RTOL PHF_R(1e-7)

/* energy_closed with the series only where the partial fractions are sure
 * to cancel; if its bound then exceeds tol (E + floor_e), once more with
 * the series for every pair that admits it (it costs more than the
 * partial fractions, and most pairs it admits do not need it).  The
 * smaller bound wins. */
static int energy_closed_best(const phf_vec2 w[3], phf_real tol, phf_real floor_e, phf_real *e, phf_real *sa)
{
    phf_real e2, sa2;
    int r = energy_closed(w, 0, e, sa);
    if (r == 0 && *e >= PHF_R(0.0) && PH_CLOSED_ERR * *sa <= tol * (*e + floor_e)) return 0;
    if (energy_closed(w, 1, &e2, &sa2) != 0 || (r == 0 && !(sa2 < *sa))) return r;
    *e = e2;
    *sa = sa2;
    return 0;
}

static phf_status closed_unit(const phf_ph5 *seg, phf_real *energy, phf_real *err)
{
    phf_real e, sa;
    if (!seg || !energy || !err) return PHF_E_NULL;
    if (!v2_finite3(seg->w[0], seg->w[1], seg->w[2])) return PHF_E_NONFINITE;
    if (energy_closed_best(seg->w, PH_CLOSED_RTOL, seg->length > PHF_R(0.0) ? PHF_R(1e-8) / seg->length : PHF_R(0.0),
                           &e, &sa) != 0)
        return PHF_E_DEGENERATE;
    *energy = e;
    *err = PH_CLOSED_ERR * sa;
    return PHF_OK;
}

/* The closed form where its error bound is small enough, else the
 * adaptive quadrature. */
static phf_status energy_unit(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err,
                              phf_ph5_energy_scratch *scratch)
{
    phf_real e, sa, floor_e, tol;
    phf_status st;
    if ((st = energy_args(seg, rtol, energy, scratch, &floor_e)) != PHF_OK) return st;
    tol = phf_min(rtol, PH_CLOSED_RTOL);
    if (energy_closed_best(seg->w, tol, floor_e, &e, &sa) == 0 && e >= PHF_R(0.0)
        && PH_CLOSED_ERR * sa <= tol * (e + floor_e)) {
        *energy = e;
        if (err) *err = PH_CLOSED_ERR * sa;
        return PHF_OK;
    }
    return quad_unit(seg, rtol, energy, err, scratch);
}

/* E(c w) = E(w) / c^2 (the curve scales by c^2, its curvature by 1 / c^2):
 * a preimage far from unit size (a component beyond 2^64 or all below
 * 2^-64) is scaled by a power of two (exact) into that range before either
 * method, whose powers of |w|^2 would otherwise overflow or underflow;
 * *back = c^2 multiplies the result.  Returns seg or tmp. */
static const phf_ph5 *energy_unit_scale(const phf_ph5 *seg, phf_ph5 *tmp, phf_real *back)
{
    const phf_real big = PHF_R(0x1p64), small = PHF_R(0x1p-64);
    phf_real m = PHF_R(0.0), c = PHF_R(1.0), c2;
    int i;
    *back = PHF_R(1.0);
    for (i = 0; i < 3; ++i) m = phf_max(m, phf_max(phf_fabs(seg->w[i].x), phf_fabs(seg->w[i].y)));
    if (m >= small && m <= big) return seg;   /* nearly always */
    /* zero, non-finite data: left to the argument checks */
    if (!(m > PHF_R(0.0)) || !(m < (phf_real)HUGE_VAL) || !v2_finite3(seg->w[0], seg->w[1], seg->w[2])
        || !phf_isfinite(seg->length))
        return seg;
    for (i = 0; i < 20 && m * c > big; ++i) c *= small;   /* bounded: 2^1024 / 2^64 < 2^(64 * 20) */
    for (i = 0; i < 20 && m * c < small; ++i) c *= big;
    c2 = c * c;
    *tmp = *seg;
    for (i = 0; i < 3; ++i) tmp->w[i] = phf_v2_scale(seg->w[i], c);
    /* p is not read by the energy: left as it is (scaled, it could overflow
     * where the segment is tiny and far out, and fail seg_check). */
    for (i = 0; i < 6; ++i) tmp->s[i] = seg->s[i] * c2;
    for (i = 0; i < 5; ++i) tmp->sigma[i] = seg->sigma[i] * c2;
    for (i = 0; i < 3; ++i) tmp->knum[i] = seg->knum[i] * c2;
    tmp->length = seg->length * c2;
    *back = c2;
    return tmp;
}

/* The result of an energy method on the scaled segment, scaled back. */
static phf_status energy_back(phf_status st, phf_real back, phf_real *energy, phf_real *err)
{
    if (energy) *energy *= back;
    if (err) *err *= back;
    return st;
}

phf_status phf_ph5_bending_energy_ws(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err,
                                     phf_ph5_energy_scratch *scratch)
{
    phf_real back;
    if (!seg || !energy || !scratch) return PHF_E_NULL;
    seg = energy_unit_scale(seg, &scratch->scaled, &back);
    return energy_back(energy_unit(seg, rtol, energy, err, scratch), back, energy, err);
}

phf_status phf_ph5_bending_energy_quad_ws(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err,
                                          phf_ph5_energy_scratch *scratch)
{
    phf_real back;
    if (!seg || !energy || !scratch) return PHF_E_NULL;
    seg = energy_unit_scale(seg, &scratch->scaled, &back);
    return energy_back(quad_unit(seg, rtol, energy, err, scratch), back, energy, err);
}

phf_status phf_ph5_bending_energy_closed(const phf_ph5 *seg, phf_real *energy, phf_real *err)
{
    phf_ph5 tmp;
    phf_real back;
    if (!seg || !energy || !err) return PHF_E_NULL;
    seg = energy_unit_scale(seg, &tmp, &back);
    return energy_back(closed_unit(seg, energy, err), back, energy, err);
}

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
    phf_real sg = bern_eval(seg->sigma, 4, t);
    if (sg > PHF_R(0.0)) {
        phf_real k = phf_fabs(PHF_R(2.0) * bern_eval(seg->knum, 2, t) / (sg * sg));
        if (k > best->value) { best->value = k; best->t_at = t; }
    }
}

/* A good attained value before the search, so that pruning works from the
 * start: sharp peaks sit near the real parts of the zeros of w; add a
 * coarse grid for the rest. */
static void seed_values(const phf_ph5 *seg, phf_ph5_kmax *best)
{
    phf_vec2 z[2];
    int nz = w_zeros(seg->w, z), i;
    for (i = 0; i < nz; ++i) value_at(seg, phf_clamp(z[i].x, PHF_R(0.0), PHF_R(1.0)), best);
    for (i = 1; i < 10; ++i) value_at(seg, (phf_real)i / PHF_R(10.0), best);
}

/* Halve b: lo over its left half, hi over its right half. */
static void box_halve(const ph_box *b, ph_box *lo, ph_box *hi)
{
    phf_real tm = PHF_R(0.5) * (b->t0 + b->t1);
    memcpy(hi->n, b->n, sizeof hi->n);
    memcpy(hi->sg, b->sg, sizeof hi->sg);
    (void)phf_bern_casteljau(hi->n, 2, PHF_R(0.5), lo->n);
    (void)phf_bern_casteljau(hi->sg, 4, PHF_R(0.5), lo->sg);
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
    if (!seg || !out) return PHF_E_NULL;
    if (!phf_isfinite(rtol)) return PHF_E_NONFINITE;
    if ((st = seg_check(seg)) != PHF_OK) return st;
    if (!(rtol >= PHF_R(1e-12) && rtol <= PHF_R(1.0))) return PHF_E_BAD_ARG;
    if (!(seg->length > PHF_R(0.0))) return PHF_E_DEGENERATE;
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
        phf_real shi, ub = box_bound(&b, nscale, &shi), floor_rel;
        int leaf = 1;
        ++r.intervals;
        if (ub <= r.value * (PHF_R(1.0) + rtol) + atol) {        /* pruned */
            if (ub > r.bound) r.bound = ub;
        } else {
            /* The rounding margins alone inflate the bound by at least this
             * much (relative) however small the box: when sigma is tiny all
             * over it (a near-cusp) halving cannot help any more. */
            floor_rel = shi > PHF_R(0.0)
                ? PHF_R(2.0) * PH_ROUND * nscale / shi
                  + PHF_R(2.0) * PH_ROUND * nscale / (shi * shi * (r.value + atol))
                : PHF_R(2.0) * rtol;
            if (b.depth >= PH_KMAX_DEPTH || r.intervals + pending >= PH_KMAX_MAX_INTERVALS
                || floor_rel > rtol) {
                converged = 0;                                    /* give up on it */
                if (ub > r.bound) r.bound = ub;
            } else {                                              /* halve, go left */
                box_halve(&b, &lo, &hi);
                box_ends(&lo, &r);
                path[b.depth] = 0;
                b = lo;
                ++pending;
                leaf = 0;
            }
        }
        if (leaf) {           /* next: the right half of the deepest left turn */
            int d = b.depth;
            while (d > 0 && path[d - 1]) --d;
            if (d == 0) break;
            path[d - 1] = 1;
            --pending;
            box_at(seg, path, d, &b);
        }
    }
    if (r.bound < r.value) r.bound = r.value;
    *out = r;
    return converged ? PHF_OK : PHF_E_NO_CONVERGENCE;
}

/* ---- Subdivision --------------------------------------------------------- */

phf_status phf_bezier5_split(const phf_vec2 in[6], phf_real t, phf_vec2 left[6], phf_vec2 right[6])
{
    int i;
    if (!in || !left || !right) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    for (i = 0; i < 6; ++i)
        if (!phf_v2_isfinite(in[i])) return PHF_E_NONFINITE;
    if (!(t > PHF_R(0.0) && t < PHF_R(1.0))) return PHF_E_BAD_ARG;
    memcpy(right, in, 6 * sizeof *right);            /* they may not overlap (phf_ph.h) */
    (void)phf_bezier_casteljau(right, 6, t, left, NULL);
    return PHF_OK;
}

phf_status phf_ph5_split(const phf_ph5 *seg, phf_real t, phf_ph5 *left, phf_ph5 *right)
{
    phf_vec2 wl[3], wr[3], mid;
    phf_real sl, sr;
    phf_status st;
    if (!seg) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = seg_check(seg)) != PHF_OK) return st;
    if (!(t > PHF_R(0.0) && t < PHF_R(1.0))) return PHF_E_BAD_ARG;
    memcpy(wr, seg->w, sizeof wr);    /* the preimage's parts: wl over [0, t], wr over [t, 1] */
    (void)phf_bezier_casteljau(wr, 3, t, wl, NULL);
    /* r_left(u) = r(t u): r_left' = t w(t u)^2, so w_left = sqrt(t) w(t u). */
    sl = phf_sqrt(t);
    sr = phf_sqrt(PHF_R(1.0) - t);
    mid = bezier5_point(seg->p, t);
    if (left) {
        st = phf_ph5_from_preimage(seg->p[0], phf_v2(sl * wl[0].x, sl * wl[0].y), phf_v2(sl * wl[1].x, sl * wl[1].y),
                                   phf_v2(sl * wl[2].x, sl * wl[2].y), left);
        if (st != PHF_OK) return st;
        left->p[5] = mid;
    }
    if (right) {
        st = phf_ph5_from_preimage(mid, phf_v2(sr * wr[0].x, sr * wr[0].y), phf_v2(sr * wr[1].x, sr * wr[1].y),
                                   phf_v2(sr * wr[2].x, sr * wr[2].y), right);
        if (st != PHF_OK) return st;
        right->p[5] = seg->p[5];
    }
    return PHF_OK;
}

void phf_ph5_frame_shape(const phf_ph5 *seg, phf_real t, int with_tangent, phf_ph5_frame *out)
{
    phf_vec2 w, dw;
    frame_unchecked(seg, t, 0, with_tangent, out, &w, &dw);
}
