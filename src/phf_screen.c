/* phf_screen.c -- threat screens for straight legs: the graph's edge tests
 * and costs, and stage 1's per-leg violation and radar cost, with the
 * rectangles and radars that cannot matter dismissed by bounding boxes
 * (and by the line through a leg; see phf_internal_screen.h).  The exact measures themselves are
 * phf_geom.h's: nothing here computes a distance or a radar integral of
 * its own, so the answers are those of the public functions. */
#include "phf_internal_screen.h"

/* Indices are stored as short. */
typedef char phf_screen_index_fits[(PHF_MAX_OBSTACLES <= 32767 && PHF_MAX_RADARS <= 32767 &&
                                    PHF_MAX_WAYPOINTS <= 32767) ? 1 : -1];

typedef struct box2 { phf_real x0, y0, x1, y1; } box2;

/* Bounding boxes: min and max are exact, so any order of the points gives
 * the bits of phf_geom.c's own boxes. */
static box2 box_of_2(phf_vec2 a, phf_vec2 b)
{
    box2 r;
    r.x0 = phf_min(a.x, b.x); r.x1 = phf_max(a.x, b.x);
    r.y0 = phf_min(a.y, b.y); r.y1 = phf_max(a.y, b.y);
    return r;
}

static box2 box_union(box2 a, box2 b)
{
    a.x0 = phf_min(a.x0, b.x0); a.x1 = phf_max(a.x1, b.x1);
    a.y0 = phf_min(a.y0, b.y0); a.y1 = phf_max(a.y1, b.y1);
    return a;
}

static phf_real outside_gap(phf_real v, phf_real lo, phf_real hi)
{
    return v < lo ? lo - v : (v > hi ? v - hi : PHF_R(0.0));
}

/* The disc of radius R + extra about the radar's centre meets the box
 * (extra = 0: phf_map_radar_cost_polyline's own test). */
static int disc_meets_box(const phf_radar *rad, const box2 *b, phf_real extra)
{
    phf_real gx = outside_gap(rad->center.x, b->x0, b->x1), gy = outside_gap(rad->center.y, b->y0, b->y1);
    phf_real R = rad->radius + extra;
    return gx * gx + gy * gy <= R * R;
}

static phf_real abs_max(phf_real m, phf_real a, phf_real b) { return phf_max(m, phf_max(phf_fabs(a), phf_fabs(b))); }

/* Rounding allowance of the box dismissals, km: the exact segment measures
 * err by some ulps of the largest coordinate involved (~1e-16 relative);
 * 1e-9 relative leaves ample room, and dismissing less never changes an
 * answer. */
static phf_real allowance(const box2 *b, const phf_rect *r)
{
    phf_real m = abs_max(abs_max(PHF_R(1.0), b->x0, b->x1), b->y0, b->y1);
    if (r) m = abs_max(abs_max(m, r->xmin, r->xmax), r->ymin, r->ymax);
    return PHF_R(1e-9) * m;
}

/* phf_geom.c's box test box_rect_dist(b, r) <= rs (the distance from the
 * box to the rectangle, the same operations, so the same decisions; every
 * operation is monotone in the box, so a box inside another is never
 * found closer), without the square root where the gaps decide it: the
 * rounded sqrt(gx^2 + gy^2) is never below the larger gap (sqrt(fl(g * g))
 * = g while g * g does not underflow, and rounding is monotone), and is 0
 * when both are. */
static int box_rect_within(const box2 *b, const phf_rect *r, phf_real rs)
{
    phf_real gx = phf_max(phf_max(r->xmin - b->x1, b->x0 - r->xmax), PHF_R(0.0));
    phf_real gy = phf_max(phf_max(r->ymin - b->y1, b->y0 - r->ymax), PHF_R(0.0));
    phf_real g = phf_max(gx, gy);
    if (g > rs && g > PHF_R(1e-150)) return 0;
    if (!(g > PHF_R(0.0))) return 1;            /* rs >= 0 */
    return phf_sqrt(gx * gx + gy * gy) <= rs;
}

/* Every segment inside the box keeps more than rs from the rectangle,
 * beyond the rounding of the exact measure: its verdict cannot be
 * "closer than rs". */
static int rect_far(const box2 *b, const phf_rect *r, phf_real rs)
{
    phf_real gx = phf_max(phf_max(r->xmin - b->x1, b->x0 - r->xmax), PHF_R(0.0));
    phf_real gy = phf_max(phf_max(r->ymin - b->y1, b->y0 - r->ymax), PHF_R(0.0));
    phf_real need;
    if (gx * gx + gy * gy < rs * rs) return 0;     /* near: no allowance needed to say so */
    need = rs + allowance(b, r);
    return gx >= need || gy >= need || gx * gx + gy * gy >= need * need;
}

/* The segment a-b misses the rectangle grown by `need` on every side
 * (Liang-Barsky against the grown box): then every point of it is more
 * than `need` from the rectangle in the max norm, so in the Euclidean one
 * too.  Callers pass need = clearance + twice the allowance, which covers
 * the rounding of this test and of the exact measure alike. */
static int segment_misses_grown(phf_vec2 a, phf_vec2 b, const phf_rect *r, phf_real need)
{
    phf_real lo = PHF_R(0.0), hi = PHF_R(1.0), o[2], d[2], mn[2], mx[2];
    int k;
    o[0] = a.x; o[1] = a.y; d[0] = b.x - a.x; d[1] = b.y - a.y;
    mn[0] = r->xmin - need; mn[1] = r->ymin - need; mx[0] = r->xmax + need; mx[1] = r->ymax + need;
    for (k = 0; k < 2; ++k) {
        if (!(d[k] > PHF_R(0.0)) && !(d[k] < PHF_R(0.0))) {
            if (o[k] < mn[k] || o[k] > mx[k]) return 1;
        } else {
            phf_real t1 = (mn[k] - o[k]) / d[k], t2 = (mx[k] - o[k]) / d[k];
            if (t1 > t2) { phf_real t = t1; t1 = t2; t2 = t; }
            lo = phf_max(lo, t1);
            hi = phf_min(hi, t2);
            if (lo > hi) return 1;
        }
    }
    return 0;
}

/* The line through a and b (a != b) keeps every corner of the rectangle,
 * so the whole rectangle, on one side and at least `need` away: the cross
 * products d x (c - a) all have one sign and square to >= need^2 |d|^2.
 * Rounding is some ulps of the coordinates' squares, far inside the
 * callers' allowance in need.  Undecided (0) unless need2 is finite: with
 * coordinates beyond ~1e81 km both squares could overflow to inf, and inf
 * >= inf proves nothing. */
static int line_misses_grown(phf_vec2 a, phf_vec2 b, const phf_rect *r, phf_real need)
{
    phf_real dx = b.x - a.x, dy = b.y - a.y, lo, hi, c, need2 = need * need * (dx * dx + dy * dy);
    c = dx * (r->ymin - a.y) - dy * (r->xmin - a.x); lo = hi = c;
    c = dx * (r->ymin - a.y) - dy * (r->xmax - a.x); lo = phf_min(lo, c); hi = phf_max(hi, c);
    c = dx * (r->ymax - a.y) - dy * (r->xmin - a.x); lo = phf_min(lo, c); hi = phf_max(hi, c);
    c = dx * (r->ymax - a.y) - dy * (r->xmax - a.x); lo = phf_min(lo, c); hi = phf_max(hi, c);
    if (!(need2 > PHF_R(0.0)) || !(need2 < (phf_real)HUGE_VAL)) return 0;
    return (lo > PHF_R(0.0) && lo * lo >= need2) || (hi < PHF_R(0.0) && hi * hi >= need2);
}

/* The exact measure of a-b against r can only find it closer than rs when
 * the segment comes near the rectangle: 0 when it provably does not (with
 * `line`, the line through it misses the rectangle by the margin; or the
 * segment misses the grown rectangle).  The line test pays where most
 * pairs pass beside a rectangle (stage 1's legs), not where they cross it
 * (the graph's blocked edges). */
static int may_come_closer(phf_vec2 a, phf_vec2 b, const phf_rect *r, phf_real rs, int line)
{
    box2 bx = box_of_2(a, b);
    phf_real need = rs + PHF_R(2.0) * allowance(&bx, r);
    return !(line && line_misses_grown(a, b, r, need)) && !segment_misses_grown(a, b, r, need);
}

/* The segment a-b surely crosses the interior of r, deeper than the
 * rounding: it meets r shrunk by twice the allowance on every side (the
 * grown-box test with a negative growth).  Its exact signed distance is
 * then negative. */
static int surely_enters(phf_vec2 a, phf_vec2 b, const phf_rect *r)
{
    box2 bx = box_of_2(a, b);
    phf_real shrink = PHF_R(2.0) * allowance(&bx, r);
    if (!(r->xmax - r->xmin > PHF_R(2.0) * shrink) || !(r->ymax - r->ymin > PHF_R(2.0) * shrink)) return 0;
    return !segment_misses_grown(a, b, r, -shrink);
}

/* phf_point_area_slack. */
static phf_real area_slack(const phf_threat_map *map, phf_vec2 p)
{
    return phf_min(phf_min(p.x - map->area[0], map->area[2] - p.x), phf_min(p.y - map->area[1], map->area[3] - p.y));
}

/* Signed distance segment-rectangle; the map is valid, so it cannot fail. */
static phf_real seg_sdist(phf_vec2 a, phf_vec2 b, const phf_rect *r)
{
    phf_real d = PHF_R(0.0);
    if (phf_segment_rect_signed_distance(a, b, r, &d) != PHF_OK) return PHF_R(-1e300);
    return d;
}

int phf_screen_near_rects(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real rs, short *near)
{
    box2 bx = box_of_2(a, b);
    int i, n = 0;
    for (i = 0; i < map->n_rects; ++i)
        if (!rect_far(&bx, &map->rect[i], rs)) near[n++] = (short)i;
    return n;
}

int phf_screen_segment_free(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real rs, phf_real margin,
                            const short *near, int n_near)
{
    box2 bx;
    int k, n = near ? n_near : map->n_rects;
    /* phf_segment_in_area: the slack is concave, its minimum at an end. */
    if (phf_min(area_slack(map, a), area_slack(map, b)) < margin) return 0;
    /* phf_segment_clearance starts from PHF_GEOM_FAR. */
    if (PHF_GEOM_FAR < rs) return 0;
    bx = box_of_2(a, b);
    for (k = 0; k < n; ++k) {
        const phf_rect *r = &map->rect[near ? near[k] : k];
        if (rect_far(&bx, r, rs) || !may_come_closer(a, b, r, rs, 0)) continue;
        /* Most blocked edges cross a rectangle: no need to measure how far. */
        if (rs > PHF_R(0.0) && surely_enters(a, b, r)) return 0;
        if (seg_sdist(a, b, r) < rs) return 0;
    }
    return 1;
}

phf_real phf_screen_segment_radar(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real d_min)
{
    box2 bx = box_of_2(a, b);
    phf_real sum = PHF_R(0.0);
    int j;
    for (j = 0; j < map->n_radars; ++j) {
        phf_real c = PHF_R(0.0);
        if (!disc_meets_box(&map->radar[j], &bx, PHF_R(0.0))) continue;
        if (phf_radar_cost_segment(&map->radar[j], a, b, d_min, &c) == PHF_OK) sum += c;
    }
    return sum;
}

void phf_leg_screen_build(phf_leg_screen *s, const phf_threat_map *map, const phf_vec2 *lo, const phf_vec2 *hi,
                          int n, phf_real r)
{
    unsigned char used[PHF_MAX_OBSTACLES];
    int i, j, k;
    s->n = n;
    s->r = r;
    s->n_near = 0;
    for (i = 0; i < map->n_rects; ++i) used[i] = 0u;
    for (j = 0; j < map->n_radars; ++j) s->n_leg[j] = 0;
    for (k = 0; k + 1 < n; ++k) {
        box2 b = box_union(box_of_2(lo[k], hi[k]), box_of_2(lo[k + 1], hi[k + 1]));
        phf_real tol;
        /* A vertex a + lambda (b - a) may round an ulp out of its interval's
         * box: widen the box by the allowance. */
        tol = allowance(&b, NULL);
        b.x0 -= tol; b.y0 -= tol; b.x1 += tol; b.y1 += tol;
        s->n_rect[k] = 0;
        /* The violation's own per-edge test is box_rect_within(edge, r), and
         * the edge's box lies inside b: a rectangle failing it for b fails
         * it for every edge (the same operations, monotone in the box).
         * Testing more rectangles than needed changes nothing. */
        for (i = 0; i < map->n_rects; ++i)
            if (box_rect_within(&b, &map->rect[i], r)) {
                s->rect[k][s->n_rect[k]++] = (short)i;
                used[i] = 1u;
            }
        /* A leg kept beyond the disc (plus the allowance) has an empty part
         * inside it: its closed-form cost is 0. */
        for (j = 0; j < map->n_radars; ++j)
            if (disc_meets_box(&map->radar[j], &b, tol)) s->leg[j][s->n_leg[j]++] = (short)k;
    }
    for (i = 0; i < map->n_rects; ++i)
        if (used[i]) s->near[s->n_near++] = (short)i;
}

void phf_leg_screen_violation(phf_leg_screen *s, const phf_threat_map *map, const phf_vec2 *p, phf_real margin,
                              phf_violation *out)
{
    int i, k, n = s->n;
    phf_real area_worst = PHF_R(0.0), r = s->r;
    for (k = 0; k < s->n_near; ++k) s->worst[s->near[k]] = PHF_R(0.0);
    for (i = 0; i < n; ++i) area_worst = phf_max(area_worst, margin - area_slack(map, p[i]));
    for (i = 1; i < n; ++i) {
        box2 e = box_of_2(p[i - 1], p[i]);
        for (k = 0; k < s->n_rect[i - 1]; ++k) {
            int j = s->rect[i - 1][k];
            phf_real pen;
            /* phf_polyline_violation's own test first, then one that
             * dismisses only pairs whose penetration is surely <= 0. */
            if (!box_rect_within(&e, &map->rect[j], r) || !may_come_closer(p[i - 1], p[i], &map->rect[j], r, 1))
                continue;
            pen = r - seg_sdist(p[i - 1], p[i], &map->rect[j]);
            if (pen > s->worst[j]) s->worst[j] = pen;
        }
    }
    /* Rectangles never tested have worst 0: adding them changes no bit. */
    out->rect_worst = PHF_R(0.0);
    out->rect_total = PHF_R(0.0);
    out->rect = -1;
    out->area_worst = area_worst;
    for (k = 0; k < s->n_near; ++k) {
        int j = s->near[k];
        out->rect_total += s->worst[j];
        if (s->worst[j] > out->rect_worst) { out->rect_worst = s->worst[j]; out->rect = j; }
    }
}

phf_real phf_leg_screen_radar(const phf_leg_screen *s, const phf_threat_map *map, const phf_vec2 *p,
                              phf_real d_min)
{
    box2 all = box_of_2(p[0], p[1]);
    phf_real sum = PHF_R(0.0);
    int j, k;
    for (k = 2; k < s->n; ++k) all = box_union(all, box_of_2(p[k], p[k]));
    /* Radar by radar, legs in order, as phf_map_radar_cost_polyline sums;
     * a radar no leg's box reaches adds nothing either way. */
    for (j = 0; j < map->n_radars; ++j) {
        if (s->n_leg[j] == 0 || !disc_meets_box(&map->radar[j], &all, PHF_R(0.0))) continue;
        for (k = 0; k < s->n_leg[j]; ++k) {
            int i = s->leg[j][k];
            phf_real c = PHF_R(0.0);
            if (phf_radar_cost_segment(&map->radar[j], p[i], p[i + 1], d_min, &c) == PHF_OK) sum += c;
        }
    }
    return sum;
}

void phf_leg_screen_build_curves(phf_leg_screen *s, const phf_threat_map *map, const phf_vec2 *p, int n,
                                 phf_real along, phf_real across, phf_real r, phf_real margin)
{
    phf_rect area;
    int j, k;
    s->n = n;
    s->r = r;
    s->n_near = 0;
    for (j = 0; j < map->n_radars; ++j) s->n_leg[j] = 0;
    area.xmin = map->area[0]; area.ymin = map->area[1]; area.xmax = map->area[2]; area.ymax = map->area[3];
    area.type = PHF_RECT_NO_FLY;
    for (k = 0; k + 1 < n; ++k) {
        /* The bounding box of the band: the chord's box grown by the
         * band's reach along each axis. */
        box2 b = box_of_2(p[k], p[k + 1]);
        phf_real dx = phf_fabs(p[k + 1].x - p[k].x), dy = phf_fabs(p[k + 1].y - p[k].y);
        phf_real gx = along * dx + across * dy, gy = along * dy + across * dx;
        b.x0 -= gx; b.y0 -= gy; b.x1 += gx; b.y1 += gy;
        s->lo[k] = phf_v2(b.x0, b.y0);
        s->hi[k] = phf_v2(b.x1, b.y1);
        /* rect_far keeps the allowance of the box and the rectangle
         * (1e-9 relative) beyond rs: far above phf_geom.c's (1e-12), so a
         * rectangle left out is one its box test dismisses for any box of
         * control points inside this one. */
        s->n_rect[k] = phf_screen_near_rects(map, s->lo[k], s->hi[k], r, s->rect[k]);
        /* The area slack is concave and its operations monotone: every
         * point of the box has at least the slack of the box's sides, and
         * this allowance (the area's coordinates included) covers the one
         * phf_bezier_in_area subtracts. */
        s->in_area[k] = phf_min(phf_min(b.x0 - area.xmin, area.xmax - b.x1), phf_min(b.y0 - area.ymin, area.ymax - b.y1))
                        >= margin + allowance(&b, &area);
    }
}

