/*
 * lcm_pub.h -- internals of the phf-lcm-pub tool (not part of the library):
 * a plan in the form the LCM messages carry (the types in lcm/phf/), built from a
 * phf_plan() result or read from a phf-plan/1 file, and its publication.
 *
 * Units as everywhere in libphf: km, m/s, rad, rad/s, 1/km, s.  World
 * frame x east, y north; formation frame x forward, y left.
 * See doc/LCM.md for the channels, the paging and plan_id / seq.
 */
#ifndef PHF_LCM_PUB_H
#define PHF_LCM_PUB_H

#include <stddef.h>
#include <stdint.h>
#include <lcm/lcm.h>
#include "phf/phf_plan.h"
#include "phf_formation_path_t.h"
#include "phf_formation_pose_t.h"
#include "phf_uav_path_t.h"

#define PUB_ERR_MAX 512
#define PUB_CHANNEL_MAX 128
#define PUB_MAX_SLOTS PHF_FORMATION_PATH_T_MAX_SLOTS
#define PUB_MAX_TOTAL_SAMPLES (PHF_UAV_PATH_T_MAX_SAMPLES * PHF_UAV_PATH_T_MAX_PAGES)

/* Default channels. */
#define PUB_DEFAULT_FORMATION_CHANNEL "PHF_FORMATION"
#define PUB_DEFAULT_UAV_PREFIX "PHF_UAV_"
#define PUB_DEFAULT_POSE_CHANNEL "PHF_POSE"

/* Samples of one UAV (heap; n <= PUB_MAX_TOTAL_SAMPLES). */
typedef struct pub_track {
    int n, cap;
    phf_uav_sample_t *s;
} pub_track;

/* A plan as it goes on the wire. */
typedef struct pub_plan {
    int64_t plan_id, plan_utime;            /* plan_utime: us since the Unix epoch */
    int8_t status;                          /* PHF_FORMATION_PATH_T_STATUS_* */
    double kappa_max, speed, length, dt;    /* 1/km, m/s, km, s */
    int n_segments;
    phf_ph_segment_t seg[PHF_FORMATION_PATH_T_MAX_SEGMENTS];
    int n_slots;
    double off_x[PUB_MAX_SLOTS], off_y[PUB_MAX_SLOTS];   /* km, formation frame */
    pub_track track[PUB_MAX_SLOTS];
} pub_plan;

/* Default pace of a publication on a network URL: kB (1000 bytes) of
 * encoded messages a second (doc/LCM.md, "Pacing"). */
#define PUB_DEFAULT_PACE_KB 1000.0

/* Waits about `seconds` (handling LCM traffic if it likes); nonzero: stop
 * publishing (a signal). */
typedef int (*pub_wait_fn)(void *user, double seconds);

/* Channels, their sequence numbers (the next seq to send on each) and the
 * pacing of the messages. */
typedef struct pub_state {
    char formation[PUB_CHANNEL_MAX];
    char uav[PUB_MAX_SLOTS][PUB_CHANNEL_MAX];
    int64_t seq_formation;
    int64_t seq_uav[PUB_MAX_SLOTS];
    int64_t plan_id;          /* of the last round published, and */
    uint64_t plan_rounds;     /* its rounds so far (0: none yet): choose the page order */
    double pace;              /* bytes a second of encoded messages; 0: unpaced */
    double next_send;         /* CLOCK_MONOTONIC s before which the next message waits */
    pub_wait_fn wait;         /* NULL: nanosleep */
    void *wait_user;
} pub_state;

#define PUB_INTERRUPTED (-2)  /* pub_publish: the wait function asked to stop */

/* Fills p (zeroed first; free with pub_plan_free) from a phf_plan() call
 * that returned st with result r (r unused unless st == PHF_OK): status,
 * segments, slots, and every UAV sampled every dt seconds.  A status other
 * than PHF_OK gives a STATUS_NO_PATH plan.  0, or -1 with a message. */
int pub_plan_from_result(pub_plan *p, phf_status st, const phf_plan_result *r, const phf_formation *f,
                         double dt, char *err, size_t errcap);

/* Fills p from a phf-plan/1 document text[0..len-1].  The samples'
 * curvature, which a plan file does not carry, is 1000 turn_rate / speed
 * (1/km); speed is 1000 length / (last sample's t).  0, or -1 with a
 * message "JSON.path: reason". */
int pub_plan_from_json(pub_plan *p, const char *text, size_t len, char *err, size_t errcap);

void pub_plan_free(pub_plan *p);

/* Channel names: formation on `formation`, UAV i on <prefix><i>; every seq 0;
 * unpaced (set pace, and wait if wanted, afterwards).
 * 0, or -1 when a name is too long. */
int pub_state_init(pub_state *s, const char *formation, const char *prefix);

/* Pages of a UAV path of n samples: ceil(n / MAX_SAMPLES), at least 1. */
int pub_n_pages(int n_samples);

/* The messages, pointing into p (no copy; valid while p is). */
void pub_formation_msg(const pub_plan *p, int64_t utime, int64_t seq, phf_formation_path_t *m);
void pub_uav_msg(const pub_plan *p, int slot, int page, int64_t utime, int64_t seq, phf_uav_path_t *m);

/* The page order of round `round` (of the same plan_id, 0 first) for
 * a UAV path of n_pages pages: order[q] is the page sent q-th, the pages
 * in turn from pub_page_start(round, n_pages) (0 in round 0), so that a
 * loss that hits the same places of every round hits other pages. */
int pub_page_start(uint64_t round, int n_pages);
void pub_page_order(uint64_t round, int n_pages, int16_t *order);

/* Publishes one round: the formation path, then every page of every UAV's
 * path interleaved across the UAVs (the q-th page of each UAV before the
 * (q+1)-th of any; which UAV goes first turns with the round) in the order
 * of pub_page_order() (the round counted from the last change of plan_id:
 * a new plan goes out in page order first); all with publication time
 * utime (us), advancing
 * the sequence numbers.  With s->pace > 0, message m + 1 waits until
 * (bytes of m) / pace seconds after m went.  Checks every bound before
 * publishing anything.  Returns the number of messages published, -1 with
 * a message, or PUB_INTERRUPTED (part of the round published). */
int pub_publish(lcm_t *lcm, pub_state *s, const pub_plan *p, int64_t utime, char *err, size_t errcap);

/* Whether a URL's transport needs pacing: not file:// or memq:// (no
 * receiver buffer to overflow). */
int pub_url_paced(const char *url);

/* Plans sc again from `pose` (the start replaced, heading included) to the
 * same goal, with prev's waypoints as warm start (when prev has a path)
 * and at most `budget` fitness evaluations per stage (0: the settings'
 * own max_evaluations).  out must not be prev.  Returns phf_plan()'s
 * status; PHF_E_NONFINITE for a non-finite pose. */
phf_status pub_replan(const phf_scenario *sc, const phf_plan_settings *set, const phf_plan_result *prev,
                      const phf_formation_pose_t *pose, long budget, phf_plan_workspace *ws,
                      phf_plan_result *out);

/* Microseconds since the Unix epoch (CLOCK_REALTIME). */
int64_t pub_utime_now(void);

#endif /* PHF_LCM_PUB_H */
