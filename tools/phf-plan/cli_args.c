/*
 * cli_args.c -- command-line checks shared by phf-plan and phf-lcm-pub.
 */
#include <stdio.h>
#include "cli.h"

int cli_refuse_option_value(const char *opt, const char *val, cli_value kind, char *msg, size_t cap)
{
    if (val[0] != '-' || (val[1] == '\0' && kind == CLI_VALUE_FILE))
        return 0;
    if (kind == CLI_VALUE_FILE)
        snprintf(msg, cap, "%s: \"%s\" looks like an option, not a file name (for a file of that name "
                 "write ./%s; see --help)", opt, val, val);
    else
        snprintf(msg, cap, "%s: \"%s\" looks like an option, not %s (see --help)", opt, val,
                 kind == CLI_VALUE_OPTIMIZER ? "an optimiser name" : kind == CLI_VALUE_URL ? "an LCM URL"
                                                                                           : "a channel name");
    return -1;
}
