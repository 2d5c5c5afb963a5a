/* phf_graph_build.c -- the waypoint graph (start, goal, lead points and the
 * candidates; Eq. 19 edge costs) and its cheapest path (see phf_graph.h,
 * Part 3). */
#include "phf/phf_graph.h"
#include "phf_internal_screen.h"
#include "phf_internal_attr.h"

enum { V_START = 0, V_GOAL = 1, V_LEAD_OUT = 2, V_LEAD_IN = 3, V_FIRST_CANDIDATE = 4 };

/* The straight segment a-b lies in the area and keeps safety radius rs
 * from every rectangle: an edge may exist. */
static int segment_free(const phf_threat_map *map, phf_vec2 a, phf_vec2 b, phf_real rs)
{
    return phf_screen_segment_free(map, a, b, rs, PHF_R(0.0), NULL, 0);
}

/* w_length * d + w_radar * R of the segment a-b (Eq. 19 without J_safe);
 * R as phf_map_radar_cost_polyline gives it (the map is checked once, by
 * phf_graph_build). */
static phf_real segment_cost(const phf_threat_map *map, const phf_graph_params *prm, phf_vec2 a, phf_vec2 b)
{
    phf_real radar = prm->w_radar > PHF_R(0.0) ? phf_screen_segment_radar(map, a, b, prm->radar_d_min) : PHF_R(0.0);
    return prm->w_length * phf_v2_norm(phf_v2_sub(b, a)) + prm->w_radar * radar;
}

/* |angle| between the heading and the direction of d, in [0, pi]. */
static phf_real turn_angle(phf_real heading, phf_vec2 d)
{
    return phf_fabs(phf_wrap_angle(phf_atan2(d.y, d.x) - heading));
}

static phf_status check_params(const phf_graph_params *p)
{
    if (!phf_isfinite(p->safety_radius) || !phf_isfinite(p->kappa_max) || !phf_isfinite(p->w_length) ||
        !phf_isfinite(p->w_radar) || !phf_isfinite(p->w_turn) || !phf_isfinite(p->radar_d_min))
        return PHF_E_NONFINITE;
    if (p->safety_radius < PHF_R(0.0) || !(p->kappa_max > PHF_R(0.0)) || !(p->w_length > PHF_R(0.0)) ||
        p->w_radar < PHF_R(0.0) || p->w_turn < PHF_R(0.0) || !(p->radar_d_min >= PHF_RADAR_MIN_D_MIN))
        return PHF_E_BAD_ARG;
    return PHF_OK;
}

/* A fixed vertex (start, goal, lead point): interval of zero length. */
static void fixed_vertex(phf_candidate *v, phf_vec2 p, int kind)
{
    v->p = v->a = v->b = p;
    v->lambda = PHF_R(0.0);
    v->kind = kind;
    v->threat[0] = v->threat[1] = -1;
}

/* A pose that cannot start a path: outside the area or too close to a
 * rectangle (a point is a segment of zero length). */
static int pose_blocked(const phf_threat_map *map, phf_vec2 p, phf_real rs)
{
    return !segment_free(map, p, p, rs);
}

/* The vertices: start, goal, the lead points rho beyond the start and
 * short of the goal along their headings, then the candidates. */
static void graph_vertices(phf_graph *g, phf_vec2 lead_out, phf_vec2 lead_in)
{
    int i;
    fixed_vertex(&g->vertex[V_START], g->start, PHF_VERTEX_START);
    fixed_vertex(&g->vertex[V_GOAL], g->goal, PHF_VERTEX_GOAL);
    fixed_vertex(&g->vertex[V_LEAD_OUT], lead_out, PHF_VERTEX_LEAD_OUT);
    fixed_vertex(&g->vertex[V_LEAD_IN], lead_in, PHF_VERTEX_LEAD_IN);
    for (i = 0; i < g->cand.n; ++i) g->vertex[V_FIRST_CANDIDATE + i] = g->cand.c[i];
}

/* The cost of the free edge i-j (i < j) between a and b: Eq. 19 and the
 * turns at the lead points (a leg of zero length turns nothing). */
static phf_real edge_cost(const phf_threat_map *map, const phf_graph *g, phf_real rho, int i, int j, phf_vec2 a,
                          phf_vec2 b)
{
    const phf_graph_params *params = &g->params;
    phf_real c = segment_cost(map, params, a, b);
    if (i == V_LEAD_OUT && phf_v2_norm(phf_v2_sub(b, a)) > PHF_R(0.0))
        c += params->w_turn * rho * turn_angle(g->start_heading, phf_v2_sub(b, a));
    if (j == V_LEAD_IN || i == V_LEAD_IN) {
        phf_vec2 d = j == V_LEAD_IN ? phf_v2_sub(b, a) : phf_v2_sub(a, b);
        if (phf_v2_norm(d) > PHF_R(0.0)) c += params->w_turn * rho * turn_angle(g->goal_heading, d);
    }
    return c;
}

/* The symmetric cost matrix of the n vertices: 0 on the diagonal, the
 * start and goal joined to their lead points only, every other pair by a
 * free straight edge or none (PHF_GRAPH_NO_EDGE).  Not inlined: its frame
 * then stays off phf_graph_build's, which lies under the deep chain of
 * phf_candidates_build (the graph stage's stack, FOOTPRINT.md). */
static PHF_NOINLINE void graph_costs(const phf_threat_map *map, phf_graph *g, int n, phf_real rho)
{
    phf_real rs = g->params.safety_radius;
    int i, j;
    for (i = 0; i < n * n; ++i) g->cost[i] = PHF_GRAPH_NO_EDGE;
    for (i = 0; i < n; ++i) g->cost[i * n + i] = PHF_R(0.0);
    g->cost[V_START * n + V_LEAD_OUT] = g->cost[V_LEAD_OUT * n + V_START] =
        segment_cost(map, &g->params, g->start, g->vertex[V_LEAD_OUT].p);
    g->cost[V_LEAD_IN * n + V_GOAL] = g->cost[V_GOAL * n + V_LEAD_IN] =
        segment_cost(map, &g->params, g->vertex[V_LEAD_IN].p, g->goal);
    for (i = V_LEAD_OUT; i < n; ++i) {
        for (j = i + 1; j < n; ++j) {
            phf_vec2 a = g->vertex[i].p, b = g->vertex[j].p;
            if (!segment_free(map, a, b, rs)) continue;
            g->cost[i * n + j] = g->cost[j * n + i] = edge_cost(map, g, rho, i, j, a, b);
        }
    }
}

phf_status phf_graph_build(const phf_threat_map *map, const phf_graph_params *params, phf_vec2 start,
                           phf_real start_heading, phf_vec2 goal, phf_real goal_heading, phf_graph *g)
{
    phf_status st;
    phf_real rho, rs, cs, ss, cg, sg;
    phf_vec2 lead_out, lead_in;
    int n;
    if (map == NULL || params == NULL || g == NULL) return PHF_E_NULL;
    g->n = 0;
    st = phf_threat_map_validate(map);
    if (st != PHF_OK) return st;
    st = check_params(params);
    if (st != PHF_OK) return st;
    if (!phf_v2_isfinite(start) || !phf_v2_isfinite(goal) || !phf_isfinite(start_heading) ||
        !phf_isfinite(goal_heading))
        return PHF_E_NONFINITE;
    rs = params->safety_radius;
    rho = PHF_R(1.0) / params->kappa_max;
    phf_sincos(start_heading, &ss, &cs);
    phf_sincos(goal_heading, &sg, &cg);
    lead_out = phf_v2_add(start, phf_v2_scale(phf_v2(cs, ss), rho));
    lead_in = phf_v2_sub(goal, phf_v2_scale(phf_v2(cg, sg), rho));
    if (pose_blocked(map, start, rs) || pose_blocked(map, goal, rs) ||
        !segment_free(map, start, lead_out, rs) || !segment_free(map, lead_in, goal, rs))
        return PHF_E_BLOCKED;

    st = phf_candidates_build(map, rs, &g->dt, &g->cand);
    if (st != PHF_OK) return st;
    n = V_FIRST_CANDIDATE + g->cand.n;
    g->params = *params;
    g->start = start;
    g->goal = goal;
    g->start_heading = start_heading;
    g->goal_heading = goal_heading;
    graph_vertices(g, lead_out, lead_in);
    graph_costs(map, g, n, rho);
    g->n = n;
    return PHF_OK;
}

/* Fills *out from a vertex sequence of g. */
static phf_status fill_path(const phf_graph *g, const int *path, int len, phf_graph_path *out)
{
    int k;
    phf_real cost = PHF_R(0.0);
    for (k = 0; k < len; ++k) {
        out->vertex[k] = path[k];
        out->wp[k] = g->vertex[path[k]];
        if (k > 0) cost += g->cost[path[k - 1] * g->n + path[k]];
    }
    out->n = len;
    out->cost = cost;
    return PHF_OK;
}

static phf_status check_graph(const phf_graph *g)
{
    return g->n < V_FIRST_CANDIDATE || g->n > PHF_MAX_GRAPH_VERTICES ? PHF_E_BAD_ARG : PHF_OK;
}

phf_status phf_graph_search(phf_graph *g, phf_graph_path *out)
{
    int path[PHF_MAX_WAYPOINTS], len;
    phf_status st;
    if (g == NULL || out == NULL) return PHF_E_NULL;
    out->n = 0;
    st = check_graph(g);
    if (st == PHF_OK) st = phf_dijkstra(g->n, g->cost, V_START, &g->sssp);
    if (st == PHF_OK) st = phf_sssp_path(&g->sssp, V_GOAL, path, PHF_MAX_WAYPOINTS, &len);
    return st == PHF_OK ? fill_path(g, path, len, out) : st;
}

phf_status phf_graph_path_from_apsp(const phf_graph *g, const phf_apsp *a, phf_graph_path *out)
{
    int path[PHF_MAX_WAYPOINTS], len;
    phf_status st;
    if (g == NULL || a == NULL || out == NULL) return PHF_E_NULL;
    out->n = 0;
    st = check_graph(g);
    if (st == PHF_OK && a->n != g->n) st = PHF_E_BAD_ARG;
    if (st == PHF_OK) st = phf_apsp_path(a, V_START, V_GOAL, path, PHF_MAX_WAYPOINTS, &len);
    return st == PHF_OK ? fill_path(g, path, len, out) : st;
}

size_t phf_sizeof_graph(void) { return sizeof(phf_graph); }
size_t phf_sizeof_graph_path(void) { return sizeof(phf_graph_path); }
