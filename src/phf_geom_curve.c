/*
 * phf_geom_curve.c -- the threat map against Bezier curves (see
 * phf_geom.h): certified clearance, distance and area tests by de
 * Casteljau branch and bound, the planner's screen, and graded violations
 * of a curve's inscribed polyline.  The module's other files: phf_geom.c
 * (validation, points and segments, polylines) and phf_geom_radar.c.
 */
#include <string.h>
#include "phf/phf_geom.h"
#include "phf_internal_geom.h"
#include "phf_internal_bernstein.h"
#include "phf_internal_attr.h"

/* ---- Bezier curves --------------------------------------------------------- */
/* A lower bound of the signed distance to r over the box: the distance
 * when they are apart, else the largest of the four signed gaps
 * max(r.xmin - b.x1, b.x0 - r.xmax, ...) (<= 0), which bounds
 * g = max(xmin - x, x - xmax, ymin - y, y - ymax) <= signed distance. */
static phf_real box_rect_sdist_lower(const phf_box *b, const phf_rect *r)
{
    phf_real d = phf_box_rect_dist(b, r);
    if (d > PHF_R(0.0)) return d;
    return phf_max(phf_max(r->xmin - b->x1, b->x0 - r->xmax), phf_max(r->ymin - b->y1, b->y0 - r->ymax));
}

/* Rounding allowance of the certified bounds, km: some thousand times the
 * rounding of the subdivided control points and of the bounds themselves. */
#ifdef PHF_USE_FLOAT
#define ALLOWANCE_REL PHF_R(1e-5)
#else
#define ALLOWANCE_REL PHF_R(1e-12)
#endif
static phf_real allowance(const phf_vec2 *p, int n, const phf_real *extra, int n_extra)
{
    phf_real m = PHF_R(1.0);
    int i;
    for (i = 0; i < n; ++i) m = phf_max(m, phf_max(phf_fabs(p[i].x), phf_fabs(p[i].y)));
    for (i = 0; i < n_extra; ++i) m = phf_max(m, phf_fabs(extra[i]));
    return ALLOWANCE_REL * m;
}

/* phf_geom_check_ctrl, phf_geom_points_box and the magnitude allowance() takes of the
 * points, in the one pass the screen makes per curve: the largest
 * |coordinate| is that of a side of the box, exactly. */
static phf_status ctrl_box(const phf_vec2 *p, int n, phf_box *b, phf_real *mag)
{
    int i;
    if (!p) return PHF_E_NULL;
    if (n < 2 || n > PHF_GEOM_MAX_BEZIER_POINTS) return PHF_E_BAD_ARG;
    b->x0 = b->x1 = p[0].x;
    b->y0 = b->y1 = p[0].y;
    for (i = 0; i < n; ++i) {
        if (!phf_v2_isfinite(p[i])) return PHF_E_NONFINITE;
        b->x0 = phf_min(b->x0, p[i].x); b->x1 = phf_max(b->x1, p[i].x);
        b->y0 = phf_min(b->y0, p[i].y); b->y1 = phf_max(b->y1, p[i].y);
    }
    *mag = phf_max(phf_max(PHF_R(1.0), phf_max(-b->x0, b->x1)), phf_max(-b->y0, b->y1));
    return PHF_OK;
}

/* What the branch and bound measures over a curve: the signed distance to
 * a rectangle, or the slack inside the area (a box too). */
enum { MEASURE_RECT = 0, MEASURE_AREA = 1 };

static phf_real measure_point(int kind, phf_vec2 q, const phf_rect *box)
{
    if (kind == MEASURE_AREA) return phf_box_slack(q, box->xmin, box->ymin, box->xmax, box->ymax);
    return phf_point_rect_sdist(q, box);
}

/* A lower bound of the measure over the convex hull of p[0..n-1].
 * Area: the slack is concave, so its minimum over the hull is at a control
 * point.  Rectangle: for any unit vector u, every point y has signed
 * distance >= u.y - h(u), h(u) = max over the rectangle of u.x (the line
 * u.x = h(u) supports the rectangle: outside, the distance to the
 * rectangle is at least that to the line; inside, the depth is at most
 * that below the line), so min_i u.p_i - h(u) bounds it over the hull.
 * The bound is the largest of: the bounding box's (box_rect_sdist_lower:
 * the axes), the separation along either normal of the chord p_0 p_{n-1}
 * (the fat line: a piece of a gentle curve hugs its chord, and on the
 * planner's pieces that pass a rectangle's side or corner this one settles
 * 2-5 times more of them than the others do), and the separation along
 * u = (c - q)/|c - q|, c the centroid and q its nearest point of the
 * rectangle (then h(u) = u.q; it helps where the rectangle lies beyond an
 * end of the chord).  Each comes only when the previous ones are below
 * `enough` (the caller's threshold: it needs no more).  The centroid's
 * separation is at most its distance len (its mean over the control
 * points is u.(c - q) = len), so when len < `useless` it is not computed
 * either: a caller whose decisions ignore any bound below `useless` passes
 * it (others pass -PHF_GEOM_FAR).  known, if not NULL, is phf_geom_points_box(p, n)
 * (the caller has it).  Rounding (a few ulps of the largest
 * coordinate, |u| = 1 to an ulp) is far inside the callers' allowance. */
static phf_real measure_lower(int kind, const phf_vec2 *p, int n, const phf_rect *box, phf_real enough,
                              phf_real useless, const phf_box *known)
{
    phf_real lb, cx = PHF_R(0.0), cy = PHF_R(0.0), vx, vy, len;
    phf_box b;
    int i;
    if (kind == MEASURE_AREA) {
        lb = measure_point(kind, p[0], box);
        for (i = 1; i < n; ++i) lb = phf_min(lb, measure_point(kind, p[i], box));
        return lb;
    }
    b = known ? *known : phf_geom_points_box(p, n);
    lb = box_rect_sdist_lower(&b, box);
    if (lb >= enough) return lb;
    vx = p[0].y - p[n - 1].y;
    vy = p[n - 1].x - p[0].x;
    len = phf_sqrt(vx * vx + vy * vy);
    if (len > PHF_R(0.0)) {
        /* u = +-(vx, vy) / len: the hull's extent along u against the
         * rectangle's, on both sides */
        phf_real lo, hi, s;
        vx /= len; vy /= len;
        lo = hi = p[0].x * vx + p[0].y * vy;
        for (i = 1; i < n; ++i) {
            s = p[i].x * vx + p[i].y * vy;
            lo = phf_min(lo, s);
            hi = phf_max(hi, s);
        }
        s = lo - (phf_max(vx * box->xmin, vx * box->xmax) + phf_max(vy * box->ymin, vy * box->ymax));
        lb = phf_max(lb, s);
        s = (phf_min(vx * box->xmin, vx * box->xmax) + phf_min(vy * box->ymin, vy * box->ymax)) - hi;
        lb = phf_max(lb, s);
        if (lb >= enough) return lb;
    }
    for (i = 0; i < n; ++i) { cx += p[i].x; cy += p[i].y; }
    cx /= (phf_real)n; cy /= (phf_real)n;
    vx = cx - phf_clamp(cx, box->xmin, box->xmax);
    vy = cy - phf_clamp(cy, box->ymin, box->ymax);
    len = phf_sqrt(vx * vx + vy * vy);
    if (len > PHF_R(0.0) && !(len < useless)) {
        phf_real qx = cx - vx, qy = cy - vy, s;
        vx /= len; vy /= len;
        s = (p[0].x - qx) * vx + (p[0].y - qy) * vy;
        for (i = 1; i < n; ++i) s = phf_min(s, (p[i].x - qx) * vx + (p[i].y - qy) * vy);
        lb = phf_max(lb, s);
    }
    return lb;
}

/* De Casteljau at t = 1/2, in place: p becomes the left half and, when
 * right is not NULL, right[] the right half (one triangle of midpoints
 * gives both; the halves share the middle point and keep the parent's end
 * points exactly).  p[k] is the first point of level k, so the triangle
 * overwrites p from the back: level k's points are p[k..n-1]. */
static void bez_halve(phf_vec2 *p, int n, phf_vec2 *right)
{
    int i, k;
    if (right) right[n - 1] = p[n - 1];
    for (k = 1; k < n; ++k) {
        for (i = n - 1; i >= k; --i)
            p[i] = phf_v2(PHF_R(0.5) * (p[i - 1].x + p[i].x), PHF_R(0.5) * (p[i - 1].y + p[i].y));
        if (right) right[n - 1 - k] = p[n - 1];
    }
}

/* A piece of the curve on the stack: its parameter range.  The search is
 * depth-first, left half first, so a split's left half is examined next
 * with the control points the split just made, and the stack holds at most
 * one pending right half per depth.  The right halves of the first
 * keep_depth levels keep their control points in a small array, one slot
 * per depth (BB_KEEP_POINTS points in all: 6 levels of a quintic, the
 * planner's screening depth); deeper ones are recomputed from the curve's
 * control points when their turn comes (phf_bezier_restrict), which keeps the
 * stack at ~30 bytes a piece beyond the kept levels. */
#define BB_KEEP_POINTS 36
typedef struct bb_piece { phf_real t0, t1; int depth; } bb_piece;

static void piece_points(const phf_vec2 *ctrl, int n, const bb_piece *pc, const phf_vec2 *kept, int keep_depth,
                         phf_vec2 *p)
{
    if (pc->depth == 0) memcpy(p, ctrl, (size_t)n * sizeof *p);
    else if (pc->depth <= keep_depth) memcpy(p, kept + (pc->depth - 1) * n, (size_t)n * sizeof *p);
    else phf_bezier_restrict(ctrl, n, pc->t0, pc->t1, p);
}

/* One branch and bound of a measure over a curve against one box.
 * decide = 1 (a yes/no test against the bound r): pieces whose lower bound
 * is >= r are dismissed, a point whose measure is < r ends the search
 * (out->verdict VIOLATED).  decide = 0 (the minimum to within tol): pieces
 * whose lower bound is >= upper - tol are dismissed.  Pieces still open at
 * max_depth mark the result UNDECIDED.  out->lower / upper / rect / t
 * accumulate over calls, *pieces (the work budget, PHF_GEOM_MAX_PIECES)
 * too.  Depth-first: the stack holds at most max_depth + 1 pieces.
 *
 * verdict_only = 1 (kind MEASURE_RECT, decide = 1, tol = 0, out NULL): the
 * search reduced to its verdict, for a rectangle whose curve end points
 * are known to be >= r from it and whose other searches left the upper
 * bound >= r, so that the threshold is r throughout.  Returns 1 exactly
 * when the full search would say CLEAR: it examines the same pieces in
 * the same order and takes the same decisions on them, but returns 0 at
 * the first piece that cannot be settled or point closer than r (the
 * verdict can then no longer be CLEAR), measures each subdivision point
 * once (the two halves share it: the full search measures it as the left
 * half's end and the right half's start), and skips the separation bound
 * where it cannot reach the threshold (see measure_lower: a bound below r
 * - 3 slack neither settles a piece nor makes it stuck).  ctrl_box, if not
 * NULL, is phf_geom_points_box(ctrl, n).  The full search returns 1.  Inlined
 * into each of its two callers, where verdict_only is a constant: the
 * screen's search stays as lean as a search written for it alone. */
static PHF_ALWAYS_INLINE int bb_search(int kind, const phf_vec2 *ctrl, int n, const phf_box *ctrl_box, const phf_rect *box,
                            int box_index, int decide, phf_real r, phf_real tol, int max_depth, phf_real slack,
                            int verdict_only, int *pieces, phf_curve_check *out)
{
    bb_piece stack[PHF_GEOM_MAX_DEPTH + 2];
    phf_vec2 p[PHF_GEOM_MAX_BEZIER_POINTS], kept[BB_KEEP_POINTS];
    phf_real stop_below = decide ? r : -PHF_GEOM_FAR, clear_at = decide ? r : PHF_GEOM_FAR;
    phf_real useless = verdict_only ? r - PHF_R(3.0) * slack : -PHF_GEOM_FAR;
    int top = 1, i, known = 0, keep_depth = BB_KEEP_POINTS / n < max_depth ? BB_KEEP_POINTS / n : max_depth;
    stack[0].t0 = PHF_R(0.0);
    stack[0].t1 = PHF_R(1.0);
    stack[0].depth = 0;
    while (top > 0) {
        bb_piece cur = stack[--top];
        phf_real lb, thresh = r, mid;
        int settled, stuck;
        *pieces += 1;
        if (!known) piece_points(ctrl, n, &cur, kept, keep_depth, p);
        known = 0;
        /* The end points of a piece lie on the curve (the curve's own ends exactly). */
        if (cur.t0 <= PHF_R(0.0)) p[0] = ctrl[0];
        if (cur.t1 >= PHF_R(1.0)) p[n - 1] = ctrl[n - 1];
        if (!verdict_only) {
            phf_real v0 = measure_point(kind, p[0], box), v1 = measure_point(kind, p[n - 1], box);
            if (v0 < out->upper) { out->upper = v0; out->t = cur.t0; out->rect = box_index; }
            if (v1 < out->upper) { out->upper = v1; out->t = cur.t1; out->rect = box_index; }
            thresh = phf_min(clear_at, out->upper - tol);
            if (out->upper < stop_below) {
                /* Violated: the bounds of what is left, then stop. */
                out->verdict = PHF_VERDICT_VIOLATED;
                out->lower = phf_min(out->lower, measure_lower(kind, p, n, box, PHF_GEOM_FAR, -PHF_GEOM_FAR, NULL) - slack);
                for (i = 0; i < top; ++i) {
                    piece_points(ctrl, n, &stack[i], kept, keep_depth, p);
                    out->lower = phf_min(out->lower, measure_lower(kind, p, n, box, PHF_GEOM_FAR, -PHF_GEOM_FAR, NULL) - slack);
                }
                return 0;
            }
        }
        /* certified: minus the rounding allowance */
        lb = measure_lower(kind, p, n, box, thresh + slack, useless, cur.depth == 0 ? ctrl_box : NULL) - slack;
        /* Dismissed when settled; when only the rounding allowance keeps it
         * open (further bisection cannot help: a graze) it is settled too
         * in the search for the minimum, undecided in a yes/no test, as it
         * is at the depth and work limits. */
        settled = lb >= thresh;
        stuck = !settled && lb + PHF_R(2.0) * slack >= thresh;
        if (stuck && !decide) settled = 1;      /* the minimum to within tol + 2 slack */
        if (settled || stuck || cur.depth >= max_depth || *pieces >= PHF_GEOM_MAX_PIECES) {
            if (!settled) {
                if (verdict_only) return 0;
                out->verdict = PHF_VERDICT_UNDECIDED;
            }
            if (!verdict_only) out->lower = phf_min(out->lower, lb);
            continue;
        }
        /* Right half below, left half on top: the search runs along t.  The
         * left half is examined next with the points made here. */
        mid = PHF_R(0.5) * (cur.t0 + cur.t1);
        bez_halve(p, n, cur.depth < keep_depth ? kept + cur.depth * n : NULL);
        known = 1;
        if (verdict_only && measure_point(kind, p[n - 1], box) < r) return 0;   /* the shared point: violated */
        stack[top].t0 = mid; stack[top].t1 = cur.t1;
        stack[top + 1].t0 = cur.t0; stack[top + 1].t1 = mid;
        stack[top].depth = stack[top + 1].depth = cur.depth + 1;
        top += 2;
    }
    return 1;
}

static void branch_and_bound(int kind, const phf_vec2 *ctrl, int n, const phf_rect *box, int box_index,
                             int decide, phf_real r, phf_real tol, int max_depth, phf_real slack,
                             phf_curve_check *out)
{
    (void)bb_search(kind, ctrl, n, NULL, box, box_index, decide, r, tol, max_depth, slack, 0, &out->pieces, out);
}

/* bb_search's verdict alone against rectangle rc (see there). */
static int rect_search_clear(const phf_vec2 *ctrl, int n, const phf_box *ctrl_box, const phf_rect *rc, phf_real r,
                             int max_depth, phf_real slack, int *pieces)
{
    return bb_search(MEASURE_RECT, ctrl, n, ctrl_box, rc, -1, 1, r, PHF_R(0.0), max_depth, slack, 1, pieces, NULL);
}

static phf_status check_curve_args(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real x,
                                   int max_depth, const phf_curve_check *out)
{
    phf_status st;
    if (!out) return PHF_E_NULL;
    if ((st = phf_threat_map_validate(map)) != PHF_OK) return st;
    if ((st = phf_geom_check_ctrl(ctrl, n_ctrl)) != PHF_OK) return st;
    if (!phf_isfinite(x)) return PHF_E_NONFINITE;
    if (max_depth < 0 || max_depth > PHF_GEOM_MAX_DEPTH) return PHF_E_BAD_ARG;
    return PHF_OK;
}

/* The rounding allowance of a search against rc: the larger of the curve's
 * (curve_slack) and the rectangle's own (allowance() of its coordinates). */
static phf_real rect_allowance(const phf_rect *rc, phf_real curve_slack)
{
    phf_real m = phf_max(phf_max(phf_fabs(rc->xmin), phf_fabs(rc->ymin)), phf_max(phf_fabs(rc->xmax), phf_fabs(rc->ymax)));
    return phf_max(curve_slack, ALLOWANCE_REL * phf_max(m, PHF_R(1.0)));
}

/* The rectangle's lower bound from the control points' box, minus the
 * rounding allowance s. */
static phf_real rect_box_lower(const phf_box *b, const phf_rect *rc, phf_real curve_slack, phf_real *s)
{
    *s = rect_allowance(rc, curve_slack);
    return box_rect_sdist_lower(b, rc) - *s;
}

/* rect_box_lower(b, rc, curve_slack) >= r, decided without the square root
 * when one gap alone suffices: the rounded sqrt(gx^2 + gy^2) is never below
 * the larger gap (sqrt(fl(g * g)) = g, and rounding is monotone). */
static int box_dismisses(const phf_box *b, const phf_rect *rc, phf_real curve_slack, phf_real r)
{
    phf_vec2 gap = phf_box_rect_gaps(b, rc);
    phf_real g = phf_max(gap.x, gap.y), s = rect_allowance(rc, curve_slack);
    if (g - s >= r) return 1;
    if (!(g > PHF_R(0.0))) return 0;          /* the boxes meet: the bound is <= 0 - s < r */
    return phf_sqrt(gap.x * gap.x + gap.y * gap.y) - s >= r;
}

/* Clearance (decide = 1, r) or minimum distance (decide = 0, tol) over
 * every rectangle; a rectangle whose distance to the control points' box
 * already settles it is not searched.  witnesses = 0 (a clearance verdict
 * only, for the planner's screen): the end points are measured only
 * against the rectangles the box does not dismiss, and the call returns as
 * soon as the verdict cannot be CLEAR; the verdict is the same as with
 * witnesses = 1, because a dismissed rectangle (box bound - allowance >= r)
 * is at least that far from the end points, which lie in the box, and
 * while no end point violates, the threshold of every search is r whatever
 * the other rectangles' witnesses. */
static void curve_vs_rects(const phf_threat_map *map, const phf_vec2 *ctrl, int n, int decide, phf_real r,
                           phf_real tol, int max_depth, int witnesses, phf_curve_check *out)
{
    /* open[]: one bit per rectangle the box does not dismiss (witnesses = 0). */
    unsigned open[(PHF_MAX_OBSTACLES + 31) / 32];
    phf_real slack = allowance(ctrl, n, NULL, 0), clear_at = decide ? r : PHF_GEOM_FAR, s, d;
    phf_box b = phf_geom_points_box(ctrl, n);
    int i, n_open = 0;
    phf_curve_check_init(out, PHF_GEOM_FAR);
    /* The curve's end points first: a witness (upper bound) for every
     * rectangle, searched or not, and often the violation itself. */
    for (i = 0; i < map->n_rects; ++i) {
        phf_real v0, v1;
        if (!witnesses) {
            if (i % 32 == 0) open[i / 32] = 0u;
            if (box_dismisses(&b, &map->rect[i], slack, r)) continue;
            open[i / 32] |= 1u << (i % 32);
            ++n_open;
        }
        v0 = phf_point_rect_sdist(ctrl[0], &map->rect[i]);
        v1 = phf_point_rect_sdist(ctrl[n - 1], &map->rect[i]);
        if (v0 < out->upper) { out->upper = v0; out->t = PHF_R(0.0); out->rect = i; }
        if (v1 < out->upper) { out->upper = v1; out->t = PHF_R(1.0); out->rect = i; }
    }
    if (decide && out->upper < r) out->verdict = PHF_VERDICT_VIOLATED;
    if (!witnesses && (n_open == 0 || out->verdict != PHF_VERDICT_CLEAR)) return;
    for (i = 0; i < map->n_rects; ++i) {
        const phf_rect *rc = &map->rect[i];
        if (!witnesses && !(open[i / 32] & (1u << (i % 32)))) continue;
        d = rect_box_lower(&b, rc, slack, &s);
        if (out->verdict == PHF_VERDICT_VIOLATED || d >= phf_min(clear_at, out->upper - tol)) {
            out->lower = phf_min(out->lower, d);
            continue;
        }
        if (!witnesses) {
            /* the verdict alone: the first rectangle not proven ends the test */
            if (!rect_search_clear(ctrl, n, &b, rc, r, max_depth, s, &out->pieces)) {
                out->verdict = PHF_VERDICT_UNDECIDED;
                return;
            }
            continue;
        }
        branch_and_bound(MEASURE_RECT, ctrl, n, rc, i, decide, r, tol, max_depth, s, out);
    }
}

phf_status phf_bezier_clearance(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                                int max_depth, phf_curve_check *out)
{
    phf_status st = check_curve_args(map, ctrl, n_ctrl, r, max_depth, out);
    if (st != PHF_OK) return st;
    if (r < PHF_R(0.0)) return PHF_E_BAD_ARG;
    curve_vs_rects(map, ctrl, n_ctrl, 1, r, PHF_R(0.0), max_depth, 1, out);
    return PHF_OK;
}

phf_status phf_bezier_min_distance(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real tol,
                                   int max_depth, phf_curve_check *out)
{
    phf_status st = check_curve_args(map, ctrl, n_ctrl, tol, max_depth, out);
    if (st != PHF_OK) return st;
    if (tol < PHF_R(0.0)) return PHF_E_BAD_ARG;
    curve_vs_rects(map, ctrl, n_ctrl, 0, PHF_R(0.0), tol, max_depth, 1, out);
    return PHF_OK;
}

/* The area test.  Most curves are settled by their control points alone
 * (the slack is concave): that first piece of the branch and bound is done
 * here directly, with the same results. */
static void curve_in_area(const phf_threat_map *map, const phf_vec2 *ctrl, int n, phf_real margin, int max_depth,
                          phf_curve_check *out)
{
    phf_rect area;
    phf_real slack = allowance(ctrl, n, map->area, 4), v0 = phf_area_slack(map, ctrl[0]), v1 = phf_area_slack(map, ctrl[n - 1]);
    phf_real lb = phf_min(v0, v1);
    int i;
    for (i = 1; i < n - 1; ++i) lb = phf_min(lb, phf_area_slack(map, ctrl[i]));
    lb -= slack;
    if (lb >= margin) {
        phf_curve_check_init(out, v0);
        if (v1 < v0) { out->upper = v1; out->t = PHF_R(1.0); }
        out->lower = lb;
        out->pieces = 1;
        return;
    }
    area.xmin = map->area[0]; area.ymin = map->area[1];
    area.xmax = map->area[2]; area.ymax = map->area[3];
    area.type = PHF_RECT_OBSTACLE;
    phf_curve_check_init(out, PHF_GEOM_FAR);
    branch_and_bound(MEASURE_AREA, ctrl, n, &area, -1, 1, margin, PHF_R(0.0), max_depth, slack, out);
}

phf_status phf_bezier_in_area(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real margin,
                              int max_depth, phf_curve_check *out)
{
    phf_status st = check_curve_args(map, ctrl, n_ctrl, margin, max_depth, out);
    if (st != PHF_OK) return st;
    curve_in_area(map, ctrl, n_ctrl, margin, max_depth, out);
    return PHF_OK;
}

int phf_bezier_surely_clear(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                            phf_real margin, int max_depth)
{
    phf_curve_check cc;
    if (!map || phf_geom_check_ctrl(ctrl, n_ctrl) != PHF_OK || !phf_isfinite(r) || !phf_isfinite(margin) ||
        r < PHF_R(0.0) || max_depth < 0 || max_depth > PHF_GEOM_MAX_DEPTH)
        return 0;
    curve_in_area(map, ctrl, n_ctrl, margin, max_depth, &cc);
    if (cc.verdict != PHF_VERDICT_CLEAR) return 0;
    curve_vs_rects(map, ctrl, n_ctrl, 1, r, PHF_R(0.0), max_depth, 0, &cc);
    return cc.verdict == PHF_VERDICT_CLEAR;
}

/* ---- Graded violation of a Bezier curve: only what can add to it --------------
 * The inscribed polyline's vertices are q_j = r(j / N), j = 0..N.  Over a
 * run of chords j0..j1 (parameter width h = (j1 - j0) / N) the arc lies
 * within h^2 / 8 max|x''| in x (and likewise in y) of the chord q_j0 q_j1
 * (the error of linear interpolation), and max|x''| <= m (m - 1) max_i
 * |x_{i+2} - 2 x_{i+1} + x_i| for degree m (x'' is a Bezier curve with
 * those coefficients).  The chords of the run join points of that arc, so
 * they lie in the same grown box (it is convex).  A rectangle whose
 * distance to the box is >= r plus the rounding allowance cannot get a
 * penetration from any chord of the run (and the area none from any
 * vertex when the box is inside with margin): the run is skipped for it.
 * Otherwise the run is halved at its middle vertex, down to single chords,
 * which are measured exactly as phf_polyline_violation does.  So the result
 * is that of every chord against every rectangle, while only the vertices
 * and chords near a rectangle are computed; the vertices are the same
 * points q_j, evaluated in power form about p0 (Horner). */
typedef struct power_curve {
    phf_vec2 p0;
    phf_vec2 c[PHF_GEOM_MAX_BEZIER_POINTS];   /* c[k]: coefficient of t^k of r(t) - p0, k >= 1 */
    int deg;
} power_curve;

/* c[k] = C(m, k) Delta^k p_0 (forward differences of the control points,
 * taken of p_i - p_0 so that they cancel no more than the differences do). */
static void power_curve_init(const phf_vec2 *p, int n, power_curve *pc)
{
    phf_vec2 d[PHF_GEOM_MAX_BEZIER_POINTS];
    phf_real binom = PHF_R(1.0);
    int i, k, m = n - 1;
    for (i = 0; i < n; ++i) d[i] = phf_v2_sub(p[i], p[0]);
    pc->p0 = p[0];
    pc->deg = m;
    pc->c[0] = phf_v2(PHF_R(0.0), PHF_R(0.0));
    for (k = 1; k <= m; ++k) {
        for (i = m; i >= k; --i) d[i] = phf_v2_sub(d[i], d[i - 1]);
        binom = binom * (phf_real)(m - k + 1) / (phf_real)k;     /* exact: small integers */
        pc->c[k] = phf_v2_scale(d[k], binom);
    }
}

static phf_vec2 power_eval(const power_curve *pc, phf_real t)
{
    phf_real x = pc->c[pc->deg].x, y = pc->c[pc->deg].y;
    int k;
    for (k = pc->deg - 1; k >= 1; --k) { x = x * t + pc->c[k].x; y = y * t + pc->c[k].y; }
    return phf_v2(pc->p0.x + x * t, pc->p0.y + y * t);
}

/* Per-coordinate bound of |x''| / 8 and |y''| / 8 over [0, 1]. */
static phf_vec2 bend_bound(const phf_vec2 *p, int n)
{
    phf_real bx = PHF_R(0.0), by = PHF_R(0.0), m2 = (phf_real)((n - 1) * (n - 2)) / PHF_R(8.0);
    int i;
    for (i = 0; i + 2 < n; ++i) {
        bx = phf_max(bx, phf_fabs(p[i + 2].x - PHF_R(2.0) * p[i + 1].x + p[i].x));
        by = phf_max(by, phf_fabs(p[i + 2].y - PHF_R(2.0) * p[i + 1].y + p[i].y));
    }
    return phf_v2(m2 * bx, m2 * by);
}

#define VIOL_WORDS ((PHF_MAX_OBSTACLES + 31) / 32)
/* A pending run of chords: its first vertex j0 and that vertex, and the
 * candidates (bits over the candidate list) and area test it is still open
 * for.  Depth-first, left half first, so the stack holds at most one
 * pending right half per halving (log2(PHF_GEOM_MAX_SAMPLES) + 2 runs in
 * all), and a run ends where the run below it starts (the last one at the
 * curve's end): its end vertex is not stored. */
#define VIOL_STACK 20
PHF_STATIC_ASSERT((1L << (VIOL_STACK - 3)) >= PHF_GEOM_MAX_SAMPLES, viol_stack_holds_the_halvings);
typedef struct viol_run {
    int j0, area;
    phf_vec2 a;
    unsigned on[VIOL_WORDS];
} viol_run;

/* The candidates of viol_curve: the rectangles whose bit is set in
 * cand_mask, their worst penetrations zeroed; *reach becomes r plus the
 * largest rounding allowance among them (a box that far from a rectangle
 * holds only points whose computed distance is >= r).  Returns their
 * number. */
static int viol_candidates(const phf_threat_map *map, const unsigned *cand_mask, phf_real r, phf_real curve_slack,
                           short *cand, phf_real *worst, phf_real *reach)
{
    int k, n_cand = 0;
    *reach = r;
    for (k = 0; k < map->n_rects; ++k)
        if (cand_mask[k / 32] & (1u << (k % 32))) {
            *reach = phf_max(*reach, r + rect_allowance(&map->rect[k], curve_slack));
            worst[n_cand] = PHF_R(0.0);
            cand[n_cand++] = (short)k;
        }
    return n_cand;
}

/* The violation of the inscribed polyline of n_chords chords against the
 * rectangles whose bit is set in cand_mask (bits over the map's rectangles)
 * and, when area_on, of its vertices against the area with margin; the
 * other rectangles and the area add 0. */
static void viol_curve(const phf_threat_map *map, const phf_vec2 *ctrl, int n, int n_chords, phf_real r,
                       phf_real margin, int area_on, const unsigned *cand_mask, phf_violation *out)
{
    viol_run stack[VIOL_STACK];
    phf_real worst[PHF_MAX_OBSTACLES];   /* per candidate: max(0, r - signed distance) */
    short cand[PHF_MAX_OBSTACLES];
    power_curve pc;
    phf_vec2 bend;
    phf_real reach, area_floor, inv_n = PHF_R(1.0) / (phf_real)n_chords;
    int k, top = 1, n_cand;
    out->rect_worst = PHF_R(0.0);
    out->rect_total = PHF_R(0.0);
    out->rect = -1;
    out->area_worst = PHF_R(0.0);
    n_cand = viol_candidates(map, cand_mask, r, allowance(ctrl, n, NULL, 0), cand, worst, &reach);
    if (n_cand == 0 && !area_on) return;
    reach *= reach;
    area_floor = margin + allowance(ctrl, n, map->area, 4);
    power_curve_init(ctrl, n, &pc);
    bend = bend_bound(ctrl, n);
    memset(stack[0].on, 0, sizeof stack[0].on);
    for (k = 0; k < n_cand; ++k) stack[0].on[k / 32] |= 1u << (k % 32);
    stack[0].j0 = 0; stack[0].area = area_on; stack[0].a = ctrl[0];
    while (top > 0) {
        viol_run run = stack[--top];
        int j1 = top > 0 ? stack[top - 1].j0 : n_chords, leaf = j1 - run.j0 == 1, open = 0;
        phf_vec2 b = top > 0 ? stack[top - 1].a : ctrl[n - 1];
        phf_real h = (phf_real)(j1 - run.j0) * inv_n;
        phf_box box = phf_box_of_2(run.a, b);
        if (!leaf) {
            /* a single chord is measured itself; a longer run holds the arc */
            phf_real ex = bend.x * h * h, ey = bend.y * h * h;
            box.x0 -= ex; box.x1 += ex; box.y0 -= ey; box.y1 += ey;
        }
        for (k = 0; k < n_cand; ++k) {
            const phf_rect *rc;
            phf_vec2 g;
            if (!(run.on[k / 32] & (1u << (k % 32)))) continue;
            rc = &map->rect[cand[k]];
            g = phf_box_rect_gaps(&box, rc);
            if (g.x * g.x + g.y * g.y >= reach) { run.on[k / 32] &= ~(1u << (k % 32)); continue; }
            open = 1;
            if (leaf) {
                phf_real t, pen = r - phf_geom_segment_rect_sdist(run.a, b, rc, &t);
                if (pen > worst[k]) worst[k] = pen;
            }
        }
        if (run.area) {
            if (phf_box_area_slack(map, &box) >= area_floor) run.area = 0;
            else if (leaf)
                out->area_worst = phf_max(out->area_worst,
                                          phf_max(margin - phf_area_slack(map, run.a), margin - phf_area_slack(map, b)));
            else open = 1;
        }
        if (leaf || !open) continue;
        /* right half [jm, j1] in this run's place, then the left half [j0, jm] */
        stack[top] = run;
        stack[top].j0 = run.j0 + (j1 - run.j0) / 2;
        stack[top].a = power_eval(&pc, (phf_real)stack[top].j0 / (phf_real)n_chords);
        stack[top + 1] = run;
        top += 2;
    }
    /* As viol_end sums (rectangles in index order; the others add 0). */
    for (k = 0; k < n_cand; ++k) {
        out->rect_total += worst[k];
        if (worst[k] > out->rect_worst) { out->rect_worst = worst[k]; out->rect = cand[k]; }
    }
}

phf_status phf_bezier_violation_trusted(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                                        phf_real margin, int n_chords, phf_violation *out)
{
    unsigned cand[VIOL_WORDS];
    phf_box box;
    phf_real lb;
    int i;
    phf_status st;
    if (!out) return PHF_E_NULL;
    if ((st = phf_geom_check_viol_nums(r, margin)) != PHF_OK) return st;
    if ((st = phf_geom_check_ctrl(ctrl, n_ctrl)) != PHF_OK) return st;
    if (n_chords < 1 || n_chords > PHF_GEOM_MAX_SAMPLES) return PHF_E_BAD_ARG;
    box = phf_geom_points_box(ctrl, n_ctrl);
    /* viol_begin's candidates */
    memset(cand, 0, sizeof cand);
    for (i = 0; i < map->n_rects; ++i)
        if (phf_box_rect_dist(&box, &map->rect[i]) <= r) cand[i / 32] |= 1u << (i % 32);
    /* The area slack is concave: the control points bound it over the curve. */
    lb = phf_area_slack(map, ctrl[0]);
    for (i = 1; i < n_ctrl; ++i) lb = phf_min(lb, phf_area_slack(map, ctrl[i]));
    viol_curve(map, ctrl, n_ctrl, n_chords, r, margin, lb - allowance(ctrl, n_ctrl, map->area, 4) < margin, cand, out);
    return PHF_OK;
}

phf_status phf_bezier_violation(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                                phf_real margin, int n_chords, phf_violation *out)
{
    phf_status st;
    if (!out) return PHF_E_NULL;
    if ((st = phf_threat_map_validate(map)) != PHF_OK) return st;
    return phf_bezier_violation_trusted(map, ctrl, n_ctrl, r, margin, n_chords, out);
}

/* The planner's clearance term (phf_internal_geom.h): the screen's
 * verdicts, rectangle by rectangle, then the graded violation against the
 * rectangles it could not prove clear.  Each rectangle is decided as
 * curve_vs_rects decides it (box first, then the end points, then the
 * branch and bound), and the searches share one work budget in index
 * order, so that when no rectangle fails the run is the screen's own.
 * The caller's region leaves out only rectangles that the box test would
 * dismiss, and its in_area only the curves that curve_in_area passes at
 * once: neither changes a verdict or the budget.  The frame stays small
 * (the branch and bound below it is large). */
/* The area part of the screen: 1 unless curve_in_area proves the curve
 * inside with margin; first from the control points' box b (the least
 * slack of the control points is that of the box's sides, rounding being
 * monotone, its allowance the points' magnitude mag and the area's).  Not
 * inlined: its curve check record would sit in the caller's frame, on the
 * deepest stack chain (phf_bezier_screened_violation, viol_curve, ...). */
static PHF_NOINLINE int area_unproven(const phf_threat_map *map, const phf_vec2 *ctrl, int n, const phf_box *b,
                                       phf_real mag, phf_real margin, int max_depth)
{
    phf_curve_check cc;
    phf_real lb = phf_box_area_slack(map, b);
    phf_real area_mag = phf_max(phf_max(mag, phf_max(phf_fabs(map->area[0]), phf_fabs(map->area[1]))),
                                phf_max(phf_fabs(map->area[2]), phf_fabs(map->area[3])));
    if (lb - ALLOWANCE_REL * area_mag >= margin) return 0;
    curve_in_area(map, ctrl, n, margin, max_depth, &cc);
    return cc.verdict != PHF_VERDICT_CLEAR;
}

/* The rectangles of the screen, near[0..n_near-1] (NULL: all of them) in
 * index order: each one the box test, the end points and the branch and
 * bound (one shared budget) cannot prove at least r from the curve gets
 * its bit in cand.  Returns 1 if any did. */
static int rects_unproven(const phf_threat_map *map, const phf_vec2 *ctrl, int n, const phf_box *b, phf_real slack,
                          phf_real r, int max_depth, const short *near, int n_near, unsigned *cand)
{
    int i, k, pieces = 0, any = 0;
    memset(cand, 0, VIOL_WORDS * sizeof *cand);
    for (k = 0; k < (near ? n_near : map->n_rects); ++k) {
        const phf_rect *rc;
        i = near ? near[k] : k;
        rc = &map->rect[i];
        if (box_dismisses(b, rc, slack, r)) continue;
        if (!(phf_point_rect_sdist(ctrl[0], rc) < r) && !(phf_point_rect_sdist(ctrl[n - 1], rc) < r) &&
            rect_search_clear(ctrl, n, b, rc, r, max_depth, rect_allowance(rc, slack), &pieces))
            continue;
        cand[i / 32] |= 1u << (i % 32);
        any = 1;
    }
    return any;
}

phf_status phf_bezier_screened_violation(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl, phf_real r,
                                         phf_real margin, int max_depth, int n_chords, const phf_curve_region *reg,
                                         int *clear, phf_violation *out)
{
    unsigned cand[VIOL_WORDS];
    phf_real mag;
    phf_box b;
    const short *near = NULL;
    int area_on = 0, any, n_near = 0;
    phf_status st;
    if (!clear || !out) return PHF_E_NULL;
    *clear = 0;
    if (!map) return PHF_E_NULL;
    if ((st = phf_geom_check_viol_nums(r, margin)) != PHF_OK) return st;
    if ((st = ctrl_box(ctrl, n_ctrl, &b, &mag)) != PHF_OK) return st;
    if (max_depth < 0 || max_depth > PHF_GEOM_MAX_DEPTH || n_chords < 1 || n_chords > PHF_GEOM_MAX_SAMPLES ||
        (reg && (reg->n_near < 0 || reg->n_near > map->n_rects)))
        return PHF_E_BAD_ARG;
    /* Control points inside the region: its list and area verdict hold. */
    if (reg && !(b.x0 < reg->lo.x) && !(b.y0 < reg->lo.y) && !(b.x1 > reg->hi.x) && !(b.y1 > reg->hi.y)) {
        near = reg->near;
        n_near = reg->n_near;
    } else {
        reg = NULL;
    }
    if (!reg || !reg->in_area) area_on = area_unproven(map, ctrl, n_ctrl, &b, mag, margin, max_depth);
    /* slack: allowance(ctrl, n_ctrl, NULL, 0) */
    any = rects_unproven(map, ctrl, n_ctrl, &b, ALLOWANCE_REL * mag, r, max_depth, near, n_near, cand);
    *clear = !area_on && !any;
    if (*clear) {
        out->rect_worst = out->rect_total = out->area_worst = PHF_R(0.0);
        out->rect = -1;
        return PHF_OK;
    }
    viol_curve(map, ctrl, n_ctrl, n_chords, r, margin, area_on, cand, out);
    return PHF_OK;
}
