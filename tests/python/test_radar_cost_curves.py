"""phf_radar_cost_bezier (and the map-level phf_map_radar_cost_bezier) on
fresh random Bezier curves of degree 2 .. 7 (another seed than
tests/test_geom.c's table) through the ctypes library, against
tests/tools/radar_truth.py: an independent method at higher precision
(split at the critical points of d^2 and |r'|^2 and at the circles'
crossings, graded towards the complex zeros, fixed Gauss-Legendre in long
double).  Curves through the centre, grazing and near the d_min circle,
near-cusps, closest approaches at an end; d_min from 1e-6 to 1 km.  At the
default 16 panels the relative error is within 1e-11 plus twice the
rounding of the integrand near the centre, 2.2e-16 max |p_i - c| / d_min."""
import ctypes
import sys
from pathlib import Path

import pytest

mp = pytest.importorskip("mpmath")
np = pytest.importorskip("numpy")
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bindings" / "python"))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
import phf  # noqa: E402
from phf import _lib as L  # noqa: E402
import radar_truth  # noqa: E402

pytestmark = [pytest.mark.skipif(not phf.available("geom"), reason="the loaded libphf has no geometry module"),
              pytest.mark.skipif(not radar_truth.HAVE_LONG_DOUBLE, reason="the truth needs an 80-bit long double")]

DEFAULT_PANELS = 16
CASES = radar_truth.cases(seed=7, count=30) if radar_truth.HAVE_LONG_DOUBLE else []


def _cost(ctrl, centre, R, d_min):
    cd = phf.LIB.cdll
    one, whole = cd.phf_radar_cost_bezier, cd.phf_map_radar_cost_bezier
    one.restype = whole.restype = ctypes.c_int
    one.argtypes = [ctypes.POINTER(L.Radar), ctypes.POINTER(L.Vec2), ctypes.c_int, L.real, ctypes.c_int,
                    ctypes.POINTER(L.real)]
    whole.argtypes = [ctypes.POINTER(L.ThreatMap), ctypes.POINTER(L.Vec2), ctypes.c_int, L.real, ctypes.c_int,
                      ctypes.POINTER(L.real)]
    pts = (L.Vec2 * len(ctrl))(*[L.Vec2(x, y) for x, y in ctrl])
    radar = L.Radar(L.Vec2(*centre), R)
    c, t = L.real(), L.real()
    assert one(ctypes.byref(radar), pts, len(ctrl), d_min, DEFAULT_PANELS, ctypes.byref(c)) == 0
    m = L.ThreatMap()
    m.area[:] = [-100.0, -100.0, 100.0, 100.0]
    m.n_radars = 1
    m.radar[0] = radar
    assert whole(ctypes.byref(m), pts, len(ctrl), d_min, 0, ctypes.byref(t)) == 0
    return c.value, t.value


@pytest.mark.parametrize("case", range(len(CASES)))
def test_radar_cost_of_curves_against_the_truth(case):
    ctrl, centre, R, d_min, truth = CASES[case]
    c, total = _cost(ctrl, centre, R, d_min)
    q = max(float(np.hypot(x - centre[0], y - centre[1])) for x, y in ctrl)
    tol = 1e-11 + 2 * 2.2e-16 * q / d_min
    for value in (c, total):
        assert abs(mp.mpf(value) - truth) <= tol * truth, (value, truth, float(abs(mp.mpf(value) - truth) / truth), tol)
