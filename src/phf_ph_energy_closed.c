/* phf_ph_energy_closed.c -- the bending energy of a planar quintic PH
 * curve in closed form: partial fractions over the zeros of w, a series
 * for a pair of them near the real axis (phf_ph_energy.c chooses between
 * it and the quadrature; the module's other files: see phf_ph.c). */
#include "phf/phf_ph.h"
#include "phf_internal_complex.h"
#include "phf_internal_ph.h"

/* ---- Bending energy: closed form ----------------------------------------- */

static phf_vec2 cx_inv(phf_vec2 z)
{
    phf_real d = PHF_R(1.0) / phf_v2_dot(z, z);   /* one division, not two */
    return phf_v2(z.x * d, -z.y * d);
}

/* Terms of the series for I_n below: at most PH_NEAR_MAXM + 1. */
#define PH_NEAR_MAXM 12

/* The least m <= PH_NEAR_MAXM with (m + 1)^2 rho^(m + 1) <= 2^-56 (the
 * tail of a series of ratio rho whose terms grow like m^2; 2^-56 of its
 * majorant, well inside the 128 ulp of it counted for rounding), else
 * PH_NEAR_MAXM + 1. */
static int near_terms(phf_real rho)
{
    phf_real pw = rho;
    int m;
    for (m = 0; m <= PH_NEAR_MAXM; ++m, pw *= rho)
        if ((phf_real)((m + 1) * (m + 1)) * pw <= PHF_R(1.387778780781445675e-17)) break;
    return m;
}

/* A digit beta + alpha s of the P-adic expansions below. */
typedef struct near_digit { phf_real b, a; } near_digit;

/* (p + q s)(r + u s) = (pr - y^2 qu) + (pu + qr) s + qu P: the digit (mod P)
 * and in *carry the coefficient of P; sg = 1 for the value, -1 for the
 * majorant (all terms added). */
static near_digit near_mul(near_digit x, near_digit y, phf_real yy, phf_real sg, phf_real *carry)
{
    near_digit z;
    z.b = x.b * y.b - sg * yy * x.a * y.a;
    z.a = x.b * y.a + x.a * y.b;
    if (carry) *carry = x.a * y.a;
    return z;
}

/* h0 + h1 P + h2 P^2 = H mod P^3 (the digits of the P-adic expansion of
 * H, see energy_near_axis), from O = D + P, D = (e0 - y^2) + e1 s:
 * with n = |D|^2 mod P = (e0 - y^2)^2 + y^2 e1^2 and t = e1^2 / n,
 * 1 / D = (d0 = ((e0 - y^2) - e1 s) / n) (1 + t P + t^2 P^2) and
 * 1 / O = 1/D - P / D^2 + P^2 / D^3 mod P^3, arithmetic in R[s] / (P^3)
 * (s^2 = P - y^2): no division by y, no truncation.  sg: 1 for the
 * values, -1 for their majorant (absolute values throughout). */
static void near_digits(phf_real e0, phf_real e1, phf_real yy, phf_real cy, phf_real cx, phf_real cz,
                        phf_real sg, near_digit h[3])
{
    phf_real ar = e0 - yy, nn = ar * ar + yy * e1 * e1, t = e1 * e1 / nn, k2;
    near_digit d0, s0, c0, q0, q1, q2, w0, w1;
    if (sg < PHF_R(0.0)) ar = phf_fabs(ar);
    d0.b = ar / nn; d0.a = (sg < PHF_R(0.0) ? phf_fabs(e1) : -e1) / nn;
    /* 1/D^2 mod P^2 = d0^2 (1 + 2 t P): s0 + (carry + 2 t s0) P */
    s0 = near_mul(d0, d0, yy, sg, &k2);
    /* 1/D^3 mod P */
    c0 = near_mul(s0, d0, yy, sg, NULL);
    /* 1/O: q0 = d0, q1 = t d0 - (1/D^2)_0, q2 = t^2 d0 - (1/D^2)_1 + (1/D^3)_0 */
    q0 = d0;
    q1.b = t * d0.b - sg * s0.b; q1.a = t * d0.a - sg * s0.a;
    w1.b = k2 + PHF_R(2.0) * t * s0.b; w1.a = PHF_R(2.0) * t * s0.a;   /* (1/D^2)_1 */
    q2.b = t * t * d0.b - sg * w1.b + c0.b; q2.a = t * t * d0.a - sg * w1.a + c0.a;
    /* 1/O^2 mod P^2 = 1/D^2 - 2 P / D^3: w0 + (w1 - 2 c0) P; 1/O^3 mod P = c0 */
    w0 = s0;
    w1.b -= sg * PHF_R(2.0) * c0.b; w1.a -= sg * PHF_R(2.0) * c0.a;
    /* H = cx / O + cy P / O^2 + cz P^2 / O^3 */
    h[0].b = cx * q0.b; h[0].a = cx * q0.a;
    h[1].b = cx * q1.b + cy * w0.b; h[1].a = cx * q1.a + cy * w0.a;
    h[2].b = cx * q2.b + cy * w1.b + cz * c0.b; h[2].a = cx * q2.a + cy * w1.a + cz * c0.a;
}

/* The part of the energy from the poles z = x + i y and conj z of a zero
 * near the real axis outside [0, 1] (y^2 <= 0.01 d^2, d the distance of
 * x from [0, 1]), where the partial fractions of energy_closed cancel
 * (its terms ~ 1/y^3, the part ~ y^2 / d^5).  With P = |t - z|^2 =
 * s^2 + y^2 (s = t - x) and O = |t - o|^2 (o the other zero), N = sigma
 * (y / P + Im o / O), so the density is H / P^3 with H = 4 / |a|^2
 * (y^2 / O + 2 y Im o P / O^2 + Im o^2 P^2 / O^3), regular at z.  The
 * principal part at the pair is h0 / P^3 + h1 / P^2 + h2 / P, h_k =
 * beta_k + alpha_k s the digits of H mod P^3 (near_digits); its integral
 * needs K_n = int s / P^n (elementary) and I_n = int 1 / P^n, a series in
 * y^2 / (t - x)^2 <= y^2 / d^2 of J_p = int (t - x)^-p, whose terms all
 * have one sign; alpha_2 K_1 = alpha_2 ln(P(1) / P(0)) / 2 is left to
 * energy_closed, which joins the two pairs' logarithms (*al = alpha_2,
 * *ala its majorant, *lr = P(1) / P(0)).  Every step is also done on
 * absolute values: *sa gets that majorant.  -1 if not applicable. */
static int energy_near_axis(phf_vec2 z, phf_vec2 o, phf_real c, phf_real *e, phf_real *sa,
                            phf_real *al, phf_real *ala, phf_real *lr)
{
    phf_real yp[PH_NEAR_MAXM + 2], jp[2 * PH_NEAR_MAXM + 7];
    phf_real x = z.x, y = z.y, yy = y * y, d = phf_max(-x, x - PHF_R(1.0)), del = x - o.x;
    phf_real e0 = del * del + o.y * o.y, e1 = PHF_R(2.0) * del, g0, g1, sp, gp, p0, p1;
    phf_real cx = c * yy, cy = PHF_R(2.0) * c * y * o.y, cz = c * o.y * o.y;
    phf_real in[4] = { 0 }, ina[4] = { 0 }, kn[4], kna[4], tot = PHF_R(0.0), tota = PHF_R(0.0);
    near_digit h[3], ha[3];
    int mi, n, i, m, k;
    if (!(d > PHF_R(0.0)) || !(e0 > PHF_R(0.0)) || !(yy <= PHF_R(0.01) * d * d)) return -1;
    mi = near_terms(yy / (d * d));
    if (mi > PH_NEAR_MAXM) return -1;
    for (i = 0, yp[0] = PHF_R(1.0); i < mi; ++i) yp[i + 1] = yp[i] * yy;
    near_digits(e0, e1, yy, cy, cx, cz, PHF_R(1.0), h);
    near_digits(e0, e1, yy, phf_fabs(cy), cx, cz, -PHF_R(1.0), ha);
    /* J_p = g0 g1 S_p / (p - 1), S_p = sum_i g0^i g1^(p - 2 - i) */
    g0 = -PHF_R(1.0) / x; g1 = PHF_R(1.0) / (PHF_R(1.0) - x);
    sp = PHF_R(1.0); gp = PHF_R(1.0);   /* S_2, g0^0 */
    for (i = 2; i <= 6 + 2 * mi; ++i) {
        jp[i] = g0 * g1 * sp / (phf_real)(i - 1);
        gp *= g0;
        sp = gp + g1 * sp;
    }
    /* I_n = sum_m C(n + m - 1, m) (-y^2)^m J_(2n + 2m) */
    for (n = 1; n <= 3; ++n)
        for (m = 0; m <= mi; ++m) {
            phf_real cb = (n == 1 ? PHF_R(1.0) : n == 2 ? (phf_real)(m + 1) : PHF_R(0.5) * (phf_real)((m + 1) * (m + 2)))
                          * yp[m] * jp[2 * n + 2 * m];
            in[n] += m % 2 ? -cb : cb;
            ina[n] += phf_fabs(cb);
        }
    p1 = (PHF_R(1.0) - x) * (PHF_R(1.0) - x) + yy;
    p0 = x * x + yy;
    *lr = p1 / p0;
    p0 = PHF_R(1.0) / p0; p1 = PHF_R(1.0) / p1;
    kn[2] = PHF_R(0.5) * (p0 - p1); kna[2] = PHF_R(0.5) * (p0 + p1);
    kn[3] = PHF_R(0.25) * (p0 * p0 - p1 * p1); kna[3] = PHF_R(0.25) * (p0 * p0 + p1 * p1);
    for (k = 0; k < 2; ++k) {
        tot += h[k].b * in[3 - k] + h[k].a * kn[3 - k];
        tota += ha[k].b * ina[3 - k] + ha[k].a * kna[3 - k];
    }
    *e = tot + h[2].b * in[1];
    *sa = tota + ha[2].b * ina[1];
    *al = h[2].a;      /* alpha_2 K_1 = alpha_2 ln(P(1) / P(0)) / 2 is the caller's */
    *ala = ha[2].a;
    return 0;
}

/* The zeros of w = a (t - z0)(t - z1) as phf_ph5_w_zeros makes them, q /
 * a and c / q, and *ia = 1 / |a|^2; -1 if w is not quadratic. */
static int closed_zeros(const phf_vec2 w[3], phf_vec2 *a, phf_real *ia, phf_vec2 z[2])
{
    phf_vec2 q, c;
    phf_real aa, qq;
    phf_ph5_w_factor(w, a, &q, &c);
    aa = phf_v2_dot(*a, *a);
    qq = phf_v2_dot(q, q);
    if (!(aa > PHF_R(0.0)) || !(qq > PHF_R(0.0))) return -1;
    *ia = PHF_R(1.0) / aa;
    z[0] = phf_v2_scale(phf_v2(q.x * a->x + q.y * a->y, q.y * a->x - q.x * a->y), *ia);
    z[1] = phf_v2_scale(phf_v2(c.x * q.x + c.y * q.y, c.y * q.x - c.x * q.y), PHF_R(1.0) / qq);
    return 0;
}

/* The partial fractions of one pole p off the real axis (energy_closed),
 * A = 1/(p - o) and v = 1/(p - conj o) its reciprocal distances, ia = 1 /
 * |a|^2: adds the pole's real terms to *total and the |.|_1 bound of their
 * rounding to *sa; *kap = 2 Re c1 (the pair's coefficient of s / P),
 * *kapa its bound, *lq = |(p - 1)/p|^2.  -1 if p is real. */
static int pole_terms(phf_vec2 p, phf_vec2 A, phf_vec2 v, phf_real ia, phf_real *total, phf_real *sa,
                      phf_real *kap, phf_real *kapa, phf_real *lq)
{
    phf_vec2 u, uv, k, s, c2, c1, r, rs, pq;
    phf_real t3, t2, th, nA, ns, nu, nv, nk, nr, mu, pp, nc1;
    if (!(phf_fabs(p.y) > PHF_R(0.0))) return -1;
    mu = PHF_R(-0.5) / p.y;                     /* u = i mu: its products by hand */
    u = phf_v2(PHF_R(0.0), mu);
    uv = phf_v2(-mu * v.y, mu * v.x);
    k = phf_v2_scale(phf_cx_mul(A, uv), ia);
    s = phf_v2(v.x, v.y + mu);
    c2 = phf_cx_mul(phf_v2_sub(A, phf_v2_scale(s, PHF_R(3.0))), k);      /* -c2 */
    c1 = phf_v2_add(phf_v2_scale(phf_cx_mul(A, A), PHF_R(2.0)), phf_cx_mul(A, s));
    c1 = phf_v2_sub(c1, phf_v2_scale(phf_v2_sub(phf_cx_mul(v, v), phf_v2(mu * mu, PHF_R(0.0))), PHF_R(6.0)));
    c1 = phf_cx_mul(phf_v2_sub(c1, phf_v2_scale(uv, PHF_R(7.0))), k);
    pq = phf_cx_mul(phf_v2(p.x - PHF_R(1.0), p.y), phf_v2(p.x, -p.y)); /* (p - 1) conj p */
    pp = phf_v2_dot(pq, pq);                   /* |p (1 - p)|^2 as well */
    r = phf_cx_mul(phf_v2(p.x, -p.y), phf_v2(PHF_R(1.0) - p.x, p.y));  /* 1 / (p (1 - p)) */
    r = phf_v2_scale(r, PHF_R(1.0) / pp);
    rs = phf_cx_mul(phf_v2(PHF_R(2.0) * p.x - PHF_R(1.0), PHF_R(2.0) * p.y), r);
    t3 = PHF_R(0.5) * phf_cx_mul(k, phf_cx_mul(r, rs)).x;                /* -c3/2 = k/2 */
    t2 = phf_cx_mul(c2, r).x;
    th = phf_atan2(pq.y, pq.x);
    *total += t3 + t2 - c1.y * th;
    /* The rounding of each term is relative to the moduli of the
     * complex numbers it is made of, not to its real part (a large
     * product may have a small real part): |.|_1 bounds of those. */
    nA = phf_cx_l1(A); ns = phf_cx_l1(s); nu = phf_cx_l1(u); nv = phf_cx_l1(v); nk = phf_cx_l1(k); nr = phf_cx_l1(r);
    nc1 = nk * (PHF_R(2.0) * nA * nA + nA * ns + PHF_R(6.0) * (nu * nu + nv * nv) + PHF_R(7.0) * nu * nv);
    *sa += nk * nr * (PHF_R(0.5) * phf_cx_l1(rs) + nA + PHF_R(3.0) * ns) + nc1 * phf_fabs(th);
    *kap = PHF_R(2.0) * c1.x;
    *kapa = PHF_R(2.0) * nc1;
    *lq = pp / (phf_v2_dot(p, p) * phf_v2_dot(p, p));
    return 0;
}

/* With w = a (t - z1)(t - z2), the density on the real line is the rational
 * function 4 N^2 / sigma^3 = -(w' wb - w wb')^2 / (w wb)^3, wb(t) =
 * conj(a) (t - conj z1)(t - conj z2), with triple poles at z1, z2 and their
 * conjugates.  Its Laurent coefficients at p = z1 (o = z2), from w = (t - p)
 * a (t - o) and Taylor expansion of the rest to second order, come out in
 * the reciprocal distances A = 1/(p - o), u = 1/(p - conj p), v = 1/(p -
 * conj o) alone (k = A u v / |a|^2):
 *     c3 = -k,  c2 = -(A - 3 (u + v)) k,
 *     c1 = (2 A^2 + A (u + v) - 6 (u^2 + v^2) - 7 u v) k,
 * so no polynomial is evaluated at a complex point and the coefficients
 * keep full relative accuracy.  Over [0, 1] the pole gives
 *     -c3/2 (r1^2 - r0^2) - c2 (r1 - r0) + c1 Log((p - 1) / p),
 * r0 = -1/p, r1 = 1/(1 - p) (r1 - r0 = 1/(p (1 - p)), r1 + r0 = (2p - 1)
 * (r1 - r0)); the Log is continuous along [0, 1] because -p and 1 - p lie
 * in the same half plane.  The energy is twice the real part of the sum
 * over z1, z2; as the residues sum to zero, the logarithms of |(p - 1)/p|
 * combine into one.  Writes the energy and the sum of the absolute values
 * of its real terms (their rounding bounds the error; the result cancels
 * where they are large: poles near the real axis outside [0, 1], nearly
 * equal zeros, nearly straight curves).  -1 where it does not apply: w
 * not quadratic, a real zero (a cusp or an exactly straight piece) or one
 * much nearer the real axis than [0, 1] (below), or a non-finite value. */
static int energy_closed(const phf_vec2 w[3], int all_near, phf_real *energy, phf_real *sum_abs)
{
    phf_vec2 a, z[2], A, v;
    phf_real ia, total = PHF_R(0.0), sa = PHF_R(0.0), kap[2], kapa[2], lq[2], lg, tlog, ne[2], nsa[2], dz[2];
    int i, near[2];
    if (closed_zeros(w, &a, &ia, z) != 0) return -1;
    /* A zero much nearer the real axis than [0, 1] (|y| < 0.01 (|y| +
     * dist(x, [0, 1]))): the terms below then cancel beyond what the bound
     * accepts (paper pose 4: 4121 of 4127 such segments refused), so its
     * pair goes to energy_near_axis, or, where that does not apply, the
     * quadrature is taken at once. */
    for (i = 0; i < 2; ++i) {
        phf_real y = phf_fabs(z[i].y), dx = phf_max(phf_max(-z[i].x, z[i].x - PHF_R(1.0)), PHF_R(0.0));
        near[i] = (all_near || !(y >= PHF_R(0.01) * (y + dx)))
                  && energy_near_axis(z[i], z[1 - i], PHF_R(4.0) * ia, &ne[i], &nsa[i], &kap[i], &kapa[i], &lq[i]) == 0;
        if (!near[i] && !(y >= PHF_R(0.01) * (y + dx))) return -1;
    }
    /* The second pole's reciprocal distances are the first's: 1 / (z1 -
     * z0) = -A, 1 / (z1 - conj z0) = -conj v (cx_inv commutes with the
     * exact negation and conjugation; bit for bit up to the sign of a zero
     * component, which no result depends on).  Made even where both poles
     * are near the axis (and neither uses them): two inversions fewer
     * wherever a pole is far. */
    A = cx_inv(phf_v2_sub(z[0], z[1]));
    v = cx_inv(phf_v2(z[0].x - z[1].x, z[0].y + z[1].y));
    for (i = 0; i < 2; ++i, A = phf_v2(-A.x, -A.y), v.x = -v.x)
        if (!near[i] && pole_terms(z[i], A, v, ia, &total, &sa, &kap[i], &kapa[i], &lq[i]) != 0) return -1;
    /* The coefficients kap of s / P of the two pairs (2 Re c1 from the
     * partial fractions, alpha_2 from energy_near_axis) cancel, as the
     * density decays like t^-8: kap0 ln r0 / 2 + kap1 ln r1 / 2 with r =
     * P(1) / P(0) = |(p - 1) / p|^2 is one logarithm.  Its bound: the
     * coefficients' moduli (a near pair's majorant counting 8 times, as
     * below) times |ln| plus r's own rounding. */
    lg = phf_log(lq[0] / lq[1]);
    tlog = PHF_R(0.25) * (kap[0] - kap[1]) * lg;
    *energy = PHF_R(2.0) * total + tlog;
    /* The zeros themselves carry rounding errors of a few ulp of |z| + 1
     * in their imaginary parts, to which a pole close to [0, 1] makes the
     * energy (~ 1/|y|^5) sensitive: that term, with a factor to spare.  A
     * pair near the axis outside [0, 1] is as sensitive, relatively, as
     * its y (N has the term y / P: a nearly linear preimage's near zero
     * showed 1 / d too little).  The pair's majorant counts 128 ulp (8 x
     * 16: the series' chains of products and sums are a few dozen
     * operations deep). */
    sa = PHF_R(2.0) * sa;
    for (i = 0; i < 2; ++i)
        if (near[i]) { *energy += ne[i]; sa += PHF_R(8.0) * nsa[i]; kapa[i] *= PHF_R(8.0); }
    sa += PHF_R(0.25) * (kapa[0] + kapa[1]) * (phf_fabs(lg) + PHF_R(1.0));
    /* Nearly double zeros are much worse: rounding moves them by up to dz
     * (phf_ph5_zeros_moved), the energy by ~5 dz / |y| of itself (dz has a factor
     * 8 over a first-order estimate, so 1 here; counted in units of the
     * 16 ulp of PHF_PH5_CLOSED_ERR).  Without it, a pair 1.9e-6 apart at 1.4e-5
     * from the axis (tests/test_ph.c) had a bound 10x too small. */
    phf_ph5_zeros_moved(w, a, z, dz);
    for (i = 0; i < 2; ++i)
        sa += phf_fabs(*energy) * (PHF_R(64.0) * (PHF_R(1.0) + phf_cx_l1(z[i])) + dz[i] / PHF_PH5_CLOSED_ERR) / phf_fabs(z[i].y);
    *sum_abs = sa;
    return phf_isfinite(*energy) && phf_isfinite(*sum_abs) ? 0 : -1;
}

/* energy_closed with the series only where the partial fractions are sure
 * to cancel; if its bound then exceeds tol (E + floor_e), once more with
 * the series for every pair that admits it (it costs more than the
 * partial fractions, and most pairs it admits do not need it).  The
 * smaller bound wins. */
int phf_ph5_energy_closed_best(const phf_vec2 w[3], phf_real tol, phf_real floor_e, phf_real *e, phf_real *sa)
{
    phf_real e2, sa2;
    int r = energy_closed(w, 0, e, sa);
    if (r == 0 && *e >= PHF_R(0.0) && PHF_PH5_CLOSED_ERR * *sa <= tol * (*e + floor_e)) return 0;
    if (energy_closed(w, 1, &e2, &sa2) != 0 || (r == 0 && !(sa2 < *sa))) return r;
    *e = e2;
    *sa = sa2;
    return 0;
}
