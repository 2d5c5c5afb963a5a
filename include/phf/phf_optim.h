/*
 * phf_optim.h -- the optimiser interface ("plugins") and the built-in
 * MHPSGA / HPSGA of the seed paper.
 *
 * The planner maximises a fitness over a box twice: stage 1 slides the
 * waypoints along their Delaunay edges (one parameter in [0, 1] per
 * waypoint), stage 2 chooses each waypoint's tangent modulus (km) and
 * heading (rad).  This module knows nothing of paths: a problem is a box
 * lower[j] <= x[j] <= upper[j] (in whatever unit the caller's parameter
 * has) and a fitness callback to be MAXIMISED (the paper's fitness is
 * 1 / cost > 0).  A NaN or infinite fitness counts as the worst possible.
 *
 * An optimiser is an entry {name, description, run, config} of constant data.
 * The built-ins (see doc/OPTIMIZER.md for every choice the paper leaves
 * open) are
 *   "mhpsga"      the paper's multi-population hybrid PSO-GA, greedy;
 *   "hpsga"       the same with ONE population of populations x particles
 *                 particles (same particles, same evaluations), no migration;
 *   "mhpsga-div"  a documented variant that keeps diversity: accept-always
 *                 moves with elitist personal bests, blend crossover that
 *                 may overshoot, multi-scale mutation;
 *   "hpsga-div"   that variant with one population.
 * Plugins (an NLopt wrapper, ...) are added to a caller-owned registry with
 * phf_opt_registry_add(); nothing in the core changes.
 *
 * Everything is deterministic: the only randomness is one phf_rng seeded
 * from problem->seed and consumed in a fixed order, so the same problem and
 * seed give a bit-identical result on every IEEE-754 target.
 * No heap: the caller owns the workspace (phf_sizeof_opt_workspace()).
 */
#ifndef PHF_OPTIM_H
#define PHF_OPTIM_H

#include <stddef.h>
#include <stdint.h>
#include "phf_config.h"
#include "phf_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Longest optimiser name, terminating NUL included. */
#define PHF_OPT_NAME_MAX 64

/* Fitness of x[0..dim-1], to be maximised.  x is inside the problem's box.
 * A non-finite return value is the worst possible fitness. */
typedef phf_real (*phf_opt_fitness_fn)(const phf_real *x, int dim, void *data);

/* The fitness for a caller that needs it only where it exceeds `bar`: it
 * returns fitness(x) bit for bit when that is > bar, and otherwise any
 * value <= bar, so it may stop computing as soon as it has proven
 * fitness(x) <= bar.  A greedy optimiser, which keeps a candidate only
 * when it is strictly better than the particle's fitness, loses nothing. */
typedef phf_real (*phf_opt_fitness_above_fn)(const phf_real *x, int dim, phf_real bar, void *data);

/* Called before every generation with the number of generations completed
 * so far (0 right after the initial population, never after the last one),
 * the fitness calls used so far and the best fitness so far.  Nonzero stops
 * the run before that generation: the best so far is returned and the run
 * returns PHF_E_STOPPED (the result is complete and valid). */
typedef int (*phf_opt_stop_fn)(void *data, int generation, long evaluations, phf_real best);

typedef struct phf_opt_problem {
    int dim;                        /* 1 .. PHF_MAX_DIM */
    phf_real lower[PHF_MAX_DIM];    /* finite, lower[j] < upper[j]; unit of the caller's parameter */
    phf_real upper[PHF_MAX_DIM];
    phf_opt_fitness_fn fitness;     /* required */
    void *fitness_data;             /* passed to fitness, may be NULL */
    /* Deterministic budget: every fitness call counts, the initial
     * population's included.  0: no budget, the generations limit the run.
     * MHPSGA/HPSGA need at least populations x particles. */
    long max_evaluations;
    uint64_t seed;                  /* seeds the optimiser's one phf_rng */
    phf_opt_stop_fn stop;           /* NULL: never stop early */
    void *stop_data;
    /* NULL, or dim finite values placed (clamped to the box) into the
     * initial population as its first particle. */
    const phf_real *x0;
    /* NULL, or the same fitness with a bar (same fitness_data): an
     * optimiser may call it instead of `fitness` where only values above
     * the bar matter (the built-in greedy ones do; each call counts as a
     * fitness call).  A wrapper that replaces `fitness` must replace or
     * clear this too. */
    phf_opt_fitness_above_fn fitness_above;
} phf_opt_problem;

typedef struct phf_opt_settings {
    int populations;          /* N_pop, 1 .. PHF_MAX_POPULATIONS (paper 5) */
    int particles;            /* M per population, 2 .. PHF_MAX_PARTICLES (paper 20) */
    int generations;          /* T, 1 .. PHF_MAX_GENERATIONS (paper 50) */
    int migration_interval;   /* migrate every this many generations; 0 never (paper 5) */
    /* Each population draws its crossover probability uniformly in
     * [crossover_min, crossover_max] and its mutation probability (per
     * coordinate) in [mutation_min, mutation_max] once, at the start.
     * 0 <= min <= max <= 1. Paper: (0.7, 0.9) and (0.01, 0.1). */
    phf_real crossover_min, crossover_max;
    phf_real mutation_min, mutation_max;
} phf_opt_settings;

/* How a run ended (phf_opt_result.termination). */
typedef enum phf_opt_termination {
    PHF_OPT_DONE_GENERATIONS = 0, /* all settings->generations ran */
    PHF_OPT_DONE_BUDGET = 1,      /* max_evaluations reached (last generation may be partial) */
    PHF_OPT_DONE_STOPPED = 2      /* the stop callback asked to stop */
} phf_opt_termination;

typedef struct phf_opt_result {
    phf_real x[PHF_MAX_DIM];      /* best point found, inside the box (dim values used) */
    phf_real fitness;             /* its fitness (phf_opt_worst_fitness() if never finite) */
    int dim;
    long evaluations;             /* fitness calls made */
    int generations;              /* generations run (begun), 0 .. settings->generations */
    int termination;              /* a phf_opt_termination */
    /* history[g]: best fitness after generation g + 1, g < generations. */
    phf_real history[PHF_MAX_GENERATIONS];
    /* diversity[g]: after generation g + 1, the mean over all particles of
     * the normalised distance from the particle's position to its
     * population's best, sqrt(mean_j ((x_j - b_j) / (upper_j - lower_j))^2),
     * in [0, 1]; 0 means every population has collapsed onto one point. */
    phf_real diversity[PHF_MAX_GENERATIONS];
} phf_opt_result;

/* The fitness a non-finite fitness value is replaced by: the most negative
 * finite phf_real. */
PHF_API phf_real phf_opt_worst_fitness(void);

/* Caller-owned scratch memory of every built-in optimiser, fixed size from
 * the capacities (about 2 x POPULATIONS x PARTICLES x MAX_DIM reals).
 * Contents are private. */
typedef struct phf_opt_workspace {
    phf_real pos[PHF_MAX_POPULATIONS * PHF_MAX_PARTICLES][PHF_MAX_DIM];
    phf_real best_pos[PHF_MAX_POPULATIONS * PHF_MAX_PARTICLES][PHF_MAX_DIM];
    phf_real fit[PHF_MAX_POPULATIONS * PHF_MAX_PARTICLES];
    phf_real best_fit[PHF_MAX_POPULATIONS * PHF_MAX_PARTICLES];
    phf_real cand[PHF_MAX_DIM];
    phf_real p_cross[PHF_MAX_POPULATIONS];
    phf_real p_mut[PHF_MAX_POPULATIONS];
    int first[PHF_MAX_POPULATIONS];   /* first particle of each population */
    int count[PHF_MAX_POPULATIONS];   /* its particles */
    int best[PHF_MAX_POPULATIONS];    /* index of its best personal best */
} phf_opt_workspace;

/* ---- Optimisers and plugins --------------------------------------------- */
typedef struct phf_optimizer phf_optimizer;

/* Runs `self` on the problem.  Must: validate (phf_opt_check), use only
 * `workspace` and the stack, honour max_evaluations and stop, fill every
 * field of *result, return PHF_OK, PHF_E_STOPPED (result valid) or an
 * error status. */
typedef phf_status (*phf_opt_run_fn)(const phf_optimizer *self,
                                     const phf_opt_problem *problem,
                                     const phf_opt_settings *settings,
                                     phf_opt_workspace *workspace,
                                     phf_opt_result *result);

struct phf_optimizer {
    const char *name;         /* unique, 1 .. PHF_OPT_NAME_MAX - 1 chars, e.g. "nlopt:GN_ISRES" */
    const char *description;  /* one line of English, may be NULL */
    phf_opt_run_fn run;       /* required */
    const void *config;       /* the plugin's own constant data (e.g. an algorithm id); may be NULL */
};

/* Paper defaults: 5 populations x 20 particles x 50 generations,
 * migration every 5, crossover (0.7, 0.9), mutation (0.01, 0.1). */
PHF_API PHF_WARN_UNUSED phf_status phf_opt_settings_default(phf_opt_settings *settings);

/* Validates a problem and settings: NULL pointers -> PHF_E_NULL;
 * non-finite bound or x0 -> PHF_E_NONFINITE; dim, populations, particles,
 * generations beyond their capacities -> PHF_E_CAPACITY; dim < 1,
 * lower >= upper, negative budget or interval, probabilities outside
 * 0 <= min <= max <= 1 -> PHF_E_BAD_ARG.  (The budget-versus-population
 * check belongs to each optimiser.) */
PHF_API PHF_WARN_UNUSED phf_status phf_opt_check(const phf_opt_problem *problem,
                                                 const phf_opt_settings *settings);

/* Runs an optimiser (checks opt, opt->run and the problem, then calls
 * opt->run).  Returns PHF_OK, PHF_E_STOPPED (result valid) or an error. */
PHF_API PHF_WARN_UNUSED phf_status phf_opt_run(const phf_optimizer *opt,
                                               const phf_opt_problem *problem,
                                               const phf_opt_settings *settings,
                                               phf_opt_workspace *workspace,
                                               phf_opt_result *result);

PHF_API size_t phf_sizeof_opt_workspace(void);
PHF_API size_t phf_sizeof_opt_problem(void);
PHF_API size_t phf_sizeof_opt_settings(void);
PHF_API size_t phf_sizeof_opt_result(void);
PHF_API size_t phf_sizeof_optimizer(void);
PHF_API size_t phf_sizeof_opt_registry(void);

/* ---- Registry ------------------------------------------------------------ */
typedef struct phf_opt_registry {
    phf_optimizer entries[PHF_MAX_OPTIMIZERS]; /* copies; the strings are not copied */
    int count;
} phf_opt_registry;

/* Built-in optimisers: index 0 .. n-1 (n from phf_opt_builtin_count()),
 * in the order mhpsga, hpsga, mhpsga-div, hpsga-div.  Fills *out (its
 * strings and config point to constant data of the library). */
PHF_API int phf_opt_builtin_count(void);
PHF_API PHF_WARN_UNUSED phf_status phf_opt_builtin(int index, phf_optimizer *out);

/* Empties the registry and adds every built-in. */
PHF_API PHF_WARN_UNUSED phf_status phf_opt_registry_init(phf_opt_registry *reg);

/* Adds a copy of *opt (its strings must outlive the registry).  A name
 * already present, empty or too long -> PHF_E_BAD_ARG; registry full ->
 * PHF_E_CAPACITY; run NULL -> PHF_E_NULL. */
PHF_API PHF_WARN_UNUSED phf_status phf_opt_registry_add(phf_opt_registry *reg,
                                                        const phf_optimizer *opt);

/* The entry called `name` (exact, case-sensitive) -> *out, or
 * PHF_E_NOT_FOUND (then *out = NULL). */
PHF_API PHF_WARN_UNUSED phf_status phf_opt_registry_find(const phf_opt_registry *reg,
                                                         const char *name,
                                                         const phf_optimizer **out);

/* Writes "mhpsga, hpsga, ..." (every name, in registration order) into
 * buf[0..cap-1], always NUL-terminated when cap > 0; PHF_E_CAPACITY if it
 * did not fit (the text is then cut at a name boundary). */
PHF_API PHF_WARN_UNUSED phf_status phf_opt_registry_names(const phf_opt_registry *reg,
                                                          char *buf, size_t cap);

#ifdef __cplusplus
}
#endif
#endif /* PHF_OPTIM_H */
