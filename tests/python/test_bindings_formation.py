"""kappa_max and UAV kinematics through the bindings, against the paper's
Eq. 18 and the exact speed quadratics written here in Python."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bindings" / "python"))
import phf  # noqa: E402

PAPER = {"slots": [[0.5, 0.0], [-0.3, 0.4], [-0.3, -0.4]], "safety_radius": 0.6, "speed": 100.0,
         "uav": {"speed_min": 80.0, "speed_max": 125.0, "turn_rate_max": 0.1}}


def eq18(f):
    """The paper's Eq. 18 (reading of phf_formation.h), 1/km."""
    v = f["speed"]
    uav = f["uav"] if isinstance(f["uav"], list) else [f["uav"]] * len(f["slots"])
    k = min(1000.0 * u["turn_rate_max"] / u["speed_max"] for u in uav)
    for (x, y), u in zip(f["slots"], uav):
        if y != 0:
            c = min((u["speed_max"] / v) ** 2 - 1, 1 - (u["speed_min"] / v) ** 2)
            k = min(k, c / abs(2 * y))
    return k


def exact_bound(f):
    """Largest K with every UAV's exact speed v sqrt(Q) in its band for
    |kappa| <= K, and v K <= 1000 omega_max: first positive root of each
    quadratic (x^2+y^2) k^2 -/+ 2 y k + 1 - (V/v)^2 = 0."""
    v = f["speed"]
    uav = f["uav"] if isinstance(f["uav"], list) else [f["uav"]] * len(f["slots"])
    ks = [1000.0 * u["turn_rate_max"] / v for u in uav]
    for (x, y), u in zip(f["slots"], uav):
        a = x * x + y * y
        for sign in (1, -1):
            for vlim in (u["speed_min"], u["speed_max"]):
                roots = np.roots([a, -2 * y * sign, 1 - (vlim / v) ** 2]) if a > 0 else []
                pos = [r.real for r in np.atleast_1d(roots) if abs(r.imag) < 1e-12 and r.real > 0]
                if pos:
                    ks.append(min(pos))
    return min(ks)


def random_formation(rng):
    n = int(rng.integers(1, 6))
    slots = [[float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))] for _ in range(n)]
    r = max(math.hypot(*s) for s in slots) * 1.01 + 1e-3
    uav = [{"speed_min": float(rng.uniform(50, 90)), "speed_max": float(rng.uniform(110, 160)),
            "turn_rate_max": float(rng.uniform(0.05, 0.3))} for _ in range(n)]
    return {"slots": slots, "safety_radius": r, "speed": float(rng.uniform(95, 105)), "uav": uav}


def test_paper_formation():
    k, d = phf.kappa_max(PAPER, detail=True)
    assert abs(k - 0.45) < 1e-12
    assert d["slot"] == 1 and d["limit"] == "speed_min"
    assert abs(phf.kappa_max(PAPER, exact=True) - (0.8 - math.sqrt(0.28)) / 0.5) < 1e-12


@pytest.mark.parametrize("seed", range(20))
def test_random_formations_against_closed_forms(seed):
    f = random_formation(np.random.default_rng(seed))
    assert abs(phf.kappa_max(f) - eq18(f)) <= 1e-12 * eq18(f)
    assert abs(phf.kappa_max(f, exact=True) - exact_bound(f)) <= 1e-9 * exact_bound(f)


def test_exact_bound_is_tight():
    """At the exact bound one UAV is at a speed limit; beyond it one is outside."""
    f = random_formation(np.random.default_rng(99))
    k = phf.kappa_max(f, exact=True)
    fs = phf.formation(f)
    worst = []
    for kk in (k * (1 - 1e-6), k * (1 + 1e-3)):
        out = 0.0
        for sign in (1, -1):
            for i in range(fs.n_slots):
                st = phf.uav_state([fs.slot[i].x, fs.slot[i].y], f["speed"], [0, 0], 0.0, sign * kk)
                u = f["uav"][i]
                out = max(out, u["speed_min"] - st["speed"], st["speed"] - u["speed_max"],
                          abs(st["turn_rate"]) - u["turn_rate_max"])
        worst.append(out)
    assert worst[0] <= 1e-9 and worst[1] > 0


def test_uav_state_against_finite_differences():
    """Exact state of a slot on a circle of radius 1/kappa: position from the
    rigid-body formula, speed and turn rate by differencing positions."""
    v, kappa, slot = 100.0, 0.3, (0.5, 0.4)
    def pos(s):  # centre on a left circle starting at the origin heading +x
        th = kappa * s
        c = np.array([math.sin(th), 1 - math.cos(th)]) / kappa
        T, N = np.array([math.cos(th), math.sin(th)]), np.array([-math.sin(th), math.cos(th)])
        return c + slot[0] * T + slot[1] * N, c, th
    s0, h = 2.0, 1e-4
    p0, c0, th0 = pos(s0)
    st = phf.uav_state(slot, v, c0, th0, kappa)
    assert np.allclose(st["pos"], p0, atol=1e-12)
    dt = h * 1000.0 / v
    vel = (pos(s0 + h)[0] - pos(s0 - h)[0]) / (2 * dt)
    assert abs(st["speed"] - np.hypot(*vel) * 1000.0) < 1e-5
    assert abs(math.remainder(st["heading"] - math.atan2(vel[1], vel[0]), 2 * math.pi)) < 1e-8
    assert abs(st["turn_rate"] - v * kappa / 1000.0) < 1e-12        # steady turn
    approx = phf.uav_state(slot, v, c0, th0, kappa, exact=False)
    assert abs(approx["speed"] - v * (1 - kappa * slot[1])) < 1e-12


def test_infeasible_and_bad_formations():
    slow = dict(PAPER, speed=70.0)
    with pytest.raises(phf.InfeasibleError) as ei:
        phf.kappa_max(slow)
    assert ei.value.status == "PHF_E_INFEASIBLE" and ei.value.detail["limit"] == "speed_min"
    with pytest.raises(ValueError, match=r"formation.slots\[0\]: 0.5 km from the centre, outside safety_radius 0.45 km$"):
        phf.kappa_max(dict(PAPER, safety_radius=0.45))
    with pytest.raises(ValueError, match=r"formation.uav.speed_max: must be > speed_min"):
        phf.kappa_max(dict(PAPER, uav={"speed_min": 80.0, "speed_max": 80.0, "turn_rate_max": 0.1}))
    n = phf.CAPACITIES["PHF_MAX_SLOTS"] + 1
    with pytest.raises(ValueError, match=r"formation.slots: %d slots exceed this build's capacity PHF_MAX_SLOTS = %d"
                       % (n, n - 1)):
        phf.kappa_max(dict(PAPER, slots=[[0.01 * i, 0] for i in range(n)]))
    with pytest.raises(ValueError, match=r"formation.speed: not a finite number"):
        phf.kappa_max(dict(PAPER, speed=float("nan")))
    with pytest.raises(phf.NonFiniteError):
        phf.uav_state([0, 0.1], 100.0, [0, 0], 0.0, float("inf"))
    with pytest.raises(phf.BadArgError):
        phf.uav_state([0, 0.1], -1.0, [0, 0], 0.0, 0.1)
