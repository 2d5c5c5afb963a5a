/*
 * phf_internal_plan.h -- what the planner's files share: phf_plan.c (the
 * planner), phf_plan_stage2.c (stage 2's fitness) and phf_plan_sample.c
 * (stage 2's sampling); not exported, not part of the API.
 */
#ifndef PHF_INTERNAL_PLAN_H
#define PHF_INTERNAL_PLAN_H

#include "phf/phf_plan.h"
#include "phf_internal_attr.h"

/* Keeps the frames of the failure diagnoses and the warm-start fit out of
 * phf_plan's own, which is on the deepest call path (the stack budget);
 * stage 2's box likewise out of phf_plan_stage2's. */
#define PLAN_NOINLINE PHF_NOINLINE

/* Relative tightening of curvature, speed and turn-rate limits inside the
 * optimiser, so that the optimum also passes the exact checks between
 * samples. */
#define PHF_PLAN_MARGIN PHF_R(0.01)

/* The penalty of a path that breaks a constraint: PHF_PLAN_PENALTY x (1 +
 * sum of normalised violations), so that any feasible path beats any
 * infeasible one (phf_plan.c's header). */
#define PHF_PLAN_PENALTY PHF_R(1000.0)

/* The quadrature's error estimate |K15 - G7| is far more pessimistic than
 * its error: on 2000 segments of a pose-1 plan, rtol 1e-5 left a true
 * relative error of at most 1.7e-11 (against scipy's quad at 1e-13), with
 * 28 % fewer density evaluations than 1e-7. */
#define PHF_PLAN_ENERGY_RTOL PHF_R(1e-5)

/* ---- Shared by phf_plan.c and phf_plan_stage2.c ---------------------------- */

static inline phf_real phf_plan_fitness_from_cost(phf_plan_cost *c, const phf_plan_settings *s)
{
    phf_real total = s->w_length * c->length + s->w_bending * c->bending + s->w_radar * c->radar + c->penalty;
    c->fitness = total > PHF_R(0.0) ? PHF_R(1.0) / total : PHF_R(0.0);
    return c->fitness;
}

static inline phf_real phf_plan_penalty_of(phf_real violation_sum, int violated)
{
    return violated ? PHF_PLAN_PENALTY * (PHF_R(1.0) + violation_sum) : PHF_R(0.0);
}

/* One stage's optimisation of fitness fn (and fn_above, or NULL) over dim
 * variables from guess, its convergence history into res (phf_plan.c). */
phf_status phf_plan_run_stage(phf_plan_workspace *ws, int stage, phf_opt_fitness_fn fn,
                              phf_opt_fitness_above_fn fn_above, int dim, const phf_real *guess,
                              phf_plan_result *res);

/* The warm start, if it fits this path: same number of waypoints; else
 * NULL (phf_plan.c). */
const phf_waypoint *phf_plan_usable_warm_start(const phf_plan_scratch *x);

/* Stage 2 on the waypoints stage 1 left: the best path's segments and
 * cost in ws->scratch (phf_plan_stage2.c). */
phf_status phf_plan_stage2(phf_plan_workspace *ws, phf_plan_result *res);

/* Sampled, graded violations and the per-UAV radar cost of segments. */
typedef struct phf_sample_sums {
    phf_real violation;   /* sum of normalised violations */
    int violated;
    phf_real radar;       /* 1/km^3 */
} phf_sample_sums;

/* Sets x->limits from x->sc->formation and x->kappa_max (once per plan,
 * before stage 2). */
void phf_plan_sample_setup(phf_plan_scratch *x);

/* Adds to *out what the N_p + 1 samples t_j = j / N_p (N_p = x->np_seg) of
 * seg give: each sample's curvature and per-UAV speed and turn-rate excess
 * over the limits tightened by PHF_PLAN_MARGIN (x->limits), and each UAV's radar cost
 * (trapezoid rule over the samples, ds_uav = (speed / V_f) ds).
 * Samples where a certified screen proves that they add nothing are not
 * evaluated.  A run of samples that the screen cannot prove within the
 * limits and that shows no excess is also checked between its samples
 * (bisection with the screen, at most 2^2 parts): an excess found there
 * is added like a sample's.  So the sums are those of evaluating every
 * sample, plus what the limits lose between samples where that is found. */
void phf_plan_sample_segment(const phf_plan_scratch *x, const phf_ph5 *seg, phf_sample_sums *out);

#endif /* PHF_INTERNAL_PLAN_H */
