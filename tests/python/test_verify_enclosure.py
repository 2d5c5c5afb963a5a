"""phf_verify's a-priori rounding bounds against exact polynomials: every
coefficient of the six polynomials the sign questions use (N, sigma^2; D,
sigma^4; the turn-rate lead, sigma^2 D) lies between the computed bounds
(src/phf_verify.c: enclose), for the exact Bernstein coefficients computed
here with Fractions from the double inputs (the same formulas,
independently: products sum C(m,i) C(n,j) / C(m+n,k) a_i b_j, degree
raising by k/(n+1), derivatives n (c[i+1] - c[i])).  Random segments,
planner-like ones and near-cusps (w within 1e-8..1 of 0 inside), random
slots.  Also that the bounds are not absurdly loose: the actual error uses
a visible part of them.  Drives the host tool
$PHF_TEST_TOOLS/phf_verify_enclosure."""
import math
import os
import random
import subprocess
from fractions import Fraction as F
from math import comb

import pytest

TOOLS = os.environ.get("PHF_TEST_TOOLS")
DUMP = os.path.join(TOOLS, "phf_verify_enclosure") if TOOLS else None

pytestmark = pytest.mark.skipif(
    DUMP is None or not os.access(DUMP, os.X_OK),
    reason="PHF_TEST_TOOLS/phf_verify_enclosure not built (run `make test-python`)")


def mul(a, b):
    m, n = len(a) - 1, len(b) - 1
    r = [F(0)] * (m + n + 1)
    for i in range(m + 1):
        for j in range(n + 1):
            r[i + j] += F(comb(m, i) * comb(n, j), comb(m + n, i + j)) * a[i] * b[j]
    return r


def raise_to(a, n):
    d = len(a) - 1
    while d < n:
        a = [a[0]] + [F(k, d + 1) * a[k - 1] + (1 - F(k, d + 1)) * a[k] for k in range(1, d + 1)] + [a[d]]
        d += 1
    return a


def lincomb(sa, a, sb, b):
    n = max(len(a), len(b)) - 1
    return [sa * x + sb * y for x, y in zip(raise_to(a, n), raise_to(b, n))]


def deriv(a):
    n = len(a) - 1
    return [n * (a[i + 1] - a[i]) for i in range(n)]


def exact_families(w, slot):
    """[(N, sigma^2), (D, sigma^4), (lead, sigma^2 D)] exactly (phf_verify.h)."""
    u, v = [F(p[0]) for p in w], [F(p[1]) for p in w]
    x, y = F(slot[0]), F(slot[1])
    sigma = lincomb(1, mul(u, u), 1, mul(v, v))
    n = lincomb(2, mul(u, deriv(v)), -2, mul(v, deriv(u)))
    s2 = mul(sigma, sigma)
    d = lincomb(1, mul(lincomb(1, s2, -y, n), lincomb(1, s2, -y, n)), 1, mul([x * c for c in n], [x * c for c in n]))
    t = lincomb(x, mul(deriv(n), sigma), -2 * x, mul(n, deriv(sigma)))
    lead = lincomb(1, mul(n, d), 1, mul(t, s2))
    return [(n, s2), (d, mul(s2, s2)), (lead, mul(s2, d))]


def enclosures(w, slot):
    args = [DUMP] + [repr(float(z)) for p in w for z in p] + [repr(float(slot[0])), repr(float(slot[1]))]
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    fams = []
    for line in out.splitlines():
        if line.startswith("family"):
            fams.append({})
        else:
            name, _, *cs = line.split()
            fams[-1][name] = [F(float.fromhex(c)) for c in cs]
    return fams


def segments(seed, count):
    rng = random.Random(seed)
    for k in range(count):
        kind = k % 3
        if kind == 0:      # anything
            w = [(rng.uniform(-5, 5), rng.uniform(-5, 5)) for _ in range(3)]
        elif kind == 1:    # planner-like: |r'| ~ 10..40 km
            w = [(rng.uniform(2.5, 5), rng.uniform(-1.5, 1.5)) for _ in range(3)]
        else:              # near-cusp: w(t*) = eps e^(i theta)
            a = (rng.uniform(-3, 3), rng.uniform(-3, 3))
            b = (rng.uniform(-3, 3), rng.uniform(-3, 3))
            ts, eps, th = rng.uniform(0.1, 0.9), 10 ** rng.uniform(-8, 0), rng.uniform(0, 2 * math.pi)
            c = 2 * ts * (1 - ts)
            w = [a, ((eps * math.cos(th) - a[0] * (1 - ts) ** 2 - b[0] * ts * ts) / c,
                     (eps * math.sin(th) - a[1] * (1 - ts) ** 2 - b[1] * ts * ts) / c), b]
        yield w, (rng.uniform(-1, 1), rng.uniform(-1, 1))


@pytest.mark.parametrize("seed", range(4))
def test_bounds_enclose_the_exact_coefficients(seed):
    used = 0.0
    for w, slot in segments(seed, 30):
        for (a, b), got in zip(exact_families(w, slot), enclosures(w, slot)):
            for side, exact in (("a", a), ("b", b)):
                lo, hi = got[side + "_lo"], got[side + "_hi"]
                assert len(lo) == len(hi) == len(exact)
                for k, c in enumerate(exact):
                    assert lo[k] <= c <= hi[k], (w, slot, side, k)
                    if hi[k] > lo[k]:
                        used = max(used, float(abs(2 * c - hi[k] - lo[k]) / (hi[k] - lo[k])))
    assert used > 1e-3   # the rounding is real and the bounds are within ~1000x of it
