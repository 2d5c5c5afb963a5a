/* test_verify.c -- certified PH checks against finite differences of the
 * UAV positions themselves, computed in the test from r'(t) = w(t)^2. */
#include "check_util.h"
#include "phf/phf_verify.h"
#include "phf/phf_plan.h"
#include "paper_scenarios.h"

typedef struct { double re, im; } cplx;
static cplx cmul(cplx a, cplx b) { cplx r = { a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re }; return r; }
static cplx cadd(cplx a, cplx b) { cplx r = { a.re + b.re, a.im + b.im }; return r; }
static cplx cscale(cplx a, double s) { cplx r = { a.re * s, a.im * s }; return r; }

/* Power-basis coefficients of r(t) = integral of w(t)^2, r(0) = 0. */
typedef struct { cplx r[6]; } curve;

static curve make_curve(const phf_vec2 w[3])
{
    /* w(t) = w0 (1-t)^2 + 2 w1 (1-t) t + w2 t^2 = a + b t + c t^2 */
    cplx w0 = { w[0].x, w[0].y }, w1 = { w[1].x, w[1].y }, w2 = { w[2].x, w[2].y };
    cplx a = w0, b = cadd(cscale(w1, 2.0), cscale(w0, -2.0));
    cplx c = cadd(cadd(w0, cscale(w1, -2.0)), w2);
    cplx h[5];
    curve k;
    int i;
    h[0] = cmul(a, a);
    h[1] = cscale(cmul(a, b), 2.0);
    h[2] = cadd(cmul(b, b), cscale(cmul(a, c), 2.0));
    h[3] = cscale(cmul(b, c), 2.0);
    h[4] = cmul(c, c);
    k.r[0].re = k.r[0].im = 0.0;
    for (i = 0; i < 5; ++i) k.r[i + 1] = cscale(h[i], 1.0 / (i + 1));
    return k;
}

static cplx eval_poly(const cplx *c, int n, double t)
{
    cplx s = { 0.0, 0.0 };
    int i;
    for (i = n; i >= 0; --i) { s = cscale(s, t); s = cadd(s, c[i]); }
    return s;
}

static cplx deriv_at(const curve *k, double t)
{
    cplx d[5];
    int i;
    for (i = 0; i < 5; ++i) d[i] = cscale(k->r[i + 1], i + 1);
    return eval_poly(d, 4, t);
}

/* The UAV's position for slot (x, y): r + x T + y N. */
static cplx uav_pos(const curve *k, double t, double x, double y)
{
    cplx p = eval_poly(k->r, 5, t), d = deriv_at(k, t);
    double len = hypot(d.re, d.im), tx = d.re / len, ty = d.im / len;
    cplx q = { p.re + x * tx - y * ty, p.im + x * ty + y * tx };
    return q;
}

/* Speed (m/s) and turn rate (rad/s) by central differences; time = s / V_f. */
static void fd_kinematics(const curve *k, double t, double x, double y, double vf,
                          double *speed, double *turn, double *kappa)
{
    const double h = 1e-4;
    cplx pm = uav_pos(k, t - h, x, y), pp = uav_pos(k, t + h, x, y);
    cplx pmm = uav_pos(k, t - 2 * h, x, y), ppp = uav_pos(k, t + 2 * h, x, y);
    cplx d = deriv_at(k, t);
    double sigma = hypot(d.re, d.im);                 /* ds/dt, km */
    /* 4th-order central difference of the UAV position */
    double vx = (8 * (pp.re - pm.re) - (ppp.re - pmm.re)) / (12 * h);
    double vy = (8 * (pp.im - pm.im) - (ppp.im - pmm.im)) / (12 * h);
    double psi_p, psi_m, dpsi;
    {
        cplx a = uav_pos(k, t + h + 1e-5, x, y), b = uav_pos(k, t + h - 1e-5, x, y);
        cplx c = uav_pos(k, t - h + 1e-5, x, y), e = uav_pos(k, t - h - 1e-5, x, y);
        psi_p = atan2(a.im - b.im, a.re - b.re);
        psi_m = atan2(c.im - e.im, c.re - e.re);
    }
    dpsi = remainder(psi_p - psi_m, 2 * PHF_PI) / (2 * h);
    *speed = vf * hypot(vx, vy) / sigma;
    *turn = vf / 1000.0 * dpsi / sigma;
    {
        cplx dp = deriv_at(k, t + h), dm = deriv_at(k, t - h);
        double ax = (dp.re - dm.re) / (2 * h), ay = (dp.im - dm.im) / (2 * h);
        *kappa = (d.re * ay - d.im * ax) / (sigma * sigma * sigma);
    }
}

static void random_w(phf_rng *r, phf_vec2 w[3])
{
    int i;
    /* Scaled so that |r'| ~ 10..40 km: segments of tens of km, as planned. */
    for (i = 0; i < 3; ++i) {
        w[i].x = test_uniform(r, 2.5, 5.0);
        w[i].y = test_uniform(r, -1.5, 1.5);
    }
}

START_TEST(eval_matches_finite_differences_of_positions)
{
    phf_rng r;
    phf_vec2 w[3];
    int trial, k;
    phf_rng_seed(&r, 31u, 0u);
    for (trial = 0; trial < 50; ++trial) {
        curve c;
        phf_vec2 slot = phf_v2(test_uniform(&r, -0.8, 0.8), test_uniform(&r, -0.8, 0.8));
        random_w(&r, w);
        c = make_curve(w);
        for (k = 1; k < 20; ++k) {
            double t = k / 20.0, sp, tr, ka;
            phf_real kappa, speed, turn;
            fd_kinematics(&c, t, slot.x, slot.y, 100.0, &sp, &tr, &ka);
            ck_assert_ok(phf_verify_eval(w, slot, 100.0, t, &kappa, &speed, &turn));
            ck_assert_close(kappa, ka, 1e-6 * fmax(1.0, fabs(ka)));
            ck_assert_close(speed, sp, 1e-6 * sp);
            ck_assert_close(turn, tr, 1e-7 + 1e-5 * fabs(tr));
        }
    }
}
END_TEST

/* Dense maxima of the FD quantities over a segment. */
typedef struct { double kmax, vmin, vmax, wmax; } extremes;

static extremes dense_extremes(const phf_vec2 w[3], phf_vec2 slot)
{
    extremes e = { 0.0, INFINITY, 0.0, 0.0 };
    int k;
    for (k = 0; k <= 4000; ++k) {
        phf_real kappa, speed, turn;
        ck_assert_ok(phf_verify_eval(w, slot, 100.0, k / 4000.0, &kappa, &speed, &turn));
        e.kmax = fmax(e.kmax, fabs(kappa));
        e.vmin = fmin(e.vmin, speed);
        e.vmax = fmax(e.vmax, speed);
        e.wmax = fmax(e.wmax, fabs(turn));
    }
    return e;
}

START_TEST(certified_verdicts_are_sound_and_tight)
{
    phf_rng r;
    phf_vec2 w[3];
    phf_check ck;
    int trial;
    phf_rng_seed(&r, 32u, 0u);
    for (trial = 0; trial < 60; ++trial) {
        phf_vec2 slot = phf_v2(test_uniform(&r, -0.8, 0.8), test_uniform(&r, -0.8, 0.8));
        extremes e;
        double lo = 1.0 - 1e-3, hi = 1.0 + 1e-3;
        random_w(&r, w);
        e = dense_extremes(w, slot);
        /* Curvature: limits just above the true maximum pass, just below fail. */
        ck_assert_ok(phf_verify_curvature(w, e.kmax * hi, &ck));
        ck_assert_msg(ck.ok, "trial %d: kappa %.17g within %.17g rejected", trial, e.kmax, e.kmax * hi);
        ck_assert_ok(phf_verify_curvature(w, e.kmax * lo, &ck));
        ck_assert(!ck.ok && ck.which == PHF_CONSTRAINT_CURVATURE && ck.decided);
        ck_assert(fabs(ck.value) > e.kmax * lo);
        /* Speeds and turn rate together. */
        ck_assert_ok(phf_verify_uav(w, slot, 100.0, e.vmin * lo, e.vmax * hi, e.wmax * hi, &ck));
        ck_assert_msg(ck.ok, "trial %d: rejected (%s at t=%g)", trial, phf_constraint_str(ck.which), ck.t);
        ck_assert_ok(phf_verify_uav(w, slot, 100.0, e.vmin * lo, e.vmax * lo, e.wmax * hi, &ck));
        ck_assert(!ck.ok && ck.which == PHF_CONSTRAINT_SPEED_MAX && ck.value > e.vmax * lo);
        ck_assert_ok(phf_verify_uav(w, slot, 100.0, e.vmin * hi, e.vmax * hi, e.wmax * hi, &ck));
        ck_assert(!ck.ok && ck.which == PHF_CONSTRAINT_SPEED_MIN && ck.value < e.vmin * hi);
        if (e.wmax > 1e-6) {
            ck_assert_ok(phf_verify_uav(w, slot, 100.0, e.vmin * lo, e.vmax * hi, e.wmax * lo, &ck));
            ck_assert(!ck.ok && ck.which == PHF_CONSTRAINT_TURN_RATE && fabs(ck.value) > e.wmax * lo);
        }
    }
}
END_TEST

/* A UAV 0.5 km ahead of the centre where curvature changes fast: the turn
 * rate differs from the paper's V_f kappa, and the check sees it. */
START_TEST(kappa_prime_term_is_checked)
{
    phf_vec2 w[3] = { { 1.0, 0.0 }, { 1.0, 0.6 }, { 1.0, -0.6 } };   /* ~1 km S-bend */
    phf_vec2 ahead = { 0.5, 0.0 };
    extremes e = dense_extremes(w, ahead);
    double paper_max = 100.0 / 1000.0 * e.kmax;
    phf_check ck;
    ck_assert(fabs(e.wmax - paper_max) > 0.05 * paper_max);
    ck_assert_ok(phf_verify_uav(w, ahead, 100.0, 1.0, 1000.0, e.wmax * 0.999, &ck));
    ck_assert(!ck.ok && ck.which == PHF_CONSTRAINT_TURN_RATE);
}
END_TEST

START_TEST(bad_inputs)
{
    phf_vec2 w[3] = { { 1, 0 }, { 1, 0.1 }, { 1, 0 } }, slot = { 0, 0 };
    phf_check ck;
    phf_real k;
    ck_assert_status(phf_verify_curvature(NULL, 1.0, &ck), PHF_E_NULL);
    ck_assert_status(phf_verify_curvature(w, -1.0, &ck), PHF_E_BAD_ARG);
    ck_assert_status(phf_verify_uav(w, slot, 100.0, 90.0, 80.0, 0.1, &ck), PHF_E_BAD_ARG);
    ck_assert_status(phf_verify_uav(w, slot, 0.0, 80.0, 120.0, 0.1, &ck), PHF_E_BAD_ARG);
    w[1].y = NAN;
    ck_assert_status(phf_verify_curvature(w, 1.0, &ck), PHF_E_NONFINITE);
    w[1].y = 0.0;
    w[0].x = w[1].x = w[2].x = 0.0;   /* zero hodograph */
    ck_assert_status(phf_verify_eval(w, slot, 100.0, 0.5, &k, NULL, NULL), PHF_E_DEGENERATE);
    ck_assert_str_eq(phf_constraint_str(PHF_CONSTRAINT_TURN_RATE), "turn rate");
}
END_TEST

/* ---- phf_verify_uav_extrema ----------------------------------------------- */

#define EXT_TOL 1e-6
#define DENSE 100000

/* The extremes over DENSE + 1 evenly spaced evaluations. */
static void dense_speed_turn(const phf_vec2 w[3], phf_vec2 slot, double vf, double *vmin, double *vmax,
                             double *wmax)
{
    int k;
    *vmin = INFINITY;
    *vmax = 0.0;
    *wmax = 0.0;
    for (k = 0; k <= DENSE; ++k) {
        phf_real speed, turn;
        ck_assert_ok(phf_verify_eval(w, slot, vf, (double)k / DENSE, NULL, &speed, &turn));
        *vmin = fmin(*vmin, speed);
        *vmax = fmax(*vmax, speed);
        *wmax = fmax(*wmax, fabs(turn));
    }
}

/* The enclosure holds against the dense extremes (up to the proofs' 1e-12
 * slack), the inner ends are attained where they say, and the outer ends
 * are within the tolerance of the dense extremes. */
static void check_extrema(const phf_vec2 w[3], phf_vec2 slot, double vf, const char *what, int i)
{
    phf_uav_extrema e;
    phf_real speed, turn;
    double vmin, vmax, wmax, eps = 1e-11;
    ck_assert_ok(phf_verify_uav_extrema(w, slot, vf, EXT_TOL, &e));
    dense_speed_turn(w, slot, vf, &vmin, &vmax, &wmax);
    ck_assert_msg(e.converged, "%s %d: not converged (%d questions)", what, i, e.questions);
    ck_assert(e.questions > 0 && e.questions <= 3 * 128);
    /* enclosure: cert_lo <= every value <= cert_hi */
    ck_assert_msg(e.speed_lo_cert <= vmin * (1 + eps) && vmax <= e.speed_hi_cert * (1 + eps) &&
                  wmax <= e.turn_rate_cert * (1 + eps) + 1e-15,
                  "%s %d: speed [%.17g, %.17g] |turn| %.17g not within [%.17g, %.17g], %.17g", what, i,
                  vmin, vmax, wmax, e.speed_lo_cert, e.speed_hi_cert, e.turn_rate_cert);
    ck_assert(e.speed_lo_cert <= e.speed_lo && e.speed_lo <= e.speed_hi && e.speed_hi <= e.speed_hi_cert &&
              e.turn_rate <= e.turn_rate_cert);
    /* inner ends: attained at their t */
    ck_assert_ok(phf_verify_eval(w, slot, vf, e.t_speed_lo, NULL, &speed, NULL));
    ck_assert(speed == e.speed_lo);
    ck_assert_ok(phf_verify_eval(w, slot, vf, e.t_speed_hi, NULL, &speed, NULL));
    ck_assert(speed == e.speed_hi);
    ck_assert_ok(phf_verify_eval(w, slot, vf, e.t_turn_rate, NULL, NULL, &turn));
    ck_assert(fabs(turn) == e.turn_rate);
    /* outer ends within the tolerance of the dense extremes (which are
     * within ~1e-9 of the true ones at 1e5 points) */
    ck_assert_msg(vmin - e.speed_lo_cert <= 1.01 * EXT_TOL * vmin && e.speed_hi_cert - vmax <= 1.01 * EXT_TOL * vmax
                  && e.turn_rate_cert - wmax <= 1.01 * EXT_TOL * wmax + 1e-12,
                  "%s %d: outer ends %.17g %.17g %.17g too far from dense %.17g %.17g %.17g", what, i,
                  e.speed_lo_cert, e.speed_hi_cert, e.turn_rate_cert, vmin, vmax, wmax);
}

START_TEST(extrema_enclose_dense_random_segments)
{
    phf_rng r;
    phf_vec2 w[3];
    int trial;
    phf_rng_seed(&r, 33u, 0u);
    for (trial = 0; trial < 20; ++trial) {
        phf_vec2 slot = phf_v2(test_uniform(&r, -0.8, 0.8), test_uniform(&r, -0.8, 0.8));
        random_w(&r, w);
        check_extrema(w, slot, 100.0, "random", trial);
    }
    {   /* the fast S-bend with a UAV ahead, and a straight segment (turn rate 0) */
        phf_vec2 s[3] = { { 1.0, 0.0 }, { 1.0, 0.6 }, { 1.0, -0.6 } };
        phf_vec2 line[3] = { { 3.0, 0.0 }, { 3.0, 0.0 }, { 3.0, 0.0 } };
        phf_uav_extrema e;
        check_extrema(s, phf_v2(0.5, 0.0), 100.0, "s-bend", 0);
        ck_assert_ok(phf_verify_uav_extrema(line, phf_v2(-0.3, 0.4), 100.0, EXT_TOL, &e));
        ck_assert(e.converged && e.turn_rate == 0.0 && e.turn_rate_cert <= 1e-12);
        ck_assert_close(e.speed_lo_cert, 100.0, 1e-4);
        ck_assert_close(e.speed_hi_cert, 100.0, 1e-4);
    }
}
END_TEST

static phf_plan_workspace ext_ws;
static phf_plan_result ext_res;

/* Every segment, every slot of paper pose 1's plan (G1, then G2: three PH
 * pieces per leg) and of pose 4's G2 plan, whose first leg has a piece
 * with one slow end (|w| from 0.2 to 4.6): there the verdicts' relative
 * slack (REL_SLACK of the largest coefficient) would pass a turn-rate
 * bound 0.3 % below the true maximum. */
static const struct { int pose, continuity, budget; } paper_cases[] = {
    { 0, PHF_CONTINUITY_G1, 300 }, { 0, PHF_CONTINUITY_G2, 300 }, { 3, PHF_CONTINUITY_G2, 0 }
};

/* Plans paper case i into ext_res (sc gets its scenario). */
static void plan_paper_case(int i, phf_scenario *sc)
{
    phf_plan_settings set;
    paper_pose_fill[paper_cases[i].pose](sc, &set);
    set.continuity = paper_cases[i].continuity;
    set.max_evaluations = paper_cases[i].budget;
    ck_assert_ok(phf_plan(sc, &set, &ext_ws, &ext_res));
}

START_TEST(extrema_enclose_dense_paper_segments)
{
    phf_scenario sc;
    int k, u, n = 0;
    plan_paper_case(_i, &sc);
    ck_assert(ext_res.n_segments >= 2);
    for (k = 0; k < ext_res.n_segments; ++k)
        for (u = 0; u < sc.formation.n_slots; ++u, ++n)
            check_extrema(ext_res.segment[k].w, sc.formation.slot[u], sc.formation.speed,
                          paper_pose_names[paper_cases[_i].pose], n);
}
END_TEST

/* The verdicts on the same paper segments: a limit just below a value the
 * UAV attains (phf_verify_eval at the extremum's t, 1e-9 relative below)
 * is refused, and one just above the certified bound (1e-6) is proven.
 * With the slack relative to the largest coefficient (the earlier rule),
 * a turn-rate limit 0.3 % below the attained maximum of pose 4's G2 piece
 * passed. */
START_TEST(verdicts_refuse_limits_below_attained_values)
{
    phf_scenario sc;
    int k, u, n_tested = 0;
    plan_paper_case(_i, &sc);
    for (k = 0; k < ext_res.n_segments; ++k)
        for (u = 0; u < sc.formation.n_slots; ++u) {
            const phf_vec2 *w = ext_res.segment[k].w;
            phf_vec2 sl = sc.formation.slot[u];
            double v = sc.formation.speed, om;
            phf_uav_extrema e;
            phf_check ck;
            ck_assert_ok(phf_verify_uav_extrema(w, sl, v, 1e-6, &e));
            ck_assert_int_eq(e.converged, 1);
            ck_assert_ok(phf_verify_eval(w, sl, v, e.t_turn_rate, NULL, NULL, &om));
            ck_assert_double_eq(fabs(om), e.turn_rate);
            ck_assert_ok(phf_verify_uav(w, sl, v, 0.0, 1e9, e.turn_rate * (1.0 - 1e-9), &ck));
            ck_assert_msg(!ck.ok && ck.which == PHF_CONSTRAINT_TURN_RATE, "segment %d slot %d: turn rate", k, u);
            ck_assert_ok(phf_verify_uav(w, sl, v, 0.0, e.speed_hi * (1.0 - 1e-9), 1e9, &ck));
            ck_assert_msg(!ck.ok && ck.which == PHF_CONSTRAINT_SPEED_MAX, "segment %d slot %d: speed max", k, u);
            ck_assert_ok(phf_verify_uav(w, sl, v, e.speed_lo * (1.0 + 1e-9), 1e9, 1e9, &ck));
            ck_assert_msg(!ck.ok && ck.which == PHF_CONSTRAINT_SPEED_MIN, "segment %d slot %d: speed min", k, u);
            ck_assert_ok(phf_verify_uav(w, sl, v, e.speed_lo_cert * (1.0 - 1e-6), e.speed_hi_cert * (1.0 + 1e-6),
                                        e.turn_rate_cert * (1.0 + 1e-6), &ck));
            ck_assert_msg(ck.ok, "segment %d slot %d: certified bounds not proven", k, u);
            ++n_tested;
        }
    ck_assert_int_gt(n_tested, 5);
}
END_TEST

/* speed_min = 0 asks nothing (speed >= 0 always holds): on a segment where
 * the UAV passes the centre of curvature (D has a double root, the
 * computed sigma^4 may dip below 0 near it) it must not be the broken
 * constraint. */
START_TEST(zero_speed_min_is_never_broken)
{
    const phf_vec2 w[3] = { { 1.0, 0.0 }, { 0.0, 1.0 }, { -1.0, 0.0 } };
    const phf_vec2 slot = { 0.0, 1.0 / 32.0 };
    phf_check ck;
    ck_assert_ok(phf_verify_uav(w, slot, 100.0, 0.0, 1e9, 1e9, &ck));
    ck_assert_int_ne(ck.which, PHF_CONSTRAINT_SPEED_MIN);
}
END_TEST

/* ---- Near-cusps: rounding far beyond any slack --------------------------- */

/* Adversarial near-cusps: w passes within eps (1e-2 .. 1e-6) of 0 inside
 * the segment, so sigma dips by 1e4..1e12 and the polynomials' rounding
 * (~1e-16 of their largest coefficient) exceeds the quantities there.
 * Each row: w, the slot (km), v_f (m/s), then the t of the largest exact
 * speed (m/s), |turn rate| (rad/s) and |kappa| (1/km) over a grid refined
 * around the slow point and those exact values (rational arithmetic over
 * these doubles; the speed is the double nearest to its square root).
 * tests/tools/near_cusp_truth.py prints this table. */
static const struct {
    double w[6], x, y, vf, t_speed, speed, t_turn, turn, t_kappa, kappa;
} near_cusps[] = {
    { { 0x1.0000000000000p+1, 0x0.0p+0, -0x1.5e79e79e79e7ap+1, -0x1.b6db6db6db6dbp-4, 0x1.0000000000000p+1, 0x1.0000000000000p-1 },
      0x1.eb851eb851eb8p-6, -0x1.999999999999ap-5, 0x1.e000000000000p+4, 0x1.3645a1cac0831p-2, 1740136765.6829834, 0x1.3645a1cac0831p-2, 29843097.663579144, 0x1.3645a1cac0831p-2, 994769962.85776114 },
    { { 0x1.0000000000000p+1, 0x0.0p+0, -0x1.618550a6f5f47p+1, -0x1.b6db6db6db6dbp-4, 0x1.0000000000000p+1, 0x1.0000000000000p-1 },
      0x0.0p+0, 0x1.999999999999ap-5, 0x1.e000000000000p+4, 0x1.3333fc86cebbbp-2, 1.0677707170123878e+18, 0x1.3333fc86cebbbp-2, 21355414340247756, 0x1.3333fc86cebbbp-2, 7.1184714467492518e+17 },
    { { 0x1.0000000000000p+1, 0x0.0p+0, -0x1.020d0998481fap+1, -0x1.e77c9092293a0p-3, 0x1.0000000000000p+1, 0x1.0000000000000p-1 },
      0x1.47ae147ae147bp-7, 0x1.47ae147ae147bp-7, 0x1.e000000000000p+4, 0x1.eb851eb851eb8p-2, 2190466.4667476895, 0x1.eb851eb851eb8p-2, 154887.86778995351, 0x1.eb851eb851eb8p-2, 5162928.9750879863 },
    { { 0x1.0000000000000p+1, 0x0.0p+0, -0x1.00008668db354p+1, -0x1.fff9b97d12fc3p-3, 0x1.0000000000000p+1, 0x1.0000000000000p-1 },
      -0x1.999999999999ap-5, 0x1.eb851eb851eb8p-6, 0x1.e000000000000p+4, 0x1.fffcdab191ddep-2, 3403245782261232.5, 0x1.fffcdab191ddep-2, 58365183655000.938, 0x1.fffcdab191ddep-2, 1945506121833364.5 },
    { { 0x1.0000000000000p+1, 0x0.0p+0, -0x1.61c49985f0347p+1, -0x1.29efe5d3968f6p-1, 0x1.0000000000000p+1, 0x1.0000000000000p-1 },
      0x1.999999999999ap-5, 0x0.0p+0, 0x1.e000000000000p+4, 0x1.667381d7dbf48p-1, 20404284076.017467, 0x1.667381d7dbf48p-1, 408085681.80706072, 0x1.667381d7dbf48p-1, 13602856050.67831 },
    { { 0x1.0000000000000p+1, 0x0.0p+0, -0x1.61860d96ed7d9p+1, -0x1.2aaa6770b66afp-1, 0x1.0000000000000p+1, 0x1.0000000000000p-1 },
      0x1.eb851eb851eb8p-6, -0x1.999999999999ap-5, 0x1.e000000000000p+4, 0x1.66665fb069bfbp-1, 5.133430755204223e+19, 0x1.66665fb069bfbp-1, 8.8037611144456474e+17, 0x1.66665fb069bfbp-1, 2.9345870381485494e+19 },
    { { 0x1.8000000000000p+0, 0x1.3333333333333p-2, -0x1.248e1200f5d4dp+1, -0x1.0e6c64c7cf2b3p-2, 0x1.4000000000000p+1, -0x1.999999999999ap-2 },
      0x0.0p+0, 0x1.999999999999ap-5, 0x1.e000000000000p+4, 0x1.333b107746887p-2, 34103002171224.199, 0x1.333b107746887p-2, 682060043425.08398, 0x1.333b107746887p-2, 22735334780836.133 },
    { { 0x1.8000000000000p+0, 0x1.3333333333333p-2, -0x1.fae147ae147aep+0, 0x1.999999999999cp-5, 0x1.4000000000000p+1, -0x1.999999999999ap-2 },
      0x1.47ae147ae147bp-7, 0x1.47ae147ae147bp-7, 0x1.e000000000000p+4, 0x1.f8d4fdf3b645ap-2, 4540953.9564082138, 0x1.f8d4fdf3b645ap-2, 321092.65790619404, 0x1.f8d4fdf3b645ap-2, 10703081.11865698 },
    { { 0x1.8000000000000p+0, 0x1.3333333333333p-2, -0x1.fffeb074a771cp+0, 0x1.999999999999cp-5, 0x1.4000000000000p+1, -0x1.999999999999ap-2 },
      -0x1.999999999999ap-5, 0x1.eb851eb851eb8p-6, 0x1.e000000000000p+4, 0x1.fffe2a3cea6c2p-2, 22470885348847536, 0x1.fffe2a3cea6c2p-2, 385372504422688, 0x1.fffe2a3cea6c2p-2, 12845750147422936 },
    { { 0x1.8000000000000p+0, 0x1.3333333333333p-2, -0x1.9e2be2be2be2bp+1, 0x1.9c09c09c09c08p-2, 0x1.4000000000000p+1, -0x1.999999999999ap-2 },
      0x1.999999999999ap-5, 0x0.0p+0, 0x1.e000000000000p+4, 0x1.664c2f837b4a2p-1, 1473662688715.6472, 0x1.664c2f837b4a2p-1, 29473253774.786499, 0x1.664c2f837b4a2p-1, 982441792477.09802 },
    { { 0x1.8000000000000p+0, 0x1.3333333333333p-2, -0x1.9e7a87a1667c5p+1, 0x1.9c0d7cddc7981p-2, 0x1.4000000000000p+1, -0x1.999999999999ap-2 },
      0x1.eb851eb851eb8p-6, -0x1.999999999999ap-5, 0x1.e000000000000p+4, 0x1.6666a98244e93p-1, 1.8739001711167053e+17, 0x1.6666a98244e93p-1, 3213712280448202, 0x1.6666a98244e93p-1, 1.0712374268160674e+17 },
    { { 0x1.8000000000000p+1, 0x1.0000000000000p+0, -0x1.dbac37ffd7d2fp+1, -0x1.792cd9a2d3833p-1, 0x1.0000000000000p+0, -0x1.0000000000000p+1 },
      0x0.0p+0, 0x1.999999999999ap-5, 0x1.e000000000000p+4, 0x1.3328b6d86ec18p-2, 29180226343.316448, 0x1.3328b6d86ec18p-2, 583604527.46632898, 0x1.3328b6d86ec18p-2, 19453484248.877632 },
    { { 0x1.8000000000000p+1, 0x1.0000000000000p+0, -0x1.db6dac10d51c1p+1, -0x1.79e75b3ff35ecp-1, 0x1.0000000000000p+0, -0x1.0000000000000p+1 },
      0x1.47ae147ae147bp-7, 0x1.47ae147ae147bp-7, 0x1.e000000000000p+4, 0x1.333339e92fd9ep-2, 3.9321622282430939e+19, 0x1.333339e92fd9ep-2, 2.7804585763162962e+18, 0x1.333339e92fd9ep-2, 9.2681952543876547e+19 },
    { { 0x1.8000000000000p+1, 0x1.0000000000000p+0, -0x1.fff8eb0bda6fdp+0, 0x1.00160f0424e4ap-1, 0x1.0000000000000p+0, -0x1.0000000000000p+1 },
      -0x1.999999999999ap-5, 0x1.eb851eb851eb8p-6, 0x1.e000000000000p+4, 0x1.0003eea209aaap-1, 4435336924995466, 0x1.0003eea209aaap-1, 76065400726709.297, 0x1.0003eea209aaap-1, 2535513357556836.5 },
    { { 0x1.8000000000000p+1, 0x1.0000000000000p+0, -0x1.cbf1dffd02171p+0, 0x1.11cd75c47ac43p+1, 0x1.0000000000000p+0, -0x1.0000000000000p+1 },
      0x1.999999999999ap-5, 0x0.0p+0, 0x1.e000000000000p+4, 0x1.66e978d4fdf3bp-1, 39794069.414345928, 0x1.66e978d4fdf3bp-1, 795881.72196782229, 0x1.66e978d4fdf3bp-1, 26529379.60955641 },
    { { 0x1.8000000000000p+1, 0x1.0000000000000p+0, -0x1.cf3b645a1cabfp+0, 0x1.0f3cf3cf3cf3cp+1, 0x1.0000000000000p+0, -0x1.0000000000000p+1 },
      0x1.eb851eb851eb8p-6, -0x1.999999999999ap-5, 0x1.e000000000000p+4, 0x1.6666595053549p-1, 19364912310609724, 0x1.6666595053549p-1, 332105506267832.31, 0x1.6666595053549p-1, 11070183542261078 }
};

/* A limit below a value the UAV attains must be refused, however far the
 * rounding is from resolving it.  Before the rounding bound the verdicts
 * passed such limits, even 1e-3 below. */
START_TEST(near_cusp_limits_below_attained_values_are_refused)
{
    static const double rel[] = { 1e-9, 1e-6, 1e-3 };
    int i, k;
    for (i = 0; i < (int)(sizeof near_cusps / sizeof near_cusps[0]); ++i) {
        const double *c = near_cusps[i].w;
        const phf_vec2 w[3] = { { c[0], c[1] }, { c[2], c[3] }, { c[4], c[5] } };
        phf_vec2 sl = phf_v2(near_cusps[i].x, near_cusps[i].y);
        double vf = near_cusps[i].vf;
        phf_check ck;
        for (k = 0; k < 3; ++k) {
            double f = 1.0 - rel[k];
            ck_assert_ok(phf_verify_uav(w, sl, vf, 0.0, near_cusps[i].speed * f, 1e30, &ck));
            ck_assert_msg(!ck.ok, "row %d: speed limit %g below %.17g passed", i, rel[k], near_cusps[i].speed);
            ck_assert_ok(phf_verify_uav(w, sl, vf, 0.0, 1e30, near_cusps[i].turn * f, &ck));
            ck_assert_msg(!ck.ok, "row %d: turn-rate limit %g below %.17g passed", i, rel[k], near_cusps[i].turn);
            ck_assert_ok(phf_verify_curvature(w, near_cusps[i].kappa * f, &ck));
            ck_assert_msg(!ck.ok, "row %d: kappa_max %g below %.17g passed", i, rel[k], near_cusps[i].kappa);
        }
    }
}
END_TEST

/* The extrema's certified outer ends enclose the exact values (the
 * speed's own rounding to a double allowed for). */
START_TEST(near_cusp_extrema_enclose_exact_values)
{
    int i;
    for (i = 0; i < (int)(sizeof near_cusps / sizeof near_cusps[0]); ++i) {
        const double *c = near_cusps[i].w;
        const phf_vec2 w[3] = { { c[0], c[1] }, { c[2], c[3] }, { c[4], c[5] } };
        phf_uav_extrema e;
        ck_assert_ok(phf_verify_uav_extrema(w, phf_v2(near_cusps[i].x, near_cusps[i].y), near_cusps[i].vf, 1e-6, &e));
        ck_assert_msg(e.speed_hi_cert >= near_cusps[i].speed * (1.0 - 0x1p-51),
                      "row %d: speed_hi_cert %.17g below the exact %.17g", i, e.speed_hi_cert, near_cusps[i].speed);
        ck_assert_msg(e.turn_rate_cert >= near_cusps[i].turn,
                      "row %d: turn_rate_cert %.17g below the exact %.17g", i, e.turn_rate_cert, near_cusps[i].turn);
    }
}
END_TEST

START_TEST(extrema_bad_inputs)
{
    phf_vec2 w[3] = { { 1, 0 }, { 1, 0.1 }, { 1, 0 } }, slot = { 0, 0 };
    phf_uav_extrema e;
    ck_assert_status(phf_verify_uav_extrema(NULL, slot, 100.0, 1e-6, &e), PHF_E_NULL);
    ck_assert_status(phf_verify_uav_extrema(w, slot, 100.0, 1e-6, NULL), PHF_E_NULL);
    ck_assert_status(phf_verify_uav_extrema(w, slot, 0.0, 1e-6, &e), PHF_E_BAD_ARG);
    ck_assert_status(phf_verify_uav_extrema(w, slot, 100.0, 0.0, &e), PHF_E_BAD_ARG);
    ck_assert_status(phf_verify_uav_extrema(w, slot, 100.0, NAN, &e), PHF_E_NONFINITE);
    w[0].x = w[1].x = w[2].x = 0.0;
    w[1].y = 0.0;
    ck_assert_status(phf_verify_uav_extrema(w, slot, 100.0, 1e-6, &e), PHF_E_DEGENERATE);
    ck_assert_int_eq((int)phf_sizeof_uav_extrema(), (int)sizeof(phf_uav_extrema));
    ck_assert_int_eq((int)phf_sizeof_check(), (int)sizeof(phf_check));
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("verify");
    TCase *tc = tcase_create("verify");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, eval_matches_finite_differences_of_positions);
    tcase_add_test(tc, certified_verdicts_are_sound_and_tight);
    tcase_add_test(tc, kappa_prime_term_is_checked);
    tcase_add_test(tc, bad_inputs);
    tcase_add_test(tc, extrema_enclose_dense_random_segments);
    tcase_add_loop_test(tc, extrema_enclose_dense_paper_segments, 0,
                        (int)(sizeof paper_cases / sizeof paper_cases[0]));
    tcase_add_loop_test(tc, verdicts_refuse_limits_below_attained_values, 0,
                        (int)(sizeof paper_cases / sizeof paper_cases[0]));
    tcase_add_test(tc, zero_speed_min_is_never_broken);
    tcase_add_test(tc, near_cusp_limits_below_attained_values_are_refused);
    tcase_add_test(tc, near_cusp_extrema_enclose_exact_values);
    tcase_add_test(tc, extrema_bad_inputs);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
