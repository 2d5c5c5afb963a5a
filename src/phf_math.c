/*
 * phf_math.c -- sin, cos and atan2 of our own, so that every target rounds
 * alike (libm implementations differ in the last bits between glibc and
 * newlib).
 *
 * The method is the classic fdlibm one (Sun Microsystems, 1993): Cody-Waite
 * reduction by pi/2 in three 33-bit pieces, minimax kernels on
 * [-pi/4, pi/4], and atan by reduction to five intervals.  The published
 * minimax coefficients are used as they are; the code is ours and uses only
 * + - * / and comparisons, so with -ffp-contract=off it gives the same bits
 * on every IEEE-754 double target.
 */
#include <stdint.h>
#include <string.h>
#include "phf/phf_math.h"

/* ---- Argument reduction ------------------------------------------------- */
/* pi/2 = PIO2_1 + PIO2_2 + PIO2_3 + PIO2_3T, each of the first three with 33
 * significant bits, so k * PIO2_i is exact for |k| < 2^20. */
static const double INV_PIO2 = 6.36619772367581382433e-01;
static const double PIO2_1 = 1.57079632673412561417e+00;
static const double PIO2_2 = 6.07710050630396597660e-11;
static const double PIO2_2T = 2.02226624879595063154e-21;
static const double PIO2_3 = 2.02226624871116645580e-21;
static const double PIO2_3T = 8.47842766036889956997e-32;

/* Writes x - k pi/2 as hi + lo with |hi + lo| <= ~pi/4 and returns k mod 4.
 * Accurate for |x| < 2^19 pi/2 (~8.2e5): beyond that the reduction loses
 * bits (documented in phf_math.h); no integer conversion can overflow. */
static int reduce_pio2(double x, double *hi, double *lo)
{
    double k = floor(x * INV_PIO2 + 0.5);
    double t, r, w, q;
    t = x - k * PIO2_1;
    w = k * PIO2_2;
    r = t - w;
    w = k * PIO2_2T - ((t - r) - w);
    t = r;
    w = k * PIO2_3;
    r = t - w;
    w = k * PIO2_3T - ((t - r) - w);
    *hi = r - w;
    *lo = (r - *hi) - w;
    q = k - 4.0 * floor(k * 0.25);          /* k mod 4, exactly, in [0, 4) */
    return (int)q;
}

/* ---- Kernels on [-pi/4, pi/4]: x + y is the argument, |y| << |x| -------- */
static const double S1 = -1.66666666666666324348e-01;
static const double S2 = 8.33333333332248946124e-03;
static const double S3 = -1.98412698298579493134e-04;
static const double S4 = 2.75573137070700676789e-06;
static const double S5 = -2.50507602534068634195e-08;
static const double S6 = 1.58969099521155010221e-10;

static double kernel_sin(double x, double y)
{
    double z = x * x, v = z * x;
    double r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

static const double C1 = 4.16666666666666019037e-02;
static const double C2 = -1.38888888888741095749e-03;
static const double C3 = 2.48015872894767294178e-05;
static const double C4 = -2.75573143513906633035e-07;
static const double C5 = 2.08757232129817482790e-09;
static const double C6 = -1.13596475577881948265e-11;

static double kernel_cos(double x, double y)
{
    double z = x * x, w = z * z;
    double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    double hz = 0.5 * z;
    w = 1.0 - hz;
    return w + (((1.0 - w) - hz) + (z * r - x * y));
}

static void sincos_d(double x, double *s, double *c)
{
    double hi, lo, ks, kc;
    int quadrant;
    if (!isfinite(x)) { *s = *c = x - x; return; }   /* NaN for +-Inf, NaN */
    if (fabs(x) > 1e9) {
        /* Far outside the documented range: fold by the double nearest 2 pi
         * (fmod is exact, so every C library gives the same bits); the
         * result is bounded but no longer accurate. */
        x = fmod(x, 6.28318530717958647692);
    }
    if (fabs(x) <= 0.78539816339744830962) {
        hi = x; lo = 0.0; quadrant = 0;
    } else {
        quadrant = reduce_pio2(x, &hi, &lo);
    }
    ks = kernel_sin(hi, lo);
    kc = kernel_cos(hi, lo);
    switch (quadrant) {
    case 0: *s = ks; *c = kc; break;
    case 1: *s = kc; *c = -ks; break;
    case 2: *s = -ks; *c = -kc; break;
    default: *s = -kc; *c = ks; break;
    }
}

phf_real phf_sin(phf_real x)
{
    double s, c;
    sincos_d((double)x, &s, &c);
    return (phf_real)s;
}

phf_real phf_cos(phf_real x)
{
    double s, c;
    sincos_d((double)x, &s, &c);
    return (phf_real)c;
}

void phf_sincos(phf_real x, phf_real *s, phf_real *c)
{
    double sd, cd;
    sincos_d((double)x, &sd, &cd);
    if (s) *s = (phf_real)sd;
    if (c) *c = (phf_real)cd;
}

/* ---- atan ---------------------------------------------------------------- */
static const double ATAN_HI[4] = { 4.63647609000806093515e-01, 7.85398163397448278999e-01,
                                   9.82793723247329054082e-01, 1.57079632679489655800e+00 };
static const double ATAN_LO[4] = { 2.26987774529616870924e-17, 3.06161699786838301793e-17,
                                   1.39033110312309984516e-17, 6.12323399573676603587e-17 };
static const double AT[11] = {
    3.33333333333329318027e-01, -1.99999999998764832476e-01, 1.42857142725034663711e-01,
    -1.11111104054623557880e-01, 9.09088713343650656196e-02, -7.69187620504482999495e-02,
    6.66107313738753120669e-02, -5.83357013379057348645e-02, 4.97687799461593236017e-02,
    -3.65315727442169155270e-02, 1.62858201153657823623e-02 };

/* atan of a finite x >= 0. */
static double atan_nonneg(double x)
{
    double z, w, s1, s2;
    int id;
    if (x >= 7.3786976294838206464e19) return ATAN_HI[3] + ATAN_LO[3];   /* 2^66 */
    if (x < 0.4375) {
        if (x < 3.7252902984e-09) return x;       /* atan x = x to double precision */
        id = -1;
    } else if (x < 0.6875) {
        id = 0; x = (2.0 * x - 1.0) / (2.0 + x);
    } else if (x < 1.1875) {
        id = 1; x = (x - 1.0) / (x + 1.0);
    } else if (x < 2.4375) {
        id = 2; x = (x - 1.5) / (1.0 + 1.5 * x);
    } else {
        id = 3; x = -1.0 / x;
    }
    z = x * x;
    w = z * z;
    s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    if (id < 0) return x - x * (s1 + s2);
    return ATAN_HI[id] - ((x * (s1 + s2) - ATAN_LO[id]) - x);
}

static const double PI_HI = 3.1415926535897931160e+00;
static const double PI_LO = 1.2246467991473531772e-16;

static double with_sign_of(double magnitude, double y)
{
    return signbit(y) ? -magnitude : magnitude;
}

static double atan2_d(double y, double x)
{
    double ax = fabs(x), ay = fabs(y), z;
    if (isnan(x) || isnan(y)) return x + y;
    if (!(ay > 0.0)) {                                  /* y = +-0 */
        return signbit(x) ? with_sign_of(PI_HI, y) : y;
    }
    if (!(ax > 0.0)) return with_sign_of(ATAN_HI[3], y);    /* x = +-0 */
    if (isinf(ax)) {
        if (isinf(ay)) return with_sign_of(signbit(x) ? 3.0 * ATAN_HI[1] : ATAN_HI[1], y);
        return signbit(x) ? with_sign_of(PI_HI, y) : with_sign_of(0.0, y);
    }
    if (isinf(ay)) return with_sign_of(ATAN_HI[3], y);
    z = ay / ax;                                       /* may overflow to inf or underflow */
    if (isinf(z)) z = ATAN_HI[3] + ATAN_LO[3];
    else if (signbit(x) && z < 8.6736173798840354721e-19) z = 0.0;   /* 2^-60: result is pi */
    else z = atan_nonneg(z);
    if (signbit(x)) z = PI_HI - (z - PI_LO);
    return with_sign_of(z, y);
}

phf_real phf_atan2(phf_real y, phf_real x)
{
    return (phf_real)atan2_d((double)y, (double)x);
}

/* Natural logarithm, after fdlibm's e_log.c.  x = 2^k m with m in
 * [sqrt(1/2), sqrt(2)] (k from the exponent bits; subnormals scaled by
 * 2^54 first), f = m - 1 (exact), s = f / (2 + f): ln m = 2 atanh(s) =
 * f - (f^2/2 - s (f^2/2 + R)), R = 2 (s^2/3 + s^4/5 + ...), whose series to
 * s^22 is below 1e-19 of ln m (|s| <= 0.172), so the exact f carries the
 * result and the correction's rounding stays below an ulp; k ln 2 with
 * ln 2 in two parts.  Only + - * / on the significand: the same bits on
 * every target. */
static double log_d(double x)
{
    static const double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    uint64_t bits;
    double m, f, s, z, r, hfsq, dk;
    int k = 0, j;
    if (isnan(x) || x < 0.0) return NAN;
    if (!(x > 0.0)) return -HUGE_VAL;
    if (isinf(x)) return x;
    if (x < 2.2250738585072014e-308) { x *= 18014398509481984.0; k = -54; }   /* 2^54 */
    memcpy(&bits, &x, sizeof bits);
    k += (int)((bits >> 52) & 0x7ffu) - 1023;
    bits = (bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull;         /* m in [1, 2) */
    memcpy(&m, &bits, sizeof m);
    if (m > 1.4142135623730951) { m *= 0.5; ++k; }
    f = m - 1.0;
    s = f / (2.0 + f);
    z = s * s;
    r = 2.0 / 23.0;
    for (j = 21; j >= 3; j -= 2) r = r * z + 2.0 / (double)j;
    r *= z;
    hfsq = 0.5 * f * f;
    dk = (double)k;
    return dk * ln2_hi - ((hfsq - (s * (hfsq + r) + dk * ln2_lo)) - f);
}

phf_real phf_log(phf_real x)
{
    return (phf_real)log_d((double)x);
}

/* x - n PHF_TWO_PI, exactly.  Beyond |x| = 2 pi, fmod folds x exactly into
 * (-2 pi, 2 pi) (as sincos_d does; k PHF_TWO_PI for a large k would round,
 * by up to an ulp of x: for |x| >~ 1e16 more than pi).  Then k is -1, 0 or
 * 1 and every subtraction below is exact: a nonzero k needs |r| near pi or
 * beyond, where r and PHF_TWO_PI are multiples of 2^-51 and so is a
 * difference below 4.  Rounding in k may leave r a hair outside (-pi, pi];
 * one (exact) correction each way. */
phf_real phf_wrap_angle(phf_real x)
{
    phf_real k, r;
    if (!phf_isfinite(x)) return x - x;
    if (phf_fabs(x) > PHF_TWO_PI) x = (phf_real)fmod((double)x, (double)PHF_TWO_PI);
    k = phf_floor((x + PHF_PI) / PHF_TWO_PI);
    r = x - k * PHF_TWO_PI;
    if (r <= -PHF_PI) r += PHF_TWO_PI;
    if (r > PHF_PI) r -= PHF_TWO_PI;
    return r;
}
