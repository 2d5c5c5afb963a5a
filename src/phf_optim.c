/* phf_optim.c -- optimiser interface: settings, validation, dispatch, registry.
 * The built-in algorithms are in phf_mhpsga.c. */
#include <float.h>
#include <string.h>
#include "phf/phf_optim.h"
#include "phf/phf_math.h"
#include "phf_internal_optim.h"

phf_real phf_opt_worst_fitness(void)
{
#ifdef PHF_USE_FLOAT
    return -FLT_MAX;
#else
    return -DBL_MAX;
#endif
}

phf_status phf_opt_settings_default(phf_opt_settings *settings)
{
    if (!settings) return PHF_E_NULL;
    settings->populations = 5;
    settings->particles = 20;
    settings->generations = 50;
    settings->migration_interval = 5;
    settings->crossover_min = PHF_R(0.7);
    settings->crossover_max = PHF_R(0.9);
    settings->mutation_min = PHF_R(0.01);
    settings->mutation_max = PHF_R(0.1);
    return PHF_OK;
}

/* The status st about PHF_OPT_FIELD_* f, into *field (field may be NULL). */
static phf_status fault(phf_status st, int f, int *field)
{
    if (field) *field = f;
    return st;
}

/* 0 <= lo <= hi <= 1, both finite; lo is field lo_field, hi the next. */
static phf_status check_probability_range(phf_real lo, phf_real hi, int lo_field, int *field)
{
    if (!phf_isfinite(lo)) return fault(PHF_E_NONFINITE, lo_field, field);
    if (!phf_isfinite(hi)) return fault(PHF_E_NONFINITE, lo_field + 1, field);
    if (lo < PHF_R(0.0)) return fault(PHF_E_BAD_ARG, lo_field, field);
    if (hi > PHF_R(1.0) || hi < lo) return fault(PHF_E_BAD_ARG, lo_field + 1, field);
    return PHF_OK;
}

phf_status phf_opt_settings_check(const phf_opt_settings *s, int *field)
{
    phf_status st;
    if (s->populations > PHF_MAX_POPULATIONS) return fault(PHF_E_CAPACITY, PHF_OPT_FIELD_POPULATIONS, field);
    if (s->particles > PHF_MAX_PARTICLES) return fault(PHF_E_CAPACITY, PHF_OPT_FIELD_PARTICLES, field);
    if (s->generations > PHF_MAX_GENERATIONS) return fault(PHF_E_CAPACITY, PHF_OPT_FIELD_GENERATIONS, field);
    if (s->populations < 1) return fault(PHF_E_BAD_ARG, PHF_OPT_FIELD_POPULATIONS, field);
    if (s->particles < 2) return fault(PHF_E_BAD_ARG, PHF_OPT_FIELD_PARTICLES, field);
    if (s->generations < 1) return fault(PHF_E_BAD_ARG, PHF_OPT_FIELD_GENERATIONS, field);
    if (s->migration_interval < 0) return fault(PHF_E_BAD_ARG, PHF_OPT_FIELD_MIGRATION_INTERVAL, field);
    st = check_probability_range(s->crossover_min, s->crossover_max, PHF_OPT_FIELD_CROSSOVER_MIN, field);
    if (st != PHF_OK) return st;
    return check_probability_range(s->mutation_min, s->mutation_max, PHF_OPT_FIELD_MUTATION_MIN, field);
}

phf_status phf_opt_check(const phf_opt_problem *problem, const phf_opt_settings *settings)
{
    int j;
    if (!problem || !settings || !problem->fitness) return PHF_E_NULL;
    if (problem->dim > PHF_MAX_DIM) return PHF_E_CAPACITY;
    if (problem->dim < 1) return PHF_E_BAD_ARG;
    for (j = 0; j < problem->dim; ++j) {
        if (!phf_isfinite(problem->lower[j]) || !phf_isfinite(problem->upper[j]))
            return PHF_E_NONFINITE;
        if (!(problem->lower[j] < problem->upper[j])) return PHF_E_BAD_ARG;
        if (problem->x0 && !phf_isfinite(problem->x0[j])) return PHF_E_NONFINITE;
    }
    if (problem->max_evaluations < 0) return PHF_E_BAD_ARG;
    return phf_opt_settings_check(settings, NULL);
}

phf_status phf_opt_run(const phf_optimizer *opt, const phf_opt_problem *problem,
                       const phf_opt_settings *settings, phf_opt_workspace *workspace,
                       phf_opt_result *result)
{
    phf_status st;
    if (!opt || !opt->run || !workspace || !result) return PHF_E_NULL;
    st = phf_opt_check(problem, settings);
    if (st != PHF_OK) return st;
    return opt->run(opt, problem, settings, workspace, result);
}

size_t phf_sizeof_opt_workspace(void) { return sizeof(phf_opt_workspace); }
size_t phf_sizeof_opt_problem(void) { return sizeof(phf_opt_problem); }
size_t phf_sizeof_opt_settings(void) { return sizeof(phf_opt_settings); }
size_t phf_sizeof_opt_result(void) { return sizeof(phf_opt_result); }
size_t phf_sizeof_optimizer(void) { return sizeof(phf_optimizer); }
size_t phf_sizeof_opt_registry(void) { return sizeof(phf_opt_registry); }

/* ---- Registry ------------------------------------------------------------ */

/* Length of a name, or -1 when it is not 1 .. PHF_OPT_NAME_MAX - 1 chars. */
static int name_length(const char *name)
{
    int n;
    if (!name) return -1;
    for (n = 0; n < PHF_OPT_NAME_MAX; ++n)
        if (name[n] == '\0') return n > 0 ? n : -1;
    return -1;
}

static int names_equal(const char *a, const char *b)
{
    int i;
    for (i = 0; i < PHF_OPT_NAME_MAX; ++i) {
        if (a[i] != b[i]) return 0;
        if (a[i] == '\0') return 1;
    }
    return 0;
}

phf_status phf_opt_registry_init(phf_opt_registry *reg)
{
    int i, n = phf_opt_builtin_count();
    if (!reg) return PHF_E_NULL;
    memset(reg, 0, sizeof *reg);
    for (i = 0; i < n; ++i) {
        phf_optimizer b;
        phf_status st = phf_opt_builtin(i, &b);
        if (st == PHF_OK) st = phf_opt_registry_add(reg, &b);
        if (st != PHF_OK) return st;
    }
    return PHF_OK;
}

phf_status phf_opt_registry_add(phf_opt_registry *reg, const phf_optimizer *opt)
{
    int i;
    if (!reg || !opt || !opt->run) return PHF_E_NULL;
    if (reg->count < 0 || reg->count > PHF_MAX_OPTIMIZERS) return PHF_E_BAD_ARG;
    if (name_length(opt->name) < 0) return PHF_E_BAD_ARG;
    for (i = 0; i < reg->count; ++i)
        if (names_equal(reg->entries[i].name, opt->name)) return PHF_E_BAD_ARG;
    if (reg->count == PHF_MAX_OPTIMIZERS) return PHF_E_CAPACITY;
    reg->entries[reg->count++] = *opt;
    return PHF_OK;
}

phf_status phf_opt_registry_find(const phf_opt_registry *reg, const char *name,
                                 const phf_optimizer **out)
{
    int i;
    if (!reg || !name || !out) return PHF_E_NULL;
    *out = NULL;
    if (reg->count < 0 || reg->count > PHF_MAX_OPTIMIZERS) return PHF_E_BAD_ARG;
    if (name_length(name) < 0) return PHF_E_NOT_FOUND;
    for (i = 0; i < reg->count; ++i) {
        if (names_equal(reg->entries[i].name, name)) {
            *out = &reg->entries[i];
            return PHF_OK;
        }
    }
    return PHF_E_NOT_FOUND;
}

phf_status phf_opt_registry_names(const phf_opt_registry *reg, char *buf, size_t cap)
{
    size_t used = 0;
    int i;
    if (!reg || !buf) return PHF_E_NULL;
    if (cap == 0) return PHF_E_CAPACITY;
    buf[0] = '\0';
    if (reg->count < 0 || reg->count > PHF_MAX_OPTIMIZERS) return PHF_E_BAD_ARG;
    for (i = 0; i < reg->count; ++i) {
        const char *name = reg->entries[i].name;
        size_t sep = i > 0 ? 2u : 0u;
        int n = name_length(name);
        if (n < 0) continue; /* not reachable through _add; skip rather than crash */
        if (used + sep + (size_t)n + 1u > cap) return PHF_E_CAPACITY;
        if (sep) { buf[used] = ','; buf[used + 1u] = ' '; }
        memcpy(buf + used + sep, name, (size_t)n);
        used += sep + (size_t)n;
        buf[used] = '\0';
    }
    return PHF_OK;
}
