#!/usr/bin/env python3
"""Independent truth for the bending energy of PH quintics whose preimage
w has nearly double zeros close to the real axis, just outside or inside
[0, 1]: mpmath quadrature at 40 digits of 4 N^2 / sigma^3 over [0, 1]
from the exact double coefficients w0, w1, w2, with the real parts of the
zeros (clamped to [0, 1]) and a geometric grading towards them as
breakpoints; two rules (tanh-sinh, Gauss-Legendre) must agree to 1e-20.

    python3 tests/tools/energy_truth.py [seed] [count]

prints C initialisers { w0x, w0y, w1x, w1y, w2x, w2y, E } (hex floats for
the data, E to 17 digits) for tests/test_ph.c.  Also imported by
tests/python/test_energy_near_double_zeros.py."""
import random
import sys

import mpmath as mp

mp.mp.dps = 40


def density(w):
    W = [mp.mpc(mp.mpf(w[2 * i]), mp.mpf(w[2 * i + 1])) for i in range(3)]
    a, b, c = W[0] - 2 * W[1] + W[2], 2 * (W[1] - W[0]), W[0]

    def f(t):
        ww, wd = (a * t + b) * t + c, 2 * a * t + b
        n = mp.im(mp.conj(ww) * wd)
        return 4 * n * n / abs(ww) ** 6
    return f, (a, b, c)


def breakpoints(abc):
    a, b, c = abc
    zs = []
    if a != 0:
        d = mp.sqrt(b * b - 4 * a * c)
        zs = [(-b + d) / (2 * a), (-b - d) / (2 * a)]
    elif b != 0:
        zs = [-c / b]
    pts = {mp.mpf(0), mp.mpf(1)}
    for z in zs:
        p = min(max(mp.re(z), mp.mpf(0)), mp.mpf(1))
        r = abs(z - p)
        if r == 0:
            return None                         # a zero on [0, 1]: a cusp
        pts.add(p)
        for k in range(60):
            for s in (-1, 1):
                t = p + s * r * mp.mpf(2) ** k
                if 0 < t < 1:
                    pts.add(t)
            if r * mp.mpf(2) ** k > 1:
                break
    return sorted(pts)


def truth(w):
    """The energy over [0, 1] for doubles w = (w0x, w0y, w1x, w1y, w2x, w2y),
    or None where the two rules disagree or w vanishes on [0, 1]."""
    f, abc = density(w)
    pts = breakpoints(abc)
    if pts is None:
        return None
    e1 = mp.quad(f, pts, method="tanh-sinh")
    e2 = mp.quad(f, pts, method="gauss-legendre")
    if not abs(e1 - e2) <= mp.mpf(10) ** -20 * abs(e1):
        return None
    return e1


def from_zeros(A, z1, z2):
    """w = A (t - z1)(t - z2) in Bernstein form, rounded to doubles as
    tests/test_ph.c's from_zeros does."""
    s, pr = z1 + z2, z1 * z2
    e = (1 - z1) * (1 - z2)
    m = pr - 0.5 * s
    return [v for z in (A * pr, A * m, A * e) for v in (z.real, z.imag)]


def near_double(rng, inside):
    """A nearly double pair of zeros at 1e-9 .. 1e-2 from the real axis,
    with real part in (0, 1) or just outside an end, and a random A."""
    y = 10 ** rng.uniform(-9, -2) * rng.choice((-1, 1))
    if inside:
        x = rng.uniform(0.05, 0.95)
    else:
        d = 10 ** rng.uniform(-9, -2)
        x = -d if rng.random() < 0.5 else 1 + d
    z1 = complex(x, y)
    sep = abs(y) * 10 ** rng.uniform(-3, 0)
    ph = rng.uniform(-3.14159, 3.14159)
    z2 = z1 + sep * complex(mp.cos(ph), mp.sin(ph))
    if (z2.imag > 0) != (y > 0):
        z2 = complex(z2.real, -z2.imag)        # both on one side: a true near-double zero
    A = 10 ** rng.uniform(-1, 1) * complex(mp.cos(ph * 2.3), mp.sin(ph * 2.3))
    return from_zeros(A, z1, z2)


REVIEW = [-0.33700324386341457, 0.5853885466226888, -8.204561349367534e-06, 1.9202344376689773e-05,
          -1.8261270273711716e-10, 6.229052829098691e-10]


def cases(seed, count):
    rng = random.Random(seed)
    out = [(REVIEW, truth(REVIEW))]
    while len(out) < count:
        w = near_double(rng, inside=len(out) % 3 == 0)
        e = truth(w)
        if e is not None:
            out.append((w, e))
    return out


if __name__ == "__main__":
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 48
    for w, e in cases(seed, count):
        print("    { " + ", ".join(float.hex(v) for v in w) + ", " + mp.nstr(e, 17, min_fixed=1, max_fixed=0) + " },")
