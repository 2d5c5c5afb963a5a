/* test_geom.c -- threat map geometry against independent truth: distances by
 * a second formula and by minimising a convex function, curve clearance
 * against dense sampling, radar cost against adaptive quadrature. */
#include "check_util.h"
#include "phf/phf_geom.h"
#include "../src/phf_internal_geom.h"   /* the planner's screen and trusted-map variants */
#include "../src/phf_internal_screen.h" /* stage 2's per-leg regions */

/* Relative to the larger magnitude only (for values far below 1). */
#define assert_relative(a, b, rtol) \
    ck_assert_close((a), (b), (rtol) * fmax(fabs((double)(a)), fabs((double)(b))))

/* ---- Test-side geometry, written independently of the library ------------- */
static double pt_seg(double px, double py, double ax, double ay, double bx, double by)
{
    double dx = bx - ax, dy = by - ay, dd = dx * dx + dy * dy, t = 0.0;
    if (dd > 0.0) t = ((px - ax) * dx + (py - ay) * dy) / dd;
    if (t < 0.0) t = 0.0;
    if (t > 1.0) t = 1.0;
    return hypot(px - ax - t * dx, py - ay - t * dy);
}

static int inside(double x, double y, const phf_rect *r)
{
    return x >= r->xmin && x <= r->xmax && y >= r->ymin && y <= r->ymax;
}

/* Distance to the boundary as the least distance to the four edges; signed. */
static double sd_edges(double x, double y, const phf_rect *r)
{
    double d = pt_seg(x, y, r->xmin, r->ymin, r->xmax, r->ymin);
    d = fmin(d, pt_seg(x, y, r->xmax, r->ymin, r->xmax, r->ymax));
    d = fmin(d, pt_seg(x, y, r->xmax, r->ymax, r->xmin, r->ymax));
    d = fmin(d, pt_seg(x, y, r->xmin, r->ymax, r->xmin, r->ymin));
    return inside(x, y, r) ? -d : d;
}
static double dist_edges(double x, double y, const phf_rect *r) { return fmax(sd_edges(x, y, r), 0.0); }

/* Minimum over t in [0, 1] of a convex function of the segment point:
 * a coarse scan, then golden section around the best sample. */
typedef double (*point_fn)(double x, double y, const phf_rect *r);
static double seg_min(point_fn f, phf_vec2 a, phf_vec2 b, const phf_rect *r)
{
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double best = 1e300, bt = 0.0, lo, hi, x1, x2, f1, f2;
    int i;
    for (i = 0; i <= 200; ++i) {
        double t = i / 200.0, v = f(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), r);
        if (v < best) { best = v; bt = t; }
    }
    lo = fmax(0.0, bt - 0.005); hi = fmin(1.0, bt + 0.005);
    x1 = hi - g * (hi - lo); x2 = lo + g * (hi - lo);
    f1 = f(a.x + x1 * (b.x - a.x), a.y + x1 * (b.y - a.y), r);
    f2 = f(a.x + x2 * (b.x - a.x), a.y + x2 * (b.y - a.y), r);
    for (i = 0; i < 100; ++i) {
        if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(a.x + x1 * (b.x - a.x), a.y + x1 * (b.y - a.y), r); }
        else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(a.x + x2 * (b.x - a.x), a.y + x2 * (b.y - a.y), r); }
    }
    return fmin(best, fmin(f1, f2));
}

/* Bezier by the Bernstein basis directly (not de Casteljau). */
static double binom(int n, int k)
{
    double c = 1.0;
    int i;
    for (i = 1; i <= k; ++i) c = c * (n - k + i) / i;
    return c;
}
static void bez(const phf_vec2 *p, int n, double t, double *x, double *y, double *dx, double *dy)
{
    int deg = n - 1, i;
    *x = *y = 0.0;
    for (i = 0; i < n; ++i) {
        double b = binom(deg, i) * pow(t, i) * pow(1.0 - t, deg - i);
        *x += b * p[i].x; *y += b * p[i].y;
    }
    if (dx) {
        *dx = *dy = 0.0;
        for (i = 0; i + 1 < n; ++i) {
            double b = deg * binom(deg - 1, i) * pow(t, i) * pow(1.0 - t, deg - 1 - i);
            *dx += b * (p[i + 1].x - p[i].x); *dy += b * (p[i + 1].y - p[i].y);
        }
    }
}

static phf_rect rect(double x0, double y0, double x1, double y1)
{
    phf_rect r;
    r.xmin = x0; r.ymin = y0; r.xmax = x1; r.ymax = y1; r.type = PHF_RECT_OBSTACLE;
    return r;
}

static phf_rect random_rect(phf_rng *g)
{
    double cx = test_uniform(g, -5, 5), cy = test_uniform(g, -5, 5);
    double w = test_uniform(g, 0.0, 4.0), h = test_uniform(g, 0.0, 4.0);
    if (phf_rng_below(g, 10) == 0) w = 0.0;             /* degenerate: a segment or a point */
    return rect(cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2);
}

static phf_vec2 rpt(phf_rng *g, double lo, double hi)
{
    return phf_v2(test_uniform(g, lo, hi), test_uniform(g, lo, hi));
}

static void empty_map(phf_threat_map *m)
{
    memset(m, 0, sizeof *m);
    m->area[0] = -10; m->area[1] = -10; m->area[2] = 10; m->area[3] = 10;
}

/* ---- Point and segment distances ---------------------------------------------- */
START_TEST(point_rect_distance_matches_edge_formula)
{
    phf_rng g;
    int i;
    phf_rng_seed(&g, 11u, 1u);
    for (i = 0; i < 20000; ++i) {
        phf_rect r = random_rect(&g);
        phf_vec2 p = rpt(&g, -9, 9);
        phf_real d, s;
        if (i % 7 == 0) p.x = r.xmax;                   /* on a side line */
        ck_assert_ok(phf_point_rect_distance(p, &r, &d));
        ck_assert_ok(phf_point_rect_signed_distance(p, &r, &s));
        ck_assert_close(d, dist_edges(p.x, p.y, &r), 1e-12);
        ck_assert_close(s, sd_edges(p.x, p.y, &r), 1e-12);
        ck_assert(d >= 0.0);
    }
}
END_TEST

START_TEST(segment_rect_distance_matches_minimisation_and_sampling)
{
    phf_rng g;
    int i, k, hits = 0, inside_hits = 0;
    phf_rng_seed(&g, 12u, 1u);
    for (i = 0; i < 3000; ++i) {
        phf_rect r = random_rect(&g);
        phf_vec2 a = rpt(&g, -9, 9), b = rpt(&g, -9, 9);
        phf_real d, s;
        double len, smin = 1e300, ssmin = 1e300;
        if (i % 5 == 0) b = a;                          /* a point */
        if (i % 11 == 0) { a.y = r.ymax + 0.3; b.y = a.y; }   /* parallel to a side */
        len = hypot(b.x - a.x, b.y - a.y);
        ck_assert_ok(phf_segment_rect_distance(a, b, &r, &d));
        ck_assert_ok(phf_segment_rect_signed_distance(a, b, &r, &s));
        /* Second method: minimise the convex distance along the segment. */
        ck_assert_close(d, seg_min(dist_edges, a, b, &r), 1e-9);
        ck_assert_close(s, seg_min(sd_edges, a, b, &r), 1e-9);
        /* Dense sampling: the exact minimum is below every sample and within
         * half a step of the best (both distances are 1-Lipschitz). */
        for (k = 0; k <= 1000; ++k) {
            double t = k / 1000.0, x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
            smin = fmin(smin, dist_edges(x, y, &r));
            ssmin = fmin(ssmin, sd_edges(x, y, &r));
        }
        ck_assert(d <= smin + 1e-12 && d >= smin - 0.5 * len / 1000.0 - 1e-12);
        ck_assert(s <= ssmin + 1e-12 && s >= ssmin - 0.5 * len / 1000.0 - 1e-12);
        if (d < 1e-300) ++hits;
        if (s < 0.0) ++inside_hits;
    }
    ck_assert_int_gt(hits, 100);        /* the meeting case was exercised */
    ck_assert_int_gt(inside_hits, 100);
}
END_TEST

START_TEST(segment_clearance_on_random_maps_matches_brute_force)
{
    phf_rng g;
    phf_threat_map m;
    int i, j, n_clear = 0, n_viol = 0;
    phf_rng_seed(&g, 13u, 1u);
    for (i = 0; i < 400; ++i) {
        phf_vec2 a = rpt(&g, -9, 9), b = rpt(&g, -9, 9);
        phf_curve_check c;
        double best = 1e300, r = i % 10 == 0 ? 0.0 : test_uniform(&g, 0.0, 1.5);
        int bj = -1;
        empty_map(&m);
        m.n_rects = 1 + (int)phf_rng_below(&g, 6);
        for (j = 0; j < m.n_rects; ++j) {
            double d;
            m.rect[j] = random_rect(&g);
            m.rect[j].type = (int)phf_rng_below(&g, 2);
            d = seg_min(sd_edges, a, b, &m.rect[j]);
            if (d < best) { best = d; bj = j; }
        }
        ck_assert_ok(phf_segment_clearance(&m, a, b, r, &c));
        ck_assert_close(c.lower, best, 1e-9);
        ck_assert(c.lower <= c.upper && c.upper <= c.lower);
        ck_assert_int_ge(c.rect, 0);
        ck_assert_close(seg_min(sd_edges, a, b, &m.rect[c.rect]), seg_min(sd_edges, a, b, &m.rect[bj]), 1e-9);
        /* The witness point is where the signed distance is attained. */
        ck_assert_close(sd_edges(a.x + c.t * (b.x - a.x), a.y + c.t * (b.y - a.y), &m.rect[c.rect]), best, 1e-9);
        if (best > r + 1e-9) { ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR); ++n_clear; }
        if (best < r - 1e-9) { ck_assert_int_eq(c.verdict, PHF_VERDICT_VIOLATED); ++n_viol; }
    }
    ck_assert_int_gt(n_clear, 50);
    ck_assert_int_gt(n_viol, 50);
    /* No rectangle: clear, far. */
    empty_map(&m);
    {
        phf_curve_check c;
        ck_assert_ok(phf_segment_clearance(&m, phf_v2(0, 0), phf_v2(1, 1), 0.5, &c));
        ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR);
        ck_assert_int_eq(c.rect, -1);
        ck_assert(c.lower >= PHF_GEOM_FAR);
    }
}
END_TEST

START_TEST(area_slack_of_points_and_segments)
{
    phf_threat_map m;
    phf_curve_check c;
    phf_real s;
    empty_map(&m);
    m.area[0] = 0; m.area[1] = 0; m.area[2] = 130; m.area[3] = 90;
    ck_assert_ok(phf_point_area_slack(&m, phf_v2(10, 50), &s));
    ck_assert_close(s, 10.0, 1e-15);
    ck_assert_ok(phf_point_area_slack(&m, phf_v2(131, 50), &s));
    ck_assert_close(s, -1.0, 1e-15);
    ck_assert_ok(phf_segment_in_area(&m, phf_v2(10, 50), phf_v2(100, 89.5), 0.6, &c));
    ck_assert_int_eq(c.verdict, PHF_VERDICT_VIOLATED);
    ck_assert_close(c.upper, 0.5, 1e-12);
    ck_assert(c.t > 0.5);
    ck_assert_ok(phf_segment_in_area(&m, phf_v2(10, 50), phf_v2(100, 89.5), 0.4, &c));
    ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR);
    /* A segment through a corner region: the slack is concave, so the
     * minimum over samples is the minimum of the endpoints. */
    {
        phf_rng g;
        int i, k;
        phf_rng_seed(&g, 14u, 1u);
        for (i = 0; i < 500; ++i) {
            phf_vec2 a = rpt(&g, -20, 150), b = rpt(&g, -20, 150);
            double smin = 1e300;
            ck_assert_ok(phf_segment_in_area(&m, a, b, 0.0, &c));
            for (k = 0; k <= 100; ++k) {
                double t = k / 100.0, x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
                smin = fmin(smin, fmin(fmin(x, 130 - x), fmin(y, 90 - y)));
            }
            ck_assert_close(c.lower, smin, 1e-9);
            ck_assert_int_eq(c.verdict, smin < 0 ? PHF_VERDICT_VIOLATED : PHF_VERDICT_CLEAR);
        }
    }
}
END_TEST

/* ---- Certified curve tests ---------------------------------------------------- */
/* Dense sampling of the curve's signed distance to the map's rectangles,
 * refined around the best sample; an upper bound of the minimum that is
 * very close to it. */
static double curve_min_dist(const phf_threat_map *m, const phf_vec2 *p, int n, double *t_best)
{
    double best = 1e300, bt = 0.0, x, y;
    int i, j, k;
    for (k = 0; k <= 4000; ++k) {
        double t = k / 4000.0;
        bez(p, n, t, &x, &y, NULL, NULL);
        for (j = 0; j < m->n_rects; ++j) {
            double d = sd_edges(x, y, &m->rect[j]);
            if (d < best) { best = d; bt = t; }
        }
    }
    for (i = -50; i <= 50; ++i) {
        double t = bt + i * 5e-6;
        if (t < 0.0 || t > 1.0) continue;
        bez(p, n, t, &x, &y, NULL, NULL);
        for (j = 0; j < m->n_rects; ++j) best = fmin(best, sd_edges(x, y, &m->rect[j]));
    }
    if (t_best) *t_best = bt;
    return best;
}

static void random_curve(phf_rng *g, phf_vec2 *p, int n)
{
    phf_vec2 a = rpt(g, -8, 8), b = rpt(g, -8, 8);
    int i;
    for (i = 0; i < n; ++i) {
        double t = (double)i / (n - 1);
        p[i] = phf_v2(a.x + t * (b.x - a.x) + test_uniform(g, -3, 3), a.y + t * (b.y - a.y) + test_uniform(g, -3, 3));
    }
}

START_TEST(certified_clearance_never_claims_a_violated_curve_clear)
{
    phf_rng g;
    phf_threat_map m;
    int i, j, n_clear = 0, n_viol = 0, n_und = 0, n_margin = 0;
    phf_rng_seed(&g, 15u, 1u);
    for (i = 0; i < 600; ++i) {
        phf_vec2 p[6];
        phf_curve_check c, c2;
        int n = 2 + (int)phf_rng_below(&g, 5);
        double r = i % 10 == 0 ? 0.0 : test_uniform(&g, 0.0, 1.0), truth, x, y;
        random_curve(&g, p, n);
        empty_map(&m);
        m.n_rects = 1 + (int)phf_rng_below(&g, 4);
        for (j = 0; j < m.n_rects; ++j) m.rect[j] = random_rect(&g);
        truth = curve_min_dist(&m, p, n, NULL);
        ck_assert_ok(phf_bezier_clearance(&m, p, n, r, PHF_GEOM_MAX_DEPTH, &c));
        ck_assert(c.lower <= truth + 1e-12);
        if (c.verdict == PHF_VERDICT_CLEAR) {
            ck_assert_msg(truth >= r, "claimed clear: sampled %.17g < r %.17g", truth, r);
            ck_assert(c.lower >= r);
            ++n_clear;
        } else if (c.verdict == PHF_VERDICT_VIOLATED) {
            /* The witness really is closer than r. */
            ck_assert(c.upper < r && c.rect >= 0 && c.rect < m.n_rects);
            bez(p, n, c.t, &x, &y, NULL, NULL);
            ck_assert_close(sd_edges(x, y, &m.rect[c.rect]), c.upper, 1e-9);
            ++n_viol;
        } else {
            ck_assert_int_eq(c.verdict, PHF_VERDICT_UNDECIDED);
            ck_assert(c.lower < r && c.upper >= r);
            ++n_und;
        }
        /* With a margin either way the answer is decided. */
        if (truth > r + 1e-3) { ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR); ++n_margin; }
        if (truth < r - 1e-6) ck_assert_int_eq(c.verdict, PHF_VERDICT_VIOLATED);
        /* A shallow search may stay undecided, but never contradicts. */
        ck_assert_ok(phf_bezier_clearance(&m, p, n, r, 2, &c2));
        if (c2.verdict == PHF_VERDICT_CLEAR) ck_assert(truth >= r);
        if (c2.verdict == PHF_VERDICT_VIOLATED) ck_assert(truth < r + 1e-12);
        ck_assert(c2.lower <= truth + 1e-12);
    }
    ck_assert_int_gt(n_clear, 100);
    ck_assert_int_gt(n_viol, 100);
    ck_assert_int_gt(n_margin, 100);
    ck_assert_int_le(n_und, 5);
}
END_TEST

START_TEST(min_distance_brackets_the_sampled_minimum)
{
    phf_rng g;
    phf_threat_map m;
    int i, j, pieces = 0;
    phf_rng_seed(&g, 16u, 1u);
    for (i = 0; i < 300; ++i) {
        phf_vec2 p[6];
        phf_curve_check c;
        double truth;
        random_curve(&g, p, 6);
        empty_map(&m);
        m.n_rects = 1 + (int)phf_rng_below(&g, 5);
        for (j = 0; j < m.n_rects; ++j) m.rect[j] = random_rect(&g);
        truth = curve_min_dist(&m, p, 6, NULL);
        ck_assert_ok(phf_bezier_min_distance(&m, p, 6, 1e-6, PHF_GEOM_MAX_DEPTH, &c));
        ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR);
        ck_assert(c.lower <= truth + 1e-12);
        ck_assert(c.upper <= truth + 1e-6 + 1e-12);   /* upper <= lower + tol <= min + tol */
        {   /* the witness: a point of the curve at distance upper from rect */
            double x, y;
            bez(p, 6, c.t, &x, &y, NULL, NULL);
            ck_assert_close(sd_edges(x, y, &m.rect[c.rect]), c.upper, 1e-9);
        }
        ck_assert(c.upper - c.lower <= 1e-6);
        pieces += c.pieces;
    }
    ck_assert_int_gt(pieces, 300);
}
END_TEST

/* A curve that touches the r-inflated rectangle exactly. */
START_TEST(grazing_curves)
{
    phf_threat_map m;
    phf_curve_check c;
    phf_vec2 line[6], par[3];
    double shift[3] = { 0.0, -1e-6, 1e-6 };
    int i, k;
    empty_map(&m);
    m.n_rects = 1;
    m.rect[0] = rect(-0.5, 0.0, 0.5, 2.0);
    for (k = 0; k < 3; ++k) {
        /* Straight quintic along y = 2.5 (+ shift), unevenly parametrised. */
        static const double xs[6] = { -3.0, -2.5, -1.0, 0.25, 1.5, 3.0 };
        for (i = 0; i < 6; ++i) line[i] = phf_v2(xs[i], 2.5 + shift[k]);
        /* Parabola with its vertex at (0, 2.5 + shift). */
        par[0] = phf_v2(-1.0, 3.5 + shift[k]); par[1] = phf_v2(0.0, 1.5 + shift[k]); par[2] = phf_v2(1.0, 3.5 + shift[k]);
        ck_assert_ok(phf_bezier_clearance(&m, line, 6, 0.5, PHF_GEOM_MAX_DEPTH, &c));
        if (k == 0) {
            /* Exactly at the clearance: not violated, and the certified
             * lower bound is the clearance to within rounding. */
            ck_assert_int_ne(c.verdict, PHF_VERDICT_VIOLATED);
            ck_assert(c.lower <= 0.5 && c.lower > 0.5 - 1e-9 && c.upper >= 0.5);
        } else {
            ck_assert_int_eq(c.verdict, k == 1 ? PHF_VERDICT_VIOLATED : PHF_VERDICT_CLEAR);
        }
        /* The minimum itself, bracketed tightly, in a bounded number of pieces. */
        ck_assert_ok(phf_bezier_min_distance(&m, line, 6, 1e-9, PHF_GEOM_MAX_DEPTH, &c));
        ck_assert_msg(c.lower <= 0.5 + shift[k] + 1e-12 && c.upper >= 0.5 + shift[k] - 1e-12 && c.upper - c.lower < 2e-9, "k %d lower %.17g upper %.17g pieces %d", k, c.lower, c.upper, c.pieces);
        ck_assert_int_le(c.pieces, PHF_GEOM_MAX_PIECES);
        ck_assert_ok(phf_bezier_min_distance(&m, par, 3, 1e-9, PHF_GEOM_MAX_DEPTH, &c));
        ck_assert_msg(c.lower <= 0.5 + shift[k] + 1e-12 && c.upper >= 0.5 + shift[k] - 1e-12 && c.upper - c.lower < 2e-9, "k %d lower %.17g upper %.17g pieces %d", k, c.lower, c.upper, c.pieces);
        ck_assert_ok(phf_bezier_clearance(&m, par, 3, 0.5, PHF_GEOM_MAX_DEPTH, &c));
        if (k == 0) {
            /* Exactly at the clearance: not violated, and the certified
             * lower bound is the clearance to within rounding. */
            ck_assert_int_ne(c.verdict, PHF_VERDICT_VIOLATED);
            ck_assert(c.lower <= 0.5 && c.lower > 0.5 - 1e-9 && c.upper >= 0.5);
        } else {
            ck_assert_int_eq(c.verdict, k == 1 ? PHF_VERDICT_VIOLATED : PHF_VERDICT_CLEAR);
            if (k == 1) ck_assert_close(c.t, 0.5, 1e-3);
        }
    }
    /* Passing a corner diagonally at distance 0.5 + 1e-6: clear. */
    {
        double s = (0.5 + 1e-6) / sqrt(2.0);
        phf_vec2 d[4];
        for (i = 0; i < 4; ++i) {
            double u = -2.0 + 4.0 * i / 3.0;
            d[i] = phf_v2(0.5 + s + u, 2.0 + s - u);
        }
        ck_assert_ok(phf_bezier_clearance(&m, d, 4, 0.5, PHF_GEOM_MAX_DEPTH, &c));
        ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR);
    }
    /* The fat line: a straight quintic passing the corner diagonally, off
     * centre (its centroid's nearest point of the rectangle lies on the top
     * side, and its box overlaps the rectangle's), is settled by its
     * chord's normal alone, at depth 0 in one piece, when it keeps 1e-3
     * beyond r; 1e-3 inside r it is never clear, and violated when searched. */
    for (k = 0; k < 2; ++k) {
        double s = (0.5 + (k == 0 ? 1e-3 : -1e-3)) / sqrt(2.0);
        phf_vec2 d[6];
        for (i = 0; i < 6; ++i) {
            double u = -3.0 + 4.0 * i / 5.0;
            d[i] = phf_v2(0.5 + s + u, 2.0 + s - u);
        }
        ck_assert_ok(phf_bezier_clearance(&m, d, 6, 0.5, 0, &c));
        if (k == 0) {
            ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR);
            ck_assert_int_eq(c.pieces, 1);
            ck_assert_int_eq(phf_bezier_surely_clear(&m, d, 6, 0.5, 0.0, 0), 1);
        } else {
            ck_assert_int_ne(c.verdict, PHF_VERDICT_CLEAR);
            ck_assert_int_eq(phf_bezier_surely_clear(&m, d, 6, 0.5, 0.0, 0), 0);
            ck_assert_ok(phf_bezier_clearance(&m, d, 6, 0.5, PHF_GEOM_MAX_DEPTH, &c));
            ck_assert_int_eq(c.verdict, PHF_VERDICT_VIOLATED);
        }
    }
}
END_TEST

/* r = 0 forbids the interiors only, and violations report their depth. */
START_TEST(signed_clearance_reports_the_depth)
{
    phf_threat_map m;
    phf_curve_check c;
    phf_vec2 line[6], par[3];
    int i;
    empty_map(&m);
    m.n_rects = 2;
    m.rect[0] = rect(0, 0, 4, 2);
    m.rect[1] = rect(8, 8, 9, 9);
    ck_assert_ok(phf_segment_clearance(&m, phf_v2(-1, 1), phf_v2(5, 1), 0.0, &c));
    ck_assert_int_eq(c.verdict, PHF_VERDICT_VIOLATED);
    ck_assert_close(c.lower, -1.0, 1e-15);
    ck_assert_int_eq(c.rect, 0);
    ck_assert(c.t >= 2.0 / 6.0 - 1e-12 && c.t <= 4.0 / 6.0 + 1e-12);   /* where the depth is 1 */
    ck_assert_ok(phf_segment_clearance(&m, phf_v2(-1, 2), phf_v2(5, 2), 0.0, &c));
    ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR);               /* along a side */
    ck_assert_close(c.lower, 0.0, 0.0);
    for (i = 0; i < 6; ++i) line[i] = phf_v2(-1.0 + 6.0 * i / 5.0, 0.5 + 0.2 * i);
    ck_assert_ok(phf_bezier_clearance(&m, line, 6, 0.0, PHF_GEOM_MAX_DEPTH, &c));
    ck_assert_int_eq(c.verdict, PHF_VERDICT_VIOLATED);
    ck_assert(c.upper < 0.0);
    /* The deepest penetration, against the test's own minimisation along the
     * (straight) curve. */
    ck_assert_ok(phf_bezier_min_distance(&m, line, 6, 1e-9, PHF_GEOM_MAX_DEPTH, &c));
    {
        phf_vec2 a = line[0], b = line[5];
        double truth = seg_min(sd_edges, a, b, &m.rect[0]);
        ck_assert(c.lower <= truth + 1e-12 && c.upper >= truth - 1e-12 && c.upper - c.lower <= 2e-9);
        ck_assert(truth < -0.5);
    }
    /* A parabola touching the top side from above, at r = 0: not violated. */
    par[0] = phf_v2(1.0, 3.0); par[1] = phf_v2(2.0, 1.0); par[2] = phf_v2(3.0, 3.0);
    ck_assert_ok(phf_bezier_clearance(&m, par, 3, 0.0, PHF_GEOM_MAX_DEPTH, &c));
    ck_assert_int_ne(c.verdict, PHF_VERDICT_VIOLATED);
    par[1].y = 0.99;
    ck_assert_ok(phf_bezier_clearance(&m, par, 3, 0.0, PHF_GEOM_MAX_DEPTH, &c));
    ck_assert_int_eq(c.verdict, PHF_VERDICT_VIOLATED);
    /* A witness inside; never deeper than the vertex (y = 2 - 0.005 at t = 1/2). */
    ck_assert(c.upper < 0.0 && c.upper >= -0.005 - 1e-12);
    ck_assert(c.lower <= -0.005 + 1e-12);
}
END_TEST

START_TEST(bezier_in_area_against_sampling)
{
    phf_rng g;
    phf_threat_map m;
    int i, k, n_in = 0, n_out = 0;
    phf_rng_seed(&g, 17u, 1u);
    empty_map(&m);
    m.area[0] = -6; m.area[1] = -5; m.area[2] = 7; m.area[3] = 6;
    for (i = 0; i < 500; ++i) {
        phf_vec2 p[6];
        phf_curve_check c;
        double smin = 1e300, margin = test_uniform(&g, -0.5, 1.0), x, y;
        int n = 2 + (int)phf_rng_below(&g, 5);
        random_curve(&g, p, n);
        for (k = 0; k <= 4000; ++k) {
            bez(p, n, k / 4000.0, &x, &y, NULL, NULL);
            smin = fmin(smin, fmin(fmin(x + 6, 7 - x), fmin(y + 5, 6 - y)));
        }
        ck_assert_ok(phf_bezier_in_area(&m, p, n, margin, PHF_GEOM_MAX_DEPTH, &c));
        ck_assert(c.lower <= smin + 1e-12);
        if (c.verdict == PHF_VERDICT_CLEAR) { ck_assert(smin >= margin); ++n_in; }
        if (c.verdict == PHF_VERDICT_VIOLATED) {
            bez(p, n, c.t, &x, &y, NULL, NULL);
            ck_assert_close(fmin(fmin(x + 6, 7 - x), fmin(y + 5, 6 - y)), c.upper, 1e-9);
            ck_assert(c.upper < margin);
            ++n_out;
        }
        if (smin > margin + 1e-4) ck_assert_int_eq(c.verdict, PHF_VERDICT_CLEAR);
    }
    ck_assert_int_gt(n_in, 50);
    ck_assert_int_gt(n_out, 50);
}
END_TEST

/* The planner's screen (phf_bezier_surely_clear) skips witnesses and stops
 * early: it must give exactly the verdicts of the two public tests, on
 * curves of every degree, maps whose rectangles hug the curve (so that the
 * subdivision runs, at depths below and beyond the levels whose control
 * points are kept) or lie far, and never say clear when dense sampling
 * finds the curve closer than r or outside the area. */
static void rect_near_curve(phf_rng *g, const phf_vec2 *p, int n, double r, phf_rect *out)
{
    double x, y, w = test_uniform(g, 0.0, 2.0), h = test_uniform(g, 0.0, 2.0), gap = r + test_uniform(g, -0.3, 0.3);
    bez(p, n, test_uniform(g, 0.0, 1.0), &x, &y, NULL, NULL);
    switch (phf_rng_below(g, 4)) {
    case 0: *out = rect(x + gap, y - h / 2, x + gap + w, y + h / 2); break;
    case 1: *out = rect(x - gap - w, y - h / 2, x - gap, y + h / 2); break;
    case 2: *out = rect(x - w / 2, y + gap, x + w / 2, y + gap + h); break;
    default: *out = rect(x - w / 2, y - gap - h, x + w / 2, y - gap); break;
    }
}

/* Up to 8 rectangles, half of them about r from the curve. */
static void map_around_curve(phf_rng *g, const phf_vec2 *p, int n, double r, phf_threat_map *m)
{
    int j;
    empty_map(m);
    m->n_rects = (int)phf_rng_below(g, 9);
    for (j = 0; j < m->n_rects; ++j) {
        if (phf_rng_below(g, 2)) rect_near_curve(g, p, n, r, &m->rect[j]);
        else m->rect[j] = random_rect(g);
    }
}

START_TEST(screen_gives_the_verdicts_of_the_full_tests)
{
    static const int depths[4] = { 0, 2, 6, 12 };
    phf_rng g;
    phf_threat_map m;
    int i, j, k, agree[2] = { 0, 0 }, searched = 0;
    phf_rng_seed(&g, 41u, 3u);
    for (i = 0; i < 3000; ++i) {
        phf_vec2 p[8];
        phf_curve_check c, a;
        int n = 2 + (int)phf_rng_below(&g, 7), depth = depths[i % 4], full, fast;
        double r = i % 7 == 0 ? 0.0 : test_uniform(&g, 0.0, 1.0), margin = test_uniform(&g, -0.5, 1.0);
        random_curve(&g, p, n);
        map_around_curve(&g, p, n, r, &m);
        ck_assert_ok(phf_bezier_clearance(&m, p, n, r, depth, &c));
        ck_assert_ok(phf_bezier_in_area(&m, p, n, margin, depth, &a));
        full = c.verdict == PHF_VERDICT_CLEAR && a.verdict == PHF_VERDICT_CLEAR;
        fast = phf_bezier_surely_clear(&m, p, n, r, margin, depth);
        ck_assert_msg(fast == full, "case %d: screen %d, full tests %d (clearance %d, area %d)", i, fast, full,
                      c.verdict, a.verdict);
        agree[full] += 1;
        if (c.pieces > 0) ++searched;
        if (fast) {
            double x, y;
            for (k = 0; k <= 2000; ++k) {
                bez(p, n, k / 2000.0, &x, &y, NULL, NULL);
                ck_assert(fmin(fmin(x + 10, 10 - x), fmin(y + 10, 10 - y)) >= margin);
                for (j = 0; j < m.n_rects; ++j) ck_assert(sd_edges(x, y, &m.rect[j]) >= r);
            }
        }
    }
    ck_assert_int_gt(agree[0], 500);
    ck_assert_int_gt(agree[1], 500);
    ck_assert_int_gt(searched, 500);
    /* Bad arguments: not clear. */
    empty_map(&m);
    {
        phf_vec2 p[2] = { { 0.0, 0.0 }, { 1.0, 1.0 } };
        ck_assert_int_eq(phf_bezier_surely_clear(&m, p, 2, 0.1, 0.0, 6), 1);
        ck_assert_int_eq(phf_bezier_surely_clear(&m, p, 1, 0.1, 0.0, 6), 0);
        ck_assert_int_eq(phf_bezier_surely_clear(&m, p, 2, -0.1, 0.0, 6), 0);
        ck_assert_int_eq(phf_bezier_surely_clear(&m, p, 2, 0.1, 0.0, PHF_GEOM_MAX_DEPTH + 1), 0);
        ck_assert_int_eq(phf_bezier_surely_clear(NULL, p, 2, 0.1, 0.0, 6), 0);
        p[1].x = NAN;
        ck_assert_int_eq(phf_bezier_surely_clear(&m, p, 2, 0.1, 0.0, 6), 0);
    }
}
END_TEST

/* The planner's variants for a validated map give the public functions' values. */
static void same_violation(const phf_violation *a, const phf_violation *b)
{
    ck_assert(!(a->rect_worst < b->rect_worst) && !(a->rect_worst > b->rect_worst));
    ck_assert(!(a->rect_total < b->rect_total) && !(a->rect_total > b->rect_total));
    ck_assert(!(a->area_worst < b->area_worst) && !(a->area_worst > b->area_worst));
    ck_assert_int_eq(a->rect, b->rect);
}

START_TEST(trusted_violations_match_the_public_ones)
{
    phf_rng g;
    phf_threat_map m;
    phf_violation v, w;
    int i;
    phf_rng_seed(&g, 43u, 1u);
    for (i = 0; i < 300; ++i) {
        phf_vec2 p[8];
        int n = 2 + (int)phf_rng_below(&g, 7);
        double r = test_uniform(&g, 0.0, 1.0), margin = test_uniform(&g, -0.5, 1.0);
        random_curve(&g, p, n);
        map_around_curve(&g, p, n, r, &m);
        ck_assert_ok(phf_bezier_violation(&m, p, n, r, margin, 40, &v));
        ck_assert_ok(phf_bezier_violation_trusted(&m, p, n, r, margin, 40, &w));
        same_violation(&v, &w);
        ck_assert_ok(phf_polyline_violation(&m, p, n, r, margin, &v));
        ck_assert_ok(phf_polyline_violation_trusted(&m, p, n, r, margin, &w));
        same_violation(&v, &w);
    }
    ck_assert_int_eq(phf_bezier_violation_trusted(&m, NULL, 2, 0.1, 0.0, 4, &v), PHF_E_NULL);
}
END_TEST

/* ---- Graded violation --------------------------------------------------------- */
START_TEST(violation_is_the_exact_penetration_depth)
{
    phf_rng g;
    phf_threat_map m;
    phf_violation v;
    phf_vec2 pts[8];
    int i, j, k;
    empty_map(&m);
    m.n_rects = 2;
    m.rect[0] = rect(0, 0, 4, 2);
    m.rect[1] = rect(6, 6, 7, 7);
    /* A horizontal pass at height 2 + 0.5 - delta over the top: depth delta. */
    for (k = 0; k < 5; ++k) {
        double delta = 0.1 * k;
        pts[0] = phf_v2(-3, 2.5 - delta); pts[1] = phf_v2(7, 2.5 - delta);
        ck_assert_ok(phf_polyline_violation(&m, pts, 2, 0.5, 0.0, &v));
        ck_assert_close(v.rect_worst, delta, 1e-12);
        ck_assert_close(v.rect_total, delta, 1e-12);
        ck_assert_int_eq(v.rect, k == 0 ? -1 : 0);
    }
    /* Through the middle: r + half the height. */
    pts[0] = phf_v2(-3, 1); pts[1] = phf_v2(9, 1);
    ck_assert_ok(phf_polyline_violation(&m, pts, 2, 0.5, 0.0, &v));
    ck_assert_close(v.rect_worst, 1.5, 1e-12);
    /* r = 0 still sees a path through a rectangle (a touching box counts):
     * half the height, for the polyline and for the same line as a Bezier. */
    ck_assert_ok(phf_polyline_violation(&m, pts, 2, 0.0, 0.0, &v));
    ck_assert_close(v.rect_worst, 1.0, 1e-12);
    {
        phf_vec2 cubic[4];
        for (j = 0; j < 4; ++j) cubic[j] = phf_v2(-3 + 4 * j, 1);
        ck_assert_ok(phf_bezier_violation(&m, cubic, 4, 0.0, 0.0, 12, &v));
        ck_assert_close(v.rect_worst, 1.0, 1e-12);
    }
    /* Area: a vertex 0.3 outside with margin 0.2 -> 0.5. */
    pts[0] = phf_v2(-10.3, 0); pts[1] = phf_v2(-5, -5);
    ck_assert_ok(phf_polyline_violation(&m, pts, 2, 0.5, 0.2, &v));
    ck_assert_close(v.area_worst, 0.5, 1e-12);
    ck_assert_close(v.rect_worst, 0.0, 0.0);
    /* Random polylines against per-edge minimisation of the signed distance. */
    phf_rng_seed(&g, 18u, 1u);
    for (i = 0; i < 300; ++i) {
        double r = test_uniform(&g, 0.0, 1.0), worst = 0.0, total = 0.0;
        int n = 1 + (int)phf_rng_below(&g, 8);
        m.n_rects = 1 + (int)phf_rng_below(&g, 4);
        for (j = 0; j < m.n_rects; ++j) m.rect[j] = random_rect(&g);
        for (k = 0; k < n; ++k) pts[k] = rpt(&g, -9, 9);
        ck_assert_ok(phf_polyline_violation(&m, pts, n, r, 0.0, &v));
        for (j = 0; j < m.n_rects; ++j) {
            double wj = 0.0;
            for (k = 0; k < (n == 1 ? 1 : n - 1); ++k)
                wj = fmax(wj, r - seg_min(sd_edges, pts[k], pts[n == 1 ? 0 : k + 1], &m.rect[j]));
            worst = fmax(worst, wj);
            total += wj;
        }
        ck_assert_close(v.rect_worst, worst, 1e-9);
        ck_assert_close(v.rect_total, total, 1e-9);
    }
}
END_TEST

START_TEST(bezier_violation_is_the_inscribed_polyline_and_agrees_with_the_certificate)
{
    phf_rng g;
    phf_threat_map m;
    int i, j, k;
    phf_rng_seed(&g, 19u, 1u);
    for (i = 0; i < 300; ++i) {
        phf_vec2 p[6], pts[65];
        phf_violation v, w;
        phf_curve_check c;
        double r = test_uniform(&g, 0.0, 1.0), x, y;
        random_curve(&g, p, 6);
        empty_map(&m);
        m.n_rects = 1 + (int)phf_rng_below(&g, 4);
        for (j = 0; j < m.n_rects; ++j) m.rect[j] = random_rect(&g);
        for (k = 0; k <= 64; ++k) { bez(p, 6, k / 64.0, &x, &y, NULL, NULL); pts[k] = phf_v2(x, y); }
        ck_assert_ok(phf_bezier_violation(&m, p, 6, r, 0.3, 64, &v));
        ck_assert_ok(phf_polyline_violation(&m, pts, 65, r, 0.3, &w));
        ck_assert_close(v.rect_worst, w.rect_worst, 1e-9);
        ck_assert_close(v.rect_total, w.rect_total, 1e-9);
        ck_assert_close(v.area_worst, w.area_worst, 1e-9);
        /* A certified clear curve has no penetration (the chords lie in the hull
         * of the curve's pieces only approximately, so allow the chord sag). */
        ck_assert_ok(phf_bezier_clearance(&m, p, 6, r, PHF_GEOM_MAX_DEPTH, &c));
        if (c.verdict == PHF_VERDICT_VIOLATED && c.upper < r - 0.05) ck_assert(v.rect_worst > 0.0);
    }
}
END_TEST

/* The planner's clearance term (phf_bezier_screened_violation): clear
 * exactly when the screen says so, and otherwise the inscribed polyline's
 * violation by an independent dense evaluation of the documented rule:
 * every chord against every rectangle except those the certified test
 * proves at least r from the curve (each tested alone here), and the area
 * unless the certified area test passes.  Few chords (1, 3) make the rule
 * matter: a chord cuts the corner that the curve goes round. */
static double dense_chord_pen(const phf_vec2 *q, int n_chords, double r, const phf_rect *rc, double *closest)
{
    double worst = 0.0;
    int k;
    *closest = 1e300;
    for (k = 0; k < n_chords; ++k) {
        double d = seg_min(sd_edges, q[k], q[k + 1], rc);
        *closest = fmin(*closest, d);
        worst = fmax(worst, r - d);
    }
    return worst;
}

START_TEST(screened_violation_is_the_polyline_against_what_the_screen_could_not_prove)
{
    static const int depths[3] = { 0, 2, 6 }, chords[5] = { 1, 3, 17, 40, 50 };
    phf_rng g;
    phf_threat_map m, one;
    int i, j, k, n_clear = 0, n_pos = 0, n_excluded_pen = 0, n_zero_open = 0;
    phf_rng_seed(&g, 47u, 2u);
    for (i = 0; i < 1500; ++i) {
        phf_vec2 p[8], q[51];
        phf_violation v, full;
        phf_curve_check c;
        int n = 2 + (int)phf_rng_below(&g, 7), depth = depths[i % 3], nc = chords[(i / 3) % 5], clear;
        double r = i % 11 == 0 ? 0.0 : test_uniform(&g, 0.0, 1.0), margin = test_uniform(&g, -0.5, 1.0);
        double worst = 0.0, total = 0.0, area = 0.0, closest = 1e300, x, y;
        random_curve(&g, p, n);
        map_around_curve(&g, p, n, r, &m);
        ck_assert_ok(phf_bezier_screened_violation(&m, p, n, r, margin, depth, nc, NULL, &clear, &v));
        ck_assert_int_eq(clear, phf_bezier_surely_clear(&m, p, n, r, margin, depth));
        for (k = 0; k <= nc; ++k) { bez(p, n, (double)k / nc, &x, &y, NULL, NULL); q[k] = phf_v2(x, y); }
        one = m;
        one.n_rects = 1;
        for (j = 0; j < m.n_rects; ++j) {
            double cj, wj;
            one.rect[0] = m.rect[j];
            ck_assert_ok(phf_bezier_clearance(&one, p, n, r, depth, &c));
            wj = dense_chord_pen(q, nc, r, &m.rect[j], &cj);
            if (c.verdict == PHF_VERDICT_CLEAR) {       /* proved clear: excluded */
                if (wj > 1e-9) ++n_excluded_pen;
                continue;
            }
            closest = fmin(closest, cj);
            worst = fmax(worst, wj);
            total += wj;
        }
        ck_assert_ok(phf_bezier_in_area(&m, p, n, margin, depth, &c));
        if (c.verdict != PHF_VERDICT_CLEAR)
            for (k = 0; k <= nc; ++k)
                area = fmax(area, margin - fmin(fmin(q[k].x + 10, 10 - q[k].x), fmin(q[k].y + 10, 10 - q[k].y)));
        ck_assert_close(v.rect_worst, worst, 1e-9);
        ck_assert_close(v.rect_total, total, 1e-9);
        ck_assert_close(v.area_worst, area, 1e-9);
        /* > 0 exactly when a chord comes within r of a rectangle not proved clear */
        if (closest < r - 1e-9) ck_assert(v.rect_worst > 0.0);
        if (closest > r + 1e-9) ck_assert(!(v.rect_worst > 0.0));
        if (clear) {
            ck_assert(!(v.rect_worst > 0.0) && !(v.rect_total > 0.0) && !(v.area_worst > 0.0));
            ck_assert_int_eq(v.rect, -1);
            ++n_clear;
        } else if (v.rect_worst > 0.0) {
            ck_assert(v.rect >= 0 && v.rect < m.n_rects);
            ++n_pos;
        } else {
            ++n_zero_open;
        }
        /* Never more than the full measure, which counts every rectangle
         * (for r > 0: at r = 0 phf_polyline_violation's candidate test,
         * box distance < r, admits no rectangle). */
        ck_assert_ok(phf_bezier_violation(&m, p, n, r, margin, nc, &full));
        if (r > 0.0) ck_assert_msg(v.rect_total <= full.rect_total + 1e-12, "case %d: %.17g > %.17g (n %d nc %d r %g)", i, v.rect_total, full.rect_total, n, nc, r);
    }
    ck_assert_int_gt(n_clear, 200);
    ck_assert_int_gt(n_pos, 200);
    ck_assert_int_gt(n_excluded_pen, 10);
    ck_assert_int_gt(n_zero_open, 10);
    /* Bad arguments. */
    {
        phf_vec2 p[2] = { { 0.0, 0.0 }, { 1.0, 1.0 } };
        phf_violation v;
        int clear = 7;
        empty_map(&m);
        ck_assert_status(phf_bezier_screened_violation(NULL, p, 2, 0.1, 0.0, 6, 4, NULL, &clear, &v), PHF_E_NULL);
        ck_assert_int_eq(clear, 0);
        ck_assert_status(phf_bezier_screened_violation(&m, p, 2, 0.1, 0.0, 6, 4, NULL, NULL, &v), PHF_E_NULL);
        ck_assert_status(phf_bezier_screened_violation(&m, p, 1, 0.1, 0.0, 6, 4, NULL, &clear, &v), PHF_E_BAD_ARG);
        ck_assert_status(phf_bezier_screened_violation(&m, p, 2, -0.1, 0.0, 6, 4, NULL, &clear, &v), PHF_E_BAD_ARG);
        ck_assert_status(phf_bezier_screened_violation(&m, p, 2, 0.1, 0.0, 6, 0, NULL, &clear, &v), PHF_E_BAD_ARG);
        ck_assert_status(phf_bezier_screened_violation(&m, p, 2, 0.1, 0.0, PHF_GEOM_MAX_DEPTH + 1, 4, NULL, &clear, &v),
                         PHF_E_BAD_ARG);
        ck_assert_ok(phf_bezier_screened_violation(&m, p, 2, 0.1, 0.0, 6, 4, NULL, &clear, &v));
        ck_assert_int_eq(clear, 1);
        p[1].x = NAN;
        ck_assert_status(phf_bezier_screened_violation(&m, p, 2, 0.1, 0.0, 6, 4, NULL, &clear, &v), PHF_E_NONFINITE);
    }
}
END_TEST

/* Stage 2's per-leg regions (phf_leg_screen_build_curves) change nothing:
 * for curves whose control points fill the leg's box (and some that stray
 * out of it), on maps whose rectangles hug such a curve or lie near the
 * box's edges, the screened violation with the region gives the bits it
 * gives without, while the region's lists leave rectangles out and its
 * area verdict skips the area test.  A list that dropped a rectangle the
 * box test keeps, or an area verdict too bold, would show here. */
START_TEST(leg_regions_change_no_screened_violation)
{
    static phf_leg_screen s;
    phf_rng g;
    phf_threat_map m;
    int i, j, k, n_dropped = 0, n_in_area = 0, n_open = 0, n_out = 0;
    phf_rng_seed(&g, 59u, 1u);
    for (i = 0; i < 400; ++i) {
        phf_vec2 leg[3], c[6];
        double r = test_uniform(&g, 0.0, 1.0), margin = test_uniform(&g, -0.5, 0.5);
        double along = test_uniform(&g, 0.0, 0.2), across = test_uniform(&g, 0.1, 0.6);
        leg[0] = rpt(&g, -7, 7); leg[1] = rpt(&g, -7, 7); leg[2] = rpt(&g, -7, 7);
        random_curve(&g, c, 6);
        c[0] = leg[0]; c[5] = leg[1];
        map_around_curve(&g, c, 6, r, &m);
        phf_leg_screen_build_curves(&s, &m, leg, 3, along, across, r, margin);
        /* Rectangles about r beyond the box's edges, where a list too
         * short would drop one that a curve in the box comes near. */
        for (j = 0; j < 2 && m.n_rects < PHF_MAX_OBSTACLES; ++j) {
            double gap = r + test_uniform(&g, -0.05, 0.05), y = test_uniform(&g, s.lo[0].y, s.hi[0].y);
            m.rect[m.n_rects++] = j == 0 ? rect(s.hi[0].x + gap, y - 0.5, s.hi[0].x + gap + 1.0, y + 0.5)
                                         : rect(s.lo[0].x - gap - 1.0, y - 0.5, s.lo[0].x - gap, y + 0.5);
        }
        phf_leg_screen_build_curves(&s, &m, leg, 3, along, across, r, margin);
        for (k = 0; k < 2; ++k) {
            ck_assert(s.n_rect[k] >= 0 && s.n_rect[k] <= m.n_rects);
            for (j = 1; j < s.n_rect[k]; ++j) ck_assert(s.rect[k][j - 1] < s.rect[k][j]);
            n_dropped += s.n_rect[k] < m.n_rects;
            n_in_area += s.in_area[k];
        }
        for (j = 0; j < 20; ++j) {
            phf_curve_region reg;
            phf_violation v, w;
            int cv, cw, q, kk = j % 2;
            reg.lo = s.lo[kk]; reg.hi = s.hi[kk];
            reg.near = s.rect[kk]; reg.n_near = s.n_rect[kk]; reg.in_area = s.in_area[kk];
            for (q = 0; q < 6; ++q)
                c[q] = phf_v2(test_uniform(&g, reg.lo.x, reg.hi.x), test_uniform(&g, reg.lo.y, reg.hi.y));
            if (j % 5 == 0) { c[0] = leg[kk]; c[5] = leg[kk + 1]; }      /* a curve of the leg */
            if (j % 7 == 6) { c[3].x = reg.hi.x + 0.5; ++n_out; }        /* out of the box: no region */
            ck_assert_ok(phf_bezier_screened_violation(&m, c, 6, r, margin, 6, 17, &reg, &cv, &v));
            ck_assert_ok(phf_bezier_screened_violation(&m, c, 6, r, margin, 6, 17, NULL, &cw, &w));
            ck_assert_int_eq(cv, cw);
            same_violation(&v, &w);
            n_open += !cw;
        }
    }
    ck_assert_int_gt(n_dropped, 100);
    ck_assert_int_gt(n_in_area, 100);
    ck_assert_int_gt(n_open, 1000);
    ck_assert_int_gt(n_out, 100);
}
END_TEST

/* Stage 1's screen (phf_leg_screen_build / _violation / _radar) is the
 * public measure of its polylines, bit for bit: random maps, random boxes
 * for the vertices, polylines inside them, against phf_polyline_violation
 * and phf_map_radar_cost_polyline; also with every length scaled by 1e85,
 * where the squares in the line test overflow (an inf >= inf taken as a
 * proof would dismiss rectangles the polylines come near). */
START_TEST(leg_screen_is_the_public_polyline_measure)
{
    static const double scales[2] = { 1.0, 1e85 };
    static phf_leg_screen s;
    phf_rng g;
    phf_threat_map m;
    int i, j, k, q, n_hit = 0, n_rad = 0;
    phf_rng_seed(&g, 61u, 2u);
    for (i = 0; i < 600; ++i) {
        double sc = scales[i % 2], r = sc * test_uniform(&g, 0.0, 1.0), dmin = sc * 0.05;
        phf_vec2 lo[5], hi[5], p[5];
        int n = 2 + (int)phf_rng_below(&g, 4);
        empty_map(&m);
        m.n_rects = 1 + (int)phf_rng_below(&g, 8);
        for (j = 0; j < m.n_rects; ++j) m.rect[j] = random_rect(&g);
        m.n_radars = (int)phf_rng_below(&g, 3);
        for (j = 0; j < m.n_radars; ++j) {
            m.radar[j].center = rpt(&g, -6, 6);
            m.radar[j].radius = test_uniform(&g, 0.5, 3.0);
        }
        for (k = 0; k < n; ++k) {
            phf_vec2 a = rpt(&g, -8, 8), b = phf_v2(a.x + test_uniform(&g, 0, 3), a.y + test_uniform(&g, 0, 3));
            lo[k] = a; hi[k] = b;
        }
        /* scale everything */
        for (j = 0; j < 4; ++j) m.area[j] *= sc;
        for (j = 0; j < m.n_rects; ++j) {
            m.rect[j].xmin *= sc; m.rect[j].ymin *= sc; m.rect[j].xmax *= sc; m.rect[j].ymax *= sc;
        }
        for (j = 0; j < m.n_radars; ++j) {
            m.radar[j].center = phf_v2_scale(m.radar[j].center, sc);
            m.radar[j].radius *= sc;
        }
        for (k = 0; k < n; ++k) { lo[k] = phf_v2_scale(lo[k], sc); hi[k] = phf_v2_scale(hi[k], sc); }
        ck_assert_ok(phf_threat_map_validate(&m));
        phf_leg_screen_build(&s, &m, lo, hi, n, r);
        for (q = 0; q < 10; ++q) {
            phf_violation v, w;
            double rl, rp;
            for (k = 0; k < n; ++k) p[k] = phf_v2(test_uniform(&g, lo[k].x, hi[k].x), test_uniform(&g, lo[k].y, hi[k].y));
            phf_leg_screen_violation(&s, &m, p, r, &v);
            ck_assert_ok(phf_polyline_violation(&m, p, n, r, r, &w));
            same_violation(&v, &w);
            n_hit += w.rect_worst > 0.0;
            rl = phf_leg_screen_radar(&s, &m, p, dmin);
            ck_assert_ok(phf_map_radar_cost_polyline(&m, p, n, dmin, 0, &rp));
            ck_assert(!(rl < rp) && !(rl > rp));
            n_rad += rp > 0.0;
        }
    }
    ck_assert_int_gt(n_hit, 500);
    ck_assert_int_gt(n_rad, 300);
}
END_TEST

/* phf_bezier_violation measures only the runs of chords near a threat:
 * the same values as the whole inscribed polyline, at every degree and
 * chord count, and > 0 exactly when the polyline's is. */
START_TEST(bezier_violation_skips_only_chords_that_cannot_add)
{
    phf_rng g;
    phf_threat_map m;
    int i, k, n_pos = 0;
    phf_rng_seed(&g, 53u, 1u);
    for (i = 0; i < 1500; ++i) {
        phf_vec2 p[8], q[61];
        phf_violation v, w;
        int n = 2 + (int)phf_rng_below(&g, 7), nc = 1 + (int)phf_rng_below(&g, 60);
        double r = i % 9 == 0 ? 0.0 : test_uniform(&g, 0.0, 1.0), margin = test_uniform(&g, -0.5, 1.0), x, y;
        random_curve(&g, p, n);
        map_around_curve(&g, p, n, r, &m);
        for (k = 0; k <= nc; ++k) { bez(p, n, (double)k / nc, &x, &y, NULL, NULL); q[k] = phf_v2(x, y); }
        ck_assert_ok(phf_bezier_violation(&m, p, n, r, margin, nc, &v));
        ck_assert_ok(phf_polyline_violation(&m, q, nc + 1, r, margin, &w));
        ck_assert_close(v.rect_worst, w.rect_worst, 1e-9);
        ck_assert_close(v.rect_total, w.rect_total, 1e-9);
        ck_assert_close(v.area_worst, w.area_worst, 1e-9);
        if (w.rect_worst > 1e-9) { ck_assert(v.rect_worst > 0.0); ck_assert_int_eq(v.rect, w.rect); ++n_pos; }
        if (!(w.rect_worst > 0.0)) ck_assert(!(v.rect_worst > 1e-12));
    }
    ck_assert_int_gt(n_pos, 300);
}
END_TEST

/* ---- Radar cost --------------------------------------------------------------- */
/* Adaptive Simpson (test-only, recursive) of a function of one variable. */
typedef struct qctx { const phf_vec2 *p; int n; phf_vec2 a, b; double cx, cy, dmin; } qctx;
typedef double (*qfn)(const qctx *q, double t);
static double simpson_rec(qfn f, const qctx *q, double a, double b, double fa, double fm, double fb,
                          double whole, double eps, int depth)
{
    double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    double flm = f(q, lm), frm = f(q, rm);
    double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
    if (depth <= 0 || fabs(left + right - whole) <= 15 * eps || fabs(left + right - whole) <= 1e-15 * fabs(left + right))
        return left + right + (left + right - whole) / 15;
    return simpson_rec(f, q, a, m, fa, flm, fm, left, eps / 2, depth - 1) +
           simpson_rec(f, q, m, b, fm, frm, fb, right, eps / 2, depth - 1);
}
static double adaptive(qfn f, const qctx *q, double a, double b, double eps)
{
    double fa = f(q, a), fb = f(q, b), fm = f(q, 0.5 * (a + b));
    if (!(b > a)) return 0.0;
    return simpson_rec(f, q, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), eps, 50);
}
/* Integrand along a segment, by arc length u in [0, |b - a|]. */
static double seg_integrand(const qctx *q, double u)
{
    double len = hypot(q->b.x - q->a.x, q->b.y - q->a.y);
    double x = q->a.x + (q->b.x - q->a.x) * u / len, y = q->a.y + (q->b.y - q->a.y) * u / len;
    double d = fmax(hypot(x - q->cx, y - q->cy), q->dmin);
    return 1.0 / (d * d * d * d);
}
/* Integrand along a curve, in t. */
static double bez_integrand(const qctx *q, double t)
{
    double x, y, dx, dy, d;
    bez(q->p, q->n, t, &x, &y, &dx, &dy);
    d = fmax(hypot(x - q->cx, y - q->cy), q->dmin);
    return hypot(dx, dy) / (d * d * d * d);
}

/* Truth for a segment: clip with the quadratic formula, split at the foot
 * of the perpendicular and at the d_min circle, adaptive Simpson. */
static double seg_truth(phf_vec2 a, phf_vec2 b, const phf_radar *rad, double dmin)
{
    qctx q;
    double len = hypot(b.x - a.x, b.y - a.y), ex, ey, wx, wy, u0, h, rho, lo, hi, br[6], s = 0.0, tol;
    int nb = 0, i;
    if (len <= 0.0) return 0.0;
    ex = (b.x - a.x) / len; ey = (b.y - a.y) / len;
    wx = a.x - rad->center.x; wy = a.y - rad->center.y;
    u0 = -(wx * ex + wy * ey);              /* arc length of the foot from a */
    h = fabs(wx * ey - wy * ex);
    if (h >= rad->radius) return 0.0;
    rho = sqrt(rad->radius * rad->radius - h * h);
    lo = fmax(0.0, u0 - rho); hi = fmin(len, u0 + rho);
    if (!(hi > lo)) return 0.0;
    q.a = a; q.b = b; q.cx = rad->center.x; q.cy = rad->center.y; q.dmin = dmin; q.p = NULL; q.n = 0;
    br[nb++] = lo;
    if (h < dmin) {
        double am = sqrt(dmin * dmin - h * h);
        if (u0 - am > lo && u0 - am < hi) br[nb++] = u0 - am;
        if (u0 > lo && u0 < hi) br[nb++] = u0;
        if (u0 + am > lo && u0 + am < hi) br[nb++] = u0 + am;
    } else if (u0 > lo && u0 < hi) br[nb++] = u0;
    br[nb++] = hi;
    /* A rough value first, so that the tolerance can be relative. */
    for (i = 0; i + 1 < nb; ++i) s += adaptive(seg_integrand, &q, br[i], br[i + 1], 1e-3 / pow(fmax(h, dmin), 3));
    tol = 1e-13 * s;
    s = 0.0;
    for (i = 0; i + 1 < nb; ++i) s += adaptive(seg_integrand, &q, br[i], br[i + 1], tol);
    return s;
}

START_TEST(radar_segment_closed_form_matches_adaptive_quadrature)
{
    phf_rng g;
    phf_radar rad;
    int i, n_in = 0;
    phf_rng_seed(&g, 20u, 1u);
    for (i = 0; i < 400; ++i) {
        phf_vec2 a, b;
        phf_real c;
        double dmin = i % 3 == 0 ? 0.5 : 1e-3, truth;
        rad.center = rpt(&g, -3, 3);
        rad.radius = test_uniform(&g, 1.0, 10.0);
        a = rpt(&g, -12, 12); b = rpt(&g, -12, 12);
        ck_assert_ok(phf_radar_cost_segment(&rad, a, b, dmin, &c));
        truth = seg_truth(a, b, &rad, dmin);
        assert_relative(c, truth, 1e-9);
        ck_assert_close(c, truth, 1e-300 + 1e-9 * truth);
        if (truth > 0.0) ++n_in;
    }
    ck_assert_int_gt(n_in, 100);
}
END_TEST

START_TEST(radar_segment_special_cases)
{
    phf_radar rad;
    phf_real c, c2;
    double h, truth;
    rad.center = phf_v2(1.0, 2.0);
    rad.radius = 3.0;
    /* Through the centre, across the whole disc: 2 dmin / dmin^4 + 2 int_dmin^R u^-4. */
    ck_assert_ok(phf_radar_cost_segment(&rad, phf_v2(-5, 2), phf_v2(7, 2), 0.1, &c));
    assert_relative(c, 2.0 / pow(0.1, 3) + 2.0 / 3.0 * (1.0 / pow(0.1, 3) - 1.0 / 27.0), 1e-13);
    /* Reversed segment: same cost. */
    ck_assert_ok(phf_radar_cost_segment(&rad, phf_v2(7, 2), phf_v2(-5, 2), 0.1, &c2));
    assert_relative(c, c2, 1e-13);
    /* h << u (the cancelling regime): u from 1 to 2 at h = 1e-4, d_min below h. */
    h = 1e-4;
    ck_assert_ok(phf_radar_cost_segment(&rad, phf_v2(2.0, 2.0 + h), phf_v2(3.0, 2.0 + h), 1e-5, &c));
    {
        phf_vec2 a = phf_v2(2.0, 2.0 + h), b = phf_v2(3.0, 2.0 + h);
        truth = seg_truth(a, b, &rad, 1e-5);
    }
    assert_relative(c, truth, 1e-12);
    /* ~ (1 - 1/8) / 3 */
    ck_assert_close(c, 7.0 / 24.0, 1e-6);
    /* Outside, tangent, zero length: 0. */
    ck_assert_ok(phf_radar_cost_segment(&rad, phf_v2(-5, 5), phf_v2(7, 5), 0.1, &c));
    ck_assert(c <= 0.0 && c >= 0.0);
    ck_assert_ok(phf_radar_cost_segment(&rad, phf_v2(-5, 9), phf_v2(7, 9), 0.1, &c));
    ck_assert(c <= 0.0 && c >= 0.0);
    ck_assert_ok(phf_radar_cost_segment(&rad, phf_v2(1, 2.5), phf_v2(1, 2.5), 0.1, &c));
    ck_assert(c <= 0.0 && c >= 0.0);
    /* Additivity: split at an arbitrary point. */
    ck_assert_ok(phf_radar_cost_segment(&rad, phf_v2(-4, 1), phf_v2(5, 3.5), 0.01, &c));
    {
        phf_real c_a, c_b;
        phf_vec2 mid = phf_v2(-4 + 0.37 * 9, 1 + 0.37 * 2.5);
        ck_assert_ok(phf_radar_cost_segment(&rad, phf_v2(-4, 1), mid, 0.01, &c_a));
        ck_assert_ok(phf_radar_cost_segment(&rad, mid, phf_v2(5, 3.5), 0.01, &c_b));
        assert_relative(c, c_a + c_b, 1e-12);
    }
}
END_TEST

/* d_min has a floor, PHF_RADAR_MIN_D_MIN (phf_geom.h): at it the cost of a
 * segment through the centre is finite and the closed form's; below it
 * (d_min = 1e-110 gave +inf with PHF_OK) every radar cost refuses d_min, and
 * the graph its radar_d_min. */
START_TEST(radar_d_min_has_a_floor)
{
    static const double below[] = { 1e-110, 1e-80, 0.99e-60, 5e-324, 0.0, -1.0 };
    phf_radar rad;
    phf_threat_map m;
    phf_vec2 p[2];
    phf_real c;
    double d = PHF_RADAR_MIN_D_MIN;
    int i;
    rad.center = phf_v2(0.0, 0.0);
    rad.radius = 10.0;
    p[0] = phf_v2(-5.0, 0.0); p[1] = phf_v2(5.0, 0.0);
    memset(&m, 0, sizeof m);
    m.area[2] = m.area[3] = 100.0;
    m.n_radars = 1; m.radar[0] = rad;
    ck_assert_ok(phf_radar_cost_segment(&rad, p[0], p[1], d, &c));
    ck_assert(isfinite(c));
    /* 2 d / d^4 inside the clamp, 2 int_d^5 u^-4 du outside it. */
    assert_relative(c, 2.0 / (d * d * d) + 2.0 / 3.0 * (1.0 / (d * d * d) - 1.0 / 125.0), 1e-12);
    ck_assert_ok(phf_radar_cost_segment(&rad, p[0], p[1], 1e-3, &c));
    assert_relative(c, 2.0 / 1e-9 + 2.0 / 3.0 * (1.0 / 1e-9 - 1.0 / 125.0), 1e-12);
    for (i = 0; i < (int)(sizeof below / sizeof below[0]); ++i) {
        phf_graph_params gp = { 0.1, 0.45, 0.03, 0.1, 0.03, below[i] };
        static phf_graph g;
        ck_assert_status(phf_radar_cost_segment(&rad, p[0], p[1], below[i], &c), PHF_E_BAD_ARG);
        ck_assert_status(phf_radar_cost_bezier(&rad, p, 2, below[i], 16, &c), PHF_E_BAD_ARG);
        ck_assert_status(phf_radar_cost_bezier_sampled(&rad, p, 2, below[i], 16, &c), PHF_E_BAD_ARG);
        ck_assert_status(phf_map_radar_cost_polyline(&m, p, 2, below[i], 0, &c), PHF_E_BAD_ARG);
        ck_assert_status(phf_map_radar_cost_bezier(&m, p, 2, below[i], 0, &c), PHF_E_BAD_ARG);
        ck_assert_status(phf_graph_build(&m, &gp, phf_v2(10, 50), 0.0, phf_v2(90, 50), 0.0, &g), PHF_E_BAD_ARG);
    }
}
END_TEST

START_TEST(radar_bezier_quadrature_matches_closed_form_on_straight_curves)
{
    phf_rng g;
    phf_radar rad;
    int i, k, n_in = 0;
    phf_rng_seed(&g, 21u, 1u);
    for (i = 0; i < 200; ++i) {
        phf_vec2 a = rpt(&g, -12, 12), b = rpt(&g, -12, 12), p[6];
        phf_real c, exact;
        double ts[6];
        rad.center = rpt(&g, -3, 3);
        rad.radius = test_uniform(&g, 2.0, 10.0);
        /* Control points on the line, unevenly spaced but in order (a
         * monotone, non-uniform parametrisation). */
        ts[0] = 0.0; ts[5] = 1.0;
        for (k = 1; k < 5; ++k) ts[k] = ts[k - 1] + test_uniform(&g, 0.05, 0.3);
        for (k = 1; k < 5; ++k) ts[k] = fmin(ts[k], 1.0);
        for (k = 0; k < 6; ++k) p[k] = phf_v2(a.x + ts[k] * (b.x - a.x), a.y + ts[k] * (b.y - a.y));
        ck_assert_ok(phf_radar_cost_segment(&rad, a, b, 0.2, &exact));
        ck_assert_ok(phf_radar_cost_bezier(&rad, p, 6, 0.2, 32, &c));
        if (exact > 0.0) ++n_in;
        assert_relative(c, exact, 1e-6);
    }
    ck_assert_int_gt(n_in, 50);
}
END_TEST

/* What double rounding of the curve's points makes of a straight curve's
 * cost, relative: the integrand ~1/d^4 of a d rounded by ~1e-16 |p - c|
 * near the closest approach h (at least d_min), and 4 times the change of
 * the closed form when the line is moved across by 1e-15 |p - c| (large
 * where the line grazes a circle's edge: the length inside is then
 * ill-conditioned). */
static double line_rounding(const phf_radar *rad, phf_vec2 a, phf_vec2 b, double h, double dmin, double exact)
{
    double len = hypot(b.x - a.x, b.y - a.y), nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len, worst = 0.0;
    double q = fmax(hypot(a.x - rad->center.x, a.y - rad->center.y), hypot(b.x - rad->center.x, b.y - rad->center.y));
    int s;
    for (s = -1; s <= 1; s += 2) {
        phf_real moved;
        double dx = s * 1e-15 * q * nx, dy = s * 1e-15 * q * ny;
        ck_assert_ok(phf_radar_cost_segment(rad, phf_v2(a.x + dx, a.y + dy), phf_v2(b.x + dx, b.y + dy), dmin, &moved));
        worst = fmax(worst, fabs(moved - exact) / exact);
    }
    return 2.2e-16 * q / fmax(h, dmin) + 4.0 * worst;
}

/* Straight curves of degree 1 .. 5 (collinear, evenly spaced control
 * points: the segment at constant speed) through the centre, grazing the
 * d_min circle (h = d_min (1 +- 1e-6)), near it (0.1 .. 10 d_min),
 * starting at their closest approach, grazing the disc's edge and
 * anywhere, for d_min from 1e-6 to 1 km: the quadrature against the closed
 * form, to 1e-11 at the default 16 panels and beyond (1e-8 at 8) plus the
 * rounding above.  (Before the panels were graded towards the closest
 * approach the error at 16 panels reached 25 %.) */
START_TEST(radar_bezier_quadrature_on_lines_through_near_and_grazing_the_circles)
{
    static const int panels[4] = { 8, 16, 64, PHF_RADAR_MAX_PANELS };
    phf_rng g;
    int i, k, seen[6] = { 0 };
    phf_rng_seed(&g, 24u, 1u);
    for (i = 0; i < 3000; ++i) {
        phf_radar rad;
        phf_vec2 a, b, foot, p[6];
        phf_real exact;
        double dmin = pow(10.0, test_uniform(&g, -6.0, 0.0)), h, ang, ux, uy, s0, s1, floor;
        int mode = i % 6, n = 2 + (int)phf_rng_below(&g, 5u);
        rad.center = rpt(&g, -3, 3);
        rad.radius = test_uniform(&g, 0.5, 10.0);
        if (mode == 0) h = 0.0;
        else if (mode == 1) h = dmin * (1.0 + test_uniform(&g, -1e-6, 1e-6));
        else if (mode == 2 || mode == 3) h = dmin * pow(10.0, test_uniform(&g, -1.0, 1.0));
        else if (mode == 4) h = rad.radius * (1.0 - 1e-6 * test_uniform(&g, 0.5, 1.5));
        else h = test_uniform(&g, 0.0, rad.radius);
        ang = test_uniform(&g, 0.0, 2.0 * PHF_PI);
        ux = cos(ang); uy = sin(ang);
        foot = phf_v2(rad.center.x - uy * h, rad.center.y + ux * h);
        s0 = mode == 3 ? 0.0 : test_uniform(&g, -15.0, 0.0);
        s1 = test_uniform(&g, 0.0, 15.0);
        a = phf_v2(foot.x + s0 * ux, foot.y + s0 * uy);
        b = phf_v2(foot.x + s1 * ux, foot.y + s1 * uy);
        for (k = 0; k < n; ++k) {
            double t = (double)k / (n - 1);
            p[k] = phf_v2(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
        }
        ck_assert_ok(phf_radar_cost_segment(&rad, a, b, dmin, &exact));
        if (!(exact > 0.0)) continue;
        seen[mode]++;
        floor = line_rounding(&rad, a, b, h, dmin, exact);
        for (k = 0; k < 4; ++k) {
            phf_real c;
            double tol = (panels[k] < PHF_RADAR_DEFAULT_PANELS ? 1e-8 : 1e-11) + floor;
            ck_assert_ok(phf_radar_cost_bezier(&rad, p, n, dmin, panels[k], &c));
            ck_assert_msg(fabs(c - exact) <= tol * exact,
                          "case %d (mode %d, degree %d, d_min %g, h %g), %d panels: %.17g, closed form %.17g, "
                          "rel. error %.3g > %.3g", i, mode, n - 1, dmin, h, panels[k], c, exact,
                          fabs(c - exact) / exact, tol);
        }
    }
    for (k = 0; k < 6; ++k) ck_assert_int_gt(seen[k], 300);
}
END_TEST

/* The reviewer's case: the straight 2-point curve (-5, 0)-(5, 0) through
 * the centre of a radar of radius 10; the error was -0.73 % at d_min =
 * 0.05 km and 16 panels, -25 % at d_min = 1e-4 at 16 and at 256 panels. */
START_TEST(radar_bezier_through_the_centre_review_case)
{
    static const double dmins[5] = { 0.5, 0.05, 0.005, 1e-4, 1e-6 };
    static const int panels[3] = { 16, 64, 256 };
    phf_radar rad;
    phf_vec2 p[2] = { { -5.0, 0.0 }, { 5.0, 0.0 } };
    int i, k;
    rad.center = phf_v2(0.0, 0.0);
    rad.radius = 10.0;
    for (i = 0; i < 5; ++i) {
        double dm = dmins[i];
        /* 2 d_min / d_min^4 inside the d_min circle, 2 int_dmin^5 u^-4 du outside */
        double exact = 2.0 / (dm * dm * dm) + 2.0 / 3.0 * (1.0 / (dm * dm * dm) - 1.0 / 125.0);
        for (k = 0; k < 3; ++k) {
            phf_real c;
            ck_assert_ok(phf_radar_cost_bezier(&rad, p, 2, dm, panels[k], &c));
            ck_assert_msg(fabs(c - exact) <= (1e-11 + 2.2e-16 * 5.0 / dm) * exact,
                          "d_min %g, %d panels: %.17g, exact %.17g", dm, panels[k], c, exact);
        }
    }
}
END_TEST

/* Truth for a curve: the disc crossings from 20000 samples refined by
 * bisection, then adaptive Simpson on each inside range. */
static double bez_truth(const phf_vec2 *p, int n, const phf_radar *rad, double dmin)
{
    qctx q;
    double s = 0.0, start = 0.0, prev_t = 0.0, x, y;
    int k, prev_in, open;
    const int N = 20000;
    q.p = p; q.n = n; q.cx = rad->center.x; q.cy = rad->center.y; q.dmin = dmin;
    bez(p, n, 0.0, &x, &y, NULL, NULL);
    prev_in = hypot(x - q.cx, y - q.cy) <= rad->radius;
    open = prev_in;
    for (k = 1; k <= N; ++k) {
        double t = (double)k / N;
        int in;
        bez(p, n, t, &x, &y, NULL, NULL);
        in = hypot(x - q.cx, y - q.cy) <= rad->radius;
        if (in != prev_in) {
            double lo = prev_t, hi = t;
            int it;
            for (it = 0; it < 60; ++it) {
                double m = 0.5 * (lo + hi);
                bez(p, n, m, &x, &y, NULL, NULL);
                if ((hypot(x - q.cx, y - q.cy) <= rad->radius) == prev_in) lo = m; else hi = m;
            }
            if (in) { start = 0.5 * (lo + hi); open = 1; }
            else { s += adaptive(bez_integrand, &q, start, 0.5 * (lo + hi), 1e-13); open = 0; }
        }
        prev_in = in; prev_t = t;
    }
    if (open) s += adaptive(bez_integrand, &q, start, 1.0, 1e-13);
    return s;
}

START_TEST(radar_bezier_quadrature_matches_adaptive_quadrature_on_curves)
{
    phf_rng g;
    phf_radar rad;
    int i, n_in = 0;
    phf_rng_seed(&g, 22u, 1u);
    for (i = 0; i < 60; ++i) {
        phf_vec2 p[6];
        phf_real c, c8, c16;
        double truth;
        int n = 3 + (int)phf_rng_below(&g, 4);
        random_curve(&g, p, n);
        rad.center = rpt(&g, -4, 4);
        rad.radius = test_uniform(&g, 2.0, 8.0);
        truth = bez_truth(p, n, &rad, 0.5);
        /* Composite Gauss-Legendre converges geometrically in the panels. */
        ck_assert_ok(phf_radar_cost_bezier(&rad, p, n, 0.5, 64, &c));
        assert_relative(c, truth, 1e-11);
        ck_assert_ok(phf_radar_cost_bezier(&rad, p, n, 0.5, 16, &c16));
        assert_relative(c16, truth, 1e-6);
        ck_assert_ok(phf_radar_cost_bezier(&rad, p, n, 0.5, 8, &c8));
        assert_relative(c8, truth, 1e-3);
        if (truth > 0.0) ++n_in;
    }
    ck_assert_int_gt(n_in, 20);
}
END_TEST

/* Curves of degree 2 .. 7 and their cost by tests/tools/radar_truth.py
 * (seed 1: python3 tests/tools/radar_truth.py 1 28), another method at
 * higher precision: split at the critical points of d^2 and |r'|^2 and at
 * the circles' crossings, graded towards the complex zeros of d^2 and
 * |r'|^2, fixed 30- and 40-point Gauss-Legendre in long double.  First four
 * chosen by hand: a cusp 0.01 km from the centre, a 3 m loop round the
 * centre with d_min 0.5 m, a curve inside the d_min circle, a degree-7
 * curve through the centre with d_min 1e-6 km; then random ones: the
 * centre on the curve, within d_min (1 +- 1e-3) of it, 0.1 .. 10 d_min from
 * it, 1e-3 .. 3 km from it, anywhere near, near a near-cusp, on the curve
 * near an end; d_min from 1e-6 to 1 km.  Row: n, 8 control points (x, y),
 * centre, radius, d_min, cost. */
static const double radar_curve_truth[][22] = {
    { 4, -0x1.4f67c0412d6dbp+2, 0x1.c4e842a6f0f00p-1, -0x1.02f852db882dfp+2, 0x1.1634d07171962p+2, -0x1.81a6f9f3adb28p-2, -0x1.09bee953e9ef7p+2, -0x1.c25767bc6b514p+3, 0x1.b1c360ddee68ep+3, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.f0893b2026ea3p+1, 0x1.bd9a2599324b8p+0, 0x1.4000000000000p+2, 0x1.a36e2eb1c432dp-14, 7.2954525429577176e+5 },
    { 4, 0x1.0000000000000p+0, 0x1.7fdf3b645a1cbp+1, 0x1.00c49ba5e353fp+0, 0x1.804189374bc6ap+1, 0x1.fe76c8b439581p-1, 0x1.804189374bc6ap+1, 0x1.0000000000000p+0, 0x1.7fdf3b645a1cbp+1, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x1.0000000000000p+0, 0x1.8016f0068db8cp+1, 0x1.8000000000000p+1, 0x1.0624dd2f1a9fcp-11, 1.5675424549023186e+10 },
    { 3, 0x1.999999999999ap-4, 0x1.999999999999ap-3, 0x1.3333333333333p-2, -0x1.999999999999ap-4, -0x1.999999999999ap-3, 0x1.999999999999ap-4, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x1.0000000000000p+1, 0x1.0000000000000p+0, 5.4125728960650344e-1 },
    { 8, -0x1.2000000000000p+3, 0x0.0p+0, -0x1.a000000000000p+2, 0x1.431ff6b46c9b2p+1, -0x1.0000000000000p+2, 0x1.5d2b9301d4734p+1, -0x1.8000000000000p+0, 0x1.b1854a4924008p-2, 0x1.0000000000000p+0, -0x1.229cb66651702p+1, 0x1.c000000000000p+1, -0x1.703a1786872e6p+1, 0x1.8000000000000p+2, -0x1.ad2ea5008f420p-1, 0x1.1000000000000p+3, 0x1.f890d23a38f0cp+0, -0x1.e000000000000p+1, 0x1.4a7ebe520b148p+0, 0x1.8000000000000p+2, 0x1.0c6f7a0b5ed8dp-20, 2.6666666666665905e+18 },
    { 4, 0x1.6252e71e5b8b0p+0, 0x1.82e6371a34354p+2, -0x1.179c940b982fcp+3, -0x1.e9106630bafacp+2, 0x1.4e082c87eb274p+2, -0x1.1c356dbdf6040p-1, -0x1.342f5e039bc88p+1, -0x1.73420250fb82fp+2, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.3876b13ebad40p-2, -0x1.0c143bd46a608p+2, 0x1.085c7aae2db63p+2, 0x1.bb4ff7f187a12p-11, 4.411120476277754e+9 },
    { 4, 0x1.d2b4a15cf9260p+0, -0x1.fd26346fc5882p+2, -0x1.d36150f636118p+1, -0x1.31b6becdf6de8p+3, 0x1.7ed68e2d40828p+1, -0x1.3a1bdce4de39bp+3, 0x1.e7fab5fcfe200p+2, 0x1.dd660f054fd28p+1, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x1.6741282d4ba76p+1, -0x1.2848601f1f80cp+2, 0x1.30ffa50ec6847p+2, 0x1.4dd23794fd945p-1, 5.750124097929379 },
    { 8, -0x1.67f5d4663f94bp+2, -0x1.9da9173d208a0p-1, -0x1.0d145c4bc249ep+2, -0x1.323f206eb4a2ap+3, 0x1.b0198d129a698p+2, 0x1.210bcf4e335f0p+0, 0x1.6c4608a000058p+1, -0x1.920a3c1b4db49p+2, 0x1.3b3a5009e4206p+3, 0x1.ccbb474f6c268p+2, -0x1.e542c72918b68p+2, -0x1.ac4ce2216a76cp+1, 0x1.1b8002bbb8698p+2, 0x1.0e5351b020c14p+2, 0x1.17526cfd60776p+3, -0x1.8ecfe9bb0f9b8p+0, 0x1.1abf3f07ea098p+1, 0x1.2fefa1f368065p-1, 0x1.82b48f992cb4ap+2, 0x1.875b9f7d9c7ffp-4, 5.5431966709138861e+2 },
    { 7, 0x1.c4356545862d8p+2, -0x1.94f39b9295f00p-2, 0x1.37f9a93f95ad8p+2, -0x1.ea0b8276d6cc0p+0, 0x1.a5be50775cc40p+1, -0x1.5429b9d062680p+1, 0x1.e9e5a1307c8c8p+2, 0x1.61127b2beaf06p+2, 0x1.30ea717bf3d60p+2, -0x1.08a9266ce210ep+3, 0x1.a33850a2b24c4p+1, -0x1.f5d9158372fdap+2, -0x1.ae77578ca65cep+2, 0x1.b323521eebba8p+2, 0x0.0p+0, 0x0.0p+0, 0x1.b1e780c446bdbp+1, -0x1.16fd4833e7533p+2, 0x1.a806ac1930bcbp+2, 0x1.5e9017e1fdf4fp-13, 1.620616816281532 },
    { 8, -0x1.a5f3f9a50660cp+2, 0x1.6ec3f227ad400p-5, 0x1.34876fb0fbefcp+3, 0x1.5a4505bfec30ap+2, 0x1.95aec399b5ec0p-1, 0x1.cd2bc137bbf18p+2, -0x1.56d086bf49877p+2, 0x1.1a0b2d7031ba0p-2, 0x1.219441c3cc004p+3, 0x1.8e4f35e218700p+0, -0x1.a27db673837b0p-1, -0x1.27528036868fcp+2, 0x1.eb7b720b730a0p-1, 0x1.248dee7a5a1dap+3, -0x1.3c589dc14e095p+3, 0x1.6b1425891ca2cp+2, -0x1.2ebb8a19be658p-1, -0x1.c6879d426b418p+1, 0x1.1eb8fc4babeaep+3, 0x1.56fc3817873c8p-4, 1.2414267127047457e-2 },
    { 7, 0x1.1688ba7fe5b08p+0, 0x1.1a3fa75860acep+3, -0x1.545311722f122p+1, 0x1.58b8f556e3083p+2, -0x1.c854966bf9914p+1, -0x1.775a6b071f0a2p+3, -0x1.fa691f41204d2p+0, 0x1.8b17cfb6c9980p+1, -0x1.c566b8516a93ep+2, -0x1.869ed41149f1ep+0, 0x1.751c1d0d5921cp+0, -0x1.b23facba9369cp+0, -0x1.22eaf28a90e37p+2, -0x1.75668a81b7cb6p+3, 0x0.0p+0, 0x0.0p+0, -0x1.a83114f80a905p+1, -0x1.d30bc31210f38p+0, 0x1.1e3a5da088bacp+3, 0x1.dbcb1621fde51p-19, 3.1273053650451214e+8 },
    { 6, -0x1.36ae7e63ab1adp+3, 0x1.4726acacfdd0cp+2, -0x1.40906ed5046f6p+2, -0x1.f3dac4406f188p+2, 0x1.3f7e4b3b13440p+1, -0x1.8e4708231be88p+1, -0x1.138299b29a354p+3, -0x1.b3ade8772a592p+2, 0x1.186012c2817b0p-1, -0x1.a8c64396ef598p+2, -0x1.22ab65b8499d2p+2, 0x1.0ed5c98f1e6c8p+2, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.36a9f1935a8bep+3, 0x1.470da84754bbcp+2, 0x1.265a81575d683p+3, 0x1.1866add9813bcp-11, 1.7353976851468056e+10 },
    { 7, 0x1.311ccc90ba2eep+3, 0x1.29f5ed4073af2p+3, -0x1.5dec70f518390p+0, 0x1.305aac91aa5acp+3, -0x1.5f85717d24450p+2, -0x1.06df665121dacp+1, -0x1.29642e367e3ffp+3, 0x1.2654ebccd1760p+3, -0x1.162d5cbd0d6a0p+0, 0x1.026df19042940p-3, -0x1.77799da363ff8p+0, 0x1.a94602a34bc40p+2, 0x1.3143c5fe0c2cep+3, 0x1.4ec6a17f4caa4p+1, 0x0.0p+0, 0x0.0p+0, -0x1.1f148f582663dp+2, 0x1.0d0ff833bc252p+2, 0x1.d1d46fe861732p+2, 0x1.e503df6aadc4cp-7, 8.2840705001716181e+5 },
    { 6, -0x1.1a60a58500ffap+3, -0x1.01c8cd6be4030p+2, 0x1.2b754740f8750p+3, 0x1.e0af0fa797264p+2, -0x1.efa676e95e0e0p+1, 0x1.cae6002c3b3c0p+2, -0x1.e57817da80eacp+1, 0x1.19250447d4940p+3, 0x1.381e2f79502ccp+2, -0x1.ad32b116701d0p+0, -0x1.3cfb4c0b232e0p+2, -0x1.3a92980324826p+3, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.a23bf51b5e3dbp+1, 0x1.9eed672687724p-3, 0x1.1e26e65bd61c0p+3, 0x1.7f63100ea227fp-3, 2.3987830511494925e+2 },
    { 8, 0x1.3ac8e8e2d6f00p+1, -0x1.280c8de1c332cp+3, -0x1.7f7a7c287db62p+2, -0x1.009faf3f89ffep+3, 0x1.77b82d2f753a0p+0, 0x1.fb9aa9e545a30p+2, 0x1.d404037c3c658p+0, -0x1.395031e959180p-3, 0x1.184a5e0546cf6p+3, -0x1.1971ece141ba4p+1, 0x1.5079bbfdf3800p-4, -0x1.34fdeb75f8ebdp+3, 0x1.1f0c7156eb3bcp+1, -0x1.f418f3c034b70p+0, -0x1.17deab7d1ae96p+2, -0x1.b7159cbfdd0fap+2, 0x1.5312254630525p+0, -0x1.404007df29f9ap+2, 0x1.62b804eb39c9ep+1, 0x1.1e1f170e8de3ep-3, 9.6450680511489263e+2 },
    { 6, 0x1.1499986bcf642p+3, -0x1.8fbe95db60b24p+1, 0x1.e9769ac607e50p+2, 0x1.df00876afc510p+1, -0x1.3d7756520b840p-2, 0x1.36b9ab1a9a04ap+3, -0x1.53a905b58c614p+2, 0x1.20986ea676cd6p+2, -0x1.09cdfdb55bcfdp+3, -0x1.a6ca9fa55a020p+2, 0x1.07083d0b0e83ep+3, -0x1.6f6694f51e503p+2, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.50fb2e418fcfbp+1, 0x1.0ccb96985940fp+1, 0x1.1e0f39be3534cp+3, 0x1.25d2e79b6c586p-5, 5.4521070731769513e+4 },
    { 7, 0x1.65cf9dd8b06eep+2, 0x1.1356cc8df660ep+2, -0x1.cb0bc54b07580p-3, 0x1.99615060bfc50p+0, 0x1.59ec8e30af1a8p+2, -0x1.caf109b379d50p+1, -0x1.de36a7d127fd8p+0, -0x1.329c4f6ad37d2p+1, 0x1.3a63ad2f0c9fep+3, -0x1.c36b6f7b70655p+2, -0x1.dffa58e974d72p+2, -0x1.ed3296fd91fb0p+2, 0x1.bf874ff46b160p+0, 0x1.10bef22e3e406p+3, 0x0.0p+0, 0x0.0p+0, 0x1.18f01fb344d10p-2, -0x1.8af0b84567d14p+1, 0x1.25920668deae6p+3, 0x1.8301fe6c0247dp-19, 1.4982437491235708e+2 },
    { 3, 0x1.6f60f70751fd8p+2, 0x1.a38b11cf516d0p+2, 0x1.115bbffcbee1ap+2, 0x1.cf58b3a141658p+2, 0x1.3e17ee6dd1ee1p+4, -0x1.1d640efb8f280p-5, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x1.67877d372f146p+2, 0x1.a760021718f6fp+2, 0x1.f736e114584d4p+1, 0x1.a27ebeb2901fep-3, 2.3788757529666296e+2 },
    { 8, 0x1.b99fcb3074160p+2, -0x1.4c4603391c5c0p+0, 0x1.29676e6e431e4p+3, 0x1.884dc7bb3e03cp+2, 0x1.b78e7b8bce1a0p-1, 0x1.977cf6af0b348p+2, 0x1.01120d222eb70p+0, 0x1.0edcaccc52554p+2, -0x1.dafba9dff56bcp+1, -0x1.7640d757ac062p+2, -0x1.d36a06f352500p+1, -0x1.2e8d4def28d59p+3, 0x1.6f2e44dd36a00p+2, 0x1.1062e7f7a4dc6p+3, 0x1.21e6303f73888p+2, -0x1.cc281ff00cbc8p+1, 0x1.b9f688741a8cdp+2, -0x1.480da6861f9fdp+0, 0x1.0725bd9f5bc62p+3, 0x1.d2ec00606a87fp-13, 2.4161598606207798e+11 },
    { 7, 0x1.d68bb42e1c410p+2, -0x1.3e4216b0da190p-1, -0x1.71153a6d17ad2p+1, -0x1.9579922957f8cp+2, -0x1.75f800aed4208p+2, -0x1.8100ef389439fp+2, -0x1.65369625f6458p+1, 0x1.9992142ced064p+2, -0x1.06c646f15471ep+3, 0x1.4434fb27aa134p+2, -0x1.06165fcbd6d30p+3, 0x1.7cb4339bd17b0p+0, -0x1.9c751f12f7074p+1, -0x1.5ce4f8c185ffcp+2, 0x0.0p+0, 0x0.0p+0, 0x1.67c8564d24472p+1, -0x1.6e944c044d817p+1, 0x1.fbbf9caacb6fep+1, 0x1.42be861162cfap-1, 1.0637731815673526e+1 },
    { 3, 0x1.c4de450e94d80p-1, 0x1.9467ca84d7e40p+0, 0x1.eb54053ae87a0p+0, -0x1.4646493cc66f2p+2, -0x1.32f5eb4f56c43p+3, -0x1.47fcf3dfb75a0p+2, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.ba12b92105c82p+0, -0x1.dd75727c243fdp+1, 0x1.0acc9ecb7e7eep+3, 0x1.6c90aa1f698a2p-19, 7.8576085940996603e+16 },
    { 6, -0x1.3f22c0afcf300p-1, 0x1.cbaad4f8ab324p+2, -0x1.fecdcc0fc571ep+2, 0x1.6383c77f32862p+2, -0x1.b8149c2753656p+1, 0x1.7bb35afc0c0c0p-3, 0x1.a70891776ffe4p+1, -0x1.9a27ac63ce7aep+2, -0x1.c08f37426aaa4p+2, -0x1.cad4c4fc8d4e8p+2, 0x1.d3e5ff732a5a4p+2, -0x1.f19afdddcc938p+1, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.13f09343e135bp-7, -0x1.5e457dba4e7c4p+2, 0x1.f1fc5e82085adp+2, 0x1.275e490b9d57ap-6, 4.5106312918800866e+5 },
    { 5, 0x1.9aeb0ef07e7f0p+2, 0x1.3c3b08813be7cp+1, 0x1.b8d3e4e24a090p+1, 0x1.0f1c9e1a0f520p+0, 0x1.1bd2e15bb1ddcp+3, 0x1.37a37c572ae8cp+3, -0x1.790b56437ec6fp+2, -0x1.015fcddac725ep+2, 0x1.7febd9ca1bab0p-1, -0x1.20ec2056d0654p+3, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x1.3e01e7c2147aap+2, 0x1.8f293118c9f05p+1, 0x1.001ccfe2a5ee7p+2, 0x1.30bc704a9aaa2p-3, 8.1865127416508109e+2 },
    { 6, 0x1.c1a794b616ef0p+2, -0x1.de1be0f217420p-1, -0x1.0afb33f4630a8p+1, -0x1.9d01ca091d474p+1, -0x1.35ccb01246530p+2, -0x1.3060e9308dfc8p+3, 0x1.76e2292a71d28p+1, -0x1.aa941a0f290b0p+0, 0x1.697d978c1a600p+0, -0x1.181d3958a9ea0p+3, -0x1.735843c6609e8p+1, -0x1.ceff0fc10857ap+2, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.10dd9a41cadc4p+1, -0x1.f857e769451eep+1, 0x1.8eb1fe944dafdp+2, 0x1.7a0ddb043c8e3p-18, 2.6095833351193508e-1 },
    { 7, 0x1.f715d187d0780p+2, 0x1.0d14288310bb2p+3, 0x1.1665604b1919ep+3, -0x1.8d5218540f34cp+0, -0x1.528e99e926ed0p+2, -0x1.8d14ec526fc3dp+3, 0x1.020e9245ac9f0p+2, -0x1.ef9c51743bfb0p+1, 0x1.29756b836018ep+2, -0x1.49914c93a045cp+4, 0x1.5b6ee435c2b94p+1, -0x1.11b59d9fd83d7p+4, 0x1.d3c54cfc51f30p+1, -0x1.08ef53fd34f9ap+4, 0x0.0p+0, 0x0.0p+0, 0x1.b734c897036efp+1, -0x1.192a687b6805cp+4, 0x1.d0bc8aa7e9210p+1, 0x1.5bf6ec3bc9500p-16, 2.9872085708713301 },
    { 5, 0x1.ecf221dfdc768p+1, 0x1.beb569385ef04p+2, -0x1.48aad50b248f8p+1, 0x1.01a44d9034436p+2, 0x1.2e9d7d0a5d524p+2, 0x1.e43d053662028p+0, 0x1.c808e493b811cp+2, 0x1.fba75200fa114p+2, 0x1.267350391db8cp+3, 0x1.6cb61df168120p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x1.eb13da771aaf1p+1, 0x1.be472d197e34cp+2, 0x1.322aa1d89312dp+2, 0x1.7f2ea0f9a1ee9p-17, 1.7906166503514925e+15 },
    { 7, 0x1.ba31f87a5e21cp+2, 0x1.c4d7a6a6445e0p-1, 0x1.3c5bec7341b6cp+3, 0x1.ef1535cfed080p-2, -0x1.0624921f5d500p+3, -0x1.395d54db72bfep+2, -0x1.fea91a7532201p+2, 0x1.2f3dda720edd2p+2, -0x1.0a6b53433eb16p+3, 0x1.2fe2a74b214dcp+3, 0x1.2c4e677e0f822p+3, 0x1.2b4551cd6af9cp+1, 0x1.2ac0b394c702ep+3, 0x1.ddc550a021674p+1, 0x0.0p+0, 0x0.0p+0, 0x1.001148cf2fea0p+2, 0x1.1c2a218564bacp+2, 0x1.4b6309ca8b554p+2, 0x1.a0bc10229074fp-19, 8.9088087355078819e+16 },
    { 5, -0x1.3cc79faf26150p+0, 0x1.3959bbe2d7d6cp+1, -0x1.ece428cfbfac0p-3, -0x1.709ee1ccee1c9p+2, -0x1.5ff23c7f90be0p+0, 0x1.5cb7f10a86df0p-1, 0x1.05f31009727bcp+3, 0x1.9ae7a45e8d5a8p+1, -0x1.1c944bf8490edp+2, -0x1.3625305022ab0p+1, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, -0x1.ff22c845485c0p-1, -0x1.abab60e0998b1p-1, 0x1.f80d8ceaec2bap+1, 0x1.29aef5a34379fp-9, 1.3406292412991838e+8 },
    { 5, -0x1.778b680457f8dp+2, -0x1.137ac2c8411bcp+2, 0x1.b18e4700928e0p-1, -0x1.2245674e37e24p+2, 0x1.b6fa9ee4bfa30p+0, -0x1.3edee93ad2be2p+2, 0x1.d5d45aced8cd8p+1, 0x1.74989b49cc6f6p+2, 0x1.8b13f228d0744p+2, 0x1.2f1d436d7038ap+3, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x0.0p+0, 0x1.b655da8dca4c1p+0, -0x1.5ca3922c90c1bp+0, 0x1.116eaab3e03ddp+2, 0x1.eaaf1e2d12179p-10, 5.8216576510701994e+6 }
};

/* The quadrature on those curves: to 1e-11 at the default 16 panels and
 * beyond, 1e-8 at 8 (and 1e-4 at 4), plus twice the relative rounding
 * 2.2e-16 max |p_i - c| / d_min of the integrand near the centre.  The
 * map-level cost (PHF_RADAR_DEFAULT_PANELS) is the same. */
START_TEST(radar_bezier_quadrature_matches_the_high_precision_truth)
{
    static const int panels[5] = { 4, 8, PHF_RADAR_DEFAULT_PANELS, 64, PHF_RADAR_MAX_PANELS };
    size_t i;
    for (i = 0; i < sizeof radar_curve_truth / sizeof radar_curve_truth[0]; ++i) {
        const double *row = radar_curve_truth[i];
        int n = (int)row[0], k;
        phf_vec2 p[8];
        phf_radar rad;
        phf_threat_map m;
        phf_real total;
        double dmin = row[20], truth = row[21], q = 0.0, floor;
        for (k = 0; k < n; ++k) p[k] = phf_v2(row[1 + 2 * k], row[2 + 2 * k]);
        rad.center = phf_v2(row[17], row[18]);
        rad.radius = row[19];
        for (k = 0; k < n; ++k) q = fmax(q, hypot(p[k].x - rad.center.x, p[k].y - rad.center.y));
        floor = 2.0 * 2.2e-16 * q / dmin;
        for (k = 0; k < 5; ++k) {
            phf_real c;
            double tol = (panels[k] < 8 ? 1e-4 : panels[k] < PHF_RADAR_DEFAULT_PANELS ? 1e-8 : 1e-11) + floor;
            ck_assert_ok(phf_radar_cost_bezier(&rad, p, n, dmin, panels[k], &c));
            ck_assert_msg(fabs(c - truth) <= tol * truth, "row %d (degree %d, d_min %g), %d panels: %.17g, "
                          "truth %.17g, rel. error %.3g > %.3g", (int)i, n - 1, dmin, panels[k], c, truth,
                          fabs(c - truth) / truth, tol);
        }
        empty_map(&m);
        m.n_radars = 1;
        m.radar[0] = rad;
        ck_assert_ok(phf_map_radar_cost_bezier(&m, p, n, dmin, 0, &total));
        ck_assert(fabs(total - truth) <= (1e-11 + floor) * truth);
    }
}
END_TEST

START_TEST(sampling_rule_converges_to_the_exact_cost)
{
    phf_radar rad;
    phf_threat_map m;
    phf_vec2 p[6] = { {0, 0}, {3, 4}, {6, -1}, {9, 5}, {12, 1}, {15, 3} };
    phf_vec2 poly[4] = { {-2, 1}, {4, 3.5}, {9, 0.5}, {16, 4} };
    phf_real exact, s, pexact, ps;
    double err_prev = 1e300;
    int np;
    rad.center = phf_v2(7.0, 2.0);
    rad.radius = 5.0;
    ck_assert_ok(phf_radar_cost_bezier(&rad, p, 6, 0.3, 128, &exact));
    ck_assert(exact > 0.0);
    for (np = 25; np <= 25 * 256; np *= 4) {
        double err;
        ck_assert_ok(phf_radar_cost_bezier_sampled(&rad, p, 6, 0.3, np, &s));
        err = fabs(s - exact);
        ck_assert(err < err_prev);
        err_prev = err;
    }
    ck_assert(err_prev < 1e-3 * exact);
    /* Polyline: the paper's rule with equal arc-length spacing. */
    empty_map(&m);
    m.n_radars = 1;
    m.radar[0] = rad;
    ck_assert_ok(phf_map_radar_cost_polyline(&m, poly, 4, 0.3, 0, &pexact));
    err_prev = 1e300;
    for (np = 25; np <= 25 * 256; np *= 4) {
        double err;
        ck_assert_ok(phf_map_radar_cost_polyline(&m, poly, 4, 0.3, np, &ps));
        err = fabs(ps - pexact);
        ck_assert(err < err_prev);
        err_prev = err;
    }
    ck_assert(err_prev < 1e-3 * pexact);
}
END_TEST

START_TEST(map_radar_cost_sums_the_radars)
{
    phf_rng g;
    phf_threat_map m;
    int i, j, k;
    phf_rng_seed(&g, 23u, 1u);
    for (i = 0; i < 50; ++i) {
        phf_vec2 p[6], poly[5];
        phf_real total, one, sum = 0.0, psum = 0.0;
        empty_map(&m);
        m.n_radars = 1 + (int)phf_rng_below(&g, 5);
        for (j = 0; j < m.n_radars; ++j) { m.radar[j].center = rpt(&g, -9, 9); m.radar[j].radius = test_uniform(&g, 0.5, 6); }
        random_curve(&g, p, 6);
        for (k = 0; k < 5; ++k) poly[k] = rpt(&g, -9, 9);
        for (j = 0; j < m.n_radars; ++j) {
            ck_assert_ok(phf_radar_cost_bezier(&m.radar[j], p, 6, 0.2, PHF_RADAR_DEFAULT_PANELS, &one));
            sum += one;
            for (k = 0; k + 1 < 5; ++k) {
                ck_assert_ok(phf_radar_cost_segment(&m.radar[j], poly[k], poly[k + 1], 0.2, &one));
                psum += one;
            }
        }
        ck_assert_ok(phf_map_radar_cost_bezier(&m, p, 6, 0.2, 0, &total));
        assert_relative(total, sum, 1e-12);
        ck_assert_ok(phf_map_radar_cost_polyline(&m, poly, 5, 0.2, 0, &total));
        assert_relative(total, psum, 1e-12);
    }
}
END_TEST

/* ---- Invalid input ------------------------------------------------------------- */
START_TEST(invalid_inputs_give_status)
{
    phf_threat_map m;
    phf_rect r = rect(0, 0, 1, 1), bad = rect(1, 0, 0, 1);
    phf_radar rad;
    phf_vec2 p[9] = { {0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}, {5, 1}, {6, 0}, {7, 1}, {8, 0} };
    phf_real d;
    phf_curve_check c;
    phf_violation v;
    double nan = strtod("nan", NULL);
    rad.center = phf_v2(0, 0); rad.radius = 1;
    empty_map(&m);
    ck_assert_ok(phf_threat_map_validate(&m));
    ck_assert_status(phf_threat_map_validate(NULL), PHF_E_NULL);
    m.n_rects = PHF_MAX_OBSTACLES + 1;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_CAPACITY);
    m.n_rects = -1;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_BAD_ARG);
    m.n_rects = 1; m.rect[0] = bad;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_BAD_ARG);
    m.rect[0] = r; m.rect[0].type = 7;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_BAD_ARG);
    m.rect[0] = r; m.rect[0].ymax = nan;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_NONFINITE);
    m.rect[0] = r;
    ck_assert_ok(phf_threat_map_validate(&m));
    m.n_radars = 1; m.radar[0] = rad; m.radar[0].radius = 0;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_BAD_ARG);
    m.radar[0] = rad; m.radar[0].center.x = nan;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_NONFINITE);
    m.radar[0] = rad;
    m.n_radars = PHF_MAX_RADARS + 1;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_CAPACITY);
    m.n_radars = 1;
    m.area[2] = -20;
    ck_assert_status(phf_threat_map_validate(&m), PHF_E_BAD_ARG);
    m.area[2] = 10;
    ck_assert_ok(phf_threat_map_validate(&m));

    ck_assert_status(phf_point_rect_distance(p[0], NULL, &d), PHF_E_NULL);
    ck_assert_status(phf_point_rect_distance(p[0], &r, NULL), PHF_E_NULL);
    ck_assert_status(phf_point_rect_distance(phf_v2(nan, 0), &r, &d), PHF_E_NONFINITE);
    ck_assert_status(phf_point_rect_signed_distance(p[0], &bad, &d), PHF_E_BAD_ARG);
    ck_assert_status(phf_segment_rect_distance(p[0], phf_v2(0, nan), &r, &d), PHF_E_NONFINITE);
    ck_assert_status(phf_segment_rect_signed_distance(p[0], p[1], &bad, &d), PHF_E_BAD_ARG);
    ck_assert_status(phf_segment_clearance(&m, p[0], p[1], -1.0, &c), PHF_E_BAD_ARG);
    ck_assert_status(phf_segment_clearance(&m, p[0], p[1], nan, &c), PHF_E_NONFINITE);
    ck_assert_status(phf_segment_clearance(&m, p[0], p[1], 1.0, NULL), PHF_E_NULL);
    ck_assert_status(phf_segment_in_area(&m, p[0], p[1], nan, &c), PHF_E_NONFINITE);
    ck_assert_status(phf_point_area_slack(NULL, p[0], &d), PHF_E_NULL);

    ck_assert_status(phf_bezier_clearance(&m, p, 1, 0.5, 10, &c), PHF_E_BAD_ARG);
    ck_assert_status(phf_bezier_clearance(&m, p, PHF_GEOM_MAX_BEZIER_POINTS + 1, 0.5, 10, &c), PHF_E_BAD_ARG);
    ck_assert_status(phf_bezier_clearance(&m, p, 6, 0.5, PHF_GEOM_MAX_DEPTH + 1, &c), PHF_E_BAD_ARG);
    ck_assert_status(phf_bezier_clearance(&m, p, 6, 0.5, -1, &c), PHF_E_BAD_ARG);
    ck_assert_status(phf_bezier_clearance(&m, p, 6, -0.5, 10, &c), PHF_E_BAD_ARG);
    ck_assert_status(phf_bezier_clearance(&m, NULL, 6, 0.5, 10, &c), PHF_E_NULL);
    ck_assert_status(phf_bezier_min_distance(&m, p, 6, -1.0, 10, &c), PHF_E_BAD_ARG);
    ck_assert_status(phf_bezier_in_area(&m, p, 6, nan, 10, &c), PHF_E_NONFINITE);
    ck_assert_status(phf_bezier_violation(&m, p, 6, 0.5, 0.0, 0, &v), PHF_E_BAD_ARG);
    ck_assert_status(phf_polyline_violation(&m, p, 0, 0.5, 0.0, &v), PHF_E_BAD_ARG);
    ck_assert_status(phf_polyline_violation(&m, p, 3, -0.5, 0.0, &v), PHF_E_BAD_ARG);
    p[2].y = nan;
    ck_assert_status(phf_bezier_clearance(&m, p, 6, 0.5, 10, &c), PHF_E_NONFINITE);
    ck_assert_status(phf_radar_cost_bezier(&rad, p, 6, 0.1, 8, &d), PHF_E_NONFINITE);
    p[2].y = 0;
    ck_assert_status(phf_radar_cost_segment(&rad, p[0], p[1], 0.0, &d), PHF_E_BAD_ARG);
    ck_assert_status(phf_radar_cost_segment(NULL, p[0], p[1], 0.1, &d), PHF_E_NULL);
    ck_assert_status(phf_radar_cost_bezier(&rad, p, 6, 0.1, 0, &d), PHF_E_BAD_ARG);
    ck_assert_status(phf_radar_cost_bezier(&rad, p, 6, 0.1, PHF_RADAR_MAX_PANELS + 1, &d), PHF_E_BAD_ARG);
    ck_assert_status(phf_radar_cost_bezier_sampled(&rad, p, 6, 0.1, 0, &d), PHF_E_BAD_ARG);
    ck_assert_status(phf_map_radar_cost_polyline(&m, p, 3, 0.1, -1, &d), PHF_E_BAD_ARG);
    ck_assert_status(phf_map_radar_cost_bezier(&m, p, 6, nan, 0, &d), PHF_E_NONFINITE);
    m.area[0] = nan;
    ck_assert_status(phf_map_radar_cost_bezier(&m, p, 6, 0.1, 0, &d), PHF_E_NONFINITE);
    ck_assert_uint_eq(phf_sizeof_threat_map(), sizeof(phf_threat_map));
    ck_assert_uint_eq(phf_sizeof_rect(), sizeof(phf_rect));
    ck_assert_uint_eq(phf_sizeof_radar(), sizeof(phf_radar));
}
END_TEST

static Suite *make_suite(void)
{
    Suite *s = suite_create("geom");
    TCase *tc = tcase_create("geom");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, point_rect_distance_matches_edge_formula);
    tcase_add_test(tc, segment_rect_distance_matches_minimisation_and_sampling);
    tcase_add_test(tc, segment_clearance_on_random_maps_matches_brute_force);
    tcase_add_test(tc, area_slack_of_points_and_segments);
    tcase_add_test(tc, certified_clearance_never_claims_a_violated_curve_clear);
    tcase_add_test(tc, min_distance_brackets_the_sampled_minimum);
    tcase_add_test(tc, grazing_curves);
    tcase_add_test(tc, signed_clearance_reports_the_depth);
    tcase_add_test(tc, bezier_in_area_against_sampling);
    tcase_add_test(tc, screen_gives_the_verdicts_of_the_full_tests);
    tcase_add_test(tc, trusted_violations_match_the_public_ones);
    tcase_add_test(tc, violation_is_the_exact_penetration_depth);
    tcase_add_test(tc, bezier_violation_is_the_inscribed_polyline_and_agrees_with_the_certificate);
    tcase_add_test(tc, screened_violation_is_the_polyline_against_what_the_screen_could_not_prove);
    tcase_add_test(tc, bezier_violation_skips_only_chords_that_cannot_add);
    tcase_add_test(tc, leg_regions_change_no_screened_violation);
    tcase_add_test(tc, leg_screen_is_the_public_polyline_measure);
    tcase_add_test(tc, radar_segment_closed_form_matches_adaptive_quadrature);
    tcase_add_test(tc, radar_segment_special_cases);
    tcase_add_test(tc, radar_d_min_has_a_floor);
    tcase_add_test(tc, radar_bezier_quadrature_matches_closed_form_on_straight_curves);
    tcase_add_test(tc, radar_bezier_quadrature_on_lines_through_near_and_grazing_the_circles);
    tcase_add_test(tc, radar_bezier_through_the_centre_review_case);
    tcase_add_test(tc, radar_bezier_quadrature_matches_adaptive_quadrature_on_curves);
    tcase_add_test(tc, radar_bezier_quadrature_matches_the_high_precision_truth);
    tcase_add_test(tc, sampling_rule_converges_to_the_exact_cost);
    tcase_add_test(tc, map_radar_cost_sums_the_radars);
    tcase_add_test(tc, invalid_inputs_give_status);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
