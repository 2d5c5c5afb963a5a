/* phf_internal_optim.h -- optimiser helpers shared inside the core (not
 * exported, not part of the API). */
#ifndef PHF_INTERNAL_OPTIM_H
#define PHF_INTERNAL_OPTIM_H

#include "phf/phf_optim.h"

/* The fields of phf_opt_settings, in the order phf_opt_check checks them. */
enum {
    PHF_OPT_FIELD_POPULATIONS, PHF_OPT_FIELD_PARTICLES, PHF_OPT_FIELD_GENERATIONS,
    PHF_OPT_FIELD_MIGRATION_INTERVAL, PHF_OPT_FIELD_CROSSOVER_MIN, PHF_OPT_FIELD_CROSSOVER_MAX,
    PHF_OPT_FIELD_MUTATION_MIN, PHF_OPT_FIELD_MUTATION_MAX, PHF_OPT_FIELDS
};

/* phf_opt_check's checks of the settings alone (settings not NULL), in its
 * order and with its statuses; on a status other than PHF_OK, *field (if
 * field is not NULL) is the PHF_OPT_FIELD_* at fault. */
phf_status phf_opt_settings_check(const phf_opt_settings *settings, int *field);

#endif
