/* test_ph.c -- quintic PH curves: Hermite interpolation, arc length,
 * curvature, bending energy, certified max curvature, splitting.
 *
 * The independent truth is the Bezier curve itself: the test evaluates the
 * control points with its own de Casteljau code, differentiates them (the
 * hodograph 5 (p[k+1] - p[k]) and the second difference 20 (...)), and
 * integrates with its own adaptive Simpson rule; closed forms where the
 * geometry has them (straight lines, a planted curvature peak). */
#include <string.h>
#include "check_util.h"
#include "phf/phf_ph.h"
#include "../src/phf_internal_ph.h"   /* the closed form and the quadrature apart */

/* ---- The test's own Bezier arithmetic ------------------------------------ */

static phf_vec2 tb_eval(const phf_vec2 *c, int n, double t)
{
    phf_vec2 b[6];
    int i, k;
    for (i = 0; i <= n; ++i) b[i] = c[i];
    for (k = 1; k <= n; ++k)
        for (i = 0; i <= n - k; ++i) {
            b[i].x = (1.0 - t) * b[i].x + t * b[i + 1].x;
            b[i].y = (1.0 - t) * b[i].y + t * b[i + 1].y;
        }
    return b[0];
}

/* r, r', r'' of the quintic from its control points only. */
static void tb_derivs(const phf_vec2 p[6], double t, phf_vec2 *r, phf_vec2 *d1, phf_vec2 *d2)
{
    phf_vec2 h[5], g[4];
    int k;
    for (k = 0; k < 5; ++k) h[k] = phf_v2(5.0 * (p[k + 1].x - p[k].x), 5.0 * (p[k + 1].y - p[k].y));
    for (k = 0; k < 4; ++k) g[k] = phf_v2(4.0 * (h[k + 1].x - h[k].x), 4.0 * (h[k + 1].y - h[k].y));
    if (r) *r = tb_eval(p, 5, t);
    if (d1) *d1 = tb_eval(h, 4, t);
    if (d2) *d2 = tb_eval(g, 3, t);
}

static double tb_speed(const phf_vec2 p[6], double t)
{
    phf_vec2 d1;
    tb_derivs(p, t, NULL, &d1, NULL);
    return hypot(d1.x, d1.y);
}

static double tb_kappa(const phf_vec2 p[6], double t)
{
    phf_vec2 d1, d2;
    double sp;
    tb_derivs(p, t, NULL, &d1, &d2);
    sp = hypot(d1.x, d1.y);
    return (d1.x * d2.y - d1.y * d2.x) / (sp * sp * sp);
}

static double tb_bern(const double *c, int n, double t)
{
    double b[9];
    int i, k;
    for (i = 0; i <= n; ++i) b[i] = c[i];
    for (k = 1; k <= n; ++k)
        for (i = 0; i <= n - k; ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
    return b[0];
}

/* Adaptive Simpson of f(p, t) over [a, b]. */
typedef double (*tb_fn)(const phf_vec2 p[6], double t);

static double simpson_rec(tb_fn f, const phf_vec2 *p, double a, double b, double fa, double fm, double fb,
                          double whole, double tol, int depth)
{
    double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    double flm = f(p, lm), frm = f(p, rm);
    double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm), right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    double diff = left + right - whole;
    if (depth <= 0 || fabs(diff) <= 15.0 * tol || b - a < 1e-7) return left + right + diff / 15.0;
    return simpson_rec(f, p, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1)
         + simpson_rec(f, p, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
}

static double simpson(tb_fn f, const phf_vec2 *p, double a, double b, double tol)
{
    double fa = f(p, a), fb = f(p, b), fm = f(p, 0.5 * (a + b));
    return simpson_rec(f, p, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), tol, 30);
}

static double tb_abs_turn_density(const phf_vec2 p[6], double t) { return fabs(tb_kappa(p, t)) * tb_speed(p, t); }
static double tb_energy_density(const phf_vec2 p[6], double t)
{
    double k = tb_kappa(p, t);
    return k * k * tb_speed(p, t);
}

/* Dense sampling of |kappa| with golden-section refinement around the best
 * samples: a good estimate of the true maximum for smooth segments. */
static double tb_golden_max(const phf_vec2 p[6], double a, double b)
{
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = fabs(tb_kappa(p, x1)), f2 = fabs(tb_kappa(p, x2));
    int i;
    for (i = 0; i < 80; ++i) {
        if (f1 > f2) { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = fabs(tb_kappa(p, x1)); }
        else { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = fabs(tb_kappa(p, x2)); }
    }
    return fmax(f1, f2);
}

static double tb_dense_max(const phf_vec2 p[6], int n, int refine)
{
    double best = 0.0;
    int i;
    for (i = 0; i <= n; ++i) {
        double t = (double)i / n, k = fabs(tb_kappa(p, t));
        if (k > best) best = k;
        if (refine && i > 0 && i < n) {
            double km = fabs(tb_kappa(p, (i - 1.0) / n)), kp = fabs(tb_kappa(p, (i + 1.0) / n));
            if (k >= km && k >= kp) best = fmax(best, tb_golden_max(p, (i - 1.0) / n, (i + 1.0) / n));
        }
    }
    return best;
}

/* min sigma / max sigma over dense samples: small for near-cusps, where a
 * fixed-step reference quadrature is no longer trustworthy. */
static double tb_sigma_ratio(const phf_ph5 *s)
{
    double lo = 1e300, hi = 0.0;
    int i;
    for (i = 0; i <= 4000; ++i) {
        double v = tb_speed(s->p, i / 4000.0);
        lo = fmin(lo, v); hi = fmax(hi, v);
    }
    return lo / hi;
}

/* ---- Random Hermite data ------------------------------------------------- */

typedef struct hdata { phf_vec2 p0, p1; double th0, th1, m0, m1, chord; } hdata;

static hdata random_hermite(phf_rng *r)
{
    hdata h;
    double dir = test_uniform(r, -PHF_PI, PHF_PI);
    h.chord = test_uniform(r, 1.0, 40.0);
    h.p0 = phf_v2(test_uniform(r, -50.0, 50.0), test_uniform(r, -50.0, 50.0));
    h.p1 = phf_v2(h.p0.x + h.chord * cos(dir), h.p0.y + h.chord * sin(dir));
    h.th0 = dir + test_uniform(r, -2.0, 2.0);
    h.th1 = dir + test_uniform(r, -2.0, 2.0);
    h.m0 = h.chord * test_uniform(r, 0.3, 2.0);
    h.m1 = h.chord * test_uniform(r, 0.3, 2.0);
    return h;
}

static phf_ph5 hermite_of(const hdata *h)
{
    phf_ph5 s;
    ck_assert_ok(phf_ph5_hermite(h->p0, h->th0, h->m0, h->p1, h->th1, h->m1, &s));
    return s;
}

/* One of the four interpolants of random data, picked at random: the
 * loops and near-cusps the selection avoids get tested too. */
static phf_ph5 random_candidate(phf_rng *r)
{
    hdata h = random_hermite(r);
    phf_ph5 c[4];
    int k = (int)phf_rng_below(r, 4u);
    ck_assert_ok(phf_ph5_hermite_candidates(h.p0, h.th0, h.m0, h.p1, h.th1, h.m1, c));
    return c[k];
}

/* w(t) = A (t - z), z = t* + i eps, from p0: sigma = |A|^2 |t - z|^2 and
 * kappa = 2 eps / (|A|^2 ((t - t*)^2 + eps^2)^2), a peak of height
 * 2 / (|A|^2 eps^3) and width ~ eps at t*. */
static phf_ph5 planted_peak(phf_vec2 A, double ts, double eps)
{
    phf_vec2 z = phf_v2(ts, eps);
    phf_vec2 w0 = phf_v2(-(A.x * z.x - A.y * z.y), -(A.x * z.y + A.y * z.x));
    phf_vec2 w2 = phf_v2(A.x * (1.0 - z.x) + A.y * z.y, A.y * (1.0 - z.x) - A.x * z.y);
    phf_vec2 w1 = phf_v2(0.5 * (w0.x + w2.x), 0.5 * (w0.y + w2.y));
    phf_ph5 s;
    ck_assert_ok(phf_ph5_from_preimage(phf_v2(1.0, 2.0), w0, w1, w2, &s));
    return s;
}

/* ---- Tests --------------------------------------------------------------- */

START_TEST(sizes_are_reported)
{
    ck_assert_uint_eq(phf_sizeof_ph5(), sizeof(phf_ph5));
    ck_assert_uint_eq(phf_sizeof_ph5_point(), sizeof(phf_ph5_point));
    ck_assert_uint_eq(phf_sizeof_ph5_kmax(), sizeof(phf_ph5_kmax));
}
END_TEST

/* All four interpolants meet the end points and end derivatives, checked on
 * the control points (r' = 5 (p1 - p0) at 0, 5 (p5 - p4) at 1) and on eval. */
START_TEST(all_four_interpolants_meet_the_hermite_data)
{
    phf_rng r;
    int n, k;
    phf_rng_seed(&r, 11u, 1u);
    for (n = 0; n < 200; ++n) {
        hdata h = random_hermite(&r);
        phf_ph5 c[4];
        double sc = h.chord + fabs(h.p0.x) + fabs(h.p0.y);
        ck_assert_ok(phf_ph5_hermite_candidates(h.p0, h.th0, h.m0, h.p1, h.th1, h.m1, c));
        for (k = 0; k < 4; ++k) {
            phf_vec2 d0, d1, q;
            phf_ph5_point e0, e1;
            tb_derivs(c[k].p, 0.0, &q, &d0, NULL);
            ck_assert_close(q.x, h.p0.x, 1e-12 * sc);
            ck_assert_close(q.y, h.p0.y, 1e-12 * sc);
            tb_derivs(c[k].p, 1.0, &q, &d1, NULL);
            ck_assert_close(q.x, h.p1.x, 1e-12 * sc);
            ck_assert_close(q.y, h.p1.y, 1e-12 * sc);
            /* Derivative from control-point differences: cancellation of
             * |p| ~ 100 km costs a few 1e-14 km, times 5. */
            ck_assert_close(d0.x, h.m0 * cos(h.th0), 1e-12 * sc);
            ck_assert_close(d0.y, h.m0 * sin(h.th0), 1e-12 * sc);
            ck_assert_close(d1.x, h.m1 * cos(h.th1), 1e-12 * sc);
            ck_assert_close(d1.y, h.m1 * sin(h.th1), 1e-12 * sc);
            ck_assert_ok(phf_ph5_eval(&c[k], 0.0, &e0));
            ck_assert_ok(phf_ph5_eval(&c[k], 1.0, &e1));
            ck_assert_close(e0.d1.x, h.m0 * cos(h.th0), 1e-12 * h.m0);
            ck_assert_close(e0.d1.y, h.m0 * sin(h.th0), 1e-12 * h.m0);
            ck_assert_close(e1.d1.x, h.m1 * cos(h.th1), 1e-12 * h.m1);
            ck_assert_close(e1.d1.y, h.m1 * sin(h.th1), 1e-12 * h.m1);
            ck_assert_close(e0.sigma, h.m0, 1e-12 * h.m0);
            ck_assert_close(e1.sigma, h.m1, 1e-12 * h.m1);
            ck_assert_close(phf_wrap_angle(e0.heading - h.th0), 0.0, 1e-12);
            ck_assert_close(phf_wrap_angle(e1.heading - h.th1), 0.0, 1e-12);
            ck_assert(e1.pos.x == h.p1.x && e1.pos.y == h.p1.y);  /* exact join */
        }
        /* The four are distinct curves: compare their midpoints. */
        for (k = 1; k < 4; ++k) {
            int j;
            for (j = 0; j < k; ++j) {
                phf_vec2 a = tb_eval(c[k].p, 5, 0.5), b = tb_eval(c[j].p, 5, 0.5);
                ck_assert(hypot(a.x - b.x, a.y - b.y) > 1e-9 * h.chord);
            }
        }
    }
}
END_TEST

/* x'(t)^2 + y'(t)^2 = sigma(t)^2, with x', y' from the control points and
 * sigma from its stored Bernstein coefficients: both sides are degree-8
 * polynomials, so agreement at 41 points (> 9) is agreement as polynomials. */
START_TEST(hodograph_is_pythagorean)
{
    phf_rng r;
    int n, i;
    phf_rng_seed(&r, 12u, 1u);
    for (n = 0; n < 100; ++n) {
        phf_ph5 c = random_candidate(&r);
        for (i = 0; i <= 40; ++i) {
            double t = i / 40.0, sg = tb_bern(c.sigma, 4, t);
            phf_vec2 d1;
            tb_derivs(c.p, t, NULL, &d1, NULL);
            ck_assert_rel(d1.x * d1.x + d1.y * d1.y, sg * sg, 1e-11);
            ck_assert(sg >= 0.0);
        }
    }
}
END_TEST

START_TEST(arc_length_matches_adaptive_simpson)
{
    phf_rng r;
    int n, i;
    phf_rng_seed(&r, 13u, 1u);
    for (n = 0; n < 40; ++n) {
        hdata h = random_hermite(&r);
        phf_ph5 s = hermite_of(&h);
        double quad = simpson(tb_speed, s.p, 0.0, 1.0, 1e-13);
        ck_assert_rel(s.length, quad, 1e-10);
        ck_assert(s.length >= h.chord * (1.0 - 1e-12));
        for (i = 1; i < 4; ++i) {
            double t = i / 4.0, sv;
            ck_assert_ok(phf_ph5_arc_length(&s, t, &sv));
            ck_assert_rel(sv, simpson(tb_speed, s.p, 0.0, t, 1e-13), 1e-10);
        }
    }
}
END_TEST

START_TEST(arc_length_inverse_round_trips)
{
    phf_rng r;
    int n, i;
    phf_rng_seed(&r, 14u, 1u);
    for (n = 0; n < 100; ++n) {
        hdata h = random_hermite(&r);
        phf_ph5 s = hermite_of(&h);
        for (i = 0; i <= 20; ++i) {
            double t = i / 20.0, sv, t2, sv2;
            ck_assert_ok(phf_ph5_arc_length(&s, t, &sv));
            ck_assert_ok(phf_ph5_param_at_length(&s, sv, &t2));
            ck_assert_close(t2, t, 1e-10);
            ck_assert_ok(phf_ph5_arc_length(&s, t2, &sv2));
            ck_assert_close(sv2, sv, 1e-12 * s.length);
        }
    }
}
END_TEST

/* Signed curvature and its arc-length rate against finite differences of
 * the test's own Bezier evaluation (5-point stencils). */
START_TEST(curvature_and_its_rate_match_finite_differences)
{
    phf_rng r;
    int n, i;
    phf_rng_seed(&r, 15u, 1u);
    for (n = 0; n < 50; ++n) {
        hdata h = random_hermite(&r);
        phf_ph5 s;
        h.p0 = phf_v2(0.0, 0.0);   /* small coordinates: less cancellation */
        h.p1 = phf_v2(h.chord * 0.6, h.chord * 0.8);
        s = hermite_of(&h);
        for (i = 1; i < 10; ++i) {
            double t = i / 10.0, hs = 1e-3;
            phf_vec2 q[5], d1, d2;
            double kfd, kp[2], km[2], dk;
            phf_ph5_point e, ep, em, ep2, em2;
            int j;
            for (j = 0; j < 5; ++j) q[j] = tb_eval(s.p, 5, t + (j - 2) * hs);
            d1 = phf_v2((-q[4].x + 8.0 * q[3].x - 8.0 * q[1].x + q[0].x) / (12.0 * hs),
                        (-q[4].y + 8.0 * q[3].y - 8.0 * q[1].y + q[0].y) / (12.0 * hs));
            d2 = phf_v2((-q[4].x + 16.0 * q[3].x - 30.0 * q[2].x + 16.0 * q[1].x - q[0].x) / (12.0 * hs * hs),
                        (-q[4].y + 16.0 * q[3].y - 30.0 * q[2].y + 16.0 * q[1].y - q[0].y) / (12.0 * hs * hs));
            kfd = (d1.x * d2.y - d1.y * d2.x) / pow(hypot(d1.x, d1.y), 3.0);
            ck_assert_ok(phf_ph5_eval(&s, t, &e));
            ck_assert_close(e.kappa, kfd, 1e-6 * (fabs(kfd) + 1.0 / s.length));
            ck_assert_close(e.kappa, tb_kappa(s.p, t), 1e-9 * (fabs(e.kappa) + 1.0 / s.length));
            ck_assert_close(e.pos.x, q[2].x, 1e-12 * s.length);
            ck_assert_close(e.d2.x, d2.x, 1e-5 * s.length);
            ck_assert_close(e.d2.y, d2.y, 1e-5 * s.length);
            ck_assert_close(e.tangent.x, d1.x / hypot(d1.x, d1.y), 1e-8);
            ck_assert_close(e.tangent.y, d1.y / hypot(d1.x, d1.y), 1e-8);
            /* dkappa/ds = (dkappa/dt) / sigma. */
            ck_assert_ok(phf_ph5_eval(&s, t + hs, &ep));
            ck_assert_ok(phf_ph5_eval(&s, t - hs, &em));
            ck_assert_ok(phf_ph5_eval(&s, t + 2 * hs, &ep2));
            ck_assert_ok(phf_ph5_eval(&s, t - 2 * hs, &em2));
            kp[0] = ep.kappa; km[0] = em.kappa; kp[1] = ep2.kappa; km[1] = em2.kappa;
            dk = (-kp[1] + 8.0 * kp[0] - 8.0 * km[0] + km[1]) / (12.0 * hs) / e.sigma;
            ck_assert_close(e.dkappa_ds, dk, 1e-6 * (fabs(dk) + 1.0 / (s.length * s.length)));
        }
    }
}
END_TEST

/* Tangent along the chord at both ends: w0, w2 and w1 are real multiples of
 * one unit complex number, w1 of the same sign as long as 120 L > 24 (m0 +
 * m1) + 8 sqrt(m0 m1) (true for m <= 2 L): the curve is the chord itself,
 * traversed without stopping, kappa = 0, length = chord.  (For larger m the
 * straight interpolant stops dead on the way, w = 0, and is no longer the
 * least-turning one in floating point.) */
START_TEST(straight_line_is_exact)
{
    phf_rng r;
    int n, i;
    phf_rng_seed(&r, 16u, 1u);
    for (n = 0; n < 50; ++n) {
        double dir = test_uniform(&r, -PHF_PI, PHF_PI), L = test_uniform(&r, 0.5, 30.0);
        double m0 = L * test_uniform(&r, 0.2, 2.0), m1 = L * test_uniform(&r, 0.2, 2.0), turn, en;
        phf_vec2 p0 = phf_v2(test_uniform(&r, -10, 10), test_uniform(&r, -10, 10));
        phf_vec2 p1 = phf_v2(p0.x + L * cos(dir), p0.y + L * sin(dir));
        phf_ph5 s;
        phf_ph5_kmax km;
        ck_assert_ok(phf_ph5_hermite(p0, dir, m0, p1, dir, m1, &s));
        ck_assert_rel(s.length, L, 1e-12);
        ck_assert_ok(phf_ph5_total_turning(&s, &turn));
        ck_assert_close(turn, 0.0, 1e-9);
        for (i = 0; i <= 20; ++i) {
            phf_ph5_point e;
            ck_assert_ok(phf_ph5_eval(&s, i / 20.0, &e));
            ck_assert_close(e.kappa, 0.0, 1e-10 / L);
            /* On the chord: distance from the line. */
            ck_assert_close((e.pos.x - p0.x) * sin(dir) - (e.pos.y - p0.y) * cos(dir), 0.0, 1e-11 * (L + 10));
        }
        ck_assert_ok(phf_ph5_max_curvature(&s, 1e-6, &km));
        ck_assert(km.bound < 1e-9 / L);
        ck_assert_ok(phf_ph5_bending_energy(&s, 1e-10, &en, NULL));
        ck_assert(en < 1e-18);
    }
}
END_TEST

/* Hermite data sampled from a circle of radius R (end tangent moduli = the
 * arc length): the interpolant is close to the arc, kappa ~ 1/R, length ~
 * R phi, and the bending energy ~ phi / R. */
START_TEST(near_circular_arc)
{
    static const double phis[] = { 0.3, 0.8, 1.5, 2.5 };
    int k, i;
    for (k = 0; k < 4; ++k) {
        double R = 7.0, phi = phis[k], a0 = 0.4, a1 = a0 + phi, E, turn;
        phf_vec2 c = phf_v2(3.0, -2.0);
        phf_vec2 p0 = phf_v2(c.x + R * cos(a0), c.y + R * sin(a0)), p1 = phf_v2(c.x + R * cos(a1), c.y + R * sin(a1));
        phf_ph5 s;
        /* PH quintic Hermite approximation of a circular arc with these
         * moduli: curvature error O(phi^2), radius and length O(phi^4)
         * (measured: 0.021 phi^2, 6.5e-4 phi^4, 3.5e-4 phi^4 for small phi;
         * the bounds below leave ~50 % margin). */
        double p2 = phi * phi, p4 = p2 * p2;
        ck_assert_ok(phf_ph5_hermite(p0, a0 + PHF_PI / 2, R * phi, p1, a1 + PHF_PI / 2, R * phi, &s));
        for (i = 0; i <= 50; ++i) {
            phf_ph5_point e;
            ck_assert_ok(phf_ph5_eval(&s, i / 50.0, &e));
            ck_assert_close(e.kappa * R, 1.0, 0.03 * p2);
            ck_assert_close(hypot(e.pos.x - c.x, e.pos.y - c.y) / R, 1.0, 1e-3 * p4);
        }
        ck_assert_close(s.length / (R * phi), 1.0, 5e-4 * p4);
        ck_assert_ok(phf_ph5_bending_energy(&s, 1e-10, &E, NULL));
        ck_assert_close(E * R / phi, 1.0, 0.06 * p2);
        /* The arc turns by exactly phi and never backwards. */
        ck_assert_ok(phf_ph5_total_turning(&s, &turn));
        ck_assert_close(turn, phi, 1e-12);
    }
}
END_TEST

/* The chosen interpolant has the least total turning of the four; the
 * library's exact turning agrees with the test's quadrature of |kappa| ds. */
START_TEST(selection_is_least_total_turning)
{
    phf_rng r;
    int n, k;
    phf_rng_seed(&r, 17u, 1u);
    for (n = 0; n < 40; ++n) {
        hdata h = random_hermite(&r);
        phf_ph5 c[4], s, s2;
        double tq[4], tl[4], best = 1e300;
        ck_assert_ok(phf_ph5_hermite_candidates(h.p0, h.th0, h.m0, h.p1, h.th1, h.m1, c));
        for (k = 0; k < 4; ++k) {
            ck_assert_ok(phf_ph5_total_turning(&c[k], &tl[k]));
            tq[k] = simpson(tb_abs_turn_density, c[k].p, 0.0, 1.0, 1e-10);
            ck_assert_close(tl[k], tq[k], 1e-7 * (1.0 + tq[k]));
            best = fmin(best, tq[k]);
        }
        s = hermite_of(&h);
        s2 = hermite_of(&h);
        ck_assert(memcmp(&s, &s2, sizeof s) == 0);   /* deterministic */
        {
            double ts;
            ck_assert_ok(phf_ph5_total_turning(&s, &ts));
            ck_assert_close(ts, best, 1e-6 * (1.0 + best));
        }
        /* Net rotation of the chosen one is the end-heading difference. */
    }
}
END_TEST

/* w(t) = A (t - z1)(t - z2) in Bernstein form, from p0 = 0. */
static phf_ph5 from_zeros(phf_vec2 A, phf_vec2 z1, phf_vec2 z2)
{
    phf_vec2 s = phf_v2(z1.x + z2.x, z1.y + z2.y), pr = phf_v2(z1.x * z2.x - z1.y * z2.y, z1.x * z2.y + z1.y * z2.x);
    phf_vec2 u1 = phf_v2(1.0 - z1.x, -z1.y), u2 = phf_v2(1.0 - z2.x, -z2.y);
    phf_vec2 e = phf_v2(u1.x * u2.x - u1.y * u2.y, u1.x * u2.y + u1.y * u2.x);
    phf_vec2 m = phf_v2(pr.x - 0.5 * s.x, pr.y - 0.5 * s.y);
    phf_vec2 w0 = phf_v2(A.x * pr.x - A.y * pr.y, A.x * pr.y + A.y * pr.x);
    phf_vec2 w1 = phf_v2(A.x * m.x - A.y * m.y, A.x * m.y + A.y * m.x);
    phf_vec2 w2 = phf_v2(A.x * e.x - A.y * e.y, A.x * e.y + A.y * e.x);
    phf_ph5 seg;
    ck_assert_ok(phf_ph5_from_preimage(phf_v2(0.0, 0.0), w0, w1, w2, &seg));
    return seg;
}

/* The edges of the one-atan2-a-piece turning: a factor of w sweeping
 * nearly pi (its zero close to [0, 1]), both factors doing so on one
 * monotone piece (a change near 2 pi, whose principal value is near 0),
 * in the same and in opposite senses, and zeros just beyond the ends;
 * against adaptive Simpson of |kappa| ds. */
START_TEST(total_turning_near_cusps_and_end_zeros)
{
    static const double z[][4] = {
        { 0.5, 1e-3, 3.0, 2.0 },        /* one factor sweeps pi - 4e-3 */
        { 0.5, -1e-3, 3.0, -2.0 },
        { 0.3, 1e-3, 0.7, 1e-3 },       /* both, same sense: nearly 2 pi on one piece */
        { 0.3, 1e-3, 0.7, -1e-3 },      /* opposite senses: an S, two pieces */
        { 0.45, 2e-3, 0.55, 1e-3 },
        { 1.0 + 1e-4, 1e-4, -1e-4, 1e-4 },   /* zeros just past both ends */
        { 1.0, 1e-5, 0.0, -1e-5 },           /* zeros right above the ends */
        { 1.0 + 1e-5, 0.0, 0.5, 0.4 },       /* a real zero just past the end: no turning from it */
        { -0.3, 0.0, 1.3, 0.0 } };           /* both real, outside: a straight line */
    static const double rot[] = { 0.0, 0.7, 2.5, -1.9 };
    int i, j;
    for (i = 0; i < (int)(sizeof z / sizeof z[0]); ++i)
        for (j = 0; j < 4; ++j) {
            phf_vec2 A = phf_v2(1.3 * cos(rot[j]), 1.3 * sin(rot[j]));
            phf_ph5 s = from_zeros(A, phf_v2(z[i][0], z[i][1]), phf_v2(z[i][2], z[i][3]));
            double tl, tq = simpson(tb_abs_turn_density, s.p, 0.0, 1.0, 1e-11);
            ck_assert_ok(phf_ph5_total_turning(&s, &tl));
            ck_assert_msg(fabs(tl - tq) <= 1e-7 * (1.0 + tq), "case %d/%d: %.17g vs %.17g", i, j, tl, tq);
        }
}
END_TEST

/* arg w(t) of a preimage, the test's own Bernstein sum (long double). */
static double tb_arg_w(const phf_vec2 w[3], double t)
{
    long double T = t, u = 1.0L - T;   /* extra digits where w is near 0 */
    return (double)atan2l(w[0].y * u * u + 2.0L * w[1].y * u * T + w[2].y * T * T,
                          w[0].x * u * u + 2.0L * w[1].x * u * T + w[2].x * T * T);
}

/* |change of arg w| over [a, b] (args ta, tb there), bisected until each
 * step changes it by less than 0.01 rad: a near zero of w, where arg w
 * swings by about pi, is followed down to its width.  A lower bound (a
 * step across an extremum of arg w cuts it short), within ~1e-6 here. */
static double tb_turn(const phf_vec2 w[3], double a, double b, double ta, double tb, int depth)
{
    double d = tb - ta, m = 0.5 * (a + b), tm;
    d -= 2.0 * PHF_PI * floor(d / (2.0 * PHF_PI) + 0.5);
    if (fabs(d) < 0.01 || depth == 0) return fabs(d);
    tm = tb_arg_w(w, m);
    return tb_turn(w, a, m, ta, tm, depth - 1) + tb_turn(w, m, b, tm, tb, depth - 1);
}

/* Total turning: the tangent angle is 2 arg w; n equal steps, each refined. */
static double tb_total_turn(const phf_vec2 w[3], int n)
{
    double sum = 0.0, prev = 0.0;
    int i;
    for (i = 0; i <= n; ++i) {
        double a = tb_arg_w(w, (double)i / n);
        if (i > 0) sum += tb_turn(w, (double)(i - 1) / n, (double)i / n, prev, a, 40);
        prev = a;
    }
    return 2.0 * sum;
}

/* Preimages where the factored turning (octants of the line factors on
 * every piece) went wrong by whole turns near a zero of w (1.964 and 1.333
 * rad, or PHF_E_DEGENERATE, for these three; their zeros lie within a few
 * 1e-15 of [0, 1], within rounding of a cusp, so they are now refused as
 * one), and random ones: the turning from the sign of N on each piece
 * against the unwrapped tangent angle. */
START_TEST(total_turning_by_the_sign_of_n)
{
    static const double w[][6] = {
        { 0.00036677671871929163, -0.5265175485167749, 0.020278499164594024, 0.019783799756511677,
          -0.00095882328374835568, -0.00064107999069384913 },
        { 0.24202011179262309, -0.13504715195869635, -0.11707481374725767, 0.14711620720930482,
          0.053387002431789288, -0.12786487505834043 },
        { -0.28259608270341852, 0.053679436348696222, 0.18383498828862238, 0.40331361802062388,
          -0.012715100547465497, -0.02874711907671812 } };
    phf_rng r;
    int i;
    phf_rng_seed(&r, 77u, 3u);
    for (i = 0; i < 203; ++i) {
        phf_ph5 s;
        double tl, tq;
        if (i < 3) {
            ck_assert_ok(phf_ph5_from_preimage(phf_v2(0, 0), phf_v2(w[i][0], w[i][1]), phf_v2(w[i][2], w[i][3]),
                                               phf_v2(w[i][4], w[i][5]), &s));
        } else {
            ck_assert_ok(phf_ph5_from_preimage(phf_v2(0, 0), phf_v2(test_uniform(&r, -1, 1), test_uniform(&r, -1, 1)),
                                               phf_v2(test_uniform(&r, -1, 1), test_uniform(&r, -1, 1)),
                                               phf_v2(test_uniform(&r, -1, 1), test_uniform(&r, -1, 1)), &s));
        }
        if (i < 3) {
            ck_assert_status(phf_ph5_total_turning(&s, &tl), PHF_E_DEGENERATE);
            continue;
        }
        tq = tb_total_turn(s.w, 2000);
        ck_assert_ok(phf_ph5_total_turning(&s, &tl));
        ck_assert_msg(fabs(tl - tq) <= 1e-5 * (1.0 + tq), "case %d: %.17g vs %.17g", i, tl, tq);
    }
}
END_TEST

/* Exact cusps (found by a review: the branch logic turned their rounding
 * noise into a finite turning): integer preimages with w(t0) = 0 exactly
 * at t0 = 1/4, 1/2, 3/4 are refused; zeros 1e-8 .. 1e-6 off the axis
 * (tiny loops, beyond the 1e-9 of a cusp) still turn correctly, against
 * the unwrapped tangent angle. */
START_TEST(total_turning_refuses_exact_cusps)
{
    static const double t0s[3] = { 0.25, 0.5, 0.75 }, ys[3] = { 1e-8, 1e-7, 1e-6 };
    phf_rng r;
    int i, k;
    phf_rng_seed(&r, 91u, 5u);
    for (i = 0; i < 3000; ++i) {
        /* w(t0) = (1 - t0)^2 w0 + 2 t0 (1 - t0) w1 + t0^2 w2 = 0, exact in
         * binary with 20-bit integers */
        double t0 = t0s[i % 3], u = 1.0 - t0;
        phf_vec2 w0 = phf_v2(floor(test_uniform(&r, -1e6, 1e6)), floor(test_uniform(&r, -1e6, 1e6)));
        phf_vec2 w1 = phf_v2(floor(test_uniform(&r, -1e6, 1e6)), floor(test_uniform(&r, -1e6, 1e6)));
        phf_vec2 w2 = phf_v2(-(u * u * w0.x + 2.0 * t0 * u * w1.x) / (t0 * t0),
                             -(u * u * w0.y + 2.0 * t0 * u * w1.y) / (t0 * t0));
        phf_ph5 s;
        double tl;
        if (phf_ph5_from_preimage(phf_v2(0, 0), w0, w1, w2, &s) != PHF_OK) continue;
        ck_assert(u * u * w0.x + 2.0 * t0 * u * w1.x + t0 * t0 * w2.x == 0.0);   /* exact */
        ck_assert_status(phf_ph5_total_turning(&s, &tl), PHF_E_DEGENERATE);
    }
    for (i = 0; i < 3; ++i)
        for (k = 0; k < 20; ++k) {
            phf_vec2 A = phf_v2(test_uniform(&r, -2, 2), test_uniform(&r, -2, 2));
            phf_vec2 z1 = phf_v2(test_uniform(&r, 0.1, 0.9), k % 2 ? ys[i] : -ys[i]);
            phf_vec2 z2 = phf_v2(test_uniform(&r, -1, 2), test_uniform(&r, 0.2, 1.0));
            phf_ph5 s = from_zeros(A, z1, z2);
            double tl, tq = tb_total_turn(s.w, 100000);   /* fine steps: the loop is tiny */
            ck_assert_ok(phf_ph5_total_turning(&s, &tl));
            ck_assert_msg(fabs(tl - tq) <= 1e-6 * (1.0 + tq), "y %g case %d: %.17g vs %.17g", ys[i], k, tl, tq);
        }
}
END_TEST

/* A waypoint's Hermite end is d = m e^{i theta} and its principal square
 * root (real part >= 0, on the left half plane the sign of d's imaginary
 * part) across theta = +-pi and many turns beyond, so that the candidates
 * keep their order k = 2 i + j; and the shared-ends entry gives, bit for
 * bit, the segment and status of phf_ph5_hermite_ws. */
START_TEST(hermite_ends_are_principal_and_shared_bit_for_bit)
{
    static phf_ph5_energy_scratch scratch;
    phf_rng r;
    int n;
    phf_rng_seed(&r, 91u, 5u);
    for (n = 0; n < 4000; ++n) {
        double th = n < 8 ? (n % 2 ? -1.0 : 1.0) * (n / 2 * 2 + 1) * PHF_PI : test_uniform(&r, -40.0, 40.0);
        double m = exp(test_uniform(&r, -5.0, 5.0));
        phf_vec2 e[2], sq;
        if (n >= 8 && n < 40) th = nextafter((n % 2 ? -1.0 : 1.0) * PHF_PI * (1 + 2 * (n % 5)), n % 3 ? 0.0 : 100.0);
        phf_ph5_hermite_end(th, m, e);
        ck_assert_close(e[0].x, m * cos(th), 1e-14 * m);
        ck_assert_close(e[0].y, m * sin(th), 1e-14 * m);
        ck_assert(e[1].x >= 0.0);
        if (e[0].x < 0.0 && e[0].y != 0.0) ck_assert((e[1].y > 0.0) == (e[0].y > 0.0));
        sq = phf_v2(e[1].x * e[1].x - e[1].y * e[1].y, 2.0 * e[1].x * e[1].y);
        ck_assert_close(sq.x, e[0].x, 1e-14 * m);
        ck_assert_close(sq.y, e[0].y, 1e-14 * m);
    }
    for (n = 0; n < 3000; ++n) {
        hdata h = random_hermite(&r);
        phf_vec2 e0[2], e1[2];
        phf_ph5 a, b;
        phf_status sa, sb;
        if (n % 7 == 1) h.th0 += 2.0 * PHF_PI * (double)(n % 5 - 2);
        if (n % 11 == 2) h.p1 = h.p0;                  /* degenerate */
        if (n % 13 == 3) h.m1 = -h.m1;                 /* bad modulus */
        if (n % 17 == 4) h.th1 = NAN;                  /* non-finite */
        if (n % 19 == 5) { h.m0 *= 1e140; h.m1 *= 1e140; }   /* huge: w near the safe bound */
        phf_ph5_hermite_end(h.th0, h.m0, e0);
        phf_ph5_hermite_end(h.th1, h.m1, e1);
        memset(&a, 0, sizeof a);
        memset(&b, 0, sizeof b);
        sa = phf_ph5_hermite_ws(h.p0, h.th0, h.m0, h.p1, h.th1, h.m1, &a, &scratch);
        sb = phf_ph5_hermite_ends_ws(h.p0, h.th0, h.m0, e0, h.p1, h.th1, h.m1, e1, &b, &scratch);
        ck_assert_int_eq(sa, sb);
        if (sa == PHF_OK) ck_assert(memcmp(&a, &b, sizeof a) == 0);
    }
}
END_TEST

/* The documented rule, applied the long way to the four built candidates:
 * least total turning; turnings within 1e-9 relative (+ 1e-12 rad) tie and
 * go to the least bending energy (same relative rule), then the first. */
static int close_rule(double a, double b, double abs_tol)
{
    if (!isfinite(a) || !isfinite(b)) return !isfinite(a) && !isfinite(b);   /* unknown ties unknown only */
    return fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b)) + abs_tol;
}

static double energy_or_inf(const phf_ph5 *c)
{
    double e = HUGE_VAL;
    phf_status st = phf_ph5_bending_energy(c, 1e-10, &e, NULL);
    return st != PHF_OK && !isfinite(e) ? HUGE_VAL : e;
}

static int exhaustive_pick(const phf_ph5 c[4], int *tied)
{
    double turn[4], ebest = -1.0;
    int k, best = 0;
    for (k = 0; k < 4; ++k)
        if (phf_ph5_total_turning(&c[k], &turn[k]) != PHF_OK) turn[k] = HUGE_VAL;
    for (k = 1; k < 4; ++k) {
        if (close_rule(turn[k], turn[best], 1e-12)) {
            double ek = energy_or_inf(&c[k]);
            ++*tied;
            if (ebest < 0.0) ebest = energy_or_inf(&c[best]);
            if (ek < ebest && !close_rule(ek, ebest, 0.0)) { best = k; ebest = ek; }
        } else if (turn[k] < turn[best]) {
            best = k;
            ebest = -1.0;
        }
    }
    return best;
}

/* phf_ph5_hermite (which never builds the losers) returns, bit for bit,
 * the candidate the exhaustive rule picks: random data, mirror-symmetric
 * and straight data (exact ties), and extreme scales (the statuses of
 * building all four, overflow included). */
START_TEST(selection_matches_the_exhaustive_rule)
{
    static const double scales[] = { 1e-150, 1e-3, 1.0, 1e140, 1e152, 1e300 };
    phf_rng r;
    int n, k, tied = 0;
    phf_rng_seed(&r, 23u, 1u);
    for (n = 0; n < 3000; ++n) {
        hdata h = random_hermite(&r);
        phf_ph5 c[4], s;
        if (n % 3 == 1) {            /* mirror-symmetric about the bisector */
            h.th1 = 2.0 * atan2(h.p1.y - h.p0.y, h.p1.x - h.p0.x) - h.th0;
            h.m1 = h.m0;
        } else if (n % 3 == 2 && n % 2 == 0) {   /* straight, or nearly */
            h.th0 = h.th1 = atan2(h.p1.y - h.p0.y, h.p1.x - h.p0.x) + (n % 4 == 0 ? 0.0 : 1e-10);
        }
        ck_assert_ok(phf_ph5_hermite_candidates(h.p0, h.th0, h.m0, h.p1, h.th1, h.m1, c));
        ck_assert_ok(phf_ph5_hermite(h.p0, h.th0, h.m0, h.p1, h.th1, h.m1, &s));
        k = exhaustive_pick(c, &tied);
        ck_assert_msg(memcmp(&s, &c[k], sizeof s) == 0, "case %d: not candidate %d", n, k);
    }
    ck_assert_int_ge(tied, 100);
    for (k = 0; k < 6; ++k) {
        phf_vec2 p0 = phf_v2(0.3 * scales[k], -0.2 * scales[k]), p1 = phf_v2(1.1 * scales[k], 0.4 * scales[k]);
        phf_ph5 c[4], s;
        phf_status sc = phf_ph5_hermite_candidates(p0, 0.4, 1.3 * scales[k], p1, -0.2, 0.9 * scales[k], c);
        phf_status sh = phf_ph5_hermite(p0, 0.4, 1.3 * scales[k], p1, -0.2, 0.9 * scales[k], &s);
        ck_assert_int_eq(sh, sc);
        if (sc == PHF_OK) {
            int dummy = 0;
            ck_assert(memcmp(&s, &c[exhaustive_pick(c, &dummy)], sizeof s) == 0);
        }
    }
}
END_TEST

/* Turning of candidate i minus that of candidate k, for the data below. */
static double turning_gap(phf_vec2 p0, double th0, double m0, phf_vec2 p1, double th1, double m1, int i, int k)
{
    phf_ph5 c[4];
    double ti, tk;
    ck_assert_ok(phf_ph5_hermite_candidates(p0, th0, m0, p1, th1, m1, c));
    ck_assert_ok(phf_ph5_total_turning(&c[i], &ti));
    ck_assert_ok(phf_ph5_total_turning(&c[k], &tk));
    return ti - tk;
}

/* The selection skips the candidates whose turning floor (twice the
 * distance of arg(conj(w0) w2) to 2 pi Z, one value per sign of w2)
 * exceeds the least exact turning by more than the tie tolerance.  These
 * data (found by search) have candidate 2 loop-free, turning by exactly
 * its floor, and candidate 0, of the other sign pair, turning by more
 * than its own floor; th1 is set by bisection where the two turnings
 * cross, then moved by tiny offsets, so that candidate 2 ties or nearly
 * ties with the least just inside and outside the skipping threshold
 * (the energies decide the ties).  Other speeds m0, scales and
 * translations give more cases.  The choice must be that of the exhaustive rule, bit for bit. */
START_TEST(selection_near_ties_at_the_turning_floor)
{
    static const double offs[] = { 0.0, 2e-16, -2e-16, 1e-13, -1e-13, 1e-11, -1e-11, 3e-10, -3e-10,
                                   1e-9, -1e-9, 1.5e-9, -1.5e-9, 3e-9, -3e-9, 2e-8, -2e-8, 1e-6, -1e-6 };
    int rot, sc, j, it, tied = 0, near = 0;
    for (rot = 0; rot < 12; ++rot)
        for (sc = 0; sc < 3; ++sc) {
            double f = sc == 0 ? 1.0 : sc == 1 ? 0.37 : 41.0;
            phf_vec2 p0 = phf_v2((1.0 + rot) * f, -2.0 * f), p1 = phf_v2(p0.x + 10.0 * f, p0.y);
            double th0 = 2.819316, m0 = 2.1440 * f * (1.0 + 0.004 * rot), m1 = 3.9847 * f, lo = 2.90, hi = 2.96;
            ck_assert(turning_gap(p0, th0, m0, p1, lo, m1, 2, 0) > 0.0);
            ck_assert(turning_gap(p0, th0, m0, p1, hi, m1, 2, 0) < 0.0);
            for (it = 0; it < 80; ++it) {
                double mid = 0.5 * (lo + hi);
                if (turning_gap(p0, th0, m0, p1, mid, m1, 2, 0) > 0.0) lo = mid; else hi = mid;
            }
            for (j = 0; j < (int)(sizeof offs / sizeof offs[0]); ++j) {
                double th1 = lo + offs[j], g = turning_gap(p0, th0, m0, p1, th1, m1, 2, 0), lb, t2;
                phf_ph5 c[4], s;
                int k;
                ck_assert_ok(phf_ph5_hermite_candidates(p0, th0, m0, p1, th1, m1, c));
                ck_assert_ok(phf_ph5_hermite(p0, th0, m0, p1, th1, m1, &s));
                k = exhaustive_pick(c, &tied);
                ck_assert_msg(memcmp(&s, &c[k], sizeof s) == 0, "rot %d scale %d offset %d: not candidate %d",
                              rot, sc, j, k);
                /* candidate 2 turns by its floor 2 (pi - |arg(conj(w0) w2)|) */
                lb = 2.0 * (PHF_PI - fabs(atan2(c[0].w[0].x * c[0].w[2].y - c[0].w[0].y * c[0].w[2].x,
                                                 c[0].w[0].x * c[0].w[2].x + c[0].w[0].y * c[0].w[2].y)));
                ck_assert_ok(phf_ph5_total_turning(&c[2], &t2));
                ck_assert(fabs(t2 - lb) <= 1e-12 * lb);
                if (fabs(g) <= 2e-8 * t2) ++near;
            }
        }
    ck_assert_int_ge(tied, 150);
    ck_assert_int_ge(near, 400);
}
END_TEST

/* Mirror-symmetric data (about the chord's perpendicular bisector): the
 * chosen curve has no loop (turns less than pi in total for these mild
 * headings), is itself symmetric, and is the same every time. */
START_TEST(symmetric_data_gives_a_loop_free_symmetric_curve)
{
    static const double angles[] = { 0.0, 0.3, 0.7, 1.2, -0.5, -1.0 };
    int k, i;
    for (k = 0; k < 6; ++k) {
        double a = angles[k], turn;
        phf_vec2 p0 = phf_v2(0.0, 0.0), p1 = phf_v2(10.0, 0.0);
        phf_ph5 s, c[4];
        int loops = 0;
        ck_assert_ok(phf_ph5_hermite(p0, a, 12.0, p1, -a, 12.0, &s));
        ck_assert_ok(phf_ph5_total_turning(&s, &turn));
        ck_assert(turn < 2.0 * fabs(a) + 1e-9);
        ck_assert(turn >= 2.0 * fabs(a) - 1e-9);
        for (i = 0; i <= 10; ++i) {
            phf_vec2 q = tb_eval(s.p, 5, i / 10.0), m = tb_eval(s.p, 5, 1.0 - i / 10.0);
            ck_assert_close(q.x + m.x, 10.0, 1e-11);
            ck_assert_close(q.y - m.y, 0.0, 1e-11);
        }
        /* Some other candidate loops (turns by >= 2 pi - 2|a|), or, for
         * a = 0 where all the data are real, passes through w = 0. */
        ck_assert_ok(phf_ph5_hermite_candidates(p0, a, 12.0, p1, -a, 12.0, c));
        for (i = 0; i < 4; ++i) {
            double ti;
            phf_status st = phf_ph5_total_turning(&c[i], &ti);
            if (st == PHF_E_DEGENERATE) ++loops;
            else if (st == PHF_OK && ti > 2.0 * PHF_PI - 2.0 * fabs(a) - 1e-9) ++loops;
        }
        ck_assert_int_ge(loops, 1);
    }
}
END_TEST

START_TEST(bending_energy_matches_adaptive_simpson)
{
    phf_rng r;
    int n, tested = 0;
    phf_rng_seed(&r, 18u, 1u);
    for (n = 0; n < 60; ++n) {
        phf_ph5 c = random_candidate(&r);
        double e, err, quad, e2, err2;
        ck_assert_ok(phf_ph5_bending_energy(&c, 1e-12, &e, &err));
        ck_assert(err <= 1e-12 * (e + 1e-8 / c.length));
        /* The reference rule is not trustworthy near a cusp: those are
         * checked against a closed form below. */
        if (tb_sigma_ratio(&c) < 1e-3) continue;
        ++tested;
        quad = simpson(tb_energy_density, c.p, 0.0, 1.0, 1e-11 * e);
        ck_assert_rel(e, quad, 1e-9);
        /* A loose tolerance is honoured too, and its estimate is honest. */
        ck_assert_ok(phf_ph5_bending_energy(&c, 1e-4, &e2, &err2));
        ck_assert(err2 <= 1e-4 * (e2 + 1e-8 / c.length));
        ck_assert(fabs(e2 - quad) <= err2 + 1e-9 * quad);
    }
    ck_assert_int_ge(tested, 30);
}
END_TEST

/* Certified max |kappa|: never below the densely sampled and refined
 * maximum, within the stated tolerance of it, and the attained value is
 * attained. */
START_TEST(certified_max_curvature_bounds_dense_sampling)
{
    phf_rng r;
    int n;
    phf_rng_seed(&r, 19u, 1u);
    for (n = 0; n < 60; ++n) {
        phf_ph5 c = random_candidate(&r);
        phf_ph5_kmax km;
        double dense, rtol = 1e-6;
        phf_ph5_point e;
        phf_status st;
        st = phf_ph5_max_curvature(&c, rtol, &km);
        dense = tb_dense_max(c.p, 2000, 1);
        ck_assert_msg(km.bound >= dense * (1.0 - 1e-9), "bound %.17g < dense %.17g", km.bound, dense);
        if (st == PHF_E_NO_CONVERGENCE) {
            /* Allowed only for a near-cusp (rounding limits the certificate);
             * the bound is then still an upper bound, checked above. */
            ck_assert(tb_sigma_ratio(&c) < 1e-5);
            continue;
        }
        ck_assert_ok(st);
        ck_assert(km.bound <= km.value * (1.0 + rtol) + rtol / c.length);
        ck_assert(km.value <= dense * (1.0 + 1e-9));
        ck_assert_ok(phf_ph5_eval(&c, km.t_at, &e));
        ck_assert_rel(fabs(e.kappa), km.value, 1e-9);
        ck_assert(km.intervals < 4096);
    }
}
END_TEST

/* The planted peak (see planted_peak), halfway between two of 1000
 * samples. */
START_TEST(certified_bound_catches_a_sharp_peak_between_samples)
{
    double eps = 1e-4, ts = 0.5005, peak, coarse = 0.0;
    phf_vec2 A = phf_v2(1.5, 0.5);
    phf_ph5 s = planted_peak(A, ts, eps);
    phf_ph5_kmax km;
    int i;
    peak = 2.0 / ((A.x * A.x + A.y * A.y) * eps * eps * eps);
    for (i = 0; i <= 1000; ++i) coarse = fmax(coarse, fabs(tb_kappa(s.p, i / 1000.0)));
    ck_assert(coarse < peak / 100.0);           /* sampling misses it */
    ck_assert_ok(phf_ph5_max_curvature(&s, 1e-6, &km));
    ck_assert(km.bound >= peak * (1.0 - 1e-9));
    ck_assert(km.value <= peak * (1.0 + 1e-9));
    ck_assert(km.bound <= km.value * (1.0 + 1e-6) + 1e-6 / s.length);
    ck_assert_close(km.t_at, ts, 1e-3 * eps);
}
END_TEST

/* The planted peak, w = A (t - z), z = t* + i eps: kappa^2 sigma =
 * 4 eps^2 / (|A|^2 ((t - t*)^2 + eps^2)^3), integrated in closed form with
 * F(x) = x / (4 e^2 (x^2 + e^2)^2) + 3 x / (8 e^4 (x^2 + e^2)) + 3 atan(x / e) / (8 e^5). */
static double peak_F(double x, double e)
{
    double q = x * x + e * e;
    return x / (4 * e * e * q * q) + 3 * x / (8 * e * e * e * e * q) + 3 * atan(x / e) / (8 * pow(e, 5));
}

START_TEST(bending_energy_of_a_sharp_peak_is_exact)
{
    static const double epss[] = { 1e-1, 1e-2, 1e-3, 1e-4 };
    int k;
    for (k = 0; k < 4; ++k) {
        double eps = epss[k], ts = 0.37, e, err, exact;
        phf_vec2 A = phf_v2(0.8, -1.1);
        phf_ph5 s = planted_peak(A, ts, eps);
        exact = 4 * eps * eps / (A.x * A.x + A.y * A.y) * (peak_F(1.0 - ts, eps) - peak_F(-ts, eps));
        ck_assert_ok(phf_ph5_bending_energy(&s, 1e-10, &e, &err));
        ck_assert_rel(e, exact, 1e-9);
        ck_assert_ok(phf_ph5_bending_energy(&s, 1e-3, &e, &err));
        ck_assert(fabs(e - exact) <= fmax(err, 1e-9 * exact));
    }
}
END_TEST

/* The closed form against the adaptive quadrature at rtol 1e-12, on random
 * segments of six kinds: zeros anywhere near [0, 1], nearly equal zeros,
 * one zero far away (|a| tiny), a zero very close to [0, 1] (a sharp
 * peak), nearly straight curves (z2 near conj z1), and zeros near the real
 * axis outside [0, 1] (the planner's usual case).  Its error bound is
 * truthful wherever it is below 1e-6 relative; where the public function takes it
 * (bound <= 1e-7 (E + 1e-8 / length)) it is within 1e-7 of the quadrature
 * (measured worst 1.1e-8 here);
 * and it is taken on most of the well-conditioned kinds. */
START_TEST(bending_energy_closed_form_matches_the_quadrature)
{
    static phf_ph5_energy_scratch sc;
    phf_rng r;
    int n, kind, used[6] = { 0 }, tried[6] = { 0 };
    double worst = 0.0;
    phf_rng_seed(&r, 4242u, 7u);
    for (n = 0; n < 6000; ++n) {
        double mod = exp(test_uniform(&r, -2.0, 2.0)), ph = test_uniform(&r, -PHF_PI, PHF_PI);
        phf_vec2 A = phf_v2(mod * cos(ph), mod * sin(ph)), z1, z2;
        double sg = test_uniform(&r, 0.0, 1.0) < 0.5 ? -1.0 : 1.0, d;
        phf_ph5 seg;
        double ec, er, eq, eqe, e, ee, fl;
        phf_status st;
        kind = n % 6;
        z1 = phf_v2(test_uniform(&r, -1.0, 2.0), sg * test_uniform(&r, 0.05, 1.5));
        switch (kind) {
        case 0: z2 = phf_v2(test_uniform(&r, -1.0, 2.0), test_uniform(&r, -1.5, 1.5)); break;
        case 1: d = pow(10.0, test_uniform(&r, -6.0, -1.0));
                z2 = phf_v2(z1.x + d * cos(ph), z1.y + d * sin(ph)); break;
        case 2: d = pow(10.0, test_uniform(&r, 2.0, 6.0));
                z2 = phf_v2(d * cos(ph), d * sin(ph));
                A = phf_v2(A.x / d, A.y / d); break;
        case 3: z1 = phf_v2(test_uniform(&r, 0.0, 1.0), sg * pow(10.0, test_uniform(&r, -6.0, -2.0)));
                z2 = phf_v2(test_uniform(&r, -1.0, 2.0), test_uniform(&r, -1.5, 1.5)); break;
        case 4: d = pow(10.0, test_uniform(&r, -7.0, -1.0));
                z2 = phf_v2(z1.x + d * cos(ph), -z1.y + d * sin(ph)); break;
        default: z1 = phf_v2(test_uniform(&r, 1.02, 1.5), sg * pow(10.0, test_uniform(&r, -3.0, -1.0)));
                z2 = phf_v2(test_uniform(&r, -0.5, -0.02), -sg * pow(10.0, test_uniform(&r, -3.0, -1.0))); break;
        }
        seg = from_zeros(A, z1, z2);
        fl = 1e-8 / seg.length;
        if (phf_ph5_bending_energy_quad_ws(&seg, 1e-12, &eq, &eqe, &sc) != PHF_OK) continue;
        /* the public function honours a loose rtol and its estimate, by either method */
        ck_assert_ok(phf_ph5_bending_energy(&seg, 1e-5, &e, &ee));
        ck_assert(ee <= 1e-5 * (e + fl));
        ck_assert_msg(fabs(e - eq) <= ee + 1e-10 * (eq + fl), "kind %d: %.17g vs %.17g (est %g)", kind, e, eq, ee);
        ++tried[kind];
        st = phf_ph5_bending_energy_closed(&seg, &ec, &er);
        if (st != PHF_OK) { ck_assert_status(st, PHF_E_DEGENERATE); continue; }
        /* truthful where it could matter (a bound below 1e-6 relative; in
         * heavier cancellation the zeros' own rounding can exceed it, and
         * the quadrature is taken there anyway) */
        if (er <= 1e-6 * (ec + fl))
            ck_assert_msg(fabs(ec - eq) <= er + eqe + 1e-13 * (eq + fl),
                          "kind %d: closed %.17g quad %.17g bound %g", kind, ec, eq, er);
        if (er <= 1e-7 * (ec + fl)) {
            double rel = fabs(ec - eq) / (eq + fl);
            ++used[kind];
            if (rel > worst) worst = rel;
            ck_assert_msg(rel <= 1e-7, "kind %d: relative error %g", kind, rel);
        }
    }
    /* well-conditioned kinds mostly take the closed form */
    ck_assert_int_ge(used[0], tried[0] * 7 / 10);
    ck_assert_int_ge(used[2], tried[2] / 2);
    ck_assert_int_ge(used[3], tried[3] / 2);
    ck_assert(worst <= 1e-7);
}
END_TEST

/* E(c w) = E(w) / c^2: a preimage scaled by 2^k (exact) has the energy
 * scaled by 4^-k, also far from unit size where the powers of |w|^2 would
 * overflow or underflow (found by a review: at 2^-300 the closed form was
 * off by up to 100 % while claiming 4e-12, at 2^200 the quadrature gave 0),
 * for random preimages and for zeros near the axis just past t = 1 (the
 * quadrature's case); and an infinite sum is not convergence. */
START_TEST(bending_energy_is_scale_covariant)
{
    static const int ks[6] = { -300, -200, -70, 70, 200, 250 };
    phf_rng r;
    int n, j, checked = 0;
    phf_rng_seed(&r, 123u, 9u);
    for (n = 0; n < 200; ++n) {
        phf_ph5 s, t;
        double e0, e1, er0, er1;
        if (n % 2 == 0) {
            ck_assert_ok(phf_ph5_from_preimage(phf_v2(0, 0), phf_v2(test_uniform(&r, -1, 1), test_uniform(&r, -1, 1)),
                                               phf_v2(test_uniform(&r, -1, 1), test_uniform(&r, -1, 1)),
                                               phf_v2(test_uniform(&r, -1, 1), test_uniform(&r, -1, 1)), &s));
        } else {
            s = from_zeros(phf_v2(test_uniform(&r, -2, 2), test_uniform(&r, -2, 2)),
                           phf_v2(1.0 + pow(10.0, test_uniform(&r, -4, -2)), pow(10.0, test_uniform(&r, -7, -5))),
                           phf_v2(test_uniform(&r, -1, 2), test_uniform(&r, 0.3, 1.0)));
        }
        if (phf_ph5_bending_energy(&s, 1e-8, &e0, &er0) != PHF_OK) continue;
        for (j = 0; j < 6; ++j) {
            double c = ldexp(1.0, ks[j]);
            ck_assert_ok(phf_ph5_from_preimage(phf_v2(0, 0), phf_v2_scale(s.w[0], c), phf_v2_scale(s.w[1], c),
                                               phf_v2_scale(s.w[2], c), &t));
            ck_assert_ok(phf_ph5_bending_energy(&t, 1e-8, &e1, &er1));
            e1 = ldexp(e1, 2 * ks[j]);
            er1 = ldexp(er1, 2 * ks[j]);
            ck_assert_msg(fabs(e1 - e0) <= er0 + er1 + 1e-12 * e0, "n %d k %d: %.17g vs %.17g", n, ks[j], e1, e0);
            ++checked;
        }
    }
    ck_assert_int_gt(checked, 1000);
}
END_TEST

/* Where the public function takes the closed form, its *err covers the
 * error against the quadrature at rtol 1e-13, also for nearly linear
 * preimages (w1 close to (w0 + w2) / 2: one zero far away), where its
 * terms cancel most (a bound of 4 ulp of the moduli was exceeded by 1.4x
 * on 4 of these 400 000). */
START_TEST(bending_energy_closed_form_error_bound_is_truthful)
{
    static phf_ph5_energy_scratch sc;
    phf_rng r;
    long n, taken = 0;
    phf_rng_seed(&r, 7u, 3u);
    for (n = 0; n < 400000; ++n) {
        double e = pow(10.0, test_uniform(&r, -12.0, -1.0)), eq, eqe, ep, epe, ec, er;
        phf_vec2 w0 = phf_v2(test_uniform(&r, -1.0, 1.0), test_uniform(&r, -1.0, 1.0));
        phf_vec2 w2 = phf_v2(test_uniform(&r, -1.0, 1.0), test_uniform(&r, -1.0, 1.0));
        phf_vec2 w1 = phf_v2(0.5 * (w0.x + w2.x) + e * test_uniform(&r, -1.0, 1.0),
                             0.5 * (w0.y + w2.y) + e * test_uniform(&r, -1.0, 1.0));
        phf_ph5 seg;
        if (phf_ph5_from_preimage(phf_v2(0.0, 0.0), w0, w1, w2, &seg) != PHF_OK) continue;
        if (phf_ph5_bending_energy_quad_ws(&seg, 1e-13, &eq, &eqe, &sc) != PHF_OK) continue;
        ck_assert_ok(phf_ph5_bending_energy(&seg, 1e-5, &ep, &epe));
        if (phf_ph5_bending_energy_closed(&seg, &ec, &er) != PHF_OK || !(ep == ec)) continue;
        ++taken;
        ck_assert_msg(fabs(ep - eq) <= epe + eqe, "n %ld: closed %.17g quad %.17g, bound %g", n, ep, eq, epe);
    }
    ck_assert_int_gt(taken, 300000);
}
END_TEST

/* Zeros near the real axis outside [0, 1] (y / d from 1e-6 to 0.1, the
 * planner's usual case, which used to go to the quadrature): the closed
 * form's expansion for such a pair (energy_near_axis) is taken, its bound
 * covers the difference to the quadrature at rtol 1e-13, and it is within
 * 1e-7 of it (the acceptance; typically ~1e-12, the worst seen 1.6e-9
 * where the bound was near 1e-7 for the partial fractions of the other
 * pair). */
START_TEST(bending_energy_closed_form_near_the_axis)
{
    static phf_ph5_energy_scratch sc;
    phf_rng r;
    int n, taken = 0;
    phf_rng_seed(&r, 99u, 5u);
    for (n = 0; n < 3000; ++n) {
        double sg = test_uniform(&r, 0.0, 1.0) < 0.5 ? -1.0 : 1.0, ph = test_uniform(&r, -PHF_PI, PHF_PI);
        double d1 = pow(10.0, test_uniform(&r, -2.0, 0.0)), d2 = pow(10.0, test_uniform(&r, -2.0, 0.0));
        double x1 = -d1, x2 = 1.0 + d2, y1 = sg * d1 * pow(10.0, test_uniform(&r, -6.0, -1.0));
        double y2 = n % 2 ? -sg * d2 * pow(10.0, test_uniform(&r, -6.0, -1.0)) : test_uniform(&r, -1.5, 1.5);
        phf_ph5 seg = from_zeros(phf_v2(cos(ph), sin(ph)), phf_v2(x1, y1), phf_v2(x2, y2));
        double ec, er, eq, eqe, fl = 1e-8 / seg.length;
        if (phf_ph5_bending_energy_quad_ws(&seg, 1e-13, &eq, &eqe, &sc) != PHF_OK) continue;
        if (phf_ph5_bending_energy_closed(&seg, &ec, &er) != PHF_OK || !(er <= 1e-7 * (ec + fl))) continue;
        ++taken;
        ck_assert_msg(fabs(ec - eq) <= 1e-7 * (eq + fl), "n %d: closed %.17g quad %.17g", n, ec, eq);
        ck_assert_msg(fabs(ec - eq) <= er + eqe, "n %d: closed %.17g quad %.17g bound %g", n, ec, eq, er);
    }
    ck_assert_int_gt(taken, 1500);   /* 1790: the rest has y too small for the zeros' rounding */
}
END_TEST

/* Nearly double zeros of w close to the real axis (1e-9 .. 1e-2 from it),
 * just outside [0, 1] (1e-9 .. 1e-2 past an end) and inside it, with a
 * random factor: { w0, w1, w2, E }, E from mpmath at 40 digits with the
 * zeros' real parts and a grading towards them as breakpoints, two rules
 * agreeing to 1e-20 (tests/tools/energy_truth.py 1 48 prints this
 * table).  The first row is review 3's case (zeros 1.0000304 - 5.9e-6 i,
 * 1.0000310 - 1.4e-6 i), where the quadrature was off by 5.6e-3 with an
 * estimate of 5e-8: the power form about 0 cancelled at t ~ 1 to a few
 * per cent of N. */
static const double near_double_cases[][7] = {
        { -0x1.591760dc28389p-2, 0x1.2bb80c2e65143p-1, -0x1.134ca53578000p-17, 0x1.422970ec38000p-16, -0x1.9191d00000000p-33, 0x1.5672200000000p-31, 2.4608538885309587e+21 },
        { -0x1.94eb487684e52p-47, 0x1.4050decd7ab62p-47, -0x1.58924a307ce74p-23, 0x1.6a01e13964c3bp-23, -0x1.19116357fcfcdp+1, 0x1.89c4aa2abde5bp+1, 3.5878089712445654e+33 },
        { -0x1.8f4c6e707e3f1p-18, -0x1.5da40ef964542p-18, -0x1.b419c5ce7dec1p-9, -0x1.7ddd41d88a9d7p-9, -0x1.dc4b732ab3dcap+0, -0x1.a10eb6f13d2bcp+0, 1.2246896109886758e+2 },
        { -0x1.0d705beac66cep-5, -0x1.28a409c0df38cp-6, 0x1.82f7ea21dd0acp-6, 0x1.aa093c27d2c00p-7, -0x1.15e1d87e9bcc1p-6, -0x1.31efdac5e82afp-7, 6.0032601599387735e+38 },
        { 0x1.8253aed5681d5p-21, -0x1.81e8263872aa1p-20, 0x1.8c55944f1ec35p-13, -0x1.95586ddcb98f0p-12, 0x1.966a7ec01e375p-5, -0x1.a9b78573c1dd8p-4, 2.0846998452555636e+10 },
        { -0x1.655e0bf6d5c6bp+1, 0x1.da522753506cep+0, -0x1.55e6b76daefd5p-7, 0x1.c5c8adb8964d1p-8, -0x1.471abcf139f1ap-15, 0x1.b222d71797899p-16, 2.5348914306571255e+1 },
        { 0x1.c83419e8e81fap-6, -0x1.73cb7bbff7246p-8, -0x1.379cda6e07741p-5, 0x1.d151edac406c4p-8, 0x1.a992db7ac0139p-5, -0x1.20cc7d39c39e1p-7, 5.2208177512286662e+14 },
        { 0x1.784c147284fd9p-28, -0x1.6ad47260f99dbp-31, 0x1.68465b2cc1f62p-16, 0x1.a7f7e0d8b8e2ap-13, -0x1.dbad9dd89dc3cp+2, 0x1.5611599e42782p-1, 9.7748797267491085e+21 },
        { 0x1.2ca5e015b5587p-2, -0x1.f69ce49eb09e0p-1, -0x1.8117870d7c818p-21, -0x1.f8dbb7bbe733cp-23, -0x1.48cd3d22dacb2p-43, 0x1.252e8ee845d43p-41, 4.0057584317433214e+31 },
        { 0x1.7b42be7ecdbdap-4, -0x1.f388c767f5d15p-2, -0x1.975f38caceba9p-4, 0x1.0c32d72aada80p-1, 0x1.b59119cd8f810p-4, -0x1.1ffd7cb6e9c3cp-1, 6.5674485776762886e+24 },
        { 0x1.6857bd6fdb0c2p-1, 0x1.2eeca79244545p+2, -0x1.d6c34b034bfe1p-20, 0x1.2be19e26e7622p-22, -0x1.f0faab7f27672p-44, -0x1.6dc1c571ad914p-41, 4.7718860666816021e+31 },
        { -0x1.414b10bc68e3cp-39, 0x1.4a3df1e48ab02p-38, -0x1.8961a686c54d1p-21, 0x1.61c9f208bdf96p-19, -0x1.0312dc74858b8p-3, 0x1.6d81bc103daa9p+0, 1.4558874691653335e+27 },
        { -0x1.bdab154f7442ep-3, -0x1.ae34b53b28c55p-3, 0x1.ba0fe23fa2c4bp-3, 0x1.aaca317b943a5p-3, -0x1.b67c275772138p-3, -0x1.a7669f3870909p-3, 5.1285147912376988e+25 },
        { 0x1.df796e5c15676p-19, 0x1.25dc7598fc8aap-17, 0x1.d30301b0c1095p-8, -0x1.caf49339f15c2p-9, -0x1.b768ab34cbe5fp+1, -0x1.689e5eae6c242p+2, 8.4954018947931475e+13 },
        { 0x1.0ec7afc55c3cbp+0, 0x1.cc276850e0864p-5, -0x1.9a6e7ec87eeeep-17, -0x1.413bba7bf6a84p-15, -0x1.79e61c9010c93p-30, 0x1.305c2ada565dcp-30, 1.5922080008680217e+23 },
        { 0x1.3afeb90a2a07ep-3, -0x1.abbf1a3f64bf9p-3, -0x1.9baafcddd43a4p-3, 0x1.1782f605dace7p-2, 0x1.0d0148da3710bp-2, -0x1.6d4b62cd34429p-2, 4.363888081756011e+41 },
        { 0x1.489f2683321fdp-37, 0x1.86433cf70714dp-38, 0x1.f664b82ba178cp-19, 0x1.313ae82803b02p-19, 0x1.7ff920a52c549p+0, 0x1.dd44c518146efp-1, 7.9918059249128209e+23 },
        { 0x1.5dc709477a196p-3, 0x1.3b41509faea9fp-3, -0x1.9d34f59ab3000p-23, 0x1.8bd296bc62888p-18, -0x1.057c873fb0cefp-33, 0x1.9c315f69347bcp-34, 3.1161413154994813e+24 },
        { 0x1.1730207b70b5fp-5, 0x1.52ae7c8623769p-9, -0x1.95aa64d4bab92p-2, -0x1.ec1c5146997bbp-6, 0x1.26b852d3dd3eap+2, 0x1.6585ddd24f463p-2, 3.956930813279489e+41 },
        { 0x1.8048404c2edf8p-43, 0x1.ff7ce8f417e46p-43, -0x1.4fa1efc6993c4p-23, 0x1.049ccf41f5bcfp-23, -0x1.61a206f517202p-4, -0x1.b78c8aa85296ap-4, 6.5583432793888581e+31 },
        { -0x1.ec694b759e4f6p-1, 0x1.aacb72c93991bp-3, -0x1.3ea2ebc91d192p-15, 0x1.149e0b5720e59p-17, -0x1.9c6018fbcdcdfp-30, 0x1.6690d31c059dcp-32, 2.6819697807321615e+15 },
        { -0x1.5b1e15a4b2628p-8, 0x1.a32935ec5557ap-6, 0x1.06a06619c3952p-7, -0x1.3d2257c79c370p-5, -0x1.8d6713664900bp-7, 0x1.dfe1fe9bc9a18p-5, 2.2093624918019846e+46 },
        { -0x1.bd71db8310884p-16, -0x1.7a49cfd3efe30p-20, -0x1.f198eda0b8c4ep-9, 0x1.898fea79b0f8cp-10, -0x1.b7c8f628d7e98p-2, 0x1.d8c02859f2576p-2, 9.4263309023107311e+10 },
        { 0x1.993c757fb62a9p-1, -0x1.1eab6bc76ab80p+3, 0x1.166ab5bce0e06p-20, -0x1.8c0352cad9bffp-17, 0x1.7abeaa02d5986p-40, -0x1.1187e9ecf4d14p-36, 1.2610048270703845e+22 },
        { 0x1.30d0df011e66ap-8, -0x1.6d137cff087f4p-4, -0x1.c5eade9817b5fp-7, 0x1.10885b09df05fp-2, 0x1.51f9556d79eccp-5, -0x1.96e56b273714ap-1, 7.4944632547076094e+23 },
        { -0x1.56fe3ac6276dcp-46, 0x1.6986c841d9499p-47, -0x1.e29685c0d1ccap-25, -0x1.4ccdc4dd401d6p-24, 0x1.131cd323d5576p-2, -0x1.3d20be0b80ec2p-2, 5.5267355444857142e+34 },
        { 0x1.7e4013f1f605ep-20, 0x1.309dad6f528aap-22, 0x1.c8628ed1b37a7p-12, 0x1.224ef65430db2p-12, 0x1.bcddff587a30ep-4, 0x1.2e4c152967d63p-3, 5.3280181213808727e+13 },
        { 0x1.fe05137bba3bdp-3, -0x1.10a78d1a7f7d1p-3, -0x1.6f064e1aa1ad9p-3, 0x1.886319f5077ebp-4, 0x1.081f0ab56a151p-3, -0x1.1a596fdc7091cp-4, 5.3759151069003565e+26 },
        { 0x1.f0d5fdcf5bc35p-23, -0x1.65fae07f243b9p-23, -0x1.185b30fefdfb6p-12, -0x1.8569abebedc65p-12, -0x1.31374e45e6651p-1, 0x1.b720054fc8d08p-2, 1.5507758535291631e+17 },
        { 0x1.247f826901a1ep-16, -0x1.e6a90aa234311p-17, 0x1.37be770e2f885p-8, -0x1.03581bf2af975p-8, 0x1.4c419b53949c7p+0, -0x1.14697fccf787ep+0, 4.6768204501056159e+1 },
        { -0x1.0d79ea1fb1e67p-5, -0x1.9b9f1e60f28d6p-6, 0x1.da81b1c203c6ep-2, 0x1.6a64bd62cb062p-2, -0x1.a1c457a814f0cp+2, -0x1.3f0d8c1facc5ep+2, 1.4804682734331136e+30 },
        { 0x1.465479f6d77c2p-26, 0x1.ddbf32864b014p-24, -0x1.8342e7dbf29e2p-12, 0x1.0d3af9ca7a6f9p-14, -0x1.bc1d2d61bb477p-3, -0x1.39e936665fff3p+0, 2.0378577092840493e+18 },
        { 0x1.62ade2105905ap-3, -0x1.05d4f65b5e310p-4, 0x1.a9377ea08fd55p-13, 0x1.b8cc33fe24ed8p-12, -0x1.0ed2c5dbe3346p-20, 0x1.4888dda992adap-21, 1.8502123626352925e+15 },
        { 0x1.c093d6d91e272p-6, 0x1.321e044a92d99p-9, -0x1.10f478847835ap-4, -0x1.7489f84e0ef5bp-8, 0x1.4c2e47dd463aap-3, 0x1.c55f76226d579p-7, 2.4463759822729567e+41 },
        { 0x1.6dc0ed10c390ep+2, 0x1.a81c2dfc6d69ep+0, 0x1.04283cbe47980p-20, -0x1.3898c47aa3f09p-20, -0x1.8616ca8be2066p-43, -0x1.842639eaf699ep-42, 9.1737218802093649e+31 },
        { 0x1.0c186326b9603p-48, 0x1.5d76f8fcaf9b8p-48, 0x1.824871464f6a6p-26, 0x1.c641f9f37bfcfp-26, 0x1.149bfc58cecb4p-3, 0x1.25f363a5a0134p-3, 8.7936977865971469e+32 },
        { -0x1.89f71bd896027p-4, -0x1.fb7e2d06b489ap-2, 0x1.02a78720e169ep-4, 0x1.4d30a4735550fp-2, -0x1.53a26f9abd83dp-5, -0x1.b581878b03f88p-3, 2.631360373634331e+41 },
        { 0x1.acc2380e0a7c6p-19, 0x1.cf96f56d51b1fp-20, 0x1.6b4b3839f9046p-11, 0x1.88cc9c47b6f6ap-12, 0x1.33d30facb8f53p-3, 0x1.4cd18e40470ffp-4, 2.3603362715641647e+3 },
        { -0x1.e50fcf3223402p-4, 0x1.8a6cf05505358p-4, 0x1.2cd019b833c9ap-13, 0x1.0be58a4242ef4p-12, 0x1.1ca112abb56c6p-21, -0x1.9351433d32ec9p-23, 9.2377735677899239e+15 },
        { 0x1.9d20db7fe481fp-9, 0x1.3b543a08b369bp-7, -0x1.700bc996ad65bp-7, -0x1.18eb448f90b89p-5, 0x1.47e220ac335b3p-5, 0x1.f487284871107p-4, 5.1807987557088583e+43 },
        { 0x1.dcbde35ed58c1p+1, 0x1.b7e25f7c53760p+0, 0x1.49429ecb3aed0p-19, -0x1.659c27e1c009ep-18, -0x1.0c471c1c55ab9p-37, -0x1.ece8dc39d8999p-39, 7.8131289353206363e+28 },
        { -0x1.9d75a2055e54ap-3, 0x1.865936ad262a0p-2, -0x1.010a83121eb7fp-18, 0x1.8143a297f32efp-20, -0x1.3e79a868b9fa3p-35, -0x1.e9470a78f581cp-37, 8.7355839854132209e+25 },
        { -0x1.4b423e919d3f5p-13, -0x1.3df1fdbce9f41p-2, 0x1.16c86015ffda2p-14, 0x1.0b9309b2b2fd3p-3, -0x1.d53d3d892818cp-16, -0x1.c25df8570b41cp-5, 1.8573031675089087e+44 },
        { -0x1.f4f10b73747cap-1, 0x1.70d48f01e156ep+0, -0x1.87c48a0f39d30p-8, 0x1.2072b9d9c7bf8p-7, -0x1.32630e29b1262p-15, 0x1.c32b2c15af461p-15, 1.8395693180394273e-2 },
        { 0x1.ecc30e5e95e46p-17, 0x1.6bf65c1483149p-18, -0x1.8b226ab56b5bcp-11, 0x1.0fe036c46a19fp-9, -0x1.2bee1de254a8fp-2, -0x1.ac5ad2a9a4b53p-4, 4.5336143239579274e+12 },
        { 0x1.6ee616046a34dp-6, 0x1.1892a3709f545p-7, -0x1.31a525232202dp-3, -0x1.d3766160bc9c1p-5, 0x1.fd3c449f3291bp-1, 0x1.856b6ce9afb3ap-2, 1.095763820557138e+43 },
        { -0x1.e4dcd03cf349cp-42, -0x1.d5a4ba822c090p-40, -0x1.e3a4bae156f89p-20, -0x1.34523c546e758p-19, -0x1.16d53bfca6f0fp+2, -0x1.2bbb0f8dc188fp+1, 2.2418145250471657e+29 },
        { 0x1.1146defd47ae4p-23, 0x1.116667d3e38b4p-21, -0x1.1f448cb092f08p-12, 0x1.2ee9de33d0292p-14, -0x1.4f7b6f5e73d09p-5, -0x1.2d79768b75ffcp-3, 1.5036579528194913e+16 },
};

/* The quadrature is truthful there: at rtol 1e-5, 1e-10 and 1e-13 its
 * *err covers the true error whether it converged or not, so on PHF_OK
 * the value is within rtol; it converges on every case just outside
 * [0, 1] and on those inside whose zeros double precision resolves (a
 * pair not resolved to a quarter of its distance from the axis, nor as
 * one peak, gets *err = +inf). */
START_TEST(bending_energy_quadrature_near_double_zeros)
{
    static phf_ph5_energy_scratch sc;
    static const double rt[3] = { 1e-5, 1e-10, 1e-13 };
    int i, k, n = (int)(sizeof near_double_cases / sizeof near_double_cases[0]), ok[3] = { 0 }, outside = 0;
    for (i = 0; i < n; ++i) {
        const double *c = near_double_cases[i];
        phf_ph5 seg;
        double E = c[6], fl, e, err;
        phf_status st;
        ck_assert_ok(phf_ph5_from_preimage(phf_v2(0.0, 0.0), phf_v2(c[0], c[1]), phf_v2(c[2], c[3]), phf_v2(c[4], c[5]),
                                           &seg));
        fl = 1e-8 / seg.length;
        for (k = 0; k < 3; ++k) {
            st = phf_ph5_bending_energy_quad_ws(&seg, rt[k], &e, &err, &sc);
            ck_assert_msg(st == PHF_OK || st == PHF_E_NO_CONVERGENCE, "case %d: status %d", i, st);
            ck_assert_msg(fabs(e - E) <= err, "case %d rtol %g: %.17g vs %.17g, estimate %g", i, rt[k], e, E, err);
            if (st == PHF_OK) {
                ck_assert(fabs(e - E) <= rt[k] * (E + fl));
                ++ok[k];
            }
        }
        /* the public function (closed form or quadrature) too */
        st = phf_ph5_bending_energy(&seg, 1e-5, &e, &err);
        ck_assert_msg(st == PHF_OK || st == PHF_E_NO_CONVERGENCE, "case %d: status %d", i, st);
        ck_assert_msg(fabs(e - E) <= err, "case %d: %.17g vs %.17g, estimate %g", i, e, E, err);
        if (st == PHF_OK) ck_assert(fabs(e - E) <= 1e-5 * (E + fl));
        /* review 3's case converges at every rtol (checked right above) */
        if (i == 0)
            for (k = 0; k < 3; ++k) ck_assert_ok(phf_ph5_bending_energy_quad_ws(&seg, rt[k], &e, &err, &sc));
        /* rows 1, 2, 4, 5, ... are outside (energy_truth.py: from row 1,
         * every third inside) */
        if (i % 3 != 0 && phf_ph5_bending_energy_quad_ws(&seg, 1e-10, &e, &err, &sc) == PHF_OK) ++outside;
    }
    /* 37 of 48 converge; outside, all but two pairs 1e-8 and 3.5e-8 apart
     * at 2.4e-7 and 3.7e-7 from the end, resolved to ~1e-7 only */
    for (k = 0; k < 3; ++k) ck_assert_int_ge(ok[k], 37);
    ck_assert_int_ge(outside, 30);
}
END_TEST

START_TEST(split_halves_reproduce_the_curve)
{
    phf_rng r;
    int n, i;
    phf_rng_seed(&r, 20u, 1u);
    for (n = 0; n < 50; ++n) {
        hdata h = random_hermite(&r);
        phf_ph5 s = hermite_of(&h), L, R;
        phf_vec2 lp[6], rp[6];
        double t = test_uniform(&r, 0.05, 0.95), sc = s.length + 100.0;
        ck_assert_ok(phf_ph5_split(&s, t, &L, &R));
        ck_assert_ok(phf_bezier5_split(s.p, t, lp, rp));
        ck_assert_rel(L.length + R.length, s.length, 1e-12);
        for (i = 0; i <= 10; ++i) {
            double u = i / 10.0;
            phf_vec2 a = tb_eval(s.p, 5, t * u), b = tb_eval(L.p, 5, u), c = tb_eval(lp, 5, u);
            ck_assert_close(a.x, b.x, 1e-12 * sc); ck_assert_close(a.y, b.y, 1e-12 * sc);
            ck_assert_close(a.x, c.x, 1e-12 * sc); ck_assert_close(a.y, c.y, 1e-12 * sc);
            a = tb_eval(s.p, 5, t + (1.0 - t) * u);
            b = tb_eval(R.p, 5, u);
            c = tb_eval(rp, 5, u);
            ck_assert_close(a.x, b.x, 1e-12 * sc); ck_assert_close(a.y, b.y, 1e-12 * sc);
            ck_assert_close(a.x, c.x, 1e-12 * sc); ck_assert_close(a.y, c.y, 1e-12 * sc);
            /* Curvature is geometric: the same at corresponding points. */
            ck_assert_close(tb_kappa(L.p, u), tb_kappa(s.p, t * u), 1e-8 * (1.0 + fabs(tb_kappa(s.p, t * u))));
        }
    }
}
END_TEST

START_TEST(eval_at_length_samples_by_arc_length)
{
    phf_rng r;
    int n, i;
    phf_rng_seed(&r, 21u, 1u);
    for (n = 0; n < 30; ++n) {
        hdata h = random_hermite(&r);
        phf_ph5 s = hermite_of(&h);
        for (i = 0; i <= 8; ++i) {
            double sv = s.length * i / 8.0;
            phf_ph5_point e;
            ck_assert_ok(phf_ph5_eval_at_length(&s, sv, &e));
            ck_assert_close(e.s, sv, 1e-12 * s.length);
            ck_assert_close(simpson(tb_speed, s.p, 0.0, e.t, 1e-13), sv, 1e-10 * s.length);
        }
    }
}
END_TEST

START_TEST(bad_inputs_give_statuses)
{
    phf_vec2 p0 = phf_v2(0, 0), p1 = phf_v2(5, 1);
    phf_ph5 s, c[4];
    phf_ph5_point e;
    phf_ph5_kmax km;
    double x, nan = NAN, inf = INFINITY;
    ck_assert_status(phf_ph5_hermite(p0, 0, 1, p1, 0, 1, NULL), PHF_E_NULL);
    ck_assert_status(phf_ph5_hermite_candidates(p0, 0, 1, p1, 0, 1, NULL), PHF_E_NULL);
    ck_assert_status(phf_ph5_hermite(p0, nan, 1, p1, 0, 1, &s), PHF_E_NONFINITE);
    ck_assert_status(phf_ph5_hermite(p0, 0, inf, p1, 0, 1, &s), PHF_E_NONFINITE);
    ck_assert_status(phf_ph5_hermite(phf_v2(nan, 0), 0, 1, p1, 0, 1, &s), PHF_E_NONFINITE);
    ck_assert_status(phf_ph5_hermite(p0, 0, 1, phf_v2(0, inf), 0, 1, &s), PHF_E_NONFINITE);
    ck_assert_status(phf_ph5_hermite(p0, 0, 0.0, p1, 0, 1, &s), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_hermite(p0, 0, 1, p1, 0, -2.0, &s), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_hermite(p0, 0, 1, p0, 1, 1, &s), PHF_E_DEGENERATE);
    ck_assert_status(phf_ph5_hermite(p1, 0, 1, phf_v2(5.0, 1.0 + 1e-15), 1, 1, &s), PHF_E_DEGENERATE);
    ck_assert_status(phf_ph5_from_preimage(p0, p0, p0, p0, &s), PHF_E_DEGENERATE);
    ck_assert_status(phf_ph5_from_preimage(p0, phf_v2(nan, 0), p0, p0, &s), PHF_E_NONFINITE);
    ck_assert_ok(phf_ph5_hermite(p0, 0.2, 5, p1, -0.1, 6, &s));
    ck_assert_ok(phf_ph5_hermite_candidates(p0, 0.2, 5, p1, -0.1, 6, c));
    ck_assert_status(phf_ph5_eval(NULL, 0.5, &e), PHF_E_NULL);
    ck_assert_status(phf_ph5_eval(&s, 0.5, NULL), PHF_E_NULL);
    ck_assert_status(phf_ph5_eval(&s, -0.01, &e), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_eval(&s, 1.01, &e), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_eval(&s, nan, &e), PHF_E_NONFINITE);
    ck_assert_status(phf_ph5_position(&s, 2.0, &p0), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_arc_length(&s, -1.0, &x), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_param_at_length(&s, -0.1, &x), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_param_at_length(&s, s.length * 1.001, &x), PHF_E_BAD_ARG);
    ck_assert_ok(phf_ph5_param_at_length(&s, s.length * (1.0 + 1e-14), &x));
    ck_assert(x == 1.0);
    ck_assert_status(phf_ph5_eval_at_length(&s, inf, &e), PHF_E_NONFINITE);
    ck_assert_status(phf_ph5_bending_energy(&s, 0.0, &x, NULL), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_bending_energy(&s, 1e-6, NULL, NULL), PHF_E_NULL);
    ck_assert_status(phf_ph5_max_curvature(&s, 0.0, &km), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_max_curvature(&s, nan, &km), PHF_E_NONFINITE);
    ck_assert_status(phf_ph5_max_curvature(NULL, 1e-6, &km), PHF_E_NULL);
    ck_assert_status(phf_ph5_total_turning(&s, NULL), PHF_E_NULL);
    ck_assert_status(phf_ph5_split(&s, 0.0, c, c + 1), PHF_E_BAD_ARG);
    ck_assert_status(phf_ph5_split(&s, 1.0, c, c + 1), PHF_E_BAD_ARG);
    ck_assert_status(phf_bezier5_split(s.p, 0.5, NULL, c[0].p), PHF_E_NULL);
    /* A segment with a NaN in it is refused, not evaluated. */
    c[0] = s;
    c[0].w[1].x = nan;
    ck_assert_status(phf_ph5_eval(&c[0], 0.5, &e), PHF_E_NONFINITE);
    ck_assert_status(phf_ph5_max_curvature(&c[0], 1e-6, &km), PHF_E_NONFINITE);
}
END_TEST

/* w(t) = (t - 1/2)(1 + i t) vanishes at t = 1/2, where kappa ~ 1 / (t -
 * 1/2)^2 is unbounded: the turning is refused, the curvature bound says it
 * did not converge and is infinite, the bending energy diverges. */
START_TEST(cusp_is_reported)
{
    phf_ph5 s;
    phf_ph5_kmax km;
    double turn, e;
    phf_status st;
    ck_assert_ok(phf_ph5_from_preimage(phf_v2(0, 0), phf_v2(-0.5, 0.0), phf_v2(0.0, -0.25), phf_v2(0.5, 0.5), &s));
    ck_assert_close(tb_bern(s.sigma, 4, 0.5), 0.0, 1e-15);
    ck_assert_status(phf_ph5_total_turning(&s, &turn), PHF_E_DEGENERATE);
    ck_assert_status(phf_ph5_max_curvature(&s, 1e-6, &km), PHF_E_NO_CONVERGENCE);
    ck_assert(km.bound > 1e300);
    ck_assert(km.value > 1e6);   /* the attained values grow towards the cusp */
    st = phf_ph5_bending_energy(&s, 1e-6, &e, NULL);
    ck_assert(st == PHF_E_DEGENERATE || st == PHF_E_NO_CONVERGENCE);
}
END_TEST


/* Every function taking a segment refuses one with a number that is not
 * finite, whichever field holds it (phf_ph.h): phf_ph5_eval_frame and
 * phf_ph5_position trusted the segment and returned NaN with PHF_OK. */
START_TEST(segment_functions_refuse_non_finite_fields)
{
    phf_rng r;
    int f, trial;
    phf_rng_seed(&r, 4242u, 1u);
    for (trial = 0; trial < 20; ++trial) {
        const phf_ph5 good = random_candidate(&r);
        for (f = 0; f < 33; ++f) {
            phf_ph5 seg = good, left, right;
            phf_ph5_point pt;
            phf_ph5_frame fr;
            phf_ph5_kmax km;
            phf_vec2 pos;
            double v = (f + trial) % 2 ? NAN : INFINITY, x, e;
            if (f < 6) seg.w[f / 2].x = v;                      /* w (6 numbers) */
            else if (f < 18) { if (f % 2) seg.p[(f - 6) / 2].y = v; else seg.p[(f - 6) / 2].x = v; }
            else if (f < 24) seg.s[f - 18] = v;
            else if (f < 29) seg.sigma[f - 24] = v;
            else if (f < 32) seg.knum[f - 29] = v;
            else seg.length = v;
            ck_assert_status(phf_ph5_eval(&seg, 0.5, &pt), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_eval_frame(&seg, 0.5, &fr), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_position(&seg, 0.5, &pos), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_arc_length(&seg, 0.5, &x), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_param_at_length(&seg, 0.0, &x), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_eval_at_length(&seg, 0.0, &pt), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_total_turning(&seg, &x), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_bending_energy(&seg, 1e-6, &x, &e), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_max_curvature(&seg, 1e-6, &km), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_split(&seg, 0.5, &left, &right), PHF_E_NONFINITE);
        }
        {   /* and the good one passes */
            phf_ph5 seg = good;
            phf_ph5_frame fr;
            phf_vec2 pos;
            ck_assert_ok(phf_ph5_eval_frame(&seg, 0.5, &fr));
            ck_assert_ok(phf_ph5_position(&seg, 0.5, &pos));
        }
    }
}
END_TEST

/* The lean frame is the same computation as the full evaluation, bit for bit. */
START_TEST(frame_matches_eval_bit_for_bit)
{
    phf_rng r;
    int trial, k;
    phf_rng_seed(&r, 777u, 0u);
    for (trial = 0; trial < 200; ++trial) {
        phf_ph5 seg = random_candidate(&r);
        for (k = 0; k <= 16; ++k) {
            phf_ph5_point pt;
            phf_ph5_frame fr;
            double t = k / 16.0;
            ck_assert_ok(phf_ph5_eval(&seg, t, &pt));
            ck_assert_ok(phf_ph5_eval_frame(&seg, t, &fr));
            ck_assert(memcmp(&fr.pos, &pt.pos, sizeof fr.pos) == 0);
            ck_assert(memcmp(&fr.tangent, &pt.tangent, sizeof fr.tangent) == 0);
            ck_assert(memcmp(&fr.sigma, &pt.sigma, sizeof fr.sigma) == 0);
            ck_assert(memcmp(&fr.kappa, &pt.kappa, sizeof fr.kappa) == 0);
            ck_assert(memcmp(&fr.dkappa_ds, &pt.dkappa_ds, sizeof fr.dkappa_ds) == 0);
        }
        {
            phf_ph5_frame fr;
            ck_assert_status(phf_ph5_eval_frame(&seg, 1.5, &fr), PHF_E_BAD_ARG);
            ck_assert_status(phf_ph5_eval_frame(&seg, NAN, &fr), PHF_E_NONFINITE);
            ck_assert_status(phf_ph5_eval_frame(NULL, 0.5, &fr), PHF_E_NULL);
        }
    }
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("ph");
    TCase *tc = tcase_create("ph");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, sizes_are_reported);
    tcase_add_test(tc, frame_matches_eval_bit_for_bit);
    tcase_add_test(tc, segment_functions_refuse_non_finite_fields);
    tcase_add_test(tc, all_four_interpolants_meet_the_hermite_data);
    tcase_add_test(tc, hodograph_is_pythagorean);
    tcase_add_test(tc, arc_length_matches_adaptive_simpson);
    tcase_add_test(tc, arc_length_inverse_round_trips);
    tcase_add_test(tc, curvature_and_its_rate_match_finite_differences);
    tcase_add_test(tc, straight_line_is_exact);
    tcase_add_test(tc, near_circular_arc);
    tcase_add_test(tc, selection_is_least_total_turning);
    tcase_add_test(tc, selection_matches_the_exhaustive_rule);
    tcase_add_test(tc, selection_near_ties_at_the_turning_floor);
    tcase_add_test(tc, total_turning_near_cusps_and_end_zeros);
    tcase_add_test(tc, total_turning_refuses_exact_cusps);
    tcase_add_test(tc, total_turning_by_the_sign_of_n);
    tcase_add_test(tc, hermite_ends_are_principal_and_shared_bit_for_bit);
    tcase_add_test(tc, symmetric_data_gives_a_loop_free_symmetric_curve);
    tcase_add_test(tc, bending_energy_matches_adaptive_simpson);
    tcase_add_test(tc, certified_max_curvature_bounds_dense_sampling);
    tcase_add_test(tc, certified_bound_catches_a_sharp_peak_between_samples);
    tcase_add_test(tc, bending_energy_of_a_sharp_peak_is_exact);
    tcase_add_test(tc, bending_energy_closed_form_matches_the_quadrature);
    tcase_add_test(tc, bending_energy_closed_form_error_bound_is_truthful);
    tcase_add_test(tc, bending_energy_is_scale_covariant);
    tcase_add_test(tc, bending_energy_closed_form_near_the_axis);
    tcase_add_test(tc, bending_energy_quadrature_near_double_zeros);
    tcase_add_test(tc, split_halves_reproduce_the_curve);
    tcase_add_test(tc, eval_at_length_samples_by_arc_length);
    tcase_add_test(tc, bad_inputs_give_statuses);
    tcase_add_test(tc, cusp_is_reported);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
