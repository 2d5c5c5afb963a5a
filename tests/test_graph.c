/* test_graph.c -- shortest paths, candidate waypoints, the waypoint graph. */
#include <stddef.h>
#include "check_util.h"
#include "phf/phf_graph.h"

/* ---- Shortest paths ------------------------------------------------------ */
static phf_apsp g_apsp;   /* test-only: too large for the stack of a Check fork */
static phf_real g_cost[PHF_MAX_GRAPH_VERTICES * PHF_MAX_GRAPH_VERTICES];

/* Sum of the matrix costs along a path; -1 if an edge is missing. */
static double path_cost(int n, const phf_real *cost, const int *path, int len)
{
    double s = 0.0;
    int k;
    for (k = 0; k + 1 < len; ++k) {
        double c = cost[path[k] * n + path[k + 1]];
        if (c < 0.0) return -1.0;
        s += c;
    }
    return s;
}

/* Random directed graph: each edge present with probability p, cost in
 * [0, 10), a fraction `zero` of them exactly 0. */
static void random_graph(phf_rng *r, int n, double p, double zero, phf_real *cost)
{
    int i, j;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            double u = test_uniform(r, 0.0, 1.0);
            if (i == j) cost[i * n + j] = 0.0;
            else if (u >= p) cost[i * n + j] = PHF_GRAPH_NO_EDGE;
            else if (test_uniform(r, 0.0, 1.0) < zero) cost[i * n + j] = 0.0;
            else cost[i * n + j] = test_uniform(r, 0.0, 10.0);
        }
}

/* Independent truth: the cheapest simple path by exhaustive search. */
static void brute_dfs(int n, const phf_real *cost, int v, int to, double acc, int *used, double *best)
{
    int w;
    if (v == to) { if (*best < 0.0 || acc < *best) *best = acc; return; }
    for (w = 0; w < n; ++w) {
        if (used[w] || w == v || cost[v * n + w] < 0.0) continue;
        used[w] = 1;
        brute_dfs(n, cost, w, to, acc + cost[v * n + w], used, best);
        used[w] = 0;
    }
}

START_TEST(hand_checked_small_graph)
{
    /* 0 -> 1 -> 2 -> 3 costs 1 each; shortcut 0 -> 2 costs 3 (worse than 2);
     * 1 -> 3 costs 2.5 (worse than 1 -> 2 -> 3 = 2); nothing leads back to 0. */
    phf_real c[16];
    int i, path[4], len;
    phf_sssp s;
    for (i = 0; i < 16; ++i) c[i] = PHF_GRAPH_NO_EDGE;
    c[0 * 4 + 1] = 1.0; c[1 * 4 + 2] = 1.0; c[2 * 4 + 3] = 1.0;
    c[0 * 4 + 2] = 3.0; c[1 * 4 + 3] = 2.5;
    ck_assert_ok(phf_floyd_warshall(4, c, &g_apsp));
    ck_assert_close(g_apsp.dist[0 * 4 + 3], 3.0, 0.0);
    ck_assert_close(g_apsp.dist[1 * 4 + 3], 2.0, 0.0);
    ck_assert_close(g_apsp.dist[0 * 4 + 2], 2.0, 0.0);
    ck_assert(g_apsp.dist[3 * 4 + 0] < 0.0);
    ck_assert_ok(phf_apsp_path(&g_apsp, 0, 3, path, 4, &len));
    ck_assert_int_eq(len, 4);
    for (i = 0; i < 4; ++i) ck_assert_int_eq(path[i], i);
    ck_assert_ok(phf_apsp_path(&g_apsp, 2, 2, path, 4, &len));
    ck_assert_int_eq(len, 1);
    ck_assert_int_eq(path[0], 2);
    ck_assert_status(phf_apsp_path(&g_apsp, 3, 0, path, 4, &len), PHF_E_UNREACHABLE);
    ck_assert_status(phf_apsp_path(&g_apsp, 0, 3, path, 3, &len), PHF_E_CAPACITY);
    ck_assert_int_eq(len, 4);

    ck_assert_ok(phf_dijkstra(4, c, 0, &s));
    ck_assert_close(s.dist[3], 3.0, 0.0);
    ck_assert_ok(phf_sssp_path(&s, 3, path, 4, &len));
    ck_assert_int_eq(len, 4);
    for (i = 0; i < 4; ++i) ck_assert_int_eq(path[i], i);
    ck_assert_status(phf_sssp_path(&s, 3, path, 2, &len), PHF_E_CAPACITY);
    ck_assert_ok(phf_dijkstra(4, c, 3, &s));
    ck_assert_status(phf_sssp_path(&s, 0, path, 4, &len), PHF_E_UNREACHABLE);
    ck_assert_ok(phf_sssp_path(&s, 3, path, 4, &len));
    ck_assert_int_eq(len, 1);
}
END_TEST

START_TEST(both_match_exhaustive_search_on_small_graphs)
{
    phf_rng r;
    int trial;
    phf_rng_seed(&r, 11u, 3u);
    for (trial = 0; trial < 200; ++trial) {
        int n = 1 + (int)phf_rng_below(&r, 7u), i, j;
        phf_sssp s;
        random_graph(&r, n, test_uniform(&r, 0.1, 0.9), 0.1, g_cost);
        ck_assert_ok(phf_floyd_warshall(n, g_cost, &g_apsp));
        for (i = 0; i < n; ++i) {
            ck_assert_ok(phf_dijkstra(n, g_cost, i, &s));
            for (j = 0; j < n; ++j) {
                int used[8] = { 0 };
                double best = -1.0;
                used[i] = 1;
                brute_dfs(n, g_cost, i, j, 0.0, used, &best);
                if (best < 0.0) {
                    ck_assert(g_apsp.dist[i * n + j] < 0.0);
                    ck_assert(s.dist[j] < 0.0);
                } else {
                    ck_assert_rel(g_apsp.dist[i * n + j], best, 1e-12);
                    ck_assert_rel(s.dist[j], best, 1e-12);
                }
            }
        }
    }
}
END_TEST

START_TEST(floyd_warshall_and_dijkstra_agree_on_random_graphs)
{
    phf_rng r;
    int trial;
    phf_rng_seed(&r, 12u, 4u);
    for (trial = 0; trial < 12; ++trial) {
        int n = trial == 0 ? PHF_MAX_GRAPH_VERTICES : 2 + (int)phf_rng_below(&r, PHF_MAX_GRAPH_VERTICES - 1);
        double p = test_uniform(&r, 0.02, 0.5);
        double zero = trial % 3 == 0 ? 0.3 : 0.0; /* zero-cost edges: ties, cycles */
        int i, j, checked = 0;
        random_graph(&r, n, p, zero, g_cost);
        ck_assert_ok(phf_floyd_warshall(n, g_cost, &g_apsp));
        for (i = 0; i < n; i += 1 + n / 16) {
            phf_sssp s;
            ck_assert_ok(phf_dijkstra(n, g_cost, i, &s));
            for (j = 0; j < n; ++j) {
                int pa[PHF_MAX_GRAPH_VERTICES], pd[PHF_MAX_GRAPH_VERTICES], la, ld, k;
                double fw = g_apsp.dist[i * n + j];
                if (fw < 0.0) {
                    ck_assert(s.dist[j] < 0.0);
                    ck_assert_status(phf_apsp_path(&g_apsp, i, j, pa, n, &la), PHF_E_UNREACHABLE);
                    ck_assert_status(phf_sssp_path(&s, j, pd, n, &ld), PHF_E_UNREACHABLE);
                    continue;
                }
                ck_assert_rel(s.dist[j], fw, 1e-12);
                ck_assert_ok(phf_apsp_path(&g_apsp, i, j, pa, n, &la));
                ck_assert_ok(phf_sssp_path(&s, j, pd, n, &ld));
                ck_assert_int_eq(pa[0], i); ck_assert_int_eq(pa[la - 1], j);
                ck_assert_int_eq(pd[0], i); ck_assert_int_eq(pd[ld - 1], j);
                /* Each path really costs what was reported. */
                ck_assert_rel(path_cost(n, g_cost, pa, la), fw, 1e-12);
                ck_assert_rel(path_cost(n, g_cost, pd, ld), fw, 1e-12);
                /* With continuous random costs the cheapest path is unique. */
                if (zero <= 0.0) {
                    ck_assert_int_eq(la, ld);
                    for (k = 0; k < la; ++k) ck_assert_int_eq(pa[k], pd[k]);
                }
                ++checked;
            }
        }
        ck_assert_int_gt(checked, 0);
    }
}
END_TEST

START_TEST(shortest_path_statuses)
{
    phf_real c[9] = { 0, 1, 1, 1, 0, 1, 1, 1, 0 };
    int path[3], len;
    phf_sssp s;
    ck_assert_status(phf_floyd_warshall(3, NULL, &g_apsp), PHF_E_NULL);
    ck_assert_status(phf_floyd_warshall(3, c, NULL), PHF_E_NULL);
    ck_assert_status(phf_floyd_warshall(0, c, &g_apsp), PHF_E_BAD_ARG);
    ck_assert_status(phf_floyd_warshall(PHF_MAX_GRAPH_VERTICES + 1, c, &g_apsp), PHF_E_CAPACITY);
    ck_assert_status(phf_dijkstra(3, c, 3, &s), PHF_E_BAD_ARG);
    ck_assert_status(phf_dijkstra(3, c, -1, &s), PHF_E_BAD_ARG);
    ck_assert_status(phf_dijkstra(3, NULL, 0, &s), PHF_E_NULL);
    c[5] = (phf_real)NAN;
    ck_assert_status(phf_floyd_warshall(3, c, &g_apsp), PHF_E_NONFINITE);
    ck_assert_status(phf_dijkstra(3, c, 0, &s), PHF_E_NONFINITE);
    c[5] = (phf_real)INFINITY;
    ck_assert_status(phf_floyd_warshall(3, c, &g_apsp), PHF_E_NONFINITE);
    c[5] = 1.0;
    ck_assert_ok(phf_floyd_warshall(3, c, &g_apsp));
    ck_assert_status(phf_apsp_path(&g_apsp, 0, 3, path, 3, &len), PHF_E_BAD_ARG);
    ck_assert_status(phf_apsp_path(&g_apsp, 0, 2, NULL, 3, &len), PHF_E_NULL);
    ck_assert_ok(phf_dijkstra(3, c, 0, &s));
    ck_assert_status(phf_sssp_path(&s, -1, path, 3, &len), PHF_E_BAD_ARG);
    ck_assert_status(phf_sssp_path(NULL, 1, path, 3, &len), PHF_E_NULL);
    ck_assert_uint_ge(phf_sizeof_apsp(), sizeof(phf_real) * PHF_MAX_GRAPH_VERTICES * PHF_MAX_GRAPH_VERTICES);
    ck_assert_uint_eq(phf_sizeof_sssp(), sizeof(phf_sssp));
}
END_TEST

/* ---- Independent geometry of the tests ----------------------------------- */
static double t_point_rect(phf_vec2 p, const phf_rect *r)
{
    double dx = fmax(fmax(r->xmin - p.x, 0.0), p.x - r->xmax);
    double dy = fmax(fmax(r->ymin - p.y, 0.0), p.y - r->ymax);
    return sqrt(dx * dx + dy * dy);
}

static double t_point_segment(phf_vec2 p, phf_vec2 a, phf_vec2 b)
{
    double ux = b.x - a.x, uy = b.y - a.y, l2 = ux * ux + uy * uy;
    double t = l2 > 0.0 ? ((p.x - a.x) * ux + (p.y - a.y) * uy) / l2 : 0.0;
    t = fmin(1.0, fmax(0.0, t));
    return hypot(p.x - (a.x + t * ux), p.y - (a.y + t * uy));
}

/* Segment-rectangle distance: 0 if the segment meets the rectangle
 * (Liang-Barsky clipping), else the least of the endpoint-to-rectangle and
 * corner-to-segment distances. */
static double t_segment_rect(phf_vec2 a, phf_vec2 b, const phf_rect *r)
{
    double t0 = 0.0, t1 = 1.0, d[2] = { b.x - a.x, b.y - a.y }, lo[2] = { r->xmin, r->ymin },
           hi[2] = { r->xmax, r->ymax }, o[2] = { a.x, a.y }, best;
    int k, meets = 1;
    for (k = 0; k < 2 && meets; ++k) {
        if (d[k] == 0.0) { if (o[k] < lo[k] || o[k] > hi[k]) meets = 0; continue; }
        {
            double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
            if (ta > tb) { double t = ta; ta = tb; tb = t; }
            t0 = fmax(t0, ta); t1 = fmin(t1, tb);
            if (t0 > t1) meets = 0;
        }
    }
    if (meets) return 0.0;
    best = fmin(t_point_rect(a, r), t_point_rect(b, r));
    best = fmin(best, t_point_segment(phf_v2(r->xmin, r->ymin), a, b));
    best = fmin(best, t_point_segment(phf_v2(r->xmin, r->ymax), a, b));
    best = fmin(best, t_point_segment(phf_v2(r->xmax, r->ymin), a, b));
    best = fmin(best, t_point_segment(phf_v2(r->xmax, r->ymax), a, b));
    return best;
}

/* Distance from p to threat k (rectangles first, then radar discs). */
static double t_threat_dist(const phf_threat_map *m, int k, phf_vec2 p)
{
    if (k < m->n_rects) return t_point_rect(p, &m->rect[k]);
    return fmax(0.0, hypot(p.x - m->radar[k - m->n_rects].center.x, p.y - m->radar[k - m->n_rects].center.y) -
                         m->radar[k - m->n_rects].radius);
}

static phf_vec2 t_centre(const phf_threat_map *m, int k)
{
    if (k < m->n_rects) return phf_v2(0.5 * (m->rect[k].xmin + m->rect[k].xmax), 0.5 * (m->rect[k].ymin + m->rect[k].ymax));
    return m->radar[k - m->n_rects].center;
}

/* Where the ray from threat k's centre along u leaves it: bisection on
 * membership (distance 0). */
static double t_exit(const phf_threat_map *m, int k, double ux, double uy)
{
    phf_vec2 c = t_centre(m, k);
    double lo = 0.0, hi = 1e4;
    int it;
    for (it = 0; it < 200; ++it) {
        double mid = 0.5 * (lo + hi);
        if (t_threat_dist(m, k, phf_v2(c.x + mid * ux, c.y + mid * uy)) > 0.0) hi = mid; else lo = mid;
    }
    return lo;
}

/* Radar integral of 1/max(d, dmin)^4 over the part of a-b inside the disc,
 * by adaptive Simpson on the chord (independent of the closed form). */
static double t_radar_f(const phf_radar *r, phf_vec2 a, phf_vec2 u, double s, double dmin)
{
    double d = hypot(a.x + s * u.x - r->center.x, a.y + s * u.y - r->center.y);
    d = fmax(d, dmin);
    return 1.0 / (d * d * d * d);
}
static double t_simpson(const phf_radar *r, phf_vec2 a, phf_vec2 u, double dmin, double lo, double hi,
                        double flo, double fmid, double fhi, double whole, int depth)
{
    double mid = 0.5 * (lo + hi), lm = 0.5 * (lo + mid), rm = 0.5 * (mid + hi);
    double flm = t_radar_f(r, a, u, lm, dmin), frm = t_radar_f(r, a, u, rm, dmin);
    double left = (mid - lo) / 6.0 * (flo + 4.0 * flm + fmid), right = (hi - mid) / 6.0 * (fmid + 4.0 * frm + fhi);
    if (depth <= 0 || fabs(left + right - whole) <= 1e-12 * fabs(left + right) + 1e-15)
        return left + right + (left + right - whole) / 15.0;
    return t_simpson(r, a, u, dmin, lo, mid, flo, flm, fmid, left, depth - 1) +
           t_simpson(r, a, u, dmin, mid, hi, fmid, frm, fhi, right, depth - 1);
}
static double t_radar_cost(const phf_radar *r, phf_vec2 a, phf_vec2 b, double dmin)
{
    double len = hypot(b.x - a.x, b.y - a.y), px, py, proj, h2, half, lo, hi, fl, fm, fh;
    phf_vec2 u;
    if (!(len > 0.0)) return 0.0;
    u = phf_v2((b.x - a.x) / len, (b.y - a.y) / len);
    px = r->center.x - a.x; py = r->center.y - a.y;
    proj = px * u.x + py * u.y;
    h2 = px * px + py * py - proj * proj;
    if (h2 >= r->radius * r->radius) return 0.0;
    half = sqrt(r->radius * r->radius - h2);
    lo = fmax(0.0, proj - half); hi = fmin(len, proj + half);
    if (!(hi > lo)) return 0.0;
    fl = t_radar_f(r, a, u, lo, dmin); fm = t_radar_f(r, a, u, 0.5 * (lo + hi), dmin); fh = t_radar_f(r, a, u, hi, dmin);
    return t_simpson(r, a, u, dmin, lo, hi, fl, fm, fh, (hi - lo) / 6.0 * (fl + 4.0 * fm + fh), 40);
}

static double t_area_slack(const phf_threat_map *m, phf_vec2 p)
{
    return fmin(fmin(p.x - m->area[0], m->area[2] - p.x), fmin(p.y - m->area[1], m->area[3] - p.y));
}

/* Least of the distances to the rectangles and the area slack. */
static double t_free_margin(const phf_threat_map *m, phf_vec2 p)
{
    double d = t_area_slack(m, p);
    int k;
    for (k = 0; k < m->n_rects; ++k) d = fmin(d, t_point_rect(p, &m->rect[k]));
    return d;
}

/* The test's own verdict on a straight edge: inside the area, clearance >= rs. */
static int t_segment_free(const phf_threat_map *m, phf_vec2 a, phf_vec2 b, double rs, double tol)
{
    int k;
    if (a.x < m->area[0] - tol || a.x > m->area[2] + tol || a.y < m->area[1] - tol || a.y > m->area[3] + tol) return 0;
    if (b.x < m->area[0] - tol || b.x > m->area[2] + tol || b.y < m->area[1] - tol || b.y > m->area[3] + tol) return 0;
    for (k = 0; k < m->n_rects; ++k)
        if (t_segment_rect(a, b, &m->rect[k]) < rs - tol) return 0;
    return 1;
}

/* The test's own Eq. 19 cost of edge u-v of g (turns at the lead points included). */
static double t_edge_cost(const phf_threat_map *m, const phf_graph *g, int u, int v)
{
    const phf_graph_params *p = &g->params;
    phf_vec2 a = g->vertex[u].p, b = g->vertex[v].p;
    double c = p->w_length * hypot(b.x - a.x, b.y - a.y), radar = 0.0, rho = 1.0 / p->kappa_max;
    int k;
    for (k = 0; k < m->n_radars; ++k) radar += t_radar_cost(&m->radar[k], a, b, p->radar_d_min);
    c += p->w_radar * radar;
    if ((u == 2 && v != 0) || (v == 2 && u != 0)) { /* leaving the lead-out point */
        phf_vec2 from = u == 2 ? a : b, to = u == 2 ? b : a;
        double ang = atan2(to.y - from.y, to.x - from.x) - g->start_heading;
        ang = fabs(atan2(sin(ang), cos(ang)));
        c += p->w_turn * rho * ang;
    }
    if ((u == 3 && v != 1) || (v == 3 && u != 1)) { /* arriving at the lead-in point */
        phf_vec2 from = u == 3 ? b : a, to = u == 3 ? a : b;
        double ang = atan2(to.y - from.y, to.x - from.x) - g->goal_heading;
        ang = fabs(atan2(sin(ang), cos(ang)));
        c += p->w_turn * rho * ang;
    }
    return c;
}

/* ---- Maps ------------------------------------------------------------------ */
static void empty_map(phf_threat_map *m, double x0, double y0, double x1, double y1)
{
    memset(m, 0, sizeof *m);
    m->area[0] = x0; m->area[1] = y0; m->area[2] = x1; m->area[3] = y1;
}

static void add_rect(phf_threat_map *m, double x0, double y0, double x1, double y1)
{
    phf_rect *r = &m->rect[m->n_rects++];
    r->xmin = x0; r->ymin = y0; r->xmax = x1; r->ymax = y1; r->type = PHF_RECT_OBSTACLE;
}

static void add_radar(phf_threat_map *m, double x, double y, double radius)
{
    m->radar[m->n_radars].center = phf_v2(x, y);
    m->radar[m->n_radars++].radius = radius;
}

static void random_map(phf_rng *r, phf_threat_map *m)
{
    int nr = 3 + (int)phf_rng_below(r, 12u), nd = (int)phf_rng_below(r, 5u), k;
    empty_map(m, 0.0, 0.0, 100.0, 80.0);
    for (k = 0; k < nr; ++k) {
        double w = test_uniform(r, 2.0, 12.0), h = test_uniform(r, 2.0, 12.0);
        double x = test_uniform(r, 10.0, 90.0 - w), y = test_uniform(r, 5.0, 75.0 - h);
        add_rect(m, x, y, x + w, y + h);
        m->rect[k].type = k % 2;
    }
    for (k = 0; k < nd; ++k)
        add_radar(m, test_uniform(r, 10.0, 90.0), test_uniform(r, 10.0, 70.0), test_uniform(r, 3.0, 9.0));
}

static phf_graph_params default_params(double rs)
{
    phf_graph_params p;
    p.safety_radius = rs;
    p.kappa_max = 0.45;
    p.w_length = 0.03;
    p.w_radar = 0.1;
    p.w_turn = 0.03;
    p.radar_d_min = 0.05;
    return p;
}

static phf_graph g_graph;
static phf_delaunay g_dt;
static phf_candidates g_cand;

/* ---- Candidates ------------------------------------------------------------ */
START_TEST(candidates_between_two_threats_by_hand)
{
    phf_threat_map m;
    const phf_candidate *c;
    empty_map(&m, 0.0, 0.0, 50.0, 30.0);
    /* Two 10 x 10 squares, centres (15,15) and (31,15): sizes 5 and 5, gap 6. */
    add_rect(&m, 10.0, 10.0, 20.0, 20.0);
    add_rect(&m, 26.0, 10.0, 36.0, 20.0);
    ck_assert_ok(phf_candidates_build(&m, 1.0, &g_dt, &g_cand));
    ck_assert_int_ge(g_cand.n, 1);
    c = &g_cand.c[0];
    ck_assert_int_eq(c->kind, PHF_VERTEX_DELAUNAY);
    ck_assert_close(c->p.x, 23.0, 1e-12); ck_assert_close(c->p.y, 15.0, 1e-12);
    ck_assert_close(c->a.x, 21.0, 1e-12); ck_assert_close(c->b.x, 25.0, 1e-12);
    ck_assert_close(c->lambda, 0.5, 1e-12);
    /* The gap 6 is less than the width 2 * 3.5: no candidate between them. */
    ck_assert_ok(phf_candidates_build(&m, 3.5, &g_dt, &g_cand));
    ck_assert(g_cand.n == 0 || g_cand.c[0].kind != PHF_VERTEX_DELAUNAY);

    /* A radar of radius 3 at (31, 15) instead: sizes 5 and 3, L = 16, so
     * p = 15 + 16 * 5/8 = 25, a = 21, b = 31 - 4 = 27, lambda = 4/6. */
    m.n_rects = 1;
    add_radar(&m, 31.0, 15.0, 3.0);
    ck_assert_ok(phf_candidates_build(&m, 1.0, &g_dt, &g_cand));
    c = &g_cand.c[0];
    ck_assert_int_eq(c->kind, PHF_VERTEX_DELAUNAY);
    ck_assert_int_eq(c->threat[0] + c->threat[1], 1);
    ck_assert_close(c->p.x, 25.0, 1e-12); ck_assert_close(c->a.x, 21.0, 1e-12);
    ck_assert_close(c->b.x, 27.0, 1e-12); ck_assert_close(c->lambda, 4.0 / 6.0, 1e-12);

    /* Diagonal neighbours: squares [0,2]^2 + (10,10) and [6,8]^2 + (10,10);
     * the edge leaves each through a corner, so the interval ends lie
     * exactly safety_radius beyond the corners along the diagonal. */
    empty_map(&m, 0.0, 0.0, 30.0, 30.0);
    add_rect(&m, 10.0, 10.0, 12.0, 12.0);
    add_rect(&m, 16.0, 16.0, 18.0, 18.0);
    ck_assert_ok(phf_candidates_build(&m, 1.0, &g_dt, &g_cand));
    c = &g_cand.c[0];
    ck_assert_int_eq(c->kind, PHF_VERTEX_DELAUNAY);
    ck_assert_close(c->a.x, 12.0 + 1.0 / sqrt(2.0), 1e-12);
    ck_assert_close(c->b.y, 16.0 - 1.0 / sqrt(2.0), 1e-12);
    ck_assert_close(c->p.x, 14.0, 1e-12);
}
END_TEST

START_TEST(candidates_keep_the_safety_radius)
{
    phf_rng r;
    int trial, seen[7] = { 0 }, shrunk = 0;
    phf_rng_seed(&r, 21u, 5u);
    for (trial = 0; trial < 60; ++trial) {
        phf_threat_map m;
        double rs = test_uniform(&r, 0.2, 1.5), tol = 1e-9;
        int i;
        random_map(&r, &m);
        ck_assert_ok(phf_candidates_build(&m, rs, &g_dt, &g_cand));
        for (i = 0; i < g_cand.n; ++i) {
            const phf_candidate *c = &g_cand.c[i];
            int k;
            seen[c->kind]++;
            /* p = a + lambda (b - a), lambda in [0, 1] */
            ck_assert(c->lambda >= 0.0 && c->lambda <= 1.0);
            ck_assert_close(c->p.x, c->a.x + c->lambda * (c->b.x - c->a.x), 1e-9);
            ck_assert_close(c->p.y, c->a.y + c->lambda * (c->b.y - c->a.y), 1e-9);
            /* p keeps rs from every rectangle and the area boundary. */
            for (k = 0; k < m.n_rects; ++k) ck_assert(t_point_rect(c->p, &m.rect[k]) >= rs - tol);
            ck_assert(c->p.x >= rs - tol && c->p.x <= 100.0 - rs + tol);
            ck_assert(c->p.y >= rs - tol && c->p.y <= 80.0 - rs + tol);
            if (c->kind == PHF_VERTEX_DELAUNAY) {
                int ti = c->threat[0], tj = c->threat[1];
                phf_vec2 ci = t_centre(&m, ti), cj = t_centre(&m, tj);
                double len = hypot(cj.x - ci.x, cj.y - ci.y), ux = (cj.x - ci.x) / len, uy = (cj.y - ci.y) / len;
                double si = t_exit(&m, ti, ux, uy), sj = t_exit(&m, tj, -ux, -uy);
                double sa = (c->a.x - ci.x) * ux + (c->a.y - ci.y) * uy;
                double sb = (c->b.x - ci.x) * ux + (c->b.y - ci.y) * uy;
                double sp = (c->p.x - ci.x) * ux + (c->p.y - ci.y) * uy;
                /* On the edge, in order a, p, b. */
                ck_assert(t_point_segment(c->a, ci, cj) < 1e-9 && t_point_segment(c->b, ci, cj) < 1e-9);
                ck_assert(sa <= sp + 1e-12 && sp <= sb + 1e-12);
                /* The gap along the edge is at least the formation's width. */
                ck_assert(len - si - sj >= 2.0 * rs - 1e-9);
                /* p keeps rs from both threats; every point of [a, b]
                 * keeps rs from the two threats, every rectangle and the
                 * boundary. */
                ck_assert(t_threat_dist(&m, ti, c->p) >= rs - tol);
                ck_assert(t_threat_dist(&m, tj, c->p) >= rs - tol);
                ck_assert(t_threat_dist(&m, ti, c->a) >= rs - tol);
                ck_assert(t_threat_dist(&m, tj, c->b) >= rs - tol);
                ck_assert(t_area_slack(&m, c->a) >= rs - tol && t_area_slack(&m, c->b) >= rs - tol);
                for (k = 0; k < m.n_rects; ++k) ck_assert(t_segment_rect(c->a, c->b, &m.rect[k]) >= rs - tol);
                /* Each end is tight: exactly rs from its threat, or from
                 * what cut the interval; a little further out is blocked. */
                {
                    phf_vec2 a_out = phf_v2(c->a.x - 1e-6 * ux, c->a.y - 1e-6 * uy);
                    phf_vec2 b_out = phf_v2(c->b.x + 1e-6 * ux, c->b.y + 1e-6 * uy);
                    double ea = fmin(fabs(t_threat_dist(&m, ti, c->a) - rs), fabs(t_free_margin(&m, c->a) - rs));
                    double eb = fmin(fabs(t_threat_dist(&m, tj, c->b) - rs), fabs(t_free_margin(&m, c->b) - rs));
                    ck_assert_msg(ea < 1e-9 && eb < 1e-9, "ends not tight: %g %g", ea, eb);
                    ck_assert(t_threat_dist(&m, ti, a_out) < rs || t_free_margin(&m, a_out) < rs);
                    ck_assert(t_threat_dist(&m, tj, b_out) < rs || t_free_margin(&m, b_out) < rs);
                    if (fabs(t_threat_dist(&m, ti, c->a) - rs) > 1e-9 || fabs(t_threat_dist(&m, tj, c->b) - rs) > 1e-9)
                        ++shrunk;
                }
                /* Not clamped: distances to the centres in the ratio of the sizes. */
                if (t_threat_dist(&m, ti, c->p) > rs + 1e-9 && t_threat_dist(&m, tj, c->p) > rs + 1e-9)
                    ck_assert_close(sp / (len - sp), si / sj, 1e-6 * (1.0 + si / sj));
            } else if (c->kind == PHF_VERTEX_OUTER) {
                int ti = c->threat[0];
                double slack_b = fmin(fmin(c->b.x, 100.0 - c->b.x), fmin(c->b.y, 80.0 - c->b.y));
                ck_assert_close(t_threat_dist(&m, ti, c->a), rs, 1e-9);
                ck_assert_close(slack_b, rs, 1e-9);
                ck_assert(c->a.x == c->b.x || c->a.y == c->b.y);  /* axis-aligned */
                for (k = 0; k < m.n_rects; ++k)
                    if (k != ti) ck_assert(t_segment_rect(c->a, c->b, &m.rect[k]) >= rs - tol);
                for (k = 0; k < m.n_radars; ++k)
                    if (m.n_rects + k != ti)
                        ck_assert(t_point_segment(m.radar[k].center, c->a, c->b) >= m.radar[k].radius + rs - tol);
            } else {
                ck_assert_int_eq(c->kind, PHF_VERTEX_CORNER);
                ck_assert(c->a.x == c->b.x && c->a.y == c->b.y);
            }
        }
    }
    ck_assert_int_gt(seen[PHF_VERTEX_DELAUNAY], 100);
    ck_assert_int_gt(seen[PHF_VERTEX_OUTER], 20);
    ck_assert_int_gt(seen[PHF_VERTEX_CORNER], 20);
    ck_assert_int_gt(shrunk, 5);
}
END_TEST

/* Threats partly or wholly outside the area (allowed, phf_geom.h): every
 * candidate and its whole sliding interval stay inside the area inset by
 * the safety radius and keep it from every rectangle, by the public
 * geometry; the outer spans also from every other threat's radar circle. */
START_TEST(candidates_stay_inside_with_threats_outside)
{
    phf_rng r;
    int trial, outer = 0, outer_from_outside = 0, entering = 0, n_cand = 0;
    phf_rng_seed(&r, 23u, 7u);
    for (trial = 0; trial < 300; ++trial) {
        phf_threat_map m;
        double rs = test_uniform(&r, 0.2, 1.5), tol = 1e-9;
        int nr = 2 + (int)phf_rng_below(&r, 12u), nd = (int)phf_rng_below(&r, 4u), i, k;
        empty_map(&m, 0.0, 0.0, 100.0, 80.0);
        for (k = 0; k < nr; ++k) {
            double w = test_uniform(&r, 0.5, 15.0), h = test_uniform(&r, 0.5, 15.0);
            double x = test_uniform(&r, -30.0, 130.0), y = test_uniform(&r, -30.0, 110.0);
            add_rect(&m, x - 0.5 * w, y - 0.5 * h, x + 0.5 * w, y + 0.5 * h);
            m.rect[k].type = k % 2;
        }
        for (k = 0; k < nd; ++k)
            add_radar(&m, test_uniform(&r, -30.0, 130.0), test_uniform(&r, -30.0, 110.0), test_uniform(&r, 1.0, 9.0));
        ck_assert_ok(phf_candidates_build(&m, rs, &g_dt, &g_cand));
        n_cand += g_cand.n;
        for (i = 0; i < g_cand.n; ++i) {
            const phf_candidate *c = &g_cand.c[i];
            phf_curve_check chk;
            phf_real slack;
            ck_assert_ok(phf_point_area_slack(&m, c->p, &slack));
            ck_assert_msg(slack >= rs - tol, "candidate %d (kind %d) at (%g, %g): area slack %g < %g",
                          i, c->kind, c->p.x, c->p.y, slack, rs);
            ck_assert_ok(phf_segment_in_area(&m, c->a, c->b, rs - tol, &chk));
            ck_assert_msg(chk.verdict == PHF_VERDICT_CLEAR, "candidate %d (kind %d): interval (%g, %g)-(%g, %g) "
                          "leaves the inset area (slack %g)", i, c->kind, c->a.x, c->a.y, c->b.x, c->b.y, chk.lower);
            ck_assert_ok(phf_segment_clearance(&m, c->a, c->b, rs - tol, &chk));
            ck_assert_int_eq(chk.verdict, PHF_VERDICT_CLEAR);
            if (c->kind == PHF_VERTEX_OUTER) {
                int ti = c->threat[0];
                phf_vec2 ct = t_centre(&m, ti);
                ++outer;
                if (t_area_slack(&m, ct) < rs) ++outer_from_outside;
                /* the interval starts at the inset boundary, not rs beyond its threat */
                if (t_threat_dist(&m, ti, c->a) > rs + 1e-6) {
                    ++entering;
                    ck_assert_close(t_area_slack(&m, c->a), rs, 1e-9);
                }
                for (k = 0; k < m.n_radars; ++k)
                    if (m.n_rects + k != ti)
                        ck_assert(t_point_segment(m.radar[k].center, c->a, c->b) >= m.radar[k].radius + rs - tol);
            }
        }
    }
    ck_assert_int_gt(n_cand, 1000);
    ck_assert_int_gt(outer, 300);
    ck_assert_int_gt(outer_from_outside, 50);
    ck_assert_int_gt(entering, 20);
}
END_TEST

/* The reviewer's map: up to PHF_MAX_OBSTACLES small rectangles south of an
 * empty area (a crop of a larger map).  Each adds one outer candidate, on
 * its ray north into the area, and nothing outside it, so the candidates
 * cannot run out (they did at 41 rectangles: 123 candidates, 79 of them
 * outside the area) and the straight path is found. */
START_TEST(threats_outside_the_area_do_not_fill_the_graph)
{
    phf_threat_map m;
    phf_graph_params p = default_params(0.6);
    phf_graph_path path;
    int n = PHF_MAX_OBSTACLES < 64 ? PHF_MAX_OBSTACLES : 64, i, kinds[7] = { 0 };
    empty_map(&m, 0.0, 0.0, 100.0, 100.0);
    for (i = 0; i < n; ++i) {
        double x = 1.0 + 1.5 * i, y = -3.0 - 2.0 * i;
        add_rect(&m, x, y, x + 0.3, y + 0.3);
    }
    /* (not at y = 50, the outer candidates' own line, where every path
     * along it would tie with the straight one) */
    ck_assert_ok(phf_graph_build(&m, &p, phf_v2(10.0, 30.0), 0.0, phf_v2(90.0, 30.0), 0.0, &g_graph));
    for (i = 0; i < g_graph.cand.n; ++i) {
        const phf_candidate *c = &g_graph.cand.c[i];
        kinds[c->kind]++;
        ck_assert(t_area_slack(&m, c->a) >= 0.6 - 1e-9 && t_area_slack(&m, c->b) >= 0.6 - 1e-9);
        if (c->kind == PHF_VERTEX_OUTER) {
            ck_assert_close(c->a.x, t_centre(&m, c->threat[0]).x, 1e-12);
            ck_assert_close(c->a.y, 0.6, 1e-12);
            ck_assert_close(c->b.y, 100.0 - 0.6, 1e-12);
        }
    }
    ck_assert_int_eq(kinds[PHF_VERTEX_OUTER], n);
    ck_assert_int_eq(kinds[PHF_VERTEX_CORNER], 4);
    ck_assert_int_eq(kinds[PHF_VERTEX_DELAUNAY], 0);
    ck_assert_ok(phf_graph_search(&g_graph, &path));
    ck_assert_int_eq(path.n, 4);    /* start, lead-out, lead-in, goal: straight east */
}
END_TEST

/* ---- The graph ------------------------------------------------------------- */
START_TEST(empty_map_path_by_hand)
{
    phf_threat_map m;
    phf_graph_params p = default_params(0.5);
    phf_graph_path path;
    double rho = 1.0 / p.kappa_max, turn1, turn2, leg;
    empty_map(&m, 0.0, 0.0, 100.0, 100.0);
    /* Aligned headings: the straight line, cost alpha * 80, no turns. */
    ck_assert_ok(phf_graph_build(&m, &p, phf_v2(10.0, 50.0), 0.0, phf_v2(90.0, 50.0), 0.0, &g_graph));
    ck_assert_int_eq(g_graph.n, 8);  /* start, goal, two leads, four corners */
    ck_assert_ok(phf_graph_search(&g_graph, &path));
    ck_assert_int_eq(path.n, 4);
    ck_assert_int_eq(path.vertex[0], 0); ck_assert_int_eq(path.vertex[1], 2);
    ck_assert_int_eq(path.vertex[2], 3); ck_assert_int_eq(path.vertex[3], 1);
    ck_assert_close(path.wp[1].p.x, 10.0 + rho, 1e-12);
    ck_assert_close(path.wp[2].p.x, 90.0 - rho, 1e-12);
    ck_assert_close(path.cost, 0.03 * 80.0, 1e-12);
    /* Goal heading north: lead-in point rho south of the goal, two turns. */
    ck_assert_ok(phf_graph_build(&m, &p, phf_v2(10.0, 50.0), 0.0, phf_v2(90.0, 50.0), PHF_PI / 2, &g_graph));
    ck_assert_ok(phf_graph_search(&g_graph, &path));
    ck_assert_int_eq(path.n, 4);
    ck_assert_close(path.wp[2].p.y, 50.0 - rho, 1e-12);
    leg = hypot(90.0 - (10.0 + rho), rho);
    turn1 = atan2(rho, 80.0 - rho);          /* heading 0 -> the leg, downwards */
    turn2 = PHF_PI / 2 + turn1;                /* the leg -> heading north */
    ck_assert_close(path.cost, 0.03 * (2.0 * rho + leg) + 0.03 * rho * (turn1 + turn2), 1e-12);
}
END_TEST

/* Every edge of g against the test's own clearance check and cost. */
static void check_graph_edges(const phf_threat_map *m, const phf_graph *g)
{
    int u, v, n = g->n, present = 0, absent = 0;
    double rs = g->params.safety_radius;
    for (u = 0; u < n; ++u)
        for (v = u + 1; v < n; ++v) {
            double c = g->cost[u * n + v];
            int fixed = (u <= 1 || v <= 1);
            ck_assert(c == g->cost[v * n + u]);
            if (fixed) {
                int lead = (u == 0 && v == 2) || (u == 1 && v == 3);
                ck_assert(lead ? c >= 0.0 : c < 0.0);
                if (!lead) continue;
            }
            if (c >= 0.0) {
                ++present;
                ck_assert(t_segment_free(m, g->vertex[u].p, g->vertex[v].p, rs, 1e-9));
                ck_assert_close(c, t_edge_cost(m, g, u, v), 1e-9 * (1.0 + c));
            } else {
                ++absent;
                ck_assert(!t_segment_free(m, g->vertex[u].p, g->vertex[v].p, rs, -1e-9));
            }
        }
    ck_assert_int_gt(present, 0);
    if (m->n_rects > 0) ck_assert_int_gt(absent, 0);
}

START_TEST(random_maps_graph_edges_and_paths)
{
    phf_rng r;
    int trial, found = 0;
    phf_rng_seed(&r, 31u, 6u);
    for (trial = 0; trial < 25; ++trial) {
        phf_threat_map m;
        phf_graph_params p = default_params(test_uniform(&r, 0.3, 1.0));
        phf_graph_path path, path2;
        phf_vec2 s = phf_v2(test_uniform(&r, 2.0, 8.0), test_uniform(&r, 5.0, 75.0));
        phf_vec2 gl = phf_v2(test_uniform(&r, 92.0, 98.0), test_uniform(&r, 5.0, 75.0));
        phf_status st;
        int k;
        random_map(&r, &m);
        st = phf_graph_build(&m, &p, s, test_uniform(&r, -0.5, 0.5), gl, test_uniform(&r, -0.5, 0.5), &g_graph);
        if (st == PHF_E_BLOCKED) continue;
        ck_assert_ok(st);
        check_graph_edges(&m, &g_graph);
        st = phf_graph_search(&g_graph, &path);
        if (st == PHF_E_UNREACHABLE) continue;
        ck_assert_ok(st);
        ++found;
        ck_assert_int_eq(path.vertex[0], 0); ck_assert_int_eq(path.vertex[path.n - 1], 1);
        ck_assert_int_eq(path.vertex[1], 2); ck_assert_int_eq(path.vertex[path.n - 2], 3);
        {
            double sum = 0.0;
            for (k = 0; k + 1 < path.n; ++k) {
                int q;
                for (q = 0; q < m.n_rects; ++q)
                    ck_assert(t_segment_rect(path.wp[k].p, path.wp[k + 1].p, &m.rect[q]) >= p.safety_radius - 1e-9);
                sum += t_edge_cost(&m, &g_graph, path.vertex[k], path.vertex[k + 1]);
            }
            ck_assert_close(path.cost, sum, 1e-9 * (1.0 + sum));
        }
        /* Floyd-Warshall on the same matrix: the same path and cost. */
        ck_assert_ok(phf_floyd_warshall(g_graph.n, g_graph.cost, &g_apsp));
        ck_assert_ok(phf_graph_path_from_apsp(&g_graph, &g_apsp, &path2));
        ck_assert_int_eq(path2.n, path.n);
        for (k = 0; k < path.n; ++k) ck_assert_int_eq(path2.vertex[k], path.vertex[k]);
        ck_assert_close(path2.cost, path.cost, 1e-12 * (1.0 + path.cost));
        /* No vertex has a cheaper route than the one Dijkstra settled. */
        for (k = 0; k < g_graph.n; ++k)
            if (g_graph.sssp.dist[k] >= 0.0) ck_assert_close(g_graph.sssp.dist[k], g_apsp.dist[k], 1e-12 * (1.0 + g_apsp.dist[k]));
    }
    ck_assert_int_gt(found, 10);
}
END_TEST

/* The graph screens rectangles and radars by bounding boxes before the
 * exact measures: every edge must still be what the public geometry says,
 * bit for bit -- present exactly when phf_segment_in_area and
 * phf_segment_clearance clear it, and (away from the lead points' turn
 * terms) costing w_length d + w_radar phf_map_radar_cost_polyline.  Half
 * the maps sit on a 0.5 km grid with a safety radius of 0.5 or 1 km, so
 * that many segments graze a rectangle at exactly the safety radius. */
START_TEST(graph_edges_equal_the_public_geometry)
{
    phf_rng r;
    int trial, checked = 0, grazes = 0;
    phf_rng_seed(&r, 77u, 3u);
    for (trial = 0; trial < 30; ++trial) {
        phf_threat_map m;
        int grid = trial % 2, u, v, n, k;
        phf_graph_params p = default_params(grid ? 0.5 * (double)(1 + phf_rng_below(&r, 2u)) : test_uniform(&r, 0.3, 1.0));
        phf_vec2 s = phf_v2(test_uniform(&r, 2.0, 8.0), test_uniform(&r, 5.0, 75.0));
        phf_vec2 gl = phf_v2(test_uniform(&r, 92.0, 98.0), test_uniform(&r, 5.0, 75.0));
        phf_status st;
        random_map(&r, &m);
        if (grid) {
            for (k = 0; k < m.n_rects; ++k) {
                m.rect[k].xmin = 0.5 * floor(2.0 * m.rect[k].xmin); m.rect[k].xmax = 0.5 * floor(2.0 * m.rect[k].xmax);
                m.rect[k].ymin = 0.5 * floor(2.0 * m.rect[k].ymin); m.rect[k].ymax = 0.5 * floor(2.0 * m.rect[k].ymax);
            }
            s = phf_v2(0.5 * floor(2.0 * s.x), 0.5 * floor(2.0 * s.y));
            gl = phf_v2(0.5 * floor(2.0 * gl.x), 0.5 * floor(2.0 * gl.y));
        }
        st = phf_graph_build(&m, &p, s, grid ? 0.0 : test_uniform(&r, -0.5, 0.5), gl,
                             grid ? 0.0 : test_uniform(&r, -0.5, 0.5), &g_graph);
        if (st == PHF_E_BLOCKED) continue;
        ck_assert_ok(st);
        n = g_graph.n;
        for (u = 2; u < n; ++u)
            for (v = u + 1; v < n; ++v) {
                phf_vec2 a = g_graph.vertex[u].p, b = g_graph.vertex[v].p, pts[2];
                phf_curve_check in, cl;
                phf_real radar, c = g_graph.cost[u * n + v];
                int is_free;
                ck_assert_ok(phf_segment_in_area(&m, a, b, 0.0, &in));
                ck_assert_ok(phf_segment_clearance(&m, a, b, p.safety_radius, &cl));
                is_free = in.verdict == PHF_VERDICT_CLEAR && cl.verdict == PHF_VERDICT_CLEAR;
                if (cl.rect >= 0 && fabs(cl.upper - p.safety_radius) < 1e-12) ++grazes;
                ck_assert_int_eq(c >= 0.0, is_free);
                if (!is_free || u < 4) continue;
                pts[0] = a; pts[1] = b;
                ck_assert_ok(phf_map_radar_cost_polyline(&m, pts, 2, p.radar_d_min, 0, &radar));
                ck_assert(c == p.w_length * phf_v2_norm(phf_v2_sub(b, a)) + p.w_radar * radar);
                ++checked;
            }
    }
    ck_assert_int_gt(checked, 1000);
    ck_assert_int_gt(grazes, 0);
}
END_TEST

START_TEST(path_round_the_outside)
{
    /* One wall across the field, open only along the area's edges (3 km
     * above and below it): no Delaunay edge exists, so only the outer
     * candidates can lead round it. */
    phf_threat_map m;
    phf_graph_params p = default_params(0.6);
    phf_graph_path path;
    int k, outer = 0;
    empty_map(&m, 0.0, 0.0, 50.0, 40.0);
    add_rect(&m, 20.0, 3.0, 30.0, 37.0);
    ck_assert_ok(phf_graph_build(&m, &p, phf_v2(5.0, 20.0), 0.0, phf_v2(45.0, 20.0), 0.0, &g_graph));
    ck_assert_ok(phf_graph_search(&g_graph, &path));
    for (k = 1; k + 1 < path.n; ++k) {
        int kind = path.wp[k].kind;
        /* a waypoint in one of the gaps, an outer candidate or a corner */
        if (path.wp[k].p.y < 3.0 || path.wp[k].p.y > 37.0) {
            ++outer;
            ck_assert(kind == PHF_VERTEX_OUTER || kind == PHF_VERTEX_CORNER);
        }
        ck_assert(t_segment_rect(path.wp[k].p, path.wp[k + 1].p, &m.rect[0]) >= 0.6 - 1e-9);
    }
    ck_assert_int_ge(outer, 1);
    /* Closing the bottom gap to less than the formation's width (2 * 0.6)
     * leaves the top one. */
    m.rect[0].ymin = 1.0;
    ck_assert_ok(phf_graph_build(&m, &p, phf_v2(5.0, 20.0), 0.0, phf_v2(45.0, 20.0), 0.0, &g_graph));
    ck_assert_ok(phf_graph_search(&g_graph, &path));
    for (k = 1; k + 1 < path.n; ++k) ck_assert(path.wp[k].p.y > 1.0);
    /* Both closed: unreachable. */
    m.rect[0].ymax = 39.0;
    ck_assert_ok(phf_graph_build(&m, &p, phf_v2(5.0, 20.0), 0.0, phf_v2(45.0, 20.0), 0.0, &g_graph));
    ck_assert_status(phf_graph_search(&g_graph, &path), PHF_E_UNREACHABLE);
}
END_TEST

START_TEST(graph_statuses)
{
    phf_threat_map m;
    phf_graph_params p = default_params(0.6), bad;
    phf_graph_path path;
    phf_vec2 s = phf_v2(5.0, 20.0), gl = phf_v2(45.0, 20.0);
    empty_map(&m, 0.0, 0.0, 50.0, 40.0);
    add_rect(&m, 20.0, 15.0, 30.0, 25.0);
    ck_assert_ok(phf_graph_build(&m, &p, s, 0.0, gl, 0.0, &g_graph));
    ck_assert_ok(phf_graph_search(&g_graph, &path));
    ck_assert_int_gt(path.n, 4);    /* it has to go round the square */
    /* Start or goal inside, near (0.5 rs), or outside the area. */
    ck_assert_status(phf_graph_build(&m, &p, phf_v2(25.0, 20.0), 0.0, gl, 0.0, &g_graph), PHF_E_BLOCKED);
    ck_assert_status(phf_graph_build(&m, &p, s, 0.0, phf_v2(30.3, 20.0), 0.0, &g_graph), PHF_E_BLOCKED);
    ck_assert_status(phf_graph_build(&m, &p, phf_v2(-1.0, 20.0), 0.0, gl, 0.0, &g_graph), PHF_E_BLOCKED);
    ck_assert_status(phf_graph_build(&m, &p, s, 0.0, phf_v2(45.0, 41.0), 0.0, &g_graph), PHF_E_BLOCKED);
    /* Heading straight at the square from 1 km away: the lead leg hits it. */
    ck_assert_status(phf_graph_build(&m, &p, phf_v2(18.5, 20.0), 0.0, gl, 0.0, &g_graph), PHF_E_BLOCKED);
    /* ... but facing away from it is fine. */
    ck_assert_ok(phf_graph_build(&m, &p, phf_v2(18.5, 20.0), PHF_PI, gl, 0.0, &g_graph));
    /* Goal 1 km from the west edge, heading east: its lead-in point (rho behind it) is outside. */
    ck_assert_status(phf_graph_build(&m, &p, s, 0.0, phf_v2(1.0, 5.0), 0.0, &g_graph), PHF_E_BLOCKED);
    /* The goal walled in: a ring of four rectangles round (45, 20). */
    add_rect(&m, 40.0, 14.0, 50.0, 15.0);
    add_rect(&m, 40.0, 25.0, 50.0, 26.0);
    add_rect(&m, 39.0, 14.0, 40.0, 26.0);
    ck_assert_ok(phf_graph_build(&m, &p, s, 0.0, phf_v2(46.5, 20.0), 0.0, &g_graph));
    ck_assert_status(phf_graph_search(&g_graph, &path), PHF_E_UNREACHABLE);
    ck_assert_int_eq(path.n, 0);
    m.n_rects = 1;
    /* Arguments. */
    ck_assert_status(phf_graph_build(NULL, &p, s, 0.0, gl, 0.0, &g_graph), PHF_E_NULL);
    ck_assert_status(phf_graph_build(&m, NULL, s, 0.0, gl, 0.0, &g_graph), PHF_E_NULL);
    ck_assert_status(phf_graph_build(&m, &p, s, 0.0, gl, 0.0, NULL), PHF_E_NULL);
    ck_assert_status(phf_graph_build(&m, &p, s, NAN, gl, 0.0, &g_graph), PHF_E_NONFINITE);
    ck_assert_status(phf_graph_build(&m, &p, phf_v2(INFINITY, 1.0), 0.0, gl, 0.0, &g_graph), PHF_E_NONFINITE);
    bad = p; bad.kappa_max = 0.0;
    ck_assert_status(phf_graph_build(&m, &bad, s, 0.0, gl, 0.0, &g_graph), PHF_E_BAD_ARG);
    bad = p; bad.w_length = 0.0;
    ck_assert_status(phf_graph_build(&m, &bad, s, 0.0, gl, 0.0, &g_graph), PHF_E_BAD_ARG);
    bad = p; bad.safety_radius = -1.0;
    ck_assert_status(phf_graph_build(&m, &bad, s, 0.0, gl, 0.0, &g_graph), PHF_E_BAD_ARG);
    bad = p; bad.radar_d_min = 0.0;
    ck_assert_status(phf_graph_build(&m, &bad, s, 0.0, gl, 0.0, &g_graph), PHF_E_BAD_ARG);
    bad = p; bad.w_radar = NAN;
    ck_assert_status(phf_graph_build(&m, &bad, s, 0.0, gl, 0.0, &g_graph), PHF_E_NONFINITE);
    m.area[2] = -1.0;
    ck_assert(phf_graph_build(&m, &p, s, 0.0, gl, 0.0, &g_graph) != PHF_OK);
    ck_assert_status(phf_candidates_build(NULL, 0.5, &g_dt, &g_cand), PHF_E_NULL);
    ck_assert_status(phf_graph_search(NULL, &path), PHF_E_NULL);
    g_graph.n = 0;
    ck_assert_status(phf_graph_search(&g_graph, &path), PHF_E_BAD_ARG);
    ck_assert_uint_eq(phf_sizeof_graph(), sizeof(phf_graph));
    ck_assert_uint_eq(phf_sizeof_graph_path(), sizeof(phf_graph_path));
    ck_assert_uint_eq(phf_sizeof_candidates(), sizeof(phf_candidates));
}
END_TEST

START_TEST(capacities)
{
    phf_threat_map m;
    phf_graph_params p = default_params(0.3);
    phf_graph_path path;
    int i, len, vs[PHF_MAX_GRAPH_VERTICES];
    phf_status st;
    /* An 8 x 8 grid of small squares: about 3 * 64 Delaunay edges, all with
     * room: more candidates than PHF_MAX_CANDIDATES. */
#if PHF_MAX_CANDIDATES < 150 && PHF_MAX_OBSTACLES >= 64
    int j;
    empty_map(&m, 0.0, 0.0, 100.0, 100.0);
    for (i = 0; i < 8; ++i)
        for (j = 0; j < 8; ++j) add_rect(&m, 10.0 + 10.0 * i, 10.0 + 10.0 * j, 12.0 + 10.0 * i, 12.0 + 10.0 * j);
    ck_assert_status(phf_candidates_build(&m, 0.3, &g_dt, &g_cand), PHF_E_CAPACITY);
    ck_assert_int_eq(g_cand.n, 0);
    ck_assert_status(phf_graph_build(&m, &p, phf_v2(2.0, 50.0), 0.0, phf_v2(98.0, 50.0), 0.0, &g_graph), PHF_E_CAPACITY);
#endif
    /* A serpentine of walls alternately open at the top and at the bottom:
     * the path must zigzag through every opening. */
    empty_map(&m, 0.0, 0.0, 150.0, 20.0);
    for (i = 0; i < 14; ++i) {
        double x = 10.0 * (i + 1);
        if (i % 2 == 0) add_rect(&m, x - 0.5, 0.0, x + 0.5, 14.0);
        else add_rect(&m, x - 0.5, 6.0, x + 0.5, 20.0);
    }
    ck_assert_ok(phf_graph_build(&m, &p, phf_v2(3.0, 10.0), 0.0, phf_v2(147.0, 10.0), 0.0, &g_graph));
    st = phf_graph_search(&g_graph, &path);
    ck_assert_ok(phf_dijkstra(g_graph.n, g_graph.cost, 0, &g_graph.sssp));
    ck_assert_ok(phf_sssp_path(&g_graph.sssp, 1, vs, PHF_MAX_GRAPH_VERTICES, &len));
    /* Every wall needs a waypoint above or below it: at least 14 + 4. */
    ck_assert_int_ge(len, 18);
    if (len > PHF_MAX_WAYPOINTS) ck_assert_status(st, PHF_E_CAPACITY);
    else { ck_assert_ok(st); ck_assert_int_eq(path.n, len); }
}
END_TEST

/* phf_graph.h gives sizeof(phf_apsp) as a formula, and its figure at the
 * default capacity with 8-byte doubles (the number the header used to give
 * by hand, 163844, was 4 bytes short). */
START_TEST(apsp_size_is_the_documented_formula)
{
    size_t v2 = (size_t)PHF_MAX_GRAPH_VERTICES * PHF_MAX_GRAPH_VERTICES;
    size_t align = offsetof(struct { char c; phf_real r; }, r);
    size_t raw = offsetof(phf_apsp, dist) + v2 * (sizeof(phf_real) + sizeof(short));
    ck_assert_uint_eq(phf_sizeof_apsp(), (raw + align - 1) / align * align);
    ck_assert_uint_eq(phf_sizeof_apsp(), sizeof(phf_apsp));
    if (PHF_MAX_GRAPH_VERTICES == 128 && sizeof(phf_real) == 8 && align == 8 && sizeof(int) == 4)
        ck_assert_uint_eq(phf_sizeof_apsp(), 163848u);
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("graph");
    TCase *tc = tcase_create("shortest_paths");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, hand_checked_small_graph);
    tcase_add_test(tc, both_match_exhaustive_search_on_small_graphs);
    tcase_add_test(tc, floyd_warshall_and_dijkstra_agree_on_random_graphs);
    tcase_add_test(tc, shortest_path_statuses);
    tcase_add_test(tc, apsp_size_is_the_documented_formula);
    suite_add_tcase(s, tc);
    tc = tcase_create("candidates_and_graph");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, candidates_between_two_threats_by_hand);
    tcase_add_test(tc, candidates_keep_the_safety_radius);
    tcase_add_test(tc, candidates_stay_inside_with_threats_outside);
    tcase_add_test(tc, threats_outside_the_area_do_not_fill_the_graph);
    tcase_add_test(tc, empty_map_path_by_hand);
    tcase_add_test(tc, random_maps_graph_edges_and_paths);
    tcase_add_test(tc, graph_edges_equal_the_public_geometry);
    tcase_add_test(tc, path_round_the_outside);
    tcase_add_test(tc, graph_statuses);
    tcase_add_test(tc, capacities);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
