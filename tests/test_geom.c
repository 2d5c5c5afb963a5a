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
    tcase_add_test(tc, radar_bezier_quadrature_matches_adaptive_quadrature_on_curves);
    tcase_add_test(tc, sampling_rule_converges_to_the_exact_cost);
    tcase_add_test(tc, map_radar_cost_sums_the_radars);
    tcase_add_test(tc, invalid_inputs_give_status);
    suite_add_tcase(s, tc);
    return s;
}

PHF_CHECK_MAIN()
