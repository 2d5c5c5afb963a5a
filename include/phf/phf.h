/*
 * phf.h -- libphf, formation reference path planning with quintic
 * Pythagorean-hodograph curves.  Include this umbrella header, or the
 * module headers one by one.
 *
 * Modules (one header each; src/ mirrors them):
 *   phf_config.h      capacities and precision, the one options block
 *   phf_status.h      status codes, version, attributes
 *   phf_math.h        constants, vectors, our own sin/cos/atan2
 *   phf_rng.h         seeded PCG32
 *   phf_bernstein.h   Bernstein polynomials, certified maxima
 *   phf_formation.h   formation limits (paper Eqs. 7-18), exact per-UAV kinematics
 *   phf_verify.h      certified curvature / speed / turn-rate checks of PH segments
 *   phf_geom.h        threat map: rectangles, radars, clearance, radar cost
 *   phf_predicates.h  exact orientation and in-circle tests
 *   phf_delaunay.h    Bowyer-Watson triangulation
 *   phf_graph.h       candidate waypoints, waypoint graph, Floyd-Warshall, Dijkstra
 *   phf_ph.h          quintic Pythagorean-hodograph curves (C1 Hermite, closed-form length)
 *   phf_g2.h          curvature-continuous legs: PH quintic triarcs (G2, and G3 rate-continuous)
 *   phf_optim.h       optimiser interface, registry, MHPSGA / HPSGA
 *   phf_plan.h        the end-to-end planner and per-UAV reference paths
 */
#ifndef PHF_H
#define PHF_H

#include "phf_config.h"
#include "phf_status.h"
#include "phf_math.h"
#include "phf_rng.h"
#include "phf_bernstein.h"
#include "phf_formation.h"
#include "phf_verify.h"
#include "phf_geom.h"
#include "phf_predicates.h"
#include "phf_delaunay.h"
#include "phf_graph.h"
#include "phf_ph.h"
#include "phf_g2.h"
#include "phf_optim.h"
#include "phf_plan.h"

/* Nonzero when the structs this translation unit sees have the sizes the
 * linked library was compiled with: the same PHF_ABI_VERSION, and sizeof
 * of every public struct whose size follows phf_config.h's capacities or
 * precision equal to the library's phf_sizeof_*().  A program compiled
 * with other capacities than the library (headers of another build, a
 * stray -D) would otherwise hand it structs of the wrong size.  Call it
 * once at start-up, before any other libphf call:
 *
 *     if (!PHF_LAYOUT_MATCHES()) {
 *         fprintf(stderr, "libphf: built with other capacities than this program\n");
 *         return EXIT_FAILURE;
 *     }
 *
 * The headers `make install` installs carry the library's values (their
 * phf_config.h is generated), so a consumer built against them matches by
 * construction; the check is for the headers of a source tree or a copy.
 * phf_get_capacities() says which values the library has. */
#define PHF_LAYOUT_MATCHES() \
    (phf_abi_version() == PHF_ABI_VERSION && \
     phf_sizeof_formation() == sizeof(phf_formation) && \
     phf_sizeof_threat_map() == sizeof(phf_threat_map) && \
     phf_sizeof_ph5() == sizeof(phf_ph5) && \
     phf_sizeof_uav_extrema() == sizeof(phf_uav_extrema) && \
     phf_sizeof_delaunay() == sizeof(phf_delaunay) && \
     phf_sizeof_apsp() == sizeof(phf_apsp) && \
     phf_sizeof_sssp() == sizeof(phf_sssp) && \
     phf_sizeof_candidates() == sizeof(phf_candidates) && \
     phf_sizeof_graph() == sizeof(phf_graph) && \
     phf_sizeof_graph_path() == sizeof(phf_graph_path) && \
     phf_sizeof_opt_workspace() == sizeof(phf_opt_workspace) && \
     phf_sizeof_opt_problem() == sizeof(phf_opt_problem) && \
     phf_sizeof_opt_result() == sizeof(phf_opt_result) && \
     phf_sizeof_opt_registry() == sizeof(phf_opt_registry) && \
     phf_sizeof_scenario() == sizeof(phf_scenario) && \
     phf_sizeof_plan_settings() == sizeof(phf_plan_settings) && \
     phf_sizeof_plan_result() == sizeof(phf_plan_result) && \
     phf_sizeof_plan_workspace() == sizeof(phf_plan_workspace))

#endif /* PHF_H */
