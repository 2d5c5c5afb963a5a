/* phf_ph_energy.c -- the bending energy of a planar quintic PH curve (see
 * phf_ph.h): the adaptive Gauss-Kronrod quadrature, and the choice between
 * it and the closed form of phf_ph_energy_closed.c (the module's other
 * files: see phf_ph.c). */
#include "phf/phf_ph.h"
#include "phf_internal_complex.h"
#include "phf_internal_ph.h"

/* ---- The segment's check (phf_internal_ph.h) ------------------------------ */

/* Every number of a caller's segment finite (their consistency, all
 * derived from w, is trusted: phf_ph.h).  Every function of the module
 * that takes a segment checks it here; it lives in this file beside its
 * busiest caller, energy_args (every segment of every plan evaluation). */
phf_status phf_ph5_seg_check(const phf_ph5 *seg)
{
    int i;
    if (!phf_v2_finite3(seg->w[0], seg->w[1], seg->w[2]) || !phf_isfinite(seg->length))
        return PHF_E_NONFINITE;
    for (i = 0; i < 6; ++i)
        if (!phf_v2_isfinite(seg->p[i]) || !phf_isfinite(seg->s[i])) return PHF_E_NONFINITE;
    for (i = 0; i < 5; ++i)
        if (!phf_isfinite(seg->sigma[i])) return PHF_E_NONFINITE;
    for (i = 0; i < 3; ++i)
        if (!phf_isfinite(seg->knum[i])) return PHF_E_NONFINITE;
    return PHF_OK;
}

/* ---- Bending energy: adaptive Gauss-Kronrod (7, 15) ------------------------ */

/* Nodes and weights on [-1, 1] (QUADPACK qk15): xgk[1,3,5,7] are the
 * Gauss nodes, wg their weights; xgk[7] = 0. */
static const phf_real gk_x[8] = {
    PHF_R(0.991455371120812639206854697526329), PHF_R(0.949107912342758524526189684047851),
    PHF_R(0.864864423359769072789712788640926), PHF_R(0.741531185599394439863864773280788),
    PHF_R(0.586087235467691130294144845693013), PHF_R(0.405845151377397166906606412076961),
    PHF_R(0.207784955007898467600689403773245), PHF_R(0.0) };
static const phf_real gk_wk[8] = {
    PHF_R(0.022935322010529224963732008058970), PHF_R(0.063092092629978553290700663189204),
    PHF_R(0.104790010322250183839876322541518), PHF_R(0.140653259715525918745189590510238),
    PHF_R(0.169004726639267902826583426598550), PHF_R(0.190350578064785409913256402421014),
    PHF_R(0.204432940075298892414161999234649), PHF_R(0.209482141084727828012999174891714) };
static const phf_real gk_wg[4] = {
    PHF_R(0.129484966168869693270611432679082), PHF_R(0.279705391489276667901467771423780),
    PHF_R(0.381830050505118944950369775488975), PHF_R(0.417959183673469387755102040816327) };

/* The preimage as Taylor expansions about base points t0, w(t0 + u) =
 * (a u + b) u + w(t0) with b = w'(t0), and N(t0 + u) = Im(conj(w) w') =
 * (n2 u + dn) u + n0 with n0 = Im(conj(w(t0)) b), dn = 2 Im(conj(w(t0)) a)
 * (exactly quadratic: the t^3 term Im(conj(a) a) vanishes).  gk15 takes
 * the base nearest the panel.  The bases: the ends, where w(t0) and b
 * are the data w0 or w2 and a difference of two, and the real part of
 * each zero of w inside (0, 1) near the axis, where w(t0) and b are
 * evaluated in compensated arithmetic (energy_base_inside).  So near a
 * zero of w, where |w| is tiny but a power form about a distant point
 * cancels to its last bits (N to a few per cent for a peak at an end
 * from a nearly double zero just outside it), the density keeps the
 * data's own relative accuracy.  mw, mb, ma, mn: majorants of |w(t0)|,
 * |b|, |a| (a's rounding included) and |n2|, for gk15's estimate of the
 * density's rounding. */
typedef struct energy_base {
    phf_vec2 w, b;
    phf_real t0, n0, dn, mw, mb;
} energy_base;
/* kn: N's Bernstein coefficients 2 Im(conj(w0) w1), Im(conj(w0) w2),
 * 2 Im(conj(w1) w2), each to 1 ulp (cross_exact). */
typedef struct energy_poly {
    phf_vec2 a;
    phf_real kn[3], n2, ma, mn;
    int nb;
    energy_base base[4];
} energy_poly;

static void energy_base_set(energy_base *e, phf_real t0, phf_vec2 w, phf_vec2 b, phf_real n0, phf_real dn)
{
    e->t0 = t0;
    e->w = w;
    e->b = b;
    e->n0 = n0;
    e->dn = dn;
    e->mw = phf_v2_norm(w);
    e->mb = phf_v2_norm(b);
}

/* Error-free transformations (Knuth's two-sum, Dekker's product with
 * Veltkamp's split; exact in round-to-nearest without fused operations). */
static void two_sum(phf_real a, phf_real b, phf_real *s, phf_real *e)
{
    phf_real bb;
    *s = a + b;
    bb = *s - a;
    *e = (a - (*s - bb)) + (b - bb);
}

static void two_prod(phf_real a, phf_real b, phf_real *p, phf_real *e)
{
    phf_real ca = PHF_R(134217729.0) * a, cb = PHF_R(134217729.0) * b;
    phf_real ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
    *p = a * b;
    *e = ((ah * bh - *p) + ah * bl + al * bh) + al * bl;
}

/* sum_i (h_i + l_i) m_i, compensated: the error is about 1 ulp of the
 * result plus ~n ulp^2 of sum |h_i m_i|. */
static phf_real dd_dot(const phf_real *h, const phf_real *l, const phf_real *m, int n)
{
    phf_real s = PHF_R(0.0), c = PHF_R(0.0), p, e, t;
    int i;
    for (i = 0; i < n; ++i) {
        two_prod(h[i], m[i], &p, &e);
        c += e + l[i] * m[i];
        two_sum(s, p, &s, &t);
        c += t;
    }
    return s + c;
}

/* Im(conj(p) q) to about 1 ulp: both products kept exactly. */
static phf_real cross_exact(phf_vec2 p, phf_vec2 q)
{
    phf_real a, ea, b, eb, s, es;
    two_prod(p.x, q.y, &a, &ea);
    two_prod(p.y, q.x, &b, &eb);
    two_sum(a, -b, &s, &es);
    return s + (es + (ea - eb));
}

/* A base at t0 ~ x in (0, 1) (rounded to a multiple of 2^-52, so that 1 -
 * t0 is exact): w(t0) = (1 - t0)^2 w0 + 2 t0 (1 - t0) w1 + t0^2 w2 and
 * w'(t0) = 2 ((w1 - w0)(1 - t0) + (w2 - w1) t0), with the products of
 * the basis and the differences of the data kept exactly; N(t0) and
 * N'(t0) from those (N relative to |w| |w'|: near a zero of w far better
 * than from kn, whose own rounding is relative to |kn|).  0 if not finite
 * (no base then). */
static int energy_base_inside(energy_base *e, phf_real x, const phf_vec2 w[3], phf_vec2 a)
{
    phf_real t0 = (x + PHF_R(1.0)) - PHF_R(1.0), s = PHF_R(1.0) - t0;
    phf_real h[3], l[3], m[3], dh[2], dl[2], st[2], v[4];
    phf_vec2 wt, bt;
    int k;
    two_prod(s, s, &h[0], &l[0]);
    two_prod(t0, s, &h[1], &l[1]);
    h[1] *= PHF_R(2.0); l[1] *= PHF_R(2.0);
    two_prod(t0, t0, &h[2], &l[2]);
    st[0] = s; st[1] = t0;
    for (k = 0; k < 2; ++k) {
        m[0] = k ? w[0].y : w[0].x; m[1] = k ? w[1].y : w[1].x; m[2] = k ? w[2].y : w[2].x;
        v[k] = dd_dot(h, l, m, 3);
        two_sum(m[1], -m[0], &dh[0], &dl[0]);
        two_sum(m[2], -m[1], &dh[1], &dl[1]);
        v[2 + k] = PHF_R(2.0) * dd_dot(dh, dl, st, 2);
    }
    for (k = 0; k < 4; ++k)
        if (!phf_isfinite(v[k])) return 0;
    wt = phf_v2(v[0], v[1]);
    bt = phf_v2(v[2], v[3]);
    energy_base_set(e, t0, wt, bt, phf_v2_cross(wt, bt), PHF_R(2.0) * phf_v2_cross(wt, a));
    return 1;
}

/* The expansions about 0, 1 and the zeros z (nz of them) inside (0, 1)
 * with |Im z| < 0.25 (farther, the power form about an end is well
 * conditioned). */
static energy_poly energy_poly_of(const phf_vec2 w[3], const phf_vec2 *z, int nz)
{
    energy_poly e;
    phf_real *kn = e.kn;
    int i;
    e.a = phf_v2_add(phf_v2_sub(w[0], phf_v2_scale(w[1], PHF_R(2.0))), w[2]);
    kn[0] = PHF_R(2.0) * cross_exact(w[0], w[1]);
    kn[1] = cross_exact(w[0], w[2]);
    kn[2] = PHF_R(2.0) * cross_exact(w[1], w[2]);
    energy_base_set(&e.base[0], PHF_R(0.0), w[0], phf_v2_scale(phf_v2_sub(w[1], w[0]), PHF_R(2.0)), kn[0],
                    PHF_R(2.0) * (kn[1] - kn[0]));
    energy_base_set(&e.base[1], PHF_R(1.0), w[2], phf_v2_scale(phf_v2_sub(w[2], w[1]), PHF_R(2.0)), kn[2],
                    PHF_R(2.0) * (kn[2] - kn[1]));
    e.nb = 2;
    for (i = 0; i < nz; ++i)
        if (z[i].x > PHF_R(0.0) && z[i].x < PHF_R(1.0) && phf_fabs(z[i].y) < PHF_R(0.25))
            e.nb += energy_base_inside(&e.base[e.nb], z[i].x, w, e.a);
    /* |a| and a's rounding (2 ulp of the terms' moduli, counted as 1 of
     * PH_GK_ROUND's); n2 = N'' / 2 and its */
    e.ma = phf_v2_norm(e.a) + PHF_R(0.5) * (e.base[0].mw + PHF_R(2.0) * phf_v2_norm(w[1]) + e.base[1].mw);
    e.n2 = (kn[0] - PHF_R(2.0) * kn[1]) + kn[2];
    e.mn = phf_fabs(e.n2) + PHF_R(0.5) * (phf_fabs(kn[0]) + PHF_R(2.0) * phf_fabs(kn[1]) + phf_fabs(kn[2]));
    return e;
}

/* sigma and 4 N^2 / sigma^3 (-1 if sigma = 0) at a node; adds 1 / sigma^3
 * to *inv and keeps the least sigma in *smin, for gk15's rounding bound. */
static inline phf_real density_of(phf_real vx, phf_real vy, phf_real n, phf_real wt, phf_real *inv, phf_real *smin)
{
    phf_real sig = vx * vx + vy * vy, r;
    if (!(sig > PHF_R(0.0))) return PHF_R(-1.0);
    r = PHF_R(1.0) / (sig * sig * sig);
    *inv += wt * r;
    if (sig < *smin) *smin = sig;
    return PHF_R(4.0) * n * n * r;
}

/* The rounding of a node's w and N relative to their majorants below:
 * PH_GK_ROUND = 4 eps (eps = 2^-52), a first-order estimate, not a worst
 * case (a and b are rounded by a few eps, the Horner step and the pair's
 * expansion add a few more, of random signs that seldom align; the
 * majorants, taken at the panel's far end, already exceed the terms).
 * With four times as much, random segments at rtol 1e-12 whose error was
 * ~4e-15 were refused.  PH_GK_ARITH = 16 eps of K15: the rule's own sums. */
#define PH_GK_ROUND PHF_R(4.0 * 2.220446049250313e-16)
#define PH_GK_ARITH PHF_R(16.0 * 2.220446049250313e-16)

/* K15 and |K15 - G7| on [lo, hi] plus a bound of K15's rounding; -1 if
 * sigma vanished at a node.  In the coordinate u = t - t0 of the nearer
 * end (exact: lo - 1 for lo >= 1/2), with centre c and half width h, the
 * nodes come in pairs c -+ d, so w and N are expanded there once: w(c -+
 * d) = (w(c) + a d^2) -+ w'(c) d and likewise N, the even part shared by
 * the pair (5 products a pair for w and N instead of 12).  sigma is still
 * |w|^2 from w itself.  The rounding bound: each node's w is off by at
 * most dw = PH_GK_ROUND of ma r^2 + mb r + mw (r = |c| + h, every term of
 * the expansion by its majorant), so sigma = |w|^2 by a relative es <=
 * 2 rho + rho^2 (rho = dw / sqrt(min sigma)) and sigma^-3 by 3 es / (1 -
 * es)^4; N by dn = PH_GK_ROUND of its majorant, so 4 N^2 by at most 4 (2 |N|
 * dn + dn^2), whose weighted sum over the nodes Cauchy-Schwarz bounds by
 * the sum S of the weighted 1 / sigma^3 and K15 alone.  Where rho > 1/16
 * (a zero of w nearer a node than the data resolve, inside [0, 1]) the
 * values mean nothing: the bound is +inf. */
static int gk15(const energy_poly *e, phf_real lo, phf_real hi, phf_real *k15, phf_real *err, phf_real *rnd)
{
    const energy_base *p = &e->base[lo + hi > PHF_R(1.0)];
    phf_real ul, uh, mid = PHF_R(0.5) * (lo + hi);
    int j;
    for (j = 2; j < e->nb; ++j)
        if (phf_fabs(mid - e->base[j].t0) < phf_fabs(mid - p->t0)) p = &e->base[j];
    ul = lo - p->t0;
    uh = hi - p->t0;
    phf_real c = PHF_R(0.5) * (ul + uh), h = PHF_R(0.5) * (uh - ul);
    phf_real wx = (e->a.x * c + p->b.x) * c + p->w.x, wy = (e->a.y * c + p->b.y) * c + p->w.y;
    phf_real dx = PHF_R(2.0) * e->a.x * c + p->b.x, dy = PHF_R(2.0) * e->a.y * c + p->b.y;
    phf_real n = (e->n2 * c + p->dn) * c + p->n0, dn = PHF_R(2.0) * e->n2 * c + p->dn;
    phf_real si = PHF_R(0.0), smin = HUGE_VAL;
    phf_real fc = density_of(wx, wy, n, gk_wk[7], &si, &smin);
    phf_real sk, sg, r, dw, dnn, rho, es, rs;
    if (fc < PHF_R(0.0)) return -1;
    sk = gk_wk[7] * fc;
    sg = gk_wg[3] * fc;
    for (j = 0; j < 7; ++j) {
        phf_real d = h * gk_x[j], d2 = d * d;
        phf_real ex = wx + e->a.x * d2, ey = wy + e->a.y * d2, en = n + e->n2 * d2;
        phf_real ox = dx * d, oy = dy * d, on = dn * d;
        phf_real f1 = density_of(ex - ox, ey - oy, en - on, gk_wk[j], &si, &smin);
        phf_real f2 = density_of(ex + ox, ey + oy, en + on, gk_wk[j], &si, &smin);
        if (f1 < PHF_R(0.0) || f2 < PHF_R(0.0)) return -1;
        sk += gk_wk[j] * (f1 + f2);
        if (j % 2 == 1) sg += gk_wg[j / 2] * (f1 + f2);
    }
    *k15 = sk * h;
    *err = phf_fabs((sk - sg) * h);
    r = phf_fabs(c) + h;
    dw = PH_GK_ROUND * ((e->ma * r + p->mb) * r + p->mw);
    dnn = PH_GK_ROUND * ((e->mn * r + phf_fabs(p->dn)) * r + phf_fabs(p->n0));
    rho = dw / phf_sqrt(smin);
    if (!(rho <= PHF_R(0.0625))) { *err = *rnd = (phf_real)HUGE_VAL; return 0; }
    es = (PHF_R(2.0) + rho) * rho;
    rs = PHF_R(3.0) * es / ((PHF_R(1.0) - es) * (PHF_R(1.0) - es) * (PHF_R(1.0) - es) * (PHF_R(1.0) - es));
    si *= h;
    *rnd = (PHF_R(1.0) + rs) * PHF_R(4.0) * dnn * (phf_sqrt(si * *k15) + dnn * si) + (rs + PH_GK_ARITH) * *k15;
    *err += *rnd;
    return 0;
}

#define PH_GK_MAX_INTERVALS PHF_PH5_ENERGY_PANELS
/* Grading towards a zero of w: breakpoints 3^k rho from its nearest point
 * of [0, 1], k >= 0, at most this many per side (3^19 > 1e9: panels down
 * to rho = 1e-9 wide from an interval of width 1). */
#define PH_GK_GRADE_STEPS 19
/* The finest grading: a zero nearer [0, 1] than this makes a peak no
 * panel would see (the quadrature's *err is then +inf). */
#define PH_GK_RHO_MIN PHF_R(1e-9)

/* Breakpoints in (0, 1) of a mesh graded geometrically towards each zero
 * z = x + i y of w near [0, 1]: for x inside, x +- |y| 3^k; for x outside,
 * from the nearer end p inwards, p -+ |z - p| 3^k (the peak of a zero
 * just outside sits at the end, as wide as its distance).  Every panel
 * but the central one x +- |y| (whose pole lies on its Bernstein ellipse
 * of ratio 1 + sqrt(2): refinement takes over there) then has its centre
 * at least its width from the pole, so that the pole is outside the
 * ellipse of ratio 2 + sqrt(3) of the panel and K15 converges there from
 * the start (a first panel from the
 * end: 1.1 widths at worst, ratio 2.2 + 2).  Ascending; returns the count
 * (at most 4 (PH_GK_GRADE_STEPS + 1)); *fine = 0 if a zero is nearer [0,
 * 1] than PH_GK_RHO_MIN or than 4 dz[i], a bound of its rounding. */
static int graded_breaks(const phf_vec2 *z, int nz, const phf_real *dz, phf_real *bp, int *fine)
{
    int n = 0, i, j, side, k;
    *fine = 1;
    for (i = 0; i < nz; ++i) {
        phf_real x = z[i].x, p = phf_min(phf_max(x, PHF_R(0.0)), PHF_R(1.0));
        phf_real rho = phf_v2_norm(phf_v2(x - p, z[i].y));
        if (!(rho < PHF_R(0.5))) continue;   /* far from [0, 1] (or not finite) */
        /* a zero not resolved to a quarter of its distance: the graded
         * panels may miss its peak */
        if (rho < PH_GK_RHO_MIN || !(dz[i] <= PHF_R(0.25) * rho)) *fine = 0;
        if (rho < PH_GK_RHO_MIN) rho = PH_GK_RHO_MIN;
        for (side = -1; side <= 1; side += 2) {
            phf_real d = rho;
            for (k = 0; k <= PH_GK_GRADE_STEPS; ++k, d *= PHF_R(3.0)) {
                phf_real t = p + (phf_real)side * d;
                if (!(t > PHF_R(0.0) && t < PHF_R(1.0))) break;
                bp[n++] = t;
            }
        }
    }
    /* Insertion sort (n <= 80), then drop near-duplicates (of nearly
     * double zeros; far below the finest panel). */
    for (i = 1; i < n; ++i) {
        phf_real v = bp[i];
        for (j = i - 1; j >= 0 && bp[j] > v; --j) bp[j + 1] = bp[j];
        bp[j + 1] = v;
    }
    for (i = 0, j = 0; i < n; ++i)
        if (j == 0 || bp[i] - bp[j - 1] > PHF_R(1e-12)) bp[j++] = bp[i];
    return j;
}

/* The distance of z from [0, 1]. */
static phf_real unit_dist(phf_vec2 z)
{
    phf_real p = phf_min(phf_max(z.x, PHF_R(0.0)), PHF_R(1.0));
    return phf_v2_norm(phf_v2(z.x - p, z.y));
}

/* How far rounding may have moved the zeros dz[i] of w = a (t - z1)(t - z2)
 * (phf_ph5_w_zeros, energy_closed), by the discriminant b^2 - 4 a c, which is
 * off by del ~ 4 ulp of |b|^2 + 4 |a c| (4 |w1 - w0|^2 + 4 |a| |w0|): its
 * root |a| |z1 - z2| and q (phf_ph5_w_factor) by at most dq = min(del / |root|,
 * sqrt(del)), the zero q / a of larger modulus by dq / |a|, the other, c
 * / q, by its own modulus times dq / |q|; a factor 2 to spare.  Nearly
 * double zeros are resolved only to ~ sqrt(ulp); a far zero does not
 * disturb the near one. */
void phf_ph5_zeros_moved(const phf_vec2 w[3], phf_vec2 a, const phf_vec2 z[2], phf_real dz[2])
{
    /* l1 norms above, max norms below: no square root but where the pair
     * is nearly double (min by the comparison) */
    phf_vec2 d = phf_v2_sub(w[1], w[0]), s = phf_v2_sub(z[0], z[1]);
    phf_real na = phf_cx_l1(a), ra = phf_max(phf_fabs(a.x), phf_fabs(a.y)), rs = ra * phf_max(phf_fabs(s.x), phf_fabs(s.y));
    phf_real del = PHF_R(32.0 * 2.220446049250313e-16) * (phf_cx_l1(d) * phf_cx_l1(d) + na * phf_cx_l1(w[0]));
    phf_real zm = ra * phf_max(phf_max(phf_fabs(z[0].x), phf_fabs(z[0].y)), phf_max(phf_fabs(z[1].x), phf_fabs(z[1].y)));
    /* dz_i = dq |z_i| / (|a| max |z|), dq = min(del / rs, sqrt(del)): one division */
    phf_real k = (del > rs * rs ? phf_sqrt(del) * rs : del) / (rs * zm);
    dz[0] = k * phf_cx_l1(z[0]);
    dz[1] = k * phf_cx_l1(z[1]);
}

/* The zeros of w that grade the panels (phf_ph5_w_zeros), and dz, how far
 * rounding may have moved them (phf_ph5_zeros_moved).  Where that is coarser than
 * a quarter of their distance from [0, 1] but the pair, spread included,
 * lies within a quarter of that distance of its mean -b / 2a (accurate:
 * no cancellation), the mean stands for both: one peak. */
static int grading_zeros(const phf_vec2 w[3], phf_vec2 z[2], phf_real dz[2])
{
    phf_vec2 a = phf_v2_add(phf_v2_sub(w[0], phf_v2_scale(w[1], PHF_R(2.0))), w[2]), d = phf_v2_sub(w[1], w[0]), m;
    phf_real aa = phf_v2_dot(a, a), r0, r1;
    int nz = phf_ph5_w_zeros(w, z);
    dz[0] = dz[1] = PHF_R(0.0);
    if (nz < 2) return nz;
    phf_ph5_zeros_moved(w, a, z, dz);
    r0 = unit_dist(z[0]);
    r1 = unit_dist(z[1]);
    if ((r0 >= PHF_R(0.5) || dz[0] <= PHF_R(0.25) * r0) && (r1 >= PHF_R(0.5) || dz[1] <= PHF_R(0.25) * r1)) return 2;
    m = phf_v2_scale(phf_v2(d.x * a.x + d.y * a.y, d.y * a.x - d.x * a.y), -PHF_R(1.0) / aa);   /* -d / a */
    if (!(phf_v2_norm(phf_v2_sub(z[0], z[1])) + dz[0] + dz[1] <= PHF_R(0.25) * unit_dist(m))) return 2;
    z[0] = m;
    dz[0] = PHF_R(0.0);
    return 1;
}

PHF_STATIC_ASSERT(sizeof(((phf_ph5_energy_scratch *)0)->bp) >= 4 * (PH_GK_GRADE_STEPS + 1) * sizeof(phf_real),
                  energy_scratch_holds_the_breakpoints);

phf_status phf_ph5_bending_energy(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err)
{
    phf_ph5_energy_scratch scratch;
    if (!seg || !energy) return PHF_E_NULL;
    return phf_ph5_bending_energy_ws(seg, rtol, energy, err, &scratch);
}

/* The energy functions' argument checks; *floor_e = 1e-8 / length: the
 * energy of a curvature 1e-4 / length held over the whole segment,
 * negligible, the absolute part of their tolerance (it stops the
 * refinement on straight lines whose energy is rounding noise). */
static phf_status energy_args(const phf_ph5 *seg, phf_real rtol, const phf_real *energy,
                              const phf_ph5_energy_scratch *scratch, phf_real *floor_e)
{
    phf_status st;
    if (!seg || !energy || !scratch) return PHF_E_NULL;
    if (!phf_isfinite(rtol)) return PHF_E_NONFINITE;
    if ((st = phf_ph5_seg_check(seg)) != PHF_OK) return st;
    if (!(rtol >= PHF_R(1e-14) && rtol <= PHF_R(1e-2))) return PHF_E_BAD_ARG;
    *floor_e = seg->length > PHF_R(0.0) ? PHF_R(1e-8) / seg->length : PHF_R(0.0);
    return PHF_OK;
}

static phf_status quad_unit(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err,
                            phf_ph5_energy_scratch *scratch)
{
    phf_real *lo, *hi, *val, *er;
    phf_real total, etotal, floor_e, rnd, r2, dz[2], rtot = PHF_R(0.0);
    energy_poly ep;
    phf_vec2 z[2];
    phf_status st;
    int n, nb, i, nz, fine;
    if ((st = energy_args(seg, rtol, energy, scratch, &floor_e)) != PHF_OK) return st;
    lo = scratch->lo; hi = scratch->hi; val = scratch->val; er = scratch->er;
    nz = grading_zeros(seg->w, z, dz);
    ep = energy_poly_of(seg->w, z, nz);
    nb = graded_breaks(z, nz, dz, scratch->bp, &fine);
    for (n = 0; n <= nb; ++n) {
        lo[n] = n == 0 ? PHF_R(0.0) : scratch->bp[n - 1];
        hi[n] = n == nb ? PHF_R(1.0) : scratch->bp[n];
        if (gk15(&ep, lo[n], hi[n], &val[n], &er[n], &rnd) != 0) return PHF_E_DEGENERATE;
        rtot += rnd;
    }
    for (;;) {
        int worst = 0;
        phf_real mid;
        total = PHF_R(0.0); etotal = PHF_R(0.0);
        for (i = 0; i < n; ++i) {
            total += val[i];
            etotal += er[i];
            if (er[i] > er[worst]) worst = i;
        }
        if (!fine) etotal = (phf_real)HUGE_VAL;
        if (!phf_isfinite(total)) {   /* inf <= rtol inf would pass the test below */
            *energy = total;
            if (err) *err = (phf_real)HUGE_VAL;
            return PHF_E_NO_CONVERGENCE;
        }
        if (etotal <= rtol * (total + floor_e)) break;
        /* Halving does not shrink the rounding (a property of where the
         * panels are): where that of the first panels, or of the two
         * newest, alone exceeds the tolerance, stop. */
        if (n >= PH_GK_MAX_INTERVALS || !fine || !(rtot <= rtol * (total + floor_e))) {
            *energy = total;
            if (err) *err = etotal;
            return PHF_E_NO_CONVERGENCE;
        }
        /* Halve the interval with the largest error estimate. */
        mid = PHF_R(0.5) * (lo[worst] + hi[worst]);
        lo[n] = mid; hi[n] = hi[worst];
        hi[worst] = mid;
        if (gk15(&ep, lo[worst], hi[worst], &val[worst], &er[worst], &rnd) != 0
            || gk15(&ep, lo[n], hi[n], &val[n], &er[n], &r2) != 0)
            return PHF_E_DEGENERATE;
        rtot = rnd + r2;
        ++n;
    }
    *energy = total;
    if (err) *err = etotal;
    return PHF_OK;
}

/* ---- Bending energy: the method, and the scale ---------------------------- */

static phf_status closed_unit(const phf_ph5 *seg, phf_real *energy, phf_real *err)
{
    phf_real e, sa;
    if (!seg || !energy || !err) return PHF_E_NULL;
    if (!phf_v2_finite3(seg->w[0], seg->w[1], seg->w[2])) return PHF_E_NONFINITE;
    if (phf_ph5_energy_closed_best(seg->w, PHF_PH5_CLOSED_RTOL, seg->length > PHF_R(0.0) ? PHF_R(1e-8) / seg->length : PHF_R(0.0),
                           &e, &sa) != 0)
        return PHF_E_DEGENERATE;
    *energy = e;
    *err = PHF_PH5_CLOSED_ERR * sa;
    return PHF_OK;
}

/* The closed form where its error bound is small enough, else the
 * adaptive quadrature. */
static phf_status energy_unit(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err,
                              phf_ph5_energy_scratch *scratch)
{
    phf_real e, sa, floor_e, tol;
    phf_status st;
    if ((st = energy_args(seg, rtol, energy, scratch, &floor_e)) != PHF_OK) return st;
    tol = phf_min(rtol, PHF_PH5_CLOSED_RTOL);
    if (phf_ph5_energy_closed_best(seg->w, tol, floor_e, &e, &sa) == 0 && e >= PHF_R(0.0)
        && PHF_PH5_CLOSED_ERR * sa <= tol * (e + floor_e)) {
        *energy = e;
        if (err) *err = PHF_PH5_CLOSED_ERR * sa;
        return PHF_OK;
    }
    return quad_unit(seg, rtol, energy, err, scratch);
}

phf_real phf_ph_unit_scale(const phf_vec2 w[3], phf_real big)
{
    const phf_real coarse = PHF_R(0x1p64), cap = PHF_R(0x1p960);
    phf_real m = PHF_R(0.0), c = PHF_R(1.0), small = PHF_R(1.0) / big;
    int i;
    for (i = 0; i < 3; ++i) m = phf_max(m, phf_max(phf_fabs(w[i].x), phf_fabs(w[i].y)));
    if (m >= small && m <= big) return c;   /* nearly always */
    if (!(m > PHF_R(0.0)) || !(m < (phf_real)HUGE_VAL)) return c;   /* zero, Inf, NaN */
    /* Bounded: 2^1024 / 2^64 < 2^(64 * 17), then at most 64 halvings or
     * doublings. */
    for (i = 0; i < 17 && m * c > coarse; ++i) c /= coarse;
    for (i = 0; i < 17 && m * c < PHF_R(1.0) / coarse && c < cap; ++i) c *= coarse;
    if (big < coarse) {   /* to m c in [1, 2): the same c w for every scale of w outside the window */
        for (i = 0; i < 64 && !(m * c < PHF_R(2.0)); ++i) c *= PHF_R(0.5);
        for (i = 0; i < 64 && m * c < PHF_R(1.0) && c < cap; ++i) c *= PHF_R(2.0);
    }
    return c;
}

/* E(c w) = E(w) / c^2 (the curve scales by c^2, its curvature by 1 / c^2):
 * a preimage far from unit size (a component beyond 2^64 or all below
 * 2^-64) is scaled by a power of two (exact, phf_ph_unit_scale) into that
 * range before either method, whose powers of |w|^2 would otherwise
 * overflow or underflow; *back = c^2 multiplies the result.  Returns seg
 * or tmp. */
static const phf_ph5 *energy_unit_scale(const phf_ph5 *seg, phf_ph5 *tmp, phf_real *back)
{
    phf_real c = phf_ph_unit_scale(seg->w, PHF_R(0x1p64)), c2;
    int i;
    *back = PHF_R(1.0);
    /* unit size already (nearly always), or non-finite data: left to the argument checks */
    if (!(c < PHF_R(1.0)) && !(c > PHF_R(1.0))) return seg;
    if (!phf_v2_finite3(seg->w[0], seg->w[1], seg->w[2]) || !phf_isfinite(seg->length)) return seg;
    c2 = c * c;
    *tmp = *seg;
    for (i = 0; i < 3; ++i) tmp->w[i] = phf_v2_scale(seg->w[i], c);
    /* p is not read by the energy: left as it is (scaled, it could overflow
     * where the segment is tiny and far out, and fail phf_ph5_seg_check). */
    for (i = 0; i < 6; ++i) tmp->s[i] = seg->s[i] * c2;
    for (i = 0; i < 5; ++i) tmp->sigma[i] = seg->sigma[i] * c2;
    for (i = 0; i < 3; ++i) tmp->knum[i] = seg->knum[i] * c2;
    tmp->length = seg->length * c2;
    *back = c2;
    return tmp;
}

/* The result of an energy method on the scaled segment, scaled back. */
static phf_status energy_back(phf_status st, phf_real back, phf_real *energy, phf_real *err)
{
    if (energy) *energy *= back;
    if (err) *err *= back;
    return st;
}

phf_status phf_ph5_bending_energy_ws(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err,
                                     phf_ph5_energy_scratch *scratch)
{
    phf_real back;
    if (!seg || !energy || !scratch) return PHF_E_NULL;
    seg = energy_unit_scale(seg, &scratch->scaled, &back);
    return energy_back(energy_unit(seg, rtol, energy, err, scratch), back, energy, err);
}

phf_status phf_ph5_bending_energy_quad_ws(const phf_ph5 *seg, phf_real rtol, phf_real *energy, phf_real *err,
                                          phf_ph5_energy_scratch *scratch)
{
    phf_real back;
    if (!seg || !energy || !scratch) return PHF_E_NULL;
    seg = energy_unit_scale(seg, &scratch->scaled, &back);
    return energy_back(quad_unit(seg, rtol, energy, err, scratch), back, energy, err);
}

phf_status phf_ph5_bending_energy_closed(const phf_ph5 *seg, phf_real *energy, phf_real *err)
{
    phf_ph5 tmp;
    phf_real back;
    if (!seg || !energy || !err) return PHF_E_NULL;
    seg = energy_unit_scale(seg, &tmp, &back);
    return energy_back(closed_unit(seg, energy, err), back, energy, err);
}
