/*
 * phf_geom.h -- threat map geometry: obstacles and no-fly zones (axis-aligned
 * rectangles, hard constraints), radars (circles, soft cost), the planning
 * area; exact distances for points and segments, certified clearance tests
 * for Bezier curves, graded violation measures for the optimiser's penalty,
 * and the radar cost of a path.
 *
 * Units and frame: every coordinate, distance, radius and margin is in km,
 * in the world frame (x east, y north).  Radar costs are in 1/km^3.
 *
 * All functions are pure (no hidden state), use no heap, and bound every
 * loop by their arguments and the constants below.
 */
#ifndef PHF_GEOM_H
#define PHF_GEOM_H

#include <stddef.h>
#include "phf_config.h"
#include "phf_status.h"
#include "phf_math.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Types -------------------------------------------------------------- */
typedef enum phf_rect_type { PHF_RECT_OBSTACLE = 0, PHF_RECT_NO_FLY = 1 } phf_rect_type;

/* An axis-aligned rectangle, closed: xmin <= x <= xmax, ymin <= y <= ymax.
 * Both types are hard constraints for the formation centre. */
typedef struct phf_rect { phf_real xmin, ymin, xmax, ymax; /* km, world frame */ int type; } phf_rect;

/* A radar: its cost counts only inside the closed disc |p - center| <= radius. */
typedef struct phf_radar { phf_vec2 center; /* km */ phf_real radius; /* km, > 0 */ } phf_radar;

typedef struct phf_threat_map {
    phf_real area[4];                   /* planning area xmin, ymin, xmax, ymax, km */
    int n_rects;  phf_rect rect[PHF_MAX_OBSTACLES];
    int n_radars; phf_radar radar[PHF_MAX_RADARS];
} phf_threat_map;

PHF_API size_t phf_sizeof_rect(void);
PHF_API size_t phf_sizeof_radar(void);
PHF_API size_t phf_sizeof_threat_map(void);

/* ---- Limits of the algorithms (not capacities of the data) --------------
 * PHF_GEOM_MAX_BEZIER_POINTS: control points of one Bezier curve (degree
 * <= 7; the planner's PH quintics have 6).  PHF_GEOM_MAX_DEPTH: deepest
 * de Casteljau bisection of the certified tests (a piece at depth k spans
 * 2^-k of the parameter range); the explicit stack holds
 * PHF_GEOM_MAX_DEPTH + 2 pieces.  PHF_GEOM_MAX_PIECES: subcurves one call
 * examines at most (bounded work: a curve that runs along a rectangle at
 * exactly the clearance would otherwise be bisected everywhere).
 * PHF_GEOM_FAR: the distance reported when there is nothing to measure
 * against (no rectangle). */
#define PHF_GEOM_MAX_BEZIER_POINTS 8
#define PHF_GEOM_MAX_DEPTH 24
#define PHF_GEOM_MAX_PIECES 8192
#define PHF_GEOM_FAR PHF_R(1.0e30)
/* Gauss-Legendre nodes per panel of the radar quadrature of a curve, and the
 * most panels one call may ask for. */
#define PHF_RADAR_GL_NODES 8
#define PHF_RADAR_MAX_PANELS 256
/* Panels the map-level Bezier radar cost uses (relative error below 1e-11
 * in the tests; 8 panels 1e-8, 4 panels 1e-4; see phf_radar_cost_bezier). */
#define PHF_RADAR_DEFAULT_PANELS 16
/* Most samples (N_p, or Bezier chords) one call may ask for. */
#define PHF_GEOM_MAX_SAMPLES 100000
/* The least radar clamp distance d_min (km) the radar costs accept (see
 * "Radar cost" below). */
#define PHF_RADAR_MIN_D_MIN PHF_R(1e-60)

/* Checks a map: every number finite, area and rectangles with min <= max,
 * radii > 0, 0 <= n_rects <= PHF_MAX_OBSTACLES, 0 <= n_radars <=
 * PHF_MAX_RADARS (else PHF_E_CAPACITY), every rect type a phf_rect_type.
 * Rectangles and radars need not lie inside the area.  Every function below
 * that takes a map validates it first (the planner, which validates its
 * scenario once per plan, uses internal variants that skip this:
 * src/phf_internal_geom.h). */
PHF_API PHF_WARN_UNUSED phf_status phf_threat_map_validate(const phf_threat_map *map);

/* ---- Distances in closed form --------------------------------------------
 * "Exact" below means a closed form, no bound and no iteration; the value
 * is computed in double precision, with an absolute error of a few ulp of
 * the largest |coordinate| involved (points, segment ends, rectangle
 * sides: about 1e-15 of it), and from squares of coordinate differences,
 * which overflow once those exceed ~1e154 km (the result is then
 * meaningless: +inf where tested).  Meant for coordinates within ~1e150 km;
 * already at that scale a 1 km distance or penetration is below the
 * rounding (see phf_curve_check).
 * Euclidean distance from p to the closed rectangle: 0 inside or on it. */
PHF_API PHF_WARN_UNUSED phf_status phf_point_rect_distance(phf_vec2 p, const phf_rect *rect, phf_real *dist);

/* Signed distance: the distance outside; inside, minus the distance to the
 * nearest side (the penetration depth).  A convex function of p. */
PHF_API PHF_WARN_UNUSED phf_status phf_point_rect_signed_distance(phf_vec2 p, const phf_rect *rect,
                                                                  phf_real *sdist);

/* Exact minimum distance between the segment [a, b] (a == b allowed) and the
 * rectangle: 0 when they meet. */
PHF_API PHF_WARN_UNUSED phf_status phf_segment_rect_distance(phf_vec2 a, phf_vec2 b, const phf_rect *rect,
                                                             phf_real *dist);

/* Exact minimum over the segment of the signed distance above: negative when
 * the segment enters the rectangle's interior (then minus the deepest
 * penetration), otherwise phf_segment_rect_distance. */
PHF_API PHF_WARN_UNUSED phf_status phf_segment_rect_signed_distance(phf_vec2 a, phf_vec2 b,
                                                                    const phf_rect *rect, phf_real *sdist);

/* ---- Results of the clearance and area tests ---------------------------- */
typedef enum phf_verdict {
    PHF_VERDICT_VIOLATED = 0,   /* a point of the path breaks the constraint (a witness is given) */
    PHF_VERDICT_CLEAR = 1,      /* proven: every point of the path keeps the constraint */
    PHF_VERDICT_UNDECIDED = 2   /* curves only: not settled within the limits; see lower/upper */
} phf_verdict;

typedef struct phf_curve_check {
    int verdict;      /* a phf_verdict */
    /* Bounds on the measured minimum over the whole path (km): the signed
     * distance to the nearest rectangle (clearance tests: the distance
     * outside, minus the penetration depth inside) or the area slack (area
     * tests): lower <= minimum <= upper.  For points and segments lower ==
     * upper, the closed-form value of the distances above: exact up to
     * their rounding, a few ulp of the largest |coordinate| (so at unit
     * scale ~1e-15 km, but with coordinates ~1e150 km a segment crossing a
     * rectangle 1 km deep can come out as touching it, 0, which r = 0
     * counts as clear), and meaningless past ~1e154 km.  For curves the lower
     * bound is certified (the curve lies
     * in the convex hull of each piece's control points, and a rounding
     * allowance of 1e-12 * max(1, largest |coordinate|) is subtracted; 1e-5
     * in a float build); the upper bound is the value at the witness point
     * (for curves at least as good as the curve's end points).  CLEAR means
     * lower >= the required clearance (margin); VIOLATED means upper < it;
     * UNDECIDED: neither, when the depth or work limit was reached or the
     * minimum is within the allowance of the bound (a graze). */
    phf_real lower, upper;
    int rect;         /* clearance: rectangle of the witness, -1 if none (no rectangle, or area test) */
    phf_real t;       /* parameter of the witness point: in [0, 1] along the segment or curve */
    int pieces;       /* curves: subcurves examined (a measure of the work), 0 otherwise */
} phf_curve_check;

/* ---- Clearance from the rectangles (hard constraint) ---------------------
 * Clearance r >= 0 is kept when the signed distance to every rectangle is
 * >= r: for r > 0 the distance is >= r; r = 0 forbids only the interiors
 * (touching a side is allowed).  A violated path's lower / upper bound its
 * penetration: minus the depth when it enters a rectangle.
 * With no rectangle: CLEAR, lower = upper = PHF_GEOM_FAR, rect = -1. */
PHF_API PHF_WARN_UNUSED phf_status phf_segment_clearance(const phf_threat_map *map, phf_vec2 a, phf_vec2 b,
                                                         phf_real r, phf_curve_check *out);

/* The certified test for a Bezier curve given by n_ctrl (2 ..
 * PHF_GEOM_MAX_BEZIER_POINTS) control points, bisecting at most max_depth
 * (0 .. PHF_GEOM_MAX_DEPTH) times and examining at most PHF_GEOM_MAX_PIECES
 * subcurves (halved by de Casteljau at 1/2; the control points of the
 * shallow pieces are reused, not recomputed).  The curve's end points are measured first (a violation there
 * ends the test); rectangles whose distance to the control points'
 * bounding box is >= r are then dismissed at once.  Stops at the first violation found;
 * never says CLEAR for a curve that comes closer than r to a rectangle.
 * A curve whose minimum distance is within the rounding allowance of r
 * (a graze) is UNDECIDED, whatever the depth. */
PHF_API PHF_WARN_UNUSED phf_status phf_bezier_clearance(const phf_threat_map *map, const phf_vec2 *ctrl,
                                                        int n_ctrl, phf_real r, int max_depth,
                                                        phf_curve_check *out);

/* Branch and bound for the minimum signed distance from the curve to the
 * rectangles (negative: the deepest penetration), to within tol >= 0 km: out->upper - out->lower <= tol + twice
 * the rounding allowance, unless the depth or work limit was hit (then
 * verdict UNDECIDED, else CLEAR; the bounds hold in both cases). */
PHF_API PHF_WARN_UNUSED phf_status phf_bezier_min_distance(const phf_threat_map *map, const phf_vec2 *ctrl,
                                                           int n_ctrl, phf_real tol, int max_depth,
                                                           phf_curve_check *out);

/* ---- The planning area ----------------------------------------------------
 * Area slack of a point: min(x - xmin, xmax - x, y - ymin, ymax - y), km:
 * the distance to the nearest side inside, negative outside.  A point is
 * inside with margin m when its slack is >= m: m = 0 asks only to stay in
 * the closed area; the planner may pass its safety radius so that the whole
 * formation stays inside.  The slack is concave, so over a segment its
 * minimum is at an endpoint, and over a Bezier curve it is bounded below by
 * its minimum over the control points. */
PHF_API PHF_WARN_UNUSED phf_status phf_point_area_slack(const phf_threat_map *map, phf_vec2 p, phf_real *slack);

/* Segment inside the area with margin m (any finite m): CLEAR or VIOLATED;
 * lower = upper = minimum slack; t = 0 or 1 where it is attained. */
PHF_API PHF_WARN_UNUSED phf_status phf_segment_in_area(const phf_threat_map *map, phf_vec2 a, phf_vec2 b,
                                                       phf_real margin, phf_curve_check *out);

/* The certified version for a Bezier curve (same arguments as
 * phf_bezier_clearance; the bounds are on the minimum slack). */
PHF_API PHF_WARN_UNUSED phf_status phf_bezier_in_area(const phf_threat_map *map, const phf_vec2 *ctrl,
                                                      int n_ctrl, phf_real margin, int max_depth,
                                                      phf_curve_check *out);

/* ---- Graded violation, for penalties -------------------------------------- */
typedef struct phf_violation {
    phf_real rect_worst;  /* km: max over rectangles and the path of max(0, r - signed distance) */
    phf_real rect_total;  /* km: sum over rectangles of each one's worst */
    int rect;             /* rectangle of rect_worst, -1 when rect_worst == 0 */
    phf_real area_worst;  /* km: max over the path of max(0, margin - area slack) */
} phf_violation;

/* Exact for the polyline through n_pts >= 1 points (one point: that point):
 * uses phf_segment_rect_signed_distance on every edge.  All zero exactly
 * when the polyline keeps clearance r >= 0 and stays inside with margin. */
PHF_API PHF_WARN_UNUSED phf_status phf_polyline_violation(const phf_threat_map *map, const phf_vec2 *pts,
                                                          int n_pts, phf_real r, phf_real margin,
                                                          phf_violation *out);

/* The cheap measure for a Bezier curve: phf_polyline_violation of the
 * inscribed polyline through n_chords + 1 (1 .. PHF_GEOM_MAX_SAMPLES)
 * points equally spaced in the parameter.  A graded measure, not a proof:
 * it can be 0 for a curve that bulges into a rectangle between two points
 * (the certified test is phf_bezier_clearance).  Rectangles farther than r
 * from the control points' bounding box are skipped at once, and so is
 * every run of chords whose arc (bounded by the curve's second differences)
 * cannot come within r of a rectangle or leave the area: the vertices are
 * evaluated (Horner on the power form) and the chords measured only near a
 * threat, with the values of the whole polyline. */
PHF_API PHF_WARN_UNUSED phf_status phf_bezier_violation(const phf_threat_map *map, const phf_vec2 *ctrl,
                                                        int n_ctrl, phf_real r, phf_real margin,
                                                        int n_chords, phf_violation *out);

/* ---- Radar cost ------------------------------------------------------------
 * Cost of a path for one radar: the integral over the part of the path
 * inside the disc of 1/d^4 ds, d = distance to the centre (km), 1/km^3.
 * Passing through (or very near) the centre would make it infinite, so d is
 * clamped: the integrand is 1/max(d, d_min)^4 with d_min >=
 * PHF_RADAR_MIN_D_MIN (km) an argument (PHF_E_BAD_ARG below: d_min^4 would
 * leave the double range, and a segment through the centre, whose cost is
 * about 8 / (3 d_min^3), came out +inf with PHF_OK at d_min = 1e-110);
 * choose d_min well below the closest approach that matters (it changes
 * nothing for paths that keep d >= d_min).  A straight segment's cost is
 * then finite, at most ~8 / (3 d_min^3) <= 3e180.
 *
 * Straight segment: in closed form, with h the distance of the line to the
 * centre and u the coordinate along it,
 * int du/(h^2+u^2)^2 = u/(2h^2(h^2+u^2)) + atan(u/h)/(2h^3), evaluated in a
 * form that does not cancel for h << u, plus the clamped part. */
PHF_API PHF_WARN_UNUSED phf_status phf_radar_cost_segment(const phf_radar *radar, phf_vec2 a, phf_vec2 b,
                                                          phf_real d_min, phf_real *cost);

/* Bezier curve (n_ctrl control points), ds = |r'(t)| dt.  The parameter
 * range is split where the curve crosses the disc's edge and the d_min
 * circle (the integrand's jump and kink), found by subdividing the curve:
 * a piece is dismissed when the hull of its control points lies inside or
 * outside the circle, and crosses it at most once when d is monotone on it
 * (a bilinear bound over the hulls of the points and of their
 * differences); a crossing is missed only where the curve dips in and out
 * within 2^-50 of the parameter range (a graze), or past 4096 pieces.  The
 * parts inside the disc share n_panels (1 .. PHF_RADAR_MAX_PANELS) panels
 * in proportion to their parameter length (at least one each), and every
 * panel is then halved until it is short against the integrand's local
 * scales, bounded from the hulls of its own control points and of those
 * of r', r'' and r''': its length against the distance d to the centre (at
 * least d_min; the integrand peaks as 1/d^4) and |r'| against |r''| (a
 * slow point, a near-cusp), by the factor 8 / n_panels.  So the panels
 * grade geometrically towards every closest approach, wherever it lies;
 * each has PHF_RADAR_GL_NODES-point Gauss-Legendre.
 * Accuracy, relative, as tested (lines of degree 1 .. 5 through, near and
 * grazing the centre, the d_min circle and the disc's edge against the
 * closed form; random curves of degree 2 .. 7 with the centre on, near or
 * within d_min of them, near-cusps, against an independent quadrature in
 * long double; d_min from 1e-6 to 1 km): below 1e-11 at 16 panels and
 * more, 1e-8 at 8, 1e-4 at 4, plus what the rounding of the curve's points
 * makes of the integral: about 2e-16 max|p_i - c| / max(h, d_min) where the
 * curve passes the centre at h (1e-9 for d_min = 1e-6 km and points 5 km
 * away), and more where it grazes a circle's edge (the length inside is
 * then ill-conditioned).  Not certified: no error bound is computed.
 * Work at 16 panels: about 16 panels (8 evaluations each) plus 7 per
 * decade of R / max(h, d_min) on each side of each closest approach
 * (proportionally more at more panels); the refinement stops at 50
 * halvings of a panel and after 8192 panels in all (bounded work; the
 * accuracy is then not kept). */
PHF_API PHF_WARN_UNUSED phf_status phf_radar_cost_bezier(const phf_radar *radar, const phf_vec2 *ctrl,
                                                         int n_ctrl, phf_real d_min, int n_panels,
                                                         phf_real *cost);

/* The seed paper's sampling rule, cost ~ sum over N_p sample points inside
 * the disc of (L / N_p) / max(d, d_min)^4, L the length.  For a curve the
 * points are the midpoints t_i = (i + 1/2) / N_p and each weighs
 * |r'(t_i)| / N_p (the same as L / N_p for a constant-speed curve, and
 * convergent to the integral as N_p grows for any curve). */
PHF_API PHF_WARN_UNUSED phf_status phf_radar_cost_bezier_sampled(const phf_radar *radar, const phf_vec2 *ctrl,
                                                                 int n_ctrl, phf_real d_min, int n_p,
                                                                 phf_real *cost);

/* Sum over every radar of the map, for the polyline through n_pts >= 1
 * points: n_p == 0 gives the closed form on every edge; n_p >= 1 the
 * paper's rule, n_p points equally spaced in arc length along the whole
 * polyline (at (i + 1/2) L / n_p), each weighing L / n_p.  Radars whose
 * disc misses the polyline's bounding box are skipped. */
PHF_API PHF_WARN_UNUSED phf_status phf_map_radar_cost_polyline(const phf_threat_map *map, const phf_vec2 *pts,
                                                               int n_pts, phf_real d_min, int n_p,
                                                               phf_real *cost);

/* Sum over every radar of the map, for a Bezier curve: n_p == 0 gives
 * phf_radar_cost_bezier with PHF_RADAR_DEFAULT_PANELS panels, n_p >= 1
 * phf_radar_cost_bezier_sampled.  Radars whose disc misses the control
 * points' bounding box are skipped. */
PHF_API PHF_WARN_UNUSED phf_status phf_map_radar_cost_bezier(const phf_threat_map *map, const phf_vec2 *ctrl,
                                                             int n_ctrl, phf_real d_min, int n_p,
                                                             phf_real *cost);

#ifdef __cplusplus
}
#endif
#endif /* PHF_GEOM_H */
