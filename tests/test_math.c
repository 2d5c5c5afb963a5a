/* test_math.c -- our own sin/cos/atan2 against glibc's libm (<= 2 ulp). */
#include <stdint.h>
#include <float.h>
#include "check_util.h"

/* Distance in units in the last place between two finite doubles. */
static int64_t ulp_distance(double a, double b)
{
    int64_t ia, ib;
    memcpy(&ia, &a, sizeof ia);
    memcpy(&ib, &b, sizeof ib);
    if (ia < 0) ia = INT64_MIN - ia;        /* map to a monotone integer line */
    if (ib < 0) ib = INT64_MIN - ib;
    return ia > ib ? ia - ib : ib - ia;
}

#define ck_assert_ulp(ours, ref, maxulp, arg) do {                                 \
        double o_ = (ours), r_ = (ref);                                             \
        ck_assert_msg(ulp_distance(o_, r_) <= (maxulp),                              \
                      "%s at %.17g: %.17g vs libm %.17g (%lld ulp)", #ours, (arg),     \
                      o_, r_, (long long)ulp_distance(o_, r_));                        \
    } while (0)

static void check_sincos_at(double x)
{
    phf_real s, c;
    ck_assert_ulp(phf_sin(x), sin(x), 2, x);
    ck_assert_ulp(phf_cos(x), cos(x), 2, x);
    phf_sincos(x, &s, &c);
    ck_assert(memcmp(&s, &(phf_real){ phf_sin(x) }, sizeof s) == 0);
    ck_assert(memcmp(&c, &(phf_real){ phf_cos(x) }, sizeof c) == 0);
}

START_TEST(sin_cos_within_2_ulp_of_libm)
{
    phf_rng r;
    int i;
    phf_rng_seed(&r, 11u, 0u);
    for (i = 0; i < 200000; ++i) check_sincos_at(test_uniform(&r, -7.0, 7.0));
    for (i = 0; i < 100000; ++i) check_sincos_at(test_uniform(&r, -1e6, 1e6));
    for (i = 0; i < 20000; ++i) check_sincos_at(ldexp(test_uniform(&r, -1.0, 1.0), -(int)phf_rng_below(&r, 60)));
    /* Near multiples of pi/2, where reduction cancels most bits. */
    for (i = -2000; i <= 2000; ++i) {
        double k = (double)i * 1.5707963267948966;
        check_sincos_at(k);
        check_sincos_at(nextafter(k, 1e9));
        check_sincos_at(nextafter(k, -1e9));
    }
}
END_TEST

START_TEST(sin_cos_special_values)
{
    ck_assert(isnan(phf_sin(NAN)) && isnan(phf_cos(NAN)));
    ck_assert(isnan(phf_sin(INFINITY)) && isnan(phf_cos(-INFINITY)));
    ck_assert(phf_sin(0.0) == 0.0 && !signbit(phf_sin(0.0)) && signbit(phf_sin(-0.0)));
    ck_assert(phf_cos(0.0) == 1.0);
    /* Huge arguments lose accuracy but stay bounded. */
    ck_assert(fabs(phf_sin(1e300)) <= 1.0 && fabs(phf_cos(-1e300)) <= 1.0);
}
END_TEST

START_TEST(atan2_within_2_ulp_of_libm)
{
    phf_rng r;
    int i;
    phf_rng_seed(&r, 12u, 0u);
    for (i = 0; i < 300000; ++i) {
        double y = test_uniform(&r, -100.0, 100.0), x = test_uniform(&r, -100.0, 100.0);
        ck_assert_ulp(phf_atan2(y, x), atan2(y, x), 2, y / x);
    }
    for (i = 0; i < 100000; ++i) {
        double y = ldexp(test_uniform(&r, -1.0, 1.0), (int)phf_rng_below(&r, 200) - 100);
        double x = ldexp(test_uniform(&r, -1.0, 1.0), (int)phf_rng_below(&r, 200) - 100);
        ck_assert_ulp(phf_atan2(y, x), atan2(y, x), 2, y / x);
    }
    /* Interval boundaries of the reduction. */
    {
        static const double edges[] = { 0.4375, 0.6875, 1.1875, 2.4375, 1.0, 3.7252902984e-09 };
        size_t k;
        for (k = 0; k < sizeof edges / sizeof edges[0]; ++k) {
            double e = edges[k];
            ck_assert_ulp(phf_atan2(e, 1.0), atan2(e, 1.0), 2, e);
            ck_assert_ulp(phf_atan2(nextafter(e, 0.0), 1.0), atan2(nextafter(e, 0.0), 1.0), 2, e);
            ck_assert_ulp(phf_atan2(-e, -1.0), atan2(-e, -1.0), 2, e);
        }
    }
}
END_TEST

START_TEST(atan2_special_values_follow_c99_annex_f)
{
    static const double v[] = { 0.0, -0.0, 1.0, -1.0, 1e-310, -1e300, INFINITY, -INFINITY };
    size_t i, j, n = sizeof v / sizeof v[0];
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            double ours = phf_atan2(v[i], v[j]), ref = atan2(v[i], v[j]);
            ck_assert_msg(ulp_distance(ours, ref) <= 1 && signbit(ours) == signbit(ref),
                          "atan2(%g, %g) = %.17g, libm %.17g", v[i], v[j], ours, ref);
        }
    ck_assert(isnan(phf_atan2(NAN, 1.0)) && isnan(phf_atan2(1.0, NAN)));
}
END_TEST

START_TEST(log_within_2_ulp_of_libm)
{
    phf_rng r;
    int i;
    phf_rng_seed(&r, 13u, 0u);
    /* every binade, normal and subnormal */
    for (i = 0; i < 300000; ++i) {
        double x = ldexp(test_uniform(&r, 0.5, 1.0), (int)phf_rng_below(&r, 2098) - 1073);
        ck_assert_ulp(phf_log(x), log(x), 2, x);
    }
    /* near 1, where the result is tiny and a relative error shows */
    for (i = 0; i < 100000; ++i) {
        double x = 1.0 + test_uniform(&r, -0.3, 0.42) * ldexp(1.0, -(int)phf_rng_below(&r, 50));
        ck_assert_ulp(phf_log(x), log(x), 2, x);
    }
    /* the reduction's boundary, sqrt(2), and the extremes */
    ck_assert_ulp(phf_log(1.4142135623730951), log(1.4142135623730951), 2, 1.4142135623730951);
    ck_assert_ulp(phf_log(nextafter(1.4142135623730951, 2.0)), log(nextafter(1.4142135623730951, 2.0)), 2, 1.4142135623730951);
    ck_assert_ulp(phf_log(DBL_MAX), log(DBL_MAX), 2, DBL_MAX);
    ck_assert_ulp(phf_log(4.9406564584124654e-324), log(4.9406564584124654e-324), 2, 4.9406564584124654e-324);
}
END_TEST

START_TEST(log_special_values)
{
    ck_assert(phf_log(1.0) == 0.0 && !signbit(phf_log(1.0)));
    ck_assert(isinf(phf_log(0.0)) && phf_log(0.0) < 0.0);
    ck_assert(isinf(phf_log(-0.0)) && phf_log(-0.0) < 0.0);
    ck_assert(isinf(phf_log(INFINITY)) && phf_log(INFINITY) > 0.0);
    ck_assert(isnan(phf_log(-1.0)) && isnan(phf_log(-INFINITY)) && isnan(phf_log(NAN)));
}
END_TEST

START_TEST(wrap_angle_lands_in_half_open_interval)
{
    phf_rng r;
    int i;
    phf_rng_seed(&r, 13u, 0u);
    for (i = 0; i < 100000; ++i) {
        double x = test_uniform(&r, -100.0, 100.0), w = phf_wrap_angle(x);
        ck_assert(w > -PHF_PI && w <= PHF_PI);
        ck_assert_close(sin(w), sin(x), 1e-12);
        ck_assert_close(cos(w), cos(x), 1e-12);
    }
    ck_assert(phf_wrap_angle(PHF_PI) <= PHF_PI && phf_wrap_angle(-PHF_PI) > -PHF_PI);
    ck_assert(isnan(phf_wrap_angle(INFINITY)));
}
END_TEST

/* phf_wrap_angle(x) = x - n PHF_TWO_PI exactly, n the integer that puts it
 * in (-pi, pi] (phf_math.h), for every finite x: x random over every
 * magnitude from 1e-3 to DBL_MAX, both signs (112 568 of 1e6 random x in
 * [1e6, 1e18] used to land outside (-pi, pi]).  The reference reduces in
 * long double, by fmodl (exact) and one exact correction, so it is the
 * exact x - n PHF_TWO_PI too (and a double); the identity sin/cos(wrap(x))
 * = sin/cos(x) checks it against the true 2 pi where PHF_TWO_PI's own error
 * (2.4e-16) times n stays small, up to |x| = 1e6. */
static double wrap_reference(double x)
{
    long double two_pi = (long double)PHF_TWO_PI, pi = (long double)PHF_PI;
    long double r = fmodl((long double)x, two_pi);
    if (r > pi) r -= two_pi;
    if (r <= -pi) r += two_pi;
    return (double)r;
}

START_TEST(wrap_angle_is_exact_at_every_magnitude)
{
    static const double special[] = { DBL_MAX, -DBL_MAX, 1e300, 3e300, 1e20, 1e17, 1e16, 1e15, 1e6,
                                      PHF_TWO_PI, -PHF_TWO_PI, 2.0 * PHF_TWO_PI, 3.0 * PHF_PI, -3.0 * PHF_PI,
                                      1e-300, 5e-324, 0.0 };
    phf_rng r;
    int i;
    phf_rng_seed(&r, 17u, 5u);
    for (i = 0; i < 400000; ++i) {
        double e = test_uniform(&r, -3.0, 308.25), m = test_uniform(&r, 1.0, 10.0);
        double x = (i & 1 ? -1.0 : 1.0) * fmin(m * pow(10.0, e), DBL_MAX), w = phf_wrap_angle(x);
        if (i % 4 == 2) { x = test_uniform(&r, 1e6, 1e18); w = phf_wrap_angle(x); }
        ck_assert_msg(w > -PHF_PI && w <= PHF_PI, "wrap(%.17g) = %.17g", x, w);
        ck_assert_msg(!(w < wrap_reference(x)) && !(w > wrap_reference(x)),
                      "wrap(%.17g) = %.17g, exact %.17g", x, w, wrap_reference(x));
        if (fabs(x) <= 1e6) {
            ck_assert_close(sin(w), sin(x), 1e-10);
            ck_assert_close(cos(w), cos(x), 1e-10);
        }
    }
    for (i = 0; i < (int)(sizeof special / sizeof special[0]); ++i) {
        double w = phf_wrap_angle(special[i]), wn = phf_wrap_angle(-special[i]);
        ck_assert(w > -PHF_PI && w <= PHF_PI && wn > -PHF_PI && wn <= PHF_PI);
        ck_assert(!(w < wrap_reference(special[i])) && !(w > wrap_reference(special[i])));
        ck_assert(!(wn < wrap_reference(-special[i])) && !(wn > wrap_reference(-special[i])));
    }
    ck_assert(phf_wrap_angle(-PHF_PI) <= PHF_PI && phf_wrap_angle(-PHF_PI) >= PHF_PI);   /* -pi -> pi */
    ck_assert(isnan(phf_wrap_angle(-INFINITY)) && isnan(phf_wrap_angle(NAN)));
}
END_TEST

START_TEST(constants_are_the_nearest_doubles)
{
    ck_assert(PHF_PI == 3.141592653589793 && PHF_PI == acos(-1.0));
    ck_assert(PHF_HALF_PI == 0.5 * PHF_PI && PHF_TWO_PI == 2.0 * PHF_PI);
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("math");
    TCase *tc = tcase_create("math");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, sin_cos_within_2_ulp_of_libm);
    tcase_add_test(tc, sin_cos_special_values);
    tcase_add_test(tc, atan2_within_2_ulp_of_libm);
    tcase_add_test(tc, atan2_special_values_follow_c99_annex_f);
    tcase_add_test(tc, log_within_2_ulp_of_libm);
    tcase_add_test(tc, log_special_values);
    tcase_add_test(tc, wrap_angle_lands_in_half_open_interval);
    tcase_add_test(tc, wrap_angle_is_exact_at_every_magnitude);
    tcase_add_test(tc, constants_are_the_nearest_doubles);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
