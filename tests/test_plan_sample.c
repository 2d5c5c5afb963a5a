/* test_plan_sample.c -- the stage-2 fitness's sampled terms (src/phf_plan_sample.c,
 * internal): skipping the samples its screens prove add nothing must give
 * the sums of evaluating every sample.  The truth here evaluates all
 * N_p + 1 samples with the public API alone. */
#include "check_util.h"
#include "paper_scenarios.h"
#include "../src/phf_internal_plan.h"

#define MARGIN 0.01

/* Every sample, the documented way (phf_internal_plan.h); *n_radars (if
 * not NULL) gets how many radars' circles hold some UAV at some sample. */
static void sample_all(const phf_plan_scratch *x, const phf_ph5 *seg, phf_sample_sums *out, int *n_radars)
{
    const phf_formation *f = &x->sc->formation;
    const phf_threat_map *map = &x->sc->map;
    double klim = x->kappa_max * (1.0 - MARGIN);
    int np = x->np_seg, j, u, q, seen[PHF_MAX_RADARS] = { 0 };
    for (j = 0; j <= np; ++j) {
        phf_ph5_frame fr;
        double t = (double)j / np, w = ((j == 0 || j == np) ? 0.5 : 1.0) / np;
        ck_assert_ok(phf_ph5_eval_frame(seg, t, &fr));
        if (fabs(fr.kappa) > klim) {
            out->violated = 1;
            out->violation += (fabs(fr.kappa) - klim) / x->kappa_max;
        }
        for (u = 0; u < f->n_slots; ++u) {
            phf_uav_limits lim = f->uav[u];
            phf_uav_state us;
            phf_real v;
            int which;
            phf_vec2 sl = f->slot[u], pos;
            lim.speed_min *= 1.0 + 0.5 * MARGIN;
            lim.speed_max *= 1.0 - 0.5 * MARGIN;
            lim.turn_rate_max *= 1.0 - MARGIN;
            if (phf_uav_rates(sl, f->speed, fr.kappa, fr.dkappa_ds, &us.speed, &us.turn_rate) != PHF_OK) {
                out->violated = 1;
                out->violation += 1.0;
                continue;
            }
            ck_assert_ok(phf_uav_limits_violation(&lim, &us, &v, &which));
            if (v > 0.0) {
                out->violated = 1;
                out->violation += v;
            }
            pos.x = fr.pos.x + sl.x * fr.tangent.x - sl.y * fr.tangent.y;
            pos.y = fr.pos.y + sl.x * fr.tangent.y + sl.y * fr.tangent.x;
            for (q = 0; q < map->n_radars; ++q) {
                const phf_radar *rd = &map->radar[q];
                double dx = pos.x - rd->center.x, dy = pos.y - rd->center.y, d2 = dx * dx + dy * dy;
                if (d2 < rd->radius * rd->radius) {
                    seen[q] = 1;
                    d2 = fmax(d2, PHF_PLAN_RADAR_D_MIN * PHF_PLAN_RADAR_D_MIN);
                    out->radar += w * fr.sigma * (us.speed / f->speed) / (d2 * d2);   /* ds_uav / ds */
                }
            }
        }
    }
    if (n_radars)
        for (q = 0, *n_radars = 0; q < map->n_radars; ++q) *n_radars += seen[q];
}

/* The certified verdict (phf_verify): is every limit, tightened by
 * `margin` as the planner tightens them, kept over the whole segment? */
static int certified_within(const phf_scenario *sc, const phf_ph5 *seg, double kappa_max, double margin)
{
    const phf_formation *f = &sc->formation;
    phf_check ck;
    int u;
    ck_assert_ok(phf_verify_curvature(seg->w, kappa_max * (1.0 - margin), &ck));
    if (!ck.ok) return 0;
    for (u = 0; u < f->n_slots; ++u) {
        const phf_uav_limits *l = &f->uav[u];
        ck_assert_ok(phf_verify_uav(seg->w, f->slot[u], f->speed, l->speed_min * (1.0 + 0.5 * margin),
                                    l->speed_max * (1.0 - 0.5 * margin), l->turn_rate_max * (1.0 - margin), &ck));
        if (!ck.ok) return 0;
    }
    return 1;
}

/* A random Hermite segment from p0 (km) along a random direction: chord
 * 2 .. 30 km times `scale`, end headings within 1.2 rad of the chord,
 * moduli 0.3 .. 1.6 chords; 0 when phf_ph5_hermite refuses the data. */
static int random_segment(phf_rng *rng, phf_vec2 p0, double scale, phf_ph5 *seg)
{
    double len = scale * test_uniform(rng, 2.0, 30.0), dir = test_uniform(rng, -PHF_PI, PHF_PI);
    double th0 = dir + test_uniform(rng, -1.2, 1.2), th1 = dir + test_uniform(rng, -1.2, 1.2);
    phf_vec2 p1;
    p1.x = p0.x + len * cos(dir);
    p1.y = p0.y + len * sin(dir);
    return phf_ph5_hermite(p0, th0, len * test_uniform(rng, 0.3, 1.6), p1, th1, len * test_uniform(rng, 0.3, 1.6),
                           seg) == PHF_OK;
}

/* Random Hermite segments around the paper's map: some cross radars, some
 * turn too hard for the formation, most do neither.  The fast sums are
 * those of every sample, except that a limit excess the samples miss may
 * be found between them: then the fast violation is larger, and the
 * certified check confirms that the segment does exceed the tightened
 * limits somewhere.  The screen's bounds are checked through these sums:
 * loosening any of them (the curvature's or the rate's, cheap or tight)
 * by 10 % lets a segment with a sampled excess pass unsampled here. */
START_TEST(test_screened_sums_equal_full_sums)
{
    static phf_plan_scratch x;
    phf_scenario sc;
    phf_plan_settings set;
    phf_rng rng;
    int trial, n_violated = 0, n_radar = 0, n_clean = 0, n_mixed = 0, n_between = 0, n_hidden = 0, n_caught = 0;
    int n_two = 0;
    static const int nps[4] = { 50, 7, 2, 64 };
    paper_pose_fill[0](&sc, &set);
    phf_rng_seed(&rng, 42u, 7u);
    memset(&x, 0, sizeof x);
    x.sc = &sc;
    for (trial = 0; trial < 4000; ++trial) {
        phf_sample_sums fast = { 0.0, 0, 0.0 }, full = { 0.0, 0, 0.0 };
        int radars_hit;
        phf_vec2 p0;
        phf_ph5 seg;
        const phf_radar *rd = &sc.map.radar[phf_rng_below(&rng, (uint32_t)sc.map.n_radars)];
        p0.x = rd->center.x + test_uniform(&rng, -15.0, 15.0);
        p0.y = rd->center.y + test_uniform(&rng, -15.0, 15.0);
        if (!random_segment(&rng, p0, 1.0, &seg)) continue;
        x.kappa_max = test_uniform(&rng, 0.05, 1.0);
        x.np_seg = nps[trial % 4];
        phf_plan_sample_setup(&x);
        phf_plan_sample_segment(&x, &seg, &fast);
        sample_all(&x, &seg, &full, &radars_hit);
        if (fast.violation > full.violation * (1.0 + 1e-12)) {
            /* found between the samples: a real excess (not a false alarm) */
            ck_assert_int_eq(fast.violated, 1);
            ck_assert_msg(!certified_within(&sc, &seg, x.kappa_max, MARGIN), "trial %d: excess the verifier denies",
                          trial);
            ++n_between;
        } else {
            ck_assert_int_eq(fast.violated, full.violated);
            ck_assert_rel(fast.violation, full.violation, 1e-12);
        }
        /* A segment breaking the true limits where no sample shows it. */
        if (!full.violated && !certified_within(&sc, &seg, x.kappa_max, 0.0)) {
            ++n_hidden;
            n_caught += fast.violated;
        }
        /* Positions come from the power form there, de Casteljau here: the
         * same to ~1e-15 of the segment's extent, which 1 / d^4 amplifies
         * by 4 (extent / d) near a radar's centre. */
        ck_assert_rel(fast.radar, full.radar, 1e-10);
        n_violated += full.violated;
        n_radar += full.radar > 0.0;
        n_clean += !full.violated && full.radar == 0.0;
        n_mixed += full.violated && full.radar > 0.0;
        n_two += radars_hit >= 2;
    }
    /* Every kind of segment was seen, so the equalities above meant something. */
    ck_assert_int_gt(n_violated, 200);
    ck_assert_int_gt(n_radar, 200);
    ck_assert_int_gt(n_clean, 200);
    ck_assert_int_gt(n_mixed, 50);
    /* Segments in two circles: each piece and sample keeps its own set of
     * radars in reach, so these check that no set loses a radar. */
    ck_assert_int_gt(n_two, 20);
    /* Excesses between the samples were found, and every segment that
     * breaks the true limits where no sample shows it was penalised. */
    ck_assert_int_gt(n_between, 20);
    ck_assert_int_gt(n_hidden, 3);
    ck_assert_int_eq(n_caught, n_hidden);
}
END_TEST

/* The same comparison with every length scaled by 2^s (the slots too) and
 * the limits by 2^-s, so that kappa, the turn rates and the speeds are
 * those of the unscaled problem times exact powers of two: at 2^170 ..
 * 2^190 the screen's degree-16 products would overflow (a bound too
 * small, which proved segments with a sampled excess) unless they are
 * refused.  Checked: no sampled excess is ever skipped. */
START_TEST(test_screens_hold_at_huge_scales)
{
    static phf_plan_scratch x;
    phf_scenario sc, base;
    phf_plan_settings set;
    phf_rng rng;
    int trial, u, n_violated = 0;
    paper_pose_fill[0](&base, &set);
    phf_rng_seed(&rng, 43u, 7u);
    memset(&x, 0, sizeof x);
    x.sc = &sc;
    for (trial = 0; trial < 1500; ++trial) {
        phf_sample_sums fast = { 0.0, 0, 0.0 }, full = { 0.0, 0, 0.0 };
        double scale = ldexp(1.0, 170 + (int)phf_rng_below(&rng, 21u));
        phf_vec2 p0;
        phf_ph5 seg;
        sc = base;
        for (u = 0; u < sc.formation.n_slots; ++u) {
            sc.formation.slot[u].x *= scale;
            sc.formation.slot[u].y *= scale;
            sc.formation.uav[u].turn_rate_max /= scale;
        }
        p0.x = scale * test_uniform(&rng, -50.0, 50.0);
        p0.y = scale * test_uniform(&rng, -50.0, 50.0);
        if (!random_segment(&rng, p0, scale, &seg)) continue;
        x.kappa_max = test_uniform(&rng, 0.05, 1.0) / scale;
        x.np_seg = 50;
        phf_plan_sample_setup(&x);
        phf_plan_sample_segment(&x, &seg, &fast);
        sample_all(&x, &seg, &full, NULL);
        if (full.violated) ck_assert_int_eq(fast.violated, 1);
        ck_assert_msg(fast.violation >= full.violation * (1.0 - 1e-10), "trial %d: a sampled excess %.17g skipped (%.17g)",
                      trial, full.violation, fast.violation);
        n_violated += full.violated;
    }
    ck_assert_int_gt(n_violated, 100);
}
END_TEST

Suite *make_suite(void);
Suite *make_suite(void)
{
    Suite *s = suite_create("plan_sample");
    TCase *tc = tcase_create("screens");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_screened_sums_equal_full_sums);
    tcase_add_test(tc, test_screens_hold_at_huge_scales);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
