/* phf_internal_complex.h -- complex numbers as phf_vec2 (x real, y
 * imaginary), shared by the PH modules (not exported). */
#ifndef PHF_INTERNAL_COMPLEX_H
#define PHF_INTERNAL_COMPLEX_H

#include "phf/phf_math.h"

static inline phf_vec2 phf_cx_mul(phf_vec2 a, phf_vec2 b)
{
    return phf_v2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x);
}

/* |z|_1 = |Re z| + |Im z|: a bound of |z| without a square root, and
 * within a factor sqrt(2) of it. */
static inline phf_real phf_cx_l1(phf_vec2 z) { return phf_fabs(z.x) + phf_fabs(z.y); }

/* Principal square root (real part >= 0; on the negative real axis the
 * imaginary part is >= 0), stable in both half planes. */
static inline phf_vec2 phf_cx_sqrt(phf_vec2 z)
{
    phf_real r = phf_sqrt(z.x * z.x + z.y * z.y);
    phf_real u, v;
    if (!(r > PHF_R(0.0))) return phf_v2(PHF_R(0.0), PHF_R(0.0));
    if (z.x >= PHF_R(0.0)) {
        u = phf_sqrt(PHF_R(0.5) * (r + z.x));
        v = z.y / (PHF_R(2.0) * u);
    } else {
        v = phf_sqrt(PHF_R(0.5) * (r - z.x));
        if (z.y < PHF_R(0.0)) v = -v;
        u = z.y / (PHF_R(2.0) * v);
    }
    return phf_v2(u, v);
}

#endif /* PHF_INTERNAL_COMPLEX_H */
