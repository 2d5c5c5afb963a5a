/*
 * phf_status.h -- status codes, version and the attribute macros every
 * libphf header uses.
 *
 * Every fallible call returns a phf_status: PHF_OK (0) on success, a
 * negative code otherwise.  Outputs go through pointer arguments and are
 * left in an unspecified but safe state (never half-written past a
 * capacity) when the status is not PHF_OK, unless a function says more.
 */
#ifndef PHF_STATUS_H
#define PHF_STATUS_H

#include "phf_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Attributes --------------------------------------------------------- */
#if defined(__GNUC__) || defined(__clang__)
#  define PHF_API __attribute__((visibility("default")))
#  define PHF_NONNULL(...) __attribute__((nonnull(__VA_ARGS__)))
#  define PHF_WARN_UNUSED __attribute__((warn_unused_result))
#else
#  define PHF_API
#  define PHF_NONNULL(...)
#  define PHF_WARN_UNUSED
#endif
/* The core checks its pointer arguments at run time and returns
 * PHF_E_NULL; the nonnull attribute would let the compiler delete those
 * checks, so it is only applied where PHF_ENABLE_NONNULL is defined
 * (callers' builds that want the compile-time warnings). */
#if defined(PHF_BUILD) || !defined(PHF_ENABLE_NONNULL)
#  undef PHF_NONNULL
#  define PHF_NONNULL(...)
#endif

/* ---- Version ------------------------------------------------------------ */
#define PHF_VERSION_MAJOR 0
#define PHF_VERSION_MINOR 1
#define PHF_VERSION_PATCH 0
#define PHF_VERSION_STRING "0.1.0"
/* Bumped whenever a public struct layout or a function signature changes. */
#define PHF_ABI_VERSION 5

/* ---- Status ------------------------------------------------------------- */
typedef enum phf_status {
    PHF_OK = 0,
    PHF_E_NULL = -1,          /* a required pointer argument is NULL */
    PHF_E_BAD_ARG = -2,       /* an argument is out of its documented range */
    PHF_E_NONFINITE = -3,     /* an input number is NaN or infinite */
    PHF_E_CAPACITY = -4,      /* a compile-time capacity would be exceeded */
    PHF_E_DEGENERATE = -5,    /* degenerate geometry (coincident points, zero length...) */
    PHF_E_INFEASIBLE = -6,    /* no solution satisfies the hard constraints */
    PHF_E_UNREACHABLE = -7,   /* the goal cannot be reached from the start */
    PHF_E_NOT_FOUND = -8,     /* a name (optimiser...) is not registered */
    PHF_E_NO_CONVERGENCE = -9,/* an iterative method did not converge in its bound */
    PHF_E_STOPPED = -10,      /* stopped by the caller's stop callback */
    PHF_E_BLOCKED = -11       /* start or goal inside, or too close to, an obstacle or outside the area */
} phf_status;

/* A short, static, English description of a status ("capacity exceeded").
 * Never NULL; unknown codes give "unknown status". */
PHF_API const char *phf_status_str(phf_status status);

/* The symbolic name of a status ("PHF_E_CAPACITY"); never NULL. */
PHF_API const char *phf_status_name(phf_status status);

/* PHF_ABI_VERSION of the compiled library (compare with the header's). */
PHF_API int phf_abi_version(void);

/* PHF_VERSION_STRING of the compiled library. */
PHF_API const char *phf_version(void);

/* The capacities the library was compiled with (phf_config.h), so that a
 * binding can size its mirrors of the public structs at load time. */
typedef struct phf_capacities {
    int max_slots, max_obstacles, max_radars;
    int dt_max_points, dt_max_triangles, dt_max_edges;
    int max_graph_vertices, max_waypoints, max_dim;
    int max_populations, max_particles, max_generations, max_optimizers;
    int real_size;                /* sizeof(phf_real): 8 (double) or 4 (float) */
} phf_capacities;

PHF_API phf_status phf_get_capacities(phf_capacities *out);

#ifdef __cplusplus
}
#endif
#endif /* PHF_STATUS_H */
