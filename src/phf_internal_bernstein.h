/* phf_internal_bernstein.h -- de Casteljau's algorithm, once for every
 * module that evaluates or subdivides a polynomial or a curve in Bernstein
 * form (phf_bernstein.c, phf_ph.c, phf_geom.c); not exported, not part of
 * the API.  Every level is b_i <- (1 - t) b_i + t b_(i+1), in that order
 * of operations, so each caller keeps the bits it had with its own copy.
 * (phf_plan_sample.c's bern_split interpolates as b_i + t (b_(i+1) - b_i)
 * and phf_geom.c's bez_halve takes midpoints (b_i + b_(i+1)) / 2: they
 * round differently, so they stay apart.)
 *
 * In place, on the caller's copy: it sizes the copy for its own degrees
 * (a buffer here would be sized for the largest, on every caller's stack),
 * and the compiler unrolls the small constant degrees of the PH code. */
#ifndef PHF_INTERNAL_BERNSTEIN_H
#define PHF_INTERNAL_BERNSTEIN_H

#include "phf/phf_math.h"
#include "phf/phf_geom.h"

/* The degree-n polynomial b[0..n] (n >= 0) at t, in place: b becomes its
 * coefficients over [t, 1], or with keep_left those over [0, t]; other,
 * when not NULL (and not b), gets the other part's.  Returns the value at
 * t.  Level k of the triangle overwrites b[0..n-k] from the front (keep
 * the right part: b[0] is each level's first point) or b[k..n] from the
 * back (keep the left part: b[n] is each level's last); the same products
 * either way. */
static inline phf_real phf_bern_casteljau(phf_real *b, int n, phf_real t, int keep_left, phf_real *other)
{
    phf_real s = PHF_R(1.0) - t;
    int i, k;
    if (keep_left) {
        if (other) other[n] = b[n];
        for (k = 1; k <= n; ++k) {
            for (i = n; i >= k; --i) b[i] = s * b[i - 1] + t * b[i];
            if (other) other[n - k] = b[n];
        }
        return b[n];
    }
    if (other) other[0] = b[0];
    for (k = 1; k <= n; ++k) {
        for (i = 0; i <= n - k; ++i) b[i] = s * b[i] + t * b[i + 1];
        if (other) other[k] = b[0];
    }
    return b[0];
}

/* The curve of the n control points w[0..n-1] (n >= 1) at t, in place: w
 * becomes the control points of its part over [t, 1] (w[0] the point at
 * t) and left, when not NULL (and not w), gets those over [0, t]; deriv,
 * when not NULL and n >= 2, gets the derivative at t (n - 1 times the
 * difference of the last level's two points).  Returns the point at t. */
static inline phf_vec2 phf_bezier_casteljau(phf_vec2 *w, int n, phf_real t, phf_vec2 *left, phf_vec2 *deriv)
{
    phf_real s = PHF_R(1.0) - t;
    int i, k;
    if (left) left[0] = w[0];
    for (k = 1; k < n; ++k) {
        if (deriv && k == n - 1) *deriv = phf_v2_scale(phf_v2_sub(w[1], w[0]), (phf_real)(n - 1));
        for (i = 0; i < n - k; ++i) w[i] = phf_v2(s * w[i].x + t * w[i + 1].x, s * w[i].y + t * w[i + 1].y);
        if (left) left[k] = w[0];
    }
    return w[0];
}

/* The point at t of the curve of the n control points p[0..n-1] (1 <= n
 * <= PHF_GEOM_MAX_BEZIER_POINTS; p is left alone) and, when deriv is not
 * NULL and n >= 2, its derivative there (phf_bernstein.c). */
phf_vec2 phf_bezier_eval(const phf_vec2 *p, int n, phf_real t, phf_vec2 *deriv);

/* The control points out[0..n-1] of the piece of that curve over [t0, t1],
 * 0 <= t0 < t1 <= 1: split at t1, then the left part at t0 / t1
 * (phf_bernstein.c). */
void phf_bezier_restrict(const phf_vec2 *p, int n, phf_real t0, phf_real t1, phf_vec2 *out);

#endif /* PHF_INTERNAL_BERNSTEIN_H */
