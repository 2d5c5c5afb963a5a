/*
 * phf_plan_stage2.c -- the planner's stage 2 (paper Section 4): the PH
 * segments' particle, its box and heuristic start, the segments built from
 * a particle and the fitness of the path they make (see phf_plan.c's
 * header for the choices; phf_plan_sample.c samples the segments).
 */
#include <string.h>
#include "phf/phf_plan.h"
#include "phf_internal_geom.h"
#include "phf_internal_plan.h"
#include "phf_internal_ph.h"
#include "phf_internal_screen.h"

/* G2: per leg whose curvature rate steps; below PHF_PLAN_PENALTY, so that
 * a path meeting every hard constraint with such a leg still beats any
 * path that breaks one. */
#define RATE_PENALTY PHF_R(100.0)
#define M_LO PHF_R(0.25)
#define M_HI PHF_R(1.6)
#define CHI_SPAN (PHF_PI / PHF_R(4.0))
/* The relative tightening of the limits inside the optimiser (shared with
 * the sampling, phf_internal_plan.h), and the extra clearance (km) asked of
 * the sampled path, so that the optimum also passes the exact checks
 * between samples. */
#define MARGIN PHF_PLAN_MARGIN
#define CLEARANCE_MARGIN PHF_R(0.02)
#define ENERGY_RTOL PHF_PLAN_ENERGY_RTOL

/* ---- Stage 2: PH segments ------------------------------------------------------ */

/* Where waypoint i's modulus sits in a stage-2 particle; an interior
 * waypoint's heading follows it, and in G2 its curvature after that:
 * G1 (m_0, m_1, chi_1, ..., m_{n-2}, chi_{n-2}, m_{n-1}),
 * G2 (m_0, m_1, chi_1, kappa_1, ..., m_{n-1}) (kappa_0 = kappa_{n-1} = 0). */
static int stage2_index(const phf_plan_scratch *x, int i)
{
    int per = x->pieces > 1 ? 3 : 2;
    if (i == 0) return 0;
    if (i == x->n - 1) return per * (x->n - 2) + 1;
    return per * (i - 1) + 1;
}

static int stage2_dim(const phf_plan_scratch *x) { return stage2_index(x, x->n - 1) + 1; }

/* Writes the moduli, interior headings (and G2 curvatures) of particle q
 * into x->m, x->heading (, x->kappa). */
static void stage2_decode(phf_plan_scratch *x, const phf_real *q)
{
    int i, n = x->n;
    for (i = 0; i < n; ++i) {
        int j = stage2_index(x, i);
        x->m[i] = q[j];
        if (i > 0 && i + 1 < n) {
            x->heading[i] = q[j + 1];
            if (x->pieces > 1) x->kappa[i] = q[j + 2];
        }
    }
}

static phf_real chord(const phf_plan_scratch *x, int k)
{
    return phf_v2_norm(phf_v2_sub(x->p[k + 1], x->p[k]));
}

/* The shorter chord next to waypoint i. */
static phf_real modulus_scale(const phf_plan_scratch *x, int i)
{
    if (i == 0) return chord(x, 0);
    if (i == x->n - 1) return chord(x, x->n - 2);
    return phf_min(chord(x, i - 1), chord(x, i));
}

/* Direction bisecting the chords into and out of interior waypoint i. */
static phf_real bisector_heading(const phf_plan_scratch *x, int i)
{
    phf_vec2 u = phf_v2_sub(x->p[i], x->p[i - 1]), v = phf_v2_sub(x->p[i + 1], x->p[i]);
    phf_real lu = phf_v2_norm(u), lv = phf_v2_norm(v);
    phf_vec2 s;
    if (!(lu > PHF_R(0.0)) || !(lv > PHF_R(0.0))) return PHF_R(0.0);
    s = phf_v2_add(phf_v2_scale(u, PHF_R(1.0) / lu), phf_v2_scale(v, PHF_R(1.0) / lv));
    if (phf_v2_norm(s) < PHF_R(1e-9)) s = v;               /* a reversal: follow the way out */
    return phf_atan2(s.y, s.x);
}

/* Signed curvature of the circle through waypoints i - 1, i, i + 1, 1/km
 * (0 when they are collinear). */
static phf_real circle_curvature(const phf_plan_scratch *x, int i)
{
    phf_vec2 u = phf_v2_sub(x->p[i], x->p[i - 1]), v = phf_v2_sub(x->p[i + 1], x->p[i]);
    phf_real d = phf_v2_norm(u) * phf_v2_norm(v) * phf_v2_norm(phf_v2_sub(x->p[i + 1], x->p[i - 1]));
    return d > PHF_R(0.0) ? PHF_R(2.0) * phf_v2_cross(u, v) / d : PHF_R(0.0);
}

/* Box and heuristic particle of stage 2.  A G2 leg is PHF_G2_PIECES pieces,
 * so its moduli scale with a third of the chord; its waypoint curvatures
 * range over the tightened limit, guessed from the circle through the
 * neighbours. */
static PLAN_NOINLINE void stage2_box(const phf_plan_scratch *x, phf_real *lo, phf_real *hi, phf_real *guess)
{
    int i, n = x->n;
    phf_real klim = x->kappa_max * (PHF_R(1.0) - MARGIN);
    for (i = 0; i < n; ++i) {
        phf_real ms = modulus_scale(x, i) / (phf_real)x->pieces;
        int j = stage2_index(x, i);
        lo[j] = M_LO * ms; hi[j] = M_HI * ms; guess[j] = ms;
        if (i > 0 && i + 1 < n) {
            phf_real h = bisector_heading(x, i);
            lo[j + 1] = h - CHI_SPAN; hi[j + 1] = h + CHI_SPAN; guess[j + 1] = h;
            if (x->pieces > 1) {
                lo[j + 2] = -klim; hi[j + 2] = klim;
                guess[j + 2] = phf_clamp(circle_curvature(x, i), -klim, klim);
            }
        }
    }
}

#if PHF_WITH_G2
/* dkappa/ds (1/km^2) of a G2 path at interior waypoint i: the centred
 * difference of the waypoint curvatures over the two chords (start and
 * goal curvature 0), so that it needs no particle coordinate of its own. */
static phf_real waypoint_dkappa(const phf_plan_scratch *x, int i)
{
    return (x->kappa[i + 1] - x->kappa[i - 1]) / (chord(x, i - 1) + chord(x, i));
}
#endif

/* Does G1 segment k have the inputs of the previous evaluation's? (Bit
 * for bit: the same inputs give the same segment and sums.) */
static int memo_matches(const phf_plan_scratch *x, int k)
{
    const phf_segment_memo *c = &x->memo[k];
    return c->valid && memcmp(&c->heading0, &x->heading[k], sizeof c->heading0) == 0 &&
           memcmp(&c->m0, &x->m[k], sizeof c->m0) == 0 &&
           memcmp(&c->heading1, &x->heading[k + 1], sizeof c->heading1) == 0 &&
           memcmp(&c->m1, &x->m[k + 1], sizeof c->m1) == 0;
}

/* Waypoint k's Hermite end, made anew only when its heading or modulus
 * changed (bit for bit: the same inputs give the same end). */
static const phf_vec2 *waypoint_end(phf_plan_scratch *x, int k)
{
    if (!x->end_valid[k] || memcmp(&x->end_heading[k], &x->heading[k], sizeof x->heading[k]) != 0
        || memcmp(&x->end_m[k], &x->m[k], sizeof x->m[k]) != 0) {
        phf_ph5_hermite_end(x->heading[k], x->m[k], x->end[k]);
        x->end_heading[k] = x->heading[k];
        x->end_m[k] = x->m[k];
        x->end_valid[k] = 1;
    }
    return x->end[k];
}

/* G2 legs: the G3 triarc with the waypoint_dkappa() rates at interior
 * waypoints (free at start and goal), so that neighbouring legs join with
 * continuous curvature rate; where its refinement does not converge the
 * leg stays the G2 triarc (counted in x->rate_misses, penalised by
 * evaluate_path). */
static phf_status build_segments(phf_plan_scratch *x)
{
    int k;
    x->rate_misses = 0;
    for (k = 0; k + 1 < x->n; ++k) {
        phf_status st;
        if (x->pieces > 1) {
#if PHF_WITH_G2
            phf_real d0 = k > 0 ? waypoint_dkappa(x, k) : PHF_R(0.0);
            phf_real d1 = k + 2 < x->n ? waypoint_dkappa(x, k + 1) : PHF_R(0.0);
            st = phf_g2_triarc_g3(x->p[k], x->heading[k], x->m[k], x->kappa[k], k > 0 ? &d0 : NULL,
                                  x->p[k + 1], x->heading[k + 1], x->m[k + 1], x->kappa[k + 1],
                                  k + 2 < x->n ? &d1 : NULL, &x->seg[PHF_G2_PIECES * k], NULL);
            if (st == PHF_E_NO_CONVERGENCE) { ++x->rate_misses; st = PHF_OK; }
#else
            st = PHF_E_BAD_ARG;   /* unreachable: check_settings refuses G2 */
#endif
        } else if (memo_matches(x, k)) {
            st = PHF_OK;   /* x->seg[k] is still the segment these inputs give */
        } else {
            x->memo[k].valid = 0;
            st = phf_ph5_hermite_ends_ws(x->p[k], x->heading[k], x->m[k], waypoint_end(x, k),
                                         x->p[k + 1], x->heading[k + 1], x->m[k + 1], waypoint_end(x, k + 1),
                                         &x->seg[k], &x->energy);
        }
        if (st != PHF_OK) return st;
    }
    return PHF_OK;
}

/* The certified screen's depth: a shallow subdivision; undecided counts
 * as "look closer" (the graded violation is measured). */
#define SCREEN_DEPTH 6
/* Stage 2's leg regions (phf_leg_screen_build_curves): a band about the
 * chord, SCREEN_ALONG chords beyond its ends and SCREEN_ACROSS to its
 * sides.  On the paper poses a segment's control points stray up to 0.41
 * chord to a side and never beyond the ends; a segment outside its box is
 * screened against the whole map (the same results, more work). */
#define SCREEN_ALONG PHF_R(0.1)
#define SCREEN_ACROSS PHF_R(0.5)

/* Segment k's bending energy into x->seg_energy[k] (its memo's when the
 * memo holds it); 0 and x->seg_energy_bad[k] = 1 when the quadrature
 * fails (segment_terms then counts it as a violation). */
static void segment_energy(phf_plan_scratch *x, int k)
{
    phf_real err;
    x->seg_energy_bad[k] = 0;
    if (x->pieces == 1 && x->memo[k].valid) {
        x->seg_energy[k] = x->memo[k].energy;
        return;
    }
    x->seg_energy[k] = PHF_R(0.0);
    if (phf_ph5_bending_energy_ws(&x->seg[k], ENERGY_RTOL, &x->seg_energy[k], &err, &x->energy) != PHF_OK) {
        x->seg_energy[k] = PHF_R(0.0);
        x->seg_energy_bad[k] = 1;
    }
}

/* What segment k adds besides its energy: its violations and radar cost
 * (*out, from zero). */
static void segment_terms(phf_plan_scratch *x, int k, phf_sample_sums *out)
{
    const phf_threat_map *map = &x->sc->map;
    const phf_ph5 *seg = &x->seg[k];
    phf_real r = x->sc->formation.safety_radius;
    phf_violation v;
    phf_curve_region reg;
    int clear, leg = k / x->pieces;
    out->violation = PHF_R(0.0); out->violated = 0; out->radar = PHF_R(0.0);
    if (x->seg_energy_bad[k]) { out->violated = 1; out->violation += PHF_R(1.0); }
    /* The map was validated in phf_plan.  A certified clear segment adds
     * nothing; otherwise the graded violation of the threats the screen
     * could not prove clear.  Inside its leg's box, only the rectangles
     * near that box are screened (the same results: plan_stage2). */
    reg.lo = x->screen.lo[leg];
    reg.hi = x->screen.hi[leg];
    reg.near = x->screen.rect[leg];
    reg.n_near = x->screen.n_rect[leg];
    reg.in_area = x->screen.in_area[leg];
    if (phf_bezier_screened_violation(map, seg->p, 6, r + CLEARANCE_MARGIN, PHF_R(0.0), SCREEN_DEPTH, x->np_seg,
                                      &reg, &clear, &v) != PHF_OK) {
        out->violated = 1; out->violation += PHF_R(1.0);
    } else if (!clear && (v.rect_worst > PHF_R(0.0) || v.area_worst > PHF_R(0.0))) {
        out->violated = 1;
        out->violation += (v.rect_total + v.area_worst) / phf_max(r, PHF_R(1e-3));
    }
    phf_plan_sample_segment(x, seg, out);
}

/* segment_terms, or for a G1 segment whose inputs recur, what it gave then
 * (the memo is written only here, with the energy segment_energy gave). */
static void segment_terms_memo(phf_plan_scratch *x, int k, phf_sample_sums *out)
{
    phf_segment_memo *c;
    if (x->pieces > 1) { segment_terms(x, k, out); return; }   /* G2: k runs past the memo */
    c = &x->memo[k];
    if (!c->valid) {   /* build_segments made it anew */
        segment_terms(x, k, out);
        c->heading0 = x->heading[k]; c->m0 = x->m[k];
        c->heading1 = x->heading[k + 1]; c->m1 = x->m[k + 1];
        c->energy = x->seg_energy[k];
        c->violation = out->violation; c->violated = out->violated; c->radar = out->radar;
        c->valid = 1;
    }
    out->violation = c->violation; out->violated = c->violated; out->radar = c->radar;
}

/* Does the cost so far already prove the fitness <= bar?  Every term still
 * to come is >= 0 and is added in the same order as the full cost's, and
 * rounded sums and products of non-negative numbers never fall when an
 * operand grows, so the full fitness is <= the partial one (*f). */
static int no_better_than(const phf_plan_scratch *x, phf_real len, phf_real bend, const phf_sample_sums *s,
                          phf_real bar, phf_real *f)
{
    phf_plan_cost c;
    c.length = len;
    c.bending = bend;
    c.radar = s->radar;
    c.penalty = phf_plan_penalty_of(s->violation, s->violated);
    *f = phf_plan_fitness_from_cost(&c, x->set);
    return *f > PHF_R(0.0) && *f <= bar;   /* a zero cost proves nothing */
}

/* Evaluates the path in x->p, x->heading, x->m into x->seg and x->cost.
 * Only a fitness above `bar` matters (-HUGE_VAL: any): the cheap terms
 * come first (lengths, then energies, then each segment's violations and
 * radar cost), and once they prove the fitness <= bar the evaluation stops
 * and returns that bound (x->cost is then not set). */
static phf_real evaluate_path(phf_plan_scratch *x, phf_real bar)
{
    phf_sample_sums sums = { PHF_R(0.0), 0, PHF_R(0.0) };
    phf_real len = PHF_R(0.0), bend = PHF_R(0.0), f;
    int k;
    if (build_segments(x) != PHF_OK) {
        x->cost.length = x->cost.bending = x->cost.radar = PHF_R(0.0);
        x->cost.penalty = PHF_R(1e12);
        return phf_plan_fitness_from_cost(&x->cost, x->set);
    }
    for (k = 0; k < x->n_seg; ++k) len += x->seg[k].length;
    if (no_better_than(x, len, bend, &sums, bar, &f)) return f;
    for (k = 0; k < x->n_seg; ++k) {
        segment_energy(x, k);
        bend += x->seg_energy[k];
    }
    if (no_better_than(x, len, bend, &sums, bar, &f)) return f;
    for (k = 0; k < x->n_seg; ++k) {
        phf_sample_sums s;
        segment_terms_memo(x, k, &s);
        sums.violation += s.violation;
        sums.violated |= s.violated;
        sums.radar += s.radar;
        if (k + 1 < x->n_seg && no_better_than(x, len, bend, &sums, bar, &f)) return f;
    }
    x->cost.length = len;
    x->cost.bending = bend;
    x->cost.radar = sums.radar;
    x->cost.penalty = phf_plan_penalty_of(sums.violation, sums.violated);
    if (x->rate_misses > 0) x->cost.penalty += RATE_PENALTY * (phf_real)x->rate_misses;
    return phf_plan_fitness_from_cost(&x->cost, x->set);
}

static phf_real stage2_fitness(const phf_real *q, int dim, void *data)
{
    phf_plan_scratch *x = (phf_plan_scratch *)data;
    (void)dim;
    stage2_decode(x, q);
    return evaluate_path(x, -(phf_real)HUGE_VAL);
}

/* stage2_fitness where only a value above bar matters (the optimiser's
 * fitness_above): the same value when it is above bar. */
static phf_real stage2_fitness_above(const phf_real *q, int dim, phf_real bar, void *data)
{
    phf_plan_scratch *x = (phf_plan_scratch *)data;
    (void)dim;
    stage2_decode(x, q);
    return evaluate_path(x, bar);
}

phf_status phf_plan_stage2(phf_plan_workspace *ws, phf_plan_result *res)
{
    phf_plan_scratch *x = &ws->scratch;
    const phf_waypoint *warm = phf_plan_usable_warm_start(x);
    phf_real guess[PHF_MAX_DIM];
    int dim = stage2_dim(x), j;
    phf_status st;
    stage2_box(x, ws->problem.lower, ws->problem.upper, guess);
    if (warm) {
        int i;
        for (i = 0; i < x->n; ++i) {
            int k = stage2_index(x, i);
            guess[k] = warm[i].m;
            if (i > 0 && i + 1 < x->n) {
                guess[k + 1] = warm[i].heading;
                if (x->pieces > 1) guess[k + 2] = warm[i].kappa;
            }
        }
    }
    for (j = 0; j < dim; ++j) guess[j] = phf_clamp(guess[j], ws->problem.lower[j], ws->problem.upper[j]);
    for (j = 0; j + 1 < x->n; ++j) x->memo[j].valid = 0;   /* stage 1 moved the waypoints */
    for (j = 0; j < x->n; ++j) x->end_valid[j] = 0;
    /* Stage 1's screen is done with: per leg, the rectangles near a box
     * round the (now fixed) waypoints and whether it is inside the area,
     * at segment_terms' clearance and margin. */
    phf_leg_screen_build_curves(&x->screen, &x->sc->map, x->p, x->n, SCREEN_ALONG, SCREEN_ACROSS,
                                x->sc->formation.safety_radius + CLEARANCE_MARGIN, PHF_R(0.0));
    if ((st = phf_plan_run_stage(ws, 2, stage2_fitness, stage2_fitness_above, dim, guess, res)) != PHF_OK) return st;
    stage2_decode(x, ws->opt_result.x);
    (void)evaluate_path(x, -(phf_real)HUGE_VAL);   /* leaves the best path's segments and cost in x */
    return PHF_OK;
}
