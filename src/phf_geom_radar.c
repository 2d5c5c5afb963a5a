/*
 * phf_geom_radar.c -- the radar cost (see phf_geom.h): closed form on
 * segments, graded Gauss-Legendre panels on curves, the paper's sampled
 * rules, and the costs over a whole threat map.  The threat map's other
 * file is phf_geom.c (validation, distances, clearance, violations).
 */
#include "phf/phf_geom.h"
#include "phf_internal_geom.h"
#include "phf_internal_bernstein.h"

/* ---- Validation (phf_internal_geom.h: phf_threat_map_validate uses it too) -- */
phf_status phf_geom_check_radar(const phf_radar *r)
{
    if (!r) return PHF_E_NULL;
    if (!phf_v2_isfinite(r->center) || !phf_isfinite(r->radius)) return PHF_E_NONFINITE;
    if (!(r->radius > PHF_R(0.0))) return PHF_E_BAD_ARG;
    return PHF_OK;
}

/* ---- Radar cost: straight segments in closed form ------------------------------
 * With h the distance of the line to the centre and u the coordinate along
 * it (0 at the foot of the perpendicular), the integrand is 1/(h^2+u^2)^2.
 *   F(v) = int_0^v = v/(2h^2(h^2+v^2)) + atan(v/h)/(2h^3)      (h > 0)
 *   G(u) = int_u^inf = (atan2(h, u) - h u/(h^2+u^2)) / (2h^3)   (u >= 0)
 * G cancels catastrophically when h << u, so there it is summed from its
 * series G(u) = u^-3 sum_{k>=1} (-1)^(k+1) k/(2k+1) (h/u)^(2k-2), which is
 * also right for h = 0.  With h/u <= 1/4, 16 terms reach double precision. */
#define G_SERIES_TERMS 16
static const phf_real g_series[G_SERIES_TERMS] = {
    PHF_R(1.0) / PHF_R(3.0),   -PHF_R(2.0) / PHF_R(5.0),  PHF_R(3.0) / PHF_R(7.0),
    -PHF_R(4.0) / PHF_R(9.0),  PHF_R(5.0) / PHF_R(11.0),  -PHF_R(6.0) / PHF_R(13.0),
    PHF_R(7.0) / PHF_R(15.0),  -PHF_R(8.0) / PHF_R(17.0), PHF_R(9.0) / PHF_R(19.0),
    -PHF_R(10.0) / PHF_R(21.0), PHF_R(11.0) / PHF_R(23.0), -PHF_R(12.0) / PHF_R(25.0),
    PHF_R(13.0) / PHF_R(27.0), -PHF_R(14.0) / PHF_R(29.0), PHF_R(15.0) / PHF_R(31.0),
    -PHF_R(16.0) / PHF_R(33.0)
};

static phf_real kernel_tail(phf_real h, phf_real u)
{
    if (h <= PHF_R(0.25) * u) {
        phf_real x = h / u, y = x * x, s = g_series[G_SERIES_TERMS - 1];
        int k;
        for (k = G_SERIES_TERMS - 2; k >= 0; --k) s = s * y + g_series[k];
        return s / (u * u * u);
    }
    return (phf_atan2(h, u) - h * u / (h * h + u * u)) / (PHF_R(2.0) * h * h * h);
}

static phf_real kernel_head(phf_real h, phf_real v)
{
    return v / (PHF_R(2.0) * h * h * (h * h + v * v)) + phf_atan2(v, h) / (PHF_R(2.0) * h * h * h);
}

/* int_lo^hi du / (h^2 + u^2)^2, lo <= hi; h > 0 when the range holds 0. */
static phf_real kernel_integral(phf_real h, phf_real lo, phf_real hi)
{
    if (!(lo < hi)) return PHF_R(0.0);
    if (hi <= PHF_R(0.0)) { phf_real s = lo; lo = -hi; hi = -s; }
    if (lo >= PHF_R(0.0)) return kernel_tail(h, lo) - kernel_tail(h, hi);
    return kernel_head(h, -lo) + kernel_head(h, hi);
}

/* int over [lo, hi] of 1 / max(h^2 + u^2, d_min^2)^2 du. */
static phf_real clamped_integral(phf_real h, phf_real lo, phf_real hi, phf_real d_min)
{
    phf_real a, inner, dm4;
    if (!(lo < hi)) return PHF_R(0.0);
    if (h >= d_min) return kernel_integral(h, lo, hi);
    a = phf_sqrt((d_min - h) * (d_min + h));
    dm4 = d_min * d_min * d_min * d_min;
    inner = phf_max(phf_min(hi, a) - phf_max(lo, -a), PHF_R(0.0)) / dm4;
    return inner + kernel_integral(h, lo, phf_min(hi, -a)) + kernel_integral(h, phf_max(lo, a), hi);
}

static phf_real radar_segment(const phf_radar *rad, phf_vec2 a, phf_vec2 b, phf_real d_min)
{
    phf_vec2 d = phf_v2_sub(b, a), w = phf_v2_sub(a, rad->center), e;
    phf_real len = phf_v2_norm(d), u0, h, rho, R = rad->radius;
    if (!(len > PHF_R(0.0))) return PHF_R(0.0);
    e = phf_v2_scale(d, PHF_R(1.0) / len);
    u0 = phf_v2_dot(w, e);
    h = phf_fabs(phf_v2_cross(w, e));
    if (h >= R) return PHF_R(0.0);
    rho = phf_sqrt((R - h) * (R + h));
    return clamped_integral(h, phf_max(u0, -rho), phf_min(u0 + len, rho), d_min);
}

static phf_status check_radar_args(const phf_radar *radar, phf_real d_min, const phf_real *cost)
{
    phf_status st;
    if (!cost) return PHF_E_NULL;
    if ((st = phf_geom_check_radar(radar)) != PHF_OK) return st;
    if (!phf_isfinite(d_min)) return PHF_E_NONFINITE;
    if (!(d_min >= PHF_RADAR_MIN_D_MIN)) return PHF_E_BAD_ARG;   /* d_min^4 stays a normal double */
    return PHF_OK;
}

phf_status phf_radar_cost_segment(const phf_radar *radar, phf_vec2 a, phf_vec2 b, phf_real d_min,
                                  phf_real *cost)
{
    phf_status st = check_radar_args(radar, d_min, cost);
    if (st != PHF_OK) return st;
    if (!phf_v2_isfinite(a) || !phf_v2_isfinite(b)) return PHF_E_NONFINITE;
    *cost = radar_segment(radar, a, b, d_min);
    return PHF_OK;
}

/* ---- Radar cost: curves ------------------------------------------------------------
 * The integrand |r'(t)| / max(d(t), d_min)^4, d = |r(t) - c|, is analytic
 * except where it jumps (the disc's edge), where it has a kink (the d_min
 * circle), and near its complex singularities: the zeros of d^2, at about
 * d / sqrt(|r'|^2 + d |r''|) from a real t (the peak at a closest
 * approach), and those of |r'|^2, at about |r'| / sqrt(|r''|^2 + |r'| |r'''|)
 * (a slow point, a near-cusp).  So: the crossings of both circles are found
 * first, by subdivision of the curve (none is missed unless the curve meets
 * a circle within 2^-RADAR_CROSS_DEPTH of the parameter range without
 * crossing it, or the piece budget runs out), and split the parameter
 * range into parts of one kind (outside the disc: nothing; inside the d_min
 * circle: |r'| / d_min^4; between: |r'| / d^4).  Each part gets its share
 * of the base panels, and every panel [a, b], w = b - a, is then halved
 * until, with V, A, J the largest |r'|, |r''|, |r'''| and d_lo (at least
 * d_min between the circles), s_lo the least d and |r'| that the hulls of
 * the panel's own control points allow,
 *   w sqrt(V^2 + d_lo A) <= grade d_lo   and   w sqrt(A^2 + s_lo J) <= grade s_lo:
 * the singularities then lie at least 2 / grade half-widths from the panel,
 * where 8-point Gauss-Legendre converges like (grade / 4)^16, and the
 * panels grade geometrically towards a closest approach or a slow point
 * wherever it is.  grade = 8 / n_panels.  The bounds come from the control
 * points of r - c, r', r'' and r''' restricted to the panel (not from
 * differences of the restricted points of r, which cancel on short
 * panels). */

/* 8-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun 25.4.30). */
static const phf_real gl_x[PHF_RADAR_GL_NODES / 2] = {
    PHF_R(0.1834346424956498049394761), PHF_R(0.5255324099163289858177390),
    PHF_R(0.7966664774136267395915539), PHF_R(0.9602898564975362316835609)
};
static const phf_real gl_w[PHF_RADAR_GL_NODES / 2] = {
    PHF_R(0.3626837833783619829651504), PHF_R(0.3137066458778872873379622),
    PHF_R(0.2223810344533744705443560), PHF_R(0.1012285362903762591525314)
};

/* Deepest subdivision of the crossing search and of a base panel, the most
 * pieces the crossing search examines per circle, the most panels one call
 * integrates (then refinement stops: bounded work), bisection steps. */
#define RADAR_CROSS_DEPTH 50
#define RADAR_PANEL_DEPTH 50
#define RADAR_CROSS_PIECES 4096
#define RADAR_PANEL_BUDGET 8192
#define RADAR_BISECTIONS 64
/* A curve of degree <= 7 crosses a circle at most 14 times. */
#define RADAR_MAX_CROSSINGS (2 * PHF_GEOM_MAX_BEZIER_POINTS)
/* grade = RADAR_GRADE_PANELS / n_panels: 1/2 at the default 16 panels. */
#define RADAR_GRADE_PANELS PHF_R(8.0)

typedef struct radar_curve {
    /* deriv[k]: the control points of the k-th derivative (n - k of them),
     * deriv[0] those of r(t) - c, km */
    phf_vec2 deriv[4][PHF_GEOM_MAX_BEZIER_POINTS];
    int n;
    phf_real d_min, dmin2, grade;
} radar_curve;

/* d(t). */
static phf_real rc_dist(const radar_curve *rc, phf_real t)
{
    return phf_v2_norm(phf_bezier_eval(rc->deriv[0], rc->n, t, NULL));
}

static phf_real rc_integrand(const radar_curve *rc, phf_real t)
{
    phf_vec2 dp, p = phf_bezier_eval(rc->deriv[0], rc->n, t, &dp);
    phf_real d2 = phf_max(p.x * p.x + p.y * p.y, rc->dmin2);
    return phf_v2_norm(dp) / (d2 * d2);
}

static phf_real rc_gauss(const radar_curve *rc, phf_real a, phf_real b)
{
    phf_real mid = PHF_R(0.5) * (a + b), half = PHF_R(0.5) * (b - a), s = PHF_R(0.0);
    int k;
    for (k = 0; k < PHF_RADAR_GL_NODES / 2; ++k)
        s += gl_w[k] * (rc_integrand(rc, mid - half * gl_x[k]) + rc_integrand(rc, mid + half * gl_x[k]));
    return half * s;
}

/* The t in (lo, hi) where d crosses rho, given (d(lo) <= rho) == in_lo != (d(hi) <= rho). */
static phf_real rc_bisect(const radar_curve *rc, phf_real lo, phf_real hi, phf_real rho, int in_lo)
{
    int k;
    for (k = 0; k < RADAR_BISECTIONS; ++k) {
        phf_real mid = PHF_R(0.5) * (lo + hi);
        if (!(mid > lo && mid < hi)) break;
        if ((!(rc_dist(rc, mid) > rho)) == in_lo) lo = mid; else hi = mid;
    }
    return PHF_R(0.5) * (lo + hi);
}

/* Lower bound over the hull of p[0 .. n-1] of x.e, e the direction of
 * p[0] + p[n-1] (a bound on |x| over the hull where it is > 0). */
static phf_real hull_lower(const phf_vec2 *p, int n)
{
    phf_vec2 e = phf_v2_add(p[0], p[n - 1]);
    phf_real len = phf_v2_norm(e), lo;
    int i;
    if (!(len > PHF_R(0.0))) return PHF_R(0.0);
    lo = phf_v2_dot(p[0], e) / len;
    for (i = 1; i < n; ++i) lo = phf_min(lo, phf_v2_dot(p[i], e) / len);
    return lo;
}

/* The largest |p_i|: a bound on |x| over the hull. */
static phf_real max_norm(const phf_vec2 *p, int n)
{
    phf_real big = PHF_R(0.0);
    int i;
    for (i = 0; i < n; ++i) big = phf_max(big, phf_v2_norm(p[i]));
    return big;
}

/* The crossings of the circle d = rho, in increasing order, into tc[]; the
 * number is returned.  A piece is dismissed when the hull of its control
 * points lies outside the circle (hull_lower) or inside it (max_norm); a piece on
 * which d is monotone (every P_i.(P_j+1 - P_j) of one sign: the bilinear
 * form's extremes over the two hulls are at their vertices) crosses at most
 * once, where its ends' sides differ; any other piece is halved. */
static int rc_crossings(const radar_curve *rc, phf_real rho, phf_real *tc)
{
    /* Pieces are taken left to right: the stack holds the right ends still
     * to reach (and their depths); a piece starts where the last ended. */
    phf_real ends[RADAR_CROSS_DEPTH + 2], a = PHF_R(0.0);
    unsigned char depths[RADAR_CROSS_DEPTH + 2];
    int top = 1, nc = 0, pieces = 0, cls = !(rc_dist(rc, PHF_R(0.0)) > rho), n = rc->n;
    ends[0] = PHF_R(1.0);
    depths[0] = 0;
    while (top > 0) {
        phf_real b = ends[top - 1], m = PHF_R(0.5) * (a + b), mn, mx;
        phf_vec2 P[PHF_GEOM_MAX_BEZIER_POINTS];
        int depth = depths[top - 1], i, j, in_a, in_b;
        --top;
        ++pieces;
        phf_bezier_restrict(rc->deriv[0], n, a, b, P);
        if (hull_lower(P, n) > rho || max_norm(P, n) < rho) {        /* wholly outside or inside */
            a = b;
            continue;
        }
        mn = mx = phf_v2_dot(P[0], phf_v2_sub(P[1], P[0]));
        for (i = 0; i < n; ++i)
            for (j = 0; j + 1 < n; ++j) {
                phf_real v = phf_v2_dot(P[i], phf_v2_sub(P[j + 1], P[j]));
                mn = phf_min(mn, v);
                mx = phf_max(mx, v);
            }
        if (!(mn > PHF_R(0.0) || mx < PHF_R(0.0)) && depth < RADAR_CROSS_DEPTH &&
            pieces + top < RADAR_CROSS_PIECES && m > a && m < b) {
            ends[top] = b; ends[top + 1] = m;
            depths[top] = depths[top + 1] = (unsigned char)(depth + 1);
            top += 2;
            continue;
        }
        /* Monotone (or the limits reached: an odd number of crossings
         * where the sides differ, counted as one; a graze otherwise). */
        in_a = !(rc_dist(rc, a) > rho);
        in_b = !(rc_dist(rc, b) > rho);
        if (in_a != in_b && in_b != cls && nc < RADAR_MAX_CROSSINGS) {
            tc[nc++] = rc_bisect(rc, a, b, rho, in_a);
            cls = in_b;
        }
        a = b;
    }
    return nc;
}

/* The control points of derivative k (k = 0 .. 3, n - k >= 1 of them) over
 * [a, b], in units of the curve parameter t: restricted from the whole
 * curve's (so no differences of nearby points are taken). */
static int rc_restrict(const radar_curve *rc, int k, phf_real a, phf_real b, phf_vec2 *out)
{
    int m = rc->n - k;
    if (m <= 0) return 0;
    if (m == 1) out[0] = rc->deriv[k][0];
    else phf_bezier_restrict(rc->deriv[k], m, a, b, out);
    return m;
}

/* A panel [a, b] short against the local scales (see above): the hulls of
 * its own control points of r, r', r'', r''' give d_lo, s_lo and the
 * bounds of |r'|, |r''|, |r'''| on it; clamp: inside the d_min circle,
 * where only |r'| matters. */
static int rc_fine(const radar_curve *rc, phf_real a, phf_real b, int clamp)
{
    phf_vec2 P[PHF_GEOM_MAX_BEZIER_POINTS];
    phf_real w = b - a, v, acc, jerk;
    int m;
    m = rc_restrict(rc, 2, a, b, P);
    acc = max_norm(P, m);
    m = rc_restrict(rc, 3, a, b, P);
    jerk = max_norm(P, m);
    m = rc_restrict(rc, 1, a, b, P);
    v = max_norm(P, m);
    if (acc > PHF_R(0.0)) {
        phf_real sl = hull_lower(P, m);
        if (!(sl > PHF_R(0.0)) || w * phf_sqrt(acc * acc + sl * jerk) > rc->grade * sl) return 0;
    }
    if (!clamp) {
        phf_real dl;
        m = rc_restrict(rc, 0, a, b, P);
        dl = phf_max(hull_lower(P, m), rc->d_min);
        if (w * phf_sqrt(v * v + dl * acc) > rc->grade * dl) return 0;
    }
    return 1;
}

/* The integral over the part [t0, t1] in `panels` base panels, each halved
 * (left to right: the stack holds the right ends still to reach) until it
 * is fine, to RADAR_PANEL_DEPTH halvings and while *budget lasts. */
static phf_real rc_part(const radar_curve *rc, phf_real t0, phf_real t1, int panels, int clamp, int *budget)
{
    phf_real ends[RADAR_PANEL_DEPTH + 1], sum = PHF_R(0.0), width = (t1 - t0) / (phf_real)panels;
    int p;
    for (p = 0; p < panels; ++p) {
        phf_real cur = t0 + width * (phf_real)p;
        int top = 1;
        ends[0] = p == panels - 1 ? t1 : cur + width;
        while (top > 0) {
            phf_real e = ends[top - 1], m = PHF_R(0.5) * (cur + e);
            if (top <= RADAR_PANEL_DEPTH && *budget > 0 && m > cur && m < e && !rc_fine(rc, cur, e, clamp)) {
                ends[top++] = m;
                continue;
            }
            sum += rc_gauss(rc, cur, e);
            if (*budget > 0) --*budget;
            cur = e;
            --top;
        }
    }
    return sum;
}

static void rc_init(radar_curve *rc, const phf_radar *rad, const phf_vec2 *ctrl, int n, phf_real d_min,
                    int n_panels)
{
    int j, k;
    rc->n = n;
    for (k = 0; k < n; ++k) rc->deriv[0][k] = phf_v2_sub(ctrl[k], rad->center);
    for (j = 1; j < 4; ++j)
        for (k = 0; k + j < n; ++k)
            rc->deriv[j][k] = phf_v2_scale(phf_v2_sub(rc->deriv[j - 1][k + 1], rc->deriv[j - 1][k]),
                                           (phf_real)(n - j));
    rc->d_min = d_min;
    rc->dmin2 = d_min * d_min;
    rc->grade = RADAR_GRADE_PANELS / (phf_real)n_panels;
}

/* The cost of the curve for one radar (see above): n_panels base panels
 * shared among the parts inside the disc by their parameter length (at
 * least one each). */
static phf_real radar_bezier(const phf_radar *rad, const phf_vec2 *ctrl, int n, phf_real d_min, int n_panels)
{
    phf_real tr[RADAR_MAX_CROSSINGS], td[RADAR_MAX_CROSSINGS], brk[2 * RADAR_MAX_CROSSINGS + 2];
    unsigned char kind[2 * RADAR_MAX_CROSSINGS + 1];
    radar_curve rc;
    phf_real sum = PHF_R(0.0), inside_len = PHF_R(0.0), R = rad->radius, rho_in = phf_min(d_min, rad->radius);
    int nr, nd, i = 0, j = 0, nb = 0, k, budget = RADAR_PANEL_BUDGET;
    phf_box box = phf_geom_points_box(ctrl, n);
    if (!phf_disc_meets_box(rad->center, R, &box)) return PHF_R(0.0);     /* the hull misses the disc */
    rc_init(&rc, rad, ctrl, n, d_min, n_panels);
    if (!(max_norm(rc.deriv[1], n - 1) > PHF_R(0.0))) return PHF_R(0.0);   /* a point: no length */
    nr = rc_crossings(&rc, R, tr);
    nd = rho_in < R ? rc_crossings(&rc, rho_in, td) : 0;
    /* Merge the two sorted lists into the parts [brk[k], brk[k + 1]]. */
    brk[nb++] = PHF_R(0.0);
    while (i < nr || j < nd) brk[nb++] = (j >= nd || (i < nr && tr[i] < td[j])) ? tr[i++] : td[j++];
    brk[nb] = PHF_R(1.0);
    for (k = 0; k < nb; ++k) {
        phf_real d = rc_dist(&rc, PHF_R(0.5) * (brk[k] + brk[k + 1]));
        kind[k] = (unsigned char)(d > R ? 0 : (d > rho_in ? 1 : 2));   /* outside, between, inside d_min */
        if (kind[k] && brk[k + 1] > brk[k]) inside_len += brk[k + 1] - brk[k];
    }
    for (k = 0; k < nb; ++k) {
        phf_real len = brk[k + 1] - brk[k];
        int panels;
        if (!kind[k] || !(len > PHF_R(0.0))) continue;
        panels = (int)phf_floor((phf_real)n_panels * len / inside_len + PHF_R(0.5));
        panels = panels < 1 ? 1 : panels;
        sum += rc_part(&rc, brk[k], brk[k + 1], panels, kind[k] == 2, &budget);
    }
    return sum;
}

/* The paper's rule on a curve: midpoints in t, each weighing |r'| / N_p. */
static phf_real radar_bezier_sampled(const phf_radar *rad, const phf_vec2 *ctrl, int n, phf_real d_min, int n_p)
{
    phf_real sum = PHF_R(0.0), R2 = rad->radius * rad->radius, dmin2 = d_min * d_min;
    int i;
    for (i = 0; i < n_p; ++i) {
        phf_vec2 dp, p = phf_bezier_eval(ctrl, n, ((phf_real)i + PHF_R(0.5)) / (phf_real)n_p, &dp);
        phf_real dx = p.x - rad->center.x, dy = p.y - rad->center.y, d2 = dx * dx + dy * dy;
        if (d2 <= R2) {
            d2 = phf_max(d2, dmin2);
            sum += phf_v2_norm(dp) / (d2 * d2);
        }
    }
    return sum / (phf_real)n_p;
}

phf_status phf_radar_cost_bezier(const phf_radar *radar, const phf_vec2 *ctrl, int n_ctrl, phf_real d_min,
                                 int n_panels, phf_real *cost)
{
    phf_status st = check_radar_args(radar, d_min, cost);
    if (st != PHF_OK) return st;
    if ((st = phf_geom_check_ctrl(ctrl, n_ctrl)) != PHF_OK) return st;
    if (n_panels < 1 || n_panels > PHF_RADAR_MAX_PANELS) return PHF_E_BAD_ARG;
    *cost = radar_bezier(radar, ctrl, n_ctrl, d_min, n_panels);
    return PHF_OK;
}

phf_status phf_radar_cost_bezier_sampled(const phf_radar *radar, const phf_vec2 *ctrl, int n_ctrl,
                                         phf_real d_min, int n_p, phf_real *cost)
{
    phf_status st = check_radar_args(radar, d_min, cost);
    if (st != PHF_OK) return st;
    if ((st = phf_geom_check_ctrl(ctrl, n_ctrl)) != PHF_OK) return st;
    if (n_p < 1 || n_p > PHF_GEOM_MAX_SAMPLES) return PHF_E_BAD_ARG;
    *cost = radar_bezier_sampled(radar, ctrl, n_ctrl, d_min, n_p);
    return PHF_OK;
}

/* ---- Radar cost over a map ------------------------------------------------------------ */
/* The paper's rule on a polyline: n_p points at (i + 1/2) L / n_p of arc length. */
static phf_real radar_polyline_sampled(const phf_radar *rad, const phf_vec2 *pts, int n_pts, phf_real total,
                                       phf_real d_min, int n_p)
{
    phf_real step = total / (phf_real)n_p, cum = PHF_R(0.0), sum = PHF_R(0.0);
    phf_real R2 = rad->radius * rad->radius, dmin2 = d_min * d_min;
    int seg = 0, i;
    phf_real len = phf_v2_norm(phf_v2_sub(pts[1], pts[0]));
    for (i = 0; i < n_p; ++i) {
        phf_real s = ((phf_real)i + PHF_R(0.5)) * step, u, dx, dy, d2;
        phf_vec2 p;
        while (s > cum + len && seg < n_pts - 2) {
            cum += len;
            ++seg;
            len = phf_v2_norm(phf_v2_sub(pts[seg + 1], pts[seg]));
        }
        u = len > PHF_R(0.0) ? phf_clamp((s - cum) / len, PHF_R(0.0), PHF_R(1.0)) : PHF_R(0.0);
        p = phf_v2_add(pts[seg], phf_v2_scale(phf_v2_sub(pts[seg + 1], pts[seg]), u));
        dx = p.x - rad->center.x; dy = p.y - rad->center.y; d2 = dx * dx + dy * dy;
        if (d2 <= R2) {
            d2 = phf_max(d2, dmin2);
            sum += step / (d2 * d2);
        }
    }
    return sum;
}

static phf_status check_map_radar_args(const phf_threat_map *map, phf_real d_min, int n_p, const phf_real *cost)
{
    phf_status st;
    if (!cost) return PHF_E_NULL;
    if ((st = phf_threat_map_validate(map)) != PHF_OK) return st;
    if (!phf_isfinite(d_min)) return PHF_E_NONFINITE;
    if (!(d_min >= PHF_RADAR_MIN_D_MIN) || n_p < 0 || n_p > PHF_GEOM_MAX_SAMPLES) return PHF_E_BAD_ARG;
    return PHF_OK;
}

phf_status phf_map_radar_cost_polyline(const phf_threat_map *map, const phf_vec2 *pts, int n_pts,
                                       phf_real d_min, int n_p, phf_real *cost)
{
    phf_box box;
    phf_real total = PHF_R(0.0), sum = PHF_R(0.0);
    int i, j;
    phf_status st = check_map_radar_args(map, d_min, n_p, cost);
    if (st != PHF_OK) return st;
    if ((st = phf_geom_check_points(pts, n_pts, 1, 0x7fffffff)) != PHF_OK) return st;
    *cost = PHF_R(0.0);
    if (n_pts < 2) return PHF_OK;
    box = phf_geom_points_box(pts, n_pts);
    for (i = 1; i < n_pts; ++i) total += phf_v2_norm(phf_v2_sub(pts[i], pts[i - 1]));
    for (j = 0; j < map->n_radars; ++j) {
        const phf_radar *rad = &map->radar[j];
        if (!phf_disc_meets_box(rad->center, rad->radius, &box)) continue;
        if (n_p > 0) {
            if (total > PHF_R(0.0)) sum += radar_polyline_sampled(rad, pts, n_pts, total, d_min, n_p);
        } else {
            for (i = 1; i < n_pts; ++i) sum += radar_segment(rad, pts[i - 1], pts[i], d_min);
        }
    }
    *cost = sum;
    return PHF_OK;
}

phf_status phf_map_radar_cost_bezier(const phf_threat_map *map, const phf_vec2 *ctrl, int n_ctrl,
                                     phf_real d_min, int n_p, phf_real *cost)
{
    phf_box box;
    phf_real sum = PHF_R(0.0);
    int j;
    phf_status st = check_map_radar_args(map, d_min, n_p, cost);
    if (st != PHF_OK) return st;
    if ((st = phf_geom_check_ctrl(ctrl, n_ctrl)) != PHF_OK) return st;
    box = phf_geom_points_box(ctrl, n_ctrl);
    for (j = 0; j < map->n_radars; ++j) {
        const phf_radar *rad = &map->radar[j];
        if (!phf_disc_meets_box(rad->center, rad->radius, &box)) continue;
        sum += n_p > 0 ? radar_bezier_sampled(rad, ctrl, n_ctrl, d_min, n_p)
                       : radar_bezier(rad, ctrl, n_ctrl, d_min, PHF_RADAR_DEFAULT_PANELS);
    }
    *cost = sum;
    return PHF_OK;
}
