/* use_phf_nlopt.c -- a consumer of an installed NLopt plugin, built with
 * `pkg-config phf-nlopt` alone: registers the plugin's optimisers beside the
 * built-ins and finds one of them. */
#include <stdio.h>
#include <phf/phf.h>
#include <phf/phf_nlopt.h>

int main(void)
{
    phf_opt_registry reg;
    const phf_optimizer *opt = NULL;
    if (!PHF_LAYOUT_MATCHES())
        return 3;
    if (phf_opt_registry_init(&reg) != PHF_OK || phf_nlopt_register(&reg) != PHF_OK
        || phf_opt_registry_find(&reg, "nlopt:LN_SBPLX", &opt) != PHF_OK || opt == NULL)
        return 1;
    printf("use_phf_nlopt: NLopt %d, %d optimisers registered (%d of the plugin), nlopt:LN_SBPLX found\n",
           phf_nlopt_version(), reg.count, phf_nlopt_count());
    return reg.count == phf_opt_builtin_count() + phf_nlopt_count() ? 0 : 1;
}
