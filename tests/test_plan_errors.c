/* test_plan_errors.c -- what phf_plan says when it cannot plan: the input
 * every argument check names (result->input), the cleared result, what
 * blocks a start or a goal (result->violation, checked against the test's
 * own distances), a goal at the start, and the warm start fitted to a
 * replan's shorter graph path (result->warm_start_used). */
#include "check_util.h"
#include <stdio.h>
#include <string.h>
#include "paper_scenarios.h"

static phf_plan_workspace ws;
static phf_plan_result res, res2, expect;

/* ---- Every argument check names its input ----------------------------------- */

/* A result as phf_plan clears it (phf_plan.h), naming `input` [index]. */
static void cleared(phf_plan_result *r, const char *input, int index)
{
    memset(r, 0, sizeof *r);
    r->violation.segment = r->violation.slot = r->violation.obstacle = r->violation.lead = -1;
    r->input = input;
    r->input_index = index;
}

/* phf_plan on a result full of garbage: the status, the input named, and
 * every other byte of the result as a cleared one. */
static void expect_refusal(const phf_scenario *sc, const phf_plan_settings *set, phf_status want,
                           const char *input, int index, const char *what)
{
    phf_status st;
    memset(&res, 0x5a, sizeof res);
    st = phf_plan(sc, set, &ws, &res);
    ck_assert_msg(st == want, "%s: %s, expected %s", what, phf_status_name(st), phf_status_name(want));
    ck_assert_msg(res.input != NULL && strcmp(res.input, input) == 0, "%s: input \"%s\", expected \"%s\"", what,
                  res.input ? res.input : "(null)", input);
    ck_assert_msg(res.input_index == index, "%s: input_index %d, expected %d", what, res.input_index, index);
    cleared(&expect, res.input, index);
    ck_assert_msg(memcmp(&res, &expect, sizeof res) == 0, "%s: the result is not cleared", what);
}

typedef enum { W_LENGTH_NAN, W_BENDING_INF, W_RADAR_NAN, W_LENGTH_0, W_BENDING_NEG, W_RADAR_NEG, SAMPLES_1,
               SAMPLES_BIG, CONTINUITY, BUDGET_NEG, BUDGET_SMALL, BUDGET_SMALL_HPSGA, N_WARM_NEG, N_WARM_BIG,
               WARM_NULL, WARM_NAN, POP_0, POP_BIG, PART_1, PART_BIG, GEN_0, GEN_BIG, MIGRATION, CROSS_MIN_NAN,
               CROSS_MAX_NAN, CROSS_MIN_NEG, CROSS_MAX_BIG, CROSS_MAX_LOW, MUT_MIN_NAN, MUT_MAX_NAN, MUT_MIN_NEG,
               MUT_MAX_BIG, MUT_MAX_LOW, N_SLOTS_0, N_SLOTS_BIG, SPEED_NAN, RADIUS_INF, SLOT_NAN, SPEED_MIN_NAN,
               SPEED_MAX_NAN, TURN_NAN, SPEED_MIN_0, SPEED_MAX_LOW, TURN_0, SPEED_0, RADIUS_NEG, SLOT_OUTSIDE,
               SLOT_TWICE, AREA_NAN, AREA_FLIPPED, N_RECTS_NEG, N_RADARS_NEG, N_RECTS_BIG, N_RADARS_BIG, RECT_NAN,
               RECT_FLIPPED, RECT_TYPE, RADAR_NAN, RADAR_RADIUS_0, START_X, START_Y, START_HEADING, GOAL_X, GOAL_Y,
               GOAL_HEADING, GOAL_AT_START, GOAL_AT_START_TURNED, N_CASES } bad_case;

typedef struct { phf_status st; const char *input; int index; } refusal;

/* Paper pose 1 with one bad value; the refusal it must give. */
static refusal spoil(int c, phf_scenario *sc, phf_plan_settings *set, phf_waypoint *warm)
{
    phf_formation *f = &sc->formation;
    phf_threat_map *m = &sc->map;
    paper_pose_0(sc, set);
    switch ((bad_case)c) {
    case W_LENGTH_NAN: set->w_length = NAN; return (refusal){ PHF_E_NONFINITE, "settings.w_length", -1 };
    case W_BENDING_INF: set->w_bending = INFINITY; return (refusal){ PHF_E_NONFINITE, "settings.w_bending", -1 };
    case W_RADAR_NAN: set->w_radar = NAN; return (refusal){ PHF_E_NONFINITE, "settings.w_radar", -1 };
    case W_LENGTH_0: set->w_length = 0.0; return (refusal){ PHF_E_BAD_ARG, "settings.w_length", -1 };
    case W_BENDING_NEG: set->w_bending = -1.0; return (refusal){ PHF_E_BAD_ARG, "settings.w_bending", -1 };
    case W_RADAR_NEG: set->w_radar = -1e-9; return (refusal){ PHF_E_BAD_ARG, "settings.w_radar", -1 };
    case SAMPLES_1: set->samples_per_segment = 1; return (refusal){ PHF_E_BAD_ARG, "settings.samples_per_segment", -1 };
    case SAMPLES_BIG:
        set->samples_per_segment = 10001;
        return (refusal){ PHF_E_BAD_ARG, "settings.samples_per_segment", -1 };
    case CONTINUITY: set->continuity = 3; return (refusal){ PHF_E_BAD_ARG, "settings.continuity", -1 };
    case BUDGET_NEG: set->max_evaluations = -1; return (refusal){ PHF_E_BAD_ARG, "settings.max_evaluations", -1 };
    case BUDGET_SMALL:   /* 5 x 20 particles: the initial population needs 100 */
        set->max_evaluations = 99;
        return (refusal){ PHF_E_BAD_ARG, "settings.max_evaluations", -1 };
    case BUDGET_SMALL_HPSGA: {
        static phf_optimizer hpsga;
        ck_assert_ok(phf_opt_builtin(1, &hpsga));
        set->optimizer = &hpsga;
        set->opt.populations = 2; set->opt.particles = 6;
        set->max_evaluations = 11;
        return (refusal){ PHF_E_BAD_ARG, "settings.max_evaluations", -1 };
    }
    case N_WARM_NEG: set->n_warm_start = -1; return (refusal){ PHF_E_BAD_ARG, "settings.n_warm_start", -1 };
    case N_WARM_BIG:
        set->warm_start = warm; set->n_warm_start = PHF_MAX_WAYPOINTS + 1;
        return (refusal){ PHF_E_BAD_ARG, "settings.n_warm_start", -1 };
    case WARM_NULL: set->n_warm_start = 2; return (refusal){ PHF_E_NULL, "settings.warm_start", -1 };
    case WARM_NAN:
        memset(warm, 0, 3 * sizeof *warm);
        warm[2].m = NAN;
        set->warm_start = warm; set->n_warm_start = 3;
        return (refusal){ PHF_E_NONFINITE, "settings.warm_start[]", 2 };
    case POP_0: set->opt.populations = 0; return (refusal){ PHF_E_BAD_ARG, "settings.opt.populations", -1 };
    case POP_BIG:
        set->opt.populations = PHF_MAX_POPULATIONS + 1;
        return (refusal){ PHF_E_CAPACITY, "settings.opt.populations", -1 };
    case PART_1: set->opt.particles = 1; return (refusal){ PHF_E_BAD_ARG, "settings.opt.particles", -1 };
    case PART_BIG:
        set->opt.particles = PHF_MAX_PARTICLES + 1;
        return (refusal){ PHF_E_CAPACITY, "settings.opt.particles", -1 };
    case GEN_0: set->opt.generations = 0; return (refusal){ PHF_E_BAD_ARG, "settings.opt.generations", -1 };
    case GEN_BIG:
        set->opt.generations = PHF_MAX_GENERATIONS + 1;
        return (refusal){ PHF_E_CAPACITY, "settings.opt.generations", -1 };
    case MIGRATION:
        set->opt.migration_interval = -1;
        return (refusal){ PHF_E_BAD_ARG, "settings.opt.migration_interval", -1 };
    case CROSS_MIN_NAN:
        set->opt.crossover_min = NAN;
        return (refusal){ PHF_E_NONFINITE, "settings.opt.crossover_min", -1 };
    case CROSS_MAX_NAN:
        set->opt.crossover_max = INFINITY;
        return (refusal){ PHF_E_NONFINITE, "settings.opt.crossover_max", -1 };
    case CROSS_MIN_NEG:
        set->opt.crossover_min = -0.1;
        return (refusal){ PHF_E_BAD_ARG, "settings.opt.crossover_min", -1 };
    case CROSS_MAX_BIG:
        set->opt.crossover_max = 1.1;
        return (refusal){ PHF_E_BAD_ARG, "settings.opt.crossover_max", -1 };
    case CROSS_MAX_LOW:
        set->opt.crossover_max = 0.5;   /* below crossover_min 0.7 */
        return (refusal){ PHF_E_BAD_ARG, "settings.opt.crossover_max", -1 };
    case MUT_MIN_NAN:
        set->opt.mutation_min = NAN;
        return (refusal){ PHF_E_NONFINITE, "settings.opt.mutation_min", -1 };
    case MUT_MAX_NAN:
        set->opt.mutation_max = NAN;
        return (refusal){ PHF_E_NONFINITE, "settings.opt.mutation_max", -1 };
    case MUT_MIN_NEG:
        set->opt.mutation_min = -0.01;
        return (refusal){ PHF_E_BAD_ARG, "settings.opt.mutation_min", -1 };
    case MUT_MAX_BIG: set->opt.mutation_max = 2.0; return (refusal){ PHF_E_BAD_ARG, "settings.opt.mutation_max", -1 };
    case MUT_MAX_LOW:
        set->opt.mutation_max = 0.005;
        return (refusal){ PHF_E_BAD_ARG, "settings.opt.mutation_max", -1 };
    case N_SLOTS_0: f->n_slots = 0; return (refusal){ PHF_E_BAD_ARG, "formation.n_slots", -1 };
    case N_SLOTS_BIG: f->n_slots = PHF_MAX_SLOTS + 1; return (refusal){ PHF_E_CAPACITY, "formation.n_slots", -1 };
    case SPEED_NAN: f->speed = NAN; return (refusal){ PHF_E_NONFINITE, "formation.speed", -1 };
    case RADIUS_INF:
        f->safety_radius = INFINITY;
        return (refusal){ PHF_E_NONFINITE, "formation.safety_radius", -1 };
    case SLOT_NAN: f->slot[1].y = NAN; return (refusal){ PHF_E_NONFINITE, "formation.slot[]", 1 };
    case SPEED_MIN_NAN:
        f->uav[2].speed_min = NAN;
        return (refusal){ PHF_E_NONFINITE, "formation.uav[].speed_min", 2 };
    case SPEED_MAX_NAN:
        f->uav[1].speed_max = INFINITY;
        return (refusal){ PHF_E_NONFINITE, "formation.uav[].speed_max", 1 };
    case TURN_NAN:
        f->uav[0].turn_rate_max = NAN;
        return (refusal){ PHF_E_NONFINITE, "formation.uav[].turn_rate_max", 0 };
    case SPEED_MIN_0:
        f->uav[1].speed_min = 0.0;
        return (refusal){ PHF_E_BAD_ARG, "formation.uav[].speed_min", 1 };
    case SPEED_MAX_LOW:
        f->uav[2].speed_max = f->uav[2].speed_min;
        return (refusal){ PHF_E_BAD_ARG, "formation.uav[].speed_max", 2 };
    case TURN_0:
        f->uav[2].turn_rate_max = 0.0;
        return (refusal){ PHF_E_BAD_ARG, "formation.uav[].turn_rate_max", 2 };
    case SPEED_0: f->speed = 0.0; return (refusal){ PHF_E_BAD_ARG, "formation.speed", -1 };
    case RADIUS_NEG: f->safety_radius = -0.1; return (refusal){ PHF_E_BAD_ARG, "formation.safety_radius", -1 };
    case SLOT_OUTSIDE: f->slot[2].x = -0.7; return (refusal){ PHF_E_BAD_ARG, "formation.slot[]", 2 };
    case SLOT_TWICE: f->slot[2] = f->slot[0]; return (refusal){ PHF_E_DEGENERATE, "formation.slot[]", 2 };
    case AREA_NAN: m->area[3] = NAN; return (refusal){ PHF_E_NONFINITE, "map.area", -1 };
    case AREA_FLIPPED: m->area[0] = 200.0; return (refusal){ PHF_E_BAD_ARG, "map.area", -1 };
    case N_RECTS_NEG: m->n_rects = -1; return (refusal){ PHF_E_BAD_ARG, "map.n_rects", -1 };
    case N_RADARS_NEG: m->n_radars = -2; return (refusal){ PHF_E_BAD_ARG, "map.n_radars", -1 };
    case N_RECTS_BIG: m->n_rects = PHF_MAX_OBSTACLES + 1; return (refusal){ PHF_E_CAPACITY, "map.n_rects", -1 };
    case N_RADARS_BIG: m->n_radars = PHF_MAX_RADARS + 1; return (refusal){ PHF_E_CAPACITY, "map.n_radars", -1 };
    case RECT_NAN: m->rect[3].ymax = NAN; return (refusal){ PHF_E_NONFINITE, "map.rect[]", 3 };
    case RECT_FLIPPED: m->rect[5].xmin = 100.0; return (refusal){ PHF_E_BAD_ARG, "map.rect[]", 5 };
    case RECT_TYPE: m->rect[7].type = 2; return (refusal){ PHF_E_BAD_ARG, "map.rect[]", 7 };
    case RADAR_NAN: m->radar[4].center.x = NAN; return (refusal){ PHF_E_NONFINITE, "map.radar[]", 4 };
    case RADAR_RADIUS_0: m->radar[1].radius = 0.0; return (refusal){ PHF_E_BAD_ARG, "map.radar[]", 1 };
    case START_X: sc->start.x = NAN; return (refusal){ PHF_E_NONFINITE, "start.x", -1 };
    case START_Y: sc->start.y = INFINITY; return (refusal){ PHF_E_NONFINITE, "start.y", -1 };
    case START_HEADING: sc->start.heading = NAN; return (refusal){ PHF_E_NONFINITE, "start.heading", -1 };
    case GOAL_X: sc->goal.x = -INFINITY; return (refusal){ PHF_E_NONFINITE, "goal.x", -1 };
    case GOAL_Y: sc->goal.y = NAN; return (refusal){ PHF_E_NONFINITE, "goal.y", -1 };
    case GOAL_HEADING: sc->goal.heading = INFINITY; return (refusal){ PHF_E_NONFINITE, "goal.heading", -1 };
    case GOAL_AT_START: sc->goal = sc->start; return (refusal){ PHF_E_DEGENERATE, "goal", -1 };
    case GOAL_AT_START_TURNED:   /* a different heading does not make it a path */
        sc->goal = sc->start;
        sc->goal.heading += 3.0;
        return (refusal){ PHF_E_DEGENERATE, "goal", -1 };
    default: break;
    }
    return (refusal){ PHF_OK, "", -1 };
}

START_TEST(every_argument_check_names_its_input)
{
    phf_scenario sc;
    phf_plan_settings set;
    phf_waypoint warm[PHF_MAX_WAYPOINTS + 1];
    refusal want;
    char what[64];
    want = spoil(_i, &sc, &set, warm);
    snprintf(what, sizeof what, "case %d", _i);
    expect_refusal(&sc, &set, want.st, want.input, want.index, what);
    /* The formation's and the map's statuses are their validators'. */
    if (_i >= N_SLOTS_0 && _i <= SLOT_TWICE) ck_assert_status(phf_formation_validate(&sc.formation), want.st);
    if (_i >= AREA_NAN && _i <= RADAR_RADIUS_0) ck_assert_status(phf_threat_map_validate(&sc.map), want.st);
}
END_TEST

/* The budget's least value is the initial population: 100 plans. */
START_TEST(budget_of_one_initial_population_plans)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_0(&sc, &set);
    set.max_evaluations = (long)set.opt.populations * set.opt.particles;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert(res.input == NULL && res.input_index == -1);
    ck_assert_int_le(res.evaluations, 2 * set.max_evaluations);
}
END_TEST

START_TEST(null_arguments_name_themselves)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_0(&sc, &set);
    ck_assert_status(phf_plan(&sc, &set, &ws, NULL), PHF_E_NULL);
    expect_refusal(NULL, &set, PHF_E_NULL, "sc", -1, "sc NULL");
    expect_refusal(&sc, NULL, PHF_E_NULL, "settings", -1, "settings NULL");
    memset(&res, 0x5a, sizeof res);
    ck_assert_status(phf_plan(&sc, &set, NULL, &res), PHF_E_NULL);
    ck_assert_str_eq(res.input, "ws");
    ck_assert_int_eq(res.violation.segment, -1);
}
END_TEST

#if !PHF_WITH_G2
START_TEST(g2_in_a_g1_only_build_names_continuity)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_0(&sc, &set);
    set.continuity = PHF_CONTINUITY_G2;
    expect_refusal(&sc, &set, PHF_E_BAD_ARG, "settings.continuity", -1, "G2 in a G1-only build");
}
END_TEST
#endif

/* A plugin's own refusal names the optimiser, unless the budget is below
 * the initial population (then the budget, whoever refuses it). */
static phf_status refuse_run(const phf_optimizer *self, const phf_opt_problem *pb, const phf_opt_settings *st,
                             phf_opt_workspace *w, phf_opt_result *out)
{
    (void)pb; (void)st; (void)w; (void)out;
    return *(const phf_status *)self->config;
}

START_TEST(an_optimizer_refusal_names_the_optimizer)
{
    static const phf_status no_conv = PHF_E_NO_CONVERGENCE, bad = PHF_E_BAD_ARG;
    phf_optimizer opt = { "refuser", NULL, refuse_run, &no_conv };
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_0(&sc, &set);
    set.optimizer = &opt;
    expect_refusal(&sc, &set, PHF_E_NO_CONVERGENCE, "settings.optimizer", -1, "plugin: no convergence");
    opt.config = &bad;
    expect_refusal(&sc, &set, PHF_E_BAD_ARG, "settings.optimizer", -1, "plugin: bad argument");
    set.max_evaluations = 50;
    expect_refusal(&sc, &set, PHF_E_BAD_ARG, "settings.max_evaluations", -1, "plugin: small budget");
}
END_TEST

/* The graph's failures name the map: a goal walled in, and more candidate
 * waypoints than the graph holds. */
START_TEST(graph_failures_name_the_map)
{
    phf_scenario sc;
    phf_plan_settings set;
    int i, j;
    paper_pose_0(&sc, &set);
    sc.goal.x = 115; sc.goal.y = 70; sc.goal.heading = 0.0;
    sc.map.n_rects = 4;
    sc.map.rect[0] = (phf_rect){ 105, 60, 125, 62, PHF_RECT_OBSTACLE };
    sc.map.rect[1] = (phf_rect){ 105, 78, 125, 80, PHF_RECT_OBSTACLE };
    sc.map.rect[2] = (phf_rect){ 105, 60, 107, 80, PHF_RECT_OBSTACLE };
    sc.map.rect[3] = (phf_rect){ 123, 60, 125, 80, PHF_RECT_OBSTACLE };
    expect_refusal(&sc, &set, PHF_E_UNREACHABLE, "map", -1, "walled-in goal");
#if PHF_MAX_GRAPH_VERTICES <= 128
    /* A grid of every rectangle and radar the map holds: far more
     * Delaunay edges, so candidates, than PHF_MAX_GRAPH_VERTICES. */
    paper_pose_0(&sc, &set);
    sc.map.n_rects = PHF_MAX_OBSTACLES;
    sc.map.n_radars = PHF_MAX_RADARS;
    for (i = 0; i < PHF_MAX_OBSTACLES; ++i) {
        double x = 20.0 + 100.0 * (i % 8) / 8.0 + 0.37 * (i / 8), y = 20.0 + 6.0 * (i / 8);
        sc.map.rect[i] = (phf_rect){ x, y, x + 0.2, y + 0.2, PHF_RECT_OBSTACLE };
    }
    for (j = 0; j < PHF_MAX_RADARS; ++j) {
        sc.map.radar[j].center = phf_v2(23.0 + 100.0 * (j % 8) / 8.0, 22.5 + 6.0 * (j / 8) + 0.1 * (j % 3));
        sc.map.radar[j].radius = 1.0;
    }
    expect_refusal(&sc, &set, PHF_E_CAPACITY, "map", -1, "too many candidates");
#endif
}
END_TEST

/* ---- What blocks a start or a goal ------------------------------------------ */

/* The test's own signed distance from p to r (phf_geom.h's definition). */
static double sdist(const phf_rect *r, phf_vec2 p)
{
    double dx = fmax(fmax(r->xmin - p.x, p.x - r->xmax), 0.0), dy = fmax(fmax(r->ymin - p.y, p.y - r->ymax), 0.0);
    if (dx > 0.0 || dy > 0.0) return hypot(dx, dy);
    return -fmin(fmin(p.x - r->xmin, r->xmax - p.x), fmin(p.y - r->ymin, r->ymax - p.y));
}

static double area_slack(const phf_threat_map *m, phf_vec2 p)
{
    return fmin(fmin(p.x - m->area[0], m->area[2] - p.x), fmin(p.y - m->area[1], m->area[3] - p.y));
}

/* phf_plan gives PHF_E_BLOCKED about `lead` (0 start, 1 goal), `which`
 * (rectangle `rect`, or the area), at a point `t` of the way along the
 * lead leg (t_lo <= t <= t_hi); checked against the test's own geometry:
 * the leg is 1/kappa_max long along the pose's heading (ahead of the
 * start, behind the goal), `where` is on it, value is the measure there
 * and the least along the leg, below its limit. */
static void expect_blocked(const phf_scenario *sc, const phf_plan_settings *set, int lead, int which, int rect,
                           double t_lo, double t_hi)
{
    const phf_plan_violation *v = &res.violation;
    const phf_pose *pose = lead ? &sc->goal : &sc->start;
    double dir = lead ? -1.0 : 1.0, rho, least = INFINITY, at;
    phf_vec2 end;
    int k;
    memset(&res, 0x5a, sizeof res);
    ck_assert_status(phf_plan(sc, set, &ws, &res), PHF_E_BLOCKED);
    ck_assert_str_eq(res.input, lead ? "goal" : "start");
    ck_assert_int_eq(res.input_index, -1);
    ck_assert_int_eq(v->lead, lead);
    ck_assert_int_eq(v->which, which);
    ck_assert_int_eq(v->obstacle, rect);
    ck_assert_int_eq(v->segment, -1);
    ck_assert_int_eq(v->slot, -1);
    ck_assert_int_eq(v->decided, 1);
    ck_assert_msg(v->t >= t_lo && v->t <= t_hi, "t = %g not in [%g, %g]", v->t, t_lo, t_hi);
    ck_assert_int_eq(res.n_waypoints, 0);
    ck_assert_int_eq(res.n_segments, 0);
    ck_assert_int_eq(res.feasible, 0);
    /* kappa_max is set: the lead leg is one turning radius long. */
    ck_assert_ok(phf_formation_kappa_max(&sc->formation, &rho, NULL));
    ck_assert_close(res.kappa_max, rho, 0.0);
    rho = 1.0 / rho;
    end = phf_v2(pose->x + dir * rho * cos(pose->heading), pose->y + dir * rho * sin(pose->heading));
    ck_assert_close(v->where.x, pose->x + v->t * (end.x - pose->x), 1e-9 * (1.0 + rho));
    ck_assert_close(v->where.y, pose->y + v->t * (end.y - pose->y), 1e-9 * (1.0 + rho));
    for (k = 0; k <= 20000; ++k) {   /* the measure along the leg (only at the pose if t = 0) */
        double s = v->t > 0.0 ? k / 20000.0 : 0.0;
        phf_vec2 p = phf_v2(pose->x + s * (end.x - pose->x), pose->y + s * (end.y - pose->y));
        double d = which == PHF_CONSTRAINT_AREA ? area_slack(&sc->map, p) : sdist(&sc->map.rect[rect], p);
        least = fmin(least, d);
    }
    at = which == PHF_CONSTRAINT_AREA ? area_slack(&sc->map, v->where) : sdist(&sc->map.rect[rect], v->where);
    ck_assert_close(v->value, at, 1e-9 * (1.0 + rho));
    ck_assert_msg(v->value <= least + 1e-9 * (1.0 + rho) && v->value >= least - 1e-4 * rho,
                  "value %.9g, least along the leg %.9g", v->value, least);
    if (which == PHF_CONSTRAINT_AREA) {
        ck_assert(v->value < 0.0);
        ck_assert_close(v->limit, 0.0, 0.0);
    } else {
        ck_assert(v->value < sc->formation.safety_radius);
        ck_assert_close(v->limit, sc->formation.safety_radius, 0.0);
    }
}

START_TEST(blocked_at_the_start_and_the_goal_themselves)
{
    phf_scenario sc;
    phf_plan_settings set;
    paper_pose_0(&sc, &set);
    sc.start.x = 32; sc.start.y = 10;              /* inside obstacles[0] */
    expect_blocked(&sc, &set, 0, PHF_CONSTRAINT_CLEARANCE, 0, 0.0, 0.0);
    ck_assert(res.violation.value < 0.0);
    paper_pose_0(&sc, &set);
    sc.goal.x = 47.6; sc.goal.y = 19.0;           /* 0.4 km west of obstacles[1] */
    expect_blocked(&sc, &set, 1, PHF_CONSTRAINT_CLEARANCE, 1, 0.0, 0.0);
    ck_assert_close(res.violation.value, 0.4, 1e-12);
    paper_pose_0(&sc, &set);
    sc.start.y = -5.5;                            /* outside the area */
    expect_blocked(&sc, &set, 0, PHF_CONSTRAINT_AREA, -1, 0.0, 0.0);
    ck_assert_close(res.violation.value, -0.5, 1e-12);
}
END_TEST

START_TEST(blocked_by_a_rectangle_on_a_lead_leg)
{
    phf_scenario sc;
    phf_plan_settings set;
    double rho = 1.0 / 0.45;
    phf_vec2 p;
    paper_pose_0(&sc, &set);
    /* A small rectangle 1.5 km ahead of the start, across its lead leg. */
    p = phf_v2(sc.start.x + 1.5 * cos(sc.start.heading), sc.start.y + 1.5 * sin(sc.start.heading));
    sc.map.rect[sc.map.n_rects++] = (phf_rect){ p.x - 0.2, p.y - 0.2, p.x + 0.2, p.y + 0.2, PHF_RECT_NO_FLY };
    expect_blocked(&sc, &set, 0, PHF_CONSTRAINT_CLEARANCE, 8, 0.3 / rho, 1.0);
    ck_assert(res.violation.value < 0.0);          /* the leg runs through it */
    /* One 1 km behind the goal, off its lead leg by 0.3 km. */
    paper_pose_0(&sc, &set);
    p = phf_v2(sc.goal.x - 1.0 * cos(sc.goal.heading), sc.goal.y - 1.0 * sin(sc.goal.heading));
    p = phf_v2(p.x + 0.3 * -sin(sc.goal.heading) + 0.1, p.y + 0.3 * cos(sc.goal.heading));
    sc.map.rect[sc.map.n_rects++] = (phf_rect){ p.x, p.y, p.x + 0.5, p.y + 0.5, PHF_RECT_OBSTACLE };
    expect_blocked(&sc, &set, 1, PHF_CONSTRAINT_CLEARANCE, 8, 0.1, 0.9);
    ck_assert(res.violation.value > 0.0);
}
END_TEST

START_TEST(blocked_by_the_area_with_a_small_kappa_max)
{
    phf_scenario sc;
    phf_plan_settings set;
    int u;
    /* A narrow speed band: kappa_max ~0.0025 1/km, a 400 km lead leg. */
    paper_pose_0(&sc, &set);
    for (u = 0; u < sc.formation.n_slots; ++u) { sc.formation.uav[u].speed_min = 99.9; sc.formation.uav[u].speed_max = 100.1; }
    expect_blocked(&sc, &set, 0, PHF_CONSTRAINT_AREA, -1, 1.0, 1.0);
    ck_assert_close(res.kappa_max, 0.0025, 1e-5);
    /* turn_rate_max 1e-6 rad/s: kappa_max 8e-6 1/km, 125 000 km. */
    paper_pose_0(&sc, &set);
    for (u = 0; u < sc.formation.n_slots; ++u) sc.formation.uav[u].turn_rate_max = 1e-6;
    expect_blocked(&sc, &set, 0, PHF_CONSTRAINT_AREA, -1, 1.0, 1.0);
    ck_assert_close(res.kappa_max, 8e-6, 1e-15);
    /* The goal's lead leg, behind a goal near the east edge heading west. */
    paper_pose_0(&sc, &set);
    sc.goal.x = 134.0; sc.goal.heading = PHF_PI;
    expect_blocked(&sc, &set, 1, PHF_CONSTRAINT_AREA, -1, 1.0, 1.0);
}
END_TEST

/* ---- The warm start fitted to a replan ---------------------------------------- */

/* Replans from 8 poses along the pose-1 plan, warm-started as
 * examples/firmware_replan.c does (the pose, then the waypoints ahead):
 * every one uses its warm start, also where the new graph path is shorter
 * (it leaves out a waypoint, or has none inside), and gives the same bits
 * as the warm start with those waypoints dropped by hand. */
START_TEST(warm_start_fits_a_shorter_replan)
{
    phf_scenario sc, sc2;
    phf_plan_settings set, set2;
    phf_waypoint warm[PHF_MAX_WAYPOINTS], hand[PHF_MAX_WAYPOINTS];
    double total = 0.0;
    int k, shorter = 0;
    paper_pose_0(&sc, &set);
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert_int_eq(res.warm_start_used, 0);
    for (k = 0; k < res.n_segments; ++k) total += res.segment[k].length;
    for (k = 1; k <= 8; ++k) {
        double a = total * k / 9.0;
        phf_ph5_point pt;
        int seg = 0, i, j, n = 0, h = 0;
        while (seg + 1 < res.n_segments && a > res.segment[seg].length) a -= res.segment[seg++].length;
        ck_assert_ok(phf_ph5_eval_at_length(&res.segment[seg], a, &pt));
        warm[n].x = pt.pos.x; warm[n].y = pt.pos.y; warm[n].heading = pt.heading;
        warm[n].m = res.waypoint[seg].m; warm[n++].kappa = 0.0;
        for (i = seg + 1; i < res.n_waypoints; ++i) warm[n++] = res.waypoint[i];
        sc2 = sc;
        sc2.start.x = pt.pos.x; sc2.start.y = pt.pos.y; sc2.start.heading = pt.heading;
        set2 = set;
        set2.warm_start = warm; set2.n_warm_start = n;
        set2.max_evaluations = 300;
        ck_assert_ok(phf_plan(&sc2, &set2, &ws, &res2));
        ck_assert_msg(res2.warm_start_used, "replan %d: warm start not used", k);
        if (res2.n_waypoints == n) continue;
        ++shorter;
        /* By hand: the old plan's waypoints on the candidates (the same
         * graph vertices, bit for bit) that the new path goes through.
         * Interior waypoint i of a plan is its graph_path[i + 1] (after the
         * start's lead point) before stage 1 slid it. */
        hand[h++] = warm[0];
        for (i = 1; i + 1 < res2.n_waypoints; ++i) {
            phf_vec2 g = res2.graph_path[i + 1];
            for (j = seg + 1; j + 1 < res.n_waypoints; ++j)
                if (memcmp(&res.graph_path[j + 1], &g, sizeof g) == 0) break;
            ck_assert_msg(j + 1 < res.n_waypoints, "replan %d: a new candidate", k);
            hand[h++] = res.waypoint[j];
        }
        hand[h++] = warm[n - 1];
        ck_assert_int_eq(h, res2.n_waypoints);
        set2.warm_start = hand; set2.n_warm_start = h;
        {
            static phf_plan_result res3;
            ck_assert_ok(phf_plan(&sc2, &set2, &ws, &res3));
            ck_assert_msg(memcmp(&res3, &res2, sizeof res3) == 0, "replan %d: not the hand-fitted warm start's bits", k);
        }
    }
    ck_assert_int_ge(shorter, 2);   /* on this tree: 5 -> 4 waypoints once, 4 -> 2 twice, 3 -> 2 once */
}
END_TEST

/* A warm start that fits nowhere is not used: other points, another count. */
START_TEST(warm_start_that_does_not_fit_is_not_used)
{
    phf_scenario sc;
    phf_plan_settings set;
    phf_waypoint warm[PHF_MAX_WAYPOINTS];
    int i, n;
    paper_pose_0(&sc, &set);
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    n = res.n_waypoints;
    memcpy(warm, res.waypoint, (size_t)n * sizeof warm[0]);
    set.max_evaluations = 300;
    set.warm_start = warm;
    set.n_warm_start = n;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res2));
    ck_assert_int_eq(res2.warm_start_used, 1);     /* its own plan's waypoints */
    for (i = 1; i + 1 < n; ++i) { warm[i].x += 3.0; warm[i].y -= 2.0; }
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res2));
    ck_assert_int_eq(res2.warm_start_used, 1);     /* off the intervals, same count: waypoint by waypoint */
    warm[n] = warm[n - 1];                         /* one more, and none on the intervals */
    set.n_warm_start = n + 1;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res2));
    ck_assert_int_eq(res2.warm_start_used, 0);
    set.warm_start = NULL; set.n_warm_start = 0;
    ck_assert_ok(phf_plan(&sc, &set, &ws, &res));
    ck_assert_int_eq(res.warm_start_used, 0);
    ck_assert(memcmp(&res, &res2, sizeof res) == 0);   /* unused: the plan without one */
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("plan_errors");
    TCase *tc = tcase_create("plan_errors");
    tcase_set_timeout(tc, 300);
    tcase_add_loop_test(tc, every_argument_check_names_its_input, 0, N_CASES);
    tcase_add_test(tc, budget_of_one_initial_population_plans);
    tcase_add_test(tc, null_arguments_name_themselves);
#if !PHF_WITH_G2
    tcase_add_test(tc, g2_in_a_g1_only_build_names_continuity);
#endif
    tcase_add_test(tc, an_optimizer_refusal_names_the_optimizer);
    tcase_add_test(tc, graph_failures_name_the_map);
    tcase_add_test(tc, blocked_at_the_start_and_the_goal_themselves);
    tcase_add_test(tc, blocked_by_a_rectangle_on_a_lead_leg);
    tcase_add_test(tc, blocked_by_the_area_with_a_small_kappa_max);
    tcase_add_test(tc, warm_start_fits_a_shorter_replan);
    tcase_add_test(tc, warm_start_that_does_not_fit_is_not_used);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
