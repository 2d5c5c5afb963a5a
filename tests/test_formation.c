/* test_formation.c -- formation curvature bounds (paper Eqs. 7-18) and the
 * exact per-UAV kinematics, against hand-solved closed forms, circle
 * geometry and finite differences of the UAV positions along a centre path
 * with polynomial curvature (integrated here by Gauss-Legendre quadrature). */
#include "check_util.h"
#include "phf/phf_formation.h"

/* ---- Fixtures ------------------------------------------------------------ */
static phf_uav_limits paper_limits(void)
{
    phf_uav_limits l;
    l.speed_min = 80.0;
    l.speed_max = 125.0;
    l.turn_rate_max = 0.1;
    return l;
}

/* The seed paper's three-UAV formation. */
static phf_formation paper_formation(void)
{
    phf_formation f;
    int i;
    memset(&f, 0, sizeof f);
    f.n_slots = 3;
    f.slot[0] = phf_v2(0.5, 0.0);
    f.slot[1] = phf_v2(-0.3, 0.4);
    f.slot[2] = phf_v2(-0.3, -0.4);
    for (i = 0; i < 3; ++i) f.uav[i] = paper_limits();
    f.speed = 100.0;
    f.safety_radius = 0.6;
    return f;
}

static phf_centre_state centre(double x, double y, double heading, double kappa, double dkappa)
{
    phf_centre_state c;
    c.pos = phf_v2(x, y);
    c.heading = heading;
    c.kappa = kappa;
    c.dkappa = dkappa;
    return c;
}

static double wrap(double a)
{
    while (a > PHF_PI) a -= 2.0 * PHF_PI;
    while (a <= -PHF_PI) a += 2.0 * PHF_PI;
    return a;
}

/* Q of slot (x, y) at centre curvature k, written out here. */
static double q_of(phf_vec2 p, double k)
{
    double a = 1.0 - k * p.y, b = k * p.x;
    return a * a + b * b;
}

/* ---- The linearised bound (Eq. 18) --------------------------------------- */
START_TEST(paper_kappa_max_is_0_45)
{
    phf_formation f = paper_formation();
    phf_kappa_detail d;
    phf_real k = -1.0;
    ck_assert_ok(phf_formation_validate(&f));
    ck_assert_ok(phf_formation_kappa_max(&f, &k, &d));
    ck_assert_close(k, 0.45, 1e-15);
    /* C = min(1.25^2 - 1, 1 - 0.8^2) = 0.36 is the V_min side; slot 1 (y > 0)
     * meets it in a left turn; the turn rate gives 1000 * 0.1 / 125 = 0.8. */
    ck_assert_int_eq(d.slot, 1);
    ck_assert_int_eq(d.limit, PHF_LIMIT_SPEED_MIN);
    ck_assert_int_eq(d.turn_sign, 1);
    ck_assert_close(d.kappa_turn, 0.8, 1e-15);
    ck_assert_close(d.kappa_speed, 0.45, 1e-15);
    /* Without the detail pointer the same value. */
    ck_assert_ok(phf_formation_kappa_max(&f, &k, NULL));
    ck_assert_close(k, 0.45, 1e-15);
}
END_TEST

START_TEST(per_slot_limits_pick_the_binding_slot)
{
    phf_formation f = paper_formation();
    phf_kappa_detail d;
    phf_real k;
    /* Slot 1 generous (C = min(3, 0.64) -> 0.64 / 0.8 = 0.8), slot 2 tight
     * (90..110: C = min(0.21, 0.19) -> 0.19 / 0.8 = 0.2375, V_min side, met by
     * a right turn since y < 0). */
    f.uav[1].speed_min = 60.0; f.uav[1].speed_max = 200.0;
    f.uav[2].speed_min = 90.0; f.uav[2].speed_max = 110.0;
    ck_assert_ok(phf_formation_kappa_max(&f, &k, &d));
    ck_assert_close(k, 0.19 / 0.8, 1e-15);
    ck_assert_int_eq(d.slot, 2);
    ck_assert_int_eq(d.limit, PHF_LIMIT_SPEED_MIN);
    ck_assert_int_eq(d.turn_sign, -1);
    /* Slot 2's band shifted up: the V_max side binds (C = min(0.1025, 0.2775)),
     * reached by a left turn, which puts the y < 0 slot outside. */
    f.uav[2].speed_min = 85.0; f.uav[2].speed_max = 105.0;
    ck_assert_ok(phf_formation_kappa_max(&f, &k, &d));
    ck_assert_close(k, 0.1025 / 0.8, 1e-15);
    ck_assert_int_eq(d.slot, 2);
    ck_assert_int_eq(d.limit, PHF_LIMIT_SPEED_MAX);
    ck_assert_int_eq(d.turn_sign, 1);
    /* Slot 0 (y = 0, no speed term) with a poor turn rate: 1000 * 0.01 / 125. */
    f.uav[0].turn_rate_max = 0.01;
    ck_assert_ok(phf_formation_kappa_max(&f, &k, &d));
    ck_assert_close(k, 0.08, 1e-15);
    ck_assert_int_eq(d.slot, 0);
    ck_assert_int_eq(d.limit, PHF_LIMIT_TURN_RATE);
    ck_assert_int_eq(d.turn_sign, 0);
    ck_assert_close(d.kappa_turn, 0.08, 1e-15);
    ck_assert_close(d.kappa_speed, 0.1025 / 0.8, 1e-15);
}
END_TEST

START_TEST(single_uav_on_the_axis_has_only_the_turn_bound)
{
    phf_formation f = paper_formation();
    phf_kappa_detail d;
    phf_real k;
    f.n_slots = 1;
    f.slot[0] = phf_v2(0.0, 0.0);
    ck_assert_ok(phf_formation_kappa_max(&f, &k, &d));
    ck_assert_close(k, 0.8, 1e-15);
    ck_assert(d.kappa_speed < 0.0);
    ck_assert_int_eq(d.limit, PHF_LIMIT_TURN_RATE);
    /* Exact: no speed bound at the centre, steady turn rate 1000 omega / V_f. */
    ck_assert_ok(phf_formation_kappa_exact(&f, &k, &d));
    ck_assert_close(k, 1.0, 1e-15);
    ck_assert(d.kappa_speed < 0.0);
}
END_TEST

START_TEST(infeasible_formations)
{
    phf_formation f = paper_formation();
    phf_kappa_detail d;
    phf_real k;
    /* Too fast for every UAV: the first slot is reported. */
    f.speed = 130.0;
    ck_assert_ok(phf_formation_validate(&f));
    k = 1.0;
    ck_assert_status(phf_formation_kappa_max(&f, &k, &d), PHF_E_INFEASIBLE);
    ck_assert(k == 0.0);
    ck_assert_int_eq(d.slot, 0);
    ck_assert_int_eq(d.limit, PHF_LIMIT_SPEED_MAX);
    k = 1.0;
    ck_assert_status(phf_formation_kappa_exact(&f, &k, &d), PHF_E_INFEASIBLE);
    ck_assert(k == 0.0);
    /* At V_min exactly: C = 0, no turn possible. */
    f.speed = 80.0;
    k = 1.0;
    ck_assert_status(phf_formation_kappa_max(&f, &k, &d), PHF_E_INFEASIBLE);
    ck_assert(k == 0.0);
    ck_assert_int_eq(d.limit, PHF_LIMIT_SPEED_MIN);
    /* At V_max exactly, also infeasible. */
    f.speed = 125.0;
    ck_assert_status(phf_formation_kappa_max(&f, &k, NULL), PHF_E_INFEASIBLE);
    /* One slot's band excludes V_f: that slot is named. */
    f = paper_formation();
    f.uav[2].speed_min = 105.0;
    k = 1.0;
    ck_assert_status(phf_formation_kappa_max(&f, &k, &d), PHF_E_INFEASIBLE);
    ck_assert(k == 0.0);
    ck_assert_int_eq(d.slot, 2);
    ck_assert_int_eq(d.limit, PHF_LIMIT_SPEED_MIN);
    ck_assert_status(phf_formation_kappa_exact(&f, &k, &d), PHF_E_INFEASIBLE);
    ck_assert_int_eq(d.slot, 2);
}
END_TEST

START_TEST(invalid_inputs)
{
    phf_formation f = paper_formation(), g;
    phf_uav_limits l = paper_limits();
    phf_real k = 1.0;
    ck_assert_status(phf_formation_validate(NULL), PHF_E_NULL);
    ck_assert_status(phf_formation_kappa_max(NULL, &k, NULL), PHF_E_NULL);
    ck_assert_status(phf_formation_kappa_max(&f, NULL, NULL), PHF_E_NULL);
    ck_assert_status(phf_formation_kappa_exact(&f, NULL, NULL), PHF_E_NULL);
    ck_assert_status(phf_uav_limits_validate(NULL), PHF_E_NULL);
    ck_assert_ok(phf_uav_limits_validate(&l));

    g = f; g.n_slots = 0;                 ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.n_slots = -3;                ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.n_slots = PHF_MAX_SLOTS + 1; ck_assert_status(phf_formation_validate(&g), PHF_E_CAPACITY);
    g = f; g.slot[1].x = NAN;             ck_assert_status(phf_formation_validate(&g), PHF_E_NONFINITE);
    g = f; g.slot[2].y = INFINITY;        ck_assert_status(phf_formation_validate(&g), PHF_E_NONFINITE);
    g = f; g.speed = NAN;                 ck_assert_status(phf_formation_validate(&g), PHF_E_NONFINITE);
    g = f; g.safety_radius = INFINITY;    ck_assert_status(phf_formation_validate(&g), PHF_E_NONFINITE);
    g = f; g.uav[1].speed_max = NAN;      ck_assert_status(phf_formation_validate(&g), PHF_E_NONFINITE);
    g = f; g.uav[2].turn_rate_max = -INFINITY; ck_assert_status(phf_formation_validate(&g), PHF_E_NONFINITE);
    g = f; g.uav[0].speed_min = 125.0;    ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.uav[0].speed_min = 130.0;    ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.uav[1].speed_min = 0.0;      ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.uav[2].turn_rate_max = 0.0;  ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.speed = 0.0;                 ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.speed = -100.0;              ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.safety_radius = -1.0;        ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.safety_radius = 0.49;        ck_assert_status(phf_formation_validate(&g), PHF_E_BAD_ARG);
    g = f; g.safety_radius = 0.5;         ck_assert_ok(phf_formation_validate(&g)); /* |(-0.3, 0.4)| = 0.5 */
    g = f; g.slot[2] = g.slot[0];         ck_assert_status(phf_formation_validate(&g), PHF_E_DEGENERATE);
    /* The status is passed through, with the output zeroed. */
    g = f; g.slot[1].x = NAN; k = 1.0;
    ck_assert_status(phf_formation_kappa_max(&g, &k, NULL), PHF_E_NONFINITE);
    ck_assert(k == 0.0);
    /* Entries past n_slots are not read. */
    g = f; g.slot[5].x = NAN; g.uav[6].speed_min = -1.0;
    ck_assert_ok(phf_formation_validate(&g));
    /* A full formation is fine. */
    g = f; g.n_slots = PHF_MAX_SLOTS;
    {
        int i;
        for (i = 0; i < PHF_MAX_SLOTS; ++i) {
            g.slot[i] = phf_v2(0.05 * i, -0.02 * i);
            g.uav[i] = paper_limits();
        }
    }
    ck_assert_ok(phf_formation_validate(&g));
    ck_assert_ok(phf_formation_kappa_max(&g, &k, NULL));
}
END_TEST

/* ---- The exact bound ----------------------------------------------------- */
START_TEST(paper_exact_bound_is_the_quadratic_root)
{
    phf_formation f = paper_formation();
    phf_kappa_detail d;
    phf_real k;
    /* Slot 1, left turn: 1 - 0.8 k + 0.25 k^2 = 0.64  ->  0.25 k^2 - 0.8 k + 0.36 = 0. */
    double a = 0.25, b = -0.8, c = 0.36;
    double root = (-b - sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
    /* The other candidates, by hand: slot 1 right turn 0.25 k^2 + 0.8 k - 0.5625 = 0,
     * slot 0: 1 + 0.25 k^2 = 1.5625. */
    double outer = (-0.8 + sqrt(0.64 + 0.5625)) / 0.5, ahead = 1.5;
    ck_assert_ok(phf_formation_kappa_exact(&f, &k, &d));
    ck_assert_close(root, 0.5417, 1e-4);
    ck_assert_close(k, root, 1e-14);
    ck_assert(k < outer && outer < ahead);
    ck_assert_int_eq(d.slot, 1);
    ck_assert_int_eq(d.limit, PHF_LIMIT_SPEED_MIN);
    ck_assert_int_eq(d.turn_sign, 1);
    ck_assert_close(d.kappa_turn, 1.0, 1e-15);
    ck_assert_close(d.kappa_speed, root, 1e-14);
    /* At the bound slot 1 flies at V_min exactly. */
    ck_assert_close(100.0 * sqrt(q_of(f.slot[1], k)), 80.0, 1e-11);
    /* With V_min out of the way the right turn binds, then slot 0. */
    f.uav[1].speed_min = f.uav[2].speed_min = 40.0;
    ck_assert_ok(phf_formation_kappa_exact(&f, &k, &d));
    ck_assert_close(k, outer, 1e-14);
    ck_assert_int_eq(d.slot, 1);
    ck_assert_int_eq(d.limit, PHF_LIMIT_SPEED_MAX);
    ck_assert_int_eq(d.turn_sign, -1);
    f.n_slots = 1;
    ck_assert_ok(phf_formation_kappa_exact(&f, &k, &d));
    ck_assert_close(k, 1.0, 1e-15);           /* turn rate 1.0 < 1.5 */
    ck_assert_int_eq(d.limit, PHF_LIMIT_TURN_RATE);
    ck_assert_close(d.kappa_speed, ahead, 1e-15);
}
END_TEST

static void random_formation(phf_rng *r, phf_formation *f)
{
    int i;
    memset(f, 0, sizeof *f);
    f->n_slots = 1 + (int)phf_rng_below(r, PHF_MAX_SLOTS);
    f->speed = 100.0;
    f->safety_radius = 1.5;
    for (i = 0; i < f->n_slots; ++i) {
        f->slot[i] = phf_v2(test_uniform(r, -1.0, 1.0), test_uniform(r, -1.0, 1.0));
        f->uav[i].speed_min = test_uniform(r, 50.0, 98.0);
        f->uav[i].speed_max = test_uniform(r, 102.0, 200.0);
        f->uav[i].turn_rate_max = test_uniform(r, 0.03, 0.3);
    }
}

/* Worst relative speed violation of a slot over kappa in [lo, hi], exact,
 * using the convexity of Q in kappa: the maximum is at an end, the minimum
 * at an end or at the vertex y / r^2. */
static double speed_violation_on(const phf_formation *f, int i, double lo, double hi)
{
    phf_vec2 p = f->slot[i];
    double r2 = p.x * p.x + p.y * p.y, qmin, qmax, vmin, vmax;
    double qlo = q_of(p, lo), qhi = q_of(p, hi);
    qmax = fmax(qlo, qhi);
    qmin = fmin(qlo, qhi);
    if (r2 > 0.0 && p.y / r2 > lo && p.y / r2 < hi) qmin = fmin(qmin, q_of(p, p.y / r2));
    vmin = f->speed * sqrt(qmin);
    vmax = f->speed * sqrt(qmax);
    return fmax((f->uav[i].speed_min - vmin) / f->uav[i].speed_min,
                (vmax - f->uav[i].speed_max) / f->uav[i].speed_max);
}

START_TEST(exact_bound_is_tight_on_random_formations)
{
    phf_rng r;
    int t, i, lin_vmax_broken = 0;
    phf_rng_seed(&r, 2024u, 7u);
    for (t = 0; t < 2000; ++t) {
        phf_formation f;
        phf_kappa_detail d;
        phf_real k, kl;
        double worst = -1.0, edge;
        random_formation(&r, &f);
        ck_assert_ok(phf_formation_kappa_exact(&f, &k, &d));
        ck_assert(k > 0.0);
        for (i = 0; i < f.n_slots; ++i) {
            worst = fmax(worst, speed_violation_on(&f, i, -k, k));
            /* Steady turn: every UAV turns at V_f kappa. */
            ck_assert(f.speed * k / 1000.0 <= f.uav[i].turn_rate_max * (1.0 + 1e-14));
        }
        ck_assert_msg(worst <= 1e-13, "violation %g inside the exact bound", worst);
        /* Tight: the binding slot is on its limit at the bound, and just past
         * it the limit is broken. */
        if (d.limit == PHF_LIMIT_TURN_RATE) {
            ck_assert_close(f.speed * k / 1000.0, f.uav[d.slot].turn_rate_max, 1e-15);
        } else {
            double ks = d.turn_sign * k, past = ks * (1.0 + 1e-7);
            double v = f.speed * sqrt(q_of(f.slot[d.slot], ks));
            double bound = d.limit == PHF_LIMIT_SPEED_MIN ? f.uav[d.slot].speed_min
                                                          : f.uav[d.slot].speed_max;
            ck_assert_close(v, bound, 1e-10);
            edge = speed_violation_on(&f, d.slot, fmin(ks, past), fmax(ks, past));
            ck_assert(edge > 0.0);
        }
        /* The linearised bound always keeps V_min (the dropped term is >= 0);
         * V_max it may break. */
        ck_assert_ok(phf_formation_kappa_max(&f, &kl, NULL));
        for (i = 0; i < f.n_slots; ++i) {
            phf_vec2 p = f.slot[i];
            double r2 = p.x * p.x + p.y * p.y;
            double qmin = fmin(q_of(p, -kl), q_of(p, kl));
            if (r2 > 0.0 && fabs(p.y / r2) < kl) qmin = fmin(qmin, q_of(p, p.y / r2));
            ck_assert(f.speed * sqrt(qmin) >= f.uav[i].speed_min * (1.0 - 1e-13));
            if (f.speed * sqrt(fmax(q_of(p, -kl), q_of(p, kl))) > f.uav[i].speed_max)
                ++lin_vmax_broken;
        }
    }
    /* Random formations with large x often exceed V_max at the paper's bound. */
    ck_assert_int_gt(lin_vmax_broken, 0);
}
END_TEST

START_TEST(paper_bound_on_a_circle_keeps_every_band)
{
    /* Honest check of sufficiency: the paper's formation on circles of
     * curvature +-0.45 1/km, exact kinematics. */
    phf_formation f = paper_formation();
    phf_uav_state st[PHF_MAX_SLOTS];
    phf_real k, worst;
    int s, i, slot, lim;
    ck_assert_ok(phf_formation_kappa_max(&f, &k, NULL));
    for (s = -1; s <= 1; s += 2) {
        phf_centre_state c = centre(3.0, -2.0, 0.7, s * k, 0.0);
        ck_assert_ok(phf_formation_check(&f, &c, st, &worst, &slot, &lim));
        ck_assert(worst <= 0.0);
        for (i = 0; i < 3; ++i) {
            ck_assert(st[i].speed >= 80.0 && st[i].speed <= 125.0);
            ck_assert(fabs(st[i].turn_rate) <= 0.1);
        }
    }
    /* The inside slot: 100 sqrt(0.64 + 0.2025 * 0.25) = 83.10 m/s (3.9 % margin);
     * the outside one 100 sqrt(1.36 + 0.050625) = 118.77 m/s. */
    {
        phf_centre_state c = centre(0.0, 0.0, 0.0, k, 0.0);
        ck_assert_ok(phf_formation_check(&f, &c, st, &worst, &slot, &lim));
        ck_assert_close(st[1].speed, 100.0 * sqrt(0.690625), 1e-11);
        ck_assert_close(st[2].speed, 100.0 * sqrt(1.410625), 1e-11);
        ck_assert_int_eq(slot, 1);
        ck_assert_int_eq(lim, PHF_LIMIT_SPEED_MIN);
    }
    /* But the linearised bound is not sufficient in general: at V_f = 120 the
     * V_max side binds and the dropped kappa^2 r^2 term pushes the outer UAV
     * over V_max, while the exact bound keeps it on V_max. */
    f.speed = 120.0;
    ck_assert_ok(phf_formation_kappa_max(&f, &k, NULL));
    {
        phf_centre_state c = centre(0.0, 0.0, 0.0, -k, 0.0);
        ck_assert_ok(phf_formation_check(&f, &c, st, &worst, &slot, &lim));
        ck_assert(worst > 0.0);
        ck_assert_int_eq(slot, 1);
        ck_assert_int_eq(lim, PHF_LIMIT_SPEED_MAX);
        ck_assert(st[1].speed > 125.0);
    }
    ck_assert_ok(phf_formation_kappa_exact(&f, &k, NULL));
    for (s = -1; s <= 1; s += 2) {
        phf_centre_state c = centre(0.0, 0.0, 0.0, s * k, 0.0);
        ck_assert_ok(phf_formation_check(&f, &c, st, &worst, &slot, &lim));
        ck_assert(worst <= 1e-14);
    }
}
END_TEST

/* ---- Per-UAV kinematics --------------------------------------------------- */
START_TEST(circle_kinematics_match_geometry)
{
    /* On a circle every UAV circles the same centre of curvature at the same
     * angular rate V_f kappa: radius |slot - (0, 1/kappa)|, velocity normal to
     * the radius. */
    phf_rng r;
    int t;
    phf_rng_seed(&r, 5u, 2u);
    for (t = 0; t < 500; ++t) {
        double kappa = test_uniform(&r, -2.0, 2.0), th = test_uniform(&r, -3.0, 3.0);
        double vf = test_uniform(&r, 30.0, 200.0);
        phf_vec2 p = phf_v2(test_uniform(&r, -1.0, 1.0), test_uniform(&r, -1.0, 1.0));
        phf_centre_state c = centre(test_uniform(&r, -50, 50), test_uniform(&r, -50, 50), th, kappa, 0.0);
        phf_uav_state u;
        double cx, cy, rad, ang, expect_heading;
        if (fabs(kappa) < 1e-3) continue;
        ck_assert_ok(phf_uav_state_exact(p, vf, &c, &u));
        /* Centre of curvature in the world frame, and the UAV's position. */
        cx = c.pos.x - sin(th) / kappa;
        cy = c.pos.y + cos(th) / kappa;
        ck_assert_close(u.pos.x, c.pos.x + p.x * cos(th) - p.y * sin(th), 1e-12);
        ck_assert_close(u.pos.y, c.pos.y + p.x * sin(th) + p.y * cos(th), 1e-12);
        rad = hypot(u.pos.x - cx, u.pos.y - cy);
        ck_assert_close(u.speed, fabs(kappa) * rad * vf, 1e-11 * u.speed);
        ck_assert_close(u.turn_rate, vf * kappa / 1000.0, 1e-14 * fabs(u.turn_rate));
        ang = atan2(u.pos.y - cy, u.pos.x - cx);
        expect_heading = ang + (kappa > 0 ? PHF_PI / 2 : -PHF_PI / 2);
        ck_assert_close(wrap(u.heading - expect_heading), 0.0, 1e-10);
        ck_assert(u.heading > -PHF_PI && u.heading <= PHF_PI);
    }
}
END_TEST

/* A centre path with curvature k(s) = K0 + K1 s + K2 s^2 from the origin,
 * heading TH0: theta(s) in closed form, position by 10-point Gauss-Legendre
 * over sub-intervals of at most 0.05 km (error far below 1e-14 km). */
#define K0 0.1
#define K1 0.2
#define K2 (-0.05)
#define TH0 0.3
static double path_theta(double s) { return TH0 + s * (K0 + s * (K1 / 2.0 + s * K2 / 3.0)); }
static double path_kappa(double s) { return K0 + s * (K1 + s * K2); }
static double path_dkappa(double s) { return K1 + 2.0 * K2 * s; }

static void tangent_integral(double a, double b, double *ix, double *iy)
{
    static const double xg[5] = { 0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                                  0.8650633666889845, 0.9739065285171717 };
    static const double wg[5] = { 0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                                  0.1494513491505806, 0.0666713443086881 };
    int n = (int)ceil(fabs(b - a) / 0.05), j, m;
    double h, sx = 0.0, sy = 0.0;
    if (n < 1) n = 1;
    h = (b - a) / n;
    for (j = 0; j < n; ++j) {
        double mid = a + (j + 0.5) * h, half = 0.5 * h;
        for (m = 0; m < 5; ++m) {
            double u1 = mid - half * xg[m], u2 = mid + half * xg[m];
            sx += half * wg[m] * (cos(path_theta(u1)) + cos(path_theta(u2)));
            sy += half * wg[m] * (sin(path_theta(u1)) + sin(path_theta(u2)));
        }
    }
    *ix = sx;
    *iy = sy;
}

/* UAV position at centre arc length s + ds, relative to the centre at s. */
static phf_vec2 uav_rel(phf_vec2 p, double s, double ds)
{
    double ix, iy, th = path_theta(s + ds);
    tangent_integral(s, s + ds, &ix, &iy);
    return phf_v2(ix + p.x * cos(th) - p.y * sin(th), iy + p.x * sin(th) + p.y * cos(th));
}

/* First and second derivatives of the UAV position in s (fourth-order
 * central differences, step h km). */
static void fd_derivs(phf_vec2 p, double s, double h, double d1[2], double d2[2])
{
    phf_vec2 m2 = uav_rel(p, s, -2 * h), m1 = uav_rel(p, s, -h), z = uav_rel(p, s, 0.0);
    phf_vec2 p1 = uav_rel(p, s, h), p2 = uav_rel(p, s, 2 * h);
    d1[0] = (m2.x - 8 * m1.x + 8 * p1.x - p2.x) / (12 * h);
    d1[1] = (m2.y - 8 * m1.y + 8 * p1.y - p2.y) / (12 * h);
    d2[0] = (-m2.x + 16 * m1.x - 30 * z.x + 16 * p1.x - p2.x) / (12 * h * h);
    d2[1] = (-m2.y + 16 * m1.y - 30 * z.y + 16 * p1.y - p2.y) / (12 * h * h);
}

START_TEST(exact_kinematics_match_finite_differences)
{
    static const double slots[6][2] = { { 0.5, 0.0 }, { -0.3, 0.4 }, { -0.3, -0.4 },
                                        { 1.0, 0.0 }, { 0.8, 0.6 }, { 0.0, -0.9 } };
    const double vf = 100.0, h = 0.01;
    int i, j;
    double max_err_turn = 0.0, max_gap_ahead = 0.0;
    for (j = 0; j <= 16; ++j) {
        double s = 0.25 * j;
        /* The centre's own position by quadrature from the origin. */
        double cx, cy;
        phf_centre_state c;
        tangent_integral(0.0, s, &cx, &cy);
        c = centre(cx, cy, path_theta(s), path_kappa(s), path_dkappa(s));
        for (i = 0; i < 6; ++i) {
            phf_vec2 p = phf_v2(slots[i][0], slots[i][1]);
            phf_uav_state u, a;
            double d1[2], d2[2], sp, hd, tr, ix, iy;
            phf_vec2 rel;
            ck_assert_ok(phf_uav_state_exact(p, vf, &c, &u));
            ck_assert_ok(phf_uav_state_approx(p, vf, &c, &a));
            fd_derivs(p, s, h, d1, d2);
            sp = vf * hypot(d1[0], d1[1]);                    /* |dp/ds| km/km * V_f */
            hd = atan2(d1[1], d1[0]);
            tr = (d1[0] * d2[1] - d1[1] * d2[0]) / (d1[0] * d1[0] + d1[1] * d1[1]) * vf / 1000.0;
            rel = uav_rel(p, s, 0.0);
            tangent_integral(0.0, s, &ix, &iy);
            ck_assert_close(u.pos.x, ix + rel.x, 1e-12);
            ck_assert_close(u.pos.y, iy + rel.y, 1e-12);
            ck_assert_close(a.pos.x, u.pos.x, 0.0);
            /* Observed FD errors: <= 1e-8 m/s, 1e-10 rad, 3e-12 rad/s. */
            ck_assert_close(u.speed, sp, 1e-7);
            ck_assert_close(wrap(u.heading - hd), 0.0, 1e-9);
            ck_assert_close(u.turn_rate, tr, 1e-10);
            max_err_turn = fmax(max_err_turn, fabs(u.turn_rate - tr));
            if (p.x > 0.0 && fabs(c.dkappa) > 0.05)
                max_gap_ahead = fmax(max_gap_ahead, fabs(a.turn_rate - tr));
            /* The approximation's speed and heading are off whenever kappa x != 0. */
            if (fabs(c.kappa * p.x) > 0.05) {
                ck_assert(fabs(wrap(a.heading - hd)) > 1e4 * 1e-9);
                ck_assert(fabs(a.speed - sp) > 1e4 * 1e-7);
            }
        }
    }
    /* The kappa' term of a UAV ahead of the centre is real: the paper's
     * V_f kappa misses it by far more than the finite-difference error. */
    ck_assert_msg(max_gap_ahead > 1e6 * 1e-10, "approximation gap %g", max_gap_ahead);
    ck_assert(max_err_turn < 1e-10);
}
END_TEST

START_TEST(slot_ahead_turn_rate_by_hand)
{
    /* (0.5, 0) at kappa 0.1, kappa' 0.2: Q = 1.0025, turn rate
     * 100 (0.1 + 0.5 * 0.2 / 1.0025) / 1000; the approximation says 0.01. */
    phf_centre_state c = centre(0.0, 0.0, 0.0, 0.1, 0.2);
    phf_uav_state u, a;
    ck_assert_ok(phf_uav_state_exact(phf_v2(0.5, 0.0), 100.0, &c, &u));
    ck_assert_ok(phf_uav_state_approx(phf_v2(0.5, 0.0), 100.0, &c, &a));
    ck_assert_close(u.turn_rate, 0.1 * (0.1 + 0.1 / 1.0025), 1e-16);
    ck_assert_close(u.speed, 100.0 * sqrt(1.0025), 1e-12);
    ck_assert_close(u.heading, atan(0.05), 1e-15);
    ck_assert_close(a.turn_rate, 0.01, 1e-17);
    ck_assert_close(a.speed, 100.0, 0.0);
    ck_assert_close(a.heading, 0.0, 0.0);
    /* The approximation's speed V_f (1 - kappa y). */
    ck_assert_ok(phf_uav_state_approx(phf_v2(-0.3, 0.4), 100.0, &c, &a));
    ck_assert_close(a.speed, 96.0, 1e-12);
}
END_TEST

START_TEST(kinematics_bad_inputs)
{
    phf_centre_state c = centre(0.0, 0.0, 0.0, 0.5, 0.0);
    phf_uav_state u;
    phf_vec2 p = phf_v2(0.1, 0.2);
    ck_assert_status(phf_uav_state_exact(p, 100.0, NULL, &u), PHF_E_NULL);
    ck_assert_status(phf_uav_state_exact(p, 100.0, &c, NULL), PHF_E_NULL);
    ck_assert_status(phf_uav_state_approx(p, 100.0, NULL, &u), PHF_E_NULL);
    ck_assert_status(phf_uav_state_exact(p, 0.0, &c, &u), PHF_E_BAD_ARG);
    ck_assert_status(phf_uav_state_approx(p, -1.0, &c, &u), PHF_E_BAD_ARG);
    ck_assert_status(phf_uav_state_exact(p, NAN, &c, &u), PHF_E_NONFINITE);
    ck_assert_status(phf_uav_state_exact(phf_v2(NAN, 0.0), 100.0, &c, &u), PHF_E_NONFINITE);
    c.dkappa = INFINITY;
    ck_assert_status(phf_uav_state_exact(p, 100.0, &c, &u), PHF_E_NONFINITE);
    ck_assert_status(phf_uav_state_approx(p, 100.0, &c, &u), PHF_E_NONFINITE);
    c.dkappa = 0.0; c.heading = NAN;
    ck_assert_status(phf_uav_state_exact(p, 100.0, &c, &u), PHF_E_NONFINITE);
    /* The slot at the centre of curvature: (0, 0.5) with kappa 2. */
    c = centre(0.0, 0.0, 0.0, 2.0, 0.3);
    ck_assert_status(phf_uav_state_exact(phf_v2(0.0, 0.5), 100.0, &c, &u), PHF_E_DEGENERATE);
    /* Just beyond it the UAV flies backwards relative to the centre: fine. */
    c.kappa = 2.5;
    ck_assert_ok(phf_uav_state_exact(phf_v2(0.0, 0.5), 100.0, &c, &u));
    ck_assert_close(u.speed, 25.0, 1e-12);
    ck_assert_close(fabs(u.heading), PHF_PI, 1e-15);
}
END_TEST

/* ---- Limits and the graded penalty ---------------------------------------- */
START_TEST(limit_violation_is_graded)
{
    phf_uav_limits l = paper_limits();
    phf_uav_state s;
    phf_real v;
    int lim;
    memset(&s, 0, sizeof s);
    s.speed = 100.0; s.turn_rate = 0.05;
    ck_assert_ok(phf_uav_limits_violation(&l, &s, &v, &lim));
    /* Inside: max(-20/80, -25/125, -0.5) = -0.2 (V_max side). */
    ck_assert_close(v, -0.2, 1e-15);
    ck_assert_int_eq(lim, PHF_LIMIT_SPEED_MAX);
    s.speed = 130.0;
    ck_assert_ok(phf_uav_limits_violation(&l, &s, &v, &lim));
    ck_assert_close(v, 5.0 / 125.0, 1e-15);
    ck_assert_int_eq(lim, PHF_LIMIT_SPEED_MAX);
    s.speed = 76.0;
    ck_assert_ok(phf_uav_limits_violation(&l, &s, &v, &lim));
    ck_assert_close(v, 4.0 / 80.0, 1e-15);
    ck_assert_int_eq(lim, PHF_LIMIT_SPEED_MIN);
    s.speed = 100.0; s.turn_rate = -0.13;
    ck_assert_ok(phf_uav_limits_violation(&l, &s, &v, &lim));
    ck_assert_close(v, 0.3, 1e-14);
    ck_assert_int_eq(lim, PHF_LIMIT_TURN_RATE);
    /* On the boundary exactly: 0. */
    s.speed = 80.0; s.turn_rate = 0.0;
    ck_assert_ok(phf_uav_limits_violation(&l, &s, &v, NULL));
    ck_assert(!(v < 0.0) && !(v > 0.0));
    /* Monotone in the excess. */
    {
        double prev = -1.0, sp;
        for (sp = 126.0; sp < 200.0; sp += 5.0) {
            s.speed = sp;
            ck_assert_ok(phf_uav_limits_violation(&l, &s, &v, NULL));
            ck_assert(v > prev && v > 0.0);
            prev = v;
        }
    }
    ck_assert_status(phf_uav_limits_violation(NULL, &s, &v, NULL), PHF_E_NULL);
    ck_assert_status(phf_uav_limits_violation(&l, NULL, &v, NULL), PHF_E_NULL);
    ck_assert_status(phf_uav_limits_violation(&l, &s, NULL, NULL), PHF_E_NULL);
    s.speed = NAN;
    ck_assert_status(phf_uav_limits_violation(&l, &s, &v, NULL), PHF_E_NONFINITE);
    s.speed = 100.0; l.speed_max = 70.0;
    ck_assert_status(phf_uav_limits_violation(&l, &s, &v, NULL), PHF_E_BAD_ARG);
}
END_TEST

START_TEST(formation_check_finds_the_worst_slot)
{
    phf_formation f = paper_formation();
    phf_uav_state st[PHF_MAX_SLOTS], u;
    phf_real worst, v;
    int slot, lim, i;
    /* Past the exact bound (0.5417) in a left turn: slot 1 below V_min. */
    phf_centre_state c = centre(1.0, 2.0, -0.4, 0.6, 0.1);
    ck_assert_ok(phf_formation_check(&f, &c, st, &worst, &slot, &lim));
    ck_assert(worst > 0.0);
    ck_assert_int_eq(slot, 1);
    ck_assert_int_eq(lim, PHF_LIMIT_SPEED_MIN);
    for (i = 0; i < 3; ++i) {
        ck_assert_ok(phf_uav_state_exact(f.slot[i], f.speed, &c, &u));
        ck_assert(memcmp(&u, &st[i], sizeof u) == 0);
        ck_assert_ok(phf_uav_limits_violation(&f.uav[i], &u, &v, NULL));
        ck_assert(v <= worst);
    }
    ck_assert_close(worst, (80.0 - st[1].speed) / 80.0, 1e-15);
    /* states, slot and limit are optional. */
    ck_assert_ok(phf_formation_check(&f, &c, NULL, &v, NULL, NULL));
    ck_assert(!(v < worst) && !(v > worst));
    ck_assert_status(phf_formation_check(&f, &c, NULL, NULL, NULL, NULL), PHF_E_NULL);
    ck_assert_status(phf_formation_check(&f, NULL, NULL, &v, NULL, NULL), PHF_E_NULL);
    ck_assert_status(phf_formation_check(NULL, &c, NULL, &v, NULL, NULL), PHF_E_NULL);
    f.n_slots = 0;
    ck_assert_status(phf_formation_check(&f, &c, NULL, &v, NULL, NULL), PHF_E_BAD_ARG);
    /* A slot at the centre of curvature. */
    f = paper_formation();
    c.kappa = 2.5; /* 1 / 0.4 */
    f.slot[1] = phf_v2(0.0, 0.4);
    ck_assert_status(phf_formation_check(&f, &c, NULL, &v, NULL, NULL), PHF_E_DEGENERATE);
}
END_TEST

START_TEST(layout_queries)
{
    ck_assert_uint_eq(phf_sizeof_uav_limits(), sizeof(phf_uav_limits));
    ck_assert_uint_eq(phf_sizeof_formation(), sizeof(phf_formation));
    ck_assert_uint_eq(phf_sizeof_kappa_detail(), sizeof(phf_kappa_detail));
    ck_assert_uint_eq(phf_sizeof_centre_state(), sizeof(phf_centre_state));
    ck_assert_uint_eq(phf_sizeof_uav_state(), sizeof(phf_uav_state));
}
END_TEST


/* phf_uav_rates is the trigonometry-free part of phf_uav_state_exact. */
START_TEST(rates_match_the_exact_state)
{
    phf_rng r;
    int trial;
    phf_rng_seed(&r, 4242u, 0u);
    for (trial = 0; trial < 2000; ++trial) {
        phf_centre_state c;
        phf_uav_state us;
        phf_vec2 slot = phf_v2(test_uniform(&r, -0.8, 0.8), test_uniform(&r, -0.8, 0.8));
        phf_real v, w;
        c.pos = phf_v2(test_uniform(&r, -50, 50), test_uniform(&r, -50, 50));
        c.heading = test_uniform(&r, -3, 3);
        c.kappa = test_uniform(&r, -0.5, 0.5);
        c.dkappa = test_uniform(&r, -0.2, 0.2);
        ck_assert_ok(phf_uav_state_exact(slot, 100.0, &c, &us));
        ck_assert_ok(phf_uav_rates(slot, 100.0, c.kappa, c.dkappa, &v, &w));
        ck_assert(memcmp(&v, &us.speed, sizeof v) == 0);
        ck_assert(memcmp(&w, &us.turn_rate, sizeof w) == 0);
    }
    {
        phf_real v, w;
        /* The slot at the centre of curvature: Q = 0. */
        ck_assert_status(phf_uav_rates(phf_v2(0.0, 2.0), 100.0, 0.5, 0.0, &v, &w), PHF_E_DEGENERATE);
        ck_assert_status(phf_uav_rates(phf_v2(0.0, 0.0), 0.0, 0.1, 0.0, &v, &w), PHF_E_BAD_ARG);
        ck_assert_status(phf_uav_rates(phf_v2(0.0, 0.0), 100.0, NAN, 0.0, &v, &w), PHF_E_NONFINITE);
        ck_assert_status(phf_uav_rates(phf_v2(0.0, 0.0), 100.0, 0.1, 0.0, NULL, &w), PHF_E_NULL);
        /* Finite inputs whose results overflow (phf_formation.h): Q, the
         * turn rate, the speed alone (Q = 1e12, turn rate 1e300 rad/s). */
        ck_assert_status(phf_uav_rates(phf_v2(1e200, 0.0), 100.0, 1e200, 0.0, &v, &w), PHF_E_DEGENERATE);
        ck_assert_status(phf_uav_rates(phf_v2(0.5, 0.0), 1e300, 1e10, 0.0, &v, &w), PHF_E_DEGENERATE);
        ck_assert_status(phf_uav_rates(phf_v2(0.0, 1e6), 1e303, 1.0, 0.0, &v, &w), PHF_E_DEGENERATE);
        ck_assert_status(phf_uav_rates(phf_v2(0.0, 1e6), 1e290, 1.0, 0.0, &v, &w), PHF_OK);
    }
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("formation");
    TCase *tc = tcase_create("formation");
    tcase_add_test(tc, paper_kappa_max_is_0_45);
    tcase_add_test(tc, rates_match_the_exact_state);
    tcase_add_test(tc, per_slot_limits_pick_the_binding_slot);
    tcase_add_test(tc, single_uav_on_the_axis_has_only_the_turn_bound);
    tcase_add_test(tc, infeasible_formations);
    tcase_add_test(tc, invalid_inputs);
    tcase_add_test(tc, paper_exact_bound_is_the_quadratic_root);
    tcase_add_test(tc, exact_bound_is_tight_on_random_formations);
    tcase_add_test(tc, paper_bound_on_a_circle_keeps_every_band);
    tcase_add_test(tc, circle_kinematics_match_geometry);
    tcase_add_test(tc, exact_kinematics_match_finite_differences);
    tcase_add_test(tc, slot_ahead_turn_rate_by_hand);
    tcase_add_test(tc, kinematics_bad_inputs);
    tcase_add_test(tc, limit_violation_is_graded);
    tcase_add_test(tc, formation_check_finds_the_worst_slot);
    tcase_add_test(tc, layout_queries);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
