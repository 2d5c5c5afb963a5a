/*
 * lcm_pub.c -- plans into LCM messages and onto LCM channels (phf-lcm-pub).
 *
 * Messages are encoded with the lcm-gen generated _encode functions into
 * buffers of the documented maximum size (PHF_*_MAX_ENCODED_SIZE), exactly
 * as a firmware would, and handed to lcm_publish().
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cJSON.h>
#include "lcm_pub.h"

static int fail(char *err, size_t cap, const char *what)
{
    snprintf(err, cap, "%s", what);
    return -1;
}

void pub_plan_free(pub_plan *p)
{
    int i;
    for (i = 0; i < PUB_MAX_SLOTS; i++) {
        free(p->track[i].s);
        p->track[i].s = NULL;
        p->track[i].n = p->track[i].cap = 0;
    }
}

/* Room for one more sample; 0, or -1 (out of memory or over the wire bound). */
static int track_grow(pub_track *t)
{
    phf_uav_sample_t *ns;
    int cap;
    if (t->n < t->cap)
        return 0;
    if (t->n >= PUB_MAX_TOTAL_SAMPLES)
        return -1;
    cap = t->cap ? 2 * t->cap : 256;
    if (cap > PUB_MAX_TOTAL_SAMPLES)
        cap = PUB_MAX_TOTAL_SAMPLES;
    ns = (phf_uav_sample_t *)realloc(t->s, (size_t)cap * sizeof *ns);
    if (ns == NULL)
        return -1;
    t->s = ns;
    t->cap = cap;
    return 0;
}

/* ---- From a phf_plan() result --------------------------------------------- */
static int on_sample(void *data, const phf_uav_sample *s)
{
    pub_track *t = (pub_track *)data;
    phf_uav_sample_t *o;
    if (track_grow(t) != 0)
        return 1;
    o = &t->s[t->n++];
    o->t = (double)s->t;
    o->x = (double)s->x;
    o->y = (double)s->y;
    o->heading = (double)s->heading;
    o->speed = (double)s->speed;
    o->turn_rate = (double)s->turn_rate;
    o->curvature = (double)s->curvature;
    return 0;
}

int pub_plan_from_result(pub_plan *p, phf_status st, const phf_plan_result *r, const phf_formation *f,
                         double dt, char *err, size_t errcap)
{
    int i, k;
    memset(p, 0, sizeof *p);
    if (f->n_slots < 1 || f->n_slots > PUB_MAX_SLOTS) {
        snprintf(err, errcap, "%d slots: the LCM messages carry 1 .. %d", f->n_slots, PUB_MAX_SLOTS);
        return -1;
    }
    p->n_slots = f->n_slots;
    for (i = 0; i < f->n_slots; i++) {
        p->off_x[i] = (double)f->slot[i].x;
        p->off_y[i] = (double)f->slot[i].y;
    }
    p->speed = (double)f->speed;
    p->dt = dt;
    p->status = PHF_FORMATION_PATH_T_STATUS_NO_PATH;
    if (st != PHF_OK || r == NULL || r->n_waypoints < 2) {
        if (st == PHF_OK && r != NULL)
            p->kappa_max = (double)r->kappa_max;
        return 0;
    }
    p->status = r->feasible ? PHF_FORMATION_PATH_T_STATUS_OK : PHF_FORMATION_PATH_T_STATUS_INFEASIBLE;
    p->kappa_max = (double)r->kappa_max;
    p->n_segments = r->n_segments;
    if (p->n_segments > PHF_FORMATION_PATH_T_MAX_SEGMENTS) {
        snprintf(err, errcap, "%d segments: formation_path_t carries at most %d", p->n_segments,
                 PHF_FORMATION_PATH_T_MAX_SEGMENTS);
        return -1;
    }
    for (k = 0; k < p->n_segments; k++) {
        for (i = 0; i < 6; i++) {
            p->seg[k].x[i] = (double)r->segment[k].p[i].x;
            p->seg[k].y[i] = (double)r->segment[k].p[i].y;
        }
        p->seg[k].length = (double)r->info[k].length;
        p->seg[k].max_abs_curvature = (double)r->info[k].max_abs_curvature;
        p->length += p->seg[k].length;
    }
    for (i = 0; i < f->n_slots; i++) {
        phf_status sst = phf_plan_sample_uav(r, f, i, (phf_real)dt, on_sample, &p->track[i]);
        if (sst != PHF_OK || p->track[i].n >= PUB_MAX_TOTAL_SAMPLES) {
            if (sst != PHF_OK)
                snprintf(err, errcap, "phf_plan_sample_uav(slot %d): %s", i, phf_status_str(sst));
            else
                snprintf(err, errcap, "UAV %d: more than %d samples (out of memory, or dt %g s too small "
                         "for the wire bound MAX_SAMPLES x MAX_PAGES)", i, PUB_MAX_TOTAL_SAMPLES - 1, dt);
            pub_plan_free(p);
            return -1;
        }
    }
    return 0;
}

/* ---- From a phf-plan/1 file ------------------------------------------------- */
typedef struct jreader {
    char *err;
    size_t cap;
} jreader;

static int jfail(jreader *rd, const char *path, const char *what)
{
    snprintf(rd->err, rd->cap, "%s: %s", path, what);
    return -1;
}

static const cJSON *jget(jreader *rd, const cJSON *obj, const char *key, const char *path)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (it == NULL) {
        char p[64];
        snprintf(p, sizeof p, "%s%s%s", path, path[0] ? "." : "", key);
        jfail(rd, p, "missing");
    }
    return it;
}

static int jnum(jreader *rd, const cJSON *it, const char *path, double *out)
{
    if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble))
        return jfail(rd, path, "must be a finite number");
    *out = it->valuedouble;
    return 0;
}

/* An array of exactly n finite numbers. */
static int jnums(jreader *rd, const cJSON *it, const char *path, int n, double *out)
{
    int i = 0;
    const cJSON *e;
    if (!cJSON_IsArray(it) || cJSON_GetArraySize(it) != n) {
        char what[48];
        snprintf(what, sizeof what, "must be an array of %d numbers", n);
        return jfail(rd, path, what);
    }
    cJSON_ArrayForEach(e, it) {
        if (jnum(rd, e, path, &out[i++]) != 0)
            return -1;
    }
    return 0;
}

static int read_segments(jreader *rd, const cJSON *arr, pub_plan *p)
{
    const cJSON *s;
    char path[64];
    int k = 0;
    if (!cJSON_IsArray(arr))
        return jfail(rd, "segments", "must be an array");
    if (cJSON_GetArraySize(arr) > PHF_FORMATION_PATH_T_MAX_SEGMENTS)
        return jfail(rd, "segments", "more segments than formation_path_t.MAX_SEGMENTS");
    cJSON_ArrayForEach(s, arr) {
        const cJSON *bz, *pt;
        int i = 0;
        snprintf(path, sizeof path, "segments[%d].bezier", k);
        bz = jget(rd, s, "bezier", "");
        if (bz == NULL)
            return jfail(rd, path, "missing");
        if (!cJSON_IsArray(bz) || cJSON_GetArraySize(bz) != 6)
            return jfail(rd, path, "must hold 6 control points");
        cJSON_ArrayForEach(pt, bz) {
            double xy[2];
            if (jnums(rd, pt, path, 2, xy) != 0)
                return -1;
            p->seg[k].x[i] = xy[0];
            p->seg[k].y[i] = xy[1];
            i++;
        }
        snprintf(path, sizeof path, "segments[%d].length", k);
        if (jnum(rd, cJSON_GetObjectItemCaseSensitive(s, "length"), path, &p->seg[k].length) != 0)
            return -1;
        snprintf(path, sizeof path, "segments[%d].max_abs_curvature", k);
        if (jnum(rd, cJSON_GetObjectItemCaseSensitive(s, "max_abs_curvature"), path,
                 &p->seg[k].max_abs_curvature) != 0)
            return -1;
        p->length += p->seg[k].length;
        k++;
    }
    p->n_segments = k;
    return 0;
}

static int read_uavs(jreader *rd, const cJSON *arr, pub_plan *p)
{
    const cJSON *u;
    char path[64];
    int k = 0;
    if (!cJSON_IsArray(arr) || cJSON_GetArraySize(arr) < 1 || cJSON_GetArraySize(arr) > PUB_MAX_SLOTS)
        return jfail(rd, "uavs", "must be an array of 1 .. formation_path_t.MAX_SLOTS UAVs");
    cJSON_ArrayForEach(u, arr) {
        const cJSON *sl = cJSON_GetObjectItemCaseSensitive(u, "slot");
        const cJSON *samples = cJSON_GetObjectItemCaseSensitive(u, "samples"), *e;
        double off[2];
        pub_track *t = &p->track[k];
        snprintf(path, sizeof path, "uavs[%d].slot", k);
        if (!cJSON_IsNumber(sl) || !(sl->valuedouble > k - 0.5 && sl->valuedouble < k + 0.5))
            return jfail(rd, path, "must be the UAV's index in uavs");
        snprintf(path, sizeof path, "uavs[%d].offset", k);
        if (jnums(rd, cJSON_GetObjectItemCaseSensitive(u, "offset"), path, 2, off) != 0)
            return -1;
        p->off_x[k] = off[0];
        p->off_y[k] = off[1];
        snprintf(path, sizeof path, "uavs[%d].samples", k);
        if (!cJSON_IsArray(samples))
            return jfail(rd, path, "must be an array");
        cJSON_ArrayForEach(e, samples) {
            double v[6];
            phf_uav_sample_t *o;
            if (jnums(rd, e, path, 6, v) != 0)
                return -1;
            if (!(v[4] > 0))
                return jfail(rd, path, "a sample's speed must be > 0");
            if (track_grow(t) != 0)
                return jfail(rd, path, "too many samples (out of memory or over MAX_SAMPLES x MAX_PAGES)");
            o = &t->s[t->n++];
            o->t = v[0];
            o->x = v[1];
            o->y = v[2];
            o->heading = v[3];
            o->speed = v[4];
            o->turn_rate = v[5];
            o->curvature = 1000.0 * v[5] / v[4];   /* (rad/s) / (m/s) = 1/m -> 1/km */
        }
        k++;
    }
    p->n_slots = k;
    return 0;
}

/* What phf-plan writes and the messages need: with a path, every UAV's
 * samples from start to goal (at least 2), all UAVs at the same times
 * t = 1000 s / V_f from t = 0 on, increasing (dt and V_f are read off UAV
 * 0); without a path (no segments), no samples.  An "ok" plan in which a
 * UAV had no samples was published as it was (found by a new user with
 * an edited file): now refused. */
static int check_tracks(jreader *rd, const pub_plan *p)
{
    const pub_track *t0 = &p->track[0];
    char path[64], what[160];
    int i, k;
    for (i = 0; i < p->n_slots; i++) {
        const pub_track *t = &p->track[i];
        snprintf(path, sizeof path, "uavs[%d].samples", i);
        if (p->n_segments == 0) {
            if (t->n != 0)
                return jfail(rd, path, "samples, but no segments (a plan without a path has no samples)");
            continue;
        }
        if (t->n < 2) {
            snprintf(what, sizeof what, "%d sample(s), but the plan has %d segment(s): every UAV needs its "
                     "samples from start to goal (at least 2; phf-plan writes them all)", t->n, p->n_segments);
            return jfail(rd, path, what);
        }
        if (t->n != t0->n) {
            snprintf(what, sizeof what, "%d samples, uavs[0] has %d (every UAV is sampled at the same times)",
                     t->n, t0->n);
            return jfail(rd, path, what);
        }
        if (t->s[0].t != 0.0)
            return jfail(rd, path, "the first sample's t must be 0 (the start)");
        for (k = 1; k < t->n; k++) {
            double a = t->s[k].t, b = t0->s[k].t;
            if (!(a > t->s[k - 1].t)) {
                snprintf(what, sizeof what, "t must increase (sample %d)", k);
                return jfail(rd, path, what);
            }
            if (fabs(a - b) > 1e-9 * fabs(b)) {
                snprintf(what, sizeof what, "sample %d at t = %.17g, uavs[0]'s at %.17g (every UAV is sampled "
                         "at the same times)", k, a, b);
                return jfail(rd, path, what);
            }
        }
    }
    return 0;
}

int pub_plan_from_json(pub_plan *p, const char *text, size_t len, char *err, size_t errcap)
{
    jreader rd;
    cJSON *doc;
    const cJSON *it;
    const pub_track *t0;
    int rc = -1;
    memset(p, 0, sizeof *p);
    rd.err = err;
    rd.cap = errcap;
    doc = cJSON_ParseWithLength(text, len);
    if (doc == NULL)
        return fail(err, errcap, "not a JSON document");
    it = jget(&rd, doc, "format", "");
    if (it == NULL)
        goto done;
    if (!cJSON_IsString(it) || strcmp(it->valuestring, "phf-plan/1") != 0) {
        jfail(&rd, "format", "must be \"phf-plan/1\"");
        goto done;
    }
    it = jget(&rd, doc, "status", "");
    if (it == NULL)
        goto done;
    if (!cJSON_IsString(it) || (strcmp(it->valuestring, "ok") && strcmp(it->valuestring, "infeasible"))) {
        jfail(&rd, "status", "must be \"ok\" or \"infeasible\"");
        goto done;
    }
    p->status = strcmp(it->valuestring, "ok") ? PHF_FORMATION_PATH_T_STATUS_INFEASIBLE : PHF_FORMATION_PATH_T_STATUS_OK;
    if ((it = jget(&rd, doc, "kappa_max", "")) == NULL || jnum(&rd, it, "kappa_max", &p->kappa_max) != 0)
        goto done;
    if ((it = jget(&rd, doc, "segments", "")) == NULL || read_segments(&rd, it, p) != 0)
        goto done;
    if ((it = jget(&rd, doc, "uavs", "")) == NULL || read_uavs(&rd, it, p) != 0)
        goto done;
    if (p->n_segments == 0)
        p->status = PHF_FORMATION_PATH_T_STATUS_NO_PATH;
    if (check_tracks(&rd, p) != 0)
        goto done;
    t0 = &p->track[0];
    if (t0->n >= 2)
        p->dt = t0->s[1].t - t0->s[0].t;
    if (t0->n >= 1 && t0->s[t0->n - 1].t > 0)
        p->speed = 1000.0 * p->length / t0->s[t0->n - 1].t;   /* t = s / V_f at the goal */
    rc = 0;
done:
    cJSON_Delete(doc);
    if (rc != 0)
        pub_plan_free(p);
    return rc;
}

/* ---- Messages ----------------------------------------------------------------- */
int pub_state_init(pub_state *s, const char *formation, const char *prefix)
{
    int i;
    memset(s, 0, sizeof *s);
    if (strlen(formation) >= PUB_CHANNEL_MAX || strlen(prefix) + 4 >= PUB_CHANNEL_MAX)
        return -1;
    strcpy(s->formation, formation);
    for (i = 0; i < PUB_MAX_SLOTS; i++)
        snprintf(s->uav[i], PUB_CHANNEL_MAX, "%s%d", prefix, i);
    return 0;
}

int pub_n_pages(int n_samples)
{
    int n = (n_samples + PHF_UAV_PATH_T_MAX_SAMPLES - 1) / PHF_UAV_PATH_T_MAX_SAMPLES;
    return n < 1 ? 1 : n;
}

void pub_formation_msg(const pub_plan *p, int64_t utime, int64_t seq, phf_formation_path_t *m)
{
    memset(m, 0, sizeof *m);
    m->utime = utime;
    m->plan_id = p->plan_id;
    m->plan_utime = p->plan_utime;
    m->seq = seq;
    m->status = p->status;
    m->kappa_max = p->kappa_max;
    m->speed = p->speed;
    m->length = p->length;
    m->n_segments = (int16_t)p->n_segments;
    m->segments = (phf_ph_segment_t *)p->seg;
    m->n_slots = (int8_t)p->n_slots;
    m->offset_x = (double *)p->off_x;
    m->offset_y = (double *)p->off_y;
}

void pub_uav_msg(const pub_plan *p, int slot, int page, int64_t utime, int64_t seq, phf_uav_path_t *m)
{
    const pub_track *t = &p->track[slot];
    int first = page * PHF_UAV_PATH_T_MAX_SAMPLES, n = t->n - first;
    memset(m, 0, sizeof *m);
    if (n > PHF_UAV_PATH_T_MAX_SAMPLES)
        n = PHF_UAV_PATH_T_MAX_SAMPLES;
    if (n < 0)
        n = 0;
    m->utime = utime;
    m->plan_id = p->plan_id;
    m->seq = seq;
    m->status = p->status;
    m->slot = (int8_t)slot;
    m->offset[0] = p->off_x[slot];
    m->offset[1] = p->off_y[slot];
    m->dt = p->dt;
    m->n_total = t->n;
    m->page = (int16_t)page;
    m->n_pages = (int16_t)pub_n_pages(t->n);
    m->first = first;
    m->n_samples = (int16_t)n;
    m->samples = n > 0 ? t->s + first : NULL;
}

/* Round r starts each UAV's pages at page floor(frac(r g) n_pages), g the
 * golden ratio's fraction 0.618...: in integers, the top 32 bits of
 * r * 2^64 g (Fibonacci hashing) times n_pages / 2^32.  The starts of
 * rounds 0, 1, 2, ... spread over the pages as evenly as a sequence can
 * (three-gap theorem): after 3 rounds no arc of half the pages holds them
 * all, after 5 none of three quarters (doc/LCM.md, "Page order"). */
int pub_page_start(uint64_t round, int n_pages)
{
    uint64_t h = (round * 0x9E3779B97F4A7C15ULL) >> 32;
    return n_pages > 0 ? (int)((h * (uint64_t)n_pages) >> 32) : 0;
}

void pub_page_order(uint64_t round, int n_pages, int16_t *order)
{
    int q, start = pub_page_start(round, n_pages);
    for (q = 0; q < n_pages; q++)
        order[q] = (int16_t)((start + q) % n_pages);
}

int pub_url_paced(const char *url)
{
    return url != NULL && strncmp(url, "file://", 7) != 0 && strncmp(url, "memq://", 7) != 0;
}

static double mono_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int default_wait(void *user, double seconds)
{
    struct timespec ts;
    (void)user;
    ts.tv_sec = (time_t)seconds;
    ts.tv_nsec = (long)((seconds - (double)ts.tv_sec) * 1e9);
    nanosleep(&ts, NULL);
    return 0;
}

/* Waits until the next message may go; 0, or PUB_INTERRUPTED. */
static int pace_wait(pub_state *s)
{
    double now;
    if (!(s->pace > 0))
        return 0;
    now = mono_now();
    if (s->next_send < now)
        s->next_send = now;              /* idle time saves no credit: no burst */
    while (now < s->next_send) {
        double d = s->next_send - now;
        if (d > 0.1)
            d = 0.1;                     /* stay responsive (signals, poses) */
        if ((s->wait ? s->wait : default_wait)(s->wait_user, d) != 0)
            return PUB_INTERRUPTED;
        now = mono_now();
    }
    return 0;
}

/* Sends n bytes on a channel, paced; 0, -1 (LCM error) or PUB_INTERRUPTED. */
static int send_paced(lcm_t *lcm, pub_state *s, const char *channel, const uint8_t *buf, int n, char *err,
                      size_t errcap)
{
    int rc = pace_wait(s);
    if (rc != 0)
        return rc;
    if (lcm_publish(lcm, channel, buf, (unsigned int)n) != 0) {
        snprintf(err, errcap, "lcm_publish(%s) failed", channel);
        return -1;
    }
    if (s->pace > 0)
        s->next_send += (double)n / s->pace;
    return 0;
}

int pub_publish(lcm_t *lcm, pub_state *s, const pub_plan *p, int64_t utime, char *err, size_t errcap)
{
    static const char enc_fail[] = "encoding failed (message over its MAX_ENCODED_SIZE)";
    uint8_t fbuf[PHF_FORMATION_PATH_T_MAX_ENCODED_SIZE];
    uint8_t ubuf[PHF_UAV_PATH_T_MAX_ENCODED_SIZE];
    int16_t order[PUB_MAX_SLOTS][PHF_UAV_PATH_T_MAX_PAGES];
    int pages[PUB_MAX_SLOTS];
    phf_formation_path_t fm;
    int i, j, q, n, rc, max_pages = 0, sent = 0;
    uint64_t round;
    if (p->n_segments > PHF_FORMATION_PATH_T_MAX_SEGMENTS || p->n_slots < 1 || p->n_slots > PUB_MAX_SLOTS)
        return fail(err, errcap, "plan over the bounds of formation_path_t");
    round = (s->plan_rounds > 0 && s->plan_id == p->plan_id) ? s->plan_rounds : 0;
    for (i = 0; i < p->n_slots; i++) {    /* every bound before anything goes out */
        pages[i] = pub_n_pages(p->track[i].n);
        if (pages[i] > PHF_UAV_PATH_T_MAX_PAGES)
            return fail(err, errcap, "UAV path over uav_path_t.MAX_PAGES pages");
        if (pages[i] > max_pages)
            max_pages = pages[i];
        pub_page_order(round, pages[i], order[i]);
    }
    pub_formation_msg(p, utime, s->seq_formation, &fm);
    n = phf_formation_path_t_encode(fbuf, 0, (int)sizeof fbuf, &fm);
    if (n < 0)
        return fail(err, errcap, enc_fail);
    s->plan_id = p->plan_id;
    s->plan_rounds = round + 1;
    rc = send_paced(lcm, s, s->formation, fbuf, n, err, errcap);
    if (rc != 0)
        return rc;
    s->seq_formation++;
    sent++;
    for (q = 0; q < max_pages; q++) {
        for (j = 0; j < p->n_slots; j++) {
            phf_uav_path_t um;
            i = (int)((j + round) % (uint64_t)p->n_slots);   /* the first UAV turns per round */
            if (q >= pages[i])
                continue;
            pub_uav_msg(p, i, order[i][q], utime, s->seq_uav[i], &um);
            n = phf_uav_path_t_encode(ubuf, 0, (int)sizeof ubuf, &um);
            if (n < 0)
                return fail(err, errcap, enc_fail);
            rc = send_paced(lcm, s, s->uav[i], ubuf, n, err, errcap);
            if (rc != 0)
                return rc;
            s->seq_uav[i]++;
            sent++;
        }
    }
    return sent;
}

phf_status pub_replan(const phf_scenario *sc, const phf_plan_settings *set, const phf_plan_result *prev,
                      const phf_formation_pose_t *pose, long budget, phf_plan_workspace *ws,
                      phf_plan_result *out)
{
    phf_scenario s2;
    phf_plan_settings set2;
    if (!isfinite(pose->x) || !isfinite(pose->y) || !isfinite(pose->heading))
        return PHF_E_NONFINITE;
    if (prev == out || budget < 0)
        return PHF_E_BAD_ARG;
    s2 = *sc;
    s2.start.x = (phf_real)pose->x;
    s2.start.y = (phf_real)pose->y;
    s2.start.heading = (phf_real)pose->heading;
    set2 = *set;
    set2.warm_start = NULL;
    set2.n_warm_start = 0;
    if (prev != NULL && prev->n_waypoints >= 2) {
        set2.warm_start = prev->waypoint;
        set2.n_warm_start = prev->n_waypoints;
    }
    if (budget > 0)
        set2.max_evaluations = budget;
    return phf_plan(&s2, &set2, ws, out);
}

int64_t pub_utime_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)(ts.tv_nsec / 1000);
}
