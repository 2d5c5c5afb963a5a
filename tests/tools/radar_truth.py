#!/usr/bin/env python3
"""Independent truth for the radar cost of a Bezier curve,
    int over [0, 1] of |r'(t)| / max(d, d_min)^4 dt  where d = |r(t) - c| <= R,
from the exact double control points: the parameter range is split at the
real critical points of d^2 and of |r'|^2 (mpmath.polyroots of their
derivatives in the power basis, 30 digits), where d crosses R and d_min
(bisection between those critical points, where d is monotone), and
graded geometrically towards the real parts of the complex zeros of d^2
and |r'|^2 (the integrand's singularities: a closest approach, a slow
point), so that each piece is no longer than its distance to them; each
piece is integrated by fixed 30- and 40-point Gauss-Legendre in x87 long
double (64-bit mantissa; the curve by de Casteljau), and the two sums must
agree to 1e-14 plus the long double rounding of the positions near the
centre (~1e-17 |r - c| / d_min).  Another method than src/phf_geom.c's
(no subdivision of the curve, no adaptive panels, other rules, more
precision).

    python3 tests/tools/radar_truth.py [seed] [count]

prints C initialisers { n, x0, y0, ..., x7, y7, cx, cy, R, d_min, cost }
(hex floats for the data, the cost to 17 digits) for tests/test_geom.c.
Also imported by tests/python/test_radar_cost_curves.py."""
import math
import random
import sys

import mpmath as mp
import numpy as np

mp.mp.dps = 30
LD = np.longdouble
HAVE_LONG_DOUBLE = np.finfo(LD).eps < 1e-18


def _power(values):
    """Power-basis coefficients (t^0 first, mpf) of the Bezier polynomial
    with these control values."""
    m = len(values) - 1
    coef = [mp.mpf(0)] * (m + 1)
    for i, p in enumerate(values):
        for j in range(m - i + 1):
            coef[i + j] += mp.mpf(p) * math.comb(m, i) * math.comb(m - i, j) * (-1) ** j
    return coef


def _mul(a, b):
    out = [mp.mpf(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def _add(a, b):
    n = max(len(a), len(b))
    return [(a[i] if i < len(a) else 0) + (b[i] if i < len(b) else 0) for i in range(n)]


def _deriv(a):
    return [a[i] * i for i in range(1, len(a))] or [mp.mpf(0)]


def _roots(a):
    """The complex roots of the polynomial a (t^0 first); [] for a constant."""
    a = list(a)
    while len(a) > 1 and a[-1] == 0:
        a.pop()
    if len(a) < 2:
        return []
    return mp.polyroots(list(reversed(a)), maxsteps=500, extraprec=300)


def _casteljau(ctrl, t):
    """Points (k, 2) of the Bezier curve with control points ctrl (n, 2) at
    the parameters t (k,), in long double."""
    w = np.repeat(ctrl[None, :, :], len(t), axis=0)
    s, tt = (1 - t)[:, None, None], t[:, None, None]
    for _ in range(ctrl.shape[0] - 1):
        w = s * w[:, :-1, :] + tt * w[:, 1:, :]
    return w[:, 0, :]


def _gauss(k):
    """Nodes and weights of k-point Gauss-Legendre on [0, 1] (long double)."""
    xs, ws = [], []
    for i in range(1, k + 1):
        x = mp.cos(mp.pi * (i - mp.mpf(1) / 4) / (k + mp.mpf(1) / 2))
        for _ in range(100):
            p0, p1 = mp.mpf(1), x
            for j in range(2, k + 1):
                p0, p1 = p1, ((2 * j - 1) * x * p1 - (j - 1) * p0) / j
            dp = k * (x * p1 - p0) / (x * x - 1)
            dx = p1 / dp
            x -= dx
            if abs(dx) < mp.mpf(10) ** -28:
                break
        xs.append(x)
        ws.append(2 / ((1 - x * x) * dp * dp))
    return (np.array([LD(mp.nstr((1 + x) / 2, 25)) for x in xs]),
            np.array([LD(mp.nstr(w / 2, 25)) for w in ws]))


_RULES = {}


def _rule(k):
    if k not in _RULES:
        _RULES[k] = _gauss(k)
    return _RULES[k]


def truth(ctrl, centre, R, d_min):
    """The cost (mpf) for double control points ctrl [(x, y), ...], centre
    (x, y), radius R and d_min, or None where the two rules disagree."""
    n = len(ctrl)
    q = np.array([[LD(p[0]) - LD(centre[0]), LD(p[1]) - LD(centre[1])] for p in ctrl])   # exact
    h = (n - 1) * (q[1:] - q[:-1])                                                        # hodograph
    X = _power([mp.mpf(p[0]) - mp.mpf(centre[0]) for p in ctrl])
    Y = _power([mp.mpf(p[1]) - mp.mpf(centre[1]) for p in ctrl])
    D = _add(_mul(X, X), _mul(Y, Y))                     # d^2
    Xd, Yd = _deriv(X), _deriv(Y)
    S = _add(_mul(Xd, Xd), _mul(Yd, Yd))                 # |r'|^2
    R, dm = LD(R), LD(d_min)

    def dist(t):
        return np.hypot(*_casteljau(q, np.atleast_1d(LD(t))).T)[0]

    crit = {0.0, 1.0}
    pts = set()
    for poly in (D, S):
        for z in _roots(_deriv(poly)):
            if abs(mp.im(z)) <= mp.mpf(10) ** -20 and 0 < mp.re(z) < 1:
                crit.add(float(mp.re(z)))
        for z in _roots(poly):
            p = min(max(mp.re(z), mp.mpf(0)), mp.mpf(1))
            r = abs(z - p)
            if r > 1:
                continue
            pts.add(float(p))
            r = max(r, mp.mpf(2) ** -70)     # a real zero (inside the d_min circle, or a cusp)
            for k in range(80):
                step = float(r * mp.mpf(2) ** k)
                for s in (-1, 1):
                    t = float(p) + s * step
                    if 0 < t < 1:
                        pts.add(t)
                if step > 1:
                    break
    crit = sorted(crit)
    brk = [LD(t) for t in sorted(pts | set(crit))]
    for a, b in zip(crit[:-1], crit[1:]):                # d is monotone on [a, b]
        for rho in (R, dm):
            lo, hi = LD(a), LD(b)
            if (dist(lo) > rho) != (dist(hi) > rho):
                slo = dist(lo) > rho
                for _ in range(80):
                    mid = (lo + hi) / 2
                    if (dist(mid) > rho) == slo:
                        lo = mid
                    else:
                        hi = mid
                brk.append((lo + hi) / 2)
    brk = np.array(sorted(set(brk)), dtype=LD)
    a, b = brk[:-1], brk[1:]
    sums = []
    for k in (30, 40):
        x, w = _rule(k)
        t = (a[:, None] + (b - a)[:, None] * x[None, :]).ravel()
        p = _casteljau(q, t)
        v = _casteljau(h, t) if n > 2 else np.repeat(h, len(t), axis=0)
        d2 = (p * p).sum(axis=1)
        f = np.sqrt((v * v).sum(axis=1)) / np.maximum(d2, dm * dm) ** 2
        f[d2 > R * R] = 0
        sums.append(((f.reshape(len(a), k) * w[None, :]).sum(axis=1) * (b - a)).sum())
    # the rounding of long double positions near the centre: ~1e-19 |q| / d_min
    noise = 100 * np.finfo(LD).eps * np.abs(q).max() / dm
    if not abs(sums[0] - sums[1]) <= (LD(1e-14) + noise) * abs(sums[1]):
        return None
    return mp.mpf(np.format_float_scientific(sums[1], precision=21, unique=False))


KINDS = 7


def random_case(rng, kind):
    """Control points of a random curve of degree 2 .. 7 in [-10, 10]^2 and a
    radar: kind 0 centre on the curve, 1 within d_min (1 +- 1e-3) of it,
    2 at 0.1 .. 10 d_min, 3 at 1e-3 .. 3 km, 4 anywhere near, 5 a near-cusp
    (the speed 1e-6 .. 1e-1 of its typical value at a parameter t, the
    centre 1e-3 .. 3 km from that point), 6 the centre on the curve within
    1e-3 of an end of the parameter range; d_min from 1e-6 to 1 km."""
    n = rng.randint(3, 8)
    ctrl = [(rng.uniform(-10, 10), rng.uniform(-10, 10)) for _ in range(n)]
    d_min = 10 ** rng.uniform(-6, 0)
    t = rng.uniform(0.05, 0.95)
    if kind == 6:
        t = rng.uniform(0, 1e-3) if rng.random() < 0.5 else 1 - rng.uniform(0, 1e-3)

    def at(c, t):
        X = [float(v) for v in _power([p[0] for p in c])]
        Y = [float(v) for v in _power([p[1] for p in c])]
        return (sum(a * t ** i for i, a in enumerate(X)), sum(a * t ** i for i, a in enumerate(Y)),
                sum(a * i * t ** (i - 1) for i, a in enumerate(X) if i),
                sum(a * i * t ** (i - 1) for i, a in enumerate(Y) if i))
    if kind == 5:
        # subtract the velocity at t from the hodograph (control points
        # P_i - v i / (n - 1)), leaving a small one across it
        _, _, vx, vy = at(ctrl, t)
        eps = 10 ** rng.uniform(-6, -1) * math.hypot(vx, vy)
        nx, ny = -vy / math.hypot(vx, vy), vx / math.hypot(vx, vy)
        ctrl = [(p[0] - (vx - eps * nx) * i / (n - 1), p[1] - (vy - eps * ny) * i / (n - 1))
                for i, p in enumerate(ctrl)]
    px, py, vx, vy = at(ctrl, t)
    nv = math.hypot(vx, vy)
    nx, ny = (-vy / nv, vx / nv) if nv > 0 else (1.0, 0.0)
    h = [0.0, d_min * (1 + rng.uniform(-1e-3, 1e-3)), d_min * 10 ** rng.uniform(-1, 1),
         10 ** rng.uniform(-3, 0.5), None, 10 ** rng.uniform(-3, 0.5), 0.0][kind]
    centre = (px + nx * h, py + ny * h) if h is not None else (rng.uniform(-4, 4), rng.uniform(-4, 4))
    return ctrl, centre, rng.uniform(2, 10), d_min


def special_cases():
    """Cases chosen by hand: a cubic with a cusp (the speed ~1e-15 of its
    typical value at t = 0.4) 0.01 km from the centre; a cubic loop of
    1.5 m round the centre, d_min 0.5 m; a curve wholly inside the d_min
    circle; a degree-7 curve through the centre with d_min = 1e-6 km."""
    out = []
    rng = random.Random(3)
    ctrl = [(rng.uniform(-10, 10), rng.uniform(-10, 10)) for _ in range(4)]
    t = 0.4
    X = [float(v) for v in _power([p[0] for p in ctrl])]
    Y = [float(v) for v in _power([p[1] for p in ctrl])]
    vx = sum(c * i * t ** (i - 1) for i, c in enumerate(X) if i)
    vy = sum(c * i * t ** (i - 1) for i, c in enumerate(Y) if i)
    ctrl = [(p[0] - vx * i / 3, p[1] - vy * i / 3) for i, p in enumerate(ctrl)]
    X = [float(v) for v in _power([p[0] for p in ctrl])]
    Y = [float(v) for v in _power([p[1] for p in ctrl])]
    cusp = (sum(c * t ** i for i, c in enumerate(X)), sum(c * t ** i for i, c in enumerate(Y)))
    out.append((ctrl, (cusp[0] + 0.01, cusp[1]), 5.0, 1e-4))
    out.append(([(1.0, 2.999), (1.003, 3.002), (0.997, 3.002), (1.0, 2.999)], (1.0, 3.0007), 3.0, 5e-4))
    out.append(([(0.1, 0.2), (0.3, -0.1), (-0.2, 0.1)], (0.0, 0.0), 2.0, 1.0))
    ctrl = [(-9.0 + 2.5 * i, 3.0 * math.sin(i)) for i in range(8)]
    X = [float(v) for v in _power([p[0] for p in ctrl])]
    Y = [float(v) for v in _power([p[1] for p in ctrl])]
    out.append((ctrl, (sum(c * 0.3 ** i for i, c in enumerate(X)), sum(c * 0.3 ** i for i, c in enumerate(Y))),
                6.0, 1e-6))
    return out


def cases(seed, count, special=False):
    rng = random.Random(seed)
    out = []
    if special:
        for ctrl, centre, R, d_min in special_cases():
            out.append((ctrl, centre, R, d_min, truth(ctrl, centre, R, d_min)))
    k = 0
    while len(out) < count:
        ctrl, centre, R, d_min = random_case(rng, k % KINDS)
        k += 1
        e = truth(ctrl, centre, R, d_min)
        if e is not None and e > 0:
            out.append((ctrl, centre, R, d_min, e))
    return out


if __name__ == "__main__":
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 28
    for ctrl, centre, R, d_min, e in cases(seed, count, special=True):
        pts = [v for p in ctrl for v in p] + [0.0] * (16 - 2 * len(ctrl))
        print("    { %d, " % len(ctrl) + ", ".join(float.hex(v) for v in pts + [centre[0], centre[1], R, d_min])
              + ", " + mp.nstr(e, 17, min_fixed=1, max_fixed=0) + " },")
