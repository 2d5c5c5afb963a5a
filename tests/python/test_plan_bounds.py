"""The plan's certified per-UAV bounds (uavs[i].speed_range and
.max_abs_turn_rate, phf_verify_uav_extrema over every segment): they
enclose the plan's own samples at a fine dt, and they are tight: within
1e-5 of the extremes found by an independent dense evaluation of the
closed forms from the control points alone (numpy, no libphf).

Why not "within 1e-5 of the samples": with G1 joins the extremes sit at
the joints, where the turn rate jumps and then changes fast, so even
samples every 0.01 s undercount them by up to ~1.4 % (pose 4); a G2 piece
with a sharp turn-rate peak is undercounted by ~6e-5 (pose 4, UAV 2).
Those gaps are measured here and must stay positive (samples inside)."""
import ctypes
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "bindings" / "python"))
import phf  # noqa: E402
from verify_plan import bezier  # noqa: E402

SCENARIOS = REPO / "examples" / "scenarios"
PHF_PLAN = Path(os.environ.get("PHF_BIN_DIR") or REPO / "build" / "bin") / "phf-plan"
pytestmark = pytest.mark.skipif(not phf.available("plan"), reason="phf_plan is not in this libphf yet")


def scenario(n, continuity):
    sc = json.loads((SCENARIOS / ("paper-pose%d.json" % n)).read_text())
    sc.setdefault("planner", {})["continuity"] = continuity
    return sc


def closed_forms(ctrl, t, slot, v_f):
    """UAV speed (m/s) and turn rate (rad/s) at parameters t from the Bezier
    derivatives: kappa, dkappa/ds, then V_f sqrt((1 - kappa y)^2 + (kappa x)^2)
    and V_f / 1000 (kappa + x kappa_s / Q)."""
    d1, d2, d3 = (bezier(ctrl, t, k) for k in (1, 2, 3))
    sig = np.hypot(d1[:, 0], d1[:, 1])
    c12 = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    c13 = d1[:, 0] * d3[:, 1] - d1[:, 1] * d3[:, 0]
    dot = (d1 * d2).sum(axis=1)
    kappa = c12 / sig ** 3
    kappa_s = (c13 / sig ** 3 - 3 * c12 * dot / sig ** 5) / sig
    x, y = slot
    q = (1 - kappa * y) ** 2 + (kappa * x) ** 2
    return v_f * np.sqrt(q), v_f / 1000 * (kappa + x * kappa_s / q)


def dense_extremes(plan, slot, v_f):
    """min / max speed and max |turn rate| over every segment: a grid of
    20001 parameters (both ends included), refined around each extreme."""
    lo, hi, om = np.inf, 0.0, 0.0
    for seg in plan["segments"]:
        ctrl = seg["bezier"]
        t = np.linspace(0.0, 1.0, 20001)
        for pick in range(3):
            v, w = closed_forms(ctrl, t, slot, v_f)
            f = (-v, v, np.abs(w))[pick]
            i = int(np.argmax(f))
            tt = np.clip(np.linspace(t[i] - 1e-4, t[i] + 1e-4, 2001), 0.0, 1.0)
            v2, w2 = closed_forms(ctrl, tt, slot, v_f)
            if pick == 0:
                lo = min(lo, v.min(), v2.min())
            elif pick == 1:
                hi = max(hi, v.max(), v2.max())
            else:
                om = max(om, np.abs(w).max(), np.abs(w2).max())
    return lo, hi, om


@pytest.mark.parametrize("continuity", ["G1", "G2"])
@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_certified_bounds_enclose_samples_and_are_tight(n, continuity):
    sc = scenario(n, continuity)
    p = phf.plan(sc, dt=0.01)
    assert p["status"] == "ok", p.get("message")
    v_f = sc["formation"]["speed"]
    for u in p["uavs"]:
        lo, hi = u["speed_range"]
        om = u["max_abs_turn_rate"]
        s = np.array(u["samples"])
        assert lo <= s[:, 4].min() and s[:, 4].max() <= hi and np.abs(s[:, 5]).max() <= om, u["slot"]
        assert lo > 0 and om > 0
        d_lo, d_hi, d_om = dense_extremes(p, u["offset"], v_f)
        # enclosure of the dense values too, and within 1e-5 of them
        assert lo <= d_lo and d_hi <= hi and d_om <= om * (1 + 1e-12)
        assert (d_lo - lo) <= 1e-5 * d_lo and (hi - d_hi) <= 1e-5 * d_hi and (om - d_om) <= 1e-5 * d_om, \
            (u["slot"], lo, d_lo, hi, d_hi, om, d_om)


def test_bounds_also_in_infeasible_plans_with_a_path():
    """An infeasible plan with a path (3 samples per segment, 5 generations:
    pose 1 breaks the curvature bound) still carries the bounds, over its
    path; the CLI writes the same ones."""
    sc = scenario(1, "G1")
    sc["planner"]["samples_per_segment"], sc["planner"]["generations"] = 3, 5
    p = phf.plan(sc, dt=0.05)
    assert p["status"] == "infeasible" and len(p["segments"]) >= 2
    v_f = sc["formation"]["speed"]
    for u in p["uavs"]:
        lo, hi = u["speed_range"]
        s = np.array(u["samples"])
        assert lo <= s[:, 4].min() and s[:, 4].max() <= hi and np.abs(s[:, 5]).max() <= u["max_abs_turn_rate"]
        d_lo, d_hi, d_om = dense_extremes(p, u["offset"], v_f)
        assert abs(lo - d_lo) <= 1e-5 * d_lo and abs(hi - d_hi) <= 1e-5 * d_hi
        assert abs(u["max_abs_turn_rate"] - d_om) <= 1e-5 * d_om


@pytest.mark.skipif(not PHF_PLAN.exists(), reason="the phf-plan CLI is not built")
def test_cli_writes_the_same_document_for_an_infeasible_plan(tmp_path):
    sc = scenario(1, "G1")
    sc["planner"]["samples_per_segment"], sc["planner"]["generations"] = 3, 5
    src = tmp_path / "sc.json"
    src.write_text(json.dumps(sc))
    out = tmp_path / "plan.json"
    subprocess.run([str(PHF_PLAN), str(src), "-o", str(out), "--quiet", "--dt", "0.5"], capture_output=True,
                   timeout=120)
    cli = json.loads(out.read_text())
    p = phf.plan(sc, dt=0.5)
    assert cli["status"] == p["status"] == "infeasible" and cli["segments"] == p["segments"] != []
    assert [(u["speed_range"], u["max_abs_turn_rate"]) for u in cli["uavs"]] == \
        [(u["speed_range"], u["max_abs_turn_rate"]) for u in p["uavs"]]
    # the whole document, the message of a curvature break ("magnitude ...") included; the
    # bindings add only the list of every broken constraint (doc/PYTHON.md)
    assert p["message"].startswith("curvature: magnitude 0.452")
    assert [v["constraint"] for v in p.pop("violations")] == ["curvature"]
    assert cli == p


def test_no_bounds_without_a_path():
    blocked = scenario(1, "G1")
    blocked["start"] = [32.0, 10.0, 0.0]           # inside obstacles[0]
    p = phf.plan(blocked)
    assert p["status"] == "infeasible" and p["segments"] == []
    assert all("speed_range" not in u and "max_abs_turn_rate" not in u for u in p["uavs"])


def test_no_bounds_where_a_segment_cannot_be_bounded():
    """A line-abreast slot (x = 0) on a segment whose curvature crosses
    1/|y|: D has a double root, the turn rate is unbounded there, so the
    extrema do not converge (the upper end would be the 1e300 sentinel);
    the plan then leaves the keys out rather than write that number."""
    from types import SimpleNamespace
    from phf import _lib as L
    from phf import _plan
    w = (L.Vec2 * 3)(L.Vec2(4.0, 0.0), L.Vec2(-3.2, 0.8), L.Vec2(4.0, 0.0))
    f = SimpleNamespace(slot=[L.Vec2(0.0, -0.4)], speed=100.0)
    e = L.UavExtrema()
    assert phf.LIB.fn("phf_verify_uav_extrema")(w, f.slot[0], f.speed, _plan.EXTREMA_TOL, ctypes.byref(e)) == 0
    assert e.converged == 0 and e.turn_rate_cert >= 1e300
    r = SimpleNamespace(n_segments=1, segment=[SimpleNamespace(w=w)])
    assert _plan._uav_bounds(r, f, 0) is None
    # A bounded case, for contrast: the same slot on a gentle segment.  (Not
    # the same segment with a UAV ahead: sigma dips to 1/50 of its maximum
    # inside it, radius 75 m, and the certified turn-rate bound is only
    # within ~2e-4 of the attained maximum there, beyond the tolerance.)
    gentle = (L.Vec2 * 3)(L.Vec2(4.0, 0.0), L.Vec2(4.0, 0.3), L.Vec2(4.0, 0.0))
    assert _plan._uav_bounds(SimpleNamespace(n_segments=1, segment=[SimpleNamespace(w=gentle)]), f, 0) is not None
