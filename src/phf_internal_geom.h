/* phf_internal_geom.h -- threat-map tests for callers that validated the
 * map once (phf_plan validates the scenario's map up front; a fitness
 * function then calls these thousands of times): the public functions
 * re-validate the whole map on every call.  Not exported, not part of the
 * API.  Every other argument is still checked. */
#ifndef PHF_INTERNAL_GEOM_H
#define PHF_INTERNAL_GEOM_H

#include "phf/phf_geom.h"

/* 1 when phf_bezier_clearance(map, ctrl, n_ctrl, r, max_depth) and
 * phf_bezier_in_area(map, ctrl, n_ctrl, margin, max_depth) would both say
 * CLEAR (the same verdicts: a certified screen), 0 otherwise, also for bad
 * arguments.  map must have passed phf_threat_map_validate.  Cheaper than
 * the two calls: no witness is measured against the rectangles the control
 * points' box dismisses, and it stops at the first sign that the curve is
 * not proven clear; its searches measure each subdivision point once and
 * skip the separation bound where it cannot decide (the same pieces and
 * the same decisions as phf_bezier_clearance's).  Exactly the same points
 * down to depth 36 / n_ctrl (the halves kept whole; the planner's depth 6
 * for a quintic); deeper, a subdivision point may round differently
 * (~1e-16 of the curve's extent, far inside the 1e-12 allowance), so a
 * verdict could differ only for a distance within rounding of r.  Both
 * stay certified. */
int phf_bezier_surely_clear(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                            phf_real margin, int max_depth);

/* The planner's clearance term for one curve: the screen, then the graded
 * violation of what it could not prove.  *clear = 1 exactly when
 * phf_bezier_surely_clear(map, ctrl, n_ctrl, r, margin, max_depth) would
 * say 1; then *out is all zero.  Otherwise *out is phf_bezier_violation
 * (inscribed polyline of n_chords chords, vertices at t_j = j / n_chords)
 * with one deliberate change: a rectangle the certified test proves at
 * least r from the curve adds nothing, although a chord (the curve's
 * inscribed polyline cuts corners) could come closer to it than the curve
 * does, and the area term is 0 when phf_bezier_in_area proves the curve
 * inside with margin.  "Proved" means: the control points' box is far
 * enough (box bound minus rounding allowance >= r), or neither end point is
 * within r and the branch and bound of phf_bezier_clearance at max_depth
 * says CLEAR for that rectangle alone, the searches of the rectangles in
 * index order sharing one PHF_GEOM_MAX_PIECES budget (never reached at the
 * planner's depth 6: 127 pieces a rectangle).  The rest is measured only
 * where it can add: runs of chords whose arc box (grown by the curve's
 * bend) is >= r from a rectangle and inside the area are skipped, so the
 * vertices and chords computed are those near a threat.  map must have
 * passed phf_threat_map_validate.
 * reg (NULL: none) is a region the caller prepared for many curves: when
 * the control points lie in its box, only its rectangles are considered
 * and, if in_area, the area test is skipped.  It must leave out only
 * rectangles farther from its box than the box test needs, and say
 * in_area only when the box is inside the area with margin beyond the
 * rounding allowance (phf_leg_screen_build_curves makes such regions);
 * then the results are the same as with NULL, for less work. */
typedef struct phf_curve_region {
    phf_vec2 lo, hi;      /* the box, km */
    const short *near;    /* the rectangles that may matter, ascending */
    int n_near;
    int in_area;          /* 1: the box lies inside the area with margin */
} phf_curve_region;

PHF_WARN_UNUSED phf_status phf_bezier_screened_violation(const phf_threat_map *map, const phf_vec2 *ctrl,
                                                         int n_ctrl, phf_real r, phf_real margin, int max_depth,
                                                         int n_chords, const phf_curve_region *reg, int *clear,
                                                         phf_violation *out);

/* phf_bezier_violation and phf_polyline_violation (same results) for a map
 * that passed phf_threat_map_validate; map must not be NULL. */
phf_status phf_bezier_violation_trusted(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                                        phf_real margin, int n_chords, phf_violation *out);
phf_status phf_polyline_violation_trusted(const phf_threat_map *map, const phf_vec2 *pts, int n_pts, phf_real r,
                                          phf_real margin, phf_violation *out);

#endif
