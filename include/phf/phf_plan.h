/*
 * phf_plan.h -- the end-to-end planner: scenario in, flyable PH path out.
 *
 * phf_plan() runs the paper's pipeline in a caller-owned workspace:
 *   1. kappa_max from the formation (phf_formation.h);
 *   2. candidate waypoints from the Delaunay triangulation of the threat
 *      centres and the waypoint graph's cheapest path (phf_graph.h);
 *   3. stage 1: the interior waypoints slide along their Delaunay edges
 *      (fitness from polyline length, radar cost, safety penalty);
 *   4. stage 2: quintic PH segments through the waypoints, the optimiser
 *      choosing every waypoint's tangent modulus and interior heading
 *      (fitness 1/(alpha L + beta E + gamma J_r + penalty));
 *   5. a certified verdict on the final curves: clearance, area, |kappa| <=
 *      kappa_max and every UAV's exact speed and turn rate (phf_verify.h).
 * Same scenario, settings and seed: the same bits out, on every target.
 *
 * Units: km, m/s, rad, rad/s, 1/km; world frame x east, y north; headings
 * from +x counter-clockwise; formation frame x forward, y left.
 */
#ifndef PHF_PLAN_H
#define PHF_PLAN_H

#include <stddef.h>
#include <stdint.h>
#include "phf_config.h"
#include "phf_status.h"
#include "phf_math.h"
#include "phf_formation.h"
#include "phf_geom.h"
#include "phf_ph.h"
#include "phf_optim.h"
#include "phf_verify.h"
#include "phf_graph.h"
#include "phf_g2.h"

#ifdef __cplusplus
extern "C" {
#endif

/* PH segments of one path: one per leg (G1), PHF_G2_PIECES per leg (G2). */
#define PHF_MAX_SEGMENTS (PHF_G2_PIECES * (PHF_MAX_WAYPOINTS - 1))

/* Radar cost: distances to a radar centre are clamped to this (km) so that
 * a path through the centre has a large but finite cost (graph and curves). */
#define PHF_PLAN_RADAR_D_MIN PHF_R(0.05)

/* A pose of the formation centre: position km, heading rad. */
typedef struct phf_pose {
    phf_real x, y, heading;
} phf_pose;

/* What to plan (the phf-scenario/1 document without its planner block). */
typedef struct phf_scenario {
    phf_formation formation;
    phf_threat_map map;           /* area, obstacles and no-fly zones, radars */
    phf_pose start, goal;
} phf_scenario;

typedef enum phf_continuity {
    PHF_CONTINUITY_G1 = 1,        /* the paper's C1 PH joins: curvature may jump at waypoints */
    PHF_CONTINUITY_G2 = 2         /* curvature-continuous everywhere: each leg a PH quintic
                                     triarc (phf_g2.h), the curvature at every interior
                                     waypoint optimised too, zero at start and goal; the
                                     curvature rate made continuous as well (every UAV's
                                     exact turn rate continuous) wherever the G3 refinement
                                     converges, which the optimiser is pushed to by a penalty */
} phf_continuity;

/* Progress report: stage 1 or 2, generations completed so far (0: the
 * initial population has been evaluated; the last call of a stage reports
 * all its generations), evaluations of both stages, best fitness.
 * Return nonzero to stop, from any call, the last one of a stage included
 * (the best plan so far is still produced, with result->stopped = 1): a
 * stop in stage 1 (or at its end) runs no generation of stage 2, whose
 * starting particle (the warm start when one is used, else the heuristic
 * one of phf_plan_settings.uniform_start) is evaluated once and kept; a
 * stop at the end of stage 2 changes nothing but result->stopped. */
typedef int (*phf_plan_progress_fn)(void *data, int stage, int generation, long evaluations,
                                    phf_real best_fitness);

/* How to plan (the scenario's planner block).  phf_plan_settings_default()
 * fills the paper's values. */
typedef struct phf_plan_settings {
    uint64_t seed;
    phf_opt_settings opt;         /* populations, particles, generations, migration */
    phf_real w_length;            /* alpha, per km (paper 0.03) */
    phf_real w_bending;           /* beta, per (1/km) (paper 0.03) */
    phf_real w_radar;             /* gamma, per (1/km^3) (paper 0.1) */
    int samples_per_segment;      /* N_p: penalty and radar samples per segment (paper 50) */
    int continuity;               /* a phf_continuity */
    /* Fitness evaluations allowed for each stage (a deterministic budget:
     * the run stops at it, whatever the clock); 0: no budget, the
     * generations alone limit the run (MHPSGA's greedy steps try up to three
     * candidates per particle and generation, skipping repeats).  >= 0, and
     * the built-in optimisers need 0 or at least opt.populations x
     * opt.particles (N_pop x M: each stage's whole initial population is
     * evaluated; hpsga's single population holds as many particles):
     * below that phf_plan returns PHF_E_BAD_ARG with input
     * "settings.max_evaluations" (once the graph is built, from the first
     * stage that runs).  The paper's 5 x 20 need at least 100. */
    long max_evaluations;
    /* The optimiser; NULL: the built-in "mhpsga". */
    const phf_optimizer *optimizer;
    /* Optional: called after every generation of either stage. */
    phf_plan_progress_fn progress;
    void *progress_data;
    /* Optional warm start: a previous plan's waypoints (two or more, start
     * first, goal last), e.g. the current pose followed by the waypoints still ahead
     * (examples/firmware_replan.c); every number finite.  Fitted to the
     * new graph path: when each interior waypoint of the new path finds,
     * in order, a warm-start interior waypoint on its sliding interval
     * (within a relative 1e-9: the same candidate, the map unchanged),
     * those seed it, and the warm start's other interior waypoints
     * (passed, or left out by the new path) are dropped; otherwise, when
     * the warm start has as many waypoints as the new path, waypoint k
     * seeds waypoint k; otherwise it is not used.  The first and last
     * entries seed the start's and the goal's moduli (their positions and
     * headings are the scenario's).  result->warm_start_used says whether
     * it was used. */
    const struct phf_waypoint *warm_start;
    int n_warm_start;
    /* 0 (default): each stage's initial population holds one heuristic
     * particle (waypoints where the graph put them; bisector headings and
     * chord-length moduli), the rest uniform in the box.  1: uniform only,
     * as in the paper (for comparisons).  A warm start is used either way. */
    int uniform_start;
} phf_plan_settings;

/* A final waypoint: position km, heading rad, tangent modulus m = |r'| km
 * (per unit parameter of the segment next to it), curvature kappa 1/km
 * (G2 plans: the curvature both legs share there; G1 plans: 0, the
 * curvature jumps at a G1 waypoint). */
typedef struct phf_waypoint {
    phf_real x, y, heading, m;
    phf_real kappa;
} phf_waypoint;

typedef struct phf_segment_info {
    phf_real length;              /* km, closed form */
    phf_real max_abs_curvature;   /* 1/km, certified upper bound */
    phf_real bending_energy;      /* integral of kappa^2 ds, 1/km */
} phf_segment_info;

typedef struct phf_plan_cost {
    phf_real length;              /* km */
    phf_real bending;             /* 1/km */
    phf_real radar;               /* Eq. 23 over the UAVs' own paths, 1/km^3 */
    phf_real penalty;             /* graded constraint penalty (0 when feasible) */
    phf_real fitness;             /* 1 / (alpha L + beta E + gamma J_r + penalty) */
} phf_plan_cost;

/* What a joint (interior waypoint) does to each UAV. */
typedef struct phf_joint {
    phf_real curvature_jump;              /* kappa after - kappa before, 1/km */
    phf_real heading_jump[PHF_MAX_SLOTS]; /* per UAV, rad */
    phf_real speed_jump[PHF_MAX_SLOTS];   /* per UAV, m/s */
    phf_real turn_rate_jump[PHF_MAX_SLOTS]; /* per UAV, exact turn rate after - before, rad/s */
} phf_joint;

/* The first hard constraint the final path breaks, or could not be proven
 * to keep.  decided = 1: a point that breaks it was found (value at t, on
 * `segment`).  decided = 0: the certified check could not prove it within
 * its work limit (a PHF_VERDICT_UNDECIDED clearance or area verdict, a
 * phf_check with decided = 0; value and t are then the worst point the
 * check saw), or the check itself returned a status (a segment whose
 * numbers leave its range, e.g. lengths ~1e100 km: value and t 0); a UAV
 * check (phf_verify_uav) that returns a status leaves all three of the
 * UAV's limits unproven and is reported as PHF_CONSTRAINT_SPEED_MAX, the
 * first it decides, with limit speed_max.  Either way the plan is not
 * feasible.
 *
 * PHF_E_BLOCKED (no path): what blocks the start or the goal, checked in
 * the graph's order (phf_graph.h, Part 3: the start, the goal, the start's
 * lead leg, the goal's).  A lead leg is the straight line one turning
 * radius 1/kappa_max long (result->kappa_max is set) from the start along
 * its heading, or into the goal along its heading: a small kappa_max (a
 * narrow speed band, a low turn_rate_max) makes it long.
 *   lead      0: the start or its lead leg, 1: the goal or its (-1 for
 *             every other status);
 *   which     PHF_CONSTRAINT_CLEARANCE (a rectangle: its index in
 *             `obstacle`) or PHF_CONSTRAINT_AREA (it leaves the area:
 *             obstacle -1);
 *   t         where on the lead leg, as a fraction of it from the pose: 0
 *             the pose itself, 1 the far end (1/kappa_max km ahead of the
 *             start, or behind the goal);
 *   where     that point, km;
 *   value     CLEARANCE: the signed distance from that point to the
 *             rectangle, km (negative inside it: minus the depth; the
 *             smallest along the leg); AREA: the area slack there, km
 *             (negative: that far outside; the smallest along the leg, at
 *             one of its ends);
 *   limit     CLEARANCE: safety_radius, km; AREA: 0 (the centre path must
 *             stay inside the area);
 *   segment, slot -1; decided 1.
 * (which = PHF_CONSTRAINT_NONE, lead -1 if the public distance functions
 * find no such point where the graph's screen did: not expected.) */
typedef struct phf_plan_violation {
    phf_constraint which;         /* PHF_CONSTRAINT_NONE when the plan is feasible */
    int segment;                  /* segment index, -1 if not about a segment */
    int slot;                     /* UAV slot, -1 if about the centre path */
    int obstacle;                 /* rectangle index for clearance, else -1 */
    phf_real t;                   /* curve parameter on the segment (PHF_E_BLOCKED: on the lead leg) */
    phf_vec2 where;               /* centre position there, km */
    phf_real value, limit;        /* the quantity and its limit (unit of the constraint) */
    int decided;                  /* 1: found broken at t; 0: not proven (see above) */
    int lead;                     /* PHF_E_BLOCKED: 0 start, 1 goal; else -1 */
} phf_plan_violation;

typedef struct phf_plan_result {
    int feasible;                 /* 1: every hard constraint certified ("ok") */
    phf_plan_violation violation; /* when !feasible */
    int stopped;                  /* 1: a progress callback asked to stop (phf_plan_progress_fn) */
    phf_real kappa_max;           /* the paper's Eq. 18 bound, 1/km */
    phf_real kappa_max_exact;     /* the unlinearised bound (information), 1/km */
    int n_graph;                  /* graph path, start first, goal last */
    phf_vec2 graph_path[PHF_MAX_WAYPOINTS];
    int n_waypoints;              /* final waypoints */
    phf_waypoint waypoint[PHF_MAX_WAYPOINTS];
    /* Segments, start to goal, each ending where the next begins:
     * n_waypoints - 1 (G1), PHF_G2_PIECES (n_waypoints - 1) (G2: leg k is
     * segments PHF_G2_PIECES k .. PHF_G2_PIECES k + 2; 0 when there is no path). */
    int n_segments;
    phf_ph5 segment[PHF_MAX_SEGMENTS];
    phf_segment_info info[PHF_MAX_SEGMENTS];
    phf_plan_cost cost;
    /* joint[k], k = 1 .. n_segments - 1: where segment k - 1 meets segment k
     * (the interior waypoints, and for G2 the junctions inside each leg). */
    phf_joint joint[PHF_MAX_SEGMENTS];
    int n_conv[2];                /* generations of stage 1 and stage 2 */
    phf_real conv[2][PHF_MAX_GENERATIONS]; /* best fitness after each generation */
    long evaluations;             /* both stages, initial populations included */
    /* G2: legs whose curvature rate could not be made continuous (the UAVs'
     * turn rates step at that leg's two junctions and its waypoints); 0:
     * every UAV's exact turn rate is continuous along the whole path. */
    int rate_steps;
    /* 1: settings.warm_start seeded this run (see phf_plan_settings); 0:
     * none given, or it did not fit the new graph path and was not used. */
    int warm_start_used;
    /* Which input a status other than PHF_OK is about (phf_plan below
     * lists the names): a static string, never NULL when phf_plan returns
     * a status other than PHF_OK (with a result to write to); NULL with
     * PHF_OK.  "[]" in it stands for the array element in input_index
     * (-1 when there is none).  A pointer into the library's constants:
     * compare the text (strcmp), not the address. */
    const char *input;
    int input_index;
} phf_plan_result;

/* Stage 1's threat screen (internal, part of the workspace; not an API).
 * Leg k of the sliding polyline (waypoints k and k + 1) stays, for every
 * particle, inside the bounding box of its two waypoints' sliding
 * intervals; only the rectangles closer than the safety radius to that box
 * and the radars whose disc meets it can add to the leg's violation or
 * radar cost, so each evaluation tests only those (src/phf_screen.c).
 * Stage 2 rebuilds it (phf_leg_screen_build_curves): per leg, a box that
 * holds the control points of nearly every segment of the leg, the
 * rectangles near it and whether it lies inside the area. */
typedef struct phf_leg_screen {
    int n;                                               /* vertices of the polyline */
    phf_real r;                                          /* clearance, km */
    int n_rect[PHF_MAX_WAYPOINTS - 1];                   /* per leg: rectangles to test */
    short rect[PHF_MAX_WAYPOINTS - 1][PHF_MAX_OBSTACLES];
    int n_near;                                          /* rectangles near some leg, ascending */
    short near[PHF_MAX_OBSTACLES];
    int n_leg[PHF_MAX_RADARS];                           /* per radar: legs its disc may reach */
    short leg[PHF_MAX_RADARS][PHF_MAX_WAYPOINTS - 1];
    phf_real worst[PHF_MAX_OBSTACLES];                   /* per evaluation, off the stack */
    phf_vec2 lo[PHF_MAX_WAYPOINTS - 1], hi[PHF_MAX_WAYPOINTS - 1];   /* stage 2: leg k's box, km */
    unsigned char in_area[PHF_MAX_WAYPOINTS - 1];        /* stage 2: that box inside the area */
} phf_leg_screen;

/* Stage 2's per-UAV limits as its samples and screens use them (internal,
 * part of the workspace; not an API): set once per plan by
 * phf_plan_sample_setup (src/phf_plan_sample.c). */
typedef struct phf_sample_limits {
    phf_real kappa_lim;                      /* kappa_max (1 - margin), 1/km */
    phf_uav_limits lim[PHF_MAX_SLOTS];       /* each UAV's, tightened by the margin */
    phf_real q_lo[PHF_MAX_SLOTS], q_hi[PHF_MAX_SLOTS];  /* (speed / V_f)^2 of those limits */
    phf_real r2[PHF_MAX_SLOTS];              /* |slot|^2, km^2 */
    phf_real q_vertex[PHF_MAX_SLOTS];        /* min over kappa of Q: 1 - y^2 / |slot|^2 */
    phf_real kappa_vertex[PHF_MAX_SLOTS];    /* |y| / |slot|^2 (1/km), where Q has that minimum */
    phf_real slot_reach;                     /* max |slot| (km) with slack for rounding: every UAV within it */
} phf_sample_limits;

/* What one G1 segment added to the stage-2 fitness at the previous
 * evaluation (internal, part of the workspace; not an API).  A mutation
 * changes one or two coordinates of a particle that was usually the one
 * evaluated just before, so the segments away from them recur bit for bit
 * (6-9 % of the segments on the paper poses): those are neither built,
 * integrated nor sampled again. */
typedef struct phf_segment_memo {
    int valid;                               /* the fields below are this segment's */
    phf_real heading0, m0, heading1, m1;     /* its inputs besides the (fixed) waypoints */
    phf_real energy;                         /* bending energy, 1/km */
    phf_real violation;                      /* its sum of normalised violations */
    int violated;
    phf_real radar;                          /* its per-UAV radar cost, 1/km^3 */
} phf_segment_memo;

/* Internal state of a planning run (part of the workspace; not an API). */
typedef struct phf_plan_scratch {
    const struct phf_scenario *sc;
    const phf_plan_settings *set;
    phf_real kappa_max;
    int n;                                   /* waypoints */
    int n_slide;                             /* waypoints that slide in stage 1 */
    int slide[PHF_MAX_WAYPOINTS];            /* their indices */
    phf_vec2 a[PHF_MAX_WAYPOINTS], b[PHF_MAX_WAYPOINTS];   /* sliding intervals, km */
    phf_vec2 p[PHF_MAX_WAYPOINTS];           /* waypoints of the current stage, km */
    phf_real heading[PHF_MAX_WAYPOINTS];     /* rad */
    phf_real m[PHF_MAX_WAYPOINTS];           /* km */
    phf_real kappa[PHF_MAX_WAYPOINTS];       /* 1/km (G2) */
    int pieces;                              /* segments per leg: 1 (G1) or PHF_G2_PIECES */
    int n_seg;                               /* segments: pieces (n - 1) */
    int np_seg;                              /* penalty and radar samples per segment */
    int rate_misses;                         /* G2 legs of the last build without G3 */
    phf_ph5 seg[PHF_MAX_SEGMENTS];           /* segments of the last evaluation */
    phf_segment_memo memo[PHF_MAX_WAYPOINTS - 1];  /* G1: what each added to it */
    phf_real seg_energy[PHF_MAX_SEGMENTS];   /* bending energy of each segment of the evaluation, 1/km */
    int seg_energy_bad[PHF_MAX_SEGMENTS];    /* 1: its quadrature failed (a violation) */
    phf_plan_cost cost;                      /* of the last evaluation */
    int stage;                               /* 1 or 2, for progress reports */
    int stopped;
    long evals_before;                       /* evaluations of earlier stages */
    const struct phf_waypoint *warm;         /* the workspace's copy of the warm start */
    int n_warm;
    phf_optimizer builtin;                   /* the default optimiser, copied */
    phf_ph5_energy_scratch energy;           /* bending-energy quadrature, off the stack */
    phf_leg_screen screen;                   /* stage 1's rectangles and radars per leg */
    phf_sample_limits limits;                /* stage 2's tightened limits */
    phf_sample_limits limits_between;        /* the same with half the margin (between samples) */
    phf_vec2 start_dir, goal_dir;            /* stage 1: unit start and goal headings */
    phf_real tan_max;                        /* stage 1: tan((pi - 1e-3) / 2), the turn room's cap */
    /* G1 stage 2: each waypoint's Hermite end (d and sqrt(d), shared by the
     * two segments that meet there) and the heading and modulus it is of. */
    phf_vec2 end[PHF_MAX_WAYPOINTS][2];
    phf_real end_heading[PHF_MAX_WAYPOINTS], end_m[PHF_MAX_WAYPOINTS];
    int end_valid[PHF_MAX_WAYPOINTS];
} phf_plan_scratch;

/* Caller-owned workspace: a firmware declares it static.  The graph and the
 * optimiser never run at the same time, so they share memory.
 * RAM of a replanning firmware: sizeof(phf_plan_workspace) + 2 x
 * sizeof(phf_plan_result) (double-buffered: phf_plan clears its result on
 * entry) + sizeof(phf_scenario); at the default capacities on Cortex-M7
 * 234 504 + 2 x 27 144 + 3 768 = 292 560 B = 285.7 KiB (`make size` for
 * other capacities).  Stack: phf_plan needs at most 3 960 B (static
 * call-graph bound at -O2 and -Os, target 4 KiB: `make footprint`,
 * doc/FOOTPRINT.md), plus the frames of the caller's callbacks (progress,
 * optimiser plugins). */
typedef struct phf_plan_workspace {
    union {
        phf_graph graph;
        phf_opt_workspace opt;
    } stage;
    phf_graph_path path;
    phf_opt_problem problem;
    phf_opt_result opt_result;
    phf_plan_scratch scratch;
    struct phf_waypoint warm[PHF_MAX_WAYPOINTS];   /* copy of settings.warm_start */
    int n_warm;
} phf_plan_workspace;

PHF_API PHF_WARN_UNUSED phf_status phf_plan_settings_default(phf_plan_settings *s);

/* Plans `sc` with `settings` into `result`, using `ws` as scratch.
 * *result is cleared on entry, whatever the status (if result is not
 * NULL): keep the plan being flown in another result (double-buffer, as
 * examples/firmware_replan.c does).  settings->warm_start may point into
 * *result (it is copied into the workspace first).  A cleared result
 * (every status but PHF_OK) has violation.segment, .slot, .obstacle, .lead
 * and input_index -1 (none), everything else 0 or NULL but what the status
 * explains (below).
 * PHF_OK when a path was produced (check result->feasible); a formation
 * that can fly no turn (its speed outside a UAV's band) gives PHF_OK with
 * feasible = 0, the violation naming that UAV, and no segments.
 * PHF_E_BLOCKED when the start or the goal lies outside the area or
 * closer than safety_radius to a rectangle, or its lead leg does
 * (result->violation says which, where and what: see phf_plan_violation;
 * result->kappa_max is set); PHF_E_UNREACHABLE when the graph has no path;
 * argument statuses as usual.  A goal at the start's position (x and y
 * equal, whatever the headings) is PHF_E_DEGENERATE, input "goal": the
 * planner joins two distinct points (a loop back to the start is two
 * plans, out to a turning point and back).
 *
 * result->input names what a status is about: the field's path in phf_plan's
 * arguments, scenario fields by their path in phf_scenario, settings after
 * "settings.", "[]" for the element in result->input_index:
 *   PHF_E_NULL          "sc", "settings", "ws", "settings.warm_start"
 *                       (NULL with n_warm_start > 0);
 *   settings            "settings.w_length", "settings.w_bending",
 *                       "settings.w_radar" (finite; w_length > 0, the
 *                       others >= 0), "settings.samples_per_segment" (2 ..
 *                       10000), "settings.continuity" (a phf_continuity; G2
 *                       in a build with PHF_WITH_G2 0 too),
 *                       "settings.max_evaluations" (see phf_plan_settings),
 *                       "settings.n_warm_start" (0 .. PHF_MAX_WAYPOINTS),
 *                       "settings.warm_start[]" (a number not finite),
 *                       "settings.opt.populations", ".particles",
 *                       ".generations" (PHF_E_CAPACITY above their
 *                       capacities), ".migration_interval",
 *                       ".crossover_min", ".crossover_max",
 *                       ".mutation_min", ".mutation_max" (phf_opt_check's
 *                       rules, phf_optim.h), "settings.optimizer"
 *                       (PHF_E_NOT_FOUND, or the optimiser refused the run
 *                       for a reason of its own: its status);
 *   the formation       "formation.n_slots", "formation.speed",
 *                       "formation.safety_radius", "formation.slot[]"
 *                       (not finite, outside safety_radius, or
 *                       PHF_E_DEGENERATE: at the point of an earlier slot),
 *                       "formation.uav[].speed_min", ".speed_max",
 *                       ".turn_rate_max" (phf_formation_validate's rules),
 *                       "formation" (another status of
 *                       phf_formation_kappa_max: not expected);
 *   the map             "map.area", "map.n_rects", "map.n_radars",
 *                       "map.rect[]", "map.radar[]"
 *                       (phf_threat_map_validate's rules); "map" for
 *                       PHF_E_UNREACHABLE, PHF_E_CAPACITY of the graph
 *                       (more candidate waypoints than
 *                       PHF_MAX_GRAPH_VERTICES - 4, or a path of more than
 *                       PHF_MAX_WAYPOINTS waypoints) and any other status
 *                       of the graph but PHF_E_BLOCKED;
 *   start and goal      "start.x", "start.y", "start.heading", "goal.x", ...
 *                       (PHF_E_NONFINITE), "start" or "goal"
 *                       (PHF_E_BLOCKED), "goal" (PHF_E_DEGENERATE, above);
 *   "sc"                any other status the scenario's numbers cause
 *                       inside the planner (e.g. an arithmetic overflow of
 *                       coordinates near 1e300 km). */
PHF_API PHF_WARN_UNUSED phf_status phf_plan(const phf_scenario *sc, const phf_plan_settings *settings,
                                            phf_plan_workspace *ws, phf_plan_result *result);

/* A result passed back in (phf_plan_sample_uav, phf_plan_junction) must
 * have the shape phf_plan gives a path: 2 <= n_waypoints <=
 * PHF_MAX_WAYPOINTS and n_segments = n_waypoints - 1 (G1) or PHF_G2_PIECES
 * (n_waypoints - 1) (G2), else PHF_E_BAD_ARG (a result with no path, too);
 * every segment length finite (PHF_E_NONFINITE) and >= 0 (PHF_E_BAD_ARG).
 * The segments' other fields are trusted to be a phf_plan's (only the
 * finiteness that phf_ph5.h's functions check is checked). */

/* Per-UAV reference path: calls `fn` with samples of the UAV in `slot`
 * every dt seconds of centre time (t = 1000 s / V_f: s km of the centre
 * path's arc length, V_f m/s), the last one at the goal.
 * Stops early when fn returns nonzero.  `f` is validated first
 * (phf_formation_validate's statuses), then dt > 0 and 0 <= slot <
 * f->n_slots (PHF_E_BAD_ARG), then the result's shape (above);
 * PHF_E_CAPACITY for more than 1e7 samples. */
typedef struct phf_uav_sample {
    phf_real t;                   /* s */
    phf_real x, y;                /* km */
    phf_real heading;             /* rad, the UAV's own velocity direction */
    phf_real speed;               /* m/s */
    phf_real turn_rate;           /* rad/s, exact (kappa' term included) */
    phf_real curvature;           /* 1/km, of the UAV's own path */
} phf_uav_sample;
typedef int (*phf_uav_sample_fn)(void *data, const phf_uav_sample *s);
PHF_API PHF_WARN_UNUSED phf_status phf_plan_sample_uav(const phf_plan_result *r, const phf_formation *f,
                                                       int slot, phf_real dt, phf_uav_sample_fn fn,
                                                       void *data);

/* The plan's waypoints as the phf-plan/1 format lists them: one at every
 * segment end, k = 0 .. n_segments (start first, goal last), so that segment
 * k runs from junction k to junction k + 1.  For G1 these are the optimised
 * waypoints themselves; for G2 the junctions inside each triarc leg come in
 * between, with the curve's own heading, modulus |r'| and curvature there.
 * *is_waypoint (may be NULL) says whether junction k is an optimised
 * waypoint (a leg end). */
PHF_API PHF_WARN_UNUSED phf_status phf_plan_junction(const phf_plan_result *r, int k, phf_waypoint *out,
                                                     int *is_waypoint);

PHF_API size_t phf_sizeof_plan_workspace(void);
PHF_API size_t phf_sizeof_plan_result(void);
PHF_API size_t phf_sizeof_scenario(void);
PHF_API size_t phf_sizeof_plan_settings(void);

#ifdef __cplusplus
}
#endif
#endif /* PHF_PLAN_H */
