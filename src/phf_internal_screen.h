/* phf_internal_screen.h -- threat screens for straight legs, shared by the
 * graph (phf_candidates.c, phf_graph_build.c) and stage 1 (phf_plan.c), and
 * the per-leg rectangle lists of stage 2's curves; not part of the public
 * API.
 *
 * Every function here takes a map that its caller has already checked with
 * phf_threat_map_validate() (and finite points): they are called thousands
 * of times per plan on the same map, so they do not check it again.  Each
 * gives the same answer as the public phf_geom.h function it names, while
 * dismissing by bounding boxes (and, for stage 1's legs, the line through
 * a leg) the rectangles and radars that cannot change that answer.
 *
 * Units: km, radar cost 1/km^3.
 */
#ifndef PHF_INTERNAL_SCREEN_H
#define PHF_INTERNAL_SCREEN_H

#include "phf/phf_plan.h"

/* 1 if the segment a-b (a == b: a point) lies inside the area with margin
 * `margin` and keeps clearance rs (>= 0) from every rectangle: the verdict of
 * phf_segment_in_area(map, a, b, margin) and phf_segment_clearance(map, a, b,
 * rs) both CLEAR.  `near`, if not NULL, lists the only rectangles that need
 * testing (n_near of them; see phf_screen_near_rects); NULL: all of them. */
int phf_screen_segment_free(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real rs, phf_real margin,
                            const short *near, int n_near);

/* The rectangles (ascending indices into near[], at most
 * PHF_MAX_OBSTACLES) that may come closer than rs to some segment inside
 * the bounding box of a and b; returns their count.  Every other rectangle
 * keeps more than rs (with a rounding allowance to spare) from every point
 * of the box. */
int phf_screen_near_rects(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real rs, short *near);

/* The closed-form radar cost of the segment a-b over every radar of the
 * map, the same bits as phf_map_radar_cost_polyline(map, {a, b}, 2, d_min, 0);
 * d_min >= PHF_RADAR_MIN_D_MIN (below it every radar would add 0). */
phf_real phf_screen_segment_radar(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real d_min);

/* Stage 1's screen (phf_leg_screen in phf_plan.h) for the polyline whose
 * vertex k may be anywhere in the bounding box of lo[k] and hi[k] (k = 0 ..
 * n - 1, n >= 2), clearance r >= 0. */
void phf_leg_screen_build(phf_leg_screen *s, const phf_threat_map *map, const phf_vec2 *lo, const phf_vec2 *hi,
                          int n, phf_real r);

/* phf_polyline_violation(map, p, n, r, margin, out) (same bits; out->rect
 * too) for a polyline of the screen's n vertices, each inside its box. */
void phf_leg_screen_violation(phf_leg_screen *s, const phf_threat_map *map, const phf_vec2 *p, phf_real margin,
                              phf_violation *out);

/* phf_map_radar_cost_polyline(map, p, n, d_min, 0) for such a polyline:
 * the same value (legs whose box stays clear of a radar's disc by a
 * margin contribute exactly 0 there and are skipped). */
phf_real phf_leg_screen_radar(const phf_leg_screen *s, const phf_threat_map *map, const phf_vec2 *p,
                              phf_real d_min);

/* Stage 2's regions (phf_curve_region, phf_internal_geom.h) for the curves
 * of the legs of the polyline p[0..n-1] (n >= 2): leg k's box is the
 * bounding box of the band that reaches `along` times the chord p[k] p[k+1]
 * beyond either end and `across` times it to either side; its rectangles
 * (s->rect[k], s->n_rect[k], ascending) are phf_screen_near_rects of that
 * box at clearance r (each one left out is farther from the box than
 * phf_geom's box test needs, for any clearance <= r), and s->in_area[k]
 * says that the box lies inside the area with margin `margin` beyond a
 * rounding allowance that covers phf_bezier_in_area's.  The box is only
 * where the curves usually lie: phf_bezier_screened_violation uses the
 * region only for a curve whose control points it holds.  The radar and
 * stage-1 lists are emptied. */
void phf_leg_screen_build_curves(phf_leg_screen *s, const phf_threat_map *map, const phf_vec2 *p, int n,
                                 phf_real along, phf_real across, phf_real r, phf_real margin);

#endif
