/* phf_screen.c -- threat screens for straight legs: the graph's edge tests
 * and costs, and stage 1's per-leg violation and radar cost, with the
 * rectangles and radars that cannot matter dismissed by bounding boxes
 * (and by the line through a leg; see phf_internal_screen.h).  The exact measures themselves are
 * phf_geom.h's: nothing here computes a distance or a radar integral of
 * its own, so the answers are those of the public functions. */
#include "phf_internal_screen.h"
#include "phf_internal_geom.h"

/* Indices are stored as short. */
typedef char phf_screen_index_fits[(PHF_MAX_OBSTACLES <= 32767 && PHF_MAX_RADARS <= 32767 &&
                                    PHF_MAX_WAYPOINTS <= 32767) ? 1 : -1];

/* Bounding boxes (phf_box_of_2 and this): min and max are exact, so any
 * order of the points gives the bits of phf_geom.c's own boxes. */
static phf_box box_union(phf_box a, phf_box b)
{
    a.x0 = phf_min(a.x0, b.x0); a.x1 = phf_max(a.x1, b.x1);
    a.y0 = phf_min(a.y0, b.y0); a.y1 = phf_max(a.y1, b.y1);
    return a;
}

static phf_real abs_max(phf_real m, phf_real a, phf_real b) { return phf_max(m, phf_max(phf_fabs(a), phf_fabs(b))); }

/* Rounding allowance of the box dismissals, km: the exact segment measures
 * err by some ulps of the largest coordinate involved (~1e-16 relative);
 * 1e-9 relative leaves ample room, and dismissing less never changes an
 * answer. */
static phf_real allowance(const phf_box *b, const phf_rect *r)
{
    phf_real m = abs_max(abs_max(PHF_R(1.0), b->x0, b->x1), b->y0, b->y1);
    if (r) m = abs_max(abs_max(m, r->xmin, r->xmax), r->ymin, r->ymax);
    return PHF_R(1e-9) * m;
}

/* phf_geom.c's box test box_rect_dist(b, r) <= rs (the distance from the
 * box to the rectangle from the same phf_box_rect_gaps, so the same
 * decisions; every
 * operation is monotone in the box, so a box inside another is never
 * found closer), without the square root where the gaps decide it: the
 * rounded sqrt(gx^2 + gy^2) is never below the larger gap (sqrt(fl(g * g))
 * = g while g * g does not underflow, and rounding is monotone), and is 0
 * when both are. */
static int box_rect_within(const phf_box *b, const phf_rect *r, phf_real rs)
{
    phf_vec2 gap = phf_box_rect_gaps(b, r);
    phf_real g = phf_max(gap.x, gap.y);
    if (g > rs && g > PHF_R(1e-150)) return 0;
    if (!(g > PHF_R(0.0))) return 1;            /* rs >= 0 */
    return phf_sqrt(gap.x * gap.x + gap.y * gap.y) <= rs;
}

/* Every segment inside the box keeps more than rs from the rectangle,
 * beyond the rounding of the exact measure: its verdict cannot be
 * "closer than rs". */
static int rect_far(const phf_box *b, const phf_rect *r, phf_real rs)
{
    phf_vec2 g = phf_box_rect_gaps(b, r);
    phf_real need;
    if (g.x * g.x + g.y * g.y < rs * rs) return 0;     /* near: no allowance needed to say so */
    need = rs + allowance(b, r);
    return g.x >= need || g.y >= need || g.x * g.x + g.y * g.y >= need * need;
}

/* The segment a-b misses the rectangle grown by `need` on every side
 * (Liang-Barsky against the grown box): then every point of it is more
 * than `need` from the rectangle in the max norm, so in the Euclidean one
 * too.  Callers pass need = clearance + twice the allowance, which covers
 * the rounding of this test and of the exact measure alike. */
static int segment_misses_grown(phf_vec2 a, phf_vec2 b, const phf_rect *r, phf_real need)
{
    phf_real t_in;
    return !phf_segment_meets_box(a, b, r->xmin - need, r->ymin - need, r->xmax + need, r->ymax + need, &t_in);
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
    phf_box bx = phf_box_of_2(a, b);
    phf_real need = rs + PHF_R(2.0) * allowance(&bx, r);
    return !(line && line_misses_grown(a, b, r, need)) && !segment_misses_grown(a, b, r, need);
}

/* The segment a-b surely crosses the interior of r, deeper than the
 * rounding: it meets r shrunk by twice the allowance on every side (the
 * grown-box test with a negative growth).  Its exact signed distance is
 * then negative. */
static int surely_enters(phf_vec2 a, phf_vec2 b, const phf_rect *r)
{
    phf_box bx = phf_box_of_2(a, b);
    phf_real shrink = PHF_R(2.0) * allowance(&bx, r);
    if (!(r->xmax - r->xmin > PHF_R(2.0) * shrink) || !(r->ymax - r->ymin > PHF_R(2.0) * shrink)) return 0;
    return !segment_misses_grown(a, b, r, -shrink);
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
    phf_box bx = phf_box_of_2(a, b);
    int i, n = 0;
    for (i = 0; i < map->n_rects; ++i)
        if (!rect_far(&bx, &map->rect[i], rs)) near[n++] = (short)i;
    return n;
}

int phf_screen_segment_free(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real rs, phf_real margin,
                            const short *near, int n_near)
{
    phf_box bx;
    int k, n = near ? n_near : map->n_rects;
    /* phf_segment_in_area: the slack is concave, its minimum at an end. */
    if (phf_min(phf_area_slack(map, a), phf_area_slack(map, b)) < margin) return 0;
    /* phf_segment_clearance starts from PHF_GEOM_FAR. */
    if (PHF_GEOM_FAR < rs) return 0;
    bx = phf_box_of_2(a, b);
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
    phf_box bx = phf_box_of_2(a, b);
    phf_real sum = PHF_R(0.0);
    int j;
    for (j = 0; j < map->n_radars; ++j) {
        phf_real c = PHF_R(0.0);
        if (!phf_disc_meets_box(map->radar[j].center, map->radar[j].radius, &bx)) continue;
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
        phf_box b = box_union(phf_box_of_2(lo[k], hi[k]), phf_box_of_2(lo[k + 1], hi[k + 1]));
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
            if (phf_disc_meets_box(map->radar[j].center, map->radar[j].radius + tol, &b))
                s->leg[j][s->n_leg[j]++] = (short)k;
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
    for (i = 0; i < n; ++i) area_worst = phf_max(area_worst, margin - phf_area_slack(map, p[i]));
    for (i = 1; i < n; ++i) {
        phf_box e = phf_box_of_2(p[i - 1], p[i]);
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
    phf_box all = phf_box_of_2(p[0], p[1]);
    phf_real sum = PHF_R(0.0);
    int j, k;
    for (k = 2; k < s->n; ++k) all = box_union(all, phf_box_of_2(p[k], p[k]));
    /* Radar by radar, legs in order, as phf_map_radar_cost_polyline sums;
     * a radar no leg's box reaches adds nothing either way. */
    for (j = 0; j < map->n_radars; ++j) {
        if (s->n_leg[j] == 0 || !phf_disc_meets_box(map->radar[j].center, map->radar[j].radius, &all)) continue;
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
        phf_box b = phf_box_of_2(p[k], p[k + 1]);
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
        s->in_area[k] = phf_box_area_slack(map, &b) >= margin + allowance(&b, &area);
    }
}

