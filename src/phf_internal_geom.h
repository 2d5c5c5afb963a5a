/* phf_internal_geom.h -- threat-map tests for callers that validated the
 * map once (phf_plan validates the scenario's map up front; a fitness
 * function then calls these thousands of times): the public functions
 * re-validate the whole map on every call.  Not exported, not part of the
 * API.  Every other argument is still checked. */
#ifndef PHF_INTERNAL_GEOM_H
#define PHF_INTERNAL_GEOM_H

#include "phf/phf_geom.h"

/* ---- Boxes, gaps and clipping shared by phf_geom.c and phf_screen.c ------
 * One piece of code each, so that the screens of phf_screen.c decide with
 * the very operations of phf_geom.c's own tests (the same bits: their
 * claims to give phf_geom.h's answers rest on it). */

/* An axis-aligned box, km. */
typedef struct phf_box { phf_real x0, y0, x1, y1; } phf_box;

/* The bounding box of a and b (min and max are exact: either order gives
 * the same bits). */
static inline phf_box phf_box_of_2(phf_vec2 a, phf_vec2 b)
{
    phf_box r;
    r.x0 = phf_min(a.x, b.x); r.x1 = phf_max(a.x, b.x);
    r.y0 = phf_min(a.y, b.y); r.y1 = phf_max(a.y, b.y);
    return r;
}

/* How far v lies outside [lo, hi] (0 inside). */
static inline phf_real phf_outside_gap(phf_real v, phf_real lo, phf_real hi)
{
    return v < lo ? lo - v : (v > hi ? v - hi : PHF_R(0.0));
}

/* The gaps between the box and the rectangle along x and along y, >= 0
 * (0 where their ranges overlap): their distance is sqrt(gx^2 + gy^2). */
static inline phf_vec2 phf_box_rect_gaps(const phf_box *b, const phf_rect *r)
{
    return phf_v2(phf_max(phf_max(r->xmin - b->x1, b->x0 - r->xmax), PHF_R(0.0)),
                  phf_max(phf_max(r->ymin - b->y1, b->y0 - r->ymax), PHF_R(0.0)));
}

/* The closed disc of radius R about c meets the box. */
static inline int phf_disc_meets_box(phf_vec2 c, phf_real R, const phf_box *b)
{
    phf_real gx = phf_outside_gap(c.x, b->x0, b->x1), gy = phf_outside_gap(c.y, b->y0, b->y1);
    return gx * gx + gy * gy <= R * R;
}

/* min(x - x0, x1 - x, y - y0, y1 - y): the signed distance of p to the
 * nearest side line of the box [x0, x1] x [y0, y1]. */
static inline phf_real phf_box_slack(phf_vec2 p, phf_real x0, phf_real y0, phf_real x1, phf_real y1)
{
    return phf_min(phf_min(p.x - x0, x1 - p.x), phf_min(p.y - y0, y1 - p.y));
}

/* phf_point_area_slack without the checks. */
static inline phf_real phf_area_slack(const phf_threat_map *map, phf_vec2 p)
{
    return phf_box_slack(p, map->area[0], map->area[1], map->area[2], map->area[3]);
}

/* The least area slack of any point of the box: that of its sides (the
 * slack is concave and its operations monotone). */
static inline phf_real phf_box_area_slack(const phf_threat_map *map, const phf_box *b)
{
    return phf_min(phf_min(b->x0 - map->area[0], map->area[2] - b->x1),
                   phf_min(b->y0 - map->area[1], map->area[3] - b->y1));
}

/* Liang-Barsky: 1 when the segment a-b meets the closed box [x0, x1] x
 * [y0, y1], with *t_in the parameter where it enters; 0 when it misses. */
static inline int phf_segment_meets_box(phf_vec2 a, phf_vec2 b, phf_real x0, phf_real y0, phf_real x1,
                                        phf_real y1, phf_real *t_in)
{
    phf_real lo = PHF_R(0.0), hi = PHF_R(1.0), o[2], d[2], mn[2], mx[2];
    int k;
    o[0] = a.x; o[1] = a.y; d[0] = b.x - a.x; d[1] = b.y - a.y;
    mn[0] = x0; mn[1] = y0; mx[0] = x1; mx[1] = y1;
    for (k = 0; k < 2; ++k) {
        if (!(d[k] > PHF_R(0.0)) && !(d[k] < PHF_R(0.0))) {
            if (o[k] < mn[k] || o[k] > mx[k]) return 0;
        } else {
            phf_real t1 = (mn[k] - o[k]) / d[k], t2 = (mx[k] - o[k]) / d[k];
            if (t1 > t2) { phf_real s = t1; t1 = t2; t2 = s; }
            lo = phf_max(lo, t1);
            hi = phf_min(hi, t2);
            if (lo > hi) return 0;
        }
    }
    *t_in = lo;
    return 1;
}

/* Distance from the box to the rectangle. */
static inline phf_real phf_box_rect_dist(const phf_box *b, const phf_rect *r)
{
    phf_vec2 g = phf_box_rect_gaps(b, r);
    return phf_sqrt(g.x * g.x + g.y * g.y);
}

/* ---- Shared by the module's files: phf_geom.c, phf_geom_curve.c,
 * phf_geom_radar.c ---------------------------------------------------------- */

/* A check's record before any measure: CLEAR, lower = upper = value. */
static inline void phf_curve_check_init(phf_curve_check *out, phf_real value)
{
    out->verdict = PHF_VERDICT_CLEAR;
    out->lower = value;
    out->upper = value;
    out->rect = -1;
    out->t = PHF_R(0.0);
    out->pieces = 0;
}

/* The numbers of a violation: finite, r >= 0. */
static inline phf_status phf_geom_check_viol_nums(phf_real r, phf_real margin)
{
    if (!phf_isfinite(r) || !phf_isfinite(margin)) return PHF_E_NONFINITE;
    if (r < PHF_R(0.0)) return PHF_E_BAD_ARG;
    return PHF_OK;
}

/* Signed distance from p to the rectangle: the depth inside is negative
 * (phf_geom.c). */
phf_real phf_point_rect_sdist(phf_vec2 p, const phf_rect *r);

/* The least signed distance of the segment a-b to the rectangle (the
 * segment's exact measure); *t_out its parameter (phf_geom.c). */
phf_real phf_geom_segment_rect_sdist(phf_vec2 a, phf_vec2 b, const phf_rect *r, phf_real *t_out);

/* One radar: PHF_E_NULL, PHF_E_NONFINITE, PHF_E_BAD_ARG (radius <= 0)
 * (phf_geom_radar.c, beside its busiest caller). */
phf_status phf_geom_check_radar(const phf_radar *r);

/* n points (n_min <= n <= n_max), all finite. */
phf_status phf_geom_check_points(const phf_vec2 *p, int n, int n_min, int n_max);

/* A curve's control points: 2 .. PHF_GEOM_MAX_BEZIER_POINTS of them, finite. */
phf_status phf_geom_check_ctrl(const phf_vec2 *ctrl, int n_ctrl);

/* The bounding box of p[0..n-1], n >= 1. */
phf_box phf_geom_points_box(const phf_vec2 *p, int n);

/* ---- The planner's screens ------------------------------------------------ */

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
