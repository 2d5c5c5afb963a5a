/* test_plan.c -- the end-to-end planner on the paper's four poses, checked
 * from the control points alone with the test's own geometry (de Casteljau,
 * finite differences), independent of the planner's bookkeeping. */
#include "check_util.h"
#include <float.h>
#include "paper_scenarios.h"

/* Plans are large: one workspace and a few results, static as on a firmware. */
static phf_plan_workspace ws;
static phf_plan_result res, res2;

typedef struct { double x, y; } v2;

static v2 bez(const phf_vec2 *p, int n, double t)
{
    v2 b[6];
    int i, k;
    for (i = 0; i <= n; ++i) { b[i].x = p[i].x; b[i].y = p[i].y; }
    for (k = 1; k <= n; ++k)
        for (i = 0; i <= n - k; ++i) {
            b[i].x = (1 - t) * b[i].x + t * b[i + 1].x;
            b[i].y = (1 - t) * b[i].y + t * b[i + 1].y;
        }
    return b[0];
}

/* r'(t) and r''(t) from the control points of a quintic. */
static void derivs(const phf_vec2 *p, double t, v2 *d1, v2 *d2)
{
    phf_vec2 h[5], a[4];
    int i;
    for (i = 0; i < 5; ++i) { h[i].x = 5 * (p[i + 1].x - p[i].x); h[i].y = 5 * (p[i + 1].y - p[i].y); }
    for (i = 0; i < 4; ++i) { a[i].x = 4 * (h[i + 1].x - h[i].x); a[i].y = 4 * (h[i + 1].y - h[i].y); }
    *d1 = bez(h, 4, t);
    *d2 = bez(a, 3, t);
}

static double rect_dist(const phf_rect *r, v2 p)
{
    double dx = fmax(fmax(r->xmin - p.x, p.x - r->xmax), 0.0);
    double dy = fmax(fmax(r->ymin - p.y, p.y - r->ymax), 0.0);
    return hypot(dx, dy);
}

/* Position of the UAV in slot s when the centre is at parameter t. */
static v2 uav_at(const phf_vec2 *p, double t, phf_vec2 s)
{
    v2 c = bez(p, 5, t), d1, d2, q;
    double len;
    derivs(p, t, &d1, &d2);
    len = hypot(d1.x, d1.y);
    q.x = c.x + s.x * d1.x / len - s.y * d1.y / len;
    q.y = c.y + s.x * d1.y / len + s.y * d1.x / len;
    return q;
}

/* Every hard constraint, re-evaluated densely from the control points. */
static void check_plan_independently(const phf_scenario *sc, const phf_plan_result *r, const char *name)
{
    const phf_formation *f = &sc->formation;
    int k, j, u, i;
    ck_assert_msg(r->n_waypoints >= 2, "%s: no path", name);
    for (k = 0; k + 1 < r->n_waypoints; ++k) {
        const phf_vec2 *p = r->segment[k].p;
        /* Joins: positions meet, tangents point the same way. */
        if (k > 0) {
            const phf_vec2 *q = r->segment[k - 1].p;
            v2 a, b, dummy;
            ck_assert_close(q[5].x, p[0].x, 1e-12);
            ck_assert_close(q[5].y, p[0].y, 1e-12);
            derivs(q, 1.0, &a, &dummy);
            derivs(p, 0.0, &b, &dummy);
            ck_assert_close(atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y), 0.0, 1e-9);
        }
        /* Pythagorean hodograph: |r'(t)| is a polynomial of degree 4; fit
         * it at 5 points and compare at others. */
        {
            double tn[5] = { 0.0, 0.25, 0.5, 0.75, 1.0 }, sn[5];
            for (j = 0; j < 5; ++j) { v2 d1, d2; derivs(p, tn[j], &d1, &d2); sn[j] = hypot(d1.x, d1.y); }
            for (j = 0; j < 40; ++j) {
                double t = (j + 0.37) / 40.0, lag = 0.0;
                v2 d1, d2;
                int a, b;
                for (a = 0; a < 5; ++a) {
                    double l = 1.0;
                    for (b = 0; b < 5; ++b) if (b != a) l *= (t - tn[b]) / (tn[a] - tn[b]);
                    lag += l * sn[a];
                }
                derivs(p, t, &d1, &d2);
                ck_assert_close(hypot(d1.x, d1.y), lag, 1e-9 * lag);
            }
        }
        for (j = 0; j <= 2000; ++j) {
            double t = j / 2000.0, kap, sig;
            v2 c = bez(p, 5, t), d1, d2;
            derivs(p, t, &d1, &d2);
            sig = hypot(d1.x, d1.y);
            kap = (d1.x * d2.y - d1.y * d2.x) / (sig * sig * sig);
            ck_assert_msg(fabs(kap) <= r->kappa_max * (1 + 1e-9),
                          "%s: seg %d t %g |kappa| %.6g > %.6g", name, k, t, kap, r->kappa_max);
            ck_assert(c.x >= sc->map.area[0] - 1e-9 && c.x <= sc->map.area[2] + 1e-9);
            ck_assert(c.y >= sc->map.area[1] - 1e-9 && c.y <= sc->map.area[3] + 1e-9);
            for (i = 0; i < sc->map.n_rects; ++i)
                ck_assert_msg(rect_dist(&sc->map.rect[i], c) >= f->safety_radius - 1e-9,
                              "%s: seg %d t %g within %.4g km of rect %d", name, k, t,
                              rect_dist(&sc->map.rect[i], c), i);
            if (j == 0 || j == 2000) continue;
            /* Per UAV: speed and turn rate from finite differences of its own positions. */
            for (u = 0; u < f->n_slots; ++u) {
                const double h = 1e-5;
                v2 a = uav_at(p, t - h, f->slot[u]), b = uav_at(p, t + h, f->slot[u]);
                v2 a2 = uav_at(p, t - 2 * h, f->slot[u]), b2 = uav_at(p, t + 2 * h, f->slot[u]);
                double speed = f->speed * hypot(b.x - a.x, b.y - a.y) / (2 * h) / sig;
                double psi1 = atan2(b.y - a.y, b.x - a.x), psi0 = atan2(b2.y - a2.y, b2.x - a2.x);
                double dpsi = remainder(psi1 - psi0, 2 * PHF_PI);   /* ~ 0: same centre, widths 2h vs 4h */
                double turn;
                v2 e = uav_at(p, t + 2 * h, f->slot[u]), g = uav_at(p, t, f->slot[u]);
                v2 m2 = uav_at(p, t - 2 * h, f->slot[u]);
                (void)dpsi;
                turn = remainder(atan2(e.y - g.y, e.x - g.x) - atan2(g.y - m2.y, g.x - m2.x), 2 * PHF_PI)
                       / (2 * h) * f->speed / 1000.0 / sig;
                ck_assert_msg(speed >= f->uav[u].speed_min * (1 - 1e-6) && speed <= f->uav[u].speed_max * (1 + 1e-6),
                              "%s: UAV %d speed %.6g at seg %d t %g", name, u, speed, k, t);
                ck_assert_msg(fabs(turn) <= f->uav[u].turn_rate_max * (1 + 1e-4) + 1e-7,
                              "%s: UAV %d turn rate %.6g at seg %d t %g", name, u, turn, k, t);
            }
        }
    }
}

START_TEST(paper_poses_plan_ok_and_verify_independently)
{
    phf_scenario sc;
    phf_plan_settings set;
    int i = _i;
    paper_pose_fill[i](&sc, &set);
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert_msg(res.feasible, "%s: infeasible: %s, segment %d slot %d value %g limit %g",
                  paper_pose_names[i], phf_constraint_str(res.violation.which), res.violation.segment,
                  res.violation.slot, res.violation.value, res.violation.limit);
    ck_assert_close(res.kappa_max, 0.45, 1e-15);
    ck_assert(res.cost.penalty == 0.0);
    ck_assert(res.cost.fitness > 0.0);
    ck_assert_int_eq(res.n_conv[1], set.opt.generations);
    check_plan_independently(&sc, &res, paper_pose_names[i]);
    /* G1: the junctions are the waypoints themselves. */
    {
        int k, is_wp;
        phf_waypoint jw;
        ck_assert_int_eq(res.n_segments, res.n_waypoints - 1);
        for (k = 0; k <= res.n_segments; ++k) {
            ck_assert_ok(phf_plan_junction(&res, k, &jw, &is_wp));
            ck_assert(is_wp);
            ck_assert(memcmp(&jw, &res.waypoint[k], sizeof jw) == 0);
        }
        ck_assert_status(phf_plan_junction(&res, res.n_segments + 1, &jw, NULL), PHF_E_BAD_ARG);
        ck_assert_status(phf_plan_junction(NULL, 0, &jw, NULL), PHF_E_NULL);
    }
    /* The start and goal poses are kept. */
    ck_assert_close(res.waypoint[0].x, sc.start.x, 0.0);
    ck_assert_close(res.waypoint[res.n_waypoints - 1].heading, sc.goal.heading, 0.0);
}
END_TEST

START_TEST(same_seed_same_bits_different_seed_differs)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_fill[0](&sc, &set);
    set.opt.generations = 10;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res2));
    ck_assert(memcmp(&res, &res2, sizeof res) == 0);
    set.seed = 2;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res2));
    ck_assert(memcmp(res.segment, res2.segment, sizeof res.segment) != 0);
}
END_TEST

/* Without the heuristic particle (the paper's uniform start) the search
 * differs but still finds a certified plan. */
START_TEST(uniform_start_differs_and_still_plans_ok)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_fill[0](&sc, &set);
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    set.uniform_start = 1;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res2));
    ck_assert(res2.feasible);
    check_plan_independently(&sc, &res2, "uniform start");
    ck_assert(memcmp(res.segment, res2.segment, sizeof res.segment) != 0);
}
END_TEST

static int stop_after_three(void *data, int stage, int generation, long evaluations, phf_real best)
{
    int *calls = (int *)data;
    (void)evaluations; (void)best;
    ++*calls;
    return stage == 1 && generation >= 3;
}

START_TEST(stop_callback_still_gives_a_path)
{
    phf_scenario sc;
    phf_plan_settings set;
    int calls = 0;
    paper_pose_fill[0](&sc, &set);
    set.progress = stop_after_three;
    set.progress_data = &calls;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert(res.stopped);
    ck_assert(calls >= 3);
    ck_assert(res.n_waypoints >= 2);
    ck_assert(res.evaluations < set.opt.populations * set.opt.particles * 10L);
}
END_TEST

/* A stop asked for by the last report of a stage (generation ==
 * settings.opt.generations) is a stop like any other (phf_plan.h): asked
 * at the end of stage 1, stage 2 does not run (no generation, no report,
 * one evaluation: the heuristic particle kept, as after a stop inside
 * stage 1) and the result says stopped; stage 1 itself ran to its end, so
 * its waypoints and history are those of the plan run without a stop.
 * Asked at the end of stage 2 there is nothing left to cut: the plan of
 * the run without a stop, bit for bit, but for `stopped`. */
typedef struct end_stop {
    int stage, generations, calls[2];
    long evals_at_stop;
} end_stop;

static int stop_at_stage_end(void *data, int stage, int generation, long evaluations, phf_real best)
{
    end_stop *e = (end_stop *)data;
    (void)best;
    ++e->calls[stage - 1];
    if (stage == e->stage && generation == e->generations) { e->evals_at_stop = evaluations; return 1; }
    return 0;
}

static phf_plan_result res3;

START_TEST(stop_at_a_stage_end_stops_the_plan)
{
    phf_scenario sc;
    phf_plan_settings set;
    end_stop e = { 1, 0, { 0, 0 }, -1 };
    int i;
    paper_pose_fill[0](&sc, &set);
    set.opt.generations = 10;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res2));      /* no stop */
    ck_assert(!res2.stopped);
    ck_assert_int_eq(res2.n_conv[1], 10);
    e.generations = set.opt.generations;
    set.progress = stop_at_stage_end;
    set.progress_data = &e;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert_int_eq(e.calls[0], 11);                  /* generations 0 .. 10 */
    ck_assert(res.stopped);
    ck_assert_int_eq(e.calls[1], 0);
    ck_assert_int_eq(res.n_conv[1], 0);
    ck_assert_int_eq(res.evaluations, e.evals_at_stop + 1);
    ck_assert_int_eq(res.n_conv[0], res2.n_conv[0]);
    ck_assert(memcmp(res.conv[0], res2.conv[0], sizeof res.conv[0]) == 0);
    ck_assert_int_eq(res.n_waypoints, res2.n_waypoints);
    for (i = 0; i < res.n_waypoints; ++i) {
        ck_assert(!(res.waypoint[i].x < res2.waypoint[i].x) && !(res.waypoint[i].x > res2.waypoint[i].x));
        ck_assert(!(res.waypoint[i].y < res2.waypoint[i].y) && !(res.waypoint[i].y > res2.waypoint[i].y));
    }
    ck_assert_int_eq(res.n_segments, res.n_waypoints - 1);
    /* The same shape as a stop inside stage 1 (its last per-generation report). */
    e.stage = 1; e.generations = set.opt.generations - 1; e.calls[0] = e.calls[1] = 0;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res3));
    ck_assert(res3.stopped);
    ck_assert_int_eq(e.calls[1], 0);
    ck_assert_int_eq(res3.n_conv[1], 0);
    ck_assert_int_eq(res3.evaluations, e.evals_at_stop + 1);
    /* At the end of stage 2: the unstopped plan, bit for bit, stopped set. */
    e.stage = 2; e.generations = set.opt.generations; e.calls[0] = e.calls[1] = 0;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res3));
    ck_assert_int_eq(e.calls[1], 11);
    ck_assert(res3.stopped);
    res3.stopped = 0;
    ck_assert(memcmp(&res3, &res2, sizeof res3) == 0);
}
END_TEST

START_TEST(budget_is_honoured)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_fill[1](&sc, &set);
    set.max_evaluations = 300;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert(res.evaluations <= 600);
    ck_assert(res.evaluations >= 200);
}
END_TEST

START_TEST(warm_start_replan_is_no_worse)
{
    phf_scenario sc;
    phf_plan_settings set;
    phf_waypoint warm[PHF_MAX_WAYPOINTS];
    int n;
    paper_pose_fill[2](&sc, &set);
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    n = res.n_waypoints;
    memcpy(warm, res.waypoint, sizeof warm);
    set.warm_start = warm;
    set.n_warm_start = n;
    set.max_evaluations = 200;
    set.seed = 99;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res2));
    ck_assert(res2.cost.fitness >= res.cost.fitness * (1 - 1e-9));
    /* The warm start may point into the result being replaced: same bits as
     * from a copy. */
    set.warm_start = res.waypoint;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert(memcmp(&res, &res2, sizeof res) == 0);
}
END_TEST

START_TEST(blocked_unreachable_and_bad_input)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_fill[0](&sc, &set);
    ck_assert_status(phf_plan(NULL, &set, &ws, &res), PHF_E_NULL);
    /* Start inside an obstacle. */
    sc.start.x = 32; sc.start.y = 10;
    ck_assert_status(phf_plan(&sc, &set, &ws, &res), PHF_E_BLOCKED);
    /* Goal outside the area. */
    paper_pose_fill[0](&sc, &set);
    sc.goal.x = 500;
    ck_assert_status(phf_plan(&sc, &set, &ws, &res), PHF_E_BLOCKED);
    /* Goal walled in by four rectangles. */
    paper_pose_fill[0](&sc, &set);
    sc.goal.x = 115; sc.goal.y = 70; sc.goal.heading = 0.0;
    sc.map.n_rects = 4;
    sc.map.rect[0] = (phf_rect){ 105, 60, 125, 62, PHF_RECT_OBSTACLE };
    sc.map.rect[1] = (phf_rect){ 105, 78, 125, 80, PHF_RECT_OBSTACLE };
    sc.map.rect[2] = (phf_rect){ 105, 60, 107, 80, PHF_RECT_OBSTACLE };
    sc.map.rect[3] = (phf_rect){ 123, 60, 125, 80, PHF_RECT_OBSTACLE };
    ck_assert_status(phf_plan(&sc, &set, &ws, &res), PHF_E_UNREACHABLE);
    /* Non-finite and out-of-range settings. */
    paper_pose_fill[0](&sc, &set);
    sc.start.heading = NAN;
    ck_assert_status(phf_plan(&sc, &set, &ws, &res), PHF_E_NONFINITE);
    paper_pose_fill[0](&sc, &set);
    set.w_length = -1;
    ck_assert_status(phf_plan(&sc, &set, &ws, &res), PHF_E_BAD_ARG);
}
END_TEST

/* A certified check that fails with a status is reported as what it is:
 * not proven (decided = 0, value 0), not a violation found.  The formation
 * at 1e-160 m/s (every speed and turn rate of the paper's scaled alike):
 * phf_verify_uav refuses v_f, whose square is no longer a normal number
 * (PHF_E_BAD_ARG), for every UAV; the plan used to report a turn-rate
 * violation of value 0 for such a status (phf_plan.h).  A path 2e100 km
 * long (an empty map that large), whose speed polynomials overflowed
 * (a status for every UAV) before phf_verify scaled segments to unit
 * size, is verified. */
START_TEST(a_check_that_fails_is_reported_not_proven)
{
    phf_scenario sc;
    phf_plan_settings set;
    int u;
    paper_pose_fill[0](&sc, &set);
    set.opt.generations = 2; set.opt.populations = 1; set.opt.particles = 4;
    sc.map.n_rects = 0; sc.map.n_radars = 0;
    sc.map.area[0] = sc.map.area[1] = -1.7e308;
    sc.map.area[2] = sc.map.area[3] = 1.7e308;
    sc.start.x = -1e100; sc.start.y = 0.0; sc.start.heading = 0.0;
    sc.goal.x = 1e100; sc.goal.y = 0.0; sc.goal.heading = 0.0;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert_int_ge(res.n_segments, 1);
    ck_assert(res.feasible);
    paper_pose_fill[0](&sc, &set);
    set.opt.generations = 2; set.opt.populations = 1; set.opt.particles = 4;
    for (u = 0; u < sc.formation.n_slots; ++u) {
        sc.formation.uav[u].speed_min *= 1e-162;
        sc.formation.uav[u].speed_max *= 1e-162;
        sc.formation.uav[u].turn_rate_max *= 1e-162;
    }
    sc.formation.speed *= 1e-162;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert_int_ge(res.n_segments, 1);
    ck_assert(!res.feasible);
    ck_assert_int_eq(res.violation.which, PHF_CONSTRAINT_SPEED_MAX);
    ck_assert_int_eq(res.violation.slot, 0);
    ck_assert_int_eq(res.violation.segment, 0);
    ck_assert(!res.violation.decided);
    ck_assert(!(res.violation.value < 0.0) && !(res.violation.value > 0.0));
    ck_assert_close(res.violation.limit, sc.formation.uav[0].speed_max, 0.0);
    /* A violation found is decided: the paper formation too fast. */
    paper_pose_fill[0](&sc, &set);
    sc.formation.speed = 130.0;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert(!res.feasible && res.violation.decided);
}
END_TEST

/* A formation flying outside a UAV's band plans "infeasible", not an error. */
START_TEST(formation_that_cannot_fly_is_infeasible)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_fill[0](&sc, &set);
    sc.formation.speed = 130.0;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert(!res.feasible);
    ck_assert_int_eq(res.violation.which, PHF_CONSTRAINT_SPEED_MAX);
}
END_TEST

static int count_samples(void *data, const phf_uav_sample *s)
{
    long *n = (long *)data;
    (void)s;
    ++*n;
    return 0;
}

typedef struct { double last_t; long n; double x, y; int monotone; } walk;

static int follow(void *data, const phf_uav_sample *s)
{
    walk *w = (walk *)data;
    if (w->n > 0 && !(s->t > w->last_t)) w->monotone = 0;
    w->last_t = s->t; w->x = s->x; w->y = s->y; ++w->n;
    return 0;
}

static int stop_at_five(void *data, const phf_uav_sample *s)
{
    long *n = (long *)data;
    (void)s;
    return ++*n >= 5;
}

START_TEST(uav_samples_cover_the_path_at_dt)
{
    phf_scenario sc;
    phf_plan_settings set;
    walk w = { 0, 0, 0, 0, 1 };
    long n = 0;
    double total = 0.0;
    int k;
    v2 end;
    paper_pose_fill[0](&sc, &set);
    set.opt.generations = 5;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    for (k = 0; k + 1 < res.n_waypoints; ++k) total += res.segment[k].length;
    ck_assert_ok(phf_plan_sample_uav(&res, &sc.formation, 1, 1.0, follow, &w));
    ck_assert(w.monotone);
    ck_assert_close(w.last_t, total / (sc.formation.speed / 1000.0), 1e-6);
    ck_assert_int_eq(w.n, (long)ceil(total / 0.1 - 1e-9) + 1);
    end = uav_at(res.segment[res.n_waypoints - 2].p, 1.0, sc.formation.slot[1]);
    ck_assert_close(w.x, end.x, 1e-9);
    ck_assert_close(w.y, end.y, 1e-9);
    ck_assert_ok(phf_plan_sample_uav(&res, &sc.formation, 0, 10.0, count_samples, &n));
    ck_assert(labs(n - (long)(total / 1.0)) <= 2);
    n = 0;
    ck_assert_ok(phf_plan_sample_uav(&res, &sc.formation, 0, 1.0, stop_at_five, &n));
    ck_assert_int_eq(n, 5);
    ck_assert_status(phf_plan_sample_uav(&res, &sc.formation, 7, 1.0, count_samples, &n), PHF_E_BAD_ARG);
    ck_assert_status(phf_plan_sample_uav(&res, &sc.formation, 0, 0.0, count_samples, &n), PHF_E_BAD_ARG);
}
END_TEST

/* phf_plan_junction and phf_plan_sample_uav read a caller's result: both
 * check its shape alike (2 <= n_waypoints <= PHF_MAX_WAYPOINTS, one or
 * PHF_G2_PIECES segments per leg, every segment length finite and >= 0)
 * before indexing it, whatever the numbers. */
START_TEST(junction_and_samples_check_the_result_shape)
{
    static const int bad[][2] = {   /* n_waypoints, n_segments */
        { 0, 0 }, { 1, 0 }, { 2, 0 }, { -3, 4 }, { 2, 2 }, { 3, 4 }, { 3, 1 },
        { 2, 100000 }, { PHF_MAX_WAYPOINTS + 1, PHF_MAX_WAYPOINTS }, { 40000, 39999 }
    };
    phf_scenario sc;
    phf_plan_settings set;
    phf_waypoint w;
    long n = 0;
    int i, isw;
    paper_pose_fill[0](&sc, &set);
    set.opt.generations = 3;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert_ok(phf_plan_junction(&res, res.n_segments, &w, &isw));
    ck_assert(isw);
    ck_assert_ok(phf_plan_sample_uav(&res, &sc.formation, 0, 10.0, count_samples, &n));
    for (i = 0; i < (int)(sizeof bad / sizeof bad[0]); ++i) {
        res2 = res;
        res2.n_waypoints = bad[i][0];
        res2.n_segments = bad[i][1];
        ck_assert_status(phf_plan_junction(&res2, 1, &w, &isw), PHF_E_BAD_ARG);
        ck_assert_status(phf_plan_junction(&res2, bad[i][1] / 2 + 1, &w, &isw), PHF_E_BAD_ARG);
        ck_assert_status(phf_plan_sample_uav(&res2, &sc.formation, 0, 10.0, count_samples, &n), PHF_E_BAD_ARG);
    }
    /* The shapes of a G1 and a G2 result of two waypoints. */
    res2 = res;
    res2.n_waypoints = 2;
    res2.n_segments = 1;
    ck_assert_ok(phf_plan_junction(&res2, 1, &w, &isw));
    ck_assert_ok(phf_plan_sample_uav(&res2, &sc.formation, 0, 10.0, count_samples, &n));
    res2.n_segments = PHF_G2_PIECES;
    res2.segment[1] = res2.segment[2] = res2.segment[0];
    ck_assert_ok(phf_plan_junction(&res2, 1, &w, &isw));
    ck_assert(!isw);
    ck_assert_ok(phf_plan_sample_uav(&res2, &sc.formation, 0, 10.0, count_samples, &n));
    /* A length that is not a number, or negative. */
    res2 = res;
    res2.segment[0].length = NAN;
    ck_assert_status(phf_plan_junction(&res2, 0, &w, &isw), PHF_E_NONFINITE);
    ck_assert_status(phf_plan_sample_uav(&res2, &sc.formation, 0, 10.0, count_samples, &n), PHF_E_NONFINITE);
    res2.segment[0].length = -1.0;
    ck_assert_status(phf_plan_junction(&res2, 0, &w, &isw), PHF_E_BAD_ARG);
    ck_assert_status(phf_plan_sample_uav(&res2, &sc.formation, 0, 10.0, count_samples, &n), PHF_E_BAD_ARG);
}
END_TEST

/* phf_plan_sample_uav validates the formation before it reads a slot:
 * n_slots past the capacity (slot 900 of 1000 was read out of bounds), a
 * slot outside the safety radius, a non-finite limit. */
START_TEST(uav_samples_validate_the_formation)
{
    phf_scenario sc;
    phf_plan_settings set;
    phf_formation f;
    long n = 0;
    paper_pose_fill[0](&sc, &set);
    set.opt.generations = 3;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    f = sc.formation;
    f.n_slots = 1000;
    ck_assert_status(phf_plan_sample_uav(&res, &f, 900, 1.0, count_samples, &n), PHF_E_CAPACITY);
    f = sc.formation;
    f.n_slots = 0;
    ck_assert_status(phf_plan_sample_uav(&res, &f, 0, 1.0, count_samples, &n), PHF_E_BAD_ARG);
    f = sc.formation;
    f.slot[1].x = 10.0 * f.safety_radius;
    ck_assert_status(phf_plan_sample_uav(&res, &f, 0, 1.0, count_samples, &n), PHF_E_BAD_ARG);
    f = sc.formation;
    f.uav[2].turn_rate_max = NAN;
    ck_assert_status(phf_plan_sample_uav(&res, &f, 0, 1.0, count_samples, &n), PHF_E_NONFINITE);
    ck_assert_status(phf_plan_sample_uav(&res, &sc.formation, sc.formation.n_slots, 1.0, count_samples, &n),
                     PHF_E_BAD_ARG);
    ck_assert_ok(phf_plan_sample_uav(&res, &sc.formation, sc.formation.n_slots - 1, 1.0, count_samples, &n));
}
END_TEST

/* Stage 1's fitness against the public geometry and the documented room
 * to turn.  The planner screens the threats leg by leg and measures the
 * room to turn without trigonometry; an optimiser of the test's own probes
 * the fitness at random points and the corners of the box, and each value
 * must be 1 / (alpha L + gamma R + penalty) with L, R from
 * phf_map_radar_cost_polyline (closed form), the violations from
 * phf_polyline_violation, and the room to turn recomputed with angles
 * (atan2, tan) from its definition in src/phf_plan.c's header: penalty =
 * PENALTY x (1 + (rect_total + area_worst) / max(r, 1e-3) + room to turn)
 * when anything is violated, else 0 (and then the fitness bit for bit).
 * Tolerance 1e-12 relative, plus the rounding of the planner's
 * tan(phi/2) = 2 |u||v| |u x v| / |w|^2, w = |v| u + |u| v, near a
 * reversal: w's components carry a few eps |u||v| while |w| = 2 |u||v|
 * cos(phi/2), so a tangent length carries a relative error of a few eps /
 * cos(phi/2), allowed here as 8 eps / cos(phi/2) (3.6e-12 at the cap,
 * pi - phi = 1e-3; far below any change of the definition).  Probed: the
 * paper poses, and the same with the goal heading turned by -2 rad (a
 * sharp turn onto the goal: the paper poses' last legs never lack room).
 * Counted: clean polylines with and without a shortfall of room, violated
 * ones, legs whose shortfall only the "at least rho" rule makes, and first
 * and last legs whose shortfall includes the start or the goal turn. */
typedef struct probe_state {
    const phf_scenario *sc;
    const phf_plan_settings *set;
    int stage, clean, dirty, clean_turn, rho_only, start_turn, goal_turn;
} probe_state;
static probe_state g_probe;

#define TEST_PENALTY 1000.0
#define TEST_TURN_ROOM 1.3
#define TEST_PI 3.14159265358979323846

/* The room-to-turn violation of the polyline pts[0..n-1] (start, waypoints,
 * goal), rho = 1 / kmax: a[0] the start heading, a[k + 1] the direction of
 * leg k (a leg of zero length points along +x), a[n] the goal heading; the
 * turn phi_i in [0, pi] at pts[i] from a[i] to a[i + 1], its tangent length
 * t_i = 1.3 rho tan(min(phi_i, pi - 1e-3) / 2); leg k of length len_k needs
 * need_k = max(t_k + t_{k+1}, rho) and adds (need_k - len_k) / max(len_k,
 * 1e-3) when need_k > len_k.  *slack: what the planner's rounding of the
 * t_i may add to the sum (see above). */
static double test_turn_room(const phf_vec2 *pts, int n, double h_start, double h_goal, double kmax,
                             double *slack)
{
    double a[PHF_MAX_WAYPOINTS + 1], t[PHF_MAX_WAYPOINTS], e[PHF_MAX_WAYPOINTS], rho = 1.0 / kmax, v = 0.0;
    int k;
    a[0] = h_start;
    for (k = 0; k + 1 < n; ++k) {
        double dx = pts[k + 1].x - pts[k].x, dy = pts[k + 1].y - pts[k].y;
        a[k + 1] = dx == 0.0 && dy == 0.0 ? 0.0 : atan2(dy, dx);
    }
    a[n] = h_goal;
    for (k = 0; k < n; ++k) {
        double phi = fmin(fabs(remainder(a[k + 1] - a[k], 2.0 * TEST_PI)), TEST_PI - 1e-3);
        t[k] = TEST_TURN_ROOM * rho * tan(0.5 * phi);
        e[k] = 8.0 * DBL_EPSILON * t[k] / cos(0.5 * phi);
    }
    *slack = 0.0;
    for (k = 0; k + 1 < n; ++k) {
        double len = hypot(pts[k + 1].x - pts[k].x, pts[k + 1].y - pts[k].y);
        double need = fmax(t[k] + t[k + 1], rho);
        if (!(need > len)) continue;
        v += (need - len) / fmax(len, 1e-3);
        *slack += (e[k] + e[k + 1]) / fmax(len, 1e-3);
        if (!(t[k] + t[k + 1] > len)) ++g_probe.rho_only;
        if (k == 0 && t[0] > 0.0) ++g_probe.start_turn;
        if (k + 2 == n && t[n - 1] > 0.0) ++g_probe.goal_turn;
    }
    return v;
}

static void probe_check(const phf_real *lam, phf_real fit)
{
    const phf_scenario *sc = g_probe.sc;
    const phf_graph_path *gp = &ws.path;
    phf_vec2 pts[PHF_MAX_WAYPOINTS];
    phf_violation v;
    phf_real len = 0.0, radar = 0.0, base, rs = sc->formation.safety_radius, kmax;
    double turn, slack, pen, want;
    int i, n = 0, k = 0, clean;
    for (i = 0; i < gp->n; ++i) {
        const phf_candidate *c = &gp->wp[i];
        if (c->kind == PHF_VERTEX_LEAD_OUT || c->kind == PHF_VERTEX_LEAD_IN) continue;
        pts[n] = c->p;
        if (i > 0 && i + 1 < gp->n && phf_v2_norm(phf_v2_sub(c->b, c->a)) > 0.0)
            pts[n] = phf_v2_add(c->a, phf_v2_scale(phf_v2_sub(c->b, c->a), lam[k++]));
        ++n;
    }
    for (i = 0; i + 1 < n; ++i) len += phf_v2_norm(phf_v2_sub(pts[i + 1], pts[i]));
    ck_assert_ok(phf_map_radar_cost_polyline(&sc->map, pts, n, PHF_PLAN_RADAR_D_MIN, 0, &radar));
    ck_assert_ok(phf_polyline_violation(&sc->map, pts, n, rs, rs, &v));
    ck_assert_ok(phf_formation_kappa_max(&sc->formation, &kmax, NULL));
    turn = test_turn_room(pts, n, sc->start.heading, sc->goal.heading, kmax, &slack);
    clean = !(v.rect_worst > 0.0) && !(v.area_worst > 0.0);
    base = g_probe.set->w_length * len + g_probe.set->w_bending * 0.0 + g_probe.set->w_radar * radar;
    pen = clean && !(turn > 0.0) ? 0.0
                                 : TEST_PENALTY * (1.0 + (v.rect_total + v.area_worst) / fmax(rs, 1e-3) + turn);
    want = 1.0 / (base + pen);
    if (pen > 0.0)
        ck_assert_msg(fabs(fit - want) <= (1e-12 + TEST_PENALTY * slack / (base + pen)) * want,
                      "fit %.17g, want %.17g (room to turn %.17g)", fit, want, turn);
    else
        ck_assert_msg(fit == want, "fit %.17g, want %.17g exactly", fit, want);
    if (!clean) ++g_probe.dirty;
    else if (turn > 0.0) ++g_probe.clean_turn;
    else ++g_probe.clean;
}

static phf_status probe_run(const phf_optimizer *self, const phf_opt_problem *pb, const phf_opt_settings *st,
                            phf_opt_workspace *w, phf_opt_result *out)
{
    phf_rng r;
    phf_real x[PHF_MAX_DIM];
    int t, j, stage = ++g_probe.stage;
    (void)self; (void)st; (void)w;
    memset(out, 0, sizeof *out);
    out->dim = pb->dim;
    out->fitness = phf_opt_worst_fitness();
    phf_rng_seed(&r, 5u, 7u);
    /* Stage 2: one evaluation at the heuristic particle, to finish the plan. */
    for (t = 0; t < (stage == 1 ? 400 : 1); ++t) {
        phf_real f;
        for (j = 0; j < pb->dim; ++j) {
            if (stage != 1) x[j] = pb->x0 ? pb->x0[j] : 0.5 * (pb->lower[j] + pb->upper[j]);
            else if (t < 4) x[j] = (t >> (j % 2)) & 1 ? pb->upper[j] : pb->lower[j];
            else x[j] = test_uniform(&r, pb->lower[j], pb->upper[j]);
        }
        f = pb->fitness(x, pb->dim, pb->fitness_data);
        ++out->evaluations;
        if (stage == 1) probe_check(x, f);
        if (f > out->fitness || t == 0) { out->fitness = f; memcpy(out->x, x, sizeof x); }
    }
    return PHF_OK;
}

/* Stage 2 reuses what a G1 segment gave at the previous evaluation when its
 * inputs recur.  An optimiser of the test's own evaluates a particle, then
 * the same particle with one coordinate changed (the other segments recur),
 * then an unrelated particle (nothing recurs), then the changed one again:
 * the two values of the changed particle must be the same bits. */
static int g_memo_checked;

/* A probe's start: out holds the heuristic particle (x0, else the box
 * centre) and its fitness, so that the plan can finish. */
static void probe_start(const phf_opt_problem *pb, phf_opt_result *out)
{
    int j;
    memset(out, 0, sizeof *out);
    out->dim = pb->dim;
    for (j = 0; j < pb->dim; ++j) out->x[j] = pb->x0 ? pb->x0[j] : 0.5 * (pb->lower[j] + pb->upper[j]);
    out->fitness = pb->fitness(out->x, pb->dim, pb->fitness_data);
}

/* x uniform in the box, y = x with one coordinate redrawn (all but one or
 * two segments recur), z unrelated. */
static void probe_particles(phf_rng *r, const phf_opt_problem *pb, phf_real *x, phf_real *y, phf_real *z)
{
    int c = (int)phf_rng_below(r, (uint32_t)pb->dim), j;
    for (j = 0; j < pb->dim; ++j) x[j] = test_uniform(r, pb->lower[j], pb->upper[j]);
    for (j = 0; j < pb->dim; ++j) y[j] = j == c ? test_uniform(r, pb->lower[j], pb->upper[j]) : x[j];
    for (j = 0; j < pb->dim; ++j) z[j] = test_uniform(r, pb->lower[j], pb->upper[j]);
}

static phf_status memo_probe_run(const phf_optimizer *self, const phf_opt_problem *pb,
                                 const phf_opt_settings *st, phf_opt_workspace *w, phf_opt_result *out)
{
    phf_rng r;
    phf_real x[PHF_MAX_DIM], y[PHF_MAX_DIM], z[PHF_MAX_DIM];
    int t;
    (void)self; (void)st; (void)w;
    phf_rng_seed(&r, 9u, 3u);
    probe_start(pb, out);
    if (pb->dim < 4) return PHF_OK;   /* stage 1, or a path too short to reuse anything */
    for (t = 0; t < 200; ++t) {
        phf_real f_warm, f_cold;
        probe_particles(&r, pb, x, y, z);
        (void)pb->fitness(x, pb->dim, pb->fitness_data);
        f_warm = pb->fitness(y, pb->dim, pb->fitness_data);      /* all but one or two segments recur */
        (void)pb->fitness(z, pb->dim, pb->fitness_data);
        f_cold = pb->fitness(y, pb->dim, pb->fitness_data);      /* after z: nothing recurs */
        ck_assert_msg(memcmp(&f_warm, &f_cold, sizeof f_warm) == 0, "reused %.17g, fresh %.17g", f_warm, f_cold);
        ++g_memo_checked;
    }
    return PHF_OK;
}

START_TEST(stage2_reused_segments_give_the_fresh_fitness)
{
    static const phf_optimizer probe = { "test-memo", NULL, memo_probe_run, NULL };
    phf_scenario sc;
    phf_plan_settings set;
    int i;
    g_memo_checked = 0;
    for (i = 0; i < PAPER_POSE_COUNT; ++i) {
        paper_pose_fill[i](&sc, &set);
        set.optimizer = &probe;
        ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    }
    ck_assert_int_ge(g_memo_checked, 4 * 200);
}
END_TEST

/* Stage 2's fitness_above: above the bar the fitness itself, bit for bit;
 * at or below it a value <= bar (the evaluation may stop early); and an
 * evaluation that stopped early leaves nothing that changes a later one.
 * An optimiser of the test's own asks both for random particles and bars
 * on both sides of the fitness. */
static int g_above_checked, g_above_stopped;

static phf_status above_probe_run(const phf_optimizer *self, const phf_opt_problem *pb,
                                  const phf_opt_settings *st, phf_opt_workspace *w, phf_opt_result *out)
{
    static const double rel[] = { -0.5, -1e-3, -1e-9, 0.0, 1e-12, 1e-6, 1e-2, 1.0 };
    phf_rng r;
    phf_real x[PHF_MAX_DIM], y[PHF_MAX_DIM], z[PHF_MAX_DIM];
    int t, b;
    (void)self; (void)st; (void)w;
    phf_rng_seed(&r, 4u, 1u);
    probe_start(pb, out);
    if (!pb->fitness_above) return PHF_OK;   /* stage 1 */
    for (t = 0; t < 150; ++t) {
        phf_real f, f1, f2;
        probe_particles(&r, pb, x, y, z);
        f = pb->fitness(x, pb->dim, pb->fitness_data);
        for (b = 0; b < (int)(sizeof rel / sizeof rel[0]); ++b) {
            phf_real bar = f * (1.0 + rel[b]);
            phf_real v = pb->fitness_above(x, pb->dim, bar, pb->fitness_data);
            if (f > bar) ck_assert_msg(memcmp(&v, &f, sizeof v) == 0, "above the bar: %.17g vs %.17g", v, f);
            else ck_assert_msg(v <= bar, "bar %.17g, fitness %.17g, answer %.17g", bar, f, v);
            g_above_stopped += !(memcmp(&v, &f, sizeof v) == 0);
            ++g_above_checked;
        }
        /* y shares all but one or two segments with x: stop it early, then
         * evaluate it in full, then cold (after the unrelated z). */
        (void)pb->fitness_above(y, pb->dim, 1e300, pb->fitness_data);
        f1 = pb->fitness(y, pb->dim, pb->fitness_data);
        (void)pb->fitness(z, pb->dim, pb->fitness_data);
        f2 = pb->fitness(y, pb->dim, pb->fitness_data);
        ck_assert_msg(memcmp(&f1, &f2, sizeof f1) == 0, "after an early stop %.17g, cold %.17g", f1, f2);
    }
    return PHF_OK;
}

START_TEST(stage2_fitness_above_is_the_fitness_above_the_bar)
{
    static const phf_optimizer probe = { "test-above", NULL, above_probe_run, NULL };
    phf_scenario sc;
    phf_plan_settings set;
    int i, g2;
    g_above_checked = g_above_stopped = 0;
    for (g2 = 0; g2 < (PHF_WITH_G2 ? 2 : 1); ++g2) {   /* G2 legs only where built in */
        for (i = 0; i < PAPER_POSE_COUNT; ++i) {
            paper_pose_fill[i](&sc, &set);
            set.optimizer = &probe;
            if (g2) set.continuity = PHF_CONTINUITY_G2;
            ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
        }
    }
    ck_assert_int_ge(g_above_checked, PAPER_POSE_COUNT * 150 * 8);
    ck_assert_int_gt(g_above_stopped, PAPER_POSE_COUNT * 75);   /* the early stops were exercised */
}
END_TEST

/* The greedy optimiser with the early stops gives the plan it gives without
 * them (the default mhpsga, behind a wrapper that hides fitness_above). */
static phf_status hide_above_run(const phf_optimizer *self, const phf_opt_problem *pb,
                                 const phf_opt_settings *st, phf_opt_workspace *w, phf_opt_result *out)
{
    phf_opt_problem plain = *pb;
    phf_optimizer base;
    (void)self;
    ck_assert_ok(phf_opt_builtin(0, &base));
    plain.fitness_above = NULL;
    return phf_opt_run(&base, &plain, st, w, out);
}

START_TEST(early_stops_change_no_plan)
{
    static const phf_optimizer hide = { "test-hide-above", NULL, hide_above_run, NULL };
    static phf_plan_result plain;
    phf_scenario sc;
    phf_plan_settings set;
    int i = _i % PAPER_POSE_COUNT, k;
    paper_pose_fill[i](&sc, &set);
    if (_i >= PAPER_POSE_COUNT) set.continuity = PHF_CONTINUITY_G2;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    set.optimizer = &hide;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &plain));
    ck_assert_int_eq(res.evaluations, plain.evaluations);
    ck_assert(memcmp(&res.cost, &plain.cost, sizeof res.cost) == 0);
    ck_assert_int_eq(res.n_segments, plain.n_segments);
    for (k = 0; k < res.n_segments; ++k)
        ck_assert(memcmp(res.segment[k].p, plain.segment[k].p, sizeof res.segment[k].p) == 0);
    ck_assert(memcmp(res.conv, plain.conv, sizeof res.conv) == 0);
}
END_TEST

START_TEST(stage1_fitness_equals_the_public_geometry)
{
    static const phf_optimizer probe = { "test-probe", NULL, probe_run, NULL };
    phf_scenario sc;
    phf_plan_settings set;
    int i;
    memset(&g_probe, 0, sizeof g_probe);
    for (i = 0; i < 2 * PAPER_POSE_COUNT; ++i) {
        paper_pose_fill[i % PAPER_POSE_COUNT](&sc, &set);
        if (i >= PAPER_POSE_COUNT) sc.goal.heading -= 2.0;   /* a sharp turn onto the goal */
        set.optimizer = &probe;
        g_probe.sc = &sc;
        g_probe.set = &set;
        g_probe.stage = 0;
        ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
        ck_assert_int_eq(g_probe.stage, 2);
    }
    ck_assert_int_gt(g_probe.clean, 100);
    ck_assert_int_gt(g_probe.clean_turn, 10);
    ck_assert_int_gt(g_probe.dirty, 100);
    ck_assert_int_gt(g_probe.rho_only, 0);
    ck_assert_int_gt(g_probe.start_turn, 10);
    ck_assert_int_gt(g_probe.goal_turn, 10);
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("plan");
    TCase *tc = tcase_create("plan");
    tcase_set_timeout(tc, 300);
    tcase_add_loop_test(tc, paper_poses_plan_ok_and_verify_independently, 0, PAPER_POSE_COUNT);
    tcase_add_test(tc, same_seed_same_bits_different_seed_differs);
    tcase_add_test(tc, uniform_start_differs_and_still_plans_ok);
    tcase_add_test(tc, stop_callback_still_gives_a_path);
    tcase_add_test(tc, stop_at_a_stage_end_stops_the_plan);
    tcase_add_test(tc, budget_is_honoured);
    tcase_add_test(tc, warm_start_replan_is_no_worse);
    tcase_add_test(tc, blocked_unreachable_and_bad_input);
    tcase_add_test(tc, formation_that_cannot_fly_is_infeasible);
    tcase_add_test(tc, a_check_that_fails_is_reported_not_proven);
    tcase_add_test(tc, uav_samples_cover_the_path_at_dt);
    tcase_add_test(tc, junction_and_samples_check_the_result_shape);
    tcase_add_test(tc, uav_samples_validate_the_formation);
    tcase_add_test(tc, stage1_fitness_equals_the_public_geometry);
    tcase_add_test(tc, stage2_reused_segments_give_the_fresh_fitness);
    tcase_add_test(tc, stage2_fitness_above_is_the_fitness_above_the_bar);
    tcase_add_loop_test(tc, early_stops_change_no_plan, 0, (PHF_WITH_G2 ? 2 : 1) * PAPER_POSE_COUNT);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
