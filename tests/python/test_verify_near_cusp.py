"""phf_verify on adversarial near-cusps, against exact rational arithmetic.

The preimage w passes within eps (1e-2 .. 1e-6) of 0 inside the segment
(tests/tools/near_cusp_truth.py: w(t*) = eps e^(i theta), slots up to
0.05 km from the centre, v_f = 30 m/s), so the parametric speed sigma dips
by 1e4..1e12 and the polynomial coefficients' rounding (~1e-16 of the
largest) dwarfs the quantities there.  The truth is exact: Fractions over
the double inputs and the double t.  A verdict's "yes" must hold for the
exact polynomials: every limit below a value the UAV attains (1e-9, 1e-6
and 1e-3 relative) is refused, and the certified extrema enclose every
exact value.  Fresh cases (other members of the family than
tests/test_verify.c's table).  Before the a-priori rounding bound (the
1e-12 slack alone) many of these passed, even at 1e-3."""
import ctypes
import functools
import math
import sys
from fractions import Fraction as F
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bindings" / "python"))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
import phf  # noqa: E402
from phf import _lib as L  # noqa: E402
import near_cusp_truth as truth  # noqa: E402

pytestmark = pytest.mark.skipif(not phf.available("plan"), reason="phf_verify is not in this libphf yet")

CASES = truth.cases(stride=7, offset=2)
RELS = [1e-9, 1e-6, 1e-3]
SLACK = F(1, 10 ** 12)   # the verdicts' pointwise slack (phf_verify.h), counted against the test


def preimage(w):
    return (L.Vec2 * 3)(*[L.Vec2(x, y) for x, y in w])


def verify_uav(w, slot, vf, vmin, vmax, om_max):
    ck = L.Check()
    assert phf.LIB.fn("phf_verify_uav")(preimage(w), L.Vec2(*slot), vf, vmin, vmax, om_max, ctypes.byref(ck)) == 0
    return ck


def verify_curvature(w, kmax):
    ck = L.Check()
    assert phf.LIB.fn("phf_verify_curvature")(preimage(w), kmax, ctypes.byref(ck)) == 0
    return ck


@functools.lru_cache(maxsize=None)
def _extremes(key):
    w, slot, t_star, eps = key
    vals = [truth.exact(w, slot, truth.V_F, t) for t in truth.grid(t_star, eps)]
    return (max(v[1] for v in vals), min(v[1] for v in vals), max(abs(v[2]) for v in vals),
            max(abs(v[0]) for v in vals))


def extremes(w, slot, t_star, eps):
    """Exact (max speed^2, min speed^2, max |turn|, max |kappa|) over the grid."""
    return _extremes((tuple(w), tuple(slot), t_star, eps))


@pytest.mark.parametrize("w, slot, t_star, eps", CASES)
def test_limits_below_attained_values_are_refused(w, slot, t_star, eps):
    s2_max, s2_min, om, kappa = extremes(w, slot, t_star, eps)
    vf = truth.V_F
    for rel in RELS:
        lim = math.sqrt(s2_max) * (1 - rel)
        assert s2_max > F(lim) ** 2 * (1 + SLACK) ** 2          # broken, slack and all
        assert verify_uav(w, slot, vf, 0.0, lim, 1e30).ok == 0, ("speed_max", rel)
        lim = math.sqrt(s2_min) * (1 + rel)
        assert s2_min < F(lim) ** 2 * (1 - SLACK) ** 2
        assert verify_uav(w, slot, vf, lim, 1e30, 1e30).ok == 0, ("speed_min", rel)
        lim = float(om) * (1 - rel)
        assert om > F(lim) * (1 + SLACK)
        assert verify_uav(w, slot, vf, 0.0, 1e30, lim).ok == 0, ("turn rate", rel)
        lim = float(kappa) * (1 - rel)
        assert kappa > F(lim) * (1 + SLACK)
        assert verify_curvature(w, lim).ok == 0, ("kappa", rel)


@pytest.mark.parametrize("w, slot, t_star, eps", CASES)
def test_extrema_enclose_exact_values(w, slot, t_star, eps):
    s2_max, s2_min, om, _ = extremes(w, slot, t_star, eps)
    e = L.UavExtrema()
    assert phf.LIB.fn("phf_verify_uav_extrema")(preimage(w), L.Vec2(*slot), truth.V_F, 1e-6, ctypes.byref(e)) == 0
    assert F(e.speed_hi_cert) ** 2 >= s2_max
    assert F(e.speed_lo_cert) ** 2 <= s2_min
    assert F(e.turn_rate_cert) >= om
