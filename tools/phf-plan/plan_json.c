/*
 * plan_json.c -- the phf-plan/1 writer (/work/shared/FORMATS.md), the
 * per-UAV samples and the infeasibility message.
 *
 * Every real number is printed with %.17g so that the plan re-reads to the
 * same doubles; a non-finite value (which JSON cannot hold) becomes null.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

/* ---- Samples ------------------------------------------------------------- */
typedef struct sample_ctx {
    cli_track *track;
    int oom;
} sample_ctx;

static int on_sample(void *data, const phf_uav_sample *s)
{
    sample_ctx *ctx = (sample_ctx *)data;
    cli_track *tr = ctx->track;
    double *v;
    if (tr->n == tr->cap) {
        size_t cap = tr->cap ? 2 * tr->cap : 256;
        double *nv = (double *)realloc(tr->v, cap * 6 * sizeof(double));
        if (nv == NULL) {
            ctx->oom = 1;
            return 1;
        }
        tr->v = nv;
        tr->cap = cap;
    }
    v = tr->v + 6 * tr->n;
    v[0] = s->t;
    v[1] = s->x;
    v[2] = s->y;
    v[3] = s->heading;
    v[4] = s->speed;
    v[5] = s->turn_rate;
    tr->n++;
    return 0;
}

int cli_sample_tracks(const phf_plan_result *r, const phf_formation *f, double dt,
                      cli_track *tracks, char *err, size_t errcap)
{
    int i;
    for (i = 0; i < f->n_slots; i++) {
        sample_ctx ctx;
        phf_status st;
        ctx.track = &tracks[i];
        ctx.oom = 0;
        st = phf_plan_sample_uav(r, f, i, dt, on_sample, &ctx);
        if (ctx.oom) {
            snprintf(err, errcap, "out of memory sampling UAV %d", i);
            return -1;
        }
        if (st != PHF_OK) {
            snprintf(err, errcap, "phf_plan_sample_uav(slot %d): %s", i, phf_status_str(st));
            return -1;
        }
    }
    return 0;
}

void cli_free_tracks(cli_track *tracks, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        free(tracks[i].v);
        tracks[i].v = NULL;
        tracks[i].n = tracks[i].cap = 0;
    }
}

/* ---- Message ------------------------------------------------------------- */
static const char *constraint_unit(int which)
{
    switch (which) {
    case PHF_CONSTRAINT_CURVATURE: return "1/km";
    case PHF_CONSTRAINT_SPEED_MAX:
    case PHF_CONSTRAINT_SPEED_MIN: return "m/s";
    case PHF_CONSTRAINT_TURN_RATE: return "rad/s";
    default: return "km";
    }
}

void cli_violation_message(const phf_plan_result *r, char *buf, size_t cap)
{
    int which = (int)r->violation.which;
    double value = r->violation.value, limit = r->violation.limit;
    /* Lower limits: speed_min, clearance, area slack; the others are upper limits. */
    int lower = which == PHF_CONSTRAINT_SPEED_MIN || which == PHF_CONSTRAINT_CLEARANCE
                || which == PHF_CONSTRAINT_AREA;
    /* Curvature and turn rate are limited in absolute value. */
    int absolute = which == PHF_CONSTRAINT_CURVATURE || which == PHF_CONSTRAINT_TURN_RATE;
    const char *unit = constraint_unit(which);
    size_t n;
    int k;
    k = snprintf(buf, cap, "%s", phf_constraint_str(r->violation.which));
    n = k > 0 ? (size_t)k : 0;
    if (n < cap && r->violation.slot >= 0)
        n += (size_t)snprintf(buf + n, cap - n, " of UAV %d", r->violation.slot);
    if (n < cap && which == PHF_CONSTRAINT_CLEARANCE && r->violation.obstacle >= 0)
        n += (size_t)snprintf(buf + n, cap - n, " from obstacles[%d]", r->violation.obstacle);
    if (n < cap && !r->violation.decided)   /* not found broken: not proven (phf_plan.h) */
        n += (size_t)snprintf(buf + n, cap - n, ": not proven within limit %.6g %s (the certified check "
                              "could not decide it)", limit, unit);
    else if (n < cap)
        n += (size_t)snprintf(buf + n, cap - n, ": %s%.6g %s %s limit %.6g %s (by %.3g %s)",
                              absolute ? "magnitude " : "", absolute ? fabs(value) : value, unit,
                              lower ? "<" : ">", limit, unit,
                              lower ? limit - value : (absolute ? fabs(value) : value) - limit, unit);
    if (n < cap && r->violation.segment >= 0)
        n += (size_t)snprintf(buf + n, cap - n, ", segment %d at t = %.4f", r->violation.segment,
                              r->violation.t);
    if (n < cap)
        snprintf(buf + n, cap - n, ", near (%.4g, %.4g) km", r->violation.where.x, r->violation.where.y);
}

/* result->input with its element: "formation.uav[2].speed_min". */
static void input_name(const phf_plan_result *r, char *buf, size_t cap)
{
    const char *s = r->input ? r->input : "(an input)", *b = strstr(s, "[]");
    if (b != NULL && r->input_index >= 0)
        snprintf(buf, cap, "%.*s[%d]%s", (int)(b - s), s, r->input_index, b + 2);
    else
        snprintf(buf, cap, "%s", s);
}

void cli_refusal_message(const phf_plan_result *r, phf_status st, const phf_scenario *sc,
                         const phf_plan_settings *set, char *buf, size_t cap)
{
    char name[128];
    input_name(r, name, sizeof name);
    if (st == PHF_E_DEGENERATE && r->input != NULL && strcmp(r->input, "goal") == 0)
        snprintf(buf, cap, "%s: at the start's position (%.6g, %.6g): a plan joins two distinct points (%s)", name,
                 (double)sc->goal.x, (double)sc->goal.y, phf_status_name(st));
    else if (st == PHF_E_BAD_ARG && r->input != NULL && strcmp(r->input, "settings.max_evaluations") == 0
             && set->max_evaluations > 0)
        snprintf(buf, cap, "%s: %ld is below populations x particles = %d x %d = %ld, the initial population "
                 "each stage evaluates (%s)", name, set->max_evaluations, set->opt.populations, set->opt.particles,
                 (long)set->opt.populations * (long)set->opt.particles, phf_status_name(st));
    else
        snprintf(buf, cap, "%s: %s (%s)", name, phf_status_str(st), phf_status_name(st));
}

static const char *rect_kind(const phf_scenario *sc, int i)
{
    return sc->map.rect[i].type == PHF_RECT_NO_FLY ? "no_fly" : "obstacle";
}

void cli_blocked_message(const phf_plan_result *r, const phf_scenario *sc, const phf_kappa_detail *kd,
                         char *buf, size_t cap)
{
    static const char *const limit_name[4] = {"limits", "turn_rate_max", "speed_min", "speed_max"};
    const phf_plan_violation *v = &r->violation;
    const char *name = v->lead == 1 ? "goal" : "start";
    const phf_pose *pose = v->lead == 1 ? &sc->goal : &sc->start;
    int area = v->which == PHF_CONSTRAINT_AREA, i = v->obstacle;
    size_t n;
    int k;
    if (v->lead < 0 || (!area && (v->which != PHF_CONSTRAINT_CLEARANCE || i < 0 || i >= sc->map.n_rects))) {
        snprintf(buf, cap, "no path: the start or the goal, or its straight lead leg, comes closer than "
                 "safety_radius %.4g km to an obstacle or leaves the area (PHF_E_BLOCKED)",
                 (double)sc->formation.safety_radius);
        return;
    }
    if (!(v->t > 0.0)) {   /* the pose itself */
        if (area)
            snprintf(buf, cap, "%s (%.6g, %.6g) is outside the area, %.4g km beyond its edge", name, (double)pose->x,
                     (double)pose->y, -(double)v->value);
        else if (v->value > 0.0)
            snprintf(buf, cap, "%s (%.6g, %.6g) is %.4g km from obstacles[%d] (%s), closer than safety_radius %.4g km",
                     name, (double)pose->x, (double)pose->y, (double)v->value, i, rect_kind(sc, i),
                     (double)v->limit);
        else
            snprintf(buf, cap, "%s (%.6g, %.6g) is inside obstacles[%d] (%s)", name, (double)pose->x,
                     (double)pose->y, i, rect_kind(sc, i));
        return;
    }
    k = snprintf(buf, cap, "no path: the %s's lead leg (turn radius %.4g km at kappa_max %.4g 1/km", name,
                 1.0 / (double)r->kappa_max, (double)r->kappa_max);
    n = k > 0 ? (size_t)k : 0;
    if (n < cap && kd != NULL && kd->slot >= 0 && kd->limit >= 1 && kd->limit <= 3)
        n += (size_t)snprintf(buf + n, cap - n, ", set by UAV %d's %s", kd->slot, limit_name[kd->limit]);
    if (n < cap)
        n += (size_t)snprintf(buf + n, cap - n, "; straight %s) ",
                              v->lead == 1 ? "into the goal along its heading" : "along the start heading");
    if (n >= cap)
        return;
    if (area)
        snprintf(buf + n, cap - n, "leaves the area: it ends %.4g km outside, at (%.6g, %.6g)", -(double)v->value,
                 (double)v->where.x, (double)v->where.y);
    else if (v->value < 0.0)
        snprintf(buf + n, cap - n, "enters obstacles[%d] (%s), %.4g km deep, near (%.6g, %.6g) km", i,
                 rect_kind(sc, i), -(double)v->value, (double)v->where.x, (double)v->where.y);
    else
        snprintf(buf + n, cap - n, "comes within %.4g km of obstacles[%d] (%s), closer than safety_radius %.4g km, "
                 "near (%.6g, %.6g) km", (double)v->value, i, rect_kind(sc, i), (double)v->limit,
                 (double)v->where.x, (double)v->where.y);
}

/* ---- JSON output --------------------------------------------------------- */
void cli_json_string(FILE *f, const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    fputc('"', f);
    for (; *p; p++) {
        switch (*p) {
        case '"': fputs("\\\"", f); break;
        case '\\': fputs("\\\\", f); break;
        case '\n': fputs("\\n", f); break;
        case '\r': fputs("\\r", f); break;
        case '\t': fputs("\\t", f); break;
        default:
            if (*p < 0x20)
                fprintf(f, "\\u%04x", *p);
            else
                fputc(*p, f);
        }
    }
    fputc('"', f);
}

static void num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
}

static void nums(FILE *f, const double *v, int n)
{
    int i;
    fputc('[', f);
    for (i = 0; i < n; i++) {
        if (i)
            fputs(", ", f);
        num(f, v[i]);
    }
    fputc(']', f);
}

static void key_num(FILE *f, const char *indent, const char *key, double v, int comma)
{
    fprintf(f, "%s\"%s\": ", indent, key);
    num(f, v);
    fputs(comma ? ",\n" : "\n", f);
}

static void write_segments(FILE *f, const phf_plan_result *r)
{
    int k, j, n = r ? r->n_segments : 0;
    fputs("  \"segments\": [", f);
    for (k = 0; k < n; k++) {
        fputs(k ? ",\n    {\"bezier\": [" : "\n    {\"bezier\": [", f);
        for (j = 0; j < 6; j++) {
            double p[2];
            p[0] = r->segment[k].p[j].x;
            p[1] = r->segment[k].p[j].y;
            if (j)
                fputs(", ", f);
            nums(f, p, 2);
        }
        fputs("],\n     \"length\": ", f);
        num(f, r->info[k].length);
        fputs(", \"max_abs_curvature\": ", f);
        num(f, r->info[k].max_abs_curvature);
        fputs(", \"bending_energy\": ", f);
        num(f, r->info[k].bending_energy);
        fputc('}', f);
    }
    fputs(n ? "\n  ],\n" : "],\n", f);
}

/* One joint per interior waypoint of the format's list, i.e. per junction
 * of two segments (phf_plan_junction). */
static void write_joints(FILE *f, const phf_plan_result *r, int n_slots)
{
    int i, j, n = r ? r->n_segments + 1 : 0;
    double v[PHF_MAX_SLOTS];
    fputs("  \"joints\": [", f);
    for (i = 1; i + 1 < n; i++) {
        const phf_joint *jt = &r->joint[i];
        fputs(i > 1 ? ",\n    {\"curvature_jump\": " : "\n    {\"curvature_jump\": ", f);
        num(f, jt->curvature_jump);
        for (j = 0; j < n_slots; j++)
            v[j] = jt->heading_jump[j];
        fputs(", \"heading_jumps\": ", f);
        nums(f, v, n_slots);
        for (j = 0; j < n_slots; j++)
            v[j] = jt->speed_jump[j];
        fputs(", \"speed_jumps\": ", f);
        nums(f, v, n_slots);
        fputc('}', f);
    }
    fputs(n > 2 ? "\n  ],\n" : "],\n", f);
}

/* The certified bounds of UAV `slot` over the whole path (every segment,
 * G2's three pieces per leg included): [0] <= speed <= [1] m/s and
 * |turn rate| <= [2] rad/s (phf_verify_uav_extrema, PLAN_EXTREMA_TOL; the
 * Python bindings use the same).  0, or -1 when there is no path or a
 * segment cannot be bounded within the tolerance (the keys are then left
 * out). */
#define PLAN_EXTREMA_TOL 1e-6
static int uav_bounds(const phf_plan_result *r, const phf_formation *fo, int slot, double b[3])
{
    int k;
    if (r == NULL || r->n_segments < 1) return -1;
    for (k = 0; k < r->n_segments; k++) {
        phf_uav_extrema e;
        if (phf_verify_uav_extrema(r->segment[k].w, fo->slot[slot], fo->speed, PLAN_EXTREMA_TOL, &e) != PHF_OK ||
            !e.converged)
            return -1;   /* not bounded within the tolerance (maybe not at all: 1e300) */
        if (k == 0 || e.speed_lo_cert < b[0]) b[0] = e.speed_lo_cert;
        if (k == 0 || e.speed_hi_cert > b[1]) b[1] = e.speed_hi_cert;
        if (k == 0 || e.turn_rate_cert > b[2]) b[2] = e.turn_rate_cert;
    }
    return 0;
}

static void write_uavs(FILE *f, const cli_output *o)
{
    const phf_formation *fo = &o->in->sc.formation;
    int i;
    size_t k;
    fputs("  \"uavs\": [", f);
    for (i = 0; i < fo->n_slots; i++) {
        double off[2];
        off[0] = fo->slot[i].x;
        off[1] = fo->slot[i].y;
        fprintf(f, "%s    {\"slot\": %d, \"offset\": ", i ? ",\n" : "\n", i);
        nums(f, off, 2);
        {
            double b[3];
            if (uav_bounds(o->r, fo, i, b) == 0) {   /* extra keys: certified bounds */
                fputs(", \"speed_range\": ", f);
                nums(f, b, 2);
                fputs(", \"max_abs_turn_rate\": ", f);
                num(f, b[2]);
            }
        }
        fputs(", \"samples\": [", f);
        if (o->tracks != NULL)
            for (k = 0; k < o->tracks[i].n; k++) {
                fputs(k ? ",\n      " : "\n      ", f);
                nums(f, o->tracks[i].v + 6 * k, 6);
            }
        fputs((o->tracks != NULL && o->tracks[i].n) ? "\n    ]}" : "]}", f);
    }
    fputs("\n  ]", f);
}

int cli_write_plan(FILE *f, const cli_output *o)
{
    const phf_plan_result *r = o->r;
    const phf_plan_settings *s = &o->in->settings;
    int i, stage, n_wp, leg[PHF_MAX_WAYPOINTS];
    double v[4];
    fputs("{\n  \"format\": \"phf-plan/1\",\n  \"scenario\": ", f);
    cli_json_string(f, o->in->name);
    fprintf(f, ",\n  \"status\": \"%s\",\n", o->feasible ? "ok" : "infeasible");
    if (!o->feasible) {
        fputs("  \"message\": ", f);
        cli_json_string(f, o->message ? o->message : "infeasible");
        fputs(",\n", f);
    }
    key_num(f, "  ", "kappa_max", o->kappa_max, 1);
    fputs("  \"graph_path\": [", f);
    for (i = 0; r != NULL && i < r->n_graph; i++) {
        v[0] = r->graph_path[i].x;
        v[1] = r->graph_path[i].y;
        fputs(i ? ", " : "", f);
        nums(f, v, 2);
    }
    /* The format's waypoints are the segment ends (segment k runs from
     * waypoint k to k + 1): for G2 the junctions inside each leg too;
     * leg_waypoints (an extra key) lists which of them were optimised. */
    fputs("],\n  \"waypoints\": [", f);
    n_wp = 0;
    for (i = 0; r != NULL && r->n_segments > 0 && i <= r->n_segments; i++) {
        phf_waypoint w;
        int is_wp = 0;
        if (phf_plan_junction(r, i, &w, &is_wp) != PHF_OK) break;
        v[0] = w.x;
        v[1] = w.y;
        v[2] = w.heading;
        v[3] = w.m;
        if (is_wp && n_wp < PHF_MAX_WAYPOINTS) leg[n_wp++] = i;
        fputs(i ? ",\n    " : "\n    ", f);
        nums(f, v, 4);
    }
    fputs((r != NULL && r->n_segments > 0) ? "\n  ],\n" : "],\n", f);
    fputs("  \"leg_waypoints\": [", f);
    for (i = 0; i < n_wp; i++) fprintf(f, "%s%d", i ? ", " : "", leg[i]);
    fputs("],\n", f);
    write_segments(f, r);
    fputs("  \"cost\": {", f);
    if (r != NULL) {
        fputs("\"length\": ", f);
        num(f, r->cost.length);
        fputs(", \"bending\": ", f);
        num(f, r->cost.bending);
        fputs(", \"radar\": ", f);
        num(f, r->cost.radar);
        fputs(", \"penalty\": ", f);
        num(f, r->cost.penalty);
        fputs(", \"fitness\": ", f);
        num(f, r->cost.fitness);
    } else {
        fputs("\"length\": 0, \"bending\": 0, \"radar\": 0, \"penalty\": 0, \"fitness\": 0", f);
    }
    fputs("},\n  \"convergence\": {", f);
    for (stage = 0; stage < 2; stage++) {
        int n = r ? r->n_conv[stage] : 0;
        fputs(stage ? ",\n    \"ph\": [" : "\n    \"waypoints\": [", f);
        for (i = 0; i < n; i++) {
            fputs(i ? ", " : "", f);
            num(f, r->conv[stage][i]);
        }
        fputc(']', f);
    }
    fprintf(f, "\n  },\n  \"evaluations\": %ld,\n", r ? r->evaluations : 0L);
    write_joints(f, r, o->in->sc.formation.n_slots);
    /* Extra keys (FORMATS.md lets a plan carry more): how it was planned. */
    fputs("  \"planner\": {\"optimizer\": ", f);
    cli_json_string(f, o->optimizer);
    fprintf(f, ", \"seed\": %llu, \"continuity\": \"%s\", \"dt\": ", (unsigned long long)s->seed,
            s->continuity == PHF_CONTINUITY_G2 ? "G2" : "G1");
    num(f, o->dt);
    fputs("},\n", f);
    if (r != NULL) {
        key_num(f, "  ", "kappa_max_exact", r->kappa_max_exact, 1);
        fprintf(f, "  \"stopped\": %s,\n", r->stopped ? "true" : "false");
        fprintf(f, "  \"warm_start_used\": %s,\n", r->warm_start_used ? "true" : "false");
    }
    write_uavs(f, o);
    fputs("\n}\n", f);
    return ferror(f) ? -1 : 0;
}
