/*
 * phf_bernstein.h -- polynomials on [0, 1] in Bernstein form, with a
 * certified maximum.
 *
 * Everything the planner must *guarantee* about a PH curve (curvature bound,
 * every UAV's speed and turn rate) reduces to "this polynomial is <= 0 on
 * [0, 1]", because for a PH curve those quantities are rational functions of
 * the curve parameter.  A polynomial in Bernstein form lies between its
 * smallest and largest coefficient (convex hull property), and subdividing
 * makes the bound converge to the true range; so the maximum below is an
 * upper bound that cannot miss a narrow peak, not a sample.
 *
 * phf_bpoly_max's upper bound is rigorous for the exact polynomial whose
 * coefficients are the given doubles: its own subdivision rounding is
 * included (see restrict_upper in phf_bernstein.c; IEEE round to nearest,
 * no underflow).  How the coefficients themselves were rounded is the
 * caller's to bound (phf_verify carries an a-priori bound with every
 * polynomial it builds).
 */
#ifndef PHF_BERNSTEIN_H
#define PHF_BERNSTEIN_H

#include "phf_math.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Highest degree held: the turn-rate condition of a quintic PH curve's
 * offset is of degree 24 (see phf_verify.h). */
#define PHF_BPOLY_MAX_DEGREE 24

/* p(t) = sum_{i=0..degree} c[i] * C(degree, i) * t^i * (1 - t)^(degree - i). */
typedef struct phf_bpoly {
    int degree;                               /* 0 .. PHF_BPOLY_MAX_DEGREE */
    phf_real c[PHF_BPOLY_MAX_DEGREE + 1];
} phf_bpoly;

/* The four helpers below return no status (they sit in inner loops, and
 * phf_verify builds its polynomials with them), but are safe for any
 * input: a NULL polynomial or a degree outside 0 .. PHF_BPOLY_MAX_DEGREE
 * (a corrupt struct) makes phf_bpoly_eval return NaN and phf_bpoly_deriv
 * and phf_bpoly_restrict write an output of degree -1 (which every
 * function here refuses in turn: NaN, degree -1, PHF_E_BAD_ARG); a NULL
 * output is left alone.  Coefficients are not checked for finiteness
 * (they propagate; phf_bpoly_max refuses them). */

/* The constant polynomial v (degree 0); nothing when p is NULL. */
PHF_API void phf_bpoly_const(phf_bpoly *p, phf_real v);

/* p(t) by de Casteljau; t outside [0, 1] extrapolates.  NaN for a NULL p or
 * a degree out of range. */
PHF_API phf_real phf_bpoly_eval(const phf_bpoly *p, phf_real t);

/* out = a * b (degrees add). PHF_E_CAPACITY past PHF_BPOLY_MAX_DEGREE. */
PHF_API PHF_WARN_UNUSED phf_status phf_bpoly_mul(const phf_bpoly *a, const phf_bpoly *b, phf_bpoly *out);

/* out = sa * a + sb * b, the lower degree raised to the higher. */
PHF_API PHF_WARN_UNUSED phf_status phf_bpoly_lincomb(phf_real sa, const phf_bpoly *a, phf_real sb,
                                                     const phf_bpoly *b, phf_bpoly *out);

/* out = the same polynomial written with a higher degree. */
PHF_API PHF_WARN_UNUSED phf_status phf_bpoly_elevate(const phf_bpoly *a, int degree, phf_bpoly *out);

/* out = dp/dt (degree - 1; the derivative of a constant is 0 of degree 0);
 * degree -1 for a NULL p or a degree out of range. */
PHF_API void phf_bpoly_deriv(const phf_bpoly *p, phf_bpoly *out);

/* out = p restricted to [t0, t1], reparametrised to [0, 1], for
 * 0 <= t0 <= t1 <= 1 (t0 = t1: the constant p(t0)); degree -1 for any
 * other interval (NaN included), a NULL p or a degree out of range. */
PHF_API void phf_bpoly_restrict(const phf_bpoly *p, phf_real t0, phf_real t1, phf_bpoly *out);

/* Result of phf_bpoly_max. */
typedef struct phf_bpoly_max_result {
    phf_real upper;       /* certified: p(t) <= upper for every t in [0, 1], rounding included */
    phf_real attained;    /* p(t_attained) as computed (from above, within the subdivision's
                           * rounding bound): max p >= attained up to that rounding */
    phf_real t_attained;
    int pieces;           /* sub-intervals examined (work done) */
    int resolved;         /* 1: upper - attained <= tol; 0: work limit hit first */
} phf_bpoly_max_result;

/* Max of p over [0, 1] by branch and bound on Bernstein coefficients.
 * Stops when upper - attained <= tol, or after max_pieces sub-intervals
 * (bounded work; upper stays certified either way).  An early exit: when
 * `threshold` is finite and the bound shows p <= threshold everywhere, or a
 * point with p > threshold is found, the search stops (answering a sign
 * question needs no more; a NaN or infinite threshold is none).
 * PHF_E_NULL; PHF_E_BAD_ARG for a degree out of range or max_pieces < 1;
 * PHF_E_NONFINITE for a NaN or infinite tol or coefficient; PHF_E_BAD_ARG
 * for tol < 0. */
PHF_API PHF_WARN_UNUSED phf_status phf_bpoly_max(const phf_bpoly *p, phf_real tol, phf_real threshold,
                                                 int max_pieces, phf_bpoly_max_result *out);

#ifdef __cplusplus
}
#endif
#endif /* PHF_BERNSTEIN_H */
