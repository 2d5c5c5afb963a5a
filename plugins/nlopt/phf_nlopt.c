/*
 * phf_nlopt.c -- NLopt optimisers as libphf optimiser entries (see
 * phf_nlopt.h for the contract: budget, blocks, restarts, determinism).
 */
#include <float.h>
#include <limits.h>
#include <string.h>
#include <nlopt.h>
#include "phf/phf_optim.h"
#include "phf/phf_math.h"
#include "phf/phf_rng.h"
#include "phf_nlopt.h"

/* Stream of the restart generator ("NLOP"). */
#define RESTART_STREAM 0x4e4c4f50u
/* Relative x tolerance of the local methods: when NLopt reaches it, a
 * stand-alone local method restarts from a random point. */
#define LOCAL_XTOL_REL 1e-10

typedef enum entry_kind {
    KIND_GLOBAL = 0,   /* one NLopt global method; restarts if stochastic */
    KIND_DIRECT = 1,   /* a deterministic global method: no restarts */
    KIND_LOCAL = 2,    /* one NLopt local method from x0 / the centre, multi-start */
    KIND_CHAINED = 3   /* a built-in, then one local polish */
} entry_kind;

typedef struct entry_config {
    nlopt_algorithm algorithm;  /* the NLopt method (the polish for KIND_CHAINED) */
    entry_kind kind;
    const char *builtin;        /* KIND_CHAINED: name of the built-in run first */
} entry_config;

#define N_ENTRIES 8

static const entry_config configs[N_ENTRIES] = {
    { NLOPT_GN_ISRES, KIND_GLOBAL, NULL },
    { NLOPT_GN_CRS2_LM, KIND_GLOBAL, NULL },
    { NLOPT_GN_ESCH, KIND_GLOBAL, NULL },
    { NLOPT_GN_DIRECT_L, KIND_DIRECT, NULL },
    { NLOPT_LN_BOBYQA, KIND_LOCAL, NULL },
    { NLOPT_LN_SBPLX, KIND_LOCAL, NULL },
    { NLOPT_LN_BOBYQA, KIND_CHAINED, "mhpsga" },
    { NLOPT_LN_BOBYQA, KIND_CHAINED, "mhpsga-div" },
};

static const char *const names[N_ENTRIES] = {
    "nlopt:GN_ISRES", "nlopt:GN_CRS2_LM", "nlopt:GN_ESCH", "nlopt:GN_DIRECT_L",
    "nlopt:LN_BOBYQA", "nlopt:LN_SBPLX", "mhpsga+LN_BOBYQA", "mhpsga-div+LN_BOBYQA"
};

#define STR_(x) #x
#define STR(x) STR_(x)
static const char *const descriptions[N_ENTRIES] = {
    "NLopt ISRES: improved stochastic ranking evolution strategy (global), restarted",
    "NLopt CRS2-LM: controlled random search with local mutation (global), restarted",
    "NLopt ESCH: evolutionary algorithm (global), restarted",
    "NLopt DIRECT-L: locally biased dividing rectangles (global, deterministic)",
    "NLopt BOBYQA: bound-constrained quadratic trust region (local) from x0 or the centre, "
    "random restarts",
    "NLopt Subplex (local) from x0 or the centre, random restarts",
    "mhpsga on the first " STR(100 - PHF_NLOPT_POLISH_PERCENT) "% of the budget, then an NLopt "
    "BOBYQA polish of its best point with the rest (" STR(PHF_NLOPT_POLISH_PERCENT) "% or more)",
    "mhpsga-div on the first " STR(100 - PHF_NLOPT_POLISH_PERCENT) "% of the budget, then an NLopt "
    "BOBYQA polish of its best point with the rest (" STR(PHF_NLOPT_POLISH_PERCENT) "% or more)",
};

/* ---- The counted fitness ------------------------------------------------- */

/* One run's state (on the stack). */
typedef struct run_ctx {
    const phf_opt_problem *pb;
    phf_opt_result *res;
    nlopt_opt opt;        /* the NLopt object running now, or NULL */
    phf_real worst;
    long block;           /* N = populations x particles */
    int generations;      /* settings->generations */
    long limit;           /* B: calls allowed in the whole run */
    long phase_limit;     /* calls allowed up to the end of the current phase */
    long evals;
    int have_best, stopped;
    phf_real div_sum;     /* diversity of the current block */
    long div_count;
} run_ctx;

/* Normalised distance between x and y in the box (0 .. 1). */
static phf_real box_distance(const phf_opt_problem *pb, const phf_real *x, const phf_real *y)
{
    phf_real s = PHF_R(0.0);
    int j;
    for (j = 0; j < pb->dim; ++j) {
        phf_real d = (x[j] - y[j]) / (pb->upper[j] - pb->lower[j]);
        s += d * d;
    }
    return phf_sqrt(s / (phf_real)pb->dim);
}

/* The block of N calls just ended: record it, then ask the stop callback. */
static void end_block(run_ctx *c)
{
    phf_opt_result *r = c->res;
    long b = c->evals / c->block;           /* blocks completed, >= 1 */
    int g = (int)(b - 1);                   /* generations completed */
    if (g >= 1 && g <= PHF_MAX_GENERATIONS) {
        r->history[g - 1] = r->fitness;
        r->diversity[g - 1] = c->div_count > 0 ? c->div_sum / (phf_real)c->div_count : PHF_R(0.0);
        r->generations = g;
    }
    c->div_sum = PHF_R(0.0);
    c->div_count = 0;
    if (c->pb->stop && c->evals < c->limit && g < c->generations
        && c->pb->stop(c->pb->stop_data, g, c->evals, r->fitness)) {
        c->stopped = 1;
        if (c->opt) nlopt_force_stop(c->opt);
    }
}

/* One fitness call at x (clamped into the box), counted.  Returns 0 without
 * calling the fitness when the run is stopped or the phase's calls are
 * spent; else 1 with the fitness (non-finite -> worst) in *f. */
static int counted_fitness(run_ctx *c, const double *x_in, phf_real *f)
{
    const phf_opt_problem *pb = c->pb;
    phf_opt_result *r = c->res;
    phf_real x[PHF_MAX_DIM], v;
    int j;
    if (c->stopped || c->evals >= c->phase_limit) return 0;
    for (j = 0; j < pb->dim; ++j) x[j] = phf_clamp((phf_real)x_in[j], pb->lower[j], pb->upper[j]);
    v = pb->fitness(x, pb->dim, pb->fitness_data);
    ++c->evals;
    if (!phf_isfinite(v)) v = c->worst;
    if (c->have_best) {
        c->div_sum += box_distance(pb, x, r->x);
        ++c->div_count;
    }
    if (!c->have_best || v > r->fitness) {
        memcpy(r->x, x, (size_t)pb->dim * sizeof x[0]);
        r->fitness = v;
        c->have_best = 1;
    }
    if (c->evals % c->block == 0) end_block(c);
    *f = v;
    return 1;
}

/* NLopt's objective: -fitness, minimised. */
static double nlopt_objective(unsigned n, const double *x, double *grad, void *data)
{
    run_ctx *c = (run_ctx *)data;
    phf_real f;
    (void)n;
    (void)grad; /* derivative-free methods only: grad is NULL */
    if (!counted_fitness(c, x, &f)) {
        nlopt_force_stop(c->opt);
        return DBL_MAX;
    }
    if (c->stopped || c->evals >= c->phase_limit) nlopt_force_stop(c->opt);
    return -(double)f;
}

/* The built-in phase's fitness and stop callback (chained entries). */
static phf_real builtin_fitness(const phf_real *x, int dim, void *data)
{
    run_ctx *c = (run_ctx *)data;
    double xd[PHF_MAX_DIM];
    phf_real f;
    int j;
    for (j = 0; j < dim; ++j) xd[j] = (double)x[j];
    return counted_fitness(c, xd, &f) ? f : c->worst;
}

static int builtin_stop(void *data, int generation, long evaluations, phf_real best)
{
    (void)generation;
    (void)evaluations;
    (void)best;
    return ((const run_ctx *)data)->stopped;
}

/* ---- NLopt phases ------------------------------------------------------------ */

static phf_status status_of(nlopt_result r)
{
    switch (r) {
    case NLOPT_OUT_OF_MEMORY: return PHF_E_CAPACITY;
    case NLOPT_INVALID_ARGS: return PHF_E_BAD_ARG;
    default: return PHF_E_NO_CONVERGENCE;
    }
}

/* One nlopt_optimize() from start[] (clamped) up to c->phase_limit calls.
 * step > 0: initial step step x (upper - lower) in every coordinate.
 * An NLopt error before any call is returned; after a call it is not an
 * error (the best so far stands). */
static phf_status nlopt_phase(run_ctx *c, nlopt_algorithm algorithm, const phf_real *start,
                              int local, double step)
{
    const phf_opt_problem *pb = c->pb;
    double lb[PHF_MAX_DIM], ub[PHF_MAX_DIM], x[PHF_MAX_DIM], dx[PHF_MAX_DIM], fmin = 0.0;
    long remaining = c->phase_limit - c->evals, before = c->evals;
    nlopt_result r = NLOPT_SUCCESS;
    nlopt_opt o;
    int j;
    if (remaining <= 0 || c->stopped) return PHF_OK;
    o = nlopt_create(algorithm, (unsigned)pb->dim);
    if (!o) return PHF_E_CAPACITY;
    for (j = 0; j < pb->dim; ++j) {
        lb[j] = (double)pb->lower[j];
        ub[j] = (double)pb->upper[j];
        x[j] = (double)phf_clamp(start[j], pb->lower[j], pb->upper[j]);
        dx[j] = step * (ub[j] - lb[j]);
    }
    if (nlopt_set_lower_bounds(o, lb) < 0 || nlopt_set_upper_bounds(o, ub) < 0
        || nlopt_set_min_objective(o, nlopt_objective, c) < 0
        || nlopt_set_maxeval(o, remaining > INT_MAX ? INT_MAX : (int)remaining) < 0
        || (local && nlopt_set_xtol_rel(o, LOCAL_XTOL_REL) < 0)
        || (step > 0.0 && nlopt_set_initial_step(o, dx) < 0))
        r = NLOPT_INVALID_ARGS;
    if (r >= 0) {
        c->opt = o;
        r = nlopt_optimize(o, x, &fmin);
        c->opt = NULL;
    }
    nlopt_destroy(o);
    if (r < 0 && r != NLOPT_FORCED_STOP && r != NLOPT_ROUNDOFF_LIMITED && c->evals == before)
        return status_of(r);
    return PHF_OK;
}

/* Uniform point of the box from the run's generator. */
static void random_point(const phf_opt_problem *pb, phf_rng *rng, phf_real *x)
{
    int j;
    for (j = 0; j < pb->dim; ++j) x[j] = phf_rng_range(rng, pb->lower[j], pb->upper[j]);
}

/* A stand-alone NLopt method with restarts until the budget is spent. */
static phf_status run_nlopt(run_ctx *c, const entry_config *cfg, phf_rng *rng)
{
    const phf_opt_problem *pb = c->pb;
    phf_real start[PHF_MAX_DIM];
    long attempt;
    int j;
    if (pb->x0) memcpy(start, pb->x0, (size_t)pb->dim * sizeof start[0]);
    else if (cfg->kind == KIND_LOCAL)
        for (j = 0; j < pb->dim; ++j) start[j] = PHF_R(0.5) * (pb->lower[j] + pb->upper[j]);
    else random_point(pb, rng, start);
    /* DIRECT-L ignores starting points: a warm start is evaluated first, so
     * that it comes back when nothing beats it (as with every other entry). */
    if (pb->x0 && cfg->kind == KIND_DIRECT) {
        double xd[PHF_MAX_DIM];
        phf_real f;
        for (j = 0; j < pb->dim; ++j) xd[j] = (double)pb->x0[j];
        (void)counted_fitness(c, xd, &f);
    }
    /* Every attempt but the last makes at least one call: at most B attempts. */
    for (attempt = 0; attempt < c->limit && !c->stopped && c->evals < c->limit; ++attempt) {
        long before = c->evals;
        phf_status st = nlopt_phase(c, cfg->algorithm, start, cfg->kind == KIND_LOCAL, 0.0);
        if (st != PHF_OK) return attempt == 0 ? st : PHF_OK;
        if (c->evals == before || cfg->kind == KIND_DIRECT) break;
        random_point(pb, rng, start);
    }
    return PHF_OK;
}

/* The built-in optimiser called `name`, or NULL. */
static int find_builtin(const char *name, phf_optimizer *out)
{
    int i, n = phf_opt_builtin_count();
    for (i = 0; i < n; ++i)
        if (phf_opt_builtin(i, out) == PHF_OK && strcmp(out->name, name) == 0) return 1;
    return 0;
}

/* A built-in on the first (100 - POLISH)% of the budget, then one polish. */
static phf_status run_chained(run_ctx *c, const entry_config *cfg, const phf_opt_settings *st,
                              phf_opt_workspace *ws)
{
    phf_optimizer base;
    phf_opt_problem sub;
    phf_opt_result base_res;
    phf_real start[PHF_MAX_DIM];
    phf_status status;
    long base_budget = c->limit - c->limit * PHF_NLOPT_POLISH_PERCENT / 100;
    if (!find_builtin(cfg->builtin, &base)) return PHF_E_NOT_FOUND;
    if (base_budget < c->block) return PHF_E_BAD_ARG;
    sub = *c->pb;
    sub.fitness = builtin_fitness;
    sub.fitness_data = c;
    sub.fitness_above = NULL;   /* every call goes through builtin_fitness's bookkeeping */
    sub.max_evaluations = base_budget;
    sub.stop = builtin_stop;
    sub.stop_data = c;
    c->phase_limit = base_budget;
    status = phf_opt_run(&base, &sub, st, ws, &base_res);
    if (status != PHF_OK && status != PHF_E_STOPPED) return status;
    c->phase_limit = c->limit;
    memcpy(start, c->res->x, sizeof start);
    return nlopt_phase(c, cfg->algorithm, start, 1, PHF_NLOPT_POLISH_STEP);
}

static phf_status nlopt_run(const phf_optimizer *self, const phf_opt_problem *pb,
                            const phf_opt_settings *st, phf_opt_workspace *ws,
                            phf_opt_result *res)
{
    const entry_config *cfg;
    run_ctx c;
    phf_rng rng;
    phf_status status;
    unsigned long seed;
    int j;
    if (!self || !self->config || !ws || !res) return PHF_E_NULL;
    status = phf_opt_check(pb, st);
    if (status != PHF_OK) return status;
    cfg = (const entry_config *)self->config;
    memset(&c, 0, sizeof c);
    memset(res, 0, sizeof *res);
    c.pb = pb;
    c.res = res;
    c.worst = phf_opt_worst_fitness();
    c.block = (long)st->populations * st->particles;
    c.generations = st->generations;
    c.limit = c.block * (st->generations + 1);
    if (pb->max_evaluations > 0 && pb->max_evaluations < c.limit) c.limit = pb->max_evaluations;
    c.phase_limit = c.limit;
    res->dim = pb->dim;
    res->fitness = c.worst;
    for (j = 0; j < pb->dim; ++j) res->x[j] = PHF_R(0.5) * (pb->lower[j] + pb->upper[j]);
    phf_rng_seed(&rng, pb->seed, RESTART_STREAM);
    seed = (unsigned long)pb->seed;
    if (sizeof seed < sizeof pb->seed) seed ^= (unsigned long)(pb->seed >> 32);
    nlopt_srand(seed);

    status = cfg->kind == KIND_CHAINED ? run_chained(&c, cfg, st, ws) : run_nlopt(&c, cfg, &rng);
    if (status != PHF_OK) return status;

    /* A last, partial block is a generation too. */
    if (c.evals > c.block * (res->generations + 1) && res->generations < PHF_MAX_GENERATIONS) {
        res->history[res->generations] = res->fitness;
        res->diversity[res->generations] =
            c.div_count > 0 ? c.div_sum / (phf_real)c.div_count : PHF_R(0.0);
        res->generations += 1;
    }
    res->evaluations = c.evals;
    if (c.stopped) res->termination = PHF_OPT_DONE_STOPPED;
    else if (pb->max_evaluations > 0 && c.evals >= pb->max_evaluations)
        res->termination = PHF_OPT_DONE_BUDGET;
    else res->termination = PHF_OPT_DONE_GENERATIONS;
    return c.stopped ? PHF_E_STOPPED : PHF_OK;
}

/* ---- Entries and registration ------------------------------------------------ */

int phf_nlopt_count(void)
{
    return N_ENTRIES;
}

phf_status phf_nlopt_get(int index, phf_optimizer *out)
{
    if (!out) return PHF_E_NULL;
    if (index < 0 || index >= N_ENTRIES) return PHF_E_BAD_ARG;
    out->name = names[index];
    out->description = descriptions[index];
    out->run = nlopt_run;
    out->config = &configs[index];
    return PHF_OK;
}

phf_status phf_nlopt_register(phf_opt_registry *reg)
{
    phf_opt_registry copy;
    int i;
    if (!reg) return PHF_E_NULL;
    copy = *reg;
    for (i = 0; i < N_ENTRIES; ++i) {
        phf_optimizer e;
        phf_status st = phf_nlopt_get(i, &e);
        if (st == PHF_OK) st = phf_opt_registry_add(&copy, &e);
        if (st != PHF_OK) return st;
    }
    *reg = copy;
    return PHF_OK;
}

int phf_nlopt_version(void)
{
    int major = 0, minor = 0, bugfix = 0;
    nlopt_version(&major, &minor, &bugfix);
    return 10000 * major + 100 * minor + bugfix;
}
