/*
 * phf_mhpsga.c -- the built-in optimisers: MHPSGA (multi-population hybrid
 * PSO-GA) of the seed paper, its one-population form HPSGA, and the
 * diversity-keeping variants "mhpsga-div" / "hpsga-div".
 *
 * One generation, for every population k in order and every particle i of
 * it in order (x_i its position, p_i its personal best, b_k the best
 * personal best of population k, p_c(k) and p_m(k) the population's
 * probabilities):
 *   1. with probability p_c(k): x' = lam x_i + (1 - lam) p_i   (lam uniform)
 *   2. with probability p_c(k): x' = lam x_i + (1 - lam) b_k   (new lam)
 *   3. every coordinate j, with probability p_m(k): x'_j = uniform in
 *      [lower_j, upper_j)
 * Choices the paper leaves open, as implemented (doc/OPTIMIZER.md):
 *   - "keep improvements" (greedy, "mhpsga"/"hpsga"): each of the three
 *     operators makes a candidate from the particle's CURRENT position; the
 *     candidate is evaluated and the particle moves to it only if its
 *     fitness is strictly greater than the particle's current fitness.
 *     The particle then never gets worse, so x_i == p_i always and step 1 is
 *     a no-op; a candidate bitwise equal to x_i is never evaluated, so the
 *     no-op costs no evaluation (it still draws its random numbers).
 *   - lam is one scalar per crossover (the child lies on the segment),
 *     computed as x + (1 - lam) (partner - x): exact where the parents
 *     agree, so crossing a particle with itself (it is its population's
 *     best) gives it back and costs no evaluation.
 *   - b_k is updated at once when a particle beats it (asynchronous).
 *   - p_c(k), p_m(k) are drawn once per population at the start.
 *   - Migration every migration_interval generations, ring topology: the
 *     best of population k replaces the worst of population (k+1) mod N
 *     (position, personal best and fitness; no evaluation), k = 0..N-1 in
 *     order.  Worst: lowest personal-best fitness, ties -> highest index.
 *   - HPSGA: one population of populations x particles particles, so that
 *     it spends the same evaluations per generation as MHPSGA.
 *   - Initial positions uniform in the box; x0 (clamped) replaces particle 0.
 * The "-div" variants differ in three documented ways: a particle always
 * moves to its candidate (one evaluation per particle and generation, the
 * three operators composed) and only the personal best is elitist; lam is
 * drawn in [-0.25, 1.25) so a child may overshoot its parents (BLX-alpha
 * style, clamped to the box); a mutated coordinate is replaced uniformly in
 * the box with probability 1/7, else moved by (2u - 1) 10^-s of the box
 * width, s uniform in {1..6} (multi-scale mutation).
 */
#include <string.h>
#include "phf/phf_optim.h"
#include "phf/phf_math.h"
#include "phf/phf_rng.h"

/* Stream of the optimiser's generator ("MHPS"). */
#define MHPSGA_STREAM 0x4d485053u
/* Multi-scale mutation: scales 10^-1 .. 10^-6 of the box width, plus the
 * whole box (index 0). */
#define MUTATION_SCALES 7

typedef struct mhpsga_variant {
    int single_population;  /* 1: HPSGA */
    int accept_always;      /* 0: greedy (paper) */
    phf_real blend_alpha;   /* lam uniform in [-alpha, 1 + alpha); 0: paper */
    int multiscale;         /* 0: uniform replacement in the box (paper) */
} mhpsga_variant;

static const phf_real mutation_scale[MUTATION_SCALES] = {
    PHF_R(1.0), PHF_R(1e-1), PHF_R(1e-2), PHF_R(1e-3), PHF_R(1e-4), PHF_R(1e-5), PHF_R(1e-6)
};

/* The state of one run (on the stack; the arrays are in the workspace). */
typedef struct run_ctx {
    const phf_opt_problem *pb;
    const mhpsga_variant *var;
    phf_opt_workspace *ws;
    phf_rng rng;
    phf_real worst;
    long evals;
    int npop, total, out_of_budget;
} run_ctx;

/* One fitness call: counted, non-finite mapped to the worst fitness.
 * Only values above `bar` matter to the caller (-HUGE_VAL: every value):
 * then the problem's fitness_above may serve.  Returns 0 (and sets
 * out_of_budget) when the budget is spent. */
static int evaluate(run_ctx *c, const phf_real *x, phf_real bar, phf_real *f)
{
    const phf_opt_problem *pb = c->pb;
    phf_real v;
    if (pb->max_evaluations > 0 && c->evals >= pb->max_evaluations) {
        c->out_of_budget = 1;
        return 0;
    }
    v = pb->fitness_above && bar > -(phf_real)HUGE_VAL ? pb->fitness_above(x, pb->dim, bar, pb->fitness_data)
                                                        : pb->fitness(x, pb->dim, pb->fitness_data);
    ++c->evals;
    *f = phf_isfinite(v) ? v : c->worst;
    return 1;
}

static void copy_vec(phf_real *dst, const phf_real *src, int dim)
{
    memcpy(dst, src, (size_t)dim * sizeof *dst);
}

static int same_vec(const phf_real *a, const phf_real *b, int dim)
{
    return memcmp(a, b, (size_t)dim * sizeof *a) == 0;
}

/* Particle i (of population k) has a new position and fitness: update its
 * personal best and the population's best. */
static void update_bests(run_ctx *c, int k, int i)
{
    phf_opt_workspace *ws = c->ws;
    if (ws->fit[i] > ws->best_fit[i]) {
        copy_vec(ws->best_pos[i], ws->pos[i], c->pb->dim);
        ws->best_fit[i] = ws->fit[i];
    }
    if (ws->best_fit[i] > ws->best_fit[ws->best[k]]) ws->best[k] = i;
}

/* Moves particle i to cand with fitness f. */
static void move_to(run_ctx *c, int k, int i, phf_real f)
{
    copy_vec(c->ws->pos[i], c->ws->cand, c->pb->dim);
    c->ws->fit[i] = f;
    update_bests(c, k, i);
}

/* Greedy step: evaluates cand unless it equals x_i; moves if strictly better. */
static void greedy_try(run_ctx *c, int k, int i)
{
    phf_real f;
    if (same_vec(c->ws->cand, c->ws->pos[i], c->pb->dim)) return;
    /* only a fitness above the particle's moves it */
    if (!evaluate(c, c->ws->cand, c->ws->fit[i], &f)) return;
    if (f > c->ws->fit[i]) move_to(c, k, i, f);
}

/* cand = lam cand + (1 - lam) partner, clamped, with probability p_c. */
static void crossover(run_ctx *c, int k, const phf_real *partner)
{
    const phf_opt_problem *pb = c->pb;
    phf_real *cand = c->ws->cand;
    phf_real a = c->var->blend_alpha, lam;
    int j;
    if (!((phf_real)phf_rng_uniform(&c->rng) < c->ws->p_cross[k])) return;
    lam = phf_rng_range(&c->rng, -a, PHF_R(1.0) + a);
    for (j = 0; j < pb->dim; ++j) {
        /* lam cand + (1 - lam) partner, in the form that is exact where
         * the parents agree: a coordinate they share stays bit for bit, so
         * a crossover with an equal partner is the parent itself (not
         * evaluated) and an unchanged waypoint keeps its segment's inputs.
         * (A coordinate -0.0 comes back +0.0: that child costs one
         * evaluation, of the same fitness.) */
        phf_real v = cand[j] + (PHF_R(1.0) - lam) * (partner[j] - cand[j]);
        cand[j] = phf_clamp(v, pb->lower[j], pb->upper[j]);
    }
}

/* Every coordinate of cand, with probability p_m: uniform in the box (paper)
 * or the multi-scale move of the -div variants. */
static void mutate(run_ctx *c, int k)
{
    const phf_opt_problem *pb = c->pb;
    phf_real *cand = c->ws->cand;
    int j;
    for (j = 0; j < pb->dim; ++j) {
        uint32_t s = 0u;
        if (!((phf_real)phf_rng_uniform(&c->rng) < c->ws->p_mut[k])) continue;
        if (c->var->multiscale) s = phf_rng_below(&c->rng, MUTATION_SCALES);
        if (s == 0u) {
            cand[j] = phf_rng_range(&c->rng, pb->lower[j], pb->upper[j]);
        } else {
            phf_real w = (pb->upper[j] - pb->lower[j]) * mutation_scale[s];
            phf_real step = w * (PHF_R(2.0) * (phf_real)phf_rng_uniform(&c->rng) - PHF_R(1.0));
            cand[j] = phf_clamp(cand[j] + step, pb->lower[j], pb->upper[j]);
        }
    }
}

/* 1 when no coordinate of x is +-0: then crossing x with itself gives x
 * back bit for bit (x + (1 - lam) (x - x) = x + 0 = x; only -0 + +0 = +0
 * differs). */
static int no_zero(const phf_real *x, int dim)
{
    int j;
    for (j = 0; j < dim; ++j)
        if (!(x[j] > PHF_R(0.0)) && !(x[j] < PHF_R(0.0))) return 0;
    return 1;
}

/* One particle's generation. */
static void step_particle(run_ctx *c, int k, int i)
{
    phf_opt_workspace *ws = c->ws;
    int dim = c->pb->dim;
    if (!c->var->accept_always && no_zero(ws->pos[i], dim)) {
        /* Greedy: x_i == p_i, so step 1's child is x_i itself, which
         * greedy_try would not evaluate: only its draws are made. */
        if ((phf_real)phf_rng_uniform(&c->rng) < c->ws->p_cross[k]) (void)phf_rng_uniform(&c->rng);
    } else {
        copy_vec(ws->cand, ws->pos[i], dim);
        crossover(c, k, ws->best_pos[i]);
        if (!c->var->accept_always) {
            greedy_try(c, k, i);
            if (c->out_of_budget) return;
        }
    }
    if (!c->var->accept_always) copy_vec(ws->cand, ws->pos[i], dim);
    crossover(c, k, ws->best_pos[ws->best[k]]);
    if (!c->var->accept_always) {
        greedy_try(c, k, i);
        if (c->out_of_budget) return;
        copy_vec(ws->cand, ws->pos[i], dim);
    }
    mutate(c, k);
    if (!c->var->accept_always) {
        greedy_try(c, k, i);
    } else if (!same_vec(ws->cand, ws->pos[i], dim)) {
        phf_real f;
        if (evaluate(c, ws->cand, -(phf_real)HUGE_VAL, &f)) move_to(c, k, i, f);
    }
}

/* Ring migration, simultaneous: the best of every population k (as it was
 * before any migrant arrived) replaces the worst of (k + 1) mod npop. */
static void migrate(run_ctx *c)
{
    phf_opt_workspace *ws = c->ws;
    int src[PHF_MAX_POPULATIONS];
    int k, dim = c->pb->dim;
    for (k = 0; k < c->npop; ++k) src[k] = ws->best[k];
    for (k = 0; k < c->npop; ++k) {
        int to = (k + 1) % c->npop;
        int w = ws->first[to], i;
        for (i = ws->first[to] + 1; i < ws->first[to] + ws->count[to]; ++i)
            if (!(ws->best_fit[i] > ws->best_fit[w])) w = i;
        /* Never overwrite a population's own best (it may still be a source). */
        if (w == src[to] || w == ws->best[to]) continue;
        copy_vec(ws->pos[w], ws->best_pos[src[k]], dim);
        copy_vec(ws->best_pos[w], ws->best_pos[src[k]], dim);
        ws->fit[w] = ws->best_fit[src[k]];
        ws->best_fit[w] = ws->best_fit[src[k]];
        if (ws->best_fit[w] > ws->best_fit[ws->best[to]]) ws->best[to] = w;
    }
}

/* Mean normalised distance of the particles to their population's best. */
static phf_real diversity(const run_ctx *c)
{
    const phf_opt_workspace *ws = c->ws;
    const phf_opt_problem *pb = c->pb;
    phf_real sum = PHF_R(0.0);
    int k, i, j;
    for (k = 0; k < c->npop; ++k) {
        const phf_real *b = ws->best_pos[ws->best[k]];
        for (i = ws->first[k]; i < ws->first[k] + ws->count[k]; ++i) {
            phf_real s = PHF_R(0.0);
            for (j = 0; j < pb->dim; ++j) {
                phf_real d = (ws->pos[i][j] - b[j]) / (pb->upper[j] - pb->lower[j]);
                s += d * d;
            }
            sum += phf_sqrt(s / (phf_real)pb->dim);
        }
    }
    return sum / (phf_real)c->total;
}

/* Index of the best personal best over all particles (ties: lowest). */
static int global_best(const run_ctx *c)
{
    int k, g = c->ws->best[0];
    for (k = 1; k < c->npop; ++k)
        if (c->ws->best_fit[c->ws->best[k]] > c->ws->best_fit[g]) g = c->ws->best[k];
    return g;
}

static void initialise(run_ctx *c, const phf_opt_settings *st)
{
    phf_opt_workspace *ws = c->ws;
    const phf_opt_problem *pb = c->pb;
    int k, i, j, per = c->total / c->npop;
    for (i = 0; i < c->total; ++i)
        for (j = 0; j < pb->dim; ++j)
            ws->pos[i][j] = phf_rng_range(&c->rng, pb->lower[j], pb->upper[j]);
    if (pb->x0)
        for (j = 0; j < pb->dim; ++j)
            ws->pos[0][j] = phf_clamp(pb->x0[j], pb->lower[j], pb->upper[j]);
    for (k = 0; k < c->npop; ++k) {
        ws->p_cross[k] = phf_rng_range(&c->rng, st->crossover_min, st->crossover_max);
        ws->p_mut[k] = phf_rng_range(&c->rng, st->mutation_min, st->mutation_max);
        ws->first[k] = k * per;
        ws->count[k] = per;
        ws->best[k] = k * per;
    }
    for (k = 0; k < c->npop; ++k) {
        for (i = ws->first[k]; i < ws->first[k] + ws->count[k]; ++i) {
            /* The budget covers the initial population (checked). */
            (void)evaluate(c, ws->pos[i], -(phf_real)HUGE_VAL, &ws->fit[i]);
            copy_vec(ws->best_pos[i], ws->pos[i], pb->dim);
            ws->best_fit[i] = ws->fit[i];
            if (ws->best_fit[i] > ws->best_fit[ws->best[k]]) ws->best[k] = i;
        }
    }
}

static phf_status mhpsga_run(const phf_optimizer *self, const phf_opt_problem *pb,
                             const phf_opt_settings *st, phf_opt_workspace *ws,
                             phf_opt_result *res)
{
    run_ctx c;
    phf_status status;
    int g, k, i, best;
    if (!self || !self->config || !ws || !res) return PHF_E_NULL;
    status = phf_opt_check(pb, st);
    if (status != PHF_OK) return status;
    memset(&c, 0, sizeof c);
    c.pb = pb;
    c.var = (const mhpsga_variant *)self->config;
    c.ws = ws;
    c.worst = phf_opt_worst_fitness();
    c.total = st->populations * st->particles;
    c.npop = c.var->single_population ? 1 : st->populations;
    if (pb->max_evaluations > 0 && pb->max_evaluations < (long)c.total) return PHF_E_BAD_ARG;
    memset(res, 0, sizeof *res);
    res->dim = pb->dim;
    phf_rng_seed(&c.rng, pb->seed, MHPSGA_STREAM);

    initialise(&c, st);
    res->termination = PHF_OPT_DONE_GENERATIONS;
    for (g = 0; g < st->generations; ++g) {
        if (pb->stop && pb->stop(pb->stop_data, g, c.evals, ws->best_fit[global_best(&c)])) {
            res->termination = PHF_OPT_DONE_STOPPED;
            break;
        }
        for (k = 0; k < c.npop && !c.out_of_budget; ++k)
            for (i = ws->first[k]; i < ws->first[k] + ws->count[k] && !c.out_of_budget; ++i)
                step_particle(&c, k, i);
        if (!c.out_of_budget && c.npop > 1 && st->migration_interval > 0
            && (g + 1) % st->migration_interval == 0)
            migrate(&c);
        res->history[g] = ws->best_fit[global_best(&c)];
        res->diversity[g] = diversity(&c);
        res->generations = g + 1;
        if (c.out_of_budget) {
            res->termination = PHF_OPT_DONE_BUDGET;
            break;
        }
    }
    best = global_best(&c);
    copy_vec(res->x, ws->best_pos[best], pb->dim);
    res->fitness = ws->best_fit[best];
    res->evaluations = c.evals;
    return res->termination == PHF_OPT_DONE_STOPPED ? PHF_E_STOPPED : PHF_OK;
}

/* ---- The built-in table ---------------------------------------------------
 * Plain constant data, no pointers: a static const table of pointers would
 * need load-time relocations in a position-independent build (.data.rel.ro,
 * which the symbol check counts as writable data), so phf_opt_builtin()
 * assembles each phf_optimizer on request. */
#define N_BUILTINS 4
#define DESCRIPTION_MAX 112

static const mhpsga_variant variants[N_BUILTINS] = {
    { 0, 0, PHF_R(0.0), 0 },   /* mhpsga */
    { 1, 0, PHF_R(0.0), 0 },   /* hpsga */
    { 0, 1, PHF_R(0.25), 1 },  /* mhpsga-div */
    { 1, 1, PHF_R(0.25), 1 },  /* hpsga-div */
};

static const char builtin_names[N_BUILTINS][PHF_OPT_NAME_MAX] = {
    "mhpsga", "hpsga", "mhpsga-div", "hpsga-div"
};

static const char builtin_descriptions[N_BUILTINS][DESCRIPTION_MAX] = {
    "multi-population hybrid PSO-GA of the paper (greedy moves, ring migration)",
    "hybrid PSO-GA, one population of populations x particles (greedy moves)",
    "MHPSGA variant: accept-always moves, elitist personal bests, blend crossover, "
    "multi-scale mutation",
    "mhpsga-div with one population of populations x particles",
};

int phf_opt_builtin_count(void)
{
    return N_BUILTINS;
}

phf_status phf_opt_builtin(int index, phf_optimizer *out)
{
    if (!out) return PHF_E_NULL;
    if (index < 0 || index >= N_BUILTINS) return PHF_E_BAD_ARG;
    out->name = builtin_names[index];
    out->description = builtin_descriptions[index];
    out->run = mhpsga_run;
    out->config = &variants[index];
    return PHF_OK;
}
