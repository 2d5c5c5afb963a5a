/*
 * phf_internal_ph.h -- PH helpers shared inside the library (not exported):
 * the bending energy and the Hermite choice with the quadrature's working
 * memory supplied by the caller (a workspace), so that none of it is on
 * the stack.  Same results, bit for bit, as phf_ph5_bending_energy and
 * phf_ph5_hermite (phf_ph.h), which call them with a stack copy.
 */
#ifndef PHF_INTERNAL_PH_H
#define PHF_INTERNAL_PH_H

#include "phf/phf_ph.h"
#include "phf_internal_bernstein.h"

/* The power of two c (exact) by which a preimage w is scaled to unit size:
 * c = 1 when the largest |component| m of w[0..2] lies in [1 / big, big]
 * (big a power of two, 2 .. 2^64), or is 0, Inf or NaN; else m c lies in
 * [1 / big, big] too: for big = 2^64 in (1, 2^64] or [2^-64, 1), for a
 * smaller big in [1, 2), the same c w for w at every scale 2^k outside
 * the window.  The curve then scales by c^2, its curvature by 1 / c^2.
 * c is at most 2^960 (m below 2^-1024, a subnormal preimage, stays below
 * the window) and at least 2^-1023.  The bending energy (src/phf_ph_energy.c,
 * big 2^64) and phf_verify (src/phf_verify.c, 2^8) use it. */
phf_real phf_ph_unit_scale(const phf_vec2 w[3], phf_real big);

/* phf_ph5_bending_energy with *scratch as its working memory (not NULL). */
PHF_WARN_UNUSED phf_status phf_ph5_bending_energy_ws(const phf_ph5 *seg, phf_real rtol, phf_real *energy,
                                                     phf_real *err, phf_ph5_energy_scratch *scratch);

/* The two methods behind it, for the tests.  The closed form (partial
 * fractions over the zeros of w, see src/phf_ph_energy_closed.c): *energy and *err, a
 * bound of its rounding error (16 ulp of the sum of its terms' moduli, 128
 * ulp of the majorant of a pair near the axis, plus the zeros' own
 * rounding, ~ ulp / |z1 - z2| for nearly double zeros; truthful where it
 * is below 1e-6 relative in the tests, tests/test_ph.c, and against
 * mpmath on nearly double zeros, where without that last term it was 2.8x
 * too small at 4.2e-7 and 10x at 4.9e-8, review 3); PHF_E_DEGENERATE
 * where it does not apply (w not quadratic, a zero of w on the real axis,
 * or much nearer it than [0, 1] without the series of energy_near_axis
 * applying, overflow).  The adaptive
 * Gauss-Kronrod quadrature: the contract of phf_ph5_bending_energy. */
PHF_WARN_UNUSED phf_status phf_ph5_bending_energy_closed(const phf_ph5 *seg, phf_real *energy, phf_real *err);
PHF_WARN_UNUSED phf_status phf_ph5_bending_energy_quad_ws(const phf_ph5 *seg, phf_real rtol, phf_real *energy,
                                                          phf_real *err, phf_ph5_energy_scratch *scratch);

/* The end data of a Hermite segment (phf_ph5_hermite) or a triarc
 * (phf_g2_triarc): PHF_E_NONFINITE unless every number is finite,
 * PHF_E_BAD_ARG unless both speeds m0, m1 are > 0, PHF_E_DEGENERATE when
 * the chord is not longer than 1e-12 max(1, |p0|, |p1|), else PHF_OK
 * (phf_ph.c). */
phf_status phf_ph5_ends_check(phf_vec2 p0, phf_real theta0, phf_real m0, phf_vec2 p1, phf_real theta1,
                              phf_real m1);

/* phf_ph5_hermite with *scratch (not NULL) for the bending energies of
 * tied candidates. */
PHF_WARN_UNUSED phf_status phf_ph5_hermite_ws(phf_vec2 p0, phf_real theta0, phf_real m0,
                                              phf_vec2 p1, phf_real theta1, phf_real m1, phf_ph5 *out,
                                              phf_ph5_energy_scratch *scratch);

/* A Hermite end, shared by the two segments that meet at a waypoint:
 * end[0] = d = m e^{i theta} (the tangent r'), end[1] its principal
 * square root (real part >= 0), from one sincos of theta / 2.  theta and m
 * as phf_ph5_hermite takes them (not checked here). */
void phf_ph5_hermite_end(phf_real theta, phf_real m, phf_vec2 end[2]);

/* phf_ph5_hermite_ws with the ends already made by phf_ph5_hermite_end
 * from (theta0, m0) and (theta1, m1) (still passed, for the checks): the
 * same status and, bit for bit, the same segment. */
PHF_WARN_UNUSED phf_status phf_ph5_hermite_ends_ws(phf_vec2 p0, phf_real theta0, phf_real m0,
                                                   const phf_vec2 end0[2], phf_vec2 p1, phf_real theta1,
                                                   phf_real m1, const phf_vec2 end1[2], phf_ph5 *out,
                                                   phf_ph5_energy_scratch *scratch);

/* phf_ph5_eval_frame without the position (pos set to 0), the tangent only
 * when with_tangent (else 0 except at a cusp), and without argument checks
 * (t in [0, 1], seg valid): for samples that need only sigma, kappa,
 * dkappa/ds and perhaps the tangent.  Same bits for those. */
void phf_ph5_frame_shape(const phf_ph5 *seg, phf_real t, int with_tangent, phf_ph5_frame *out);

/* ---- Shared by the module's files (phf_ph.c, phf_ph_eval.c,
 * phf_ph_energy.c, phf_ph_energy_closed.c, phf_ph_kmax.c) --------------- */

static inline int phf_v2_finite3(phf_vec2 a, phf_vec2 b, phf_vec2 c)
{
    return phf_v2_isfinite(a) && phf_v2_isfinite(b) && phf_v2_isfinite(c);
}

/* Value at t of the degree-n (n <= 5) Bernstein polynomial c[0..n]
 * (phf_ph.c, where the total turning's sign tests inline it). */
phf_real phf_ph5_bern_eval(const phf_real *c, int n, phf_real t);

/* Complex quadratic Bernstein polynomial w at t, and its derivative. */
static inline phf_vec2 phf_ph5_w_eval(const phf_vec2 w[3], phf_real t, phf_vec2 *dw)
{
    phf_real u = PHF_R(1.0) - t;
    phf_vec2 a = phf_v2_add(phf_v2_scale(w[0], u), phf_v2_scale(w[1], t));
    phf_vec2 b = phf_v2_add(phf_v2_scale(w[1], u), phf_v2_scale(w[2], t));
    if (dw) *dw = phf_v2_scale(phf_v2_sub(b, a), PHF_R(2.0));
    return phf_v2_add(phf_v2_scale(a, u), phf_v2_scale(b, t));
}

/* PHF_OK when every number of the segment is finite, else
 * PHF_E_NONFINITE (phf_ph_energy.c). */
phf_status phf_ph5_seg_check(const phf_ph5 *seg);

/* The preimage w = a t^2 + b t + c as two linear factors (phf_ph.c):
 * w = (a t - q)(q t - c) / q. */
void phf_ph5_w_factor(const phf_vec2 w[3], phf_vec2 *a, phf_vec2 *q, phf_vec2 *c);

/* The complex zeros of w, q / a and c / q where they exist; returns how
 * many (phf_ph.c). */
int phf_ph5_w_zeros(const phf_vec2 w[3], phf_vec2 z[2]);

/* dz[i], how far rounding may have moved the zeros z of w (a = w's
 * leading coefficient), for the quadrature's grading and the closed
 * form's bound (phf_ph_energy.c). */
void phf_ph5_zeros_moved(const phf_vec2 w[3], phf_vec2 a, const phf_vec2 z[2], phf_real dz[2]);

/* The closed form's error bound per unit of the moduli sum: 16 ulp.  4
 * sufficed over the 39 000 segments of the paper plans of poses 1 and 4
 * (the error at most 0.38 of it), but nearly linear preimages reached
 * 1.43 times it (4 of 396 000 random ones, found in review); 16 leave a
 * factor of 2.8 over the worst seen.  tests/test_ph.c checks it against
 * the quadrature, those preimages included. */
#define PHF_PH5_CLOSED_ERR PHF_R(16.0 * 2.220446049250313e-16)

/* The closed form is used only where its bound is within this relative
 * accuracy (and within rtol); elsewhere the quadrature.  1e-7: the
 * bound is truthful below 1e-6 (tests/test_ph.c), and 1e-9 sent 5 % more
 * of paper pose 1's segments to the quadrature for no gain at the
 * planner's rtol 1e-5. */
#define PHF_PH5_CLOSED_RTOL PHF_R(1e-7)

/* The closed form of the energy of the unit-scaled preimage w: 0 with *e
 * and *sa (the moduli sum its error bound is PHF_PH5_CLOSED_ERR of), -1
 * where it does not apply (phf_ph_energy_closed.c). */
int phf_ph5_energy_closed_best(const phf_vec2 w[3], phf_real tol, phf_real floor_e, phf_real *e, phf_real *sa);

#endif /* PHF_INTERNAL_PH_H */
