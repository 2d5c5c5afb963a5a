/* phf_ph_eval.c -- evaluating planar quintic PH curves (see phf_ph.h):
 * points, frames, arc length and its inverse, and subdivision (the
 * module's other files: see phf_ph.c). */
#include <string.h>
#include "phf/phf_ph.h"
#include "phf_internal_complex.h"
#include "phf_internal_ph.h"

static int t_in_unit(phf_real t) { return t >= PHF_R(0.0) && t <= PHF_R(1.0); }

/* ---- Evaluation ---------------------------------------------------------- */

static phf_vec2 bezier5_point(const phf_vec2 p[6], phf_real t)
{
    phf_vec2 b[6];
    int i;
    for (i = 0; i < 6; ++i) b[i] = p[i];
    return phf_bezier_casteljau(b, 6, t, NULL, NULL);
}

/* What a fitness function samples: no arc length, no heading (no atan2);
 * the position and the tangent only when asked (else 0). */
static void frame_unchecked(const phf_ph5 *seg, phf_real t, int with_pos, int with_tangent, phf_ph5_frame *o,
                            phf_vec2 *w_out, phf_vec2 *dw_out)
{
    phf_vec2 dw, w = phf_ph5_w_eval(seg->w, t, &dw);
    phf_vec2 ddw = phf_v2_scale(phf_v2_add(phf_v2_sub(seg->w[0], phf_v2_scale(seg->w[1], PHF_R(2.0))),
                                           seg->w[2]), PHF_R(2.0));
    phf_real sig = phf_v2_dot(w, w);
    o->pos = with_pos ? bezier5_point(seg->p, t) : phf_v2(PHF_R(0.0), PHF_R(0.0));
    o->sigma = sig;
    if (sig > PHF_R(0.0)) {
        phf_real n = phf_v2_cross(w, dw), dn = phf_v2_cross(w, ddw);
        phf_real dsig = PHF_R(2.0) * phf_v2_dot(w, dw);
        o->tangent = with_tangent ? phf_v2_scale(phf_cx_mul(w, w), PHF_R(1.0) / sig) : phf_v2(PHF_R(0.0), PHF_R(0.0));
        o->kappa = PHF_R(2.0) * n / (sig * sig);
        o->dkappa_ds = PHF_R(2.0) * (dn * sig - PHF_R(2.0) * n * dsig) / (sig * sig * sig * sig);
    } else {
        /* A cusp: r' ~ w'^2 (t - t*)^2, so the tangent's limit is along w'^2. */
        phf_vec2 lim = phf_cx_mul(dw, dw);
        phf_real nl = phf_v2_norm(lim);
        o->tangent = nl > PHF_R(0.0) ? phf_v2_scale(lim, PHF_R(1.0) / nl) : phf_v2(PHF_R(0.0), PHF_R(0.0));
        o->kappa = PHF_R(0.0);
        o->dkappa_ds = PHF_R(0.0);
    }
    *w_out = w;
    *dw_out = dw;
}

static void eval_unchecked(const phf_ph5 *seg, phf_real t, phf_ph5_point *o)
{
    phf_ph5_frame f;
    phf_vec2 w, dw;
    frame_unchecked(seg, t, 1, 1, &f, &w, &dw);
    o->t = t;
    o->s = phf_ph5_bern_eval(seg->s, 5, t);
    o->pos = f.pos;
    o->d1 = phf_cx_mul(w, w);
    o->d2 = phf_v2_scale(phf_cx_mul(w, dw), PHF_R(2.0));
    o->sigma = f.sigma;
    o->tangent = f.tangent;
    if (f.sigma > PHF_R(0.0)) {
        o->heading = phf_atan2(o->d1.y, o->d1.x);
    } else {
        phf_vec2 lim = phf_cx_mul(dw, dw);
        o->heading = phf_atan2(lim.y, lim.x);
    }
    o->kappa = f.kappa;
    o->dkappa_ds = f.dkappa_ds;
}

phf_status phf_ph5_eval_frame(const phf_ph5 *seg, phf_real t, phf_ph5_frame *out)
{
    phf_vec2 w, dw;
    phf_status st;
    if (!seg || !out) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    if (!t_in_unit(t)) return PHF_E_BAD_ARG;
    frame_unchecked(seg, t, 1, 1, out, &w, &dw);
    return PHF_OK;
}

phf_status phf_ph5_eval(const phf_ph5 *seg, phf_real t, phf_ph5_point *out)
{
    phf_status st;
    if (!seg || !out) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    if (!t_in_unit(t)) return PHF_E_BAD_ARG;
    eval_unchecked(seg, t, out);
    return PHF_OK;
}

phf_status phf_ph5_position(const phf_ph5 *seg, phf_real t, phf_vec2 *pos)
{
    phf_status st;
    if (!seg || !pos) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    if (!t_in_unit(t)) return PHF_E_BAD_ARG;
    *pos = bezier5_point(seg->p, t);
    return phf_v2_isfinite(*pos) ? PHF_OK : PHF_E_NONFINITE;
}

phf_status phf_ph5_arc_length(const phf_ph5 *seg, phf_real t, phf_real *s)
{
    phf_status st;
    if (!seg || !s) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    if (!t_in_unit(t)) return PHF_E_BAD_ARG;
    *s = phf_ph5_bern_eval(seg->s, 5, t);
    return PHF_OK;
}

#define PH_NEWTON_MAX_ITER 100

phf_status phf_ph5_param_at_length(const phf_ph5 *seg, phf_real s, phf_real *t)
{
    phf_real len, lo = PHF_R(0.0), hi = PHF_R(1.0), x, tol;
    phf_status st;
    int it;
    if (!seg || !t) return PHF_E_NULL;
    if (!phf_isfinite(s)) return PHF_E_NONFINITE;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    len = seg->length;
    if (!(len > PHF_R(0.0))) return PHF_E_DEGENERATE;
    tol = PHF_R(1e-12) * len;
    if (s < -tol || s > len + tol) return PHF_E_BAD_ARG;
    if (!(s > PHF_R(0.0))) { *t = PHF_R(0.0); return PHF_OK; }
    if (!(s < len)) { *t = PHF_R(1.0); return PHF_OK; }
    x = s / len;
    for (it = 0; it < PH_NEWTON_MAX_ITER; ++it) {
        phf_real f = phf_ph5_bern_eval(seg->s, 5, x) - s;
        phf_real d, xn;
        if (phf_fabs(f) <= tol) { *t = x; return PHF_OK; }
        if (f > PHF_R(0.0)) hi = x; else lo = x;
        d = phf_ph5_bern_eval(seg->sigma, 4, x);
        xn = d > PHF_R(0.0) ? x - f / d : lo;
        if (!(xn > lo && xn < hi)) xn = PHF_R(0.5) * (lo + hi);
        if (phf_fabs(xn - x) <= PHF_R(1e-12)) { *t = xn; return PHF_OK; }
        x = xn;
    }
    *t = x;
    return PHF_E_NO_CONVERGENCE;
}

phf_status phf_ph5_eval_at_length(const phf_ph5 *seg, phf_real s, phf_ph5_point *out)
{
    phf_real t;
    phf_status st;
    if (!out) return PHF_E_NULL;
    st = phf_ph5_param_at_length(seg, s, &t);
    if (st != PHF_OK) return st;
    eval_unchecked(seg, t, out);
    return PHF_OK;
}

/* ---- Subdivision --------------------------------------------------------- */

phf_status phf_bezier5_split(const phf_vec2 in[6], phf_real t, phf_vec2 left[6], phf_vec2 right[6])
{
    int i;
    if (!in || !left || !right) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    for (i = 0; i < 6; ++i)
        if (!phf_v2_isfinite(in[i])) return PHF_E_NONFINITE;
    if (!(t > PHF_R(0.0) && t < PHF_R(1.0))) return PHF_E_BAD_ARG;
    memcpy(right, in, 6 * sizeof *right);            /* they may not overlap (phf_ph.h) */
    (void)phf_bezier_casteljau(right, 6, t, left, NULL);
    return PHF_OK;
}

phf_status phf_ph5_split(const phf_ph5 *seg, phf_real t, phf_ph5 *left, phf_ph5 *right)
{
    phf_vec2 wl[3], wr[3], mid;
    phf_real sl, sr;
    phf_status st;
    if (!seg) return PHF_E_NULL;
    if (!phf_isfinite(t)) return PHF_E_NONFINITE;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    if (!(t > PHF_R(0.0) && t < PHF_R(1.0))) return PHF_E_BAD_ARG;
    memcpy(wr, seg->w, sizeof wr);    /* the preimage's parts: wl over [0, t], wr over [t, 1] */
    (void)phf_bezier_casteljau(wr, 3, t, wl, NULL);
    /* r_left(u) = r(t u): r_left' = t w(t u)^2, so w_left = sqrt(t) w(t u). */
    sl = phf_sqrt(t);
    sr = phf_sqrt(PHF_R(1.0) - t);
    mid = bezier5_point(seg->p, t);
    if (left) {
        st = phf_ph5_from_preimage(seg->p[0], phf_v2(sl * wl[0].x, sl * wl[0].y), phf_v2(sl * wl[1].x, sl * wl[1].y),
                                   phf_v2(sl * wl[2].x, sl * wl[2].y), left);
        if (st != PHF_OK) return st;
        left->p[5] = mid;
    }
    if (right) {
        st = phf_ph5_from_preimage(mid, phf_v2(sr * wr[0].x, sr * wr[0].y), phf_v2(sr * wr[1].x, sr * wr[1].y),
                                   phf_v2(sr * wr[2].x, sr * wr[2].y), right);
        if (st != PHF_OK) return st;
        right->p[5] = seg->p[5];
    }
    return PHF_OK;
}

void phf_ph5_frame_shape(const phf_ph5 *seg, phf_real t, int with_tangent, phf_ph5_frame *out)
{
    phf_vec2 w, dw;
    frame_unchecked(seg, t, 0, with_tangent, out, &w, &dw);
}
