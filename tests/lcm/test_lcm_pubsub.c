/*
 * test_lcm_pubsub.c -- phf-lcm-pub's publishing (tools/phf-lcm-pub/lcm_pub.c)
 * over real LCM transports that never leave the process or the disk:
 * memq:// (in-process queue) and file:// (an LCM log, read back with
 * liblcm's lcm_eventlog reader).  Every message is decoded and compared
 * field by field with the plan: the segments' control points and bounds
 * with phf_plan_result, every UAV sample with phf_plan_sample_uav called
 * here, pages reassembled (each page once a round, interleaved across the
 * UAVs, in another order every round), sequence numbers and plan ids as
 * doc/LCM.md promises; the pacing of the messages; the plan-file reader
 * against the phf-plan/1 writer (and its refusals); replanning from a pose
 * with a warm start and a budget.
 */
#include <stdio.h>
#include <time.h>
#include <unistd.h>
#include <lcm/eventlog.h>
#include "check_util.h"
#include "lcm_pub.h"
#include "cli.h"
#include "paper_scenarios.h"

#define RX_MAX 1024
#define DT 0.5   /* s: ~1940 samples per UAV, 16 pages */

typedef struct rx_msg {
    char channel[64];
    int len;
    uint8_t *data;
} rx_msg;

typedef struct rx {
    int n;
    rx_msg m[RX_MAX];
} rx;

static void rx_add(rx *r, const char *channel, const void *data, int len)
{
    rx_msg *m;
    ck_assert_int_lt(r->n, RX_MAX);
    m = &r->m[r->n++];
    snprintf(m->channel, sizeof m->channel, "%s", channel);
    m->len = len;
    m->data = (uint8_t *)malloc((size_t)len);
    ck_assert_ptr_nonnull(m->data);
    memcpy(m->data, data, (size_t)len);
}

static void rx_free(rx *r)
{
    int i;
    for (i = 0; i < r->n; i++)
        free(r->m[i].data);
    r->n = 0;
}

static void on_msg(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    rx_add((rx *)user, channel, rbuf->data, (int)rbuf->data_size);
}

/* Everything received on a memq:// instance: handle until nothing is left
 * (bounded: at most RX_MAX + 1 rounds). */
static void drain(lcm_t *lcm, rx *r)
{
    int i;
    for (i = 0; i <= RX_MAX; i++)
        if (lcm_handle_timeout(lcm, 20) <= 0)
            break;
    ck_assert_int_le(r->n, RX_MAX);
}

/* ---- The truth: a plan and every UAV's samples -------------------------------- */
typedef struct truth {
    phf_scenario sc;
    phf_plan_settings set;
    phf_plan_result res;
    int n[PHF_MAX_SLOTS];
    phf_uav_sample s[PHF_MAX_SLOTS][4096];
} truth;

static truth T;
static phf_plan_workspace WS;

static int collect(void *data, const phf_uav_sample *s)
{
    int slot = *(int *)data;
    ck_assert_int_lt(T.n[slot], 4096);
    T.s[slot][T.n[slot]++] = *s;
    return 0;
}

static void plan_truth(double dt)
{
    int i;
    memset(&T, 0, sizeof T);
    paper_pose_fill[0](&T.sc, &T.set);
    ck_assert_ok(phf_plan(&T.sc, &T.set, &WS, &T.res));
    ck_assert_int_eq(T.res.feasible, 1);
    for (i = 0; i < T.sc.formation.n_slots; i++) {
        int slot = i;
        ck_assert_ok(phf_plan_sample_uav(&T.res, &T.sc.formation, i, dt, collect, &slot));
    }
}

/* Counts of what a receiver saw, for checks across rounds; the pages of
 * the current round (page -> position in the round), and its interleave. */
typedef struct seen {
    int formation, uav[PHF_MAX_SLOTS];
    int64_t next_seq_f, next_seq_u[PHF_MAX_SLOTS];
    int round_uav_msgs;                          /* UAV messages of this round so far */
    int got[PHF_MAX_SLOTS][PHF_UAV_PATH_T_MAX_PAGES];   /* 1 + position, 0: not yet */
    int16_t order[PHF_MAX_SLOTS][PHF_UAV_PATH_T_MAX_PAGES];   /* pages in the order received */
} seen;

/* Decodes and checks one message against the truth; plan_id expected. */
static void check_msg(const rx_msg *m, const phf_plan_result *res, int64_t plan_id, int64_t utime, seen *sn)
{
    const phf_formation *f = &T.sc.formation;
    if (!strcmp(m->channel, PUB_DEFAULT_FORMATION_CHANNEL)) {
        phf_formation_path_t d;
        double len = 0;
        int k, i;
        ck_assert_int_eq(phf_formation_path_t_decode(m->data, 0, m->len, &d), m->len);
        ck_assert_int_le(m->len, PHF_FORMATION_PATH_T_MAX_ENCODED_SIZE);
        ck_assert(d.plan_id == plan_id);
        ck_assert(d.utime == utime);
        ck_assert(d.seq == sn->next_seq_f);      /* no gap, no repeat of a seq */
        sn->next_seq_f++;
        ck_assert_int_eq(d.status, PHF_FORMATION_PATH_T_STATUS_OK);
        ck_assert_int_eq(d.n_segments, res->n_waypoints - 1);
        for (k = 0; k < d.n_segments; k++) {
            for (i = 0; i < 6; i++) {
                ck_assert(!(d.segments[k].x[i] < res->segment[k].p[i].x) && !(d.segments[k].x[i] > res->segment[k].p[i].x));
                ck_assert(!(d.segments[k].y[i] < res->segment[k].p[i].y) && !(d.segments[k].y[i] > res->segment[k].p[i].y));
            }
            ck_assert_close(d.segments[k].length, res->info[k].length, 0);
            ck_assert_close(d.segments[k].max_abs_curvature, res->info[k].max_abs_curvature, 0);
            len += d.segments[k].length;
            if (k > 0) {   /* joins: the same point */
                ck_assert_close(d.segments[k].x[0], d.segments[k - 1].x[5], 0);
                ck_assert_close(d.segments[k].y[0], d.segments[k - 1].y[5], 0);
            }
        }
        ck_assert_close(d.length, len, 1e-12 * len);
        ck_assert_close(d.kappa_max, res->kappa_max, 0);
        ck_assert_close(d.speed, f->speed, 0);
        ck_assert_int_eq(d.n_slots, f->n_slots);
        for (i = 0; i < f->n_slots; i++) {
            ck_assert_close(d.offset_x[i], f->slot[i].x, 0);
            ck_assert_close(d.offset_y[i], f->slot[i].y, 0);
        }
        phf_formation_path_t_decode_cleanup(&d);
        /* The formation message opens a round: the previous one had every page once. */
        if (sn->formation > 0)
            for (i = 0; i < f->n_slots; i++)
                ck_assert_int_eq(sn->uav[i] % ((T.n[i] + PHF_UAV_PATH_T_MAX_SAMPLES - 1)
                                               / PHF_UAV_PATH_T_MAX_SAMPLES), 0);
        memset(sn->got, 0, sizeof sn->got);
        sn->round_uav_msgs = 0;
        sn->formation++;
    } else {
        phf_uav_path_t d;
        int slot = -1, i, n_pages;
        ck_assert_int_eq(sscanf(m->channel, PUB_DEFAULT_UAV_PREFIX "%d", &slot), 1);
        ck_assert(slot >= 0 && slot < f->n_slots);
        ck_assert_int_eq(phf_uav_path_t_decode(m->data, 0, m->len, &d), m->len);
        ck_assert_int_le(m->len, PHF_UAV_PATH_T_MAX_ENCODED_SIZE);
        ck_assert_int_eq(d.slot, slot);
        ck_assert(d.plan_id == plan_id && d.utime == utime);
        ck_assert(d.seq == sn->next_seq_u[slot]);
        sn->next_seq_u[slot]++;
        ck_assert_int_eq(d.n_total, T.n[slot]);
        n_pages = (T.n[slot] + PHF_UAV_PATH_T_MAX_SAMPLES - 1) / PHF_UAV_PATH_T_MAX_SAMPLES;
        ck_assert_int_eq(d.n_pages, n_pages);
        ck_assert(d.page >= 0 && d.page < n_pages);
        ck_assert_int_eq(sn->got[slot][d.page], 0);           /* each page once a round */
        {
            /* Interleaved: the q-th page of a UAV comes q rounds of the UAVs
             * into the round (every UAV here has the same number of pages). */
            int q = sn->uav[slot] % n_pages;
            ck_assert_int_eq(sn->round_uav_msgs / f->n_slots, q);
            sn->order[slot][q] = d.page;
        }
        sn->got[slot][d.page] = 1 + sn->round_uav_msgs++;
        ck_assert_int_eq(d.first, d.page * PHF_UAV_PATH_T_MAX_SAMPLES);
        ck_assert_int_eq(d.n_samples, d.page < n_pages - 1 ? PHF_UAV_PATH_T_MAX_SAMPLES
                                                           : T.n[slot] - d.first);
        ck_assert_close(d.offset[0], f->slot[slot].x, 0);
        ck_assert_close(d.offset[1], f->slot[slot].y, 0);
        ck_assert_close(d.dt, DT, 0);
        for (i = 0; i < d.n_samples; i++) {
            const phf_uav_sample *s = &T.s[slot][d.first + i];
            const phf_uav_sample_t *o = &d.samples[i];
            ck_assert_close(o->t, s->t, 0);
            ck_assert_close(o->x, s->x, 0);
            ck_assert_close(o->y, s->y, 0);
            ck_assert_close(o->heading, s->heading, 0);
            ck_assert_close(o->speed, s->speed, 0);
            ck_assert_close(o->turn_rate, s->turn_rate, 0);
            ck_assert_close(o->curvature, s->curvature, 0);
            /* Kinematics: omega = v kappa (1/km -> 1/m). */
            ck_assert_close(o->turn_rate, o->speed * o->curvature / 1000.0, 1e-9);
        }
        phf_uav_path_t_decode_cleanup(&d);
        sn->uav[slot]++;
    }
}

static void check_round_counts(const seen *sn, int rounds)
{
    int i;
    ck_assert_int_eq(sn->formation, rounds);
    for (i = 0; i < T.sc.formation.n_slots; i++)
        ck_assert_int_eq(sn->uav[i], rounds * ((T.n[i] + PHF_UAV_PATH_T_MAX_SAMPLES - 1) / PHF_UAV_PATH_T_MAX_SAMPLES));
}

static rx RX;

START_TEST(memq_two_rounds_field_by_field)
{
    pub_plan p;
    pub_state st;
    seen sn;
    char err[PUB_ERR_MAX];
    lcm_t *lcm;
    int i, sent, expect;
    plan_truth(DT);
    ck_assert_int_gt(T.n[0], 2 * PHF_UAV_PATH_T_MAX_SAMPLES);   /* really paged */
    ck_assert_int_eq(pub_plan_from_result(&p, PHF_OK, &T.res, &T.sc.formation, DT, err, sizeof err), 0);
    p.plan_id = 4242;
    ck_assert_int_eq(pub_state_init(&st, PUB_DEFAULT_FORMATION_CHANNEL, PUB_DEFAULT_UAV_PREFIX), 0);
    lcm = lcm_create("memq://");
    ck_assert_ptr_nonnull(lcm);
    ck_assert_ptr_nonnull(lcm_subscribe(lcm, "PHF_.*", on_msg, &RX));
    memset(&sn, 0, sizeof sn);
    expect = 1;
    for (i = 0; i < T.sc.formation.n_slots; i++)
        expect += (T.n[i] + PHF_UAV_PATH_T_MAX_SAMPLES - 1) / PHF_UAV_PATH_T_MAX_SAMPLES;
    for (i = 0; i < 3; i++) {   /* a plan and its repeats: same plan_id, seq goes on */
        int j, q, n_pages = (T.n[0] + PHF_UAV_PATH_T_MAX_SAMPLES - 1) / PHF_UAV_PATH_T_MAX_SAMPLES;
        sent = pub_publish(lcm, &st, &p, 1000 + i, err, sizeof err);
        ck_assert_int_eq(sent, expect);
        drain(lcm, &RX);
        ck_assert_int_eq(RX.n, expect);
        for (j = 0; j < RX.n; j++)
            check_msg(&RX.m[j], &T.res, 4242, 1000 + i, &sn);
        /* The first UAV turns per round; each UAV's pages in turn from the round's start page. */
        {
            char ch[32];
            snprintf(ch, sizeof ch, PUB_DEFAULT_UAV_PREFIX "%d", i % T.sc.formation.n_slots);
            ck_assert_str_eq(RX.m[1].channel, ch);
        }
        for (j = 0; j < T.sc.formation.n_slots; j++)
            for (q = 0; q < n_pages; q++)
                ck_assert_int_eq(sn.order[j][q], (pub_page_start((uint64_t)i, n_pages) + q) % n_pages);
        if (i > 0)
            ck_assert_int_ne(sn.order[0][0], 0);     /* rounds 1, 2 start elsewhere (pages 9, 3 of 16) */
        rx_free(&RX);
    }
    check_round_counts(&sn, 3);
    lcm_destroy(lcm);
    pub_plan_free(&p);
}
END_TEST

START_TEST(file_log_read_back_with_eventlog)
{
    char dir[] = "/tmp/phf-lcm-test-XXXXXX", url[128], path[96];
    pub_plan p;
    pub_state st;
    seen sn;
    char err[PUB_ERR_MAX];
    lcm_t *lcm;
    lcm_eventlog_t *log;
    lcm_eventlog_event_t *ev;
    int64_t evnum = 0;
    int i;
    plan_truth(DT);
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/plan.lcmlog", dir);
    snprintf(url, sizeof url, "file://%s?mode=w", path);
    ck_assert_int_eq(pub_plan_from_result(&p, PHF_OK, &T.res, &T.sc.formation, DT, err, sizeof err), 0);
    p.plan_id = -17;
    ck_assert_int_eq(pub_state_init(&st, PUB_DEFAULT_FORMATION_CHANNEL, PUB_DEFAULT_UAV_PREFIX), 0);
    lcm = lcm_create(url);
    ck_assert_ptr_nonnull(lcm);
    for (i = 0; i < 3; i++)
        ck_assert_int_gt(pub_publish(lcm, &st, &p, 77, err, sizeof err), 0);
    lcm_destroy(lcm);
    pub_plan_free(&p);

    log = lcm_eventlog_create(path, "r");
    ck_assert_ptr_nonnull(log);
    memset(&sn, 0, sizeof sn);
    for (i = 0; i < RX_MAX && (ev = lcm_eventlog_read_next_event(log)) != NULL; i++) {
        rx_msg m;
        ck_assert(ev->eventnum == evnum);        /* the log's own numbering: nothing dropped */
        evnum++;
        snprintf(m.channel, sizeof m.channel, "%.*s", (int)ev->channellen, ev->channel);
        m.len = ev->datalen;
        m.data = (uint8_t *)ev->data;
        check_msg(&m, &T.res, -17, 77, &sn);
        lcm_eventlog_free_event(ev);
    }
    lcm_eventlog_destroy(log);
    check_round_counts(&sn, 3);
    unlink(path);
    rmdir(dir);
}
END_TEST

START_TEST(no_path_and_bounds_refused)
{
    pub_plan p;
    pub_state st;
    char err[PUB_ERR_MAX];
    lcm_t *lcm;
    phf_uav_path_t d;
    int i;
    plan_truth(DT);
    /* A planner failure: a plan without segments, one empty page per UAV. */
    ck_assert_int_eq(pub_plan_from_result(&p, PHF_E_BLOCKED, NULL, &T.sc.formation, DT, err, sizeof err), 0);
    ck_assert_int_eq(p.status, PHF_FORMATION_PATH_T_STATUS_NO_PATH);
    ck_assert_int_eq(p.n_segments, 0);
    ck_assert_int_eq(pub_state_init(&st, "F", "U"), 0);
    lcm = lcm_create("memq://");
    ck_assert_ptr_nonnull(lcm);
    ck_assert_ptr_nonnull(lcm_subscribe(lcm, ".*", on_msg, &RX));
    ck_assert_int_eq(pub_publish(lcm, &st, &p, 5, err, sizeof err), 1 + T.sc.formation.n_slots);
    drain(lcm, &RX);
    ck_assert_int_eq(RX.n, 1 + T.sc.formation.n_slots);
    ck_assert_str_eq(RX.m[0].channel, "F");
    ck_assert_str_eq(RX.m[1].channel, "U0");
    ck_assert_int_eq(phf_uav_path_t_decode(RX.m[1].data, 0, RX.m[1].len, &d), RX.m[1].len);
    ck_assert(d.n_samples == 0 && d.n_total == 0 && d.n_pages == 1 && d.page == 0);
    ck_assert_int_eq(d.status, PHF_FORMATION_PATH_T_STATUS_NO_PATH);
    phf_uav_path_t_decode_cleanup(&d);
    rx_free(&RX);
    /* Over the wire bounds: refused before anything is published. */
    p.n_segments = PHF_FORMATION_PATH_T_MAX_SEGMENTS + 1;
    ck_assert_int_eq(pub_publish(lcm, &st, &p, 6, err, sizeof err), -1);
    drain(lcm, &RX);
    ck_assert_int_eq(RX.n, 0);
    pub_plan_free(&p);
    /* A sample step so small that a UAV path needs more than MAX_PAGES pages. */
    ck_assert_int_eq(pub_plan_from_result(&p, PHF_OK, &T.res, &T.sc.formation, 0.001, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "samples"));
    for (i = 0; i < PUB_MAX_SLOTS; i++)
        ck_assert_ptr_null(p.track[i].s);
    /* Channel names that do not fit. */
    {
        char longname[PUB_CHANNEL_MAX + 8];
        memset(longname, 'A', sizeof longname - 1);
        longname[sizeof longname - 1] = '\0';
        ck_assert_int_eq(pub_state_init(&st, longname, "U"), -1);
    }
    lcm_destroy(lcm);
}
END_TEST

/* The plan-file path: phf-plan's writer, this tool's reader. */
START_TEST(plan_file_reader_matches_result)
{
    static cli_scenario in;
    cli_track tracks[PHF_MAX_SLOTS];
    cli_output o;
    pub_plan a, b;
    char err[PUB_ERR_MAX], *text = NULL;
    size_t len = 0;
    FILE *f;
    int i, k, j;
    plan_truth(1.0);
    memset(&in, 0, sizeof in);
    snprintf(in.name, sizeof in.name, "%s", "pose1");
    in.sc = T.sc;
    in.settings = T.set;
    memset(tracks, 0, sizeof tracks);
    ck_assert_int_eq(cli_sample_tracks(&T.res, &T.sc.formation, 1.0, tracks, err, sizeof err), 0);
    memset(&o, 0, sizeof o);
    o.in = &in;
    o.r = &T.res;
    o.tracks = tracks;
    o.feasible = 1;
    o.kappa_max = T.res.kappa_max;
    o.optimizer = "mhpsga";
    o.dt = 1.0;
    f = open_memstream(&text, &len);
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(cli_write_plan(f, &o), 0);
    fclose(f);
    cli_free_tracks(tracks, PHF_MAX_SLOTS);

    ck_assert_int_eq(pub_plan_from_result(&a, PHF_OK, &T.res, &T.sc.formation, 1.0, err, sizeof err), 0);
    ck_assert_msg(pub_plan_from_json(&b, text, len, err, sizeof err) == 0, "%s", err);
    ck_assert_int_eq(b.status, a.status);
    ck_assert_close(b.kappa_max, a.kappa_max, 0);
    ck_assert_int_eq(b.n_segments, a.n_segments);
    for (k = 0; k < a.n_segments; k++)
        for (i = 0; i < 6; i++) {     /* %.17g: the same doubles */
            ck_assert_close(b.seg[k].x[i], a.seg[k].x[i], 0);
            ck_assert_close(b.seg[k].y[i], a.seg[k].y[i], 0);
        }
    ck_assert_close(b.length, a.length, 0);
    ck_assert_close(b.speed, a.speed, 1e-9 * a.speed);   /* V_f = L / t_goal */
    ck_assert_close(b.dt, 1.0, 1e-12);
    ck_assert_int_eq(b.n_slots, a.n_slots);
    for (i = 0; i < a.n_slots; i++) {
        ck_assert_close(b.off_x[i], a.off_x[i], 0);
        ck_assert_int_eq(b.track[i].n, a.track[i].n);
        for (j = 0; j < a.track[i].n; j++) {
            const phf_uav_sample_t *sa = &a.track[i].s[j], *sb = &b.track[i].s[j];
            ck_assert_close(sb->t, sa->t, 0);
            ck_assert_close(sb->x, sa->x, 0);
            ck_assert_close(sb->heading, sa->heading, 0);
            ck_assert_close(sb->turn_rate, sa->turn_rate, 0);
            /* Curvature: the planner's exact one vs omega / v from the file. */
            ck_assert_close(sb->curvature, sa->curvature, 1e-9 * (1 + fabs(sa->curvature)));
        }
    }
    pub_plan_free(&a);
    pub_plan_free(&b);
    /* A broken plan file names the JSON path. */
    {
        char *bad = strstr(text, "\"bezier\": [[");
        ck_assert_ptr_nonnull(bad);
        bad[12] = '[';                 /* [[12, 10] -> [[[], 10]: a point that is not two numbers */
        bad[13] = ']';
        ck_assert_int_eq(pub_plan_from_json(&b, text, len, err, sizeof err), -1);
        ck_assert_msg(strstr(err, "segments[0].bezier") != NULL, "%s", err);
    }
    ck_assert_int_eq(pub_plan_from_json(&b, "{\"format\": \"phf-scenario/1\"}", 28, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "format"));
    free(text);
}
END_TEST

START_TEST(replan_from_pose_new_plan_id_on_the_wire)
{
    static phf_plan_result next;
    phf_formation_pose_t pose;
    pub_plan p0, p1;
    pub_state st;
    char err[PUB_ERR_MAX];
    lcm_t *lcm;
    const long budget = 600;
    int j, n_seg, formation_msgs = 0;
    int64_t last_id = 0;
    plan_truth(DT);
    /* The formation is at the first interior waypoint, on the plan. */
    memset(&pose, 0, sizeof pose);
    pose.x = T.res.waypoint[1].x;
    pose.y = T.res.waypoint[1].y;
    pose.heading = T.res.waypoint[1].heading;
    ck_assert_ok(pub_replan(&T.sc, &T.set, &T.res, &pose, budget, &WS, &next));
    ck_assert_int_le(next.evaluations, 2 * budget);   /* the budget holds for both stages */
    n_seg = next.n_waypoints - 1;
    ck_assert_int_ge(n_seg, 1);
    ck_assert_close(next.segment[0].p[0].x, pose.x, 1e-12);
    ck_assert_close(next.segment[0].p[0].y, pose.y, 1e-12);
    ck_assert_close(next.segment[n_seg - 1].p[5].x, T.sc.goal.x, 1e-12);
    ck_assert_close(next.segment[n_seg - 1].p[5].y, T.sc.goal.y, 1e-12);
    /* The start tangent points along the pose's heading. */
    ck_assert_close(atan2(next.segment[0].p[1].y - pose.y, next.segment[0].p[1].x - pose.x), pose.heading, 1e-9);
    /* Non-finite poses and aliasing are refused. */
    pose.x = NAN;
    ck_assert_status(pub_replan(&T.sc, &T.set, &T.res, &pose, budget, &WS, &next), PHF_E_NONFINITE);
    pose.x = T.res.waypoint[1].x;
    ck_assert_status(pub_replan(&T.sc, &T.set, &T.res, &pose, budget, &WS, &T.res), PHF_E_BAD_ARG);

    /* On the wire: plan 100, then plan 101 on the same channels. */
    ck_assert_int_eq(pub_plan_from_result(&p0, PHF_OK, &T.res, &T.sc.formation, DT, err, sizeof err), 0);
    ck_assert_int_eq(pub_plan_from_result(&p1, PHF_OK, &next, &T.sc.formation, DT, err, sizeof err), 0);
    p0.plan_id = 100;
    p1.plan_id = 101;
    ck_assert_int_eq(pub_state_init(&st, PUB_DEFAULT_FORMATION_CHANNEL, PUB_DEFAULT_UAV_PREFIX), 0);
    lcm = lcm_create("memq://");
    ck_assert_ptr_nonnull(lcm);
    ck_assert_ptr_nonnull(lcm_subscribe(lcm, "PHF_.*", on_msg, &RX));
    ck_assert_int_gt(pub_publish(lcm, &st, &p0, 1, err, sizeof err), 0);
    ck_assert_int_gt(pub_publish(lcm, &st, &p0, 2, err, sizeof err), 0);
    ck_assert_int_gt(pub_publish(lcm, &st, &p1, 3, err, sizeof err), 0);
    drain(lcm, &RX);
    for (j = 0; j < RX.n; j++) {
        phf_formation_path_t d;
        if (strcmp(RX.m[j].channel, PUB_DEFAULT_FORMATION_CHANNEL) != 0) {
            /* A new plan's first round goes out in page order, UAV 0 first
             * (the start of the new path is what the formation needs first);
             * its predecessor's repeat did not. */
            if (j > 0 && !strcmp(RX.m[j - 1].channel, PUB_DEFAULT_FORMATION_CHANNEL)) {
                phf_uav_path_t u;
                ck_assert_int_eq(phf_uav_path_t_decode(RX.m[j].data, 0, RX.m[j].len, &u), RX.m[j].len);
                ck_assert_int_eq(u.slot, formation_msgs == 2 ? 1 : 0);
                if (formation_msgs == 2)
                    ck_assert_int_ne(u.page, 0);
                else
                    ck_assert_int_eq(u.page, 0);
                phf_uav_path_t_decode_cleanup(&u);
            }
            continue;
        }
        ck_assert_int_eq(phf_formation_path_t_decode(RX.m[j].data, 0, RX.m[j].len, &d), RX.m[j].len);
        ck_assert(d.seq == formation_msgs);                     /* seq runs on across plans */
        ck_assert(d.plan_id == (formation_msgs < 2 ? 100 : 101));   /* repeat, then new plan */
        if (formation_msgs == 2) {
            ck_assert_int_eq(d.n_segments, n_seg);
            ck_assert_close(d.segments[0].x[0], next.segment[0].p[0].x, 0);
        }
        last_id = d.plan_id;
        formation_msgs++;
        phf_formation_path_t_decode_cleanup(&d);
    }
    ck_assert_int_eq(formation_msgs, 3);
    ck_assert(last_id == 101);
    rx_free(&RX);
    lcm_destroy(lcm);
    pub_plan_free(&p0);
    pub_plan_free(&p1);
}
END_TEST

/* The page order: a rotation of the pages, the identity in round 0, and
 * whatever contiguous run of a round's positions is lost in every round
 * (the tail of a burst that overflows a buffer, its head while a receiver
 * is busy), every page has arrived after 3 rounds when the run is at most
 * half of the pages, after 5 when at most three quarters (doc/LCM.md).
 * Exhaustive over 1 .. MAX_PAGES pages and every such run. */
static int rounds_to_get_every_page(int n, int a, int w, int max_rounds)
{
    static int16_t order[PHF_UAV_PATH_T_MAX_PAGES];
    int got[PHF_UAV_PATH_T_MAX_PAGES], left = n, r, q;
    memset(got, 0, sizeof got);
    for (r = 0; r < max_rounds; r++) {
        pub_page_order((uint64_t)r, n, order);
        for (q = 0; q < n; q++)
            if ((q < a || q >= a + w) && !got[order[q]]) {
                got[order[q]] = 1;
                left--;
            }
        if (left == 0)
            return r + 1;
    }
    return max_rounds + 1;
}

START_TEST(page_order_gets_every_page_through_a_systematic_loss)
{
    static int16_t order[PHF_UAV_PATH_T_MAX_PAGES];
    int n, a, r, q, worst2 = 0, worst34 = 0;
    for (n = 1; n <= PHF_UAV_PATH_T_MAX_PAGES; n++) {
        for (r = 0; r < 20; r++) {   /* a permutation: every page once */
            int seen_page[PHF_UAV_PATH_T_MAX_PAGES];
            memset(seen_page, 0, sizeof seen_page);
            pub_page_order((uint64_t)r, n, order);
            for (q = 0; q < n; q++) {
                ck_assert(order[q] >= 0 && order[q] < n && !seen_page[order[q]]);
                seen_page[order[q]] = 1;
                if (r == 0)
                    ck_assert_int_eq(order[q], q);
            }
        }
        for (a = 0; a + n / 2 <= n; a++) {
            int k = rounds_to_get_every_page(n, a, n / 2, 10);
            if (k > worst2)
                worst2 = k;
        }
        for (a = 0; a + 3 * n / 4 <= n; a++) {
            int k = rounds_to_get_every_page(n, a, 3 * n / 4, 10);
            if (k > worst34)
                worst34 = k;
        }
    }
    ck_assert_int_eq(worst2, 3);
    ck_assert_int_eq(worst34, 5);
    /* The natural order (the old publisher's, every round) never gets the run's pages. */
    ck_assert_int_eq(pub_page_start(0, 16), 0);
    ck_assert_int_ne(pub_page_start(1, 16), 0);
}
END_TEST

/* Pacing: with pace P bytes/s a round of B bytes takes (B - last message) / P
 * at least; a signal (the wait function's nonzero) stops it part way;
 * file:// and memq:// are never paced by the tool. */
static int waits;
static int stop_at_once(void *user, double seconds)
{
    (void)user;
    (void)seconds;
    waits++;
    return 1;
}

START_TEST(pacing_spaces_the_messages_and_stops_on_a_signal)
{
    pub_plan p;
    pub_state st;
    char err[PUB_ERR_MAX];
    lcm_t *lcm;
    struct timespec t0, t1;
    double elapsed, bytes = 0, last = 0, need;
    int i, sent;
    plan_truth(DT);
    ck_assert_int_eq(pub_plan_from_result(&p, PHF_OK, &T.res, &T.sc.formation, DT, err, sizeof err), 0);
    ck_assert_int_eq(pub_state_init(&st, PUB_DEFAULT_FORMATION_CHANNEL, PUB_DEFAULT_UAV_PREFIX), 0);
    ck_assert(st.pace == 0);                         /* unpaced unless asked */
    st.pace = 2e6;                                   /* 2 MB/s: ~350 kB take ~0.17 s */
    lcm = lcm_create("memq://");
    ck_assert_ptr_nonnull(lcm);
    ck_assert_ptr_nonnull(lcm_subscribe(lcm, "PHF_.*", on_msg, &RX));
    clock_gettime(CLOCK_MONOTONIC, &t0);
    sent = pub_publish(lcm, &st, &p, 1, err, sizeof err);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    ck_assert_int_gt(sent, 40);
    drain(lcm, &RX);
    ck_assert_int_eq(RX.n, sent);
    for (i = 0; i < RX.n; i++)
        bytes += RX.m[i].len;
    last = RX.m[RX.n - 1].len;
    need = (bytes - last) / st.pace;
    elapsed = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    ck_assert_msg(elapsed >= need - 1e-3 && elapsed < need + 0.5, "%g s for %g bytes at %g B/s", elapsed, bytes,
                  st.pace);
    rx_free(&RX);
    /* At 1 byte/s the second message must wait: a wait function that asks
     * to stop lets the formation message alone go; unpaced, the next round
     * goes out whole. */
    st.pace = 1.0;
    st.wait = stop_at_once;
    waits = 0;
    ck_assert_int_eq(pub_publish(lcm, &st, &p, 2, err, sizeof err), PUB_INTERRUPTED);
    drain(lcm, &RX);
    ck_assert_int_eq(waits, 1);
    ck_assert_int_eq(RX.n, 1);
    ck_assert_str_eq(RX.m[0].channel, PUB_DEFAULT_FORMATION_CHANNEL);
    rx_free(&RX);
    st.pace = 0;
    ck_assert_int_eq(pub_publish(lcm, &st, &p, 3, err, sizeof err), sent);
    drain(lcm, &RX);
    ck_assert_int_eq(RX.n, sent);
    rx_free(&RX);
    ck_assert(!pub_url_paced("file:///tmp/x.lcmlog?mode=w") && !pub_url_paced("memq://"));
    ck_assert(pub_url_paced("udpm://239.255.76.67:7667?ttl=0") && pub_url_paced("tcpq://127.0.0.1:7700"));
    lcm_destroy(lcm);
    pub_plan_free(&p);
}
END_TEST

/* Every bound is checked before anything is published (UAV 0's pages used
 * to go out before UAV 1's path was found over MAX_PAGES). */
START_TEST(bounds_checked_before_anything_is_published)
{
    pub_plan p;
    pub_state st;
    char err[PUB_ERR_MAX];
    lcm_t *lcm;
    int n1;
    plan_truth(DT);
    ck_assert_int_eq(pub_plan_from_result(&p, PHF_OK, &T.res, &T.sc.formation, DT, err, sizeof err), 0);
    ck_assert_int_eq(pub_state_init(&st, PUB_DEFAULT_FORMATION_CHANNEL, PUB_DEFAULT_UAV_PREFIX), 0);
    lcm = lcm_create("memq://");
    ck_assert_ptr_nonnull(lcm);
    ck_assert_ptr_nonnull(lcm_subscribe(lcm, "PHF_.*", on_msg, &RX));
    n1 = p.track[1].n;
    p.track[1].n = PUB_MAX_TOTAL_SAMPLES + 1;        /* only the count: nothing reads the samples */
    ck_assert_int_eq(pub_publish(lcm, &st, &p, 1, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "MAX_PAGES"));
    drain(lcm, &RX);
    ck_assert_int_eq(RX.n, 0);
    ck_assert(st.seq_formation == 0 && st.seq_uav[0] == 0);
    p.track[1].n = n1;
    lcm_destroy(lcm);
    pub_plan_free(&p);
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("lcm_pubsub");
    TCase *tc = tcase_create("memq_file");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, memq_two_rounds_field_by_field);
    tcase_add_test(tc, file_log_read_back_with_eventlog);
    tcase_add_test(tc, no_path_and_bounds_refused);
    tcase_add_test(tc, plan_file_reader_matches_result);
    tcase_add_test(tc, replan_from_pose_new_plan_id_on_the_wire);
    tcase_add_test(tc, page_order_gets_every_page_through_a_systematic_loss);
    tcase_add_test(tc, pacing_spaces_the_messages_and_stops_on_a_signal);
    tcase_add_test(tc, bounds_checked_before_anything_is_published);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
