/*
 * phf_math.h -- constants, 2-D vectors and the elementary functions of the
 * core.
 *
 * Determinism: results must be bit-identical on every IEEE-754 target
 * (x86-64, Cortex-M7 with FPv5-D16).  Correctly rounded operations
 * (+ - * / sqrt, fabs, floor) are the same everywhere as long as the
 * compiler does not fuse them (the library is built with
 * -ffp-contract=off).  libm's transcendental functions differ between C
 * libraries, so the core uses its own phf_sin, phf_cos, phf_atan2 and
 * phf_log below, never sin/cos/atan2/log from <math.h>.
 */
#ifndef PHF_MATH_H
#define PHF_MATH_H

#include <math.h>
#include "phf_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Newlib under -std=c99 has no M_PI: our own constants. */
#define PHF_PI      PHF_R(3.14159265358979323846264338327950288)
#define PHF_TWO_PI  PHF_R(6.28318530717958647692528676655900577)
#define PHF_HALF_PI PHF_R(1.57079632679489661923132169163975144)

/* Unit roundoff u of phf_real: a correctly rounded operation (round to
 * nearest) returns (x op y)(1 + d) with |d| <= u, barring underflow and
 * overflow.  The a-priori error bounds of the certified checks are in
 * multiples of it (phf_bernstein.h, phf_verify.h). */
#ifdef PHF_USE_FLOAT
#define PHF_UNIT_ROUNDOFF PHF_R(5.9604644775390625e-8)       /* 2^-24 */
#else
#define PHF_UNIT_ROUNDOFF PHF_R(1.1102230246251565404236316680908203125e-16)   /* 2^-53 */
#endif

/* A point or vector of the plane; in the world frame x east, y north, km,
 * unless a declaration says otherwise. */
typedef struct phf_vec2 {
    phf_real x, y;
} phf_vec2;

/* ---- Correctly rounded basics (identical on every IEEE target) ---------- */
#ifdef PHF_USE_FLOAT
static inline phf_real phf_sqrt(phf_real x) { return sqrtf(x); }
static inline phf_real phf_fabs(phf_real x) { return fabsf(x); }
static inline phf_real phf_floor(phf_real x) { return floorf(x); }
#else
static inline phf_real phf_sqrt(phf_real x) { return sqrt(x); }
static inline phf_real phf_fabs(phf_real x) { return fabs(x); }
static inline phf_real phf_floor(phf_real x) { return floor(x); }
#endif
static inline int phf_isfinite(phf_real x) { return isfinite(x) ? 1 : 0; }
static inline phf_real phf_min(phf_real a, phf_real b) { return a < b ? a : b; }
static inline phf_real phf_max(phf_real a, phf_real b) { return a > b ? a : b; }
static inline phf_real phf_clamp(phf_real x, phf_real lo, phf_real hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* ---- Vectors ------------------------------------------------------------ */
static inline phf_vec2 phf_v2(phf_real x, phf_real y) { phf_vec2 v; v.x = x; v.y = y; return v; }
static inline phf_vec2 phf_v2_add(phf_vec2 a, phf_vec2 b) { return phf_v2(a.x + b.x, a.y + b.y); }
static inline phf_vec2 phf_v2_sub(phf_vec2 a, phf_vec2 b) { return phf_v2(a.x - b.x, a.y - b.y); }
static inline phf_vec2 phf_v2_scale(phf_vec2 a, phf_real s) { return phf_v2(a.x * s, a.y * s); }
static inline phf_real phf_v2_dot(phf_vec2 a, phf_vec2 b) { return a.x * b.x + a.y * b.y; }
static inline phf_real phf_v2_cross(phf_vec2 a, phf_vec2 b) { return a.x * b.y - a.y * b.x; }
static inline phf_real phf_v2_norm(phf_vec2 a) { return phf_sqrt(a.x * a.x + a.y * a.y); }
static inline int phf_v2_isfinite(phf_vec2 a) { return phf_isfinite(a.x) && phf_isfinite(a.y); }

/* ---- Our own transcendental functions -------------------------------------
 * Accurate to <= 2 ulp (tested against libm) for |x| <= 1e6 (sin, cos) and
 * all finite arguments (atan2, log); outside |x| <= 1e6 sin/cos lose accuracy
 * gracefully but stay in [-1, 1].  Non-finite input gives NaN (sin, cos) or
 * follows C99 Annex F (atan2).  Angles in rad. */
PHF_API phf_real phf_sin(phf_real x);
PHF_API phf_real phf_cos(phf_real x);
/* sin and cos of the same angle, with one range reduction. */
PHF_API void phf_sincos(phf_real x, phf_real *s, phf_real *c);
/* Angle of (x, y) in (-pi, pi]. */
PHF_API phf_real phf_atan2(phf_real y, phf_real x);
/* x wrapped to (-pi, pi]: exactly x - n PHF_TWO_PI (no rounding), n the
 * integer that puts it in (-PHF_PI, PHF_PI], for every finite x (large |x|
 * folded first by an exact fmod).  PHF_TWO_PI is the double nearest 2 pi,
 * 2.4e-16 below it, so the result differs from the true x mod 2 pi by
 * about 2.4e-16 |n| (4e-11 at |x| = 1e6; meaningless beyond ~1e15, as
 * any angle of that size is).  NaN for NaN and +-Inf. */
PHF_API phf_real phf_wrap_angle(phf_real x);
/* Natural logarithm, <= 2 ulp (tested against libm) for every positive
 * finite x, subnormals included; log(+0) = -inf, log(+inf) = +inf, NaN for
 * x < 0 or NaN. */
PHF_API phf_real phf_log(phf_real x);

#ifdef __cplusplus
}
#endif
#endif /* PHF_MATH_H */
