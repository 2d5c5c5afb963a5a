/*
 * cli.h -- internals of the phf-plan command-line tool (not part of the
 * library): the scenario reader, the plan and SVG writers, the check of an
 * option's value (the scenario reader and that check are phf-lcm-pub's too).
 *
 * Units as everywhere in libphf: km, m/s, rad, rad/s, 1/km, s.  World
 * frame x east, y north; formation frame x forward, y left.
 */
#ifndef PHF_CLI_H
#define PHF_CLI_H

#include <stddef.h>
#include <stdio.h>
#include "phf/phf_plan.h"

/* Exit statuses of phf-plan. */
#define CLI_EXIT_OK 0          /* plan written, status "ok" */
#define CLI_EXIT_INFEASIBLE 1  /* plan written, status "infeasible" */
#define CLI_EXIT_INPUT 2       /* bad command line or scenario: nothing written */
#define CLI_EXIT_IO 3          /* an output could not be written, or out of memory */

/* Longest scenario name kept (bytes, NUL included); longer names are an error. */
#define CLI_NAME_MAX 1024
/* Room for one error message. */
#define CLI_ERR_MAX 512

/* A phf-scenario/1 document, read and checked. */
typedef struct cli_scenario {
    char name[CLI_NAME_MAX];              /* "" when absent */
    phf_scenario sc;                      /* formation, threat map, start and goal */
    phf_plan_settings settings;           /* phf_plan_settings_default() merged with `planner` */
    char optimizer[PHF_OPT_NAME_MAX];     /* planner.optimizer, "" when absent (mhpsga) */
} cli_scenario;

/* Parses and checks the scenario text[0..len-1] (need not be NUL-terminated).
 * 0 on success; -1 with a message "JSON.path: reason" in err otherwise. */
int cli_read_scenario(const char *text, size_t len, cli_scenario *out, char *err, size_t errcap);

/* One UAV's samples [t, x, y, heading, speed, turn_rate] from
 * phf_plan_sample_uav (s, km, km, rad, m/s, rad/s). */
typedef struct cli_track {
    size_t n, cap;
    double *v;                            /* 6 n values */
} cli_track;

/* Samples every UAV of the plan every dt seconds into tracks[0..n_slots-1]
 * (zeroed by the caller).  0 on success, -1 with a message in err. */
int cli_sample_tracks(const phf_plan_result *r, const phf_formation *f, double dt,
                      cli_track *tracks, char *err, size_t errcap);
void cli_free_tracks(cli_track *tracks, int n);

/* Everything the writers need. */
typedef struct cli_output {
    const cli_scenario *in;
    const phf_plan_result *r;             /* NULL when the planner produced no path */
    const cli_track *tracks;              /* n_slots tracks, or NULL */
    int feasible;                         /* 1: "ok" */
    const char *message;                  /* why infeasible; NULL when feasible */
    double kappa_max;                     /* 1/km */
    const char *optimizer;                /* the optimiser's name actually used */
    double dt;                            /* s */
} cli_output;

/* The plan as phf-plan/1 JSON (every real number %.17g).  0, or -1 on an
 * I/O error. */
int cli_write_plan(FILE *f, const cli_output *o);

/* The picture of the scenario and the plan.  0, or -1 on an I/O error. */
int cli_write_svg(FILE *f, const cli_output *o);

/* "turn rate of UAV 1: 0.112 rad/s > 0.1 rad/s (by 0.012), segment 2 at
 * t = 0.43, near (45.2, 30.1) km" into buf. */
void cli_violation_message(const phf_plan_result *r, char *buf, size_t cap);

/* Why phf_plan returned PHF_E_BLOCKED, from r->violation (phf_plan.h):
 * "start (32, 10) is inside obstacles[0] (obstacle)", or "no path: the
 * start's lead leg (turn radius 400.2 km at kappa_max 0.002499 1/km, set
 * by UAV 1's speed_max; straight along the start heading) leaves the area:
 * ..."; kd: phf_formation_kappa_max's detail (what sets kappa_max), or
 * NULL. */
void cli_blocked_message(const phf_plan_result *r, const phf_scenario *sc, const phf_kappa_detail *kd,
                         char *buf, size_t cap);

/* Why phf_plan refused its arguments with status st, naming r->input:
 * "goal: at the start's position (12, 10): a plan joins two distinct
 * points (PHF_E_DEGENERATE)". */
void cli_refusal_message(const phf_plan_result *r, phf_status st, const phf_scenario *sc,
                         const phf_plan_settings *set, char *buf, size_t cap);

/* Writes the string as a JSON string literal (quotes and escapes). */
void cli_json_string(FILE *f, const char *s);

/* What an option's value names. */
typedef enum cli_value {
    CLI_VALUE_FILE,        /* a file: "-" alone is standard input or output */
    CLI_VALUE_OPTIMIZER,   /* an optimiser's name */
    CLI_VALUE_URL,         /* an LCM URL */
    CLI_VALUE_CHANNEL      /* an LCM channel name or prefix */
} cli_value;

/* "-o -q" is a forgotten value, not a file named -q: a value val of option
 * opt that starts with "-" (but "-" alone for a file) is refused.  0: val
 * may be taken; -1 with "OPT: \"VAL\" looks like an option, ..." in msg. */
int cli_refuse_option_value(const char *opt, const char *val, cli_value kind, char *msg, size_t cap);

#endif /* PHF_CLI_H */
