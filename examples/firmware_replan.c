/*
 * firmware_replan.c -- how a flight computer uses libphf: everything in
 * static memory, a mission plan at start-up, then replanning in flight from
 * the formation's current pose, warm-started from the plan being flown and
 * held to a fixed evaluation budget so that the worst-case time of one
 * replan is known in advance.
 *
 * Builds unchanged for the host and for a bare-metal Cortex-M7 (`make
 * cross-test` builds both and runs the second under QEMU; see
 * firmware/build.mk).  Copy it as a template: replace paper_pose_0() (the
 * paper's pose 1, generated C data) by your mission data, pose_along() by
 * your navigation solution and report() by your telemetry (fw_io.h comes
 * from firmware/).
 *
 * Units: km, m/s, rad; world frame x east, y north; headings from +x,
 * counter-clockwise.
 */
#include <stdint.h>
#include <string.h>
#include "phf/phf.h"
#include "phf/phf_plan.h"
#include "paper_scenarios.h"   /* paper pose 1, compiled in by tools/scenario2c.py */
#include "fw_io.h"            /* firmware/: fw_puts, fw_dec */

/* ---- Static memory: the whole planner state, no heap ---------------------
 * About 290 KiB at the default capacities: the workspace (~229 KiB) and two
 * results (~26.5 KiB each); `make size` prints the exact bytes for your
 * capacities.  Place it in the RAM you want (a linker section attribute
 * works here).  Stack: under 4 KiB (the worst case, measured by `make
 * footprint`, is in doc/FOOTPRINT.md). */
static phf_plan_workspace g_ws;
static phf_plan_result g_result[2];     /* double buffer: one flown, one being computed */
static phf_scenario g_mission;
static phf_plan_settings g_settings;
static phf_waypoint g_warm[PHF_MAX_WAYPOINTS];

/* Fitness evaluations allowed per optimisation stage in flight.  Nearly
 * all of a replan is evaluations, so this bounds its time: one evaluation
 * costs about 20 k Thumb-2 instructions, so 2 x 1500 evaluations are about
 * 0.06e9 instructions, 0.13-0.26 s at 480 MHz (doc/FOOTPRINT.md, "Time",
 * has the measured figures). */
#define REPLAN_BUDGET 1500L

/* ---- Telemetry (here: text on stdout / semihosting) ----------------------
 * fw_io.h: write()-based text output, no stdio, no heap. */
static void say_long(long v)
{
    char b[24];
    fw_puts(fw_dec(b, v));
}

/* x km as whole metres (rounded half away from zero): exact-bit results
 * give the same text on every target. */
static long metres(phf_real km)
{
    phf_real m = km * PHF_R(1000.0);
    return (long)(m < PHF_R(0.0) ? m - PHF_R(0.5) : m + PHF_R(0.5));
}

static void report(const char *what, phf_status st, const phf_plan_result *r)
{
    fw_puts(what); fw_puts(": "); fw_puts(phf_status_name(st));
    if (st == PHF_OK) {
        fw_puts(r->feasible ? " feasible" : " INFEASIBLE");
        fw_puts(", "); say_long(r->n_waypoints); fw_puts(" waypoints, length ");
        say_long(metres(r->cost.length)); fw_puts(" m, fitness x1e6 ");
        say_long((long)(r->cost.fitness * PHF_R(1e6))); fw_puts(", ");
        say_long(r->evaluations); fw_puts(" evaluations");
        if (r->warm_start_used) fw_puts(", warm-started");
    }
    fw_puts("\n");
}

/* ---- Where the formation is ---------------------------------------------
 * A real firmware reads its navigation solution; here the formation flies
 * the current plan perfectly and we evaluate it `along` km from its start. */
static phf_status pose_along(const phf_plan_result *r, phf_real along, phf_pose *pose, int *segment)
{
    phf_ph5_point pt;
    phf_status st;
    int k;
    for (k = 0; k < r->n_segments; ++k) {
        if (along <= r->segment[k].length || k + 1 == r->n_segments) {
            phf_real s = phf_min(along, r->segment[k].length);
            if ((st = phf_ph5_eval_at_length(&r->segment[k], s, &pt)) != PHF_OK) return st;
            pose->x = pt.pos.x;
            pose->y = pt.pos.y;
            pose->heading = pt.heading;
            *segment = k;
            return PHF_OK;
        }
        along -= r->segment[k].length;
    }
    return PHF_E_BAD_ARG;
}

/* Replans from `now` (on segment `seg` of the plan being flown) to the same
 * goal into *next: the warm start is the current pose followed by the
 * waypoints still ahead; the planner fits it to the new graph path (a
 * waypoint the new path leaves out is dropped) and plans from scratch only
 * where it does not fit (next->warm_start_used says which; phf_plan.h). */
static phf_status replan(const phf_plan_result *flying, const phf_pose *now, int seg,
                         phf_plan_result *next)
{
    int i, n = 0;
    g_warm[n].x = now->x; g_warm[n].y = now->y; g_warm[n].heading = now->heading;
    g_warm[n].m = flying->waypoint[seg].m;
    ++n;
    for (i = seg + 1; i < flying->n_waypoints && n < PHF_MAX_WAYPOINTS; ++i) g_warm[n++] = flying->waypoint[i];
    g_mission.start = *now;
    g_settings.warm_start = g_warm;
    g_settings.n_warm_start = n;
    g_settings.max_evaluations = REPLAN_BUDGET;
    return phf_plan(&g_mission, &g_settings, &g_ws, next);
}

int main(void)
{
    /* How far the formation has flown along the current plan at each replan. */
    static const phf_real progress_km[2] = { PHF_R(15.0), PHF_R(30.0) };
    phf_plan_result *flying = &g_result[0], *next = &g_result[1];
    phf_status st;
    int step, failures = 0;

    /* Mission set-up: scenario and the paper's planner settings. */
    paper_pose_0(&g_mission, &g_settings);
    st = phf_plan(&g_mission, &g_settings, &g_ws, flying);
    report("mission plan", st, flying);
    if (st != PHF_OK) return 1;

    /* In flight: every so often, replan from where we are. */
    for (step = 0; step < 2; ++step) {
        phf_pose now;
        int seg = 0;
        if ((st = pose_along(flying, progress_km[step], &now, &seg)) != PHF_OK) { failures++; break; }
        st = replan(flying, &now, seg, next);
        report("replan", st, next);
        if (st != PHF_OK) {
            failures++;                 /* keep flying the old plan */
        } else if (next->feasible || !flying->feasible) {
            phf_plan_result *t = flying;  /* switch to the new reference path: */
            flying = next;                /* swap the buffers, no copy */
            next = t;
        }                                 /* else: a flyable plan beats an unflyable replan */
    }
    return failures == 0 ? 0 : 1;
}
