/* test_optim.c -- optimiser interface, registry, MHPSGA / HPSGA and the -div
 * variants: an algorithm x test-function grid against the known optima,
 * determinism, budget, stop callback, warm start, validation. */
#include "check_util.h"
#include "phf/phf_optim.h"
#include "optim_functions.h"

/* Big structs: static, so that the suite's stack stays small. */
static phf_opt_workspace ws;
static phf_opt_result res, res2;

/* ---- Test functions: tests/optim_functions.h ------------------------------ */
typedef optim_cost_fn cost_fn;


/* What the fitness callbacks see: the cost, a call counter, the box (every
 * x must lie in it), a scale and an optional shift of the optimum. */
typedef struct fit_ctx {
    cost_fn cost;
    long calls;
    int dim, out_of_box;
    double lo[PHF_MAX_DIM], hi[PHF_MAX_DIM], shift[PHF_MAX_DIM];
    double scale;
    int nan_below_zero; /* NaN fitness where x[0] < 0 */
} fit_ctx;

static phf_real fitness_cb(const phf_real *x, int dim, void *data)
{
    fit_ctx *c = (fit_ctx *)data;
    double y[PHF_MAX_DIM];
    int j;
    ++c->calls;
    if (dim != c->dim) c->out_of_box = 1;
    for (j = 0; j < dim; ++j) {
        if (x[j] < c->lo[j] || x[j] > c->hi[j]) c->out_of_box = 1;
        y[j] = x[j] - c->shift[j];
    }
    if (c->nan_below_zero && x[0] < 0.0) return NAN;
    return -c->scale * c->cost(y, dim);
}

/* A problem on the box [lo, hi]^dim minimising `cost`, and the paper's
 * default settings. */
static void setup(phf_opt_problem *pb, phf_opt_settings *st, fit_ctx *fc, cost_fn cost, int dim,
                  double lo, double hi, uint64_t seed, long budget)
{
    int j;
    ck_assert_ok(phf_opt_settings_default(st));
    memset(pb, 0, sizeof *pb);
    memset(fc, 0, sizeof *fc);
    fc->cost = cost;
    fc->dim = dim;
    fc->scale = 1.0;
    pb->dim = dim;
    for (j = 0; j < dim; ++j) {
        pb->lower[j] = fc->lo[j] = lo;
        pb->upper[j] = fc->hi[j] = hi;
    }
    pb->fitness = fitness_cb;
    pb->fitness_data = fc;
    pb->seed = seed;
    pb->max_evaluations = budget;
}

/* A registry with the built-ins (test code may keep static state). */
static phf_opt_registry builtin_reg;

static const phf_optimizer *builtin(const char *name)
{
    const phf_optimizer *o = NULL;
    ck_assert_ok(phf_opt_registry_init(&builtin_reg));
    ck_assert_ok(phf_opt_registry_find(&builtin_reg, name, &o));
    return o;
}

static const phf_optimizer *builtin_at(int index)
{
    ck_assert_ok(phf_opt_registry_init(&builtin_reg));
    ck_assert_int_lt(index, builtin_reg.count);
    return &builtin_reg.entries[index];
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

/* ---- The grid ------------------------------------------------------------
 * Budget 15000 evaluations, the paper's 5 x 20 particles, migration every 5,
 * PHF_MAX_GENERATIONS generations (the budget ends every run).  The median
 * over seeds 1..5 of the best cost must reach the target.  Targets are ~10x
 * (or more) above the medians measured with tools/phf_bench_optim.c (see
 * doc/OPTIMIZER.md), so that they do not hinge on one lucky seed; the
 * greedy paper algorithm gets its own, looser, column. */
typedef struct grid_row {
    const char *fn_name;
    cost_fn cost;
    double lo, hi;
    int dim;
    double target_greedy, target_div;
} grid_row;

static const grid_row grid[] = {
    { "sphere", optim_sphere, -5.12, 5.12, 2, 1e-8, 1e-25 },
    { "sphere", optim_sphere, -5.12, 5.12, 5, 2e-2, 1e-12 },
    { "sphere", optim_sphere, -5.12, 5.12, 10, 1e-1, 1e-6 },
    { "rosenbrock", optim_rosenbrock, -2.048, 2.048, 2, 3e-1, 1e-10 },
    { "rosenbrock", optim_rosenbrock, -2.048, 2.048, 5, 5.0, 2.0 },
    { "rosenbrock", optim_rosenbrock, -2.048, 2.048, 10, 12.0, 9.0 },
    { "rastrigin", optim_rastrigin, -5.12, 5.12, 2, 1e-3, 1e-8 },
    { "rastrigin", optim_rastrigin, -5.12, 5.12, 5, 1.0, 0.5 },
    { "rastrigin", optim_rastrigin, -5.12, 5.12, 10, 8.0, 3.0 },
    { "ackley", optim_ackley, -32.768, 32.768, 2, 5e-2, 1e-10 },
    { "ackley", optim_ackley, -32.768, 32.768, 5, 1.5, 1e-4 },
    { "ackley", optim_ackley, -32.768, 32.768, 10, 3.5, 1e-2 },
};
static const char *const grid_algos[4] = { "mhpsga", "hpsga", "mhpsga-div", "hpsga-div" };
#define GRID_SEEDS 5
#define GRID_BUDGET 15000L

START_TEST(grid_reaches_known_optima)
{
    const grid_row *row = &grid[_i % (int)(sizeof grid / sizeof grid[0])];
    const char *algo = grid_algos[_i / (int)(sizeof grid / sizeof grid[0])];
    const phf_optimizer *opt = builtin(algo);
    int is_div = strstr(algo, "-div") != NULL;
    double target = is_div ? row->target_div : row->target_greedy;
    double costs[GRID_SEEDS];
    phf_opt_settings st;
    int s, j;
    for (s = 0; s < GRID_SEEDS; ++s) {
        phf_opt_problem pb;
        fit_ctx fc;
        double x[PHF_MAX_DIM];
        setup(&pb, &st, &fc, row->cost, row->dim, row->lo, row->hi, (uint64_t)(s + 1), GRID_BUDGET);
        st.generations = PHF_MAX_GENERATIONS;
        ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
        ck_assert_int_eq(fc.out_of_box, 0);
        ck_assert_int_eq(res.evaluations, fc.calls);
        ck_assert_int_le(res.evaluations, GRID_BUDGET);
        for (j = 0; j < row->dim; ++j) x[j] = res.x[j];
        /* The reported fitness is the cost of the reported point. */
        ck_assert(res.fitness == -row->cost(x, row->dim));
        costs[s] = row->cost(x, row->dim);
        ck_assert(costs[s] >= 0.0);
    }
    qsort(costs, GRID_SEEDS, sizeof costs[0], cmp_double);
    ck_assert_msg(costs[GRID_SEEDS / 2] <= target, "%s on %s-%d: median cost %.3g > target %.3g",
                  algo, row->fn_name, row->dim, costs[GRID_SEEDS / 2], target);
}
END_TEST

/* The measurement behind mhpsga-div: at the same budget the greedy paper
 * algorithm collapses (diversity < 1e-3) and stalls, the variant does not. */
START_TEST(greedy_collapses_div_keeps_diversity)
{
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    double greedy_cost, div_cost;
    setup(&pb, &st, &fc, optim_sphere, 10, -5.12, 5.12, 3u, GRID_BUDGET);
    st.generations = PHF_MAX_GENERATIONS;
    ck_assert_ok(phf_opt_run(builtin("mhpsga"), &pb, &st, &ws, &res));
    ck_assert_ok(phf_opt_run(builtin("mhpsga-div"), &pb, &st, &ws, &res2));
    greedy_cost = -res.fitness;
    div_cost = -res2.fitness;
    ck_assert_msg(res.diversity[res.generations - 1] < 1e-3, "greedy diversity %g",
                  res.diversity[res.generations - 1]);
    ck_assert_msg(res2.diversity[res2.generations - 1] > 1e-3, "div diversity %g",
                  res2.diversity[res2.generations - 1]);
    ck_assert_msg(div_cost < 1e-3 * greedy_cost, "div %g vs greedy %g", div_cost, greedy_cost);
}
END_TEST

/* ---- Determinism --------------------------------------------------------- */
START_TEST(same_seed_same_bits_different_seed_differs)
{
    const phf_optimizer *opt;
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    opt = builtin_at(_i);
    setup(&pb, &st, &fc, optim_rastrigin, 7, -5.12, 5.12, 0x1234567890abcdefULL, 0);
    st.generations = 20;
    /* Different garbage in the workspace and result must not matter. */
    memset(&ws, 0x5a, sizeof ws);
    memset(&res, 0xa5, sizeof res);
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    memset(&ws, 0xff, sizeof ws);
    memset(&res2, 0x00, sizeof res2);
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res2));
    ck_assert(memcmp(&res, &res2, sizeof res) == 0);
    pb.seed += 1u;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res2));
    ck_assert(memcmp(res.x, res2.x, sizeof res.x) != 0);
    ck_assert(memcmp(res.history, res2.history, sizeof res.history) != 0);
}
END_TEST

/* Only comparisons of fitness values drive the search: scaling the fitness
 * by 4 (exact in binary) must give the same points, bit for bit. */
START_TEST(run_depends_only_on_fitness_order)
{
    const phf_optimizer *opt;
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    int g;
    opt = builtin_at(_i);
    setup(&pb, &st, &fc, optim_ackley, 4, -32.768, 32.768, 99u, 0);
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    fc.scale = 4.0;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res2));
    ck_assert(memcmp(res.x, res2.x, sizeof res.x) == 0);
    ck_assert_int_eq(res.evaluations, res2.evaluations);
    ck_assert(res2.fitness == 4.0 * res.fitness);
    for (g = 0; g < res.generations; ++g) ck_assert(res2.history[g] == 4.0 * res.history[g]);
}
END_TEST

/* MHPSGA with one population is HPSGA with one population. */
START_TEST(one_population_mhpsga_is_hpsga)
{
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    setup(&pb, &st, &fc, optim_rosenbrock, 3, -2.048, 2.048, 5u, 0);
    st.populations = 1;
    st.particles = 30;
    ck_assert_ok(phf_opt_run(builtin("mhpsga"), &pb, &st, &ws, &res));
    ck_assert_ok(phf_opt_run(builtin("hpsga"), &pb, &st, &ws, &res2));
    ck_assert(memcmp(&res, &res2, sizeof res) == 0);
    ck_assert_ok(phf_opt_run(builtin("mhpsga-div"), &pb, &st, &ws, &res));
    ck_assert_ok(phf_opt_run(builtin("hpsga-div"), &pb, &st, &ws, &res2));
    ck_assert(memcmp(&res, &res2, sizeof res) == 0);
}
END_TEST

/* ---- Ring migration, checked on the diversity it leaves ---------------------
 * Crossover and mutation probabilities 0: no particle moves and nothing is
 * evaluated after the initial population, so after generation 1 the only
 * change is the migration.  The test records the initial particles (the
 * first fitness calls, in particle order), replays the ring (best of k
 * replaces the worst of k+1, simultaneously) on its own and compares the
 * diversity it predicts with the reported one.  Three particles per
 * population, so that the direction of the ring shows. */
#define MIG_POPS 3
#define MIG_PER 3
#define MIG_N (MIG_POPS * MIG_PER)
typedef struct record_ctx {
    int calls;
    double x[MIG_N][2], f[MIG_N];
} record_ctx;

static phf_real record_cb(const phf_real *x, int dim, void *data)
{
    record_ctx *r = (record_ctx *)data;
    double f = -(x[0] - 0.3) * (x[0] - 0.3) - 2.0 * (x[1] + 0.1) * (x[1] + 0.1);
    (void)dim;
    if (r->calls < MIG_N) {
        r->x[r->calls][0] = x[0]; r->x[r->calls][1] = x[1]; r->f[r->calls] = f;
    }
    ++r->calls;
    return f;
}

/* Diversity after one migration step in direction +1 (ring k -> k+1) or -1,
 * or without migration. */
static double predicted_diversity(const record_ctx *r, int direction, int migrate)
{
    double x[MIG_N][2], f[MIG_N], sum = 0.0;
    int best[MIG_POPS], k, i, j;
    memcpy(x, r->x, sizeof x);
    memcpy(f, r->f, sizeof f);
    for (k = 0; k < MIG_POPS; ++k) {
        best[k] = MIG_PER * k;
        for (i = MIG_PER * k + 1; i < MIG_PER * (k + 1); ++i) if (f[i] > f[best[k]]) best[k] = i;
    }
    if (migrate) {
        double xs[MIG_POPS][2], fs[MIG_POPS];
        for (k = 0; k < MIG_POPS; ++k) {
            xs[k][0] = x[best[k]][0]; xs[k][1] = x[best[k]][1]; fs[k] = f[best[k]];
        }
        for (k = 0; k < MIG_POPS; ++k) {
            int to = (k + direction + MIG_POPS) % MIG_POPS, worst = MIG_PER * to;
            for (i = MIG_PER * to + 1; i < MIG_PER * (to + 1); ++i) if (f[i] <= f[worst]) worst = i;
            x[worst][0] = xs[k][0]; x[worst][1] = xs[k][1]; f[worst] = fs[k];
            if (f[worst] > f[best[to]]) best[to] = worst;
        }
    }
    for (k = 0; k < MIG_POPS; ++k)
        for (i = MIG_PER * k; i < MIG_PER * (k + 1); ++i) {
            double s = 0.0;
            for (j = 0; j < 2; ++j) {
                double d = (x[i][j] - x[best[k]][j]) / 2.0; /* box width 2 */
                s += d * d;
            }
            sum += sqrt(s / 2.0);
        }
    return sum / MIG_N;
}

START_TEST(migration_is_a_ring_from_k_to_k_plus_1)
{
    phf_opt_problem pb;
    phf_opt_settings st;
    record_ctx rc;
    fit_ctx unused;
    const char *const algos[2] = { "mhpsga", "mhpsga-div" };
    int a;
    for (a = 0; a < 2; ++a) {
        double fwd, back, none;
        setup(&pb, &st, &unused, optim_sphere, 2, -1.0, 1.0, 31u, 0);
        pb.fitness = record_cb;
        pb.fitness_data = &rc;
        st.populations = MIG_POPS;
        st.particles = MIG_PER;
        st.generations = 1;
        st.migration_interval = 1;
        st.crossover_min = st.crossover_max = 0.0;
        st.mutation_min = st.mutation_max = 0.0;
        memset(&rc, 0, sizeof rc);
        ck_assert_ok(phf_opt_run(builtin(algos[a]), &pb, &st, &ws, &res));
        ck_assert_int_eq(rc.calls, MIG_N);
        ck_assert_int_eq(res.evaluations, MIG_N);
        fwd = predicted_diversity(&rc, +1, 1);
        back = predicted_diversity(&rc, -1, 1);
        none = predicted_diversity(&rc, +1, 0);
        ck_assert_msg(fabs(fwd - back) > 1e-6 && fabs(fwd - none) > 1e-6,
                      "seed does not discriminate: fwd %g back %g none %g", fwd, back, none);
        ck_assert_close(res.diversity[0], fwd, 1e-12);
        /* No migration: the diversity of the initial population. */
        st.migration_interval = 0;
        memset(&rc, 0, sizeof rc);
        ck_assert_ok(phf_opt_run(builtin(algos[a]), &pb, &st, &ws, &res));
        ck_assert_close(res.diversity[0], none, 1e-12);
    }
}
END_TEST

/* A crossover whose partner is the particle itself gives the particle back
 * bit for bit, so it costs no evaluation.  With a flat fitness nobody moves
 * (greedy: strictly better only), every crossover fires and no mutation
 * does: each generation every particle but its population's best is
 * evaluated once (the crossover with the population best), the best not at
 * all (both its partners are itself), and the crossover with the personal
 * best (= the position) never.  Written lam x + (1 - lam) x, most of these
 * children would differ from x in the last bit and be evaluated. */
static double flat_cost(const double *x, int n) { (void)x; (void)n; return 1.0; }

START_TEST(crossover_with_itself_costs_no_evaluation)
{
    const char *const algos[2] = { "mhpsga", "hpsga" };
    int a;
    for (a = 0; a < 2; ++a) {
        phf_opt_problem pb;
        phf_opt_settings st;
        fit_ctx fc;
        long total, npop;
        setup(&pb, &st, &fc, flat_cost, 5, -3.0, 7.0, 5u, 0);
        st.crossover_min = st.crossover_max = 1.0;
        st.mutation_min = st.mutation_max = 0.0;
        ck_assert_ok(phf_opt_run(builtin(algos[a]), &pb, &st, &ws, &res));
        total = (long)st.populations * st.particles;
        npop = a == 0 ? st.populations : 1;
        ck_assert_int_eq(res.evaluations, fc.calls);
        ck_assert_int_eq(res.evaluations, total + (long)st.generations * (total - npop));
    }
}
END_TEST

/* ---- The greedy run against a reference written from doc/OPTIMIZER.md ----
 * The greedy variants skip step 1 (the crossover with the personal best,
 * which is the position itself) after drawing its random numbers, except
 * where a coordinate is +-0 (-0 comes back +0: a child that is evaluated).
 * This reference makes every step in full, with the public generator, and
 * must give the run bit for bit: the same evaluations in the same order,
 * history, result.  Particle 0 starts at a warm start holding -0.0 and 0.0,
 * so that both paths run. */
#define REF_N (PHF_MAX_POPULATIONS * PHF_MAX_PARTICLES)
typedef struct ref_state {
    double pos[REF_N][PHF_MAX_DIM], bpos[REF_N][PHF_MAX_DIM], cand[PHF_MAX_DIM];
    double fit[REF_N], bfit[REF_N], pc[PHF_MAX_POPULATIONS], pm[PHF_MAX_POPULATIONS];
    int best[PHF_MAX_POPULATIONS], first[PHF_MAX_POPULATIONS], count[PHF_MAX_POPULATIONS];
    long evals;
} ref_state;
static ref_state ref;

static double ref_clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

static void ref_try(const phf_opt_problem *pb, int k, int i)
{
    double f;
    int d = pb->dim;
    if (memcmp(ref.cand, ref.pos[i], (size_t)d * sizeof ref.cand[0]) == 0) return;
    f = pb->fitness(ref.cand, d, pb->fitness_data);
    ++ref.evals;
    if (!(f > ref.fit[i])) return;
    memcpy(ref.pos[i], ref.cand, (size_t)d * sizeof ref.cand[0]);
    ref.fit[i] = f;
    if (ref.fit[i] > ref.bfit[i]) { memcpy(ref.bpos[i], ref.pos[i], sizeof ref.pos[i]); ref.bfit[i] = ref.fit[i]; }
    if (ref.bfit[i] > ref.bfit[ref.best[k]]) ref.best[k] = i;
}

static void ref_cross(phf_rng *g, const phf_opt_problem *pb, int k, const double *partner)
{
    double lam;
    int j;
    if (!(phf_rng_uniform(g) < ref.pc[k])) return;
    lam = phf_rng_range(g, -0.0, 1.0 + 0.0);   /* the paper variants: alpha = 0 */
    for (j = 0; j < pb->dim; ++j)
        ref.cand[j] = ref_clamp(ref.cand[j] + (1.0 - lam) * (partner[j] - ref.cand[j]), pb->lower[j], pb->upper[j]);
}

static int ref_global_best(int npop)
{
    int k, b = ref.best[0];
    for (k = 1; k < npop; ++k) if (ref.bfit[ref.best[k]] > ref.bfit[b]) b = ref.best[k];
    return b;
}

static void ref_run(const phf_opt_problem *pb, const phf_opt_settings *st, int single, phf_opt_result *out)
{
    phf_rng g;
    int total = st->populations * st->particles, npop = single ? 1 : st->populations, per = total / npop;
    int gen, k, i, j, d = pb->dim, src[PHF_MAX_POPULATIONS];
    memset(&ref, 0, sizeof ref);
    memset(out, 0, sizeof *out);
    phf_rng_seed(&g, pb->seed, 0x4d485053u);   /* the optimiser's stream, "MHPS" */
    for (i = 0; i < total; ++i)
        for (j = 0; j < d; ++j) ref.pos[i][j] = phf_rng_range(&g, pb->lower[j], pb->upper[j]);
    for (j = 0; j < d; ++j) ref.pos[0][j] = ref_clamp(pb->x0[j], pb->lower[j], pb->upper[j]);
    for (k = 0; k < npop; ++k) {
        ref.pc[k] = phf_rng_range(&g, st->crossover_min, st->crossover_max);
        ref.pm[k] = phf_rng_range(&g, st->mutation_min, st->mutation_max);
        ref.first[k] = ref.best[k] = k * per;
        ref.count[k] = per;
    }
    for (k = 0; k < npop; ++k)
        for (i = ref.first[k]; i < ref.first[k] + per; ++i) {
            ref.fit[i] = ref.bfit[i] = pb->fitness(ref.pos[i], d, pb->fitness_data);
            ++ref.evals;
            memcpy(ref.bpos[i], ref.pos[i], sizeof ref.pos[i]);
            if (ref.bfit[i] > ref.bfit[ref.best[k]]) ref.best[k] = i;
        }
    for (gen = 0; gen < st->generations; ++gen) {
        for (k = 0; k < npop; ++k)
            for (i = ref.first[k]; i < ref.first[k] + per; ++i) {
                memcpy(ref.cand, ref.pos[i], sizeof ref.cand);
                ref_cross(&g, pb, k, ref.bpos[i]);
                ref_try(pb, k, i);
                memcpy(ref.cand, ref.pos[i], sizeof ref.cand);
                ref_cross(&g, pb, k, ref.bpos[ref.best[k]]);
                ref_try(pb, k, i);
                memcpy(ref.cand, ref.pos[i], sizeof ref.cand);
                for (j = 0; j < d; ++j)
                    if (phf_rng_uniform(&g) < ref.pm[k]) ref.cand[j] = phf_rng_range(&g, pb->lower[j], pb->upper[j]);
                ref_try(pb, k, i);
            }
        if (npop > 1 && st->migration_interval > 0 && (gen + 1) % st->migration_interval == 0) {
            for (k = 0; k < npop; ++k) src[k] = ref.best[k];
            for (k = 0; k < npop; ++k) {
                int to = (k + 1) % npop, w = ref.first[to];
                for (i = w + 1; i < ref.first[to] + per; ++i) if (!(ref.bfit[i] > ref.bfit[w])) w = i;
                if (w == src[to] || w == ref.best[to]) continue;
                memcpy(ref.pos[w], ref.bpos[src[k]], sizeof ref.pos[w]);
                memcpy(ref.bpos[w], ref.bpos[src[k]], sizeof ref.pos[w]);
                ref.fit[w] = ref.bfit[w] = ref.bfit[src[k]];
                if (ref.bfit[w] > ref.bfit[ref.best[to]]) ref.best[to] = w;
            }
        }
        out->history[gen] = ref.bfit[ref_global_best(npop)];
    }
    i = ref_global_best(npop);
    memcpy(out->x, ref.bpos[i], (size_t)d * sizeof out->x[0]);
    out->fitness = ref.bfit[i];
    out->evaluations = ref.evals;
}

/* A fitness that tells -0.0 from +0.0 (atan2(+-0, -1) = +-pi), so that a
 * child differing from its parent only there matters. */
static phf_real signed_zero_cb(const phf_real *x, int dim, void *data)
{
    double f = -optim_rastrigin(x, dim) - 0.1 * atan2(x[0], -1.0);
    ++((fit_ctx *)data)->calls;
    return f;
}

START_TEST(greedy_run_equals_the_reference)
{
    const char *const algos[2] = { "mhpsga", "hpsga" };
    static const double x0[4] = { -0.0, 0.0, 1.5, -2.25 };
    int a;
    for (a = 0; a < 2; ++a) {
        phf_opt_problem pb;
        phf_opt_settings st;
        fit_ctx fc;
        int g;
        setup(&pb, &st, &fc, optim_rastrigin, 4, -5.12, 5.12, 23u, 0);
        pb.fitness = signed_zero_cb;
        pb.x0 = x0;
        st.generations = 30;
        st.mutation_min = 0.05;
        st.mutation_max = 0.3;   /* more moves, more zero-free particles */
        ck_assert_ok(phf_opt_run(builtin(algos[a]), &pb, &st, &ws, &res));
        ref_run(&pb, &st, a == 1, &res2);
        ck_assert_int_eq(res.evaluations, res2.evaluations);
        ck_assert_int_eq(res.evaluations, fc.calls / 2);
        ck_assert(res.fitness == res2.fitness);
        ck_assert(memcmp(res.x, res2.x, 4 * sizeof res.x[0]) == 0);
        for (g = 0; g < st.generations; ++g) ck_assert(res.history[g] == res2.history[g]);
    }
}
END_TEST

/* fitness_above may answer anything <= bar where the fitness is <= bar:
 * this one answers far below the bar there (as an early stop would) and
 * counts its calls; the run must be the plain run, bit for bit. */
typedef struct above_ctx {
    fit_ctx fc;
    long above_calls, bar_misses;
} above_ctx;

static phf_real fitness_above_cb(const phf_real *x, int dim, phf_real bar, void *data)
{
    above_ctx *a = (above_ctx *)data;
    phf_real f = fitness_cb(x, dim, &a->fc);
    ++a->above_calls;
    return f > bar ? f : bar - 1e6;
}

static phf_real fitness_plain_cb(const phf_real *x, int dim, void *data)
{
    return fitness_cb(x, dim, &((above_ctx *)data)->fc);
}

START_TEST(fitness_above_changes_nothing)
{
    const phf_optimizer *opt = builtin_at(_i);
    int greedy = strstr(opt->name, "-div") == NULL;
    phf_opt_problem pb;
    phf_opt_settings st;
    above_ctx ac;
    memset(&ac, 0, sizeof ac);
    setup(&pb, &st, &ac.fc, optim_rastrigin, 4, -5.12, 5.12, 17u, 0);
    pb.fitness = fitness_plain_cb;
    pb.fitness_data = &ac;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    pb.fitness_above = fitness_above_cb;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res2));
    ck_assert_int_eq(res2.evaluations, res.evaluations);
    ck_assert_int_eq(res2.generations, res.generations);
    ck_assert(res2.fitness == res.fitness);
    ck_assert(memcmp(res2.x, res.x, sizeof res.x) == 0);
    ck_assert(memcmp(res2.history, res.history, sizeof res.history) == 0);
    /* The greedy ones use it for every candidate after the initial
     * population; the -div ones, which move to every candidate, never. */
    if (greedy) ck_assert_int_eq(ac.above_calls, res.evaluations - (long)st.populations * st.particles);
    else ck_assert_int_eq(ac.above_calls, 0);
}
END_TEST

/* ---- Budget, history, stop ------------------------------------------------ */
START_TEST(budget_is_honoured_exactly)
{
    const phf_optimizer *opt;
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    int g;
    opt = builtin_at(_i);
    /* A budget that ends in the middle of a generation. */
    setup(&pb, &st, &fc, optim_sphere, 6, -1.0, 3.0, 11u, 1234);
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    ck_assert_int_eq(fc.calls, 1234);
    ck_assert_int_eq(res.evaluations, 1234);
    ck_assert_int_eq(res.termination, PHF_OPT_DONE_BUDGET);
    ck_assert_int_lt(res.generations, st.generations);
    /* Exactly the initial population. */
    setup(&pb, &st, &fc, optim_sphere, 6, -1.0, 3.0, 11u, 100);
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    ck_assert_int_eq(fc.calls, 100);
    ck_assert_int_eq(res.termination, PHF_OPT_DONE_BUDGET);
    /* Less than the initial population: refused before any call. */
    setup(&pb, &st, &fc, optim_sphere, 6, -1.0, 3.0, 11u, 99);
    ck_assert_status(phf_opt_run(opt, &pb, &st, &ws, &res), PHF_E_BAD_ARG);
    ck_assert_int_eq(fc.calls, 0);
    /* No budget: the generations end the run; the history is monotone. */
    setup(&pb, &st, &fc, optim_sphere, 6, -1.0, 3.0, 11u, 0);
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    ck_assert_int_eq(res.evaluations, fc.calls);
    ck_assert_int_eq(res.termination, PHF_OPT_DONE_GENERATIONS);
    ck_assert_int_eq(res.generations, st.generations);
    ck_assert_int_eq(res.dim, 6);
    /* at least the initial population, at most 3 calls per particle and generation */
    ck_assert_int_ge(res.evaluations, 100);
    ck_assert_int_le(res.evaluations, 100 + 3 * 100 * st.generations);
    for (g = 0; g < res.generations; ++g) {
        if (g > 0) ck_assert(res.history[g] >= res.history[g - 1]);
        ck_assert(res.diversity[g] >= 0.0 && res.diversity[g] <= 1.0);
    }
    ck_assert(res.history[res.generations - 1] == res.fitness);
}
END_TEST

typedef struct stop_ctx {
    int stop_at, calls, bad;
    int seen_gen[PHF_MAX_GENERATIONS + 1];
    long seen_evals[PHF_MAX_GENERATIONS + 1];
    double seen_best[PHF_MAX_GENERATIONS + 1];
    const fit_ctx *fc;
} stop_ctx;

static int stop_cb(void *data, int generation, long evaluations, phf_real best)
{
    stop_ctx *s = (stop_ctx *)data;
    if (s->calls > PHF_MAX_GENERATIONS) { s->bad = 1; return 1; }
    if (evaluations != s->fc->calls) s->bad = 1;
    s->seen_gen[s->calls] = generation;
    s->seen_evals[s->calls] = evaluations;
    s->seen_best[s->calls] = best;
    ++s->calls;
    return generation >= s->stop_at;
}

START_TEST(stop_callback_is_honoured)
{
    const phf_optimizer *opt;
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    stop_ctx sc;
    int g;
    opt = builtin_at(_i);
    setup(&pb, &st, &fc, optim_rastrigin, 3, -5.12, 5.12, 21u, 0);
    memset(&sc, 0, sizeof sc);
    sc.fc = &fc;
    sc.stop_at = 7;
    pb.stop = stop_cb;
    pb.stop_data = &sc;
    ck_assert_status(phf_opt_run(opt, &pb, &st, &ws, &res), PHF_E_STOPPED);
    ck_assert_int_eq(sc.bad, 0);
    ck_assert_int_eq(res.termination, PHF_OPT_DONE_STOPPED);
    ck_assert_int_eq(res.generations, 7);
    ck_assert_int_eq(sc.calls, 8);
    ck_assert_int_eq(sc.seen_evals[0], 100);
    for (g = 0; g < sc.calls; ++g) {
        ck_assert_int_eq(sc.seen_gen[g], g);
        if (g > 0) {
            ck_assert(sc.seen_best[g] == res.history[g - 1]);
            ck_assert(sc.seen_evals[g] > sc.seen_evals[g - 1]);
        }
    }
    ck_assert_int_eq(res.evaluations, fc.calls);
    ck_assert(res.fitness == res.history[6]);
    ck_assert(res.fitness == fitness_cb(res.x, 3, &fc));
    /* Stopping before the first generation: the initial population only. */
    setup(&pb, &st, &fc, optim_rastrigin, 3, -5.12, 5.12, 21u, 0);
    memset(&sc, 0, sizeof sc);
    sc.fc = &fc;
    pb.stop = stop_cb;
    pb.stop_data = &sc;
    ck_assert_status(phf_opt_run(opt, &pb, &st, &ws, &res), PHF_E_STOPPED);
    ck_assert_int_eq(res.generations, 0);
    ck_assert_int_eq(res.evaluations, 100);
    ck_assert(res.fitness == sc.seen_best[0]);
}
END_TEST

/* ---- Warm start ------------------------------------------------------------ */
START_TEST(warm_start_at_the_optimum_is_returned)
{
    const phf_optimizer *opt;
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    phf_rng r;
    phf_real x0[PHF_MAX_DIM];
    int j, dim = 9;
    opt = builtin_at(_i);
    phf_rng_seed(&r, 77u, 3u);
    /* A shifted sphere whose minimum 0 is at a random point of the box:
     * nothing is strictly better, so the warm start must come back as is. */
    setup(&pb, &st, &fc, optim_sphere, dim, -4.0, 6.0, 5u, 0);
    st.generations = 10;
    for (j = 0; j < dim; ++j) x0[j] = fc.shift[j] = test_uniform(&r, -4.0, 6.0);
    pb.x0 = x0;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    ck_assert(memcmp(res.x, x0, (size_t)dim * sizeof x0[0]) == 0);
    ck_assert(res.fitness == 0.0);
    /* Without the warm start the same run does not land on it exactly. */
    pb.x0 = NULL;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res2));
    ck_assert(res2.fitness < 0.0);
    pb.x0 = x0;
    /* The optimum outside the box: the box-constrained minimiser of the
     * separable sphere is the clamped centre, which is where x0 lands. */
    for (j = 0; j < dim; ++j) x0[j] = fc.shift[j] = (j % 2 ? 9.0 : -7.5) + 0.1 * j;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    for (j = 0; j < dim; ++j) ck_assert(res.x[j] == (j % 2 ? 6.0 : -4.0));
    ck_assert_int_eq(fc.out_of_box, 0);
}
END_TEST

/* ---- Non-finite fitness ---------------------------------------------------- */
START_TEST(nonfinite_fitness_is_worst)
{
    const phf_optimizer *opt;
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    opt = builtin_at(_i);
    /* NaN wherever x[0] < 0; the optimum of the shifted sphere is at x[0] = -1,
     * so the best finite point is on the plane x[0] = 0 at the other coordinates' centre. */
    setup(&pb, &st, &fc, optim_sphere, 3, -3.0, 3.0, 8u, 0);
    fc.nan_below_zero = 1;
    fc.shift[0] = -1.0;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    ck_assert(isfinite(res.fitness));
    ck_assert(res.x[0] >= 0.0);
    ck_assert(res.x[0] < 0.1);
    ck_assert(fabs(res.x[1]) < 0.1 && fabs(res.x[2]) < 0.1);
    /* All NaN: the result says so. */
    setup(&pb, &st, &fc, optim_sphere, 3, -3.0, -1.0, 8u, 0);
    fc.nan_below_zero = 1;
    ck_assert_ok(phf_opt_run(opt, &pb, &st, &ws, &res));
    ck_assert(res.fitness == phf_opt_worst_fitness());
    ck_assert(res.x[0] >= -3.0 && res.x[0] <= -1.0);
}
END_TEST

/* ---- Validation --------------------------------------------------------------- */
START_TEST(bad_inputs_give_statuses)
{
    const phf_optimizer *opt = builtin("mhpsga");
    phf_optimizer broken;
    phf_opt_problem pb;
    phf_opt_settings st, s2;
    fit_ctx fc;
    phf_real x0[PHF_MAX_DIM];
    setup(&pb, &st, &fc, optim_sphere, 3, -1.0, 1.0, 1u, 0);
    ck_assert_status(phf_opt_settings_default(NULL), PHF_E_NULL);
    ck_assert_ok(phf_opt_check(&pb, &st));
    ck_assert_status(phf_opt_check(NULL, &st), PHF_E_NULL);
    ck_assert_status(phf_opt_check(&pb, NULL), PHF_E_NULL);
    ck_assert_status(phf_opt_run(NULL, &pb, &st, &ws, &res), PHF_E_NULL);
    ck_assert_status(phf_opt_run(opt, &pb, &st, NULL, &res), PHF_E_NULL);
    ck_assert_status(phf_opt_run(opt, &pb, &st, &ws, NULL), PHF_E_NULL);
    broken = *opt;
    broken.run = NULL;
    ck_assert_status(phf_opt_run(&broken, &pb, &st, &ws, &res), PHF_E_NULL);
    /* The run function checks on its own too. */
    ck_assert_status(opt->run(opt, NULL, &st, &ws, &res), PHF_E_NULL);
    ck_assert_status(opt->run(opt, &pb, &st, NULL, &res), PHF_E_NULL);

#define EXPECT_PB(field, value, status) do { phf_opt_problem p2 = pb; p2.field = (value); \
        ck_assert_status(phf_opt_run(opt, &p2, &st, &ws, &res), status); } while (0)
    EXPECT_PB(fitness, NULL, PHF_E_NULL);
    EXPECT_PB(dim, 0, PHF_E_BAD_ARG);
    EXPECT_PB(dim, -2, PHF_E_BAD_ARG);
    EXPECT_PB(dim, PHF_MAX_DIM + 1, PHF_E_CAPACITY);
    EXPECT_PB(lower[1], 1.0, PHF_E_BAD_ARG);
    EXPECT_PB(lower[1], 2.0, PHF_E_BAD_ARG);
    EXPECT_PB(upper[2], NAN, PHF_E_NONFINITE);
    EXPECT_PB(lower[0], -INFINITY, PHF_E_NONFINITE);
    EXPECT_PB(max_evaluations, -1, PHF_E_BAD_ARG);
    EXPECT_PB(max_evaluations, 50, PHF_E_BAD_ARG);
    x0[0] = 0.0; x0[1] = NAN; x0[2] = 0.0;
    EXPECT_PB(x0, x0, PHF_E_NONFINITE);
#undef EXPECT_PB
#define EXPECT_ST(field, value, status) do { s2 = st; s2.field = (value); \
        ck_assert_status(phf_opt_run(opt, &pb, &s2, &ws, &res), status); } while (0)
    EXPECT_ST(populations, 0, PHF_E_BAD_ARG);
    EXPECT_ST(populations, PHF_MAX_POPULATIONS + 1, PHF_E_CAPACITY);
    EXPECT_ST(particles, 1, PHF_E_BAD_ARG);
    EXPECT_ST(particles, PHF_MAX_PARTICLES + 1, PHF_E_CAPACITY);
    EXPECT_ST(generations, 0, PHF_E_BAD_ARG);
    EXPECT_ST(generations, PHF_MAX_GENERATIONS + 1, PHF_E_CAPACITY);
    EXPECT_ST(migration_interval, -1, PHF_E_BAD_ARG);
    EXPECT_ST(crossover_min, -0.1, PHF_E_BAD_ARG);
    EXPECT_ST(crossover_max, 1.5, PHF_E_BAD_ARG);
    EXPECT_ST(crossover_min, 0.95, PHF_E_BAD_ARG);
    EXPECT_ST(mutation_max, 0.001, PHF_E_BAD_ARG);
    EXPECT_ST(mutation_min, NAN, PHF_E_NONFINITE);
#undef EXPECT_ST
    /* Capacity-sized problems are accepted. */
    setup(&pb, &st, &fc, optim_sphere, PHF_MAX_DIM, -1.0, 1.0, 1u, 0);
    s2 = st;
    s2.populations = PHF_MAX_POPULATIONS;
    s2.particles = PHF_MAX_PARTICLES;
    s2.generations = 2;
    ck_assert_ok(phf_opt_run(opt, &pb, &s2, &ws, &res));
    ck_assert_int_eq(fc.out_of_box, 0);
    ck_assert_ok(phf_opt_run(builtin("hpsga-div"), &pb, &s2, &ws, &res));
    ck_assert_int_eq(fc.out_of_box, 0);
}
END_TEST

/* ---- Registry and a plugin ---------------------------------------------------- */

/* A plugin living outside the core: pure random search, its sample count
 * factor in its config. */
typedef struct random_search_config { int passes; } random_search_config;

static phf_status random_search_run(const phf_optimizer *self, const phf_opt_problem *pb,
                                    const phf_opt_settings *st, phf_opt_workspace *w,
                                    phf_opt_result *r)
{
    const random_search_config *cfg = (const random_search_config *)self->config;
    phf_rng rng;
    phf_real *x = w->cand;
    long n, i;
    int j;
    phf_status status = phf_opt_check(pb, st);
    if (status != PHF_OK) return status;
    n = (long)cfg->passes * st->populations * st->particles;
    if (pb->max_evaluations > 0 && pb->max_evaluations < n) n = pb->max_evaluations;
    memset(r, 0, sizeof *r);
    r->dim = pb->dim;
    r->fitness = phf_opt_worst_fitness();
    phf_rng_seed(&rng, pb->seed, 9u);
    for (i = 0; i < n; ++i) {
        phf_real f;
        for (j = 0; j < pb->dim; ++j) x[j] = phf_rng_range(&rng, pb->lower[j], pb->upper[j]);
        f = pb->fitness(x, pb->dim, pb->fitness_data);
        if (isfinite(f) && f > r->fitness) { r->fitness = f; memcpy(r->x, x, sizeof r->x); }
    }
    r->evaluations = n;
    r->termination = PHF_OPT_DONE_BUDGET;
    return PHF_OK;
}

static const random_search_config rs_config = { 3 };

START_TEST(registry_finds_builtins_and_plugins)
{
    static const char *const expected = "mhpsga, hpsga, mhpsga-div, hpsga-div";
    phf_opt_registry reg;
    const phf_optimizer *o;
    phf_optimizer plugin = { "test:random-search", "random search", random_search_run, &rs_config };
    phf_optimizer extra = plugin;
    phf_opt_problem pb;
    phf_opt_settings st;
    fit_ctx fc;
    char names[256], small[20], pname[PHF_MAX_OPTIMIZERS][16];
    int i;

    ck_assert_ok(phf_opt_registry_init(&reg));
    ck_assert_int_eq(reg.count, phf_opt_builtin_count());
    ck_assert_ok(phf_opt_registry_names(&reg, names, sizeof names));
    ck_assert_str_eq(names, expected);
    for (i = 0; i < reg.count; ++i) {
        ck_assert_ok(phf_opt_registry_find(&reg, reg.entries[i].name, &o));
        ck_assert_ptr_eq(o, &reg.entries[i]);
        ck_assert_ptr_nonnull(o->description);
    }
    ck_assert_status(phf_opt_registry_find(&reg, "nlopt:GN_ISRES", &o), PHF_E_NOT_FOUND);
    ck_assert_ptr_null(o);
    ck_assert_status(phf_opt_registry_find(&reg, "mhpsg", &o), PHF_E_NOT_FOUND);
    ck_assert_status(phf_opt_registry_find(&reg, "mhpsga ", &o), PHF_E_NOT_FOUND);
    ck_assert_status(phf_opt_registry_find(&reg, "", &o), PHF_E_NOT_FOUND);

    /* A plugin, found and run through the generic entry point. */
    ck_assert_ok(phf_opt_registry_add(&reg, &plugin));
    ck_assert_status(phf_opt_registry_add(&reg, &plugin), PHF_E_BAD_ARG);
    ck_assert_ok(phf_opt_registry_find(&reg, "test:random-search", &o));
    setup(&pb, &st, &fc, optim_sphere, 2, -1.0, 1.0, 4u, 0);
    ck_assert_ok(phf_opt_run(o, &pb, &st, &ws, &res));
    ck_assert_int_eq(fc.calls, 300);
    ck_assert(res.fitness < 0.0 && res.fitness > -0.05);

    /* Bad entries. */
    extra.name = "";
    ck_assert_status(phf_opt_registry_add(&reg, &extra), PHF_E_BAD_ARG);
    extra.name = NULL;
    ck_assert_status(phf_opt_registry_add(&reg, &extra), PHF_E_BAD_ARG);
    extra.name = "x";
    extra.run = NULL;
    ck_assert_status(phf_opt_registry_add(&reg, &extra), PHF_E_NULL);
    ck_assert_status(phf_opt_registry_add(NULL, &plugin), PHF_E_NULL);
    ck_assert_status(phf_opt_registry_find(&reg, NULL, &o), PHF_E_NULL);
    ck_assert_status(phf_opt_registry_init(NULL), PHF_E_NULL);
    ck_assert_status(phf_opt_builtin(-1, &extra), PHF_E_BAD_ARG);
    ck_assert_status(phf_opt_builtin(phf_opt_builtin_count(), &extra), PHF_E_BAD_ARG);
    ck_assert_status(phf_opt_builtin(0, NULL), PHF_E_NULL);
    ck_assert_ok(phf_opt_builtin(0, &extra));
    ck_assert_str_eq(extra.name, "mhpsga");

    /* Filling up to the capacity. */
    extra.run = random_search_run;
    for (i = reg.count; i < PHF_MAX_OPTIMIZERS; ++i) {
        pname[i][0] = 'p'; pname[i][1] = (char)('a' + i / 26); pname[i][2] = (char)('a' + i % 26);
        pname[i][3] = '\0';
        extra.name = pname[i];
        ck_assert_ok(phf_opt_registry_add(&reg, &extra));
    }
    extra.name = "one-too-many";
    ck_assert_status(phf_opt_registry_add(&reg, &extra), PHF_E_CAPACITY);
    ck_assert_int_eq(reg.count, PHF_MAX_OPTIMIZERS);

    /* A small buffer: cut at a name boundary, NUL-terminated. */
    ck_assert_status(phf_opt_registry_names(&reg, small, sizeof small), PHF_E_CAPACITY);
    ck_assert_str_eq(small, "mhpsga, hpsga");
    ck_assert_status(phf_opt_registry_names(&reg, small, 0), PHF_E_CAPACITY);
    ck_assert_status(phf_opt_registry_names(&reg, NULL, 10), PHF_E_NULL);
}
END_TEST

START_TEST(sizes_and_defaults)
{
    phf_opt_settings st;
    ck_assert_uint_eq(phf_sizeof_opt_workspace(), sizeof(phf_opt_workspace));
    ck_assert_uint_eq(phf_sizeof_opt_problem(), sizeof(phf_opt_problem));
    ck_assert_uint_eq(phf_sizeof_opt_settings(), sizeof(phf_opt_settings));
    ck_assert_uint_eq(phf_sizeof_opt_result(), sizeof(phf_opt_result));
    ck_assert_uint_eq(phf_sizeof_optimizer(), sizeof(phf_optimizer));
    ck_assert_uint_eq(phf_sizeof_opt_registry(), sizeof(phf_opt_registry));
    ck_assert_ok(phf_opt_settings_default(&st));
    ck_assert_int_eq(st.populations, 5);
    ck_assert_int_eq(st.particles, 20);
    ck_assert_int_eq(st.generations, 50);
    ck_assert_int_eq(st.migration_interval, 5);
    ck_assert(st.crossover_min == 0.7 && st.crossover_max == 0.9);
    ck_assert(st.mutation_min == 0.01 && st.mutation_max == 0.1);
    ck_assert(phf_opt_worst_fitness() < -1e300 && isfinite(phf_opt_worst_fitness()));
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("optim");
    TCase *tc = tcase_create("optim");
    int nb = phf_opt_builtin_count();
    tcase_set_timeout(tc, 30);
    tcase_add_loop_test(tc, grid_reaches_known_optima, 0, 4 * (int)(sizeof grid / sizeof grid[0]));
    tcase_add_test(tc, greedy_collapses_div_keeps_diversity);
    tcase_add_loop_test(tc, same_seed_same_bits_different_seed_differs, 0, nb);
    tcase_add_loop_test(tc, run_depends_only_on_fitness_order, 0, nb);
    tcase_add_test(tc, one_population_mhpsga_is_hpsga);
    tcase_add_test(tc, migration_is_a_ring_from_k_to_k_plus_1);
    tcase_add_test(tc, crossover_with_itself_costs_no_evaluation);
    tcase_add_test(tc, greedy_run_equals_the_reference);
    tcase_add_loop_test(tc, fitness_above_changes_nothing, 0, nb);
    tcase_add_loop_test(tc, budget_is_honoured_exactly, 0, nb);
    tcase_add_loop_test(tc, stop_callback_is_honoured, 0, nb);
    tcase_add_loop_test(tc, warm_start_at_the_optimum_is_returned, 0, nb);
    tcase_add_loop_test(tc, nonfinite_fitness_is_worst, 0, nb);
    tcase_add_test(tc, bad_inputs_give_statuses);
    tcase_add_test(tc, registry_finds_builtins_and_plugins);
    tcase_add_test(tc, sizes_and_defaults);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
