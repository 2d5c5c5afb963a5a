/*
 * phf_verify.h -- certified checks that every UAV of the formation can fly a
 * quintic PH segment of the centre path exactly.
 *
 * For a PH curve with hodograph r'(t) = w(t)^2 (w a complex quadratic in
 * Bernstein form, coefficients w[0..2], sqrt(km)), write
 *     sigma(t) = |w|^2                     parametric speed, km, degree 4
 *     N(t)     = 2 Im(conj(w) w')          km, degree 3 (really 2)
 *     kappa    = N / sigma^2               curvature, 1/km
 *     D(t)     = (sigma^2 - N y)^2 + (N x)^2
 * For the UAV in slot (x, y) (km, formation frame: x forward, y left) with
 * the centre at constant speed V_f (m/s), Q = D / sigma^4 and
 *     speed     = V_f sqrt(Q)                                      m/s
 *     turn rate = V_f/1000 (kappa + x kappa'/Q)
 *               = V_f/1000 (N/sigma^2 + x (N' sigma - 2 N sigma') / D)   rad/s
 * (kappa' = dkappa/ds; the paper's approximation drops the second term).
 * Each limit therefore is "a polynomial of degree <= 24 is <= 0 on [0, 1]",
 * which phf_bpoly_max decides with certified bounds -- no sampling.
 *
 * Rigorous: every "yes" (ok = 1, and every certified outer end of
 * phf_verify_uav_extrema) holds for the exact polynomials of the given
 * doubles w, slot, v_f and limits, every rounding included.  Each
 * polynomial is built twice, from w and with the same operations on
 * absolute values; gamma_m (m counted along the way) times the second
 * bounds the first's rounding, coefficient by coefficient; the question
 * is asked of the polynomial raised by that bound, and phf_bpoly_max's
 * upper bound includes its own subdivision rounding (src/phf_verify.c,
 * src/phf_bernstein.c).  On ordinary segments that bound is ~1e-14 of
 * the quantity.  The verdicts loosen each limit by a relative 1e-12 of
 * itself, pointwise, so that a UAV exactly at its limit passes: a yes
 * means speed <= speed_max sqrt(1 + 1e-12), speed >= speed_min
 * sqrt(1 - 1e-12), |turn rate| <= turn_rate_max (1 + 1e-12) and |kappa|
 * <= kappa_max (1 + 1e-12) at every t, exactly.  Near an interior slow
 * point of sigma (w passing near 0: a near-cusp, sigma dipping to a few
 * hundredths of its maximum or less) the coefficients' rounding exceeds
 * the quantities, and a limit cannot be proven there: the verdict
 * refuses (decided 0 unless the evaluated value breaks the limit), the
 * extrema stay unbounded, never a wrong yes.
 * (With the slack as the only allowance, such near-cusps passed limits
 * even 1e-3 below attained values; tests/test_verify.c checks them.)
 * Assumed: IEEE-754 arithmetic rounding to nearest without extended
 * precision (a fused multiply-add only removes roundings), and no
 * intermediate result in the subnormal range, which inputs of the
 * magnitudes of km-scale segments, slots and limits are hundreds of
 * orders of magnitude away from.  A case the bounded search cannot
 * decide is reported as a violation (never the other way round).
 */
#ifndef PHF_VERIFY_H
#define PHF_VERIFY_H

#include "phf_bernstein.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum phf_constraint {
    PHF_CONSTRAINT_NONE = 0,
    PHF_CONSTRAINT_CURVATURE = 1,   /* |kappa| <= kappa_max (centre path) */
    PHF_CONSTRAINT_SPEED_MAX = 2,   /* UAV speed <= its speed_max */
    PHF_CONSTRAINT_SPEED_MIN = 3,   /* UAV speed >= its speed_min */
    PHF_CONSTRAINT_TURN_RATE = 4,   /* |UAV turn rate| <= its turn_rate_max */
    PHF_CONSTRAINT_CLEARANCE = 5,   /* distance to rectangles >= safety radius (phf_geom) */
    PHF_CONSTRAINT_AREA = 6         /* centre path inside the planning area (phf_geom) */
} phf_constraint;

/* Short English name of a constraint ("turn rate"); never NULL. */
PHF_API const char *phf_constraint_str(phf_constraint c);

/* The outcome of one certified check on one segment. */
typedef struct phf_check {
    int ok;                 /* 1: proven within the limit over the whole segment */
    phf_constraint which;   /* the first constraint found broken (NONE when ok) */
    phf_real t;             /* curve parameter where it is broken (or worst found) */
    phf_real value;         /* the quantity there: 1/km, m/s or rad/s */
    phf_real limit;         /* the limit it breaks, same unit */
    int decided;            /* 1: value is beyond the limit at t; 0: not seen broken, but the
                             * bounded search or the rounding bound could not prove it met
                             * (reported as broken) */
} phf_check;

/* sizeof(phf_check), for bindings that mirror it. */
PHF_API size_t phf_sizeof_check(void);

/* |kappa(t)| <= kappa_max (1/km) for every t in [0, 1]. */
PHF_API phf_status phf_verify_curvature(const phf_vec2 w[3], phf_real kappa_max,
                                        phf_check *out) PHF_WARN_UNUSED;

/* The UAV in slot (x, y) km keeps speed_min <= speed <= speed_max (m/s) and
 * |turn rate| <= turn_rate_max (rad/s) along the whole segment when the
 * centre flies it at speed v_f (m/s). */
PHF_API phf_status phf_verify_uav(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f,
                                  phf_real speed_min, phf_real speed_max, phf_real turn_rate_max,
                                  phf_check *out) PHF_WARN_UNUSED;

/* The same quantities evaluated at one parameter t, from the same formulas
 * (for reports and tests): curvature 1/km, the UAV's speed m/s and turn
 * rate rad/s.  Any output pointer may be NULL. */
PHF_API phf_status phf_verify_eval(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f, phf_real t,
                                   phf_real *kappa, phf_real *speed, phf_real *turn_rate) PHF_WARN_UNUSED;

/* Certified extremes of one UAV's speed and |turn rate| over a segment
 * (phf_verify_uav_extrema).  Each quantity is enclosed by an attained
 * value (inner end: phf_verify_eval at the t given) and a certified bound
 * (outer end: a phf_verify_uav-style proof, no sampling):
 *     speed_lo_cert <= speed(t) <= speed_hi_cert     for every t in [0, 1],
 *     |turn rate(t)| <= turn_rate_cert               for every t in [0, 1],
 * and speed_lo, speed_hi, turn_rate are values the UAV actually reaches, so
 *     speed_lo_cert <= min speed <= speed_lo,  speed_hi <= max speed <= speed_hi_cert,
 *     turn_rate <= max |turn rate| <= turn_rate_cert.
 * When converged is 1 each outer end is within rel_tol of its inner end
 * (|outer - inner| <= rel_tol |inner| + 1e-12, the absolute part in m/s or
 * rad/s, for quantities that are ~0): the true extreme is then known to
 * that tolerance.  The proofs are those of phf_verify_uav without its
 * slack, rigorous as above.  Units: m/s and rad/s. */
typedef struct phf_uav_extrema {
    phf_real speed_lo_cert;   /* certified: speed >= this on the whole segment */
    phf_real speed_lo;        /* attained at t_speed_lo */
    phf_real speed_hi;        /* attained at t_speed_hi */
    phf_real speed_hi_cert;   /* certified: speed <= this on the whole segment */
    phf_real turn_rate;       /* attained: |turn rate| at t_turn_rate */
    phf_real turn_rate_cert;  /* certified: |turn rate| <= this on the whole segment */
    phf_real t_speed_lo, t_speed_hi, t_turn_rate;
    int converged;            /* 1: all three outer ends within rel_tol of the inner ones */
    int questions;            /* certified sign questions asked (bounded work) */
} phf_uav_extrema;

/* The extremes of the speed and |turn rate| of the UAV in slot (x, y) km
 * along a segment (preimage w) flown by the centre at v_f m/s: 33 evenly
 * spaced evaluations for the inner ends, then per quantity a certified
 * bisection on the limit (at most 128 sign questions each) until the
 * outer end is within rel_tol (> 0, e.g. 1e-6) of the inner one.  When the
 * bound on the questions is hit first, converged is 0 and the ends still
 * hold as stated (an upper end no proof reached is 1e300, speed_lo_cert
 * 0: near an interior slow point of sigma, where the rounding bound
 * exceeds the quantities, that is the honest answer). */
PHF_API phf_status phf_verify_uav_extrema(const phf_vec2 w[3], phf_vec2 slot, phf_real v_f,
                                          phf_real rel_tol, phf_uav_extrema *out) PHF_WARN_UNUSED;

/* sizeof(phf_uav_extrema), for bindings that mirror it. */
PHF_API size_t phf_sizeof_uav_extrema(void);

#ifdef __cplusplus
}
#endif
#endif /* PHF_VERIFY_H */
