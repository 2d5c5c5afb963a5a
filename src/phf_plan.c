/*
 * phf_plan.c -- the end-to-end planner (paper Section 4): graph path,
 * stage 1 (waypoints slide on their Delaunay edges), stage 2 (quintic PH
 * segments: phf_plan_stage2.c, sampled by phf_plan_sample.c), certified
 * verdict, per-UAV reference paths.
 *
 * Choices the paper leaves open, and ours:
 *  - Stage 1 fitness: Eq. 19's terms on the polyline through the waypoints,
 *    1 / (alpha L + gamma R + penalty), R in closed form on each leg; each
 *    leg is measured only against the threats near the box its waypoints
 *    can slide in (phf_leg_screen, built once per plan).  The penalty (see
 *    constraint handling) sums the clearance and area violations
 *    (rect_total + area_worst) / max(r, 1e-3) and the room to turn.
 *  - Stage 1's room to turn (ours: the paper's stage 1 ignores curvature).
 *    On the polyline p_0 .. p_{n-1} (start, waypoints, goal; the graph's
 *    lead points are not in it), rho = 1 / kappa_max: direction d_{-1} the
 *    start heading, d_k = p_{k+1} - p_k for leg k (a leg of zero length
 *    points along +x), d_{n-1} the goal heading.  The turn phi_i in [0, pi]
 *    at p_i is the angle from d_{i-1} to d_i, its tangent length
 *    t_i = TURN_ROOM rho tan(min(phi_i, pi - 1e-3) / 2), TURN_ROOM = 1.3
 *    (a circular turn needs rho tan(phi / 2) on both sides, the PH curves'
 *    gentler turns more).  Leg k, of length L_k, needs
 *    N_k = max(t_k + t_{k+1}, rho) (a leg shorter than a turning radius
 *    leaves no room to change heading between its ends), and the term is the
 *    sum over the legs with N_k > L_k of (N_k - L_k) / max(L_k, 1e-3); any
 *    such leg counts as a violation.
 *  - Stage 2 particle: (m_0, m_1, chi_1, ..., m_{n-2}, chi_{n-2}, m_{n-1}):
 *    the tangent modulus at every waypoint and the heading at every interior
 *    one (start and goal headings are given).  Ranges: m_i in
 *    [M_LO, M_HI] x the shorter chord next to waypoint i; chi_i within
 *    CHI_SPAN of the direction bisecting the two chords at waypoint i.
 *  - G2 (settings.continuity): each leg is a PH quintic triarc (phf_g2.h)
 *    and every interior waypoint adds its curvature kappa_i in
 *    [-kappa_max, kappa_max] x (1 - MARGIN) to the particle, right after
 *    chi_i; moduli scale with a third of the chord; start and goal
 *    curvature 0 (straight flight there); the N_p samples of a leg are
 *    shared by its three pieces.  See doc/G2.md.
 *  - The initial population holds one heuristic particle (the warm start
 *    when given, else moduli = shorter adjacent chord and bisector
 *    headings); the rest is uniform in the box (settings.uniform_start:
 *    uniform only, as the paper).
 *  - Constraint handling: a penalty PHF_PLAN_PENALTY x (1 + sum of normalised
 *    violations) when anything is violated, so that any feasible path beats
 *    any infeasible one and infeasible ones still have a direction.  The
 *    violations are measured on N_p + 1 samples per segment against limits
 *    tightened by a small MARGIN, and between the samples where a
 *    certified screen cannot prove a piece within them (phf_plan_sample.c:
 *    a sharp rate peak fits between two samples); the final verdict is certified
 *    (phf_geom clearance by subdivision, phf_verify for curvature and every
 *    UAV's exact speed and turn rate).
 *  - Stage 2 clearance term: a segment the certified screen (depth
 *    SCREEN_DEPTH) proves clear adds nothing; otherwise the penetrations of
 *    its inscribed polyline (the N_p + 1 samples) are summed over the
 *    rectangles the screen could NOT prove clear only
 *    (phf_bezier_screened_violation).  A deliberate departure from summing
 *    over every rectangle: a chord cuts corners and can come within r of a
 *    rectangle that the curve itself provably keeps r from; such a
 *    rectangle no longer adds a penalty the certified verdict would never
 *    confirm.  Likewise the area term is 0 when the curve is proved inside.
 *    The rectangles that a box round each leg (about the band half a chord
 *    wide on either side of it) keeps far, and the area test where that
 *    box lies inside, are left out of the screen of every segment inside
 *    the box: the box test would dismiss them anyway
 *    (phf_leg_screen_build_curves).
 *  - Radar cost (Eq. 23) over the UAVs' own paths: trapezoid rule on the
 *    same N_p + 1 samples, each UAV's arc length ds_i = sqrt(Q) ds.
 */
#include <string.h>
#include "phf/phf_plan.h"
#include "phf_internal_formation.h"
#include "phf_internal_geom.h"
#include "phf_internal_optim.h"
#include "phf_internal_plan.h"
#include "phf_internal_ph.h"
#include "phf_internal_screen.h"

/* The relative tightening of the limits inside the optimiser (shared with
 * the sampling and stage 2, phf_internal_plan.h). */
#define MARGIN PHF_PLAN_MARGIN
/* Work limits of the certified checks. */
#define CHECK_DEPTH 20
#define KMAX_RTOL PHF_R(1e-9)
#define ENERGY_RTOL PHF_PLAN_ENERGY_RTOL
/* At most this many per-UAV samples per call of phf_plan_sample_uav. */
#define MAX_UAV_SAMPLES 10000000L

/* ---- Settings --------------------------------------------------------------- */

phf_status phf_plan_settings_default(phf_plan_settings *s)
{
    phf_status st;
    if (!s) return PHF_E_NULL;
    memset(s, 0, sizeof *s);
    if ((st = phf_opt_settings_default(&s->opt)) != PHF_OK) return st;
    s->seed = 1u;
    s->w_length = PHF_R(0.03);
    s->w_bending = PHF_R(0.03);
    s->w_radar = PHF_R(0.1);
    s->samples_per_segment = 50;
    s->continuity = PHF_CONTINUITY_G1;
    return PHF_OK;
}

/* ---- Which input a status is about ------------------------------------------ */

/* A cleared result (phf_plan.h): zeros, and -1 for "none". */
static void clear_result(phf_plan_result *res)
{
    memset(res, 0, sizeof *res);
    res->violation.segment = res->violation.slot = res->violation.obstacle = res->violation.lead = -1;
    res->input = NULL;
    res->input_index = -1;
}

/* Status st about `input` (element `index`, or -1) into res. */
static phf_status named(phf_plan_result *res, phf_status st, const char *input, int index)
{
    res->input = input;
    res->input_index = index;
    return st;
}

/* phf_opt_settings_check's fields, as phf_plan.h names them. */
static const char *const opt_field_name[PHF_OPT_FIELDS] = {
    "settings.opt.populations", "settings.opt.particles", "settings.opt.generations",
    "settings.opt.migration_interval", "settings.opt.crossover_min", "settings.opt.crossover_max",
    "settings.opt.mutation_min", "settings.opt.mutation_max"
};

static PLAN_NOINLINE phf_status check_settings(const phf_plan_settings *s, phf_plan_result *res)
{
    phf_status st;
    int i, field;
    if (!phf_isfinite(s->w_length)) return named(res, PHF_E_NONFINITE, "settings.w_length", -1);
    if (!phf_isfinite(s->w_bending)) return named(res, PHF_E_NONFINITE, "settings.w_bending", -1);
    if (!phf_isfinite(s->w_radar)) return named(res, PHF_E_NONFINITE, "settings.w_radar", -1);
    if (!(s->w_length > PHF_R(0.0))) return named(res, PHF_E_BAD_ARG, "settings.w_length", -1);
    if (s->w_bending < PHF_R(0.0)) return named(res, PHF_E_BAD_ARG, "settings.w_bending", -1);
    if (s->w_radar < PHF_R(0.0)) return named(res, PHF_E_BAD_ARG, "settings.w_radar", -1);
    if (s->samples_per_segment < 2 || s->samples_per_segment > 10000)
        return named(res, PHF_E_BAD_ARG, "settings.samples_per_segment", -1);
    if ((s->continuity != PHF_CONTINUITY_G1 && s->continuity != PHF_CONTINUITY_G2) ||
        (s->continuity == PHF_CONTINUITY_G2 && !PHF_WITH_G2))   /* G2 in a G1-only build */
        return named(res, PHF_E_BAD_ARG, "settings.continuity", -1);
    if (s->max_evaluations < 0) return named(res, PHF_E_BAD_ARG, "settings.max_evaluations", -1);
    if (s->n_warm_start < 0 || s->n_warm_start > PHF_MAX_WAYPOINTS)
        return named(res, PHF_E_BAD_ARG, "settings.n_warm_start", -1);
    if (s->n_warm_start > 0 && !s->warm_start) return named(res, PHF_E_NULL, "settings.warm_start", -1);
    for (i = 0; i < s->n_warm_start; ++i) {
        const phf_waypoint *w = &s->warm_start[i];
        if (!phf_isfinite(w->x) || !phf_isfinite(w->y) || !phf_isfinite(w->heading) || !phf_isfinite(w->m) ||
            !phf_isfinite(w->kappa))
            return named(res, PHF_E_NONFINITE, "settings.warm_start[]", i);
    }
    /* Every optimiser run checks these (phf_opt_run); here they can be named. */
    if ((st = phf_opt_settings_check(&s->opt, &field)) != PHF_OK) return named(res, st, opt_field_name[field], -1);
    return PHF_OK;
}

static phf_status check_pose(const phf_pose *p, const char *const name[3], phf_plan_result *res)
{
    if (!phf_isfinite(p->x)) return named(res, PHF_E_NONFINITE, name[0], -1);
    if (!phf_isfinite(p->y)) return named(res, PHF_E_NONFINITE, name[1], -1);
    if (!phf_isfinite(p->heading)) return named(res, PHF_E_NONFINITE, name[2], -1);
    return PHF_OK;
}

/* phf_threat_map_validate, naming the input at fault: in its order, the
 * area (its rule, restated), the counts, then each rectangle and radar
 * through a public function that checks it first. */
static phf_status check_map(const phf_threat_map *map, phf_plan_result *res)
{
    const phf_real *a = map->area;
    phf_real d;
    phf_status st;
    int i;
    if (!phf_isfinite(a[0]) || !phf_isfinite(a[1]) || !phf_isfinite(a[2]) || !phf_isfinite(a[3]))
        return named(res, PHF_E_NONFINITE, "map.area", -1);
    if (a[0] > a[2] || a[1] > a[3]) return named(res, PHF_E_BAD_ARG, "map.area", -1);
    if (map->n_rects < 0) return named(res, PHF_E_BAD_ARG, "map.n_rects", -1);
    if (map->n_radars < 0) return named(res, PHF_E_BAD_ARG, "map.n_radars", -1);
    if (map->n_rects > PHF_MAX_OBSTACLES) return named(res, PHF_E_CAPACITY, "map.n_rects", -1);
    if (map->n_radars > PHF_MAX_RADARS) return named(res, PHF_E_CAPACITY, "map.n_radars", -1);
    for (i = 0; i < map->n_rects; ++i)
        if ((st = phf_point_rect_distance(phf_v2(PHF_R(0.0), PHF_R(0.0)), &map->rect[i], &d)) != PHF_OK)
            return named(res, st, "map.rect[]", i);
    for (i = 0; i < map->n_radars; ++i)
        if ((st = phf_radar_cost_segment(&map->radar[i], phf_v2(PHF_R(0.0), PHF_R(0.0)),
                                         phf_v2(PHF_R(0.0), PHF_R(0.0)), PHF_RADAR_MIN_D_MIN, &d)) != PHF_OK)
            return named(res, st, "map.radar[]", i);
    if ((st = phf_threat_map_validate(map)) != PHF_OK) return named(res, st, "map", -1);   /* not expected */
    return PHF_OK;
}

/* ---- Progress and stop ------------------------------------------------------ */

/* Every progress report, the optimiser's before each generation and
 * run_stage's at the end of a stage: a nonzero answer stops the plan
 * (x->stopped; a later stage keeps its heuristic particle). */
static int on_generation(void *data, int generation, long evaluations, phf_real best)
{
    phf_plan_scratch *x = (phf_plan_scratch *)data;
    const phf_plan_settings *s = x->set;
    if (s->progress &&
        s->progress(s->progress_data, x->stage, generation, x->evals_before + evaluations, best)) {
        x->stopped = 1;
        return 1;
    }
    return 0;
}

/* ---- Stage 1: waypoints on their Delaunay edges ------------------------------ */

static void stage1_positions(phf_plan_scratch *x, const phf_real *lambda)
{
    int k;
    for (k = 0; k < x->n_slide; ++k) {
        int i = x->slide[k];
        x->p[i] = phf_v2_add(x->a[i], phf_v2_scale(phf_v2_sub(x->b[i], x->a[i]), lambda[k]));
    }
}

/* Room to turn (our addition to stage 1, defined in the header comment).
 * A path with |kappa| <= kappa_max through a polyline vertex whose
 * direction changes by phi needs, with turns of radius rho = 1/kappa_max,
 * a tangent length rho tan(phi/2) on both chords at that vertex (the start
 * and goal headings act as chords there).  Where two neighbouring tangent
 * lengths, times TURN_ROOM for the PH curves' gentler turns, do not fit in
 * their chord, no such path exists near this polyline: the shortfall is a
 * graded violation, so stage 1 slides waypoints until stage 2 can fly them.
 * Every leg is also asked to be at least rho long.  tests/test_plan.c
 * recomputes the term from the header's definition with angles. */
#define TURN_ROOM PHF_R(1.3)

/* Chord k of the polyline; a chord of zero length points along +x (the
 * direction atan2(0, 0) = 0 would give it). */
static phf_vec2 chord_vector(const phf_vec2 *p, int k)
{
    phf_vec2 d = phf_v2_sub(p[k + 1], p[k]);
    if (!(phf_fabs(d.x) > PHF_R(0.0)) && !(phf_fabs(d.y) > PHF_R(0.0))) d = phf_v2(PHF_R(1.0), PHF_R(0.0));
    return d;
}

/* TURN_ROOM rho tan(min(|phi|, pi - 1e-3) / 2) for the turn phi from
 * direction u to direction v, with no angle computed: with w = |v| u +
 * |u| v (the bisector, |w| = 2 |u| |v| cos(phi / 2)), tan(|phi| / 2) =
 * |u x v| / (|u| |v| + u.v) = 2 |u| |v| |u x v| / |w|^2, capped at
 * tan_max = tan((pi - 1e-3) / 2) (a reversal, w = 0, gets the cap).
 * Stage 1 evaluates this thousands of times; an atan2 per chord and a
 * sincos per turn cost more than the rest of its fitness.  u_norm,
 * v_norm: phf_v2_norm(u), phf_v2_norm(v), which the caller has.
 * Rounding: w's components carry a few eps |u| |v|, so the result carries
 * a few eps / cos(phi / 2) relative (~1e-12 at the cap); the form
 * |u| |v| + u.v, a difference of terms of size |u| |v| near a reversal,
 * would carry a few eps / cos^2(phi / 2). */
static phf_real tangent_length(phf_vec2 u, phf_real u_norm, phf_vec2 v, phf_real v_norm, phf_real rho,
                               phf_real tan_max)
{
    phf_vec2 w = phf_v2_add(phf_v2_scale(u, v_norm), phf_v2_scale(v, u_norm));
    phf_real num = PHF_R(2.0) * u_norm * v_norm * phf_fabs(phf_v2_cross(u, v)), den = phf_v2_dot(w, w);
    phf_real t = num >= tan_max * den ? tan_max : num / den;
    return TURN_ROOM * rho * t;
}

/* The norm of chord_vector(p, k), given leg k's length len =
 * phf_v2_norm(p[k + 1] - p[k]) (the chord itself unless it is replaced). */
static phf_real chord_norm(phf_vec2 dir, phf_vec2 d, phf_real len)
{
    return !(phf_fabs(d.x) > PHF_R(0.0)) && !(phf_fabs(d.y) > PHF_R(0.0)) ? phf_v2_norm(dir) : len;
}

/* len[k]: leg k's length (stage1_fitness has them); every chord and norm
 * is made once. */
static phf_real turn_room_violation(const phf_plan_scratch *x, const phf_real *len)
{
    const phf_vec2 *p = x->p;
    phf_real rho = PHF_R(1.0) / x->kappa_max, v = PHF_R(0.0), need_start = PHF_R(0.0);
    phf_vec2 dir;
    phf_real dir_norm;
    int k, n = x->n;
    if (n < 2) return v;
    dir = chord_vector(p, 0);
    dir_norm = chord_norm(dir, phf_v2_sub(p[1], p[0]), len[0]);
    for (k = 0; k + 1 < n; ++k) {
        phf_vec2 next_dir = (k + 2 < n) ? chord_vector(p, k + 1) : x->goal_dir;
        phf_real next_norm = (k + 2 < n) ? chord_norm(next_dir, phf_v2_sub(p[k + 2], p[k + 1]), len[k + 1])
                                         : phf_v2_norm(next_dir);
        phf_real need_here = (k == 0) ? tangent_length(x->start_dir, phf_v2_norm(x->start_dir), dir, dir_norm, rho,
                                                       x->tan_max)
                                      : need_start;
        phf_real need_next = tangent_length(dir, dir_norm, next_dir, next_norm, rho, x->tan_max);
        /* A leg shorter than a turning radius leaves no room to change
         * heading between its ends: count it as short of room too. */
        phf_real need = phf_max(need_here + need_next, rho);
        if (need > len[k]) v += (need - len[k]) / phf_max(len[k], PHF_R(1e-3));
        need_start = need_next;
        dir = next_dir;
        dir_norm = next_norm;
    }
    return v;
}

static phf_real stage1_fitness(const phf_real *lambda, int dim, void *data)
{
    phf_plan_scratch *x = (phf_plan_scratch *)data;
    const phf_threat_map *map = &x->sc->map;
    phf_real r = x->sc->formation.safety_radius;
    phf_violation v;
    phf_real radar, len = PHF_R(0.0), turn, leg[PHF_MAX_WAYPOINTS];
    int i;
    (void)dim;
    stage1_positions(x, lambda);
    for (i = 0; i + 1 < x->n; ++i) len += leg[i] = phf_v2_norm(phf_v2_sub(x->p[i + 1], x->p[i]));
    /* phf_map_radar_cost_polyline (closed form) and phf_polyline_violation
     * of the polyline, leg by leg against the few threats near each leg
     * (the map was checked once, by phf_plan). */
    radar = phf_leg_screen_radar(&x->screen, map, x->p, PHF_PLAN_RADAR_D_MIN);
    phf_leg_screen_violation(&x->screen, map, x->p, r, &v);
    x->cost.length = len;
    x->cost.bending = PHF_R(0.0);
    x->cost.radar = radar;
    turn = turn_room_violation(x, leg);
    x->cost.penalty = phf_plan_penalty_of((v.rect_total + v.area_worst) / phf_max(r, PHF_R(1e-3)) + turn,
                                 v.rect_worst > PHF_R(0.0) || v.area_worst > PHF_R(0.0) || turn > PHF_R(0.0));
    return phf_plan_fitness_from_cost(&x->cost, x->set);
}

/* The settings' optimiser, or the first built-in (mhpsga) copied into x. */
static const phf_optimizer *chosen_optimizer(phf_plan_scratch *x)
{
    if (x->set->optimizer) return x->set->optimizer;
    if (phf_opt_builtin(0, &x->builtin) != PHF_OK) return NULL;
    return &x->builtin;
}

/* A status st of the optimiser run, named (phf_plan.h): the settings were
 * checked (check_settings), so it is about the problem built from the
 * scenario ("sc": e.g. an overflow), the budget below the built-in
 * optimisers' initial population, or the optimiser's own reason. */
static PLAN_NOINLINE phf_status optimizer_failed(const phf_plan_scratch *x, const phf_opt_problem *pb,
                                                 phf_status st, phf_plan_result *res)
{
    const phf_plan_settings *s = x->set;
    if (phf_opt_check(pb, &s->opt) != PHF_OK) return named(res, st, "sc", -1);
    if (st == PHF_E_BAD_ARG && s->max_evaluations > 0 &&
        s->max_evaluations < (long)s->opt.populations * (long)s->opt.particles)
        return named(res, st, "settings.max_evaluations", -1);
    return named(res, st, "settings.optimizer", -1);
}

phf_status phf_plan_run_stage(phf_plan_workspace *ws, int stage, phf_opt_fitness_fn fn,
                            phf_opt_fitness_above_fn fn_above, int dim,
                            const phf_real *guess, phf_plan_result *res)
{
    phf_plan_scratch *x = &ws->scratch;
    phf_opt_problem *pb = &ws->problem;
    phf_opt_result *out = &ws->opt_result;
    const phf_optimizer *opt = chosen_optimizer(x);
    phf_status st;
    int g;
    if (!opt) return PHF_E_NOT_FOUND;
    pb->dim = dim;
    pb->fitness = fn;
    pb->fitness_above = fn_above;
    pb->fitness_data = x;
    pb->max_evaluations = x->set->max_evaluations;
    /* Each stage its own stream of the same seed. */
    pb->seed = x->set->seed + (uint64_t)(stage - 1) * 0x9E3779B97F4A7C15ull;
    pb->stop = on_generation;
    pb->stop_data = x;
    pb->x0 = (x->set->uniform_start && !phf_plan_usable_warm_start(x)) ? NULL : guess;
    x->stage = stage;
    if (x->stopped) {
        /* Stopped in an earlier stage: keep the heuristic particle. */
        memset(out, 0, sizeof *out);
        memcpy(out->x, guess, (size_t)dim * sizeof guess[0]);
        out->dim = dim;
        out->fitness = fn(guess, dim, x);
        out->evaluations = 1;
    } else {
        st = phf_opt_run(opt, pb, &x->set->opt, &ws->stage.opt, out);
        if (st != PHF_OK && st != PHF_E_STOPPED)   /* stopped: best so far is in out */
            return optimizer_failed(x, pb, st, res);
    }
    /* The optimiser reports before each generation; report the end too,
     * through the same code (a stop asked there stops the plan). */
    if (!x->stopped) (void)on_generation(x, out->generations, out->evaluations, out->fitness);
    res->n_conv[stage - 1] = out->generations;
    for (g = 0; g < out->generations && g < PHF_MAX_GENERATIONS; ++g) res->conv[stage - 1][g] = out->history[g];
    x->evals_before += out->evaluations;
    return PHF_OK;
}

/* ---- The final verdict ---------------------------------------------------------- */

static void violation_at(phf_plan_result *res, phf_constraint which, int seg, int slot, int rect,
                         phf_real t, phf_real value, phf_real limit, int decided)
{
    phf_plan_violation *v = &res->violation;
    if (!res->feasible) return;          /* keep the first one */
    res->feasible = 0;
    v->which = which; v->segment = seg; v->slot = slot; v->obstacle = rect;
    v->t = t; v->value = value; v->limit = limit;
    v->decided = decided;
    v->where = phf_v2(PHF_R(0.0), PHF_R(0.0));
    if (seg >= 0 && seg < res->n_segments) {
        phf_vec2 p;
        if (phf_ph5_position(&res->segment[seg], t, &p) == PHF_OK) v->where = p;
    }
}

/* A certified check that returned a status (its output unspecified): the
 * constraint is not proven, and nothing was found either (phf_plan.h:
 * decided = 0, t and value 0). */
static void curve_check_failed(phf_curve_check *cc)
{
    cc->verdict = PHF_VERDICT_UNDECIDED;
    cc->lower = cc->upper = PHF_R(0.0);
    cc->rect = -1;
    cc->t = PHF_R(0.0);
    cc->pieces = 0;
}

static void check_failed(phf_check *ck, phf_constraint which, phf_real limit)
{
    ck->ok = 0;
    ck->which = which;
    ck->t = ck->value = PHF_R(0.0);
    ck->limit = limit;
    ck->decided = 0;
}

static void verify_segment(const phf_scenario *sc, phf_real kappa_max, int k, phf_plan_result *res)
{
    const phf_ph5 *seg = &res->segment[k];
    const phf_formation *f = &sc->formation;
    phf_curve_check cc;
    phf_check ck;
    int u;
    if (phf_bezier_clearance(&sc->map, seg->p, 6, f->safety_radius, CHECK_DEPTH, &cc) != PHF_OK)
        curve_check_failed(&cc);
    if (cc.verdict != PHF_VERDICT_CLEAR)
        violation_at(res, PHF_CONSTRAINT_CLEARANCE, k, -1, cc.rect, cc.t, cc.upper, f->safety_radius,
                     cc.verdict == PHF_VERDICT_VIOLATED);
    if (phf_bezier_in_area(&sc->map, seg->p, 6, PHF_R(0.0), CHECK_DEPTH, &cc) != PHF_OK)
        curve_check_failed(&cc);
    if (cc.verdict != PHF_VERDICT_CLEAR)
        violation_at(res, PHF_CONSTRAINT_AREA, k, -1, -1, cc.t, cc.upper, PHF_R(0.0),
                     cc.verdict == PHF_VERDICT_VIOLATED);
    if (phf_verify_curvature(seg->w, kappa_max, &ck) != PHF_OK)
        check_failed(&ck, PHF_CONSTRAINT_CURVATURE, kappa_max);
    if (!ck.ok) violation_at(res, PHF_CONSTRAINT_CURVATURE, k, -1, -1, ck.t, ck.value, kappa_max, ck.decided);
    for (u = 0; u < f->n_slots; ++u) {
        const phf_uav_limits *l = &f->uav[u];
        /* On a status phf_verify_uav names the question that failed (and
         * its limit) in ck: the plan reports it as not proven under that. */
        if (phf_verify_uav(seg->w, f->slot[u], f->speed, l->speed_min, l->speed_max, l->turn_rate_max, &ck) != PHF_OK)
            check_failed(&ck, ck.which, ck.limit);
        if (!ck.ok) violation_at(res, ck.which, k, u, -1, ck.t, ck.value, ck.limit, ck.decided);
    }
}

/* Curvature jump at each interior waypoint and what it does to each UAV. */
/* Curvature jump at every junction of two segments (the waypoints, and for
 * G2 also the junctions inside each triarc leg) and what it does to each UAV. */
static void fill_joints(const phf_formation *f, phf_plan_result *res)
{
    int k, u;
    for (k = 1; k < res->n_segments; ++k) {
        phf_ph5_point before, after;
        phf_joint *j = &res->joint[k];
        if (phf_ph5_eval(&res->segment[k - 1], PHF_R(1.0), &before) != PHF_OK ||
            phf_ph5_eval(&res->segment[k], PHF_R(0.0), &after) != PHF_OK)
            continue;
        j->curvature_jump = after.kappa - before.kappa;
        for (u = 0; u < f->n_slots; ++u) {
            phf_vec2 s = f->slot[u];
            phf_real qa = (PHF_R(1.0) - after.kappa * s.y), qb = (PHF_R(1.0) - before.kappa * s.y);
            phf_real ha = phf_atan2(after.kappa * s.x, qa), hb = phf_atan2(before.kappa * s.x, qb);
            phf_real va = f->speed * phf_sqrt(qa * qa + after.kappa * s.x * after.kappa * s.x);
            phf_real vb = f->speed * phf_sqrt(qb * qb + before.kappa * s.x * before.kappa * s.x);
            phf_real sa, sb, ta, tb;
            j->heading_jump[u] = phf_wrap_angle(ha - hb);
            j->speed_jump[u] = va - vb;
            if (phf_uav_rates(s, f->speed, after.kappa, after.dkappa_ds, &sa, &ta) == PHF_OK &&
                phf_uav_rates(s, f->speed, before.kappa, before.dkappa_ds, &sb, &tb) == PHF_OK)
                j->turn_rate_jump[u] = ta - tb;
        }
    }
}

/* The shape of a caller's result, checked before anything reads it: a
 * path (2 <= n_waypoints <= PHF_MAX_WAYPOINTS) of one segment per leg (G1)
 * or PHF_G2_PIECES (G2), as finish_result writes it, so that every index
 * below n_segments and n_waypoints is inside the arrays; every segment
 * length finite (PHF_E_NONFINITE) and >= 0.  *pieces: segments per leg. */
static phf_status check_result_shape(const phf_plan_result *r, int *pieces)
{
    int legs = r->n_waypoints - 1, k;
    if (r->n_waypoints < 2 || r->n_waypoints > PHF_MAX_WAYPOINTS) return PHF_E_BAD_ARG;
    if (r->n_segments == legs) *pieces = 1;
    else if (r->n_segments == PHF_G2_PIECES * legs) *pieces = PHF_G2_PIECES;
    else return PHF_E_BAD_ARG;
    for (k = 0; k < r->n_segments; ++k)
        if (!phf_isfinite(r->segment[k].length)) return PHF_E_NONFINITE;
    for (k = 0; k < r->n_segments; ++k)
        if (r->segment[k].length < PHF_R(0.0)) return PHF_E_BAD_ARG;
    return PHF_OK;
}

phf_status phf_plan_junction(const phf_plan_result *r, int k, phf_waypoint *out, int *is_waypoint)
{
    int pieces;
    phf_status st;
    if (!r || !out) return PHF_E_NULL;
    if ((st = check_result_shape(r, &pieces)) != PHF_OK) return st;
    if (k < 0 || k > r->n_segments) return PHF_E_BAD_ARG;
    if (is_waypoint) *is_waypoint = (k % pieces == 0);
    if (k % pieces == 0) {
        *out = r->waypoint[k / pieces];
    } else {
        /* Inside a leg: the curve's own pose there, r'(0) = w0^2. */
        phf_ph5_point pt;
        if ((st = phf_ph5_eval(&r->segment[k], PHF_R(0.0), &pt)) != PHF_OK) return st;
        out->x = pt.pos.x;
        out->y = pt.pos.y;
        out->heading = pt.heading;
        out->m = pt.sigma;
        out->kappa = pt.kappa;
    }
    return PHF_OK;
}

static void finish_result(phf_plan_workspace *ws, phf_plan_result *res)
{
    phf_plan_scratch *x = &ws->scratch;
    const phf_scenario *sc = x->sc;
    int i, k;
    res->n_waypoints = x->n;
    for (i = 0; i < x->n; ++i) {
        res->waypoint[i].x = x->p[i].x;
        res->waypoint[i].y = x->p[i].y;
        res->waypoint[i].heading = x->heading[i];
        res->waypoint[i].m = x->m[i];
        res->waypoint[i].kappa = x->pieces > 1 ? x->kappa[i] : PHF_R(0.0);
    }
    res->n_segments = x->n_seg;
    for (k = 0; k < x->n_seg; ++k) {
        phf_ph5_kmax km;
        phf_real e = PHF_R(0.0), err;
        res->segment[k] = x->seg[k];
        res->info[k].length = x->seg[k].length;
        res->info[k].max_abs_curvature =
            phf_ph5_max_curvature(&x->seg[k], KMAX_RTOL, &km) == PHF_OK ? km.bound : PHF_R(1e300);
        res->info[k].bending_energy =
            phf_ph5_bending_energy_ws(&x->seg[k], ENERGY_RTOL, &e, &err, &x->energy) == PHF_OK ? e : PHF_R(1e300);
    }
    res->cost = x->cost;
    res->rate_steps = x->rate_misses;
    res->feasible = 1;
    res->violation.which = PHF_CONSTRAINT_NONE;
    for (k = 0; k < x->n_seg; ++k) verify_segment(sc, x->kappa_max, k, res);
    fill_joints(&sc->formation, res);
}

/* ---- Planning -------------------------------------------------------------------- */

static phf_status plan_graph(phf_plan_workspace *ws, phf_plan_result *res)
{
    phf_plan_scratch *x = &ws->scratch;
    const phf_scenario *sc = x->sc;
    phf_graph_params gp;
    phf_status st;
    int i;
    gp.safety_radius = sc->formation.safety_radius;
    gp.kappa_max = x->kappa_max;
    gp.w_length = x->set->w_length;
    gp.w_radar = x->set->w_radar;
    gp.w_turn = x->set->w_length;
    gp.radar_d_min = PHF_PLAN_RADAR_D_MIN;
    st = phf_graph_build(&sc->map, &gp, phf_v2(sc->start.x, sc->start.y), sc->start.heading,
                         phf_v2(sc->goal.x, sc->goal.y), sc->goal.heading, &ws->stage.graph);
    if (st != PHF_OK) return st;
    if ((st = phf_graph_search(&ws->stage.graph, &ws->path)) != PHF_OK) return st;
    res->n_graph = ws->path.n;
    x->n = 0;
    x->n_slide = 0;
    for (i = 0; i < ws->path.n; ++i) {
        const phf_candidate *c = &ws->path.wp[i];
        res->graph_path[i] = c->p;
        /* The lead points keep the graph honest about the start and goal
         * headings; the curves need not pass through them (stage 1's room
         * to turn takes over), and a free first and last leg is easier to
         * fly than a fixed one a single turning radius long. */
        if (c->kind == PHF_VERTEX_LEAD_OUT || c->kind == PHF_VERTEX_LEAD_IN) continue;
        x->p[x->n] = c->p;
        x->a[x->n] = c->a;
        x->b[x->n] = c->b;
        if (i > 0 && i + 1 < ws->path.n && phf_v2_norm(phf_v2_sub(c->b, c->a)) > PHF_R(0.0))
            x->slide[x->n_slide++] = x->n;
        ++x->n;
    }
    x->heading[0] = sc->start.heading;
    x->heading[x->n - 1] = sc->goal.heading;
    x->n_seg = x->pieces * (x->n - 1);
    return PHF_OK;
}

/* Is q on waypoint i's sliding interval, within a relative 1e-9 (of the
 * largest coordinate, at least 1 km)? */
static int on_interval(const phf_plan_scratch *x, int i, phf_vec2 q)
{
    phf_vec2 a = x->a[i], ab = phf_v2_sub(x->b[i], x->a[i]), d = phf_v2_sub(q, a);
    phf_real len2 = phf_v2_dot(ab, ab);
    phf_real lam = len2 > PHF_R(0.0) ? phf_clamp(phf_v2_dot(d, ab) / len2, PHF_R(0.0), PHF_R(1.0)) : PHF_R(0.0);
    phf_real scale = phf_max(PHF_R(1.0), phf_max(phf_v2_norm(a), phf_v2_norm(x->b[i])));
    return phf_v2_norm(phf_v2_sub(d, phf_v2_scale(ab, lam))) <= PHF_R(1e-9) * scale;
}

/* The warm start's interior entry that seeds the path's interior waypoint
 * i: the first at or after j on i's interval (an interior entry, j <
 * m - 1), or -1. */
static int warm_match(const phf_plan_scratch *x, const phf_waypoint *w, int m, int i, int j)
{
    for (; j + 1 < m; ++j)
        if (on_interval(x, i, phf_v2(w[j].x, w[j].y))) return j;
    return -1;
}

/* Fits the workspace's copy of the warm start to the graph path
 * (phf_plan_settings.warm_start): its interior entries that lie, in order,
 * on the path's interior waypoints' intervals (greedy, first match: if
 * any order-keeping match exists, this finds one), moved down in place
 * (every entry to an index <= its own), the last entry after them; or, as
 * given, when it has the path's count; or not at all (x->n_warm = 0). */
static PLAN_NOINLINE void fit_warm_start(phf_plan_workspace *ws)
{
    phf_plan_scratch *x = &ws->scratch;
    phf_waypoint *w = ws->warm;
    int m = ws->n_warm, n = x->n, i, j = 1;
    x->warm = w;
    x->n_warm = 0;
    if (m < 2) return;
    for (i = 1; i + 1 < n && j >= 0; ++i)
        if ((j = warm_match(x, w, m, i, j)) >= 0) ++j;
    if (j < 0) {   /* some waypoint has no entry: only the same count fits */
        if (m == n) x->n_warm = n;
        return;
    }
    for (i = 1, j = 1; i + 1 < n; ++i) {
        j = warm_match(x, w, m, i, j);
        w[i] = w[j++];
    }
    w[n - 1] = w[m - 1];
    x->n_warm = n;
}

/* The warm start, if it fits this path (fit_warm_start). */
const phf_waypoint *phf_plan_usable_warm_start(const phf_plan_scratch *x)
{
    return (x->n_warm > 0 && x->n_warm == x->n) ? x->warm : NULL;
}

/* ---- Why the start or the goal is blocked (PHF_E_BLOCKED) -------------------- */

/* The graph's test of a straight leg a-b (a == b: a point;
 * phf_screen_segment_free, margin 0), by the public functions it equals:
 * 1 when a-b leaves the area or comes closer than rs to a rectangle, with
 * the witness in *v (t along a-b). */
static int leg_blocked(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real rs, phf_plan_violation *v)
{
    phf_curve_check cc;
    if (phf_segment_in_area(map, a, b, PHF_R(0.0), &cc) == PHF_OK && cc.verdict == PHF_VERDICT_VIOLATED) {
        v->which = PHF_CONSTRAINT_AREA;
        v->obstacle = -1;
        v->limit = PHF_R(0.0);
    } else if (phf_segment_clearance(map, a, b, rs, &cc) == PHF_OK && cc.verdict == PHF_VERDICT_VIOLATED) {
        v->which = PHF_CONSTRAINT_CLEARANCE;
        v->obstacle = cc.rect;
        v->limit = rs;
    } else {
        return 0;
    }
    v->t = cc.t;
    v->value = cc.upper;
    v->where = cc.t < PHF_R(1.0) ? phf_v2_add(a, phf_v2_scale(phf_v2_sub(b, a), cc.t)) : b;
    return 1;
}

/* res->violation for PHF_E_BLOCKED (phf_plan.h): the graph's tests
 * (phf_graph_build) in its order, on the same lead points. */
static PLAN_NOINLINE phf_status explain_blocked(const phf_scenario *sc, phf_real kappa_max, phf_plan_result *res)
{
    const phf_threat_map *map = &sc->map;
    phf_plan_violation *v = &res->violation;
    phf_real rs = sc->formation.safety_radius, rho = PHF_R(1.0) / kappa_max, sn, cs;
    phf_vec2 start = phf_v2(sc->start.x, sc->start.y), goal = phf_v2(sc->goal.x, sc->goal.y), lead_out, lead_in;
    phf_sincos(sc->start.heading, &sn, &cs);
    lead_out = phf_v2_add(start, phf_v2_scale(phf_v2(cs, sn), rho));
    phf_sincos(sc->goal.heading, &sn, &cs);
    lead_in = phf_v2_sub(goal, phf_v2_scale(phf_v2(cs, sn), rho));
    v->segment = v->slot = -1;
    v->decided = 1;
    if (leg_blocked(map, start, start, rs, v)) {
        v->lead = 0;
    } else if (leg_blocked(map, goal, goal, rs, v)) {
        v->lead = 1;
    } else if (leg_blocked(map, start, lead_out, rs, v)) {
        v->lead = 0;
    } else if (leg_blocked(map, lead_in, goal, rs, v)) {
        v->lead = 1;
        v->t = PHF_R(1.0) - v->t;   /* from the goal */
    } else {
        v->which = PHF_CONSTRAINT_NONE;   /* not expected: the screen equals the public tests */
        v->lead = -1;
        v->decided = 0;
    }
    return named(res, PHF_E_BLOCKED, v->lead == 0 ? "start" : v->lead == 1 ? "goal" : "sc", -1);
}

static phf_status plan_stage1(phf_plan_workspace *ws, phf_plan_result *res)
{
    phf_plan_scratch *x = &ws->scratch;
    const phf_waypoint *warm = phf_plan_usable_warm_start(x);
    phf_real guess[PHF_MAX_DIM];
    phf_status st;
    int k;
    if (x->n_slide == 0) { res->n_conv[0] = 0; return PHF_OK; }
    for (k = 0; k < x->n_slide; ++k) {
        int i = x->slide[k];
        phf_vec2 ab = phf_v2_sub(x->b[i], x->a[i]);
        phf_vec2 target = warm ? phf_v2(warm[i].x, warm[i].y) : x->p[i];
        phf_real lam = phf_v2_dot(phf_v2_sub(target, x->a[i]), ab) / phf_v2_dot(ab, ab);
        ws->problem.lower[k] = PHF_R(0.0);
        ws->problem.upper[k] = PHF_R(1.0);
        guess[k] = phf_clamp(lam, PHF_R(0.0), PHF_R(1.0));
    }
    phf_leg_screen_build(&x->screen, &x->sc->map, x->a, x->b, x->n, x->sc->formation.safety_radius);
    {   /* The turn room's constants: start and goal directions, the cap. */
        phf_real s, c;
        phf_sincos(x->sc->start.heading, &s, &c); x->start_dir = phf_v2(c, s);
        phf_sincos(x->sc->goal.heading, &s, &c); x->goal_dir = phf_v2(c, s);
        phf_sincos(PHF_R(0.5) * (PHF_PI - PHF_R(1e-3)), &s, &c); x->tan_max = s / c;
    }
    if ((st = phf_plan_run_stage(ws, 1, stage1_fitness, NULL, x->n_slide, guess, res)) != PHF_OK) return st;
    stage1_positions(x, ws->opt_result.x);
    return PHF_OK;
}

/* The scenario's checks, each naming its input (phf_plan.h). */
static PLAN_NOINLINE phf_status check_scenario(const phf_scenario *sc, phf_plan_result *res)
{
    static const char *const start_names[3] = { "start.x", "start.y", "start.heading" };
    static const char *const goal_names[3] = { "goal.x", "goal.y", "goal.heading" };
    const char *input;
    int index;
    phf_status st;
    if ((st = phf_formation_validate_named(&sc->formation, &input, &index)) != PHF_OK)
        return named(res, st, input, index);
    if ((st = check_map(&sc->map, res)) != PHF_OK) return st;
    if ((st = check_pose(&sc->start, start_names, res)) != PHF_OK) return st;
    if ((st = check_pose(&sc->goal, goal_names, res)) != PHF_OK) return st;
    /* Two distinct points to join: a goal at the start is refused. */
    if (!(sc->goal.x < sc->start.x) && !(sc->goal.x > sc->start.x) && !(sc->goal.y < sc->start.y) &&
        !(sc->goal.y > sc->start.y))
        return named(res, PHF_E_DEGENERATE, "goal", -1);
    return PHF_OK;
}

/* The graph's statuses (phf_plan.h): the start's or the goal's if blocked,
 * else the map's. */
static phf_status graph_failed(phf_plan_workspace *ws, phf_plan_result *res, phf_status st)
{
    if (st == PHF_E_BLOCKED) return explain_blocked(ws->scratch.sc, ws->scratch.kappa_max, res);
    return named(res, st, "map", -1);
}

/* A status other than PHF_OK: the result cleared but for what the status
 * explains (phf_plan.h): its input, and for PHF_E_BLOCKED the violation
 * and kappa_max. */
static PLAN_NOINLINE phf_status failed(phf_plan_result *res, phf_status st)
{
    const char *input = res->input;
    int index = res->input_index;
    phf_plan_violation v = res->violation;
    phf_real k = res->kappa_max, k_exact = res->kappa_max_exact;
    clear_result(res);
    if (st == PHF_E_BLOCKED) {
        res->violation = v;
        res->kappa_max = k;
        res->kappa_max_exact = k_exact;
    }
    return named(res, st, input ? input : "sc", index);   /* every failure names one (not expected: "sc") */
}

phf_status phf_plan(const phf_scenario *sc, const phf_plan_settings *settings, phf_plan_workspace *ws,
                    phf_plan_result *res)
{
    phf_plan_scratch *x;
    phf_kappa_detail kd;
    phf_status st;
    if (!res) return PHF_E_NULL;
    if (!sc || !settings || !ws) {
        clear_result(res);
        return named(res, PHF_E_NULL, !sc ? "sc" : !settings ? "settings" : "ws", -1);
    }
    if ((st = check_settings(settings, res)) != PHF_OK) return failed(res, st);
    /* The warm start may point into *res (the plan being replaced): copy it
     * before *res is cleared. */
    ws->n_warm = settings->warm_start ? settings->n_warm_start : 0;
    if (ws->n_warm > 0) memmove(ws->warm, settings->warm_start, (size_t)ws->n_warm * sizeof ws->warm[0]);
    clear_result(res);
    if ((st = check_scenario(sc, res)) != PHF_OK) return failed(res, st);
    memset(&ws->scratch, 0, sizeof ws->scratch);
    x = &ws->scratch;
    x->warm = ws->warm;
    x->n_warm = ws->n_warm;
    x->sc = sc;
    x->set = settings;
    /* G2: each leg a triarc; its pieces share the leg's samples (at least 2 each). */
    x->pieces = settings->continuity == PHF_CONTINUITY_G2 ? PHF_G2_PIECES : 1;
    x->np_seg = x->pieces > 1 ? (settings->samples_per_segment + x->pieces - 1) / x->pieces
                              : settings->samples_per_segment;
    if (x->np_seg < 2) x->np_seg = 2;
    if (!chosen_optimizer(x)) return failed(res, named(res, PHF_E_NOT_FOUND, "settings.optimizer", -1));
    st = phf_formation_kappa_max(&sc->formation, &res->kappa_max, &kd);
    if (st == PHF_E_INFEASIBLE) {
        /* A valid formation that cannot fly at this speed: no path. */
        res->feasible = 0;
        res->violation.which = kd.limit == PHF_LIMIT_SPEED_MAX ? PHF_CONSTRAINT_SPEED_MAX
                             : kd.limit == PHF_LIMIT_SPEED_MIN ? PHF_CONSTRAINT_SPEED_MIN
                                                               : PHF_CONSTRAINT_TURN_RATE;
        res->violation.slot = kd.slot;
        res->violation.decided = 1;
        res->violation.value = sc->formation.speed;
        res->violation.limit = kd.limit == PHF_LIMIT_SPEED_MAX ? sc->formation.uav[kd.slot].speed_max
                                                                : sc->formation.uav[kd.slot].speed_min;
        return PHF_OK;
    }
    if (st != PHF_OK) return failed(res, named(res, st, "formation", -1));
    if (phf_formation_kappa_exact(&sc->formation, &res->kappa_max_exact, NULL) != PHF_OK)
        res->kappa_max_exact = res->kappa_max;
    x->kappa_max = res->kappa_max;
    phf_plan_sample_setup(x);

    if ((st = plan_graph(ws, res)) != PHF_OK) return failed(res, graph_failed(ws, res, st));
    fit_warm_start(ws);
    if ((st = plan_stage1(ws, res)) != PHF_OK) return failed(res, st);
    if ((st = phf_plan_stage2(ws, res)) != PHF_OK) return failed(res, st);
    res->evaluations = x->evals_before;
    res->stopped = x->stopped;
    res->warm_start_used = phf_plan_usable_warm_start(x) != NULL;
    finish_result(ws, res);
    return PHF_OK;
}

/* ---- Per-UAV reference paths ---------------------------------------------------- */

phf_status phf_plan_sample_uav(const phf_plan_result *r, const phf_formation *f, int slot, phf_real dt,
                               phf_uav_sample_fn fn, void *data)
{
    phf_real total = PHF_R(0.0), ds, km_per_s;
    long n_steps, i;
    int k, seg = 0, pieces;
    phf_real seg_start = PHF_R(0.0);
    phf_status st;
    if (!r || !f || !fn) return PHF_E_NULL;
    if ((st = phf_formation_validate(f)) != PHF_OK) return st;   /* n_slots, speed > 0, ... */
    if (!phf_isfinite(dt)) return PHF_E_NONFINITE;
    if (!(dt > PHF_R(0.0)) || slot < 0 || slot >= f->n_slots) return PHF_E_BAD_ARG;
    if ((st = check_result_shape(r, &pieces)) != PHF_OK) return st;
    for (k = 0; k < r->n_segments; ++k) total += r->segment[k].length;
    km_per_s = f->speed / PHF_R(1000.0);
    ds = dt * km_per_s;
    if (total / ds > (phf_real)MAX_UAV_SAMPLES) return PHF_E_CAPACITY;
    n_steps = (long)(total / ds);
    for (i = 0; i <= n_steps + 1; ++i) {
        phf_real s = (i <= n_steps) ? (phf_real)i * ds : total;
        phf_ph5_point pt;
        phf_centre_state c;
        phf_uav_state us;
        phf_uav_sample out;
        phf_real local;
        if (i == n_steps + 1 && !(total - (phf_real)n_steps * ds > PHF_R(1e-9) * total)) break;
        while (seg + 1 < r->n_segments && s > seg_start + r->segment[seg].length) {
            seg_start += r->segment[seg].length;
            ++seg;
        }
        local = phf_clamp(s - seg_start, PHF_R(0.0), r->segment[seg].length);
        if ((st = phf_ph5_eval_at_length(&r->segment[seg], local, &pt)) != PHF_OK) return st;
        c.pos = pt.pos; c.heading = pt.heading; c.kappa = pt.kappa; c.dkappa = pt.dkappa_ds;
        if ((st = phf_uav_state_exact(f->slot[slot], f->speed, &c, &us)) != PHF_OK) return st;
        out.t = s / km_per_s;
        out.x = us.pos.x;
        out.y = us.pos.y;
        out.heading = us.heading;
        out.speed = us.speed;
        out.turn_rate = us.turn_rate;
        out.curvature = us.speed > PHF_R(0.0) ? PHF_R(1000.0) * us.turn_rate / us.speed : PHF_R(0.0);
        if (fn(data, &out)) break;
    }
    return PHF_OK;
}

size_t phf_sizeof_plan_workspace(void) { return sizeof(phf_plan_workspace); }
size_t phf_sizeof_plan_result(void) { return sizeof(phf_plan_result); }
size_t phf_sizeof_scenario(void) { return sizeof(phf_scenario); }
size_t phf_sizeof_plan_settings(void) { return sizeof(phf_plan_settings); }
