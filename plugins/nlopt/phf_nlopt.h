/*
 * phf_nlopt.h -- NLopt optimisers behind the libphf optimiser interface
 * (phf_optim.h).  A plugin, outside the allocation-free core: it links
 * against libnlopt, which allocates on the heap; build/lib/libphf_nlopt.a
 * and .so are only built when `pkg-config --exists nlopt`; `make install`
 * then installs them beside libphf, this header as <phf/phf_nlopt.h> and
 * phf-nlopt.pc (`pkg-config --cflags --libs phf-nlopt`).
 *
 * Entries (names as the registry and the CLI see them):
 *   "nlopt:GN_ISRES"      improved stochastic ranking evolution strategy
 *   "nlopt:GN_CRS2_LM"    controlled random search with local mutation
 *   "nlopt:GN_ESCH"       Carlos Henrique da Silva Santos' evolutionary algorithm
 *   "nlopt:GN_DIRECT_L"   DIRECT-L, locally biased dividing rectangles (deterministic)
 *   "nlopt:LN_BOBYQA"     Powell's BOBYQA (quadratic trust region), multi-start
 *   "nlopt:LN_SBPLX"      Rowan's Subplex (Nelder-Mead on subspaces), multi-start
 *   "mhpsga+LN_BOBYQA"    the built-in "mhpsga" on (100 - PHF_NLOPT_POLISH_PERCENT)%
 *                         of the budget, then one BOBYQA polish of its best
 *                         point with the rest
 *   "mhpsga-div+LN_BOBYQA" the same after "mhpsga-div"
 *
 * The problem is the one of phf_opt_problem: a box lower <= x <= upper (the
 * caller's unit) and a fitness to MAXIMISE; NLopt minimises -fitness.  Every
 * point handed to the fitness is clamped into the box.  A non-finite fitness
 * is the worst (phf_opt_worst_fitness()); NLopt sees +DBL_MAX there.
 *
 * Budget, in fitness calls, every call counted by the plugin itself:
 *   B = populations x particles x (generations + 1)   (as for the built-ins'
 *       one evaluation per particle and generation), and if
 *   max_evaluations > 0, B = min(B, max_evaluations).
 * The plugin never calls the fitness more than B times: past B it calls
 * nlopt_force_stop() and answers NLopt itself.
 * One "generation" is a block of N = populations x particles calls: the
 * first block is the "initial population"; after every further block g + 1
 * history[g] is the best fitness so far, so that convergence curves of every
 * optimiser compare at equal evaluations.  A last, partial block counts as a
 * generation (as in the built-ins).  diversity[g] is the mean over the
 * block's calls of the normalised distance sqrt(mean_j ((x_j - b_j) /
 * (upper_j - lower_j))^2) from the evaluated point x to the best point b
 * known before that call (in [0, 1]; small: the search has contracted).
 * The stop callback is called at the end of every block, with the blocks
 * completed minus one (0 right after the initial population), the calls so
 * far and the best so far, unless no call may follow; nonzero stops the run
 * at once (PHF_E_STOPPED, result valid).
 *
 * Starting points: the local methods start from x0 (clamped; the warm
 * start) or else from the box centre; when NLopt ends before the budget
 * (converged: relative x tolerance 1e-10), they restart from a uniform
 * random point of the box (phf_rng seeded from problem->seed) until the
 * budget is spent.  The stochastic global methods start from x0 or a
 * uniform random point and restart the same way; DIRECT-L ignores starting
 * points (x0, when given, is evaluated first, so that every entry returns a
 * warm start nothing beats) and is not restarted (it runs until the budget
 * normally).  The first fitness call of every entry is at x0 when given.
 * termination: PHF_OPT_DONE_STOPPED; else PHF_OPT_DONE_BUDGET when
 * max_evaluations > 0 calls were made; else PHF_OPT_DONE_GENERATIONS (the
 * generations' calls were made, or the method ended by itself before the
 * budget: DIRECT-L, or a chained polish that converged).
 *
 * Determinism: NLopt's own generator is seeded with nlopt_srand(seed) at
 * the start of every run, so the same problem, settings and seed repeat bit
 * for bit with the same libnlopt build.  (Unlike the core, bits are not
 * promised across targets or NLopt versions; NLopt's generator is global
 * or thread-local state of libnlopt, so do not run two plugin optimisers
 * concurrently in threads of one process unless libnlopt is thread-local.)
 *
 * Memory: phf_opt_workspace for the built-in phase of the chained entries
 * only; NLopt's own state on the heap (freed before the run returns).
 * Statuses: those of phf_opt_check(); PHF_E_BAD_ARG when a chained entry's
 * built-in share is below populations x particles (no fitness call made);
 * when NLopt fails before the first fitness call of a run: PHF_E_CAPACITY
 * (out of memory), PHF_E_BAD_ARG (NLopt's invalid arguments) or
 * PHF_E_NO_CONVERGENCE (any other failure) -- a failure after a call is not
 * an error, the best so far stands; PHF_E_STOPPED as above.
 *
 * Use: phf_opt_registry_init(&reg); phf_nlopt_register(&reg); then
 * phf_opt_registry_find(&reg, "nlopt:GN_ISRES", &opt) and phf_opt_run().
 */
#ifndef PHF_NLOPT_H
#define PHF_NLOPT_H

#include "phf/phf_optim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Share of the budget, in percent, of the local polish of the chained
 * entries (the built-in optimiser gets the rest). */
#define PHF_NLOPT_POLISH_PERCENT 20

/* Initial trust-region / simplex step of the chained polish, as a fraction
 * of each box width (the stand-alone local methods use NLopt's default). */
#define PHF_NLOPT_POLISH_STEP 0.02

/* Number of entries of the plugin (8). */
PHF_API int phf_nlopt_count(void);

/* Entry index 0 .. phf_nlopt_count() - 1, in the order listed above, into
 * *out (strings and config are constant data of the plugin).  NULL ->
 * PHF_E_NULL, index out of range -> PHF_E_BAD_ARG. */
PHF_API PHF_WARN_UNUSED phf_status phf_nlopt_get(int index, phf_optimizer *out);

/* Adds every entry to *reg, all or nothing: NULL -> PHF_E_NULL; a name
 * already registered (e.g. a second call) -> PHF_E_BAD_ARG; not enough
 * room -> PHF_E_CAPACITY; in each case *reg is unchanged. */
PHF_API PHF_WARN_UNUSED phf_status phf_nlopt_register(phf_opt_registry *reg);

/* The NLopt version the plugin runs with, e.g. 2.7.1 -> 20701. */
PHF_API int phf_nlopt_version(void);

#ifdef __cplusplus
}
#endif
#endif /* PHF_NLOPT_H */
