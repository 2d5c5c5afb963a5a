/*
 * phf_config.h -- libphf build options, in one place.
 *
 * Every capacity of the core is a compile-time constant, so that every
 * workspace is a plain struct of known size that a firmware can declare
 * `static`.  Override any of them on the compiler command line, e.g.
 *
 *     make CPPFLAGS='-DPHF_MAX_OBSTACLES=128 -DPHF_MAX_WAYPOINTS=24'
 *
 * The whole library (and whoever includes its headers) must be built with
 * the same values.  `make lib` writes this header with the values of its
 * CPPFLAGS baked in to $(BUILD)/include/phf/phf_config.h, and `make install`
 * installs that one: a program compiled against the installed headers needs
 * no -D and gets an #error for a different one.  At run time
 * PHF_LAYOUT_MATCHES() (phf.h) compares the program's sizeof of every public
 * struct with the library's phf_sizeof_*() (and phf_abi_version(); a binding
 * does the same at load time).  `make size` prints the size of every
 * workspace at the chosen values.
 */
#ifndef PHF_CONFIG_H
#define PHF_CONFIG_H

/* ---- Precision ---------------------------------------------------------
 * phf_real is double unless PHF_USE_FLOAT is defined.  All literals in the
 * core are written PHF_R(1.5) and all maths goes through the phf_* wrappers
 * of phf_math.h, so that a float build needs no source change.
 * (The float build is prepared, not yet supported or tested.) */
#ifdef PHF_USE_FLOAT
typedef float phf_real;
#define PHF_R(x) (x##f)
#else
typedef double phf_real;
#define PHF_R(x) (x)
#endif

/* ---- Formation ---------------------------------------------------------- */
/* UAVs (slots) in one formation. */
#ifndef PHF_MAX_SLOTS
#define PHF_MAX_SLOTS 8
#endif

/* ---- Threat map --------------------------------------------------------- */
/* Axis-aligned rectangles: obstacles and no-fly zones together. */
#ifndef PHF_MAX_OBSTACLES
#define PHF_MAX_OBSTACLES 64
#endif
/* Radar circles, at most 32 (stage 2's sampling keeps sets of them as bit
 * masks in an unsigned long). */
#ifndef PHF_MAX_RADARS
#define PHF_MAX_RADARS 32
#endif
/* Threats of both kinds: the points the candidate triangulation is built on. */
#define PHF_MAX_THREATS (PHF_MAX_OBSTACLES + PHF_MAX_RADARS)

/* ---- Delaunay triangulation --------------------------------------------- */
/* Input points of one triangulation (threat centres, plus a few extra). */
#ifndef PHF_DT_MAX_POINTS
#define PHF_DT_MAX_POINTS 256
#endif
/* Triangles during construction, the ghost triangles included: the
 * "super-triangle" is one symbolic vertex at infinity joined to every hull
 * edge (src/phf_delaunay.c), so n points make 2(n + 1) - 4 = 2n - 2
 * triangles (a triangulated sphere of n + 1 vertices); 2(n + 3) leaves 8
 * to spare. */
#define PHF_DT_MAX_TRIANGLES (2 * (PHF_DT_MAX_POINTS + 3))
/* Edges of one triangulation: at most 3n - 3 - h <= 3n. */
#define PHF_DT_MAX_EDGES (3 * PHF_DT_MAX_POINTS)

/* ---- Waypoint graph ----------------------------------------------------- */
/* Vertices of the waypoint graph: start, goal, their lead-in/lead-out
 * points and the candidate waypoints.  Floyd-Warshall stores an n x n cost
 * matrix (phf_real) and next-hop matrix (short): see phf_graph.h. */
#ifndef PHF_MAX_GRAPH_VERTICES
#define PHF_MAX_GRAPH_VERTICES 128
#endif

/* ---- Path and optimiser ------------------------------------------------- */
/* Waypoints of one path, start and goal included (the graph path also
 * holds the two lead points, so at least 4). */
#ifndef PHF_MAX_WAYPOINTS
#define PHF_MAX_WAYPOINTS 16
#endif
/* Dimension of one optimisation problem: up to three free parameters per
 * waypoint (tangent modulus, heading, curvature for G2 joins). */
#define PHF_MAX_DIM (3 * PHF_MAX_WAYPOINTS)
/* Subpopulations of MHPSGA, and particles in each. */
#ifndef PHF_MAX_POPULATIONS
#define PHF_MAX_POPULATIONS 8
#endif
#ifndef PHF_MAX_PARTICLES
#define PHF_MAX_PARTICLES 32
#endif
/* Generations of one optimisation run (its convergence history). */
#ifndef PHF_MAX_GENERATIONS
#define PHF_MAX_GENERATIONS 256
#endif

/* Optimisers one registry can hold (built-ins and plugins). */
#ifndef PHF_MAX_OPTIMIZERS
#define PHF_MAX_OPTIMIZERS 16
#endif

/* ---- Features ----------------------------------------------------------- */
/* Curvature-continuous (G2) legs: PH quintic triarcs and their G3 rate solve
 * (src/phf_g2.c, about 6 KiB of Cortex-M7 code).  0 leaves them out: a
 * G1-only firmware; phf_plan then refuses PHF_CONTINUITY_G2 with
 * PHF_E_BAD_ARG and the phf_g2_* functions are not in the library. */
#ifndef PHF_WITH_G2
#define PHF_WITH_G2 1
#endif

/* ---- How the capacities relate (checked at compile time) --------------- */
#define PHF_STATIC_ASSERT(cond, name) typedef char phf_static_assert_##name[(cond) ? 1 : -1]
PHF_STATIC_ASSERT(PHF_MAX_SLOTS >= 1, slots_at_least_one);
PHF_STATIC_ASSERT(PHF_MAX_OBSTACLES >= 1 && PHF_MAX_RADARS >= 0, threats_nonnegative);
PHF_STATIC_ASSERT(PHF_MAX_RADARS <= 32, radars_fit_in_a_bit_set);
PHF_STATIC_ASSERT(PHF_DT_MAX_POINTS >= PHF_MAX_THREATS + 4, dt_holds_every_threat);
PHF_STATIC_ASSERT(PHF_DT_MAX_POINTS <= 30000, dt_indices_fit_in_int);
PHF_STATIC_ASSERT(PHF_MAX_GRAPH_VERTICES >= 4 && PHF_MAX_GRAPH_VERTICES <= 32767, graph_next_hop_fits_in_short);
PHF_STATIC_ASSERT(PHF_MAX_WAYPOINTS >= 4 && PHF_MAX_WAYPOINTS <= PHF_MAX_GRAPH_VERTICES, waypoints_fit_in_graph);
PHF_STATIC_ASSERT(PHF_MAX_POPULATIONS >= 1 && PHF_MAX_PARTICLES >= 2, swarm_not_empty);
PHF_STATIC_ASSERT(PHF_MAX_GENERATIONS >= 1, history_not_empty);

#endif /* PHF_CONFIG_H */
