/* phf_g2.c -- curvature-continuous legs of three PH quintics (see phf_g2.h). */
#include <string.h>
#include "phf/phf_g2.h"
#include "phf_internal_complex.h"
#include "phf_internal_ph.h"
#include "phf_internal_attr.h"

#if PHF_WITH_G2

/* Keeps the Gauss-Newton arrays out of the caller's frame, so that they and
 * phf_g2_triarc's never add up on the stack. */
#define G2_NOINLINE PHF_NOINLINE

/* z (1 + i s): z turned and stretched by the real s. */
static phf_vec2 cx_one_plus_i(phf_vec2 z, phf_real s)
{
    return phf_v2(z.x - s * z.y, z.y + s * z.x);
}

/* sqrt(m) e^(i theta / 2). */
static phf_vec2 half_angle_root(phf_real theta, phf_real m)
{
    phf_real s, c, r = phf_sqrt(m);
    phf_sincos(PHF_R(0.5) * theta, &s, &c);
    return phf_v2(r * c, r * s);
}

static phf_vec2 lin2(phf_real ka, phf_vec2 a, phf_real kb, phf_vec2 b)
{
    return phf_v2(ka * a.x + kb * b.x, ka * a.y + kb * b.y);
}

/* ---- The triarc ------------------------------------------------------------ */

/* The Hermite data's rule, and finite end curvatures (a NaN one is
 * PHF_E_NONFINITE before any other finding, as for the rest). */
static phf_status triarc_check(phf_vec2 p0, phf_real theta0, phf_real m0, phf_real kappa0,
                               phf_vec2 p1, phf_real theta1, phf_real m1, phf_real kappa1)
{
    if (!phf_isfinite(kappa0) || !phf_isfinite(kappa1)) return PHF_E_NONFINITE;
    return phf_ph5_ends_check(p0, theta0, m0, p1, theta1, m1);
}

/* The three pieces from a0, a1, e, b1, b2 (c and g follow), from p0; the
 * last control point is set to p1. */
static phf_status triarc_pieces(phf_vec2 p0, phf_vec2 p1, phf_vec2 a0, phf_vec2 a1, phf_vec2 e,
                                phf_vec2 b1, phf_vec2 b2, phf_ph5 out[PHF_G2_PIECES])
{
    phf_vec2 c = lin2(PHF_R(0.5), a1, PHF_R(0.5), e), g = lin2(PHF_R(0.5), e, PHF_R(0.5), b1);
    phf_status st;
    if ((st = phf_ph5_from_preimage(p0, a0, a1, c, &out[0])) != PHF_OK) return st;
    if ((st = phf_ph5_from_preimage(out[0].p[5], c, e, g, &out[1])) != PHF_OK) return st;
    if ((st = phf_ph5_from_preimage(out[1].p[5], g, b1, b2, &out[2])) != PHF_OK) return st;
    out[2].p[5] = p1;
    return PHF_OK;
}

/* The free preimage coefficients of one candidate triarc. */
typedef struct triarc_w {
    phf_vec2 a0, a1, e, b1, b2;
} triarc_w;

/* The four candidates' coefficients, in the documented order. */
static phf_status triarc_preimages(phf_vec2 p0, phf_real theta0, phf_real m0, phf_real kappa0,
                                   phf_vec2 p1, phf_real theta1, phf_real m1, phf_real kappa1, triarc_w w[4])
{
    phf_vec2 a0, a1, dp;
    phf_status st;
    int sign, root;
    if ((st = triarc_check(p0, theta0, m0, kappa0, p1, theta1, m1, kappa1)) != PHF_OK) return st;
    a0 = half_angle_root(theta0, m0);
    a1 = cx_one_plus_i(a0, PHF_R(0.25) * kappa0 * m0);
    dp = phf_v2_sub(p1, p0);
    for (sign = 0; sign < 2; ++sign) {
        phf_vec2 b2 = half_angle_root(theta1, m1), b1, lin, cst, disc, r;
        if (sign) b2 = phf_v2_scale(b2, PHF_R(-1.0));
        b1 = cx_one_plus_i(b2, PHF_R(-0.25) * kappa1 * m1);
        /* 33 e^2 + lin e + cst = 0 */
        lin = phf_v2_add(phf_v2_scale(phf_v2_add(a0, b2), PHF_R(2.0)),
                         phf_v2_scale(phf_v2_add(a1, b1), PHF_R(25.0)));
        cst = phf_v2_scale(phf_v2_add(phf_cx_mul(a0, a0), phf_cx_mul(b2, b2)), PHF_R(12.0));
        cst = phf_v2_add(cst, phf_v2_scale(phf_v2_add(phf_cx_mul(a0, a1), phf_cx_mul(b1, b2)), PHF_R(14.0)));
        cst = phf_v2_add(cst, phf_v2_scale(phf_v2_add(phf_cx_mul(a1, a1), phf_cx_mul(b1, b1)), PHF_R(20.0)));
        cst = phf_v2_add(cst, phf_cx_mul(a1, b1));
        cst = phf_v2_sub(cst, phf_v2_scale(dp, PHF_R(60.0)));
        disc = phf_v2_sub(phf_cx_mul(lin, lin), phf_v2_scale(cst, PHF_R(132.0)));
        r = phf_cx_sqrt(disc);
        for (root = 0; root < 2; ++root) {
            triarc_w *o = &w[2 * sign + root];
            o->a0 = a0; o->a1 = a1; o->b1 = b1; o->b2 = b2;
            o->e = phf_v2_scale(phf_v2_add(phf_v2_scale(lin, PHF_R(-1.0)), root ? phf_v2_scale(r, PHF_R(-1.0)) : r),
                                PHF_R(1.0) / PHF_R(66.0));
        }
    }
    return PHF_OK;
}

static phf_status triarc_build(phf_vec2 p0, phf_vec2 p1, const triarc_w *w, phf_ph5 out[PHF_G2_PIECES])
{
    return triarc_pieces(p0, p1, w->a0, w->a1, w->e, w->b1, w->b2, out);
}

phf_status phf_g2_triarc_candidates(phf_vec2 p0, phf_real theta0, phf_real m0, phf_real kappa0,
                                    phf_vec2 p1, phf_real theta1, phf_real m1, phf_real kappa1,
                                    phf_ph5 out[4][PHF_G2_PIECES])
{
    triarc_w w[4];
    phf_status st;
    int k;
    if (!out) return PHF_E_NULL;
    if ((st = triarc_preimages(p0, theta0, m0, kappa0, p1, theta1, m1, kappa1, w)) != PHF_OK) return st;
    for (k = 0; k < 4; ++k)
        if ((st = triarc_build(p0, p1, &w[k], out[k])) != PHF_OK) return st;
    return PHF_OK;
}

/* |a - b| <= 1e-9 max(|a|, |b|) + abs_tol */
static int tied(phf_real a, phf_real b, phf_real abs_tol)
{
    return phf_fabs(a - b) <= PHF_R(1e-9) * phf_max(phf_fabs(a), phf_fabs(b)) + abs_tol;
}

/* Total turning (rad; -1 if a piece has a cusp) and arc length (km) of a
 * candidate, one piece after another (neither depends on where a piece starts);
 * the status of building a piece (PHF_E_NONFINITE on overflow). */
static phf_status triarc_measure(phf_vec2 p0, const triarc_w *w, phf_real *turning, phf_real *length)
{
    phf_vec2 c = lin2(PHF_R(0.5), w->a1, PHF_R(0.5), w->e), g = lin2(PHF_R(0.5), w->e, PHF_R(0.5), w->b1);
    phf_vec2 pw[PHF_G2_PIECES][3];
    phf_ph5 piece;
    int j;
    pw[0][0] = w->a0; pw[0][1] = w->a1; pw[0][2] = c;
    pw[1][0] = c;     pw[1][1] = w->e;  pw[1][2] = g;
    pw[2][0] = g;     pw[2][1] = w->b1; pw[2][2] = w->b2;
    *turning = PHF_R(0.0);
    *length = PHF_R(0.0);
    for (j = 0; j < PHF_G2_PIECES; ++j) {
        phf_real t;
        phf_status st = phf_ph5_from_preimage(p0, pw[j][0], pw[j][1], pw[j][2], &piece);
        if (st != PHF_OK) return st;
        if (phf_ph5_total_turning(&piece, &t) != PHF_OK) {
            *turning = PHF_R(-1.0);
            return PHF_OK;
        }
        *turning += t;
        *length += piece.length;
    }
    return PHF_OK;
}

/* The candidates are measured one piece at a time and only the chosen one
 * is built (no candidate triarcs on the stack). */
phf_status phf_g2_triarc(phf_vec2 p0, phf_real theta0, phf_real m0, phf_real kappa0,
                         phf_vec2 p1, phf_real theta1, phf_real m1, phf_real kappa1,
                         phf_ph5 out[PHF_G2_PIECES])
{
    triarc_w w[4];
    phf_real tbest = PHF_R(0.0), lbest = PHF_R(0.0);
    phf_status st;
    int k, best = -1;
    if (!out) return PHF_E_NULL;
    if ((st = triarc_preimages(p0, theta0, m0, kappa0, p1, theta1, m1, kappa1, w)) != PHF_OK) return st;
    for (k = 0; k < 4; ++k) {
        phf_real tk, lk;
        if ((st = triarc_measure(p0, &w[k], &tk, &lk)) != PHF_OK) return st;
        if (tk < PHF_R(0.0)) continue;                           /* a cusp */
        if (best < 0 || (tied(tk, tbest, PHF_R(1e-12)) ? (lk < lbest && !tied(lk, lbest, PHF_R(0.0)))
                                                         : tk < tbest)) {
            best = k; tbest = tk; lbest = lk;
        }
    }
    if (best < 0) return PHF_E_DEGENERATE;
    return triarc_build(p0, p1, &w[best], out);
}

/* ---- Curvature-rate continuity: the G3 triarc ------------------------------ */

/* Unknowns (12 reals): tau0, tau1 (tangential parts of w' at the leg's
 * ends), then the complex a2, c0, c1, c2, b0 of
 *     A = (a0, a1, a2), M = (c0, c1, c2), B = (b0, b1, b2);
 * residuals (10, scaled by the chord L to be dimensionless): the tangent
 * directions and the curvatures and their rates agree at both junctions,
 * the rates at both ends are the prescribed ones, and the pieces close. */
#define G3_UNKNOWNS 12
#define G3_RESIDUALS 10
#define G3_MAX_ITER 40
#define G3_MAX_HALVINGS 12
#define G3_TOL PHF_R(1e-13)
#define G3_ACCEPT PHF_R(1e-11)

typedef struct g3_problem {
    phf_vec2 a0, b2, dp;            /* start preimage, end preimage, p1 - p0 */
    phf_real k0, m0, k1, m1;        /* end curvatures and moduli */
    phf_real dk0, dk1;              /* prescribed dkappa/ds at the ends, 1/km^2 */
    int fix0, fix1;                 /* whether they are prescribed (else free) */
    int nr;                         /* residuals: 8 + fix0 + fix1 */
    phf_real len;                   /* |p1 - p0|, km */
} g3_problem;

/* Piece j (0: A, 1: M, 2: B) of the unknowns x, as its preimage w[0..2]
 * (one piece at a time, to keep the frames small). */
static void g3_piece(const g3_problem *pb, const phf_real *x, int j, phf_vec2 w[3])
{
    if (j == 0) {
        w[0] = pb->a0;
        w[1] = phf_v2_add(cx_one_plus_i(pb->a0, PHF_R(0.25) * pb->k0 * pb->m0), phf_v2_scale(pb->a0, PHF_R(0.5) * x[0]));
        w[2] = phf_v2(x[2], x[3]);
    } else if (j == 1) {
        w[0] = phf_v2(x[4], x[5]);
        w[1] = phf_v2(x[6], x[7]);
        w[2] = phf_v2(x[8], x[9]);
    } else {
        w[0] = phf_v2(x[10], x[11]);
        w[1] = phf_v2_sub(cx_one_plus_i(pb->b2, PHF_R(-0.25) * pb->k1 * pb->m1), phf_v2_scale(pb->b2, PHF_R(0.5) * x[1]));
        w[2] = pb->b2;
    }
}

/* kappa (1/km) and dkappa/ds (1/km^2) at the end t = e (0 or 1) of w. */
static void end_curvature(const phf_vec2 w[3], int e, phf_real *k, phf_real *dk)
{
    phf_vec2 v = e ? w[2] : w[0];
    phf_vec2 dv = e ? phf_v2_scale(phf_v2_sub(w[2], w[1]), PHF_R(2.0))
                    : phf_v2_scale(phf_v2_sub(w[1], w[0]), PHF_R(2.0));
    phf_vec2 ddv = phf_v2_scale(phf_v2_add(phf_v2_sub(w[0], phf_v2_scale(w[1], PHF_R(2.0))), w[2]), PHF_R(2.0));
    phf_real sg = phf_v2_dot(v, v), n = phf_v2_cross(v, dv), tg = phf_v2_dot(v, dv);
    if (!(sg > PHF_R(0.0))) { *k = *dk = (phf_real)HUGE_VAL; return; }
    *k = PHF_R(2.0) * n / (sg * sg);
    *dk = (PHF_R(2.0) * phf_v2_cross(v, ddv) / (sg * sg) - PHF_R(8.0) * n * tg / (sg * sg * sg)) / sg;
}

/* 5 (r(1) - r(0)) of the piece with preimage w. */
static phf_vec2 five_displacement(const phf_vec2 w[3])
{
    phf_vec2 d = phf_v2_add(phf_cx_mul(w[0], w[0]), phf_cx_mul(w[0], w[1]));
    d = phf_v2_add(d, phf_v2_scale(phf_cx_mul(w[1], w[1]), PHF_R(2.0) / PHF_R(3.0)));
    d = phf_v2_add(d, phf_v2_scale(phf_cx_mul(w[0], w[2]), PHF_R(1.0) / PHF_R(3.0)));
    d = phf_v2_add(d, phf_cx_mul(w[1], w[2]));
    return phf_v2_add(d, phf_cx_mul(w[2], w[2]));
}

/* Sine of the angle from a to b, times |b| / |a| (0 when b is along a). */
static phf_real turn_off(phf_vec2 a, phf_vec2 b)
{
    phf_real aa = phf_v2_dot(a, a);
    return aa > PHF_R(0.0) ? phf_v2_cross(a, b) / aa : (phf_real)HUGE_VAL;
}

/* The residuals, piece by piece; returns their Euclidean norm (+inf if
 * not finite).  r[0..2] and r[3..5]: tangent direction, curvature and its
 * rate across junctions 1 and 2; r[6..7] closure; then the prescribed end
 * rates. */
static phf_real g3_residual(const g3_problem *pb, const phf_real *x, phf_real *r)
{
    phf_real l = pb->len, l2 = pb->len * pb->len, sum = PHF_R(0.0);
    phf_real k0, dk0, k1, dk1, kprev = PHF_R(0.0), dkprev = PHF_R(0.0);
    phf_vec2 clo = phf_v2(PHF_R(0.0), PHF_R(0.0)), w[3], prev_end = clo;
    int i = 8, j;
    for (j = 0; j < PHF_G2_PIECES; ++j) {
        g3_piece(pb, x, j, w);
        end_curvature(w, 0, &k0, &dk0);
        end_curvature(w, 1, &k1, &dk1);
        clo = phf_v2_add(clo, five_displacement(w));
        if (j == 0) {
            if (pb->fix0) r[i++] = (dk0 - pb->dk0) * l2;
        } else {
            r[3 * j - 3] = turn_off(prev_end, w[0]);
            r[3 * j - 2] = (kprev - k0) * l;
            r[3 * j - 1] = (dkprev - dk0) * l2;
        }
        if (j == PHF_G2_PIECES - 1 && pb->fix1) r[i++] = (dk1 - pb->dk1) * l2;
        kprev = k1; dkprev = dk1; prev_end = w[2];
    }
    clo = phf_v2_scale(phf_v2_sub(phf_v2_scale(clo, PHF_R(0.2)), pb->dp), PHF_R(1.0) / l);
    r[6] = clo.x;
    r[7] = clo.y;
    for (i = 0; i < pb->nr; ++i) sum += r[i] * r[i];
    sum = phf_sqrt(sum);
    return phf_isfinite(sum) ? sum : (phf_real)HUGE_VAL;
}

/* The minimum-norm solution of J step = -r (J: nr x 12, given as its
 * transpose a = J^T, 12 x nr, destroyed): Householder QR a = Q R, then
 * R^T z = -r and step = Q (z, 0).  No normal matrix (better conditioned,
 * and 800 B less stack).  0 on success, -1 if J is rank deficient. */
static int g3_min_norm_step(phf_real a[G3_UNKNOWNS][G3_RESIDUALS], int n, const phf_real *r, phf_real *step)
{
    phf_real rd[G3_RESIDUALS];
    int i, j, k;
    for (k = 0; k < n; ++k) {
        phf_real nx = PHF_R(0.0), nv = PHF_R(0.0), alpha;
        for (i = k; i < G3_UNKNOWNS; ++i) nx += a[i][k] * a[i][k];
        nx = phf_sqrt(nx);
        if (!(nx > PHF_R(1e-300))) return -1;
        alpha = a[k][k] > PHF_R(0.0) ? -nx : nx;
        a[k][k] -= alpha;                          /* v = x - alpha e1, then normalised */
        for (i = k; i < G3_UNKNOWNS; ++i) nv += a[i][k] * a[i][k];
        nv = phf_sqrt(nv);
        for (i = k; i < G3_UNKNOWNS; ++i) a[i][k] /= nv;
        rd[k] = alpha;
        for (j = k + 1; j < n; ++j) {                /* H = I - 2 v v^T on the columns to the right */
            phf_real d = PHF_R(0.0);
            for (i = k; i < G3_UNKNOWNS; ++i) d += a[i][k] * a[i][j];
            for (i = k; i < G3_UNKNOWNS; ++i) a[i][j] -= PHF_R(2.0) * d * a[i][k];
        }
    }
    for (k = 0; k < n; ++k) {                        /* R^T z = -r, R[i][k] = a[i][k] for i < k */
        phf_real z = -r[k];
        if (!(phf_fabs(rd[k]) > PHF_R(1e-300))) return -1;
        for (i = 0; i < k; ++i) z -= a[i][k] * step[i];
        step[k] = z / rd[k];
    }
    for (i = n; i < G3_UNKNOWNS; ++i) step[i] = PHF_R(0.0);
    for (k = n - 1; k >= 0; --k) {                   /* step = H_0 ... H_{n-1} (z, 0) */
        phf_real d = PHF_R(0.0);
        for (i = k; i < G3_UNKNOWNS; ++i) d += a[i][k] * step[i];
        for (i = k; i < G3_UNKNOWNS; ++i) step[i] -= PHF_R(2.0) * d * a[i][k];
    }
    return 0;
}

/* Minimum-norm Gauss-Newton from x (underdetermined: 10 equations, 12
 * unknowns, so the step is the least-norm solution of J step = -r and the
 * iteration settles on the solution nearest its start), forward-difference
 * Jacobian, backtracking on the residual norm.  Returns the final norm. */
G2_NOINLINE static phf_real g3_newton(const g3_problem *pb, phf_real *x, int *iterations)
{
    phf_real r[G3_RESIDUALS], jt[G3_UNKNOWNS][G3_RESIDUALS];
    phf_real step[G3_UNKNOWNS], xt[G3_UNKNOWNS];
    phf_real norm = g3_residual(pb, x, r);
    int it, i, j;
    *iterations = 0;
    for (it = 0; it < G3_MAX_ITER && norm > G3_TOL; ++it) {
        phf_real lambda = PHF_R(1.0);
        int h, accepted = 0;
        /* Column j of J is row j of jt: the perturbed residuals go there directly. */
        for (j = 0; j < G3_UNKNOWNS; ++j) {
            phf_real xj = x[j], hj = PHF_R(1e-7) * phf_max(PHF_R(1.0), phf_fabs(xj));
            x[j] = xj + hj;
            (void)g3_residual(pb, x, jt[j]);
            x[j] = xj;
            for (i = 0; i < pb->nr; ++i) jt[j][i] = (jt[j][i] - r[i]) / hj;
        }
        if (g3_min_norm_step(jt, pb->nr, r, step) != 0) break;
        /* Trial residuals overwrite r: only its norm is compared, and an
         * accepted trial's residuals are the ones wanted next. */
        for (h = 0; h <= G3_MAX_HALVINGS; ++h, lambda *= PHF_R(0.5)) {
            phf_real nt;
            for (j = 0; j < G3_UNKNOWNS; ++j) xt[j] = x[j] + lambda * step[j];
            nt = g3_residual(pb, xt, r);
            if (nt < (PHF_R(1.0) - PHF_R(1e-4) * lambda) * norm) {
                memcpy(x, xt, sizeof xt);
                norm = nt;
                accepted = 1;
                break;
            }
        }
        ++*iterations;
        if (!accepted) break;
    }
    return norm;
}

/* The accepted unknowns into out[] (p0 first, the last point set to p1);
 * -1 if a junction tangent reverses or a piece fails. */
G2_NOINLINE static int g3_build(const g3_problem *pb, const phf_real *x, phf_vec2 p0, phf_vec2 p1,
                                phf_ph5 out[PHF_G2_PIECES])
{
    phf_vec2 w[3], prev_end = phf_v2(PHF_R(0.0), PHF_R(0.0));
    int j;
    for (j = 0; j < PHF_G2_PIECES; ++j) {
        g3_piece(pb, x, j, w);
        if ((j > 0 && !(phf_v2_dot(prev_end, w[0]) > PHF_R(0.0)))
            || phf_ph5_from_preimage(j == 0 ? p0 : out[j - 1].p[5], w[0], w[1], w[2], &out[j]) != PHF_OK)
            return -1;
        prev_end = w[2];
    }
    out[PHF_G2_PIECES - 1].p[5] = p1;
    return 0;
}

phf_status phf_g2_triarc_g3(phf_vec2 p0, phf_real theta0, phf_real m0, phf_real kappa0, const phf_real *dkappa0,
                            phf_vec2 p1, phf_real theta1, phf_real m1, phf_real kappa1, const phf_real *dkappa1,
                            phf_ph5 out[PHF_G2_PIECES], phf_g2_solve *info)
{
    g3_problem pb;
    phf_real x[G3_UNKNOWNS], norm;
    phf_status st;
    int its;
    if (!out) return PHF_E_NULL;
    if (info) { info->iterations = 0; info->residual = (phf_real)HUGE_VAL; info->converged = 0; }
    if ((dkappa0 && !phf_isfinite(*dkappa0)) || (dkappa1 && !phf_isfinite(*dkappa1))) return PHF_E_NONFINITE;
    /* The G2 triarc: the answer when the refinement fails, and its start. */
    st = phf_g2_triarc(p0, theta0, m0, kappa0, p1, theta1, m1, kappa1, out);
    if (st != PHF_OK) return st;
    pb.a0 = out[0].w[0]; pb.b2 = out[2].w[2];
    pb.k0 = kappa0; pb.m0 = m0; pb.k1 = kappa1; pb.m1 = m1;
    pb.fix0 = dkappa0 != NULL; pb.fix1 = dkappa1 != NULL;
    pb.dk0 = dkappa0 ? *dkappa0 : PHF_R(0.0); pb.dk1 = dkappa1 ? *dkappa1 : PHF_R(0.0);
    pb.nr = 8 + pb.fix0 + pb.fix1;
    pb.dp = phf_v2_sub(p1, p0);
    pb.len = phf_v2_norm(pb.dp);
    x[0] = PHF_R(0.0); x[1] = PHF_R(0.0);
    x[2] = out[0].w[2].x; x[3] = out[0].w[2].y;
    x[4] = out[1].w[0].x; x[5] = out[1].w[0].y;
    x[6] = out[1].w[1].x; x[7] = out[1].w[1].y;
    x[8] = out[1].w[2].x; x[9] = out[1].w[2].y;
    x[10] = out[2].w[0].x; x[11] = out[2].w[0].y;
    norm = g3_newton(&pb, x, &its);
    if (info) { info->iterations = its; info->residual = norm; }
    /* Accepted when converged and both junction tangents keep their sense
     * (a reversal would be a cusp); written straight into out[] (no second
     * triarc on the stack), which otherwise gets the triarc back. */
    if (!(norm <= G3_ACCEPT) || g3_build(&pb, x, p0, p1, out) != 0) {
        if (norm <= G3_ACCEPT && (st = phf_g2_triarc(p0, theta0, m0, kappa0, p1, theta1, m1, kappa1, out)) != PHF_OK)
            return st;
        return PHF_E_NO_CONVERGENCE;
    }
    if (info) info->converged = 1;
    return PHF_OK;
}

#else
/* Built without G2 legs (PHF_WITH_G2 0): ISO C wants a declaration here. */
typedef int phf_g2_left_out;
#endif /* PHF_WITH_G2 */
