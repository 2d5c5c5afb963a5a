/*
 * phf_internal_plan.h -- the planner's stage-2 sampling, shared by
 * phf_plan.c and phf_plan_sample.c (not exported, not part of the API).
 */
#ifndef PHF_INTERNAL_PLAN_H
#define PHF_INTERNAL_PLAN_H

#include "phf/phf_plan.h"

/* Relative tightening of curvature, speed and turn-rate limits inside the
 * optimiser, so that the optimum also passes the exact checks between
 * samples. */
#define PHF_PLAN_MARGIN PHF_R(0.01)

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
