/* test_core.c -- status strings, version, PCG32 against its published vectors. */
#include "check_util.h"

START_TEST(status_strings_are_distinct_and_total)
{
    static const phf_status all[] = {
        PHF_OK, PHF_E_NULL, PHF_E_BAD_ARG, PHF_E_NONFINITE, PHF_E_CAPACITY,
        PHF_E_DEGENERATE, PHF_E_INFEASIBLE, PHF_E_UNREACHABLE, PHF_E_NOT_FOUND,
        PHF_E_NO_CONVERGENCE, PHF_E_STOPPED, PHF_E_BLOCKED };
    size_t n = sizeof all / sizeof all[0], i, j;
    ck_assert_int_eq(PHF_OK, 0);
    for (i = 0; i < n; ++i) {
        if (i > 0) ck_assert_int_lt(all[i], 0);
        ck_assert_str_ne(phf_status_str(all[i]), "unknown status");
        ck_assert_str_ne(phf_status_name(all[i]), "PHF_E_UNKNOWN");
        for (j = 0; j < i; ++j) {
            ck_assert_str_ne(phf_status_str(all[i]), phf_status_str(all[j]));
            ck_assert_str_ne(phf_status_name(all[i]), phf_status_name(all[j]));
        }
    }
    ck_assert_str_eq(phf_status_str((phf_status)-999), "unknown status");
    ck_assert_str_eq(phf_status_name(PHF_E_CAPACITY), "PHF_E_CAPACITY");
}
END_TEST

START_TEST(version_matches_header)
{
    ck_assert_int_eq(phf_abi_version(), PHF_ABI_VERSION);
    ck_assert_str_eq(phf_version(), PHF_VERSION_STRING);
}
END_TEST

/* pcg-c-basic's pcg32-demo, seed 42, stream 54, round 1 (pcg-random.org). */
START_TEST(pcg32_reference_vector)
{
    static const uint32_t expect[6] = { 0xa15c02b7u, 0x7b47f409u, 0xba1d3330u,
                                        0x83d2f293u, 0xbfa4784bu, 0xcbed606eu };
    static const char coins[] = "HHTTTHTHHHTHTTTHHHHHTTTHHHTHTHTHTTHTTTHHHHHHTTTTHHTTTTTHTTTTTTTHT";
    static const int rolls[33] = { 3, 4, 1, 1, 2, 2, 3, 2, 4, 3, 2, 4, 3, 3, 5, 2, 3,
                                   1, 3, 1, 5, 1, 4, 1, 5, 6, 4, 6, 6, 2, 6, 3, 3 };
    phf_rng r;
    int i;
    phf_rng_seed(&r, 42u, 54u);
    for (i = 0; i < 6; ++i) ck_assert_uint_eq(phf_rng_next(&r), expect[i]);
    for (i = 0; i < 65; ++i) ck_assert_int_eq(phf_rng_below(&r, 2u) ? 'H' : 'T', coins[i]);
    for (i = 0; i < 33; ++i) ck_assert_int_eq((int)phf_rng_below(&r, 6u) + 1, rolls[i]);
}
END_TEST

START_TEST(uniform_is_in_unit_interval_with_the_right_mean)
{
    phf_rng r;
    double sum = 0.0, lo = 1.0, hi = 0.0;
    int i, n = 200000;
    phf_rng_seed(&r, 7u, 1u);
    for (i = 0; i < n; ++i) {
        double u = phf_rng_uniform(&r);
        ck_assert(u >= 0.0 && u < 1.0);
        sum += u; lo = fmin(lo, u); hi = fmax(hi, u);
    }
    /* Mean of n uniforms: standard error 1/sqrt(12 n) ~ 6.5e-4; allow 5 sigma. */
    ck_assert_close(sum / n, 0.5, 5.0 / sqrt(12.0 * n));
    ck_assert(lo < 1e-4 && hi > 1.0 - 1e-4);
    ck_assert(phf_rng_range(&r, 2.0, 2.0) == 2.0);
    for (i = 0; i < 1000; ++i) {
        phf_real x = phf_rng_range(&r, -3.0, 5.0);
        ck_assert(x >= -3.0 && x < 5.0);
    }
    ck_assert_uint_eq(phf_rng_below(&r, 0u), 0u);
}
END_TEST

START_TEST(different_seeds_and_streams_differ)
{
    phf_rng a, b, c;
    phf_rng_seed(&a, 1u, 0u);
    phf_rng_seed(&b, 2u, 0u);
    phf_rng_seed(&c, 1u, 1u);
    ck_assert_uint_ne(phf_rng_next(&a), phf_rng_next(&b));
    phf_rng_seed(&a, 1u, 0u);
    ck_assert_uint_ne(phf_rng_next(&a), phf_rng_next(&c));
}
END_TEST

/* A NULL generator is safe (phf_rng.h): nothing drawn, 0 or NaN. */
START_TEST(rng_null_is_safe)
{
    phf_rng_seed(NULL, 1u, 2u);
    ck_assert_uint_eq(phf_rng_next(NULL), 0u);
    ck_assert_uint_eq(phf_rng_below(NULL, 6u), 0u);
    ck_assert(isnan(phf_rng_uniform(NULL)));
    ck_assert(isnan(phf_rng_range(NULL, 0.0, 1.0)));
}
END_TEST

START_TEST(capacities_match_the_config)
{
    phf_capacities c;
    ck_assert_status(phf_get_capacities(NULL), PHF_E_NULL);
    ck_assert_ok(phf_get_capacities(&c));
    ck_assert_int_eq(c.max_slots, PHF_MAX_SLOTS);
    ck_assert_int_eq(c.max_obstacles, PHF_MAX_OBSTACLES);
    ck_assert_int_eq(c.max_radars, PHF_MAX_RADARS);
    ck_assert_int_eq(c.dt_max_points, PHF_DT_MAX_POINTS);
    ck_assert_int_eq(c.max_graph_vertices, PHF_MAX_GRAPH_VERTICES);
    ck_assert_int_eq(c.max_waypoints, PHF_MAX_WAYPOINTS);
    ck_assert_int_eq(c.max_dim, PHF_MAX_DIM);
    ck_assert_int_eq(c.max_generations, PHF_MAX_GENERATIONS);
    ck_assert_int_eq(c.real_size, (int)sizeof(phf_real));
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("core");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, status_strings_are_distinct_and_total);
    tcase_add_test(tc, version_matches_header);
    tcase_add_test(tc, capacities_match_the_config);
    tcase_add_test(tc, pcg32_reference_vector);
    tcase_add_test(tc, uniform_is_in_unit_interval_with_the_right_mean);
    tcase_add_test(tc, different_seeds_and_streams_differ);
    tcase_add_test(tc, rng_null_is_safe);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
