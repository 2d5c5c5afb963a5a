/*
 * phf-lcm-pub -- broadcasts a formation's reference paths on LCM: the
 * formation centre's path (phf.formation_path_t) on one channel and each
 * UAV's own path (phf.uav_path_t, paged) on its own channel, from a
 * phf-scenario/1 (planned here) or a phf-plan/1 file.  With --replan it
 * listens for formation pose updates (phf.formation_pose_t), plans again
 * from each one (warm start, evaluation budget) and publishes the new plan
 * under a new plan_id.  See `phf-lcm-pub --help` and doc/LCM.md.
 *
 * Units: km, m/s, rad, rad/s, 1/km, s.  The LCM URL is never defaulted:
 * without --url or LCM_DEFAULT_URL the tool refuses to run (LCM's own
 * default is UDP multicast on the host's network).
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "cli.h"
#include "lcm_pub.h"

#define EXIT_INPUT 2    /* bad command line, scenario or plan file */
#define EXIT_LCM 3      /* LCM could not be set up or a publish failed; out of memory */

static const char usage_text[] =
    "usage: phf-lcm-pub (SCENARIO.json | --plan PLAN.json) [--url URL] [--rate HZ]\n"
    "                   [--count N] [--duration SECONDS] [--channel NAME] [--prefix PREFIX]\n"
    "                   [--dt SECONDS] [--seed N] [--plan-id N] [--pace KB_PER_S] [--quiet]\n"
    "                   [--replan [--pose-channel NAME] [--budget EVALS] [--replans N]]\n"
    "\n"
    "Publishes a formation's reference paths on LCM: the centre path\n"
    "(phf.formation_path_t) on --channel (default PHF_FORMATION) and UAV i's\n"
    "own path (phf.uav_path_t, pages of at most 128 samples) on PREFIX<i>\n"
    "(default PHF_UAV_<i>).  SCENARIO.json (phf-scenario/1) is planned first;\n"
    "--plan publishes a phf-plan/1 file as it is (either \"-\": stdin).\n"
    "\n"
    "  --url URL             LCM URL (else $LCM_DEFAULT_URL; with neither: refused,\n"
    "                        never LCM's multicast default)\n"
    "  --rate HZ             publish again HZ times a second (default: once)\n"
    "  --count N             stop after N publications (default: 1 without --rate\n"
    "                        or --replan)\n"
    "  --duration SECONDS    stop after this long (with --rate or --replan)\n"
    "  --dt SECONDS          per-UAV sample step when planning (default 1)\n"
    "  --seed N              override planner.seed\n"
    "  --plan-id N           plan_id of the first plan (default: its time in us since\n"
    "                        the epoch); every replan adds 1\n"
    "  --pace KB_PER_S       send at most this many kB (1000 bytes) of messages a\n"
    "                        second, one message at a time, so that a receiver's\n"
    "                        buffers do not overflow (default 1000; 0: unpaced;\n"
    "                        file:// and memq:// URLs are never paced)\n"
    "  --replan              listen for phf.formation_pose_t on --pose-channel (default\n"
    "                        PHF_POSE) and plan again from each pose (needs a scenario)\n"
    "  --budget EVALS        fitness evaluations per stage of a replan (default 2000)\n"
    "  --replans N           with --replan: stop after N replans\n"
    "  -q, --quiet           print nothing but errors\n"
    "\n"
    "An option's value is the next argument.  Those of --plan, --url, --channel,\n"
    "--prefix and --pose-channel may not start with \"-\" (--plan - is stdin; a\n"
    "file whose name starts with \"-\": ./-name); --plan-id may be negative.\n"
    "\n"
    "Exit status: 0 published; 2 bad command line, scenario or plan; 3 LCM error.\n";

typedef struct options {
    const char *scenario, *plan, *url, *channel, *prefix, *pose_channel;
    double rate, duration, dt, pace;
    long count, budget, replans;
    int have_seed, have_plan_id, replan, quiet;
    unsigned long long seed;
    long long plan_id;
} options;

static volatile sig_atomic_t stop_requested;

static void on_signal(int sig)
{
    (void)sig;
    stop_requested = 1;
}

static int input_error(const char *what)
{
    fprintf(stderr, "phf-lcm-pub: %s\n", what);
    return EXIT_INPUT;
}

static int parse_double(const char *s, double lo, double hi, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(v) || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int parse_long(const char *s, long long lo, long long hi, long long *out)
{
    char *end;
    long long v;
    errno = 0;
    v = strtoll(s, &end, 10);
    if (end == s || *end != '\0' || errno != 0 || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

/* 0: parsed; 1: --help done; else an exit status. */
static int parse_args(int argc, char **argv, options *o)
{
    static const char *const valued[] = {"--plan", "--url", "--rate", "--count", "--duration", "--channel",
                                         "--prefix", "--dt", "--seed", "--plan-id", "--pose-channel",
                                         "--budget", "--replans", "--pace"};
    char msg[CLI_ERR_MAX];
    int i, k;
    memset(o, 0, sizeof *o);
    o->dt = 1.0;
    o->pace = PUB_DEFAULT_PACE_KB;
    o->budget = 2000;
    o->channel = PUB_DEFAULT_FORMATION_CHANNEL;
    o->prefix = PUB_DEFAULT_UAV_PREFIX;
    o->pose_channel = PUB_DEFAULT_POSE_CHANNEL;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *val = NULL;
        long long ll;
        int takes = 0;
        for (k = 0; k < (int)(sizeof valued / sizeof valued[0]); k++)
            takes |= !strcmp(a, valued[k]);
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage_text, stdout);
            return 1;
        }
        if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            o->quiet = 1;
            continue;
        }
        if (!strcmp(a, "--replan")) {
            o->replan = 1;
            continue;
        }
        if (!takes) {
            if (a[0] == '-' && a[1] != '\0') {
                snprintf(msg, sizeof msg, "unknown option %s (see --help)", a);
                return input_error(msg);
            }
            if (o->scenario != NULL) {
                snprintf(msg, sizeof msg, "more than one scenario given (%s, %s)", o->scenario, a);
                return input_error(msg);
            }
            o->scenario = a;
            continue;
        }
        if (i + 1 >= argc) {
            snprintf(msg, sizeof msg, "%s: needs a value (see --help)", a);
            return input_error(msg);
        }
        val = argv[++i];
        /* "--plan -q" is a forgotten value (phf-plan's rule): a file, URL or
         * channel may not start with "-" ("--plan -" is stdin); the numbers
         * refuse such a value below as a bad value (--plan-id -5 is one). */
        if (!strcmp(a, "--plan") || !strcmp(a, "--url") || !strcmp(a, "--channel") || !strcmp(a, "--prefix")
            || !strcmp(a, "--pose-channel")) {
            cli_value kind = !strcmp(a, "--plan") ? CLI_VALUE_FILE : !strcmp(a, "--url") ? CLI_VALUE_URL
                                                                                          : CLI_VALUE_CHANNEL;
            if (cli_refuse_option_value(a, val, kind, msg, sizeof msg) != 0)
                return input_error(msg);
        }
        snprintf(msg, sizeof msg, "%s: bad value \"%s\" (see --help)", a, val);
        if (!strcmp(a, "--plan"))
            o->plan = val;
        else if (!strcmp(a, "--url"))
            o->url = val;
        else if (!strcmp(a, "--channel"))
            o->channel = val;
        else if (!strcmp(a, "--prefix"))
            o->prefix = val;
        else if (!strcmp(a, "--pose-channel"))
            o->pose_channel = val;
        else if (!strcmp(a, "--rate")) {
            if (parse_double(val, 1e-3, 1e3, &o->rate) != 0)
                return input_error(msg);
        } else if (!strcmp(a, "--duration")) {
            if (parse_double(val, 0.0, 1e9, &o->duration) != 0)
                return input_error(msg);
        } else if (!strcmp(a, "--pace")) {
            if (parse_double(val, 0.0, 1e9, &o->pace) != 0)
                return input_error(msg);
        } else if (!strcmp(a, "--dt")) {
            if (parse_double(val, 1e-3, 1e6, &o->dt) != 0)
                return input_error(msg);
        } else if (!strcmp(a, "--seed")) {
            char *end;
            errno = 0;
            o->seed = strtoull(val, &end, 10);
            if (val[0] < '0' || val[0] > '9' || *end != '\0' || errno != 0)
                return input_error(msg);
            o->have_seed = 1;
        } else {
            if (parse_long(val, !strcmp(a, "--plan-id") ? -0x7fffffffffffffffLL : 1, 0x7fffffffffffffffLL, &ll) != 0)
                return input_error(msg);
            if (!strcmp(a, "--plan-id")) {
                o->plan_id = ll;
                o->have_plan_id = 1;
            } else if (!strcmp(a, "--count")) {
                o->count = (long)ll;
            } else if (!strcmp(a, "--budget")) {
                o->budget = (long)ll;
            } else {
                o->replans = (long)ll;
            }
        }
    }
    if ((o->scenario == NULL) == (o->plan == NULL))
        return input_error("give either a scenario or --plan PLAN.json (see --help)");
    if (o->replan && o->scenario == NULL)
        return input_error("--replan needs a scenario to plan again from");
    if (o->url == NULL) {
        o->url = getenv("LCM_DEFAULT_URL");
        if (o->url == NULL || o->url[0] == '\0')
            return input_error("no LCM URL: give --url URL or set LCM_DEFAULT_URL "
                               "(refusing LCM's default, UDP multicast on this host's network)");
    }
    if (o->count == 0 && o->rate <= 0 && !o->replan)
        o->count = 1;
    return 0;
}

static int read_all(const char *path, char **text, size_t *len)
{
    FILE *f = strcmp(path, "-") ? fopen(path, "rb") : stdin;
    size_t cap = 1 << 16, n = 0;
    char *buf = NULL;
    int rc = -1;
    if (f == NULL)
        return -1;
    for (;;) {
        char *nb = (char *)realloc(buf, cap);
        size_t got;
        if (nb == NULL)
            break;
        buf = nb;
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (n < cap) {
            rc = ferror(f) ? -1 : 0;
            break;
        }
        cap *= 2;
    }
    if (f != stdin)
        fclose(f);
    if (rc != 0) {
        free(buf);
        return -1;
    }
    *text = buf;
    *len = n;
    return 0;
}

static double now_mono(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *status_name(int s)
{
    return s == PHF_FORMATION_PATH_T_STATUS_OK ? "ok"
           : s == PHF_FORMATION_PATH_T_STATUS_INFEASIBLE ? "infeasible" : "no path";
}

static void describe(const options *o, const pub_plan *p, const char *why)
{
    int i;
    if (o->quiet)
        return;
    fprintf(stderr, "phf-lcm-pub: %s plan %lld (%s): %d segments, %.4f km, kappa_max %.4f 1/km; samples per UAV:",
            why, (long long)p->plan_id, status_name(p->status), p->n_segments, p->length, p->kappa_max);
    for (i = 0; i < p->n_slots; i++)
        fprintf(stderr, " %d", p->track[i].n);
    fprintf(stderr, "\n");
}

/* ---- Planning ---------------------------------------------------------------- */
typedef struct planner {
    cli_scenario in;
    phf_opt_registry reg;
    phf_plan_workspace ws;
    phf_plan_result res[2];   /* the current plan and the next one */
    int cur;
} planner;

static int setup_planner(planner *pl, const options *o, const char *text, size_t len)
{
    char err[CLI_ERR_MAX], names[512];
    const phf_optimizer *opt = NULL;
    const char *want;
    if (cli_read_scenario(text, len, &pl->in, err, sizeof err) != 0) {
        fprintf(stderr, "phf-lcm-pub: %s: %s\n", o->scenario, err);
        return EXIT_INPUT;
    }
    if (o->have_seed)
        pl->in.settings.seed = (uint64_t)o->seed;
    want = pl->in.optimizer[0] ? pl->in.optimizer : "mhpsga";
    if (phf_opt_registry_init(&pl->reg) != PHF_OK || phf_opt_registry_find(&pl->reg, want, &opt) != PHF_OK
        || opt == NULL) {
        if (phf_opt_registry_names(&pl->reg, names, sizeof names) != PHF_OK)
            names[0] = '\0';
        fprintf(stderr, "phf-lcm-pub: %s: planner.optimizer: unknown optimiser \"%s\" (available: %s)\n",
                o->scenario, want, names);
        return EXIT_INPUT;
    }
    pl->in.settings.optimizer = opt;
    return 0;
}

/* A planner status that still gives a (possibly empty) plan to publish. */
static int is_plan_status(phf_status st)
{
    return st == PHF_OK || st == PHF_E_BLOCKED || st == PHF_E_UNREACHABLE || st == PHF_E_INFEASIBLE;
}

/* ---- Pose updates -------------------------------------------------------------- */
typedef struct pose_inbox {
    int have;                 /* a pose is waiting */
    long received, bad;
    int64_t last_seq;         /* of the sender, for lost-update reports */
    phf_formation_pose_t pose;
} pose_inbox;

static void on_pose(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    pose_inbox *box = (pose_inbox *)user;
    phf_formation_pose_t m;
    (void)channel;
    if (phf_formation_pose_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) < 0) {
        box->bad++;
        return;
    }
    if (box->received > 0 && m.seq != box->last_seq + 1)
        fprintf(stderr, "phf-lcm-pub: pose seq %lld after %lld: %lld pose update(s) lost\n", (long long)m.seq,
                (long long)box->last_seq, (long long)(m.seq - box->last_seq - 1));
    box->received++;
    box->last_seq = m.seq;
    box->pose = m;            /* the latest pose wins */
    box->have = 1;
    phf_formation_pose_t_decode_cleanup(&m);
}

/* Plans from the waiting pose; on a produced path, *p becomes the new plan
 * (plan_id + 1).  0 (replanned or kept the old plan), or an exit status. */
static int replan(planner *pl, const options *o, pose_inbox *box, pub_plan *p)
{
    const phf_plan_result *prev = &pl->res[pl->cur];
    phf_plan_result *next = &pl->res[1 - pl->cur];
    pub_plan np;
    char err[PUB_ERR_MAX];
    double t0 = now_mono();
    phf_status st;
    box->have = 0;
    st = pub_replan(&pl->in.sc, &pl->in.settings, prev, &box->pose, o->budget, &pl->ws, next);
    if (st != PHF_OK) {
        fprintf(stderr, "phf-lcm-pub: replan from (%.4f, %.4f, %.4f): %s (%s); still publishing plan %lld\n",
                box->pose.x, box->pose.y, box->pose.heading, phf_status_str(st), phf_status_name(st),
                (long long)p->plan_id);
        return 0;
    }
    if (pub_plan_from_result(&np, st, next, &pl->in.sc.formation, o->dt, err, sizeof err) != 0) {
        fprintf(stderr, "phf-lcm-pub: replan: %s; still publishing plan %lld\n", err, (long long)p->plan_id);
        return 0;
    }
    np.plan_id = p->plan_id + 1;
    np.plan_utime = pub_utime_now();
    pub_plan_free(p);
    *p = np;
    pl->cur = 1 - pl->cur;
    if (!o->quiet)
        fprintf(stderr, "phf-lcm-pub: replanned from pose (%.4f, %.4f, %.4f) in %.2f s, %ld evaluations\n",
                box->pose.x, box->pose.y, box->pose.heading, now_mono() - t0, next->evaluations);
    describe(o, p, "new");
    return 0;
}

/* ---- Main loop ------------------------------------------------------------------ */
static int publish_round(lcm_t *lcm, pub_state *s, const pub_plan *p, long *rounds)
{
    char err[PUB_ERR_MAX];
    int rc = pub_publish(lcm, s, p, pub_utime_now(), err, sizeof err);
    if (rc == PUB_INTERRUPTED)
        return 0;            /* a signal during a paced round: stop, the round not counted */
    if (rc < 0) {
        fprintf(stderr, "phf-lcm-pub: %s\n", err);
        return EXIT_LCM;
    }
    (*rounds)++;
    return 0;
}

/* Waits up to `seconds` (at most 100 ms), handling LCM traffic when subscribed. */
static int wait_for(lcm_t *lcm, int subscribed, double seconds)
{
    double ms = ceil(seconds * 1000.0);
    if (ms < 1)
        ms = 1;
    if (ms > 100)
        ms = 100;            /* stay responsive to signals and deadlines */
    if (subscribed)
        return lcm_handle_timeout(lcm, (int)ms) < 0 ? -1 : 0;
    {
        struct timespec ts;
        ts.tv_sec = 0;
        ts.tv_nsec = (long)ms * 1000000L;
        nanosleep(&ts, NULL);
    }
    return 0;
}

/* The pacing's wait (pub_state.wait): poses keep arriving during a paced
 * round; a signal stops the round. */
typedef struct pace_ctx {
    lcm_t *lcm;
    int subscribed;
} pace_ctx;

static int pace_wait(void *user, double seconds)
{
    const pace_ctx *c = (const pace_ctx *)user;
    struct timespec ts;
    if (stop_requested)
        return 1;
    if (c->subscribed && lcm_handle_timeout(c->lcm, (int)ceil(seconds * 1000.0)) >= 0)
        return stop_requested != 0;
    ts.tv_sec = (time_t)seconds;
    ts.tv_nsec = (long)((seconds - (double)ts.tv_sec) * 1e9);
    nanosleep(&ts, NULL);
    return stop_requested != 0;
}

static int run(const options *o, lcm_t *lcm, pub_state *s, pub_plan *p, planner *pl)
{
    pose_inbox box;
    pace_ctx pc;
    double t0 = now_mono(), period = o->rate > 0 ? 1.0 / o->rate : 0.0, next_pub = t0 + period;
    long rounds = 0, replans = 0;
    int rc;
    memset(&box, 0, sizeof box);
    if (o->replan && lcm_subscribe(lcm, o->pose_channel, on_pose, &box) == NULL) {
        fprintf(stderr, "phf-lcm-pub: cannot subscribe to %s\n", o->pose_channel);
        return EXIT_LCM;
    }
    pc.lcm = lcm;
    pc.subscribed = o->replan;
    s->pace = pub_url_paced(o->url) ? 1000.0 * o->pace : 0.0;
    s->wait = pace_wait;
    s->wait_user = &pc;
    rc = publish_round(lcm, s, p, &rounds);
    while (rc == 0 && !stop_requested) {
        double now = now_mono();
        if (o->count > 0 && rounds >= o->count)
            break;
        if (o->duration > 0 && now - t0 >= o->duration)
            break;
        if (o->replan && o->replans > 0 && replans >= o->replans)
            break;
        if (!o->replan && o->rate <= 0)
            break;
        if (o->replan && box.have) {
            rc = replan(pl, o, &box, p);
            replans++;
            if (rc == 0)
                rc = publish_round(lcm, s, p, &rounds);
            continue;
        }
        if (o->rate > 0 && now >= next_pub) {
            rc = publish_round(lcm, s, p, &rounds);
            next_pub += period;
            if (next_pub < now)
                next_pub = now + period;   /* fell behind (a long replan): no burst */
            continue;
        }
        if (wait_for(lcm, o->replan, o->rate > 0 ? next_pub - now : 0.1) != 0) {
            fprintf(stderr, "phf-lcm-pub: lcm_handle_timeout failed\n");
            rc = EXIT_LCM;
        }
    }
    if (!o->quiet)
        fprintf(stderr, "phf-lcm-pub: %ld publication(s) (seq of %s now %lld), %ld replan(s), %ld pose(s) "
                "received%s\n", rounds, s->formation, (long long)s->seq_formation, replans, box.received,
                box.bad ? ", some undecodable" : "");
    return rc;
}

int main(int argc, char **argv)
{
    options o;
    planner *pl = NULL;
    pub_plan plan;
    pub_state state;
    lcm_t *lcm = NULL;
    char *text = NULL, err[PUB_ERR_MAX];
    size_t len = 0;
    int rc = parse_args(argc, argv, &o);
    const char *path;
    if (rc != 0)
        return rc == 1 ? 0 : rc;
    memset(&plan, 0, sizeof plan);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    path = o.plan ? o.plan : o.scenario;
    if (read_all(path, &text, &len) != 0) {
        fprintf(stderr, "phf-lcm-pub: %s: cannot read: %s\n", path, strerror(errno));
        return EXIT_INPUT;
    }
    if (pub_state_init(&state, o.channel, o.prefix) != 0) {
        rc = input_error("--channel or --prefix too long");
        goto done;
    }
    if (o.plan != NULL) {
        if (pub_plan_from_json(&plan, text, len, err, sizeof err) != 0) {
            fprintf(stderr, "phf-lcm-pub: %s: %s\n", o.plan, err);
            rc = EXIT_INPUT;
            goto done;
        }
    } else {
        phf_status st;
        pl = (planner *)calloc(1, sizeof *pl);
        if (pl == NULL) {
            fprintf(stderr, "phf-lcm-pub: out of memory\n");
            rc = EXIT_LCM;
            goto done;
        }
        rc = setup_planner(pl, &o, text, len);
        if (rc != 0)
            goto done;
        st = phf_plan(&pl->in.sc, &pl->in.settings, &pl->ws, &pl->res[0]);
        if (!is_plan_status(st)) {
            fprintf(stderr, "phf-lcm-pub: %s: the planner rejected the scenario: %s (%s)\n", o.scenario,
                    phf_status_str(st), phf_status_name(st));
            rc = EXIT_INPUT;
            goto done;
        }
        if (pub_plan_from_result(&plan, st, &pl->res[0], &pl->in.sc.formation, o.dt, err, sizeof err) != 0) {
            fprintf(stderr, "phf-lcm-pub: %s: %s\n", o.scenario, err);
            rc = EXIT_INPUT;
            goto done;
        }
        if (st != PHF_OK)
            pl->res[0].n_waypoints = 0;   /* no warm start from a failed plan */
    }
    plan.plan_utime = pub_utime_now();
    plan.plan_id = o.have_plan_id ? (int64_t)o.plan_id : plan.plan_utime;
    describe(&o, &plan, "first");
    lcm = lcm_create(o.url);
    if (lcm == NULL) {
        fprintf(stderr, "phf-lcm-pub: lcm_create(\"%s\") failed\n", o.url);
        rc = EXIT_LCM;
        goto done;
    }
    rc = run(&o, lcm, &state, &plan, pl);
done:
    if (lcm != NULL)
        lcm_destroy(lcm);
    pub_plan_free(&plan);
    free(pl);
    free(text);
    return rc;
}
