/*
 * phf_graph.h -- the waypoint graph of the seed paper (Sections 2.3, 4.1):
 * candidate waypoints from an improved Delaunay triangulation of the
 * threats, a visibility graph with the cost of Eq. 19, and its cheapest
 * path by Dijkstra or Floyd-Warshall.
 *
 * Units: lengths km, angles rad (from +x, counter-clockwise), curvature
 * 1/km, radar cost 1/km^3 (the integral of 1/d^4 ds); world frame x east,
 * y north.
 *
 * Part 1 (this section) is generic: shortest paths on a dense cost matrix.
 * The matrix is caller-owned, row-major, n x n: cost[i * n + j] is the cost
 * of the directed edge i -> j.  A cost < 0 (write PHF_GRAPH_NO_EDGE) means
 * "no edge"; the diagonal is ignored (a vertex reaches itself at cost 0).
 * Every other entry must be finite and >= 0 (NaN or +-Inf gives
 * PHF_E_NONFINITE).
 *
 * Floyd-Warshall and Dijkstra break ties differently: on graphs whose
 * cheapest paths are unique they return the same paths; their costs agree to
 * rounding (they add the same edge costs in different orders).
 */
#ifndef PHF_GRAPH_H
#define PHF_GRAPH_H

#include <stddef.h>
#include "phf_config.h"
#include "phf_status.h"
#include "phf_math.h"
#include "phf_geom.h"
#include "phf_delaunay.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ==== Part 1: shortest paths ============================================== */

/* "No edge" in a cost matrix, "unreachable" in a distance. */
#define PHF_GRAPH_NO_EDGE PHF_R(-1.0)

/* ---- Floyd-Warshall: all pairs ---------------------------------------------
 * O(n^3) time, O(n^2) memory: with V = PHF_MAX_GRAPH_VERTICES,
 * sizeof(phf_apsp) = offsetof(phf_apsp, dist) + V^2 (sizeof(phf_real) +
 * sizeof(short)), rounded up to a multiple of phf_real's alignment (the
 * count n and its padding before dist; tests/test_graph.c checks it;
 * phf_sizeof_apsp() gives a build's figure): 8 + 10 V^2 = 163848 bytes at
 * the default V = 128 with 8-byte doubles. */
typedef struct phf_apsp {
    int n;                                                   /* vertices */
    /* dist[i*n+j]: cost of a cheapest path i -> j, PHF_GRAPH_NO_EDGE if none;
     * dist[i*n+i] = 0. */
    phf_real dist[PHF_MAX_GRAPH_VERTICES * PHF_MAX_GRAPH_VERTICES];
    /* next[i*n+j]: the vertex after i on that path (j itself for a direct
     * edge), -1 if j is unreachable from i; next[i*n+i] = i. */
    short next[PHF_MAX_GRAPH_VERTICES * PHF_MAX_GRAPH_VERTICES];
} phf_apsp;

/* All-pairs cheapest paths of the n x n matrix `cost` (1 <= n <=
 * PHF_MAX_GRAPH_VERTICES) into *out. */
PHF_API PHF_WARN_UNUSED phf_status phf_floyd_warshall(int n, const phf_real *cost, phf_apsp *out);

/* The vertices of the cheapest path from -> to (from first, to last; a
 * single vertex when from == to) into path[0 .. *len-1].  PHF_E_UNREACHABLE
 * when there is none, PHF_E_CAPACITY when it has more than cap vertices
 * (*len is then the number needed). */
PHF_API PHF_WARN_UNUSED phf_status phf_apsp_path(const phf_apsp *a, int from, int to,
                                                 int *path, int cap, int *len);

/* ---- Dijkstra: one source --------------------------------------------------
 * O(n^2) time (dense matrix, no heap), O(n) memory beyond the matrix:
 * at the default capacity sizeof(phf_sssp) is about 1.4 kB. */
typedef struct phf_sssp {
    int n, source;
    phf_real dist[PHF_MAX_GRAPH_VERTICES];     /* as phf_apsp.dist[source*n+v] */
    short prev[PHF_MAX_GRAPH_VERTICES];        /* vertex before v on its path; -1 if none (or v = source) */
    unsigned char done[PHF_MAX_GRAPH_VERTICES];/* scratch: settled */
} phf_sssp;

/* Cheapest paths from `source` of the n x n matrix `cost` into *out. */
PHF_API PHF_WARN_UNUSED phf_status phf_dijkstra(int n, const phf_real *cost, int source, phf_sssp *out);

/* As phf_apsp_path, from out->source to `to`. */
PHF_API PHF_WARN_UNUSED phf_status phf_sssp_path(const phf_sssp *s, int to, int *path, int cap, int *len);

PHF_API size_t phf_sizeof_apsp(void);
PHF_API size_t phf_sizeof_sssp(void);

/* ==== Part 2: candidate waypoints =========================================
 *
 * Threats are numbered rectangles first, then radars: threat k < n_rects is
 * map->rect[k], threat n_rects + m is map->radar[m].  A threat's centre is
 * the rectangle's centre or the radar's centre.
 *
 * Delaunay candidates (paper Fig. 1).  The threat centres are triangulated;
 * for each Delaunay edge c_i -- c_j (length L, unit direction u):
 *  - a threat's "size" along the edge, t_i, is the distance from its centre
 *    to where the edge leaves it: for a rectangle the length of the edge
 *    inside it from its centre (the half-chord along u), for a radar its
 *    radius;
 *  - the gap is L - t_i - t_j; the edge is dropped when the gap is less
 *    than the formation's width 2 * safety_radius;
 *  - the sliding interval [a, b] is the part of the edge that keeps at
 *    least safety_radius (Euclidean distance) from both threats: a is the
 *    point of the edge beyond threat i at distance exactly safety_radius
 *    from it, b the same for threat j (closed form; for a rectangle this is
 *    further than t_i + safety_radius when the edge leaves it obliquely);
 *    the edge is dropped when a lies beyond b;
 *  - the waypoint divides the edge in the ratio of the sizes,
 *    |p - c_i| : |p - c_j| = t_i : t_j (so it also divides the gap in that
 *    ratio), clamped into [a, b];
 *  - the candidate is kept only if p itself keeps safety_radius from every
 *    rectangle and from the area boundary; then [a, b] is shortened, where
 *    another rectangle or the area boundary cuts into it, to the longest
 *    stretch around p every point of which keeps safety_radius from every
 *    rectangle and the boundary (bisection to 2^-60 of its length): stage 1
 *    may slide p anywhere in it without leaving the free space.  Each end
 *    then keeps exactly safety_radius from threat i (j), or from the
 *    rectangle or boundary that cut the interval.
 * Radars are treated as threats here exactly like rectangles (as the paper
 * does): candidates sit outside radar circles where there is room, and a
 * pair of overlapping radars drops its edge.  Radars stay soft in the graph
 * itself: edges may cross them and pay the radar cost.
 *
 * Outer candidates (the paper is silent): paths round the outside of the
 * threat field need waypoints there.  For every threat and each of the
 * four axis directions, the ray from its centre is followed to the area
 * boundary; the span from "safety_radius beyond the threat" to "the
 * boundary inset by safety_radius" is clipped to the inset area (a threat
 * may lie partly or wholly outside the area: a ray that runs outside the
 * inset area gives nothing, one that enters it from outside starts where
 * it enters); if the span is not empty and comes no closer than
 * safety_radius to any other threat (rectangle, or radar circle), its
 * middle is a candidate and the span is its sliding interval (every point
 * of it keeps safety_radius from every rectangle and the boundary).
 * Threats outside the area thus add no candidates outside it, and every
 * candidate (Delaunay, outer, corner) and its whole interval lie inside
 * the area inset by safety_radius (to 1e-9 km).  Finally the
 * four corners of the area inset by safety_radius are candidates (interval
 * of zero length) when they keep safety_radius from every rectangle.
 */

typedef enum phf_vertex_kind {
    PHF_VERTEX_START = 0,     /* the start (graph vertex 0) */
    PHF_VERTEX_GOAL = 1,      /* the goal (graph vertex 1) */
    PHF_VERTEX_LEAD_OUT = 2,  /* one turning radius ahead of the start (vertex 2) */
    PHF_VERTEX_LEAD_IN = 3,   /* one turning radius before the goal (vertex 3) */
    PHF_VERTEX_DELAUNAY = 4,  /* candidate on a Delaunay edge between threat[0] and threat[1] */
    PHF_VERTEX_OUTER = 5,     /* candidate between threat[0] and the area boundary */
    PHF_VERTEX_CORNER = 6     /* inset corner of the area */
} phf_vertex_kind;

typedef struct phf_candidate {
    phf_vec2 p;          /* the waypoint, km */
    phf_vec2 a, b;       /* sliding interval: p(lambda) = a + lambda (b - a), lambda in [0, 1], km */
    phf_real lambda;     /* p = p(lambda) */
    int kind;            /* phf_vertex_kind */
    int threat[2];       /* the threats it lies between; -1 for none (boundary, corner, start...) */
} phf_candidate;

/* Candidates, at most PHF_MAX_GRAPH_VERTICES - 4 (the rest of the graph's
 * vertices are start, goal and their lead points). */
#define PHF_MAX_CANDIDATES (PHF_MAX_GRAPH_VERTICES - 4)
typedef struct phf_candidates {
    int n;
    phf_candidate c[PHF_MAX_CANDIDATES];
} phf_candidates;

/* The candidate waypoints of `map` for a formation of safety radius
 * `safety_radius` (km, >= 0).  `dt` is scratch for the triangulation.
 * PHF_E_CAPACITY when there are more than PHF_MAX_CANDIDATES. */
PHF_API PHF_WARN_UNUSED phf_status phf_candidates_build(const phf_threat_map *map, phf_real safety_radius,
                                                        phf_delaunay *dt, phf_candidates *out);

/* ==== Part 3: the waypoint graph ==========================================
 *
 * Vertices: 0 start, 1 goal, 2 lead-out, 3 lead-in, then the candidates.
 * Edges are undirected (the cost matrix is symmetric):
 *  - start -- lead-out and lead-in -- goal only: the start and the goal
 *    connect to nothing else;
 *  - between any two other vertices whose straight segment lies inside the
 *    area and keeps at least safety_radius from every rectangle (obstacle or
 *    no-fly zone); otherwise J_safe is infinite and the edge is absent.
 * Cost of an edge (paper Eq. 19):  w_length * d + w_radar * R + turn, with d
 * its length (km), R = sum over radars of the integral of 1/dist^4 along the
 * part of the segment inside the radar circle (1/km^3), and turn (below).
 *
 * Headings.  The lead-out point lies one turning radius rho = 1/kappa_max
 * ahead of the start along its heading, the lead-in point rho behind the
 * goal along the goal heading, and every path passes through both.  Why: a
 * curve with |kappa| <= kappa_max that leaves the start with its heading
 * cannot turn by more than about one radian within its first rho of arc,
 * so it first has to go roughly straight ahead; the straight lead leg
 * stands for that stretch, and it must keep safety_radius from every
 * rectangle and stay inside the area, else the start (goal) is
 * PHF_E_BLOCKED.  A leg leaving the lead-out point at an angle phi to the
 * start heading costs in addition w_turn * rho * |phi| (the length of that
 * turn flown at the minimum radius), and likewise a leg arriving at the
 * lead-in point at an angle phi to the goal heading; so a first leg that
 * doubles back on the heading is expensive rather than silently cheap.
 * Checking the turning circles instead would need the arcs' clearance and
 * still not say where the curve rejoins the leg; lead points are simple,
 * and the optimiser can slide nothing through them (their interval has
 * zero length).
 *
 * Memory (defaults, x86-64; phf_sizeof_graph() and phf_sizeof_apsp() give
 * the figures of a build): sizeof(phf_graph) = 187968 bytes, of which the
 * n x n cost matrix is 128 * 128 * 8 = 131072 and the triangulation
 * scratch 37224; Floyd-Warshall on g->cost needs a phf_apsp more (163848
 * bytes), Dijkstra (phf_graph_search) only the phf_sssp inside phf_graph.
 */

typedef struct phf_graph_params {
    phf_real safety_radius;  /* R_uavs, km, >= 0 */
    phf_real kappa_max;      /* the formation's curvature bound, 1/km, > 0 */
    phf_real w_length;       /* alpha, cost per km, > 0 */
    phf_real w_radar;        /* gamma (the planner's phf_plan_settings.w_radar), cost per unit of radar
                                cost R (so in cost x km^3), >= 0 */
    phf_real w_turn;         /* cost per km of minimum-radius turn at the lead points, >= 0 (w_length is a fair choice) */
    phf_real radar_d_min;    /* km, >= PHF_RADAR_MIN_D_MIN: the radar integrand is 1/max(d, radar_d_min)^4
                                (phf_radar_cost_segment) */
} phf_graph_params;

typedef struct phf_graph {
    int n;                                     /* vertices, 4 + candidates */
    phf_graph_params params;
    phf_vec2 start, goal;                      /* km */
    phf_real start_heading, goal_heading;      /* rad */
    /* vertex[v].p is vertex v; start, goal and lead points have a = b = p,
     * lambda 0, threat -1. */
    phf_candidate vertex[PHF_MAX_GRAPH_VERTICES];
    /* n x n, row-major (stride n, not PHF_MAX_GRAPH_VERTICES), symmetric;
     * PHF_GRAPH_NO_EDGE where there is no edge. */
    phf_real cost[PHF_MAX_GRAPH_VERTICES * PHF_MAX_GRAPH_VERTICES];
    phf_sssp sssp;                             /* Dijkstra from the start, after phf_graph_search */
    phf_candidates cand;                       /* scratch */
    phf_delaunay dt;                           /* scratch */
} phf_graph;

/* Builds the waypoint graph of `map` for a start and a goal pose (km, rad).
 * PHF_E_BLOCKED when the start or the goal is outside the area, closer
 * than safety_radius to a rectangle, or its lead leg is (see above). */
PHF_API PHF_WARN_UNUSED phf_status phf_graph_build(const phf_threat_map *map, const phf_graph_params *params,
                                                   phf_vec2 start, phf_real start_heading,
                                                   phf_vec2 goal, phf_real goal_heading, phf_graph *g);

/* The cheapest path of a built graph: waypoints, start first, goal last. */
typedef struct phf_graph_path {
    int n;                                     /* waypoints, 4 <= n <= PHF_MAX_WAYPOINTS */
    int vertex[PHF_MAX_WAYPOINTS];             /* graph vertex of each */
    /* waypoint k is wp[k].p; for an interior candidate, wp[k].a, wp[k].b
     * is its sliding interval (for stage 1 of the optimiser). */
    phf_candidate wp[PHF_MAX_WAYPOINTS];
    phf_real cost;                             /* sum of the edge costs (Eq. 19) */
} phf_graph_path;

/* Dijkstra from the start to the goal of g (kept in g->sssp).
 * PHF_E_UNREACHABLE when there is no path; PHF_E_CAPACITY when it has
 * more than PHF_MAX_WAYPOINTS waypoints. */
PHF_API PHF_WARN_UNUSED phf_status phf_graph_search(phf_graph *g, phf_graph_path *out);

/* The same path from a Floyd-Warshall result of g->cost (phf_floyd_warshall
 * on g->n, g->cost), for callers who want all pairs. */
PHF_API PHF_WARN_UNUSED phf_status phf_graph_path_from_apsp(const phf_graph *g, const phf_apsp *a,
                                                            phf_graph_path *out);

PHF_API size_t phf_sizeof_candidates(void);
PHF_API size_t phf_sizeof_graph(void);
PHF_API size_t phf_sizeof_graph_path(void);

#ifdef __cplusplus
}
#endif
#endif /* PHF_GRAPH_H */
