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
 * not proven clear. */
int phf_bezier_surely_clear(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                            phf_real margin, int max_depth);

/* phf_bezier_violation and phf_polyline_violation (same results) for a map
 * that passed phf_threat_map_validate; map must not be NULL. */
phf_status phf_bezier_violation_trusted(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                                        phf_real margin, int n_chords, phf_violation *out);
phf_status phf_polyline_violation_trusted(const phf_threat_map *map, const phf_vec2 *pts, int n_pts, phf_real r,
                                          phf_real margin, phf_violation *out);

#endif
