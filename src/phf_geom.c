/*
 * phf_geom.c -- threat map geometry (see phf_geom.h): validation, exact
 * point and segment distances to rectangles, segment clearance and area
 * tests, graded violations of polylines.  The module's other files:
 * phf_geom_curve.c (Bezier curves: certified clearance by de Casteljau
 * branch and bound, the planner's screen, graded violations) and
 * phf_geom_radar.c (the radar cost); what they share is in
 * phf_internal_geom.h.
 */
#include "phf/phf_geom.h"
#include "phf_internal_geom.h"

size_t phf_sizeof_rect(void) { return sizeof(phf_rect); }
size_t phf_sizeof_radar(void) { return sizeof(phf_radar); }
size_t phf_sizeof_threat_map(void) { return sizeof(phf_threat_map); }

/* ---- Validation ---------------------------------------------------------- */
static int box_ok(phf_real x0, phf_real y0, phf_real x1, phf_real y1)
{
    return !(x0 > x1) && !(y0 > y1);
}

static phf_status check_rect(const phf_rect *r)
{
    if (!r) return PHF_E_NULL;
    if (!phf_isfinite(r->xmin) || !phf_isfinite(r->ymin) || !phf_isfinite(r->xmax) || !phf_isfinite(r->ymax))
        return PHF_E_NONFINITE;
    if (!box_ok(r->xmin, r->ymin, r->xmax, r->ymax)) return PHF_E_BAD_ARG;
    if (r->type != PHF_RECT_OBSTACLE && r->type != PHF_RECT_NO_FLY) return PHF_E_BAD_ARG;
    return PHF_OK;
}

phf_status phf_threat_map_validate(const phf_threat_map *map)
{
    int i;
    phf_status st;
    if (!map) return PHF_E_NULL;
    for (i = 0; i < 4; ++i)
        if (!phf_isfinite(map->area[i])) return PHF_E_NONFINITE;
    if (!box_ok(map->area[0], map->area[1], map->area[2], map->area[3])) return PHF_E_BAD_ARG;
    if (map->n_rects < 0 || map->n_radars < 0) return PHF_E_BAD_ARG;
    if (map->n_rects > PHF_MAX_OBSTACLES || map->n_radars > PHF_MAX_RADARS) return PHF_E_CAPACITY;
    for (i = 0; i < map->n_rects; ++i)
        if ((st = check_rect(&map->rect[i])) != PHF_OK) return st;
    for (i = 0; i < map->n_radars; ++i)
        if ((st = phf_geom_check_radar(&map->radar[i])) != PHF_OK) return st;
    return PHF_OK;
}

phf_status phf_geom_check_points(const phf_vec2 *p, int n, int n_min, int n_max)
{
    int i;
    if (!p) return PHF_E_NULL;
    if (n < n_min || n > n_max) return PHF_E_BAD_ARG;
    for (i = 0; i < n; ++i)
        if (!phf_v2_isfinite(p[i])) return PHF_E_NONFINITE;
    return PHF_OK;
}

phf_status phf_geom_check_ctrl(const phf_vec2 *ctrl, int n_ctrl)
{
    return phf_geom_check_points(ctrl, n_ctrl, 2, PHF_GEOM_MAX_BEZIER_POINTS);
}

/* ---- Exact point and segment distances ------------------------------------ */
static phf_real point_rect_dist(phf_vec2 p, const phf_rect *r)
{
    phf_real dx = phf_outside_gap(p.x, r->xmin, r->xmax), dy = phf_outside_gap(p.y, r->ymin, r->ymax);
    return phf_sqrt(dx * dx + dy * dy);
}

phf_real phf_point_rect_sdist(phf_vec2 p, const phf_rect *r)
{
    phf_real d = point_rect_dist(p, r);
    if (d > PHF_R(0.0)) return d;
    return -phf_box_slack(p, r->xmin, r->ymin, r->xmax, r->ymax);
}

/* Distance from q to the segment a + t (b - a), t in [0, 1]; *t_out the foot. */
static phf_real point_segment_dist(phf_vec2 q, phf_vec2 a, phf_vec2 b, phf_real *t_out)
{
    phf_vec2 d = phf_v2_sub(b, a), w = phf_v2_sub(q, a);
    phf_real dd = phf_v2_dot(d, d), t = PHF_R(0.0);
    if (dd > PHF_R(0.0)) t = phf_clamp(phf_v2_dot(w, d) / dd, PHF_R(0.0), PHF_R(1.0));
    *t_out = t;
    return phf_v2_norm(phf_v2_sub(w, phf_v2_scale(d, t)));
}

/* Exact segment-rectangle distance: 0 if they meet, else the least of the
 * endpoint-to-rectangle and corner-to-segment distances (two disjoint convex
 * polygons are closest at a vertex of one of them). *t_out: the witness. */
static phf_real segment_rect_dist(phf_vec2 a, phf_vec2 b, const phf_rect *r, phf_real *t_out)
{
    phf_vec2 corner[4];
    phf_real best, d, t;
    int k;
    if (phf_segment_meets_box(a, b, r->xmin, r->ymin, r->xmax, r->ymax, &t)) { *t_out = t; return PHF_R(0.0); }
    best = point_rect_dist(a, r); *t_out = PHF_R(0.0);
    d = point_rect_dist(b, r);
    if (d < best) { best = d; *t_out = PHF_R(1.0); }
    corner[0] = phf_v2(r->xmin, r->ymin); corner[1] = phf_v2(r->xmax, r->ymin);
    corner[2] = phf_v2(r->xmax, r->ymax); corner[3] = phf_v2(r->xmin, r->ymax);
    for (k = 0; k < 4; ++k) {
        d = point_segment_dist(corner[k], a, b, &t);
        if (d < best) { best = d; *t_out = t; }
    }
    return best;
}

/* Minimum over the segment of the signed distance.  Where the segment meets
 * the rectangle the signed distance is g = max(x0 - x, x - x1, y0 - y, y - y1)
 * (and g > 0 outside), a convex piecewise-linear function of t whose minimum
 * is at an endpoint or where two of the four lines cross. */
phf_real phf_geom_segment_rect_sdist(phf_vec2 a, phf_vec2 b, const phf_rect *r, phf_real *t_out)
{
    phf_real al[4], be[4], cand[8], best = PHF_R(0.0), bt = PHF_R(0.0);
    phf_real d = segment_rect_dist(a, b, r, t_out);
    int i, j, k, n = 2;
    if (d > PHF_R(0.0)) return d;
    al[0] = r->xmin - a.x; be[0] = -(b.x - a.x);
    al[1] = a.x - r->xmax; be[1] = b.x - a.x;
    al[2] = r->ymin - a.y; be[2] = -(b.y - a.y);
    al[3] = a.y - r->ymax; be[3] = b.y - a.y;
    cand[0] = PHF_R(0.0); cand[1] = PHF_R(1.0);
    for (i = 0; i < 4; ++i)
        for (j = i + 1; j < 4; ++j) {
            phf_real db = be[i] - be[j];
            if (db > PHF_R(0.0) || db < PHF_R(0.0)) {
                phf_real t = (al[j] - al[i]) / db;
                if (t > PHF_R(0.0) && t < PHF_R(1.0) && n < 8) cand[n++] = t;
            }
        }
    for (k = 0; k < n; ++k) {
        phf_real g = al[0] + be[0] * cand[k];
        for (i = 1; i < 4; ++i) g = phf_max(g, al[i] + be[i] * cand[k]);
        if (k == 0 || g < best) { best = g; bt = cand[k]; }
    }
    if (best < PHF_R(0.0)) { *t_out = bt; return best; }
    return PHF_R(0.0);
}

phf_status phf_point_rect_distance(phf_vec2 p, const phf_rect *rect, phf_real *dist)
{
    phf_status st;
    if (!dist) return PHF_E_NULL;
    if ((st = check_rect(rect)) != PHF_OK) return st;
    if (!phf_v2_isfinite(p)) return PHF_E_NONFINITE;
    *dist = point_rect_dist(p, rect);
    return PHF_OK;
}

phf_status phf_point_rect_signed_distance(phf_vec2 p, const phf_rect *rect, phf_real *sdist)
{
    phf_status st;
    if (!sdist) return PHF_E_NULL;
    if ((st = check_rect(rect)) != PHF_OK) return st;
    if (!phf_v2_isfinite(p)) return PHF_E_NONFINITE;
    *sdist = phf_point_rect_sdist(p, rect);
    return PHF_OK;
}

static phf_status check_segment_rect(phf_vec2 a, phf_vec2 b, const phf_rect *rect, const phf_real *out)
{
    phf_status st;
    if (!out) return PHF_E_NULL;
    if ((st = check_rect(rect)) != PHF_OK) return st;
    if (!phf_v2_isfinite(a) || !phf_v2_isfinite(b)) return PHF_E_NONFINITE;
    return PHF_OK;
}

phf_status phf_segment_rect_distance(phf_vec2 a, phf_vec2 b, const phf_rect *rect, phf_real *dist)
{
    phf_real t;
    phf_status st = check_segment_rect(a, b, rect, dist);
    if (st != PHF_OK) return st;
    *dist = segment_rect_dist(a, b, rect, &t);
    return PHF_OK;
}

phf_status phf_segment_rect_signed_distance(phf_vec2 a, phf_vec2 b, const phf_rect *rect, phf_real *sdist)
{
    phf_real t;
    phf_status st = check_segment_rect(a, b, rect, sdist);
    if (st != PHF_OK) return st;
    *sdist = phf_geom_segment_rect_sdist(a, b, rect, &t);
    return PHF_OK;
}

/* ---- Segment clearance and area ------------------------------------------ */
phf_status phf_segment_clearance(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real r,
                                 phf_curve_check *out)
{
    phf_status st;
    int i;
    if (!out) return PHF_E_NULL;
    if ((st = phf_threat_map_validate(map)) != PHF_OK) return st;
    if (!phf_v2_isfinite(a) || !phf_v2_isfinite(b) || !phf_isfinite(r)) return PHF_E_NONFINITE;
    if (r < PHF_R(0.0)) return PHF_E_BAD_ARG;
    phf_curve_check_init(out, PHF_GEOM_FAR);
    for (i = 0; i < map->n_rects; ++i) {
        phf_real t, d = phf_geom_segment_rect_sdist(a, b, &map->rect[i], &t);
        if (d < out->upper) { out->upper = d; out->lower = d; out->rect = i; out->t = t; }
    }
    out->verdict = out->upper < r ? PHF_VERDICT_VIOLATED : PHF_VERDICT_CLEAR;
    return PHF_OK;
}

phf_status phf_point_area_slack(const phf_threat_map *map, phf_vec2 p, phf_real *slack)
{
    phf_status st;
    if (!slack) return PHF_E_NULL;
    if ((st = phf_threat_map_validate(map)) != PHF_OK) return st;
    if (!phf_v2_isfinite(p)) return PHF_E_NONFINITE;
    *slack = phf_area_slack(map, p);
    return PHF_OK;
}

phf_status phf_segment_in_area(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real margin,
                               phf_curve_check *out)
{
    phf_status st;
    phf_real sa, sb;
    if (!out) return PHF_E_NULL;
    if ((st = phf_threat_map_validate(map)) != PHF_OK) return st;
    if (!phf_v2_isfinite(a) || !phf_v2_isfinite(b) || !phf_isfinite(margin)) return PHF_E_NONFINITE;
    sa = phf_area_slack(map, a);
    sb = phf_area_slack(map, b);
    phf_curve_check_init(out, sa);
    if (sb < sa) { out->lower = sb; out->upper = sb; out->t = PHF_R(1.0); }
    out->verdict = out->upper < margin ? PHF_VERDICT_VIOLATED : PHF_VERDICT_CLEAR;
    return PHF_OK;
}

/* ---- Boxes (phf_internal_geom.h) ------------------------------------------- */
phf_box phf_geom_points_box(const phf_vec2 *p, int n)
{
    phf_box b;
    int i;
    b.x0 = b.x1 = p[0].x;
    b.y0 = b.y1 = p[0].y;
    for (i = 1; i < n; ++i) {
        b.x0 = phf_min(b.x0, p[i].x); b.x1 = phf_max(b.x1, p[i].x);
        b.y0 = phf_min(b.y0, p[i].y); b.y1 = phf_max(b.y1, p[i].y);
    }
    return b;
}

/* ---- Graded violation -------------------------------------------------------- */
typedef struct viol_acc {
    phf_real worst[PHF_MAX_OBSTACLES];  /* per rectangle: max(0, r - signed distance) */
    int cand[PHF_MAX_OBSTACLES];        /* the rectangles closer than r to the path's box */
    int n_cand;
    phf_real area_worst;
} viol_acc;

static void viol_begin(const phf_threat_map *map, const phf_box *box, phf_real r, viol_acc *acc)
{
    int i;
    acc->n_cand = 0;
    acc->area_worst = PHF_R(0.0);
    for (i = 0; i < map->n_rects; ++i) {
        acc->worst[i] = PHF_R(0.0);
        if (phf_box_rect_dist(box, &map->rect[i]) <= r) acc->cand[acc->n_cand++] = i;
    }
}

static void viol_vertex(const phf_threat_map *map, phf_vec2 p, phf_real margin, viol_acc *acc)
{
    acc->area_worst = phf_max(acc->area_worst, margin - phf_area_slack(map, p));
}

static void viol_edge(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real r, viol_acc *acc)
{
    phf_box e = phf_box_of_2(a, b);
    int k;
    for (k = 0; k < acc->n_cand; ++k) {
        int j = acc->cand[k];
        phf_real t, pen;
        if (!(phf_box_rect_dist(&e, &map->rect[j]) <= r)) continue;   /* <=: at r = 0 a box that touches counts */
        pen = r - phf_geom_segment_rect_sdist(a, b, &map->rect[j], &t);
        if (pen > acc->worst[j]) acc->worst[j] = pen;
    }
}

static void viol_end(const phf_threat_map *map, const viol_acc *acc, phf_violation *out)
{
    int i;
    out->rect_worst = PHF_R(0.0);
    out->rect_total = PHF_R(0.0);
    out->rect = -1;
    out->area_worst = acc->area_worst;
    for (i = 0; i < map->n_rects; ++i) {
        out->rect_total += acc->worst[i];
        if (acc->worst[i] > out->rect_worst) { out->rect_worst = acc->worst[i]; out->rect = i; }
    }
}

phf_status phf_polyline_violation_trusted(const phf_threat_map *map, const phf_vec2 *pts, int n_pts, phf_real r,
                                          phf_real margin, phf_violation *out)
{
    viol_acc acc;
    phf_box box;
    int i;
    phf_status st;
    if (!out) return PHF_E_NULL;
    if ((st = phf_geom_check_viol_nums(r, margin)) != PHF_OK) return st;
    if ((st = phf_geom_check_points(pts, n_pts, 1, 0x7fffffff)) != PHF_OK) return st;
    box = phf_geom_points_box(pts, n_pts);
    viol_begin(map, &box, r, &acc);
    viol_vertex(map, pts[0], margin, &acc);
    if (n_pts == 1) viol_edge(map, pts[0], pts[0], r, &acc);
    for (i = 1; i < n_pts; ++i) {
        viol_vertex(map, pts[i], margin, &acc);
        viol_edge(map, pts[i - 1], pts[i], r, &acc);
    }
    viol_end(map, &acc, out);
    return PHF_OK;
}

phf_status phf_polyline_violation(const phf_threat_map *map, const phf_vec2 *pts, int n_pts, phf_real r,
                                  phf_real margin, phf_violation *out)
{
    phf_status st = phf_threat_map_validate(map);
    if (st != PHF_OK) return st;
    return phf_polyline_violation_trusted(map, pts, n_pts, r, margin, out);
}
