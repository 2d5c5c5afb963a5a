/*
 * phf_formation.h -- the formation as a virtual rigid body: its kinematic
 * curvature bound and the exact motion of every UAV along a centre path
 * (seed paper, Eqs. 7-18).
 *
 * Units and frames.  Lengths km, speeds m/s, turn rates rad/s, angles rad
 * (from +x, counter-clockwise), curvature 1/km, dkappa/ds 1/km^2.  Slots
 * are given in the formation frame: x forward along the direction of
 * travel, y to the left.  Positive curvature is a left turn, so in a left
 * turn a slot with y > 0 is on the inside and slows down.
 *
 * The formation centre moves along its reference path at the constant speed
 * V_f; s (km) is the arc length of that path and t = 1000 s / V_f (s) the
 * centre's time.  The UAV of slot (x, y) is at c + x T + y N, with
 * T = (cos theta, sin theta), N = (-sin theta, cos theta) the centre path's
 * tangent and normal.  Differentiating, dp/ds = (1 - kappa y) T + kappa x N,
 * so with
 *
 *     Q = (1 - kappa y)^2 + (kappa x)^2 = 1 - 2 kappa y + kappa^2 (x^2 + y^2)
 *
 * the UAV's speed is V_f sqrt(Q), its own heading theta + atan2(kappa x,
 * 1 - kappa y) and its turn rate V_f (kappa + x kappa' / Q) / 1000 (V_f m/s
 * times 1/km gives rad per 1000 s).  The seed paper drops the kappa^2 and
 * kappa' terms (small formation): speed V_f (1 - kappa y), turn rate
 * V_f kappa.
 */
#ifndef PHF_FORMATION_H
#define PHF_FORMATION_H

#include <stddef.h>
#include "phf_config.h"
#include "phf_status.h"
#include "phf_math.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct phf_uav_limits {
    phf_real speed_min;      /* V_min, m/s, > 0 */
    phf_real speed_max;      /* V_max, m/s, > speed_min */
    phf_real turn_rate_max;  /* omega_max, rad/s, > 0 */
} phf_uav_limits;

typedef struct phf_formation {
    int n_slots;                          /* 1 .. PHF_MAX_SLOTS */
    phf_vec2 slot[PHF_MAX_SLOTS];         /* (x_df, y_df), km, formation frame */
    phf_uav_limits uav[PHF_MAX_SLOTS];    /* limits of the UAV in each slot */
    phf_real speed;                       /* V_f, m/s, formation centre speed */
    phf_real safety_radius;               /* R_uavs, km: every slot lies within it */
} phf_formation;

/* Which limit of a UAV binds or is violated (values of an `int limit`). */
typedef enum phf_formation_limit {
    PHF_LIMIT_NONE = 0,
    PHF_LIMIT_TURN_RATE = 1,  /* omega_max */
    PHF_LIMIT_SPEED_MIN = 2,  /* V_min: the UAV on the inside of a turn */
    PHF_LIMIT_SPEED_MAX = 3   /* V_max: the UAV on the outside of a turn */
} phf_formation_limit;

/* Where a curvature bound comes from.  Ties keep the lowest slot; within a
 * slot the turn rate before the speed limits. */
typedef struct phf_kappa_detail {
    int slot;              /* the binding slot, 0 .. n_slots-1 */
    int limit;             /* a phf_formation_limit: the binding limit */
    int turn_sign;         /* +1: the limit is reached in a left turn (kappa > 0),
                            * -1: in a right turn, 0: both (turn rate) */
    phf_real kappa_turn;   /* 1/km: the turn-rate part of the bound (min over slots) */
    phf_real kappa_speed;  /* 1/km: the speed part of the bound (min over slots and
                            * turn directions); -1 when no slot bounds the speed */
} phf_kappa_detail;

/* The formation centre at one point of its reference path. */
typedef struct phf_centre_state {
    phf_vec2 pos;       /* c, km, world frame */
    phf_real heading;   /* theta, rad, direction of travel */
    phf_real kappa;     /* curvature, 1/km, > 0 turning left */
    phf_real dkappa;    /* d kappa / ds, 1/km^2, s the centre path's arc length */
} phf_centre_state;

/* One UAV at the same instant. */
typedef struct phf_uav_state {
    phf_vec2 pos;        /* km, world frame */
    phf_real heading;    /* rad, direction of the UAV's own velocity, (-pi, pi] */
    phf_real speed;      /* m/s */
    phf_real turn_rate;  /* rad/s, d heading / dt, > 0 turning left */
} phf_uav_state;

/* Checks one UAV's limits: finite, 0 < speed_min < speed_max,
 * turn_rate_max > 0.  PHF_E_NULL, PHF_E_NONFINITE or PHF_E_BAD_ARG. */
PHF_API PHF_WARN_UNUSED phf_status phf_uav_limits_validate(const phf_uav_limits *lim);

/* Checks a formation: 1 <= n_slots <= PHF_MAX_SLOTS (PHF_E_BAD_ARG below,
 * PHF_E_CAPACITY above), every number of the first n_slots slots and
 * limits finite (PHF_E_NONFINITE), speed > 0, safety_radius >= 0, each
 * UAV's limits valid, every slot within safety_radius (|slot| <=
 * safety_radius (1 + 1e-12)) (PHF_E_BAD_ARG), no two slots at the same
 * point (PHF_E_DEGENERATE).  Entries past n_slots are not read.
 * A speed outside some UAV's band is valid here: such a formation is
 * infeasible (see phf_formation_kappa_max), not a bad argument. */
PHF_API PHF_WARN_UNUSED phf_status phf_formation_validate(const phf_formation *f);

/* The seed paper's curvature bound (Eq. 18), 1/km:
 *
 *     kappa_max = min( min_i 1000 omega_max_i / V_max_i,  min_{i: y_i != 0} C_i / |2 y_i| ),
 *     C_i = min((V_max_i / V_f)^2 - 1, 1 - (V_min_i / V_f)^2).
 *
 * Reading of the paper's V_fmax: the largest speed a UAV may reach, the
 * V_max of that UAV (so each slot contributes omega_max_i / V_max_i): a UAV
 * flying at up to V_max along a curvature kappa turns at up to
 * V_max kappa.  The speed term linearises Q to 1 - 2 kappa y (drops
 * kappa^2 (x^2 + y^2)); slots with y = 0 give no speed term.  For the
 * paper's formation (slots (0.5, 0), (-0.3, +-0.4) km, 80..125 m/s,
 * 0.1 rad/s, V_f = 100 m/s) this is 0.45 1/km, set by V_min of slot 1.
 *
 * Sufficiency (see the tests): since kappa^2 (x^2 + y^2) >= 0, this bound
 * always keeps every UAV above V_min in steady turns, but not always below
 * V_max (the dropped term raises the outer UAVs' speed, and slots with
 * y = 0 but x != 0 speed up too); use phf_formation_kappa_exact for a
 * bound that holds exactly.
 *
 * PHF_OK with *kappa_max > 0; or PHF_E_INFEASIBLE with *kappa_max = 0 when
 * V_f is not strictly inside some UAV's band (C_i <= 0; the first such
 * slot is reported, limit V_min if V_f <= V_min_i else V_max); or a
 * status of phf_formation_validate (then *kappa_max = 0 too), or PHF_E_NULL
 * when f or kappa_max is NULL.  detail may be NULL; it is filled whenever the
 * status is PHF_OK or PHF_E_INFEASIBLE (kappa_speed = 0 when infeasible). */
PHF_API PHF_WARN_UNUSED phf_status phf_formation_kappa_max(const phf_formation *f,
                                                           phf_real *kappa_max,
                                                           phf_kappa_detail *detail);

/* The exact bound, 1/km: the largest K such that for every centre
 * curvature |kappa| <= K, in both turn directions, every UAV's exact speed
 * V_f sqrt(Q) stays in [V_min_i, V_max_i] -- solved from the quadratics
 * V_f^2 Q = V_min^2 and V_f^2 Q = V_max^2 (first positive root for each
 * slot and sign of kappa) -- and, in a steady turn (kappa' = 0, where every
 * UAV turns at V_f kappa), within omega_max_i (K <= 1000 omega_max_i / V_f).
 *
 * Meaning: the speed part (detail->kappa_speed) is exact for any path,
 * since a UAV's speed depends only on kappa; the turn-rate part is exact
 * only on arcs, because along a path with varying curvature a UAV at
 * x != 0 turns at V_f (kappa + x kappa' / Q) (check it with
 * phf_formation_check).  The admissible set of kappa may have further
 * pieces beyond K; K is the end of the one around 0.  For the paper's
 * formation K = (0.8 - sqrt(0.28)) / 0.5 ~ 0.5417 1/km (V_min of slot 1).
 * Statuses, *kappa and detail as phf_formation_kappa_max. */
PHF_API PHF_WARN_UNUSED phf_status phf_formation_kappa_exact(const phf_formation *f,
                                                             phf_real *kappa,
                                                             phf_kappa_detail *detail);

/* The exact state of the UAV of slot (x, y) (km, formation frame) when the
 * centre, flying at speed (V_f, m/s, > 0), is at *c: position c + x T + y N,
 * speed V_f sqrt(Q), heading theta + atan2(kappa x, 1 - kappa y) wrapped to
 * (-pi, pi], turn rate V_f (kappa + x kappa' / Q) / 1000.
 * PHF_E_NULL, PHF_E_NONFINITE, PHF_E_BAD_ARG (speed <= 0), or
 * PHF_E_DEGENERATE when Q <= 0 (the slot at the centre of curvature: its
 * heading is undefined) or a result overflows. */
PHF_API PHF_WARN_UNUSED phf_status phf_uav_state_exact(phf_vec2 slot, phf_real speed,
                                                       const phf_centre_state *c,
                                                       phf_uav_state *out);

/* Speed (m/s) and exact turn rate (rad/s) of the UAV in `slot` (km) when the
 * centre flies at `speed` (m/s) with curvature kappa (1/km) and dkappa/ds
 * (1/km^2): the part of phf_uav_state_exact that needs no trigonometry, for
 * fitness functions that sample it thousands of times.  PHF_E_NULL,
 * PHF_E_NONFINITE (an input NaN or Inf), PHF_E_BAD_ARG (speed <= 0);
 * PHF_E_DEGENERATE when Q <= 0 (the slot at the centre of curvature) or
 * when Q, the speed or the turn rate overflows (finite inputs whose result
 * is not finite, e.g. kappa 1e200 1/km): treat it as an unbounded
 * violation.  On any status other than PHF_OK the outputs are unspecified. */
PHF_API PHF_WARN_UNUSED phf_status phf_uav_rates(phf_vec2 slot, phf_real speed, phf_real kappa,
                                                 phf_real dkappa, phf_real *uav_speed,
                                                 phf_real *turn_rate);

/* The seed paper's small-formation approximation, for comparison: the same
 * position, heading theta, speed V_f (1 - kappa y) (may come out <= 0 for
 * large kappa y: it is returned as is), turn rate V_f kappa / 1000.
 * PHF_E_NULL, PHF_E_NONFINITE, PHF_E_BAD_ARG (speed <= 0). */
PHF_API PHF_WARN_UNUSED phf_status phf_uav_state_approx(phf_vec2 slot, phf_real speed,
                                                        const phf_centre_state *c,
                                                        phf_uav_state *out);

/* The worst normalised violation of one UAV's limits by a state:
 *
 *     max( (V_min - V) / V_min,  (V - V_max) / V_max,  (|omega| - omega_max) / omega_max )
 *
 * dimensionless, <= 0 when the state is within its limits (0 on the
 * boundary), > 0 by the relative excess otherwise: a graded penalty.
 * *limit (may be NULL) gets the phf_formation_limit of the maximum (ties:
 * V_min, V_max, turn rate in that order).  Only speed and turn_rate of *s
 * are read.  PHF_E_NULL, PHF_E_NONFINITE, or phf_uav_limits_validate's. */
PHF_API PHF_WARN_UNUSED phf_status phf_uav_limits_violation(const phf_uav_limits *lim,
                                                            const phf_uav_state *s,
                                                            phf_real *violation,
                                                            int *limit);

/* Every UAV of a formation at one centre state: the exact states (into
 * states[0 .. n_slots-1] when states is not NULL) and the worst normalised
 * violation over all slots (phf_uav_limits_violation) in *worst; the slot
 * and phf_formation_limit of that worst into *worst_slot and *worst_limit
 * (either may be NULL; ties keep the lowest slot).  Statuses of
 * phf_formation_validate and phf_uav_state_exact (PHF_E_DEGENERATE when a
 * slot sits at the centre of curvature: treat as an unbounded violation). */
PHF_API PHF_WARN_UNUSED phf_status phf_formation_check(const phf_formation *f,
                                                       const phf_centre_state *c,
                                                       phf_uav_state *states,
                                                       phf_real *worst,
                                                       int *worst_slot,
                                                       int *worst_limit);

/* Layout queries for bindings. */
PHF_API size_t phf_sizeof_uav_limits(void);
PHF_API size_t phf_sizeof_formation(void);
PHF_API size_t phf_sizeof_kappa_detail(void);
PHF_API size_t phf_sizeof_centre_state(void);
PHF_API size_t phf_sizeof_uav_state(void);

#ifdef __cplusplus
}
#endif
#endif /* PHF_FORMATION_H */
