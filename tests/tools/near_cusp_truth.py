#!/usr/bin/env python3
"""Exact truth for phf_verify on adversarial near-cusps: PH segments whose
preimage w passes within eps of 0 inside [0, 1] (w(t*) = eps e^(i theta)),
where the parametric speed sigma = |w|^2 dips by a factor ~1e4..1e12 and
the polynomial coefficients' rounding dwarfs the quantities themselves.

The reference values are exact: rational arithmetic (fractions.Fraction)
over the double inputs w, slot, v_f and the double parameter t, from

    sigma = |w|^2,  N = 2 Im(conj(w) w'),  D = (sigma^2 - N y)^2 + (N x)^2
    kappa = N / sigma^2,  speed^2 = v_f^2 D / sigma^4,
    turn rate = v_f/1000 (N / sigma^2 + x (N' sigma - 2 N sigma') / D)

(phf_verify.h), with w(t) = w0 (1-t)^2 + 2 w1 (1-t) t + w2 t^2.  Only the
square root of speed^2 is left inexact (a float of an exact rational).

    python3 tests/tools/near_cusp_truth.py

prints C initialisers { { w0x, w0y, w1x, w1y, w2x, w2y }, x, y, v_f,
t_speed, speed, t_turn, |turn|, t_kappa, |kappa| } (hex floats for the inputs and
the t's, the values to 17 digits) for tests/test_verify.c: at each t the
largest exact value over a grid refined around t*.  Also imported by
tests/python/test_verify_near_cusp.py."""
import math
from fractions import Fraction as F


def preimage(a, b, t_star, eps, theta):
    """w0 = a, w2 = b and w1 such that w(t*) = eps e^(i theta) (as doubles)."""
    c = 2 * t_star * (1 - t_star)
    ex, ey = eps * math.cos(theta), eps * math.sin(theta)
    w1 = ((ex - a[0] * (1 - t_star) ** 2 - b[0] * t_star ** 2) / c,
          (ey - a[1] * (1 - t_star) ** 2 - b[1] * t_star ** 2) / c)
    return [tuple(a), w1, tuple(b)]


def exact(w, slot, vf, t):
    """Exact (kappa, speed^2, turn rate) at the double t, as Fractions."""
    t = F(t)
    s = 1 - t
    (u0, v0), (u1, v1), (u2, v2) = [(F(p), F(q)) for p, q in w]
    u = u0 * s * s + 2 * u1 * s * t + u2 * t * t
    v = v0 * s * s + 2 * v1 * s * t + v2 * t * t
    du = 2 * ((u1 - u0) * s + (u2 - u1) * t)
    dv = 2 * ((v1 - v0) * s + (v2 - v1) * t)
    ddu, ddv = 2 * (u2 - 2 * u1 + u0), 2 * (v2 - 2 * v1 + v0)
    sigma = u * u + v * v
    dsigma = 2 * (u * du + v * dv)
    n = 2 * (u * dv - v * du)
    dn = 2 * (u * ddv - v * ddu)
    x, y = F(slot[0]), F(slot[1])
    d = (sigma * sigma - n * y) ** 2 + (n * x) ** 2
    kappa = n / sigma ** 2
    speed2 = F(vf) ** 2 * d / sigma ** 4
    turn = F(vf) / 1000 * (n / sigma ** 2 + x * (dn * sigma - 2 * n * dsigma) / d)
    return kappa, speed2, turn


def grid(t_star, eps):
    """Parameters where the extremes are sought: [0, 1] coarsely, and
    geometrically finer towards t* (the extremes sit within ~eps of it)."""
    ts = {k / 200 for k in range(201)}
    for k in range(-40, 41):
        for scale in (eps * 1e-2, eps, eps * 1e2):
            t = t_star + k * scale / 10
            if 0.0 <= t <= 1.0:
                ts.add(t)
    return sorted(ts)


def attained(w, slot, vf, t_star, eps):
    """(t, value) of the largest exact speed, |turn rate| and |kappa| over
    grid(t*, eps)."""
    best = [(0.0, F(-1)), (0.0, F(-1)), (0.0, F(-1))]
    for t in grid(t_star, eps):
        kappa, speed2, turn = exact(w, slot, vf, t)
        for i, q in enumerate((speed2, abs(turn), abs(kappa))):
            if q > best[i][1]:
                best[i] = (t, q)
    return best


# The family: (a, b) the preimage's ends, t* and eps, theta, and slots up to
# 0.05 km from the centre, v_f = 30 m/s.
ENDS = [((2.0, 0.0), (2.0, 0.5)), ((1.5, 0.3), (2.5, -0.4)), ((3.0, 1.0), (1.0, -2.0))]
T_STARS = [0.3, 0.5, 0.7]
EPSILONS = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6]
THETAS = [0.0, 1.0, 2.5]
SLOTS = [(0.05, 0.0), (0.0, 0.05), (-0.05, 0.03), (0.03, -0.05), (0.01, 0.01)]
V_F = 30.0


def cases(stride=1, offset=0):
    """Every stride-th (w, slot, t*, eps) of the family, from offset."""
    out = []
    k = 0
    for a, b in ENDS:
        for t_star in T_STARS:
            for eps in EPSILONS:
                for theta in THETAS:
                    for slot in SLOTS:
                        if k % stride == offset:
                            out.append((preimage(a, b, t_star, eps, theta), slot, t_star, eps))
                        k += 1
    return out


def main():
    for w, slot, t_star, eps in cases(stride=43, offset=3):
        (ts, s2), (tt, om), (tk, ka) = attained(w, slot, V_F, t_star, eps)
        ws = [w[0][0], w[0][1], w[1][0], w[1][1], w[2][0], w[2][1]]
        print("    { { " + ", ".join(float(z).hex() for z in ws) + " },\n      "
              + ", ".join(float(z).hex() for z in (slot[0], slot[1], V_F))
              + ", %s, %.17g, %s, %.17g, %s, %.17g }," % (ts.hex(), math.sqrt(s2), tt.hex(), float(om),
                                                            tk.hex(), float(ka)))


if __name__ == "__main__":
    main()
