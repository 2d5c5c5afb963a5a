/*
 * phf_ph.h -- planar quintic Pythagorean-hodograph (PH) curves: C1 Hermite
 * interpolation, exact arc length, curvature, bending energy and a
 * certified curvature bound.
 *
 * Complex form (Farouki & Neff, "Hermite interpolation by Pythagorean
 * hodograph quintics", Math. Comp. 64, 1995): a complex number is stored as
 * a phf_vec2 (x = real part, y = imaginary part).  The preimage
 *
 *     w(t) = w0 (1-t)^2 + 2 w1 (1-t) t + w2 t^2,          t in [0, 1]
 *
 * defines the hodograph r'(t) = w(t)^2, so that the parametric speed
 * |r'(t)| = sigma(t) = |w(t)|^2 is a polynomial (degree 4) and the arc
 * length s(t) = integral of sigma a polynomial (degree 5).  The curve itself
 * is a quintic Bezier curve with six control points.
 *
 * Units: positions and control points in km (world frame, x east, y north,
 * unless the caller uses another frame consistently); t is dimensionless;
 * r'(t) and sigma(t) in km (per unit parameter); r''(t) in km; w in
 * sqrt(km); curvature kappa in 1/km (positive: turning left, i.e.
 * counter-clockwise); dkappa/ds in 1/km^2; headings in rad from +x,
 * counter-clockwise, in (-pi, pi]; bending energy integral of kappa^2 ds in
 * 1/km; total turning integral of |kappa| ds in rad.
 *
 * Everything here works on caller-owned structs, allocates nothing and does
 * a bounded amount of work per call.
 */
#ifndef PHF_PH_H
#define PHF_PH_H

#include <stddef.h>
#include "phf_config.h"
#include "phf_status.h"
#include "phf_math.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One quintic PH segment.  Fill it with phf_ph5_hermite() or
 * phf_ph5_from_preimage(); the fields are derived from w and must stay
 * consistent, so treat the struct as read-only.  Every function below that
 * takes a segment checks that all its numbers are finite (PHF_E_NONFINITE);
 * their consistency with w is trusted, not checked. */
typedef struct phf_ph5 {
    phf_vec2 p[6];      /* Bezier control points, km: r(0) = p[0], r(1) = p[5] */
    phf_vec2 w[3];      /* preimage Bernstein coefficients (complex), sqrt(km) */
    phf_real sigma[5];  /* sigma(t) = |r'(t)| as degree-4 Bernstein coefficients, km */
    phf_real s[6];      /* s(t) = arc length from t = 0, degree-5 Bernstein coefficients, km;
                           s[0] = 0, s[5] = length */
    phf_real knum[3];   /* N(t) = Im(conj(w) w') = u v' - v u' (w = u + i v; Farouki's
                           curvature numerator) as degree-2 Bernstein coefficients, km:
                           kappa(t) = 2 N(t) / sigma(t)^2.  N is this polynomial in every
                           formula of this header, src/phf_ph*.c and src/phf_plan_sample.c;
                           the polynomial phf_verify.h builds is 2 N. */
    phf_real length;    /* total arc length, km (= s[5]) */
} phf_ph5;

/* Everything phf_ph5_eval() knows at one parameter value. */
typedef struct phf_ph5_point {
    phf_real t;         /* parameter, [0, 1] */
    phf_real s;         /* arc length from the segment start, km */
    phf_vec2 pos;       /* r(t), km */
    phf_vec2 d1;        /* r'(t), km per unit parameter */
    phf_vec2 d2;        /* r''(t), km per unit parameter^2 */
    phf_vec2 tangent;   /* r'/|r'|, unit; where sigma = 0 the limit direction, that of w'^2 */
    phf_real heading;   /* direction of tangent, rad in (-pi, pi] */
    phf_real sigma;     /* |r'(t)|, km per unit parameter */
    phf_real kappa;     /* signed curvature 2 N / sigma^2, 1/km (0 where sigma = 0: a cusp,
                           where it is really unbounded) */
    phf_real dkappa_ds; /* d kappa / d s, 1/km^2 (0 where sigma = 0) */
} phf_ph5_point;

/* The part of a phf_ph5_point a fitness function samples (see
 * phf_ph5_eval_frame): no arc length, no heading, so no atan2. */
typedef struct phf_ph5_frame {
    phf_vec2 pos;       /* r(t), km */
    phf_vec2 tangent;   /* r'/|r'|, unit */
    phf_real sigma;     /* |r'(t)|, km per unit parameter */
    phf_real kappa;     /* signed curvature, 1/km */
    phf_real dkappa_ds; /* d kappa / d s, 1/km^2 */
} phf_ph5_frame;

/* Result of phf_ph5_max_curvature(): value <= max |kappa| <= bound. */
typedef struct phf_ph5_kmax {
    phf_real bound;     /* certified upper bound of |kappa| over t in [0, 1], 1/km */
    phf_real value;     /* |kappa(t_at)|, attained, 1/km */
    phf_real t_at;      /* parameter where value is attained, [0, 1] */
    int intervals;      /* subintervals examined (work done) */
} phf_ph5_kmax;

/* Layout queries for bindings. */
PHF_API size_t phf_sizeof_ph5(void);
PHF_API size_t phf_sizeof_ph5_point(void);
PHF_API size_t phf_sizeof_ph5_kmax(void);

/* ---- Construction --------------------------------------------------------- */

/* The segment starting at p0 (km) with preimage coefficients w0, w1, w2
 * (complex, sqrt(km)).  PHF_E_NULL, PHF_E_NONFINITE; PHF_E_DEGENERATE when
 * w0, w1 and w2 are all zero (a point, not a curve). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_from_preimage(phf_vec2 p0, phf_vec2 w0, phf_vec2 w1, phf_vec2 w2, phf_ph5 *out);

/* The four C1 Hermite interpolants: r(0) = p0, r(1) = p1 (km),
 * r'(0) = m0 (cos theta0, sin theta0), r'(1) = m1 (cos theta1, sin theta1)
 * (theta rad from +x CCW; m > 0 the tangent modulus |r'|, km per unit
 * parameter).  w0 = sqrt(d0) and the sign of w2 = +-sqrt(d1) (principal
 * complex square roots), then w1 = (-3 (w0 + w2) +- sqrt(120 (p1 - p0)
 * - 15 (d0 + d1) + 10 w0 w2)) / 4.  out[0..3] are, in this fixed order:
 * (w2 +, root +), (w2 +, root -), (w2 -, root +), (w2 -, root -).
 * PHF_E_NULL, PHF_E_NONFINITE (any input NaN/Inf), PHF_E_BAD_ARG (m0 or
 * m1 <= 0), PHF_E_DEGENERATE (|p1 - p0| <= 1e-12 max(1, |p0|, |p1|) km). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_hermite_candidates(phf_vec2 p0, phf_real theta0, phf_real m0,
                           phf_vec2 p1, phf_real theta1, phf_real m1,
                           phf_ph5 out[4]);

/* The "good" one of the four interpolants above: the least total turning
 * integral |kappa| ds (the absolute rotation number of Farouki & Neff,
 * times 2 pi).  Net tangent rotation is not used: it is fixed by the end
 * headings up to multiples of 2 pi, so it cannot tell apart an S-bend
 * from a smooth arc, while the total turning also penalises every wiggle
 * and loop.  Candidates whose turning agrees within 1e-9 relative (plus
 * 1e-12 rad) are tied; ties go to the least bending energy (same
 * relative tie rule), then to the first in the fixed order above.  A
 * candidate whose turning or energy is unknown (a cusp: PHF_E_DEGENERATE
 * from the functions below) counts as +inf and ties only with another
 * unknown one.  Only the winner is built (the others' turning comes from
 * their preimage, same bits), and a candidate whose turning floor (twice
 * the distance of arg(conj(w0) w2) to the nearest multiple of 2 pi, with
 * a rounding margin) exceeds the least turning by more than the tie
 * tolerance is not even measured: it can neither win nor tie, so the
 * choice is that of the rule above, bit for bit.  Same inputs and statuses as
 * phf_ph5_hermite_candidates(). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_hermite(phf_vec2 p0, phf_real theta0, phf_real m0,
                phf_vec2 p1, phf_real theta1, phf_real m1, phf_ph5 *out);

/* ---- Evaluation ----------------------------------------------------------- */

/* Point, derivatives, tangent, heading, curvature and its rate at t in
 * [0, 1].  PHF_E_NULL, PHF_E_NONFINITE, PHF_E_BAD_ARG (t outside [0, 1]). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_eval(const phf_ph5 *seg, phf_real t, phf_ph5_point *out);

/* The same values as phf_ph5_eval() for pos, tangent, sigma, kappa and
 * dkappa_ds, bit for bit, without the rest (no arc length, no atan2: for
 * inner loops); t in [0, 1].  The same checks and statuses as
 * phf_ph5_eval(). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_eval_frame(const phf_ph5 *seg, phf_real t, phf_ph5_frame *out);

/* Only r(t), km (de Casteljau on the control points); t in [0, 1].  The
 * same checks and statuses as phf_ph5_eval(). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_position(const phf_ph5 *seg, phf_real t, phf_vec2 *pos);

/* Arc length s(t) from t = 0, km, exact (closed form); t in [0, 1]. */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_arc_length(const phf_ph5 *seg, phf_real t, phf_real *s);

/* The parameter t in [0, 1] where the arc length from t = 0 is s (km,
 * 0 <= s <= length): Newton on the closed form s(t), safeguarded by
 * bisection, to |dt| <= 1e-12 or |s(t) - s| <= 1e-12 length, at most 100
 * iterations.  PHF_E_BAD_ARG for s outside [0, length] (a relative slack of
 * 1e-12 length is clamped); PHF_E_DEGENERATE for a zero-length segment;
 * PHF_E_NO_CONVERGENCE (best t still written) if 100 iterations did not
 * reach either tolerance (not seen in tests: bisection alone would). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_param_at_length(const phf_ph5 *seg, phf_real s, phf_real *t);

/* Sampling helper: phf_ph5_eval() at the point at arc length s (km) from
 * the segment start; same ranges and statuses as phf_ph5_param_at_length(). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_eval_at_length(const phf_ph5 *seg, phf_real s, phf_ph5_point *out);

/* ---- Integrals and bounds ------------------------------------------------- */

/* Total turning integral |kappa| ds, rad, exact up to rounding: the tangent
 * angle is 2 arg w(t); split [0, 1] at the real roots of N(t) (where kappa
 * changes sign) and add the exact change of arg w on each piece: one
 * atan2 of conj(w(ta)) w(tb), its branch (the change may exceed pi, never
 * 2 pi) fixed by the sign of N there; the last piece's from arg(conj(w0)
 * w2) minus the others'.  Where that cannot decide (N or a change within
 * rounding of 0: double roots, real data, end zeros of w), w is factored
 * into two lines and each piece's branch fixed by their octants.  A segment whose w vanishes
 * at an exactly real point of [0, 1] (a cusp), found as a near-double
 * root of N with a computed zero of w within 1e-9 (relative) of [0, 1],
 * gives PHF_E_DEGENERATE; a zero of w farther off is a tiny loop and adds
 * about 2 pi.  Known limit: where w's two zeros are nearly equal and near
 * [0, 1] (a tiny double loop), double precision places them only to about
 * eps / |z1 - z2| and rounds N to eps |w|^2, so the turning can come out
 * wrong by 2 pi or 4 pi (a review found it for pairs up to ~1e-6 off the
 * axis), and some such cusps are not refused; phf_ph5_hermite may then
 * pick such a loop.  Such curves have |kappa| far beyond any bound a
 * planner uses (the certified checks refuse them). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_total_turning(const phf_ph5 *seg, phf_real *turning);

/* Bending energy integral kappa^2 ds = 4 integral N^2 / sigma^3 dt, 1/km.
 * First in closed form: with w = a (t - z1)(t - z2) the density is a
 * rational function with triple poles at z1, z2 and their conjugates;
 * its partial fractions (coefficients in the reciprocal distances of the
 * zeros only) integrate to rational terms, two atan2 and one logarithm;
 * the pair of poles of a zero x + i y near the real axis outside [0, 1]
 * (where those terms cancel, ~ 1/y^3 against a part ~ y^2 / d^5) instead
 * by its principal part in powers of P = |t - z|^2, exact by arithmetic
 * modulo P^3 (no division by y), integrated with a one-signed series in
 * y^2 / (t - x)^2 <= 0.01 (its logarithm joined with the other pair's).
 * Its error bound (16 ulp of the sum of the moduli its terms are made of,
 * plus the sensitivity to the zeros' rounding, which for nearly double
 * zeros is ~ ulp / |z1 - z2|) is used as *err, and the
 * closed form is returned when that bound is <= min(rtol, 1e-7) (E +
 * 1e-8 / length) (measured error below 1e-7 relative wherever tested,
 * at most 2.1e-8 on nearly straight segments, tests/test_ph.c).  Where it
 * still cancels (nearly equal zeros, nearly straight curves, a zero very
 * near the axis too close to the other zero's own cancellation), or does
 * not apply (w linear, a real zero), the adaptive quadrature:
 * the integrand's poles are the complex zeros z of w (where sharp
 * curvature peaks sit), known in closed form; [0, 1] is first cut into
 * panels graded geometrically (ratio 3) towards each zero near [0, 1]:
 * about x +- 3^k |y| for x inside, from the nearer end p inwards by 3^k
 * |z - p| for x outside (the peak of a zero just past an end sits at the
 * end), the finest of width down to 1e-9, so that no pole lies inside
 * the Bernstein ellipse of ratio 2 + sqrt(3) of any panel.  Then adaptive
 * Gauss-Kronrod (7, 15), halving the panel of largest estimate, at most
 * 128 panels, until the sum of the estimates is <= rtol (E + 1e-8 /
 * length) (rtol in [1e-14, 1e-2]; the floor is the energy of a curvature
 * 1e-4 / length over the whole segment, it ends the work on straight
 * lines).  The density comes from w and N expanded about the nearest of
 * 0, 1 and the real parts of the zeros inside (0, 1) (there w, w' in
 * compensated arithmetic), so that near a zero of w, where |w| is tiny,
 * it keeps the data's relative accuracy; a panel's estimate is |K15 -
 * G7| plus a first-order estimate of its rounding (4 eps of the
 * majorants of w and N at the panel's far end, amplified through N^2 /
 * sigma^3, plus 16 eps of K15; eps = 2^-52).  The returned value is the K15 sum
 * (tested: against adaptive Simpson to 1e-9, against the closed form of
 * a planted peak of width 1e-4 to 1e-9, the two methods against each
 * other on 6000 random segments of awkward kinds, and against mpmath on
 * nearly double zeros 1e-9 .. 1e-2 from the axis, where *err covers the
 * true error at rtol 1e-5 .. 1e-13).  *err (may be NULL) receives the
 * estimate, 1/km.  PHF_E_NO_CONVERGENCE (with the best estimate in
 * *energy and *err) if 128 panels did not reach the tolerance, if the
 * rounding alone exceeds it (near a cusp), or, with *err = +inf, if a
 * zero lies within 1e-9 of [0, 1] or is not resolved by double precision
 * to a quarter of its distance from it (nearly double zeros, ~ 1e-8 from
 * the axis, whose pair is not one peak either); PHF_E_DEGENERATE if sigma
 * vanishes at a quadrature node. */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_bending_energy(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err);

/* Working memory of that quadrature (panels, their K15 values and error
 * estimates, the graded breakpoints: up to 20 a side of 2 zeros, and a
 * copy of the segment scaled by a power of two where its preimage is far
 * from unit size; 5.0 KB).  phf_ph5_bending_energy keeps it on the stack; the
 * planner passes one from its workspace instead (src/phf_internal_ph.h),
 * so that its fitness evaluation stays within a small stack. */
#define PHF_PH5_ENERGY_PANELS 128
typedef struct phf_ph5_energy_scratch {
    phf_real lo[PHF_PH5_ENERGY_PANELS], hi[PHF_PH5_ENERGY_PANELS];   /* panel ends, parameter */
    phf_real val[PHF_PH5_ENERGY_PANELS], er[PHF_PH5_ENERGY_PANELS];  /* K15 and |K15 - G7|, 1/km */
    phf_real bp[80];                                                 /* graded breakpoints */
    phf_ph5 scaled;   /* the segment scaled near unit size, where it is far from it */
} phf_ph5_energy_scratch;

/* Certified maximum of |kappa| over t in [0, 1].  Branch and bound on
 * the Bernstein forms of N (degree 2) and sigma (degree 4): on a
 * subinterval, |kappa| <= 2 max|N_i| / (min sigma_j)^2 (convex hull
 * property, with a margin for rounding), and the values at the interval
 * ends (exact, the end coefficients) give attained values.  Intervals are
 * halved (de Casteljau, depth-first, depth <= 48; a pending half is
 * recomputed from the root, so only the current path is stored) until every one is
 * either pruned (its bound <= best attained value (1 + rtol) + rtol /
 * length) or at the maximum depth.  On PHF_OK:
 *     out->value <= max |kappa| <= out->bound
 *     out->bound <= out->value (1 + rtol) + rtol / length.
 * rtol in [1e-12, 1].  PHF_E_NO_CONVERGENCE (bound and value still valid,
 * bound possibly +inf) if the maximum depth or 4096 subintervals were
 * reached first, or if the rounding margins (about 1.5e-14 max |w_i|^2 on
 * sigma) alone exceed rtol on a subinterval: sigma has a zero (a cusp) or
 * nearly (min sigma / max sigma below ~3e-8 for rtol = 1e-6). */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_max_curvature(const phf_ph5 *seg, phf_real rtol, phf_ph5_kmax *out);

/* ---- Subdivision ---------------------------------------------------------- */

/* de Casteljau split of a quintic Bezier curve at t in (0, 1): left[] is
 * the part over [0, t], right[] over [t, 1], both reparametrised to
 * [0, 1]; left[5] = right[0] = r(t).  in, left and right may not overlap. */
PHF_API PHF_WARN_UNUSED phf_status
phf_bezier5_split(const phf_vec2 in[6], phf_real t, phf_vec2 left[6], phf_vec2 right[6]);

/* The same split of a whole PH segment: both halves are PH segments again
 * (w restricted and scaled by sqrt(t), sqrt(1 - t)).  t in (0, 1);
 * left or right may be NULL; neither may alias seg. */
PHF_API PHF_WARN_UNUSED phf_status
phf_ph5_split(const phf_ph5 *seg, phf_real t, phf_ph5 *left, phf_ph5 *right);

#ifdef __cplusplus
}
#endif
#endif /* PHF_PH_H */
