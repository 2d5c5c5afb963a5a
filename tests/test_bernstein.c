/* test_bernstein.c -- Bernstein polynomials against power-basis truth. */
#include "check_util.h"
#include <limits.h>
#include "phf/phf_bernstein.h"

/* A random polynomial given by its power-basis coefficients, converted to
 * Bernstein form by the test's own formula: c_i = sum_j C(i,j)/C(n,j) a_j. */
static double binom(int n, int k)
{
    double r = 1.0;
    int i;
    for (i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

static void from_power(const double *a, int n, phf_bpoly *p)
{
    int i, j;
    p->degree = n;
    for (i = 0; i <= n; ++i) {
        double s = 0.0;
        for (j = 0; j <= i; ++j) s += binom(i, j) / binom(n, j) * a[j];
        p->c[i] = s;
    }
}

static double horner(const double *a, int n, double t)
{
    double s = 0.0;
    int i;
    for (i = n; i >= 0; --i) s = s * t + a[i];
    return s;
}

static void random_power(phf_rng *r, int n, double *a)
{
    int i;
    for (i = 0; i <= n; ++i) a[i] = test_uniform(r, -2.0, 2.0);
}

START_TEST(eval_matches_power_basis)
{
    phf_rng r;
    double a[PHF_BPOLY_MAX_DEGREE + 1];
    phf_bpoly p;
    int trial, k;
    phf_rng_seed(&r, 21u, 0u);
    for (trial = 0; trial < 200; ++trial) {
        int n = (int)phf_rng_below(&r, 13);
        random_power(&r, n, a);
        from_power(a, n, &p);
        for (k = 0; k <= 20; ++k) {
            double t = k / 20.0;
            ck_assert_close(phf_bpoly_eval(&p, t), horner(a, n, t), 1e-11);
        }
    }
}
END_TEST

START_TEST(mul_lincomb_elevate_deriv_restrict_are_exact_operations)
{
    phf_rng r;
    double a[PHF_BPOLY_MAX_DEGREE + 1], b[PHF_BPOLY_MAX_DEGREE + 1];
    phf_bpoly pa, pb, q;
    int trial, k;
    phf_rng_seed(&r, 22u, 0u);
    for (trial = 0; trial < 100; ++trial) {
        int m = (int)phf_rng_below(&r, 9), n = (int)phf_rng_below(&r, 9);
        double t0 = test_uniform(&r, 0.0, 0.5), t1 = test_uniform(&r, 0.5, 1.0);
        random_power(&r, m, a); random_power(&r, n, b);
        from_power(a, m, &pa); from_power(b, n, &pb);
        for (k = 0; k <= 10; ++k) {
            double t = k / 10.0, h = 1e-6;
            ck_assert_ok(phf_bpoly_mul(&pa, &pb, &q));
            ck_assert_int_eq(q.degree, m + n);
            ck_assert_close(phf_bpoly_eval(&q, t), horner(a, m, t) * horner(b, n, t), 1e-10);
            ck_assert_ok(phf_bpoly_lincomb(2.0, &pa, -3.0, &pb, &q));
            ck_assert_close(phf_bpoly_eval(&q, t), 2.0 * horner(a, m, t) - 3.0 * horner(b, n, t), 1e-10);
            ck_assert_ok(phf_bpoly_elevate(&pa, m + 5, &q));
            ck_assert_close(phf_bpoly_eval(&q, t), horner(a, m, t), 1e-11);
            phf_bpoly_deriv(&pa, &q);
            ck_assert_close(phf_bpoly_eval(&q, t),
                            (horner(a, m, t + h) - horner(a, m, t - h)) / (2 * h), 1e-6);
            phf_bpoly_restrict(&pa, t0, t1, &q);
            ck_assert_close(phf_bpoly_eval(&q, t), horner(a, m, t0 + t * (t1 - t0)), 1e-11);
        }
    }
}
END_TEST

START_TEST(capacity_and_bad_arguments)
{
    phf_bpoly a, b, q;
    phf_bpoly_max_result res;
    a.degree = 13; b.degree = 12;
    memset(a.c, 0, sizeof a.c); memset(b.c, 0, sizeof b.c);
    ck_assert_status(phf_bpoly_mul(&a, &b, &q), PHF_E_CAPACITY);
    ck_assert_status(phf_bpoly_mul(NULL, &b, &q), PHF_E_NULL);
    ck_assert_status(phf_bpoly_elevate(&a, PHF_BPOLY_MAX_DEGREE + 1, &q), PHF_E_CAPACITY);
    ck_assert_status(phf_bpoly_elevate(&a, 3, &q), PHF_E_BAD_ARG);
    a.c[3] = NAN;
    ck_assert_status(phf_bpoly_max(&a, 1e-9, INFINITY, 100, &res), PHF_E_NONFINITE);
    a.c[3] = 0.0;
    ck_assert_status(phf_bpoly_max(&a, -1.0, INFINITY, 100, &res), PHF_E_BAD_ARG);
    ck_assert_status(phf_bpoly_max(&a, 1e-9, INFINITY, 0, &res), PHF_E_BAD_ARG);
    a.degree = -1;
    ck_assert_status(phf_bpoly_max(&a, 1e-9, INFINITY, 10, &res), PHF_E_BAD_ARG);
}
END_TEST

/* The void helpers are safe for any input (phf_bernstein.h): a degree
 * outside 0 .. PHF_BPOLY_MAX_DEGREE (a corrupt or mistyped struct: 40 used
 * to overrun eval's stack copy), a NULL pointer, or restrict's interval
 * outside 0 <= t0 <= t1 <= 1 give eval NaN and the others an output of
 * degree -1, which every function refuses in turn; nothing is read past
 * c[PHF_BPOLY_MAX_DEGREE].  phf_bpoly_max: a non-finite tol is
 * PHF_E_NONFINITE, as NaN and Inf inputs are everywhere else. */
START_TEST(helpers_are_safe_for_any_degree)
{
    static const int bad[] = { PHF_BPOLY_MAX_DEGREE + 1, 40, 1000000, -1, -40, INT_MIN, INT_MAX };
    static const double tr[][2] = { { -0.1, 0.5 }, { 0.5, 1.1 }, { 0.7, 0.3 }, { NAN, 0.5 }, { 0.0, NAN },
                                    { -INFINITY, 1.0 } };
    phf_bpoly p, q;
    phf_bpoly_max_result res;
    int i, k;
    memset(&p, 0, sizeof p);
    for (k = 0; k <= PHF_BPOLY_MAX_DEGREE; ++k) p.c[k] = 1.0 + k;
    for (i = 0; i < (int)(sizeof bad / sizeof bad[0]); ++i) {
        p.degree = bad[i];
        ck_assert(isnan(phf_bpoly_eval(&p, 0.5)));
        q.degree = 3;
        phf_bpoly_deriv(&p, &q);
        ck_assert_int_eq(q.degree, -1);
        ck_assert(isnan(phf_bpoly_eval(&q, 0.5)));
        q.degree = 3;
        phf_bpoly_restrict(&p, 0.25, 0.75, &q);
        ck_assert_int_eq(q.degree, -1);
        ck_assert_status(phf_bpoly_max(&q, 0.0, 0.0, 10, &res), PHF_E_BAD_ARG);
        ck_assert_status(phf_bpoly_lincomb(1.0, &q, 1.0, &q, &p), PHF_E_BAD_ARG);
        ck_assert_status(phf_bpoly_mul(&q, &q, &p), PHF_E_BAD_ARG);
        ck_assert_status(phf_bpoly_elevate(&q, 3, &p), PHF_E_BAD_ARG);
        p.degree = bad[i];
    }
    /* NULL: eval NaN, the others write nothing (or degree -1 where out is given). */
    ck_assert(isnan(phf_bpoly_eval(NULL, 0.5)));
    phf_bpoly_const(NULL, 1.0);
    phf_bpoly_deriv(NULL, NULL);
    phf_bpoly_restrict(NULL, 0.0, 1.0, NULL);
    q.degree = 3;
    phf_bpoly_deriv(NULL, &q);
    ck_assert_int_eq(q.degree, -1);
    q.degree = 3;
    phf_bpoly_restrict(NULL, 0.0, 1.0, &q);
    ck_assert_int_eq(q.degree, -1);
    p.degree = 4;
    phf_bpoly_deriv(&p, NULL);
    phf_bpoly_restrict(&p, 0.0, 1.0, NULL);
    /* restrict: an interval outside 0 <= t0 <= t1 <= 1 (or NaN) is refused;
     * the whole of it and a single point are not. */
    for (i = 0; i < (int)(sizeof tr / sizeof tr[0]); ++i) {
        q.degree = 3;
        phf_bpoly_restrict(&p, tr[i][0], tr[i][1], &q);
        ck_assert_int_eq(q.degree, -1);
    }
    phf_bpoly_restrict(&p, 0.0, 1.0, &q);
    ck_assert_int_eq(q.degree, 4);
    for (k = 0; k <= 4; ++k) ck_assert(!(q.c[k] < p.c[k]) && !(q.c[k] > p.c[k]));
    phf_bpoly_restrict(&p, 0.3, 0.3, &q);
    ck_assert_int_eq(q.degree, 4);
    for (k = 0; k <= 4; ++k) ck_assert_close(q.c[k], phf_bpoly_eval(&p, 0.3), 1e-14);
    /* The largest degree still works; the constant is degree 0. */
    p.degree = PHF_BPOLY_MAX_DEGREE;
    ck_assert(phf_isfinite(phf_bpoly_eval(&p, 0.5)));
    phf_bpoly_deriv(&p, &q);
    ck_assert_int_eq(q.degree, PHF_BPOLY_MAX_DEGREE - 1);
    phf_bpoly_const(&q, 2.5);
    ck_assert_int_eq(q.degree, 0);
    ck_assert_close(phf_bpoly_eval(&q, 0.3), 2.5, 0.0);
    /* A non-finite tol is PHF_E_NONFINITE; a negative one PHF_E_BAD_ARG. */
    p.degree = 4;
    ck_assert_status(phf_bpoly_max(&p, NAN, INFINITY, 100, &res), PHF_E_NONFINITE);
    ck_assert_status(phf_bpoly_max(&p, INFINITY, INFINITY, 100, &res), PHF_E_NONFINITE);
    ck_assert_status(phf_bpoly_max(&p, -1e-9, INFINITY, 100, &res), PHF_E_BAD_ARG);
    ck_assert_ok(phf_bpoly_max(&p, 1e-9, NAN, 100, &res));   /* a NaN threshold: none */
}
END_TEST

START_TEST(certified_max_brackets_the_dense_maximum)
{
    phf_rng r;
    double a[PHF_BPOLY_MAX_DEGREE + 1];
    phf_bpoly p;
    phf_bpoly_max_result res;
    int trial, k;
    phf_rng_seed(&r, 23u, 0u);
    for (trial = 0; trial < 300; ++trial) {
        int n = 1 + (int)phf_rng_below(&r, 16);
        double dense = -INFINITY;
        random_power(&r, n, a);
        from_power(a, n, &p);
        for (k = 0; k <= 20000; ++k) dense = fmax(dense, horner(a, n, k / 20000.0));
        ck_assert_ok(phf_bpoly_max(&p, 1e-9, INFINITY, 4096, &res));
        ck_assert(res.resolved);
        ck_assert_msg(res.upper >= dense - 1e-12, "upper %.17g < dense %.17g", res.upper, dense);
        ck_assert(res.attained <= res.upper);
        ck_assert(dense - res.attained <= 1e-8);        /* and close to the true maximum */
        ck_assert_close(res.attained, horner(a, n, res.t_attained), 1e-11);
        ck_assert(res.upper - dense <= 1e-6);   /* grid spacing 5e-5: |p''| h^2 / 8 <~ 2e-7 */
    }
}
END_TEST

/* 1 - K (t - t*)^2 peaks at 1 on a width of 2/sqrt(K) between the samples
 * of an 11-point grid, which sees only negative values. */
START_TEST(narrow_peak_between_samples_is_not_missed)
{
    double K = 1e4, ts = 0.55, a[3];
    phf_bpoly p;
    phf_bpoly_max_result res;
    int k;
    a[0] = 1.0 - K * ts * ts; a[1] = 2.0 * K * ts; a[2] = -K;
    from_power(a, 2, &p);
    for (k = 0; k <= 10; ++k) ck_assert(phf_bpoly_eval(&p, k / 10.0) < -20.0);
    ck_assert_ok(phf_bpoly_max(&p, 1e-12, INFINITY, 4096, &res));
    ck_assert(res.upper >= 1.0);
    ck_assert_close(res.attained, 1.0, 1e-9);
    ck_assert_close(res.t_attained, ts, 1e-4);
    /* As a sign question ("is p <= 0?"), it stops at the first positive value. */
    ck_assert_ok(phf_bpoly_max(&p, 1e-12, 0.0, 4096, &res));
    ck_assert(res.attained > 0.0 && res.upper >= res.attained);
}
END_TEST

START_TEST(threshold_answers_early_and_stays_certified)
{
    phf_rng r;
    double a[PHF_BPOLY_MAX_DEGREE + 1];
    phf_bpoly p;
    phf_bpoly_max_result full, quick;
    int trial;
    phf_rng_seed(&r, 24u, 0u);
    for (trial = 0; trial < 200; ++trial) {
        int n = 2 + (int)phf_rng_below(&r, 10);
        double thr = test_uniform(&r, -1.0, 3.0);
        random_power(&r, n, a);
        from_power(a, n, &p);
        ck_assert_ok(phf_bpoly_max(&p, 1e-10, INFINITY, 4096, &full));
        ck_assert_ok(phf_bpoly_max(&p, 1e-10, thr, 4096, &quick));
        ck_assert(quick.pieces <= full.pieces);
        ck_assert(quick.upper >= full.attained - 1e-12);            /* still an upper bound */
        if (full.attained > thr + 1e-9) ck_assert(quick.attained > thr);   /* violation found */
        if (full.upper < thr - 1e-9) ck_assert(quick.upper <= thr);        /* proven below */
    }
}
END_TEST

START_TEST(work_limit_keeps_the_bound_certified)
{
    double K = 1e6, ts = 0.3183, a[3];
    phf_bpoly p;
    phf_bpoly_max_result res;
    a[0] = 1.0 - K * ts * ts; a[1] = 2.0 * K * ts; a[2] = -K;
    from_power(a, 2, &p);
    ck_assert_ok(phf_bpoly_max(&p, 1e-12, INFINITY, 3, &res));
    ck_assert(res.pieces <= 3);
    ck_assert(res.upper >= 1.0);
    ck_assert(!res.resolved);
}
END_TEST

/* upper bounds the exact polynomial of the given coefficients, the
 * subdivision's own rounding included: p(t) = delta - (a (1 - t) - b t)^n
 * with a, b powers of two has the Bernstein coefficients
 * delta - a^(n-i) (-b)^i, exact here (spans of at most 51 bits), and its
 * maximum is delta, at the root t* = a / (a + b) = 1/3 or 2/3 of the
 * power.  Around t* the restricted coefficients are sums of terms up to
 * 1 that cancel to ~delta; without the bound on their rounding the upper
 * bound came out below delta (by an ulp) on some of these, and a sign
 * question (threshold 0) could have answered a wrong yes. */
START_TEST(max_bounds_the_exact_polynomial)
{
    static const int degrees[] = { 16, 20, 24 };
    static const double ab[][2] = { { 1.0, 0.5 }, { 0.5, 1.0 } };
    static const double deltas[] = { 0x1p-30, 0x1p-34, 0x1p-42, 0x1p-46, 0x1p-50 };
    int d, k, j, i;
    for (d = 0; d < 3; ++d)
        for (k = 0; k < 2; ++k)
            for (j = 0; j < 5; ++j) {
                phf_bpoly p;
                phf_bpoly_max_result res;
                int n = degrees[d];
                p.degree = n;
                for (i = 0; i <= n; ++i) {
                    double term = pow(ab[k][0], n - i) * pow(-ab[k][1], i);
                    p.c[i] = deltas[j] - term;
                    ck_assert(p.c[i] - deltas[j] == -term);   /* exact */
                }
                ck_assert_ok(phf_bpoly_max(&p, 0.0, INFINITY, 4096, &res));
                ck_assert_msg(res.upper >= deltas[j], "n %d, a %g, b %g: upper %a below the maximum %a", n,
                              ab[k][0], ab[k][1], res.upper, deltas[j]);
                ck_assert_ok(phf_bpoly_max(&p, 0.0, 0.0, 4096, &res));
                ck_assert_msg(res.upper > 0.0, "n %d, a %g, b %g, delta %a: p <= 0 proven", n, ab[k][0],
                              ab[k][1], deltas[j]);
            }
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("bernstein");
    TCase *tc = tcase_create("bernstein");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, eval_matches_power_basis);
    tcase_add_test(tc, mul_lincomb_elevate_deriv_restrict_are_exact_operations);
    tcase_add_test(tc, capacity_and_bad_arguments);
    tcase_add_test(tc, helpers_are_safe_for_any_degree);
    tcase_add_test(tc, certified_max_brackets_the_dense_maximum);
    tcase_add_test(tc, narrow_peak_between_samples_is_not_missed);
    tcase_add_test(tc, threshold_answers_early_and_stays_certified);
    tcase_add_test(tc, work_limit_keeps_the_bound_certified);
    tcase_add_test(tc, max_bounds_the_exact_polynomial);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
