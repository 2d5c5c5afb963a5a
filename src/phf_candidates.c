/* phf_candidates.c -- candidate waypoints: improved Delaunay edges, outer
 * candidates between the threat field and the area boundary, inset corners
 * (see phf_graph.h, Part 2). */
#include "phf/phf_graph.h"
#include "phf_internal_screen.h"

/* Number of threats (rectangles, then radars). */
static int n_threats(const phf_threat_map *map) { return map->n_rects + map->n_radars; }

static int is_radar(const phf_threat_map *map, int k) { return k >= map->n_rects; }

static phf_vec2 threat_centre(const phf_threat_map *map, int k)
{
    if (is_radar(map, k)) return map->radar[k - map->n_rects].center;
    return phf_v2(PHF_R(0.5) * (map->rect[k].xmin + map->rect[k].xmax),
                  PHF_R(0.5) * (map->rect[k].ymin + map->rect[k].ymax));
}

/* Distance s >= 0 along the unit direction u from threat k's centre at which
 * the point centre + s u is at Euclidean distance `clear` (>= 0) from the
 * threat; clear = 0 gives where the ray leaves it (its size along u).
 * Rectangle of half-sides hx, hy: with ax = |u.x|, ay = |u.y| the distance
 * is |(max(0, ax s - hx), max(0, ay s - hy))|, non-decreasing in s. */
static phf_real reach(const phf_threat_map *map, int k, phf_vec2 u, phf_real clear)
{
    const phf_rect *r;
    phf_real hx, hy, ax, ay, sx, sy, s1, b, c;
    if (is_radar(map, k)) return map->radar[k - map->n_rects].radius + clear;
    r = &map->rect[k];
    hx = PHF_R(0.5) * (r->xmax - r->xmin);
    hy = PHF_R(0.5) * (r->ymax - r->ymin);
    ax = phf_fabs(u.x);
    ay = phf_fabs(u.y);
    /* Exit through the x faces first (sx <= sy), or swap the roles. */
    sx = ax > PHF_R(0.0) ? hx / ax : PHF_R(-1.0);
    sy = ay > PHF_R(0.0) ? hy / ay : PHF_R(-1.0);
    if (sx < PHF_R(0.0) || (sy >= PHF_R(0.0) && sy < sx)) {
        phf_real t = ax; ax = ay; ay = t;
        t = hx; hx = hy; hy = t;
        t = sx; sx = sy; sy = t;
    }
    /* Distance |ax s - hx| from the exit face while ay s <= hy. */
    s1 = (hx + clear) / ax;
    if (sy < PHF_R(0.0) || ay * s1 <= hy) return s1;
    /* Beyond the corner: (ax s - hx)^2 + (ay s - hy)^2 = clear^2, ax^2 + ay^2 = 1,
     * the larger root. */
    b = ax * hx + ay * hy;
    c = hx * hx + hy * hy - clear * clear;
    return b + phf_sqrt(phf_max(b * b - c, PHF_R(0.0)));
}

/* Every point of the segment p-q keeps clearance rs from every rectangle
 * (of near[0 .. n_near - 1] when near is not NULL: see shrink_to_free) and
 * from the area boundary; the latter up to 1e-9 km, so that the rounding of
 * "area side + rs" (the inset corners and boundary ends) does not reject a
 * point placed there on purpose.  p == q tests a point.  The map was
 * checked by phf_candidates_build. */
static int span_free(const phf_threat_map *map, phf_vec2 p, phf_vec2 q, phf_real rs, const short *near, int n_near)
{
    return phf_screen_segment_free(map, p, q, rs, rs - PHF_R(1e-9), near, n_near);
}

/* Moves *end towards the free point p until the segment p-*end is free:
 * "free" is monotone in the length of a segment from p (the rectangles and
 * the outside of the area are convex), so bisection finds the farthest
 * free point, to 2^-60 of |*end - p|.  Every segment tried lies in the box
 * of p and *end, so only the rectangles near that box are tested. */
static void shrink_to_free(const phf_threat_map *map, phf_vec2 p, phf_vec2 *end, phf_real rs)
{
    short near[PHF_MAX_OBSTACLES];
    phf_vec2 d = phf_v2_sub(*end, p);
    phf_real lo = PHF_R(0.0), hi = PHF_R(1.0);
    int it, n_near = phf_screen_near_rects(map, p, *end, rs, near);
    if (span_free(map, p, *end, rs, near, n_near)) return;
    for (it = 0; it < 60; ++it) {
        phf_real mid = PHF_R(0.5) * (lo + hi);
        if (span_free(map, p, phf_v2_add(p, phf_v2_scale(d, mid)), rs, near, n_near)) lo = mid;
        else hi = mid;
    }
    *end = phf_v2_add(p, phf_v2_scale(d, lo));
}

static phf_status push(phf_candidates *out, phf_vec2 a, phf_vec2 b, phf_real lambda, int kind,
                       int t0, int t1)
{
    phf_candidate *c;
    if (out->n >= PHF_MAX_CANDIDATES) return PHF_E_CAPACITY;
    c = &out->c[out->n++];
    c->a = a;
    c->b = b;
    c->lambda = lambda;
    c->p = phf_v2_add(a, phf_v2_scale(phf_v2_sub(b, a), lambda));
    c->kind = kind;
    c->threat[0] = t0;
    c->threat[1] = t1;
    return PHF_OK;
}

/* The candidate of the Delaunay edge between threats i and j, if any. */
static phf_status edge_candidate(const phf_threat_map *map, int i, int j, phf_real rs, phf_candidates *out)
{
    phf_vec2 ci = threat_centre(map, i), cj = threat_centre(map, j), u, a, b, p;
    phf_real len = phf_v2_norm(phf_v2_sub(cj, ci)), ti, tj, si, sj, sp, lam, lab;
    if (!(len > PHF_R(0.0))) return PHF_OK;
    u = phf_v2_scale(phf_v2_sub(cj, ci), PHF_R(1.0) / len);
    ti = reach(map, i, u, PHF_R(0.0));
    tj = reach(map, j, phf_v2_scale(u, PHF_R(-1.0)), PHF_R(0.0));
    /* Too narrow for the formation (the paper's rule; the interval test
     * below implies it, since si >= ti + rs and len - sj >= tj + rs). */
    if (len - ti - tj < PHF_R(2.0) * rs) return PHF_OK;
    si = reach(map, i, u, rs);
    sj = len - reach(map, j, phf_v2_scale(u, PHF_R(-1.0)), rs);
    if (si > sj) return PHF_OK;
    sp = ti + tj > PHF_R(0.0) ? len * ti / (ti + tj) : PHF_R(0.5) * len;
    sp = phf_clamp(sp, si, sj);
    a = phf_v2_add(ci, phf_v2_scale(u, si));
    b = phf_v2_add(ci, phf_v2_scale(u, sj));
    p = phf_v2_add(ci, phf_v2_scale(u, sp));
    if (!span_free(map, p, p, rs, NULL, 0)) return PHF_OK;
    /* Other rectangles (or the area boundary) may cut into [a, b]. */
    shrink_to_free(map, p, &a, rs);
    shrink_to_free(map, p, &b, rs);
    lab = phf_v2_norm(phf_v2_sub(b, a));
    lam = lab > PHF_R(0.0) ? phf_clamp(phf_v2_norm(phf_v2_sub(p, a)) / lab, PHF_R(0.0), PHF_R(1.0)) : PHF_R(0.0);
    return push(out, a, b, lam, PHF_VERTEX_DELAUNAY, i, j);
}

/* Distance from the segment a-b to threat k (a radar as its disc). */
static phf_real segment_threat_distance(const phf_threat_map *map, int k, phf_vec2 a, phf_vec2 b)
{
    phf_real d = PHF_R(0.0);
    if (is_radar(map, k)) {
        const phf_radar *r = &map->radar[k - map->n_rects];
        phf_rect c;   /* the centre, as a rectangle of zero size */
        c.xmin = c.xmax = r->center.x;
        c.ymin = c.ymax = r->center.y;
        c.type = PHF_RECT_OBSTACLE;
        if (phf_segment_rect_distance(a, b, &c, &d) != PHF_OK) return PHF_R(0.0);
        return phf_max(d - r->radius, PHF_R(0.0));
    }
    if (phf_segment_rect_distance(a, b, &map->rect[k], &d) != PHF_OK) return PHF_R(0.0);
    return d;
}

/* The outer candidate of threat i in the axis direction u, if any.  The
 * span runs along the ray from the threat's centre, from safety_radius
 * beyond the threat to the area boundary inset by safety_radius, clipped
 * to the inset area: a threat may lie partly or wholly outside the area
 * (phf_geom.h), and then its ray runs outside the inset area (no
 * candidate: its cross coordinate is outside) or enters it from outside
 * (the span starts where the ray enters the inset area). */
static phf_status outer_candidate(const phf_threat_map *map, int i, phf_vec2 u, phf_real rs, phf_candidates *out)
{
    phf_vec2 ci = threat_centre(map, i), a, b;
    phf_real s0 = reach(map, i, u, rs), s1, s_in, cross_lo, cross_hi, cross;
    int k;
    /* Distances along u to where the ray enters (s_in) and leaves (s1) the
     * inset area, and the inset range of the cross coordinate. */
    if (u.x > PHF_R(0.0)) {
        s1 = map->area[2] - rs - ci.x;  s_in = map->area[0] + rs - ci.x;
    } else if (u.x < PHF_R(0.0)) {
        s1 = ci.x - (map->area[0] + rs);  s_in = ci.x - (map->area[2] - rs);
    } else if (u.y > PHF_R(0.0)) {
        s1 = map->area[3] - rs - ci.y;  s_in = map->area[1] + rs - ci.y;
    } else {
        s1 = ci.y - (map->area[1] + rs);  s_in = ci.y - (map->area[3] - rs);
    }
    if (u.x > PHF_R(0.0) || u.x < PHF_R(0.0)) {
        cross = ci.y; cross_lo = map->area[1] + rs; cross_hi = map->area[3] - rs;
    } else {
        cross = ci.x; cross_lo = map->area[0] + rs; cross_hi = map->area[2] - rs;
    }
    if (!(cross >= cross_lo && cross <= cross_hi)) return PHF_OK;
    s0 = phf_max(s0, s_in);
    if (!(s1 >= s0)) return PHF_OK;
    a = phf_v2_add(ci, phf_v2_scale(u, s0));
    b = phf_v2_add(ci, phf_v2_scale(u, s1));
    for (k = 0; k < n_threats(map); ++k)
        if (k != i && segment_threat_distance(map, k, a, b) < rs) return PHF_OK;
    return push(out, a, b, PHF_R(0.5), PHF_VERTEX_OUTER, i, -1);
}

phf_status phf_candidates_build(const phf_threat_map *map, phf_real safety_radius, phf_delaunay *dt,
                                phf_candidates *out)
{
    static const phf_real axis[4][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
    phf_vec2 pts[PHF_MAX_THREATS];
    phf_status st;
    int nt, k, e;
    if (map == NULL || dt == NULL || out == NULL) return PHF_E_NULL;
    st = phf_threat_map_validate(map);
    if (st != PHF_OK) return st;
    if (!phf_isfinite(safety_radius)) return PHF_E_NONFINITE;
    if (safety_radius < PHF_R(0.0)) return PHF_E_BAD_ARG;
    out->n = 0;
    nt = n_threats(map);
    for (k = 0; k < nt; ++k) pts[k] = threat_centre(map, k);

    /* Delaunay edges (for collinear centres the chain along the line; none
     * for fewer than two distinct centres). */
    st = phf_delaunay_build(dt, pts, nt);
    for (e = 0; st == PHF_OK && e < dt->n_edges; ++e)
        st = edge_candidate(map, dt->edges[2 * e], dt->edges[2 * e + 1], safety_radius, out);
    for (k = 0; k < nt && st == PHF_OK; ++k)
        for (e = 0; e < 4 && st == PHF_OK; ++e)
            st = outer_candidate(map, k, phf_v2(axis[e][0], axis[e][1]), safety_radius, out);
    for (e = 0; e < 4 && st == PHF_OK; ++e) {
        phf_vec2 c = phf_v2(e & 1 ? map->area[2] - safety_radius : map->area[0] + safety_radius,
                            e & 2 ? map->area[3] - safety_radius : map->area[1] + safety_radius);
        if (span_free(map, c, c, safety_radius, NULL, 0))
            st = push(out, c, c, PHF_R(0.0), PHF_VERTEX_CORNER, -1, -1);
    }
    if (st != PHF_OK) out->n = 0;
    return st;
}

size_t phf_sizeof_candidates(void) { return sizeof(phf_candidates); }
