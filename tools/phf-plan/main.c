/*
 * phf-plan -- plans a formation's reference path: a phf-scenario/1 JSON
 * document in, a phf-plan/1 JSON document (and optionally an SVG picture)
 * out.  See `phf-plan --help` and /work/shared/FORMATS.md.
 *
 * Outputs are written to a temporary file in the same directory and
 * renamed into place, so a failed run never creates or truncates one.
 */
/* realpath() is XSI; the rest of the tool needs only POSIX.1-2008. */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#ifdef PHF_HAVE_NLOPT
#include "phf_nlopt.h"
#endif
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "cli.h"

#define CLI_DT_MIN 1e-3
#define CLI_DT_MAX 1e6

static const char usage_text[] =
    "usage: phf-plan SCENARIO.json [-o PLAN.json] [--svg PLAN.svg] [--seed N]\n"
    "                [--optimizer NAME] [--dt SECONDS] [--quiet] [--help] [--version]\n"
    "\n"
    "Plans a flyable reference path (quintic PH curves) for a formation of\n"
    "fixed-wing UAVs.  SCENARIO.json is a phf-scenario/1 document (\"-\": stdin).\n"
    "\n"
    "  -o, --output PLAN.json  write the phf-plan/1 document there (default or \"-\": stdout)\n"
    "  --svg PLAN.svg          also draw the scenario and the plan as SVG (\"-\": stdout,\n"
    "                          then -o must name a file)\n"
    "  --seed N                override planner.seed (0 .. 2^64-1)\n"
    "  --optimizer NAME        override planner.optimizer (one of the registered ones)\n"
    "  --dt SECONDS            per-UAV sample step of uavs[].samples (default 1)\n"
    "  -q, --quiet             no progress and no summary on stderr\n"
    "  -h, --help              this text\n"
    "  --version               the tool's and the library's versions\n"
    "\n"
    "An option's value is the next argument and may not start with \"-\" (a file\n"
    "whose name does: ./-name).\n"
    "\n"
    "Exit status: 0 plan ok; 1 plan infeasible (still written, with its message);\n"
    "2 bad command line or scenario (nothing written); 3 output or memory error.\n";

typedef struct options {
    const char *scenario, *output, *svg, *optimizer;
    int have_seed, quiet;
    unsigned long long seed;
    double dt;
} options;

/* Progress lines: every 10th generation and the last one of each stage. */
typedef struct progress {
    int quiet;
    int generations;    /* per stage */
    int stage, generation, printed;   /* the last report */
    long evaluations;
    double best;
} progress;

static void progress_print(const progress *p)
{
    fprintf(stderr, "phf-plan: stage %d (%s) generation %3d, %7ld evaluations, best fitness %.6g\n",
            p->stage, p->stage == 1 ? "waypoints" : "PH tangents", p->generation, p->evaluations, p->best);
}

/* Prints the last report of a stage if it has not been printed. */
static void progress_flush(progress *p)
{
    if (!p->quiet && p->stage > 0 && !p->printed)
        progress_print(p);
    p->printed = 1;
}

static int input_error(const char *what)
{
    fprintf(stderr, "phf-plan: %s\n", what);
    return CLI_EXIT_INPUT;
}

static int parse_u64(const char *s, unsigned long long *out)
{
    char *end;
    if (s[0] < '0' || s[0] > '9')
        return -1;
    errno = 0;
    *out = strtoull(s, &end, 10);
    return (errno != 0 || *end != '\0') ? -1 : 0;
}

/* 0: parsed; 1: --help/--version done; else an exit status. */
static int parse_args(int argc, char **argv, options *o)
{
    int i;
    char msg[CLI_ERR_MAX];
    memset(o, 0, sizeof *o);
    o->dt = 1.0;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = (i + 1 < argc) ? argv[i + 1] : NULL;
        int takes = !strcmp(a, "-o") || !strcmp(a, "--output") || !strcmp(a, "--svg")
                    || !strcmp(a, "--seed") || !strcmp(a, "--optimizer") || !strcmp(a, "--dt");
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage_text, stdout);
            return 1;
        }
        if (!strcmp(a, "--version")) {
            printf("phf-plan %s (libphf %s, ABI %d)\n", PHF_VERSION_STRING, phf_version(), phf_abi_version());
            printf("capacities: PHF_MAX_SLOTS=%d PHF_MAX_OBSTACLES=%d PHF_MAX_RADARS=%d "
                   "PHF_MAX_POPULATIONS=%d PHF_MAX_PARTICLES=%d PHF_MAX_GENERATIONS=%d\n",
                   PHF_MAX_SLOTS, PHF_MAX_OBSTACLES, PHF_MAX_RADARS, PHF_MAX_POPULATIONS, PHF_MAX_PARTICLES,
                   PHF_MAX_GENERATIONS);
            return 1;
        }
        if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            o->quiet = 1;
            continue;
        }
        if (takes && val == NULL) {
            snprintf(msg, sizeof msg, "%s: needs a value (see --help)", a);
            return input_error(msg);
        }
        /* "-o -q" is a forgotten value, not a file named -q.  "-" alone is
         * standard output for -o and --svg; --seed and --dt refuse every
         * value that starts with "-" with their own message. */
        if (takes && strcmp(a, "--seed") != 0 && strcmp(a, "--dt") != 0
            && cli_refuse_option_value(a, val, strcmp(a, "--optimizer") ? CLI_VALUE_FILE : CLI_VALUE_OPTIMIZER,
                                       msg, sizeof msg) != 0)
            return input_error(msg);
        if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            o->output = val;
        } else if (!strcmp(a, "--svg")) {
            o->svg = val;
        } else if (!strcmp(a, "--optimizer")) {
            o->optimizer = val;
        } else if (!strcmp(a, "--seed")) {
            if (parse_u64(val, &o->seed) != 0) {
                snprintf(msg, sizeof msg, "--seed: \"%s\" is not an integer in 0 .. 2^64-1", val);
                return input_error(msg);
            }
            o->have_seed = 1;
        } else if (!strcmp(a, "--dt")) {
            char *end;
            o->dt = strtod(val, &end);
            if (end == val || *end != '\0' || !isfinite(o->dt) || o->dt < CLI_DT_MIN || o->dt > CLI_DT_MAX) {
                snprintf(msg, sizeof msg, "--dt: \"%s\" is not a number of seconds in [%g, %g]", val,
                         CLI_DT_MIN, CLI_DT_MAX);
                return input_error(msg);
            }
        } else if (a[0] == '-' && a[1] != '\0') {
            snprintf(msg, sizeof msg, "unknown option %s (see --help)", a);
            return input_error(msg);
        } else if (o->scenario == NULL) {
            o->scenario = a;
            continue;
        } else {
            snprintf(msg, sizeof msg, "more than one scenario given (%s, %s)", o->scenario, a);
            return input_error(msg);
        }
        i++;
    }
    if (o->scenario == NULL)
        return input_error("no scenario given (see --help)");
    if (o->svg && !strcmp(o->svg, "-") && (o->output == NULL || !strcmp(o->output, "-")))
        return input_error("--svg -: the plan already goes to standard output; name a file with -o");
    if (o->output && o->svg && !strcmp(o->output, o->svg))
        return input_error("-o and --svg name the same file");
    return 0;
}

/* The whole file (or stdin) into *text. */
static int read_all(const char *path, char **text, size_t *len)
{
    FILE *f = strcmp(path, "-") ? fopen(path, "rb") : stdin;
    size_t cap = 65536, n = 0;
    char *buf;
    if (f == NULL)
        return -1;
    buf = (char *)malloc(cap);
    while (buf != NULL) {
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (n < cap) {
            if (ferror(f)) {
                free(buf);
                buf = NULL;
            }
            break;
        }
        {
            char *nb = (char *)realloc(buf, 2 * cap);
            if (nb == NULL) {
                free(buf);
                buf = NULL;
            }
            buf = nb;
            cap *= 2;
        }
    }
    if (f != stdin)
        fclose(f);
    if (buf == NULL)
        return -1;
    *text = buf;
    *len = n;
    return 0;
}

/* ---- Atomic outputs -------------------------------------------------------- */
typedef struct out_file {
    const char *path;       /* final name, NULL: unused */
    char *tmp;              /* temporary name in the same directory */
    char *resolved;         /* path with symbolic links resolved (malloc'd), or NULL */
    int direct;             /* 1: written in place (not a regular file: a device, a pipe) */
    FILE *f;
} out_file;

/* The temporaries a signal (Ctrl-C during a long plan) must not leave behind. */
static char *volatile pending_tmp[2];

static void on_signal(int sig)
{
    int i;
    for (i = 0; i < 2; i++)
        if (pending_tmp[i] != NULL)
            unlink(pending_tmp[i]);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void track_tmp(char *name, int add)
{
    int i;
    for (i = 0; i < 2; i++)
        if (add ? pending_tmp[i] == NULL : pending_tmp[i] == name) {
            pending_tmp[i] = add ? name : NULL;
            return;
        }
}

/* Opens an output.  "-" (or no -o) is standard output.  A regular file (or
 * a name that does not exist yet) is written to a temporary beside it and
 * renamed into place at the end, so a failed run leaves it untouched; a
 * symbolic link is followed, so the file it points to is the one replaced;
 * anything else (/dev/stdout, a pipe, a device) is written in place. */
static int out_open(out_file *o, const char *path)
{
    struct stat st;
    mode_t mask;
    int fd;
    size_t n;
    o->path = path;
    o->tmp = NULL;
    o->resolved = NULL;
    o->direct = 0;
    o->f = NULL;
    if (path == NULL || strcmp(path, "-") == 0) {
        o->path = NULL;
        return 0;
    }
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode)) {
            errno = EISDIR;
            return -1;
        }
        o->direct = 1;
        o->f = fopen(path, "w");
        return o->f ? 0 : -1;
    }
    if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode))
        o->resolved = realpath(path, NULL);      /* NULL for a dangling link: replace the link */
    if (o->resolved)
        o->path = o->resolved;
    n = strlen(o->path) + 16;
    o->tmp = (char *)malloc(n);
    if (o->tmp == NULL)
        return -1;
    snprintf(o->tmp, n, "%s.tmp.XXXXXX", o->path);
    fd = mkstemp(o->tmp);
    if (fd < 0) {
        free(o->tmp);
        o->tmp = NULL;
        return -1;
    }
    mask = umask(0);
    umask(mask);
    (void)fchmod(fd, 0666 & ~mask);
    track_tmp(o->tmp, 1);
    o->f = fdopen(fd, "w");
    if (o->f == NULL) {
        close(fd);
        return -1;   /* out_close removes the temporary */
    }
    return 0;
}

/* Closes; on keep renames into place, else removes the temporary. */
static int out_close(out_file *o, int keep)
{
    int rc = 0;
    if (o->f != NULL) {
        if (fclose(o->f) != 0)
            rc = -1;
        o->f = NULL;
    }
    if (o->tmp != NULL) {
        if (keep && rc == 0 && rename(o->tmp, o->path) != 0)
            rc = -1;
        if (!keep || rc != 0)
            remove(o->tmp);
        track_tmp(o->tmp, 0);
        free(o->tmp);
        o->tmp = NULL;
    }
    free(o->resolved);
    o->resolved = NULL;
    return rc;
}

/* ---- Planning ------------------------------------------------------------- */
static int on_progress(void *data, int stage, int generation, long evaluations, phf_real best)
{
    progress *p = (progress *)data;
    if (stage != p->stage)
        progress_flush(p);
    p->stage = stage;
    p->generation = generation;
    p->evaluations = evaluations;
    p->best = (double)best;
    p->printed = 0;
    if (!p->quiet && (generation % 10 == 0 || generation == p->generations)) {
        progress_print(p);
        p->printed = 1;
    }
    return 0;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Why a formation cannot fly (kappa_max failed), into buf. */
static void formation_message(const phf_formation *f, phf_status st, const phf_kappa_detail *d,
                              char *buf, size_t cap)
{
    if (st == PHF_E_INFEASIBLE && d->slot >= 0 && d->slot < f->n_slots) {
        const phf_uav_limits *u = &f->uav[d->slot];
        snprintf(buf, cap,
                 "formation cannot fly: speed %.6g m/s is not strictly inside the speed band "
                 "[%.6g, %.6g] m/s of UAV %d (%s)",
                 (double)f->speed, (double)u->speed_min, (double)u->speed_max, d->slot,
                 d->limit == PHF_LIMIT_SPEED_MIN ? "speed_min" : "speed_max");
    } else {
        snprintf(buf, cap, "formation cannot fly: %s", phf_status_str(st));
    }
}

static void summary(const cli_output *o, double seconds)
{
    const phf_formation *f = &o->in->sc.formation;
    const phf_plan_result *r = o->r;
    int i, k, n_seg = r ? r->n_segments : 0;
    double kmax = 0.0;
    fprintf(stderr, "phf-plan: %s%s%s: %s\n", o->in->name[0] ? "\"" : "", o->in->name[0] ? o->in->name : "(unnamed)",
            o->in->name[0] ? "\"" : "", o->feasible ? "ok" : "infeasible");
    if (!o->feasible)
        fprintf(stderr, "  why: %s\n", o->message);
    for (k = 0; k < n_seg; k++)
        if (r->info[k].max_abs_curvature > kmax)
            kmax = r->info[k].max_abs_curvature;
    if (n_seg > 0)
        fprintf(stderr, "  length %.4f km in %d segments; max |kappa| %.4f 1/km %s kappa_max %.4f 1/km\n",
                (double)r->cost.length, n_seg, kmax, kmax <= o->kappa_max ? "<=" : ">", o->kappa_max);
    else
        fprintf(stderr, "  no path; kappa_max %.4f 1/km\n", o->kappa_max);
    for (i = 0; o->tracks != NULL && i < f->n_slots; i++) {
        const cli_track *t = &o->tracks[i];
        double vmin = INFINITY, vmax = -INFINITY, wmax = 0.0;
        size_t j;
        for (j = 0; j < t->n; j++) {
            double v = t->v[6 * j + 4], w = fabs(t->v[6 * j + 5]);
            vmin = v < vmin ? v : vmin;
            vmax = v > vmax ? v : vmax;
            wmax = w > wmax ? w : wmax;
        }
        if (t->n > 0)
            fprintf(stderr,
                    "  UAV %d: speed %.2f .. %.2f m/s (limits %.6g .. %.6g), max |turn rate| %.4f rad/s "
                    "(limit %.6g), sampled every %g s\n",
                    i, vmin, vmax, (double)f->uav[i].speed_min, (double)f->uav[i].speed_max, wmax,
                    (double)f->uav[i].turn_rate_max, o->dt);
    }
    if (r != NULL)
        fprintf(stderr, "  fitness %.6g, %ld evaluations, optimiser %s, %.2f s\n", (double)r->cost.fitness,
                r->evaluations, o->optimizer, seconds);
}

static int select_optimizer(cli_scenario *in, const options *o, phf_opt_registry *reg, const char **name)
{
    const char *want = o->optimizer ? o->optimizer : (in->optimizer[0] ? in->optimizer : "mhpsga");
    const phf_optimizer *opt = NULL;
    char names[1024], msg[CLI_ERR_MAX + 1024];
    if (phf_opt_registry_init(reg) != PHF_OK)
        return input_error("the optimiser registry could not be set up");
#ifdef PHF_HAVE_NLOPT
    if (phf_nlopt_register(reg) != PHF_OK)
        return input_error("the NLopt optimisers could not be registered");
#endif
    if (phf_opt_registry_find(reg, want, &opt) != PHF_OK || opt == NULL) {
        if (phf_opt_registry_names(reg, names, sizeof names) != PHF_OK && strlen(names) + 6 < sizeof names)
            strcat(names, ", ...");   /* cut at a name boundary */
        /* From the file: name the file, as every other scenario error does. */
        snprintf(msg, sizeof msg, "%s%s%s: unknown optimiser \"%s\" (available: %s)",
                 o->optimizer ? "" : o->scenario, o->optimizer ? "" : ": ",
                 o->optimizer ? "--optimizer" : "planner.optimizer", want, names);
        return input_error(msg);
    }
    in->settings.optimizer = opt;
    *name = opt->name;
    return 0;
}

int main(int argc, char **argv)
{
    options opt;
    cli_scenario *in = NULL;
    phf_plan_result *r = NULL;
    phf_plan_workspace *ws = NULL;
    phf_opt_registry reg;
    cli_track tracks[PHF_MAX_SLOTS];
    cli_output o;
    out_file plan_out, svg_out;
    progress prog;
    phf_kappa_detail kd;
    phf_status st, kst;
    phf_real kmax = 0;
    char err[CLI_ERR_MAX], message[CLI_ERR_MAX], *text = NULL;
    size_t len = 0;
    double t0;
    int rc;

    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
#ifdef SIGPIPE
    signal(SIGPIPE, on_signal);   /* `phf-plan s.json --svg x.svg | head`: no temporary left */
#endif
    rc = parse_args(argc, argv, &opt);
    if (rc != 0)
        return rc == 1 ? CLI_EXIT_OK : rc;
    memset(tracks, 0, sizeof tracks);
    memset(&o, 0, sizeof o);
    memset(&plan_out, 0, sizeof plan_out);
    memset(&svg_out, 0, sizeof svg_out);
    if (read_all(opt.scenario, &text, &len) != 0) {
        fprintf(stderr, "phf-plan: %s: cannot read: %s\n", opt.scenario, strerror(errno));
        return CLI_EXIT_INPUT;
    }
    in = (cli_scenario *)malloc(sizeof *in);
    r = (phf_plan_result *)calloc(1, sizeof *r);
    ws = (phf_plan_workspace *)malloc(phf_sizeof_plan_workspace());
    if (in == NULL || r == NULL || ws == NULL) {
        fprintf(stderr, "phf-plan: out of memory\n");
        rc = CLI_EXIT_IO;
        goto done;
    }
    if (cli_read_scenario(text, len, in, err, sizeof err) != 0) {
        fprintf(stderr, "phf-plan: %s: %s\n", opt.scenario, err);
        rc = CLI_EXIT_INPUT;
        goto done;
    }
    if (opt.have_seed)
        in->settings.seed = (uint64_t)opt.seed;
    rc = select_optimizer(in, &opt, &reg, &o.optimizer);
    if (rc != 0)
        goto done;
    if (out_open(&plan_out, opt.output) != 0) {
        fprintf(stderr, "phf-plan: cannot create a file beside %s: %s\n", opt.output, strerror(errno));
        rc = CLI_EXIT_IO;
        goto done;
    }
    if (out_open(&svg_out, opt.svg) != 0) {
        fprintf(stderr, "phf-plan: cannot create a file beside %s: %s\n", opt.svg, strerror(errno));
        rc = CLI_EXIT_IO;
        goto done;
    }

    memset(&prog, 0, sizeof prog);
    prog.quiet = opt.quiet;
    prog.generations = in->settings.opt.generations;
    in->settings.progress = on_progress;
    in->settings.progress_data = &prog;
    t0 = now_seconds();
    st = phf_plan(&in->sc, &in->settings, ws, r);
    progress_flush(&prog);
    kst = phf_formation_kappa_max(&in->sc.formation, &kmax, &kd);

    o.in = in;
    o.dt = opt.dt;
    o.kappa_max = (double)kmax;
    if (st == PHF_OK) {
        o.r = r;
        o.kappa_max = (double)r->kappa_max;
        o.feasible = r->feasible != 0;
        if (!o.feasible) {
            if (r->n_waypoints < 2 && kst != PHF_OK)
                formation_message(&in->sc.formation, kst, &kd, message, sizeof message);
            else
                cli_violation_message(r, message, sizeof message);
            o.message = message;
        }
    } else if (st == PHF_E_BLOCKED || st == PHF_E_UNREACHABLE || st == PHF_E_INFEASIBLE) {
        /* A valid scenario with no path at all: an infeasible plan without segments. */
        o.r = NULL;
        o.feasible = 0;
        if (st == PHF_E_INFEASIBLE && kst != PHF_OK)
            formation_message(&in->sc.formation, kst, &kd, message, sizeof message);
        else if (st == PHF_E_BLOCKED)
            cli_blocked_message(r, &in->sc, kst == PHF_OK ? &kd : NULL, message, sizeof message);
        else
            snprintf(message, sizeof message, "no path: %s (%s)", phf_status_str(st), phf_status_name(st));
        o.message = message;
    } else {
        cli_refusal_message(r, st, &in->sc, &in->settings, message, sizeof message);
        fprintf(stderr, "phf-plan: %s: the planner rejected the scenario: %s\n", opt.scenario, message);
        rc = CLI_EXIT_INPUT;
        goto done;
    }
    if (o.r != NULL && o.r->n_waypoints >= 2) {
        if (cli_sample_tracks(o.r, &in->sc.formation, opt.dt, tracks, err, sizeof err) != 0) {
            fprintf(stderr, "phf-plan: %s\n", err);
            rc = CLI_EXIT_IO;
            goto done;
        }
        o.tracks = tracks;
    }
    if (cli_write_plan(plan_out.f ? plan_out.f : stdout, &o) != 0
        || ((svg_out.f || opt.svg) && cli_write_svg(svg_out.f ? svg_out.f : stdout, &o) != 0)
        || fflush(stdout) != 0) {
        fprintf(stderr, "phf-plan: write error: %s\n", strerror(errno));
        rc = CLI_EXIT_IO;
        goto done;
    }
    if (out_close(&plan_out, 1) != 0 || out_close(&svg_out, 1) != 0) {
        fprintf(stderr, "phf-plan: cannot write the outputs: %s\n", strerror(errno));
        rc = CLI_EXIT_IO;
        goto done;
    }
    if (!opt.quiet)
        summary(&o, now_seconds() - t0);
    rc = o.feasible ? CLI_EXIT_OK : CLI_EXIT_INFEASIBLE;
done:
    out_close(&plan_out, 0);
    out_close(&svg_out, 0);
    cli_free_tracks(tracks, PHF_MAX_SLOTS);
    free(ws);
    free(r);
    free(in);
    free(text);
    return rc;
}
