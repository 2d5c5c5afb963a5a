"""The bending energy where the preimage w has nearly double zeros close to
the real axis, just outside or inside [0, 1], through the bindings,
against mpmath (tests/tools/energy_truth.py: 40 digits, the zeros' real
parts and a grading towards them as breakpoints, two rules agreeing to
1e-20).  Fresh cases (another seed than tests/test_ph.c's table): where
phf_ph5_bending_energy returns, its estimate covers the true error and
the value is within rtol; it may refuse (PHF_E_NO_CONVERGENCE) a pair that
double precision does not resolve."""
import sys
from pathlib import Path

import pytest

mp = pytest.importorskip("mpmath")
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bindings" / "python"))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
import phf  # noqa: E402
import energy_truth  # noqa: E402

pytestmark = pytest.mark.skipif(not phf.available("ph"), reason="phf_ph (PH curves) is not in this libphf yet")

CASES = energy_truth.cases(seed=7, count=6)


@pytest.mark.parametrize("w, E", CASES)
@pytest.mark.parametrize("rtol", [1e-5, 1e-10])
def test_energy_near_double_zeros(w, E, rtol):
    seg = phf.PH5.from_preimage([0.0, 0.0], [complex(w[0], w[1]), complex(w[2], w[3]), complex(w[4], w[5])])
    try:
        e, err = seg.bending_energy(rtol)
    except phf.NoConvergenceError:
        return
    floor = 1e-8 / seg.length
    actual = abs(mp.mpf(e) - E)
    assert actual <= err, (e, E, err)
    assert actual <= rtol * (E + floor)
