/* phf_internal_formation.h -- formation helpers shared inside the core
 * (not exported, not part of the API). */
#ifndef PHF_INTERNAL_FORMATION_H
#define PHF_INTERNAL_FORMATION_H

#include "phf/phf_formation.h"

/* phf_formation_validate naming the input at fault: on a status other than
 * PHF_OK, *input is the field as phf_plan.h lists it (a static string:
 * "formation.speed", "formation.uav[].speed_min", ...; "[]" is the slot in
 * *index, else -1); NULL and -1 with PHF_OK.  Same checks, order and
 * statuses as phf_formation_validate. */
phf_status phf_formation_validate_named(const phf_formation *f, const char **input, int *index);

/* phf_uav_limits_violation without the argument checks, for fitness
 * functions whose limits were validated once: the worst normalised excess
 * (<= 0 inside the limits) and which limit (a phf_formation_limit). */
phf_real phf_uav_excess(const phf_uav_limits *lim, phf_real speed, phf_real turn_rate, int *limit);

/* phf_uav_rates without the argument checks (slot and speed validated,
 * speed > 0): 1 with the UAV's speed (m/s) and exact turn rate (rad/s), 0
 * where they are not defined (Q <= 0) or not finite. */
int phf_uav_rates_unchecked(phf_vec2 slot, phf_real speed, phf_real kappa, phf_real dkappa,
                            phf_real *uav_speed, phf_real *turn_rate);

/* Q = (1 - kappa y)^2 + (kappa x)^2: a UAV's (speed / V_f)^2 at centre
 * curvature kappa (1/km), slot (x, y) km; no checks. */
static inline phf_real phf_uav_q(phf_vec2 slot, phf_real kappa)
{
    phf_real a = PHF_R(1.0) - kappa * slot.y, b = kappa * slot.x;
    return a * a + b * b;
}

/* sqrt(Q) = |(1 - kappa y, kappa x)|: a UAV's speed over V_f at centre
 * curvature kappa (1/km), slot (x, y) km; no checks. */
phf_real phf_uav_speed_factor(phf_vec2 slot, phf_real kappa);

#endif
