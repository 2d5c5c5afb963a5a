"""phf.plan() end to end: the phf-plan/1 dict re-verified from its control
points alone (verify_plan.py), determinism, the CLI's identical document,
optimiser / budget / progress / warm start, infeasible and bad inputs; and
the verifier itself shown to catch broken plans."""
import copy
import json
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "bindings" / "python"))
import phf  # noqa: E402
from verify_plan import verify_plan  # noqa: E402

SCENARIOS = REPO / "examples" / "scenarios"
PHF_PLAN = Path(os.environ.get("PHF_BIN_DIR") or REPO / "build" / "bin") / "phf-plan"

pytestmark = pytest.mark.skipif(not phf.available("plan"),
                                reason="phf_plan (the planner) is not in this libphf yet")


def paper(n=1):
    return json.loads((SCENARIOS / ("paper-pose%d.json" % n)).read_text())


@pytest.fixture(scope="module")
def plan1():
    return phf.plan(SCENARIOS / "paper-pose1.json")


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_paper_poses_plan_ok_and_reverify(n, plan1):
    p = plan1 if n == 1 else phf.plan(paper(n))
    assert p["status"] == "ok", p.get("message")
    rep = verify_plan(p, paper(n))
    assert rep.ok, rep.failures
    assert rep.max_abs_curvature <= p["kappa_max"]
    assert rep.min_clearance >= paper(n)["formation"]["safety_radius"]
    assert p["scenario"] == "paper-pose%d" % n
    # JSON: no NaN anywhere, and numbers survive a round trip bit for bit
    text = json.dumps(p, allow_nan=False)
    assert json.loads(text) == p


def test_document_shape(plan1):
    p = plan1
    assert p["format"] == "phf-plan/1" and abs(p["kappa_max"] - 0.45) < 1e-12
    n_wp = len(p["waypoints"])
    assert len(p["segments"]) == n_wp - 1 and len(p["joints"]) == n_wp - 2
    assert all(len(w) == 4 for w in p["waypoints"])
    assert p["graph_path"][0] == paper()["start"][:2] and p["graph_path"][-1] == paper()["goal"][:2]
    conv = p["convergence"]
    assert len(conv["waypoints"]) == 50 and len(conv["ph"]) == 50
    assert all(b >= a for a, b in zip(conv["ph"], conv["ph"][1:]))            # best so far never drops
    assert abs(conv["ph"][-1] - p["cost"]["fitness"]) <= 1e-12 * p["cost"]["fitness"]
    w = paper()["planner"]["weights"]
    c = p["cost"]
    assert abs(c["fitness"] - 1 / (w["length"] * c["length"] + w["bending"] * c["bending"] + w["radar"] * c["radar"]
                                   + c["penalty"])) <= 1e-9 * c["fitness"]
    assert abs(c["bending"] - sum(s["bending_energy"] for s in p["segments"])) <= 1e-9 * max(1, c["bending"])
    assert [u["slot"] for u in p["uavs"]] == [0, 1, 2]
    assert [u["offset"] for u in p["uavs"]] == paper()["formation"]["slots"]
    t = np.array([row[0] for row in p["uavs"][0]["samples"]])
    assert np.allclose(np.diff(t)[:-1], 1.0)                                   # dt = 1 s
    assert abs(t[-1] - c["length"] * 1000 / paper()["formation"]["speed"]) < 1e-6


def test_deterministic_and_seeded(plan1):
    again = phf.plan(SCENARIOS / "paper-pose1.json")
    assert again == plan1
    other = phf.plan(SCENARIOS / "paper-pose1.json", seed=2)
    assert other["planner"]["seed"] == 2
    assert other["cost"]["fitness"] != plan1["cost"]["fitness"]
    assert verify_plan(other, paper()).ok


@pytest.mark.skipif(not PHF_PLAN.exists(), reason="the phf-plan CLI is not built")
def test_same_document_as_the_cli(plan1, tmp_path):
    out = tmp_path / "plan.json"
    r = subprocess.run([str(PHF_PLAN), str(SCENARIOS / "paper-pose1.json"), "-o", str(out), "--quiet"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(out.read_text()) == plan1
    p = phf.plan(SCENARIOS / "paper-pose2.json", seed=5, optimizer="hpsga", dt=2.5)
    r = subprocess.run([str(PHF_PLAN), str(SCENARIOS / "paper-pose2.json"), "-o", str(out), "--quiet", "--seed", "5",
                        "--optimizer", "hpsga", "--dt", "2.5"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(out.read_text()) == p


NLOPT_BUILT = os.environ.get("PHF_NLOPT_LIBRARY") or Path(
    os.environ.get("PHF_LIBRARY") or REPO / "build" / "lib" / "libphf.so").with_name("libphf_nlopt.so").exists()


# Built whenever pkg-config finds NLopt (plugins/nlopt/build.mk): then the
# test must run, not skip.
NLOPT_EXPECTED = NLOPT_BUILT or (shutil.which("pkg-config") is not None and subprocess.run(
    ["pkg-config", "--exists", "nlopt"]).returncode == 0)


@pytest.mark.skipif(not NLOPT_EXPECTED,
                    reason="NLopt is not installed, so the plugin is not built (apt-get install libnlopt-dev)")
def test_nlopt_plugin_is_loaded_and_plans_like_the_cli(tmp_path):
    """With the plugin built beside libphf, its optimisers are registered
    after the built-ins and plan through phf.plan exactly as through
    phf-plan --optimizer."""
    names = phf.optimizers()
    assert phf.PLUGIN_PATH is not None
    assert names[:4] == ["mhpsga", "hpsga", "mhpsga-div", "hpsga-div"]
    assert "nlopt:LN_SBPLX" in names and "mhpsga+LN_BOBYQA" in names
    p = phf.plan(SCENARIOS / "paper-pose3.json", optimizer="nlopt:LN_SBPLX", seed=3)
    assert p["planner"]["optimizer"] == "nlopt:LN_SBPLX"
    assert p["status"] == "ok" and verify_plan(p, paper(3)).ok
    if PHF_PLAN.exists():
        out = tmp_path / "plan.json"
        r = subprocess.run([str(PHF_PLAN), str(SCENARIOS / "paper-pose3.json"), "-o", str(out), "--quiet",
                            "--seed", "3", "--optimizer", "nlopt:LN_SBPLX"], capture_output=True, text=True,
                           timeout=120)
        assert r.returncode == 0, r.stderr
        assert json.loads(out.read_text()) == p


def test_optimizer_budget_progress():
    calls = []
    p = phf.plan(paper(), optimizer="hpsga", budget=600,
                 progress=lambda *a: calls.append(a) and False)
    assert p["planner"]["optimizer"] == "hpsga"
    assert p["evaluations"] <= 2 * 600
    assert {c[0] for c in calls} == {1, 2}
    evals = [c[2] for c in calls]              # cumulative over both stages
    assert evals == sorted(evals) and evals[-1] <= p["evaluations"]
    assert verify_plan(p, paper()).ok or p["status"] == "infeasible"
    stopped = phf.plan(paper(), progress=lambda stage, g, e, b: stage == 2 and g >= 3)
    assert stopped["stopped"] is True and len(stopped["convergence"]["ph"]) <= 4
    with pytest.raises(ZeroDivisionError):
        phf.plan(paper(), progress=lambda *a: 1 / 0)
    with pytest.raises(ValueError, match=r'optimizer: unknown optimiser "nope" \(available: mhpsga, hpsga'):
        phf.plan(paper(), optimizer="nope")
    doc = paper()
    doc["planner"]["optimizer"] = "nlopt:none"
    with pytest.raises(phf.ScenarioError, match="^planner.optimizer: unknown optimiser") as ei:
        phf.plan(doc)
    # A scenario error like every other (doc/PYTHON.md): .path, and the valid names.
    assert ei.value.path == "planner.optimizer"
    assert ei.value.reason.startswith('unknown optimiser "nlopt:none" (available: ')
    assert all(name in ei.value.reason for name in phf.optimizers())
    for bad in ({"seed": -1}, {"budget": 1.5}, {"dt": 0.0}, {"dt": float("nan")}):
        with pytest.raises(ValueError):
            phf.plan(paper(), **bad)


@pytest.mark.skipif(not PHF_PLAN.exists(), reason="the phf-plan CLI is not built")
def test_unknown_optimizer_is_reported_like_other_scenario_errors(tmp_path):
    """The CLI: exit 2, "phf-plan: FILE: planner.optimizer: ...", as for any
    scenario error; its text is the bindings' ScenarioError's."""
    doc = paper()
    doc["planner"]["optimizer"] = "nope"
    f = tmp_path / "s.json"
    f.write_text(json.dumps(doc))
    r = subprocess.run([str(PHF_PLAN), str(f), "-o", str(tmp_path / "out.json"), "--quiet"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and r.stdout == "" and not (tmp_path / "out.json").exists()
    with pytest.raises(phf.ScenarioError) as ei:
        phf.plan(doc)
    cli = r.stderr.strip()
    assert cli.startswith("phf-plan: %s: planner.optimizer: " % f), cli
    if phf.PLUGIN_PATH is not None or "nlopt:" not in cli:     # the same registry on both sides
        assert cli == "phf-plan: %s: %s" % (f, ei.value)
    else:
        assert cli.startswith("phf-plan: %s: %s" % (f, ei.value)[:-1])


def test_warm_start(plan1):
    p = phf.plan(paper(), warm_start=plan1, budget=300)
    assert p["status"] == "ok"
    assert verify_plan(p, paper()).ok


def test_infeasible_formation_and_blocked_start():
    slow = paper()
    slow["formation"]["speed"] = 70.0
    p = phf.plan(slow)
    assert p["status"] == "infeasible" and p["segments"] == []
    assert p["message"].startswith("formation cannot fly: speed 70 m/s is not strictly inside the speed band "
                                   "[80, 125] m/s of UAV 0 (speed_min)")
    assert all(u["samples"] == [] for u in p["uavs"])
    assert verify_plan(p, slow).ok
    blocked = paper()
    blocked["start"] = [32.0, 10.0, 0.0]           # inside obstacles[0]
    p = phf.plan(blocked)
    assert p["status"] == "infeasible"
    assert p["message"] == "start (32, 10) is inside obstacles[0] (obstacle)"
    with pytest.raises(ValueError, match="^start: "):
        bad = paper()
        bad["start"] = [1e9, 0, 0]
        phf.plan(bad)


def _lead_blocked():
    """Scenarios whose start's or goal's lead leg (one turning radius
    1/kappa_max straight along the heading) is blocked."""
    band = paper()                                  # kappa_max 0.0025 1/km: a 400 km lead leg
    band["formation"]["uav"] = {"speed_min": 99.9, "speed_max": 100.1, "turn_rate_max": 0.1}
    goal_side = paper()                             # heading west 1 km inside the east edge
    goal_side["goal"] = [134.0, 13.0, math.pi]
    ahead = paper()                                 # a small no-fly zone 1.5 km ahead of the start
    x, y, h = ahead["start"]
    cx, cy = x + 1.5 * math.cos(h), y + 1.5 * math.sin(h)
    ahead["obstacles"].append({"type": "no_fly", "box": [cx - 0.2, cy - 0.2, cx + 0.2, cy + 0.2]})
    return {"band": band, "goal_side": goal_side, "ahead": ahead}


def test_blocked_says_which_lead_what_and_where(tmp_path):
    cases = _lead_blocked()
    p = phf.plan(cases["band"])
    assert p["status"] == "infeasible" and p["segments"] == []
    assert p["message"].startswith("no path: the start's lead leg (turn radius 400.2 km at kappa_max 0.002499 "
                                   "1/km, set by UAV 1's speed_min; straight along the start heading) leaves the "
                                   "area: it ends 253.1 km outside, at (388.065, -126.876)"), p["message"]
    p = phf.plan(cases["goal_side"])
    assert p["message"].startswith("no path: the goal's lead leg (turn radius 2.222 km at kappa_max 0.45 1/km, "
                                   "set by UAV 1's speed_min; straight into the goal along its heading) leaves the "
                                   "area: it ends 1.222 km outside, at (136.222, 13)"), p["message"]
    p = phf.plan(cases["ahead"])
    assert re.match(r"no path: the start's lead leg \(turn radius 2\.222 km at kappa_max 0\.45 1/km, .*\) enters "
                    r"obstacles\[8\] \(no_fly\), 0\.\d+ km deep, near \(13\.\d+, 9\.\d+\) km$", p["message"]), \
        p["message"]
    if PHF_PLAN.exists():                           # the CLI says the same
        for name, doc in cases.items():
            scen, out = tmp_path / (name + ".json"), tmp_path / (name + ".plan.json")
            scen.write_text(json.dumps(doc))
            r = subprocess.run([str(PHF_PLAN), str(scen), "-o", str(out), "--quiet"], capture_output=True, text=True,
                               timeout=120)
            assert r.returncode == 1, r.stderr
            assert json.loads(out.read_text()) == phf.plan(doc), name


def test_refusals_name_the_input():
    # the bindings refuse a budget below one initial population before the core
    # does (the core names settings.max_evaluations: tests/test_plan_errors.c)
    with pytest.raises(ValueError) as e:
        phf.plan(paper(), budget=99)                # below the 5 x 20 initial population
    assert str(e.value).startswith("budget: must be at least populations x particles = 5 x 20 = 100")
    assert phf.plan(paper(), budget=100)["evaluations"] <= 2 * 100     # the least budget plans
    same = paper()
    same["goal"] = [same["start"][0], same["start"][1], 1.0]
    with pytest.raises(phf.DegenerateError) as e:
        phf.plan(same)
    assert e.value.input == "goal"
    assert str(e.value) == ("phf_plan: goal: at the start's position (12, 10): a plan joins two distinct points "
                            "(PHF_E_DEGENERATE)")


def test_warm_start_used_is_reported(plan1):
    assert plan1["warm_start_used"] is False
    assert phf.plan(paper(), warm_start=plan1, budget=300)["warm_start_used"] is True
    # One waypoint more than the path, none of them on its candidates' intervals: not used.
    wps = [[w[0] + 7.0, w[1] - 3.0, w[2], w[3]] for w in plan1["waypoints"]]
    with pytest.warns(RuntimeWarning, match="none of which fits"):
        p = phf.plan(paper(), warm_start=wps[:1] + wps, budget=300)
    assert p["warm_start_used"] is False
    assert p == phf.plan(paper(), budget=300)


# ---- the verifier catches broken plans ---------------------------------------------
def _broken(plan1, how):
    p = copy.deepcopy(plan1)
    s = paper()
    if how == "moved control point":
        p["segments"][1]["bezier"][2][0] += 0.05
    elif how == "gap":
        p["segments"][1]["bezier"][0][1] += 1e-3
    elif how == "kappa_max":
        p["kappa_max"] = 0.3
    elif how == "length":
        p["segments"][0]["length"] *= 1 + 1e-6
    elif how == "obstacle":
        s["formation"]["safety_radius"] = 0.6
        wp = p["segments"][1]["bezier"][3]
        s["obstacles"].append({"type": "no_fly", "box": [wp[0] - 0.1, wp[1] - 0.1, wp[0] + 0.1, wp[1] + 0.1]})
    elif how == "speed limit":
        s["formation"]["uav"] = [dict(s["formation"]["uav"]) for _ in range(3)]
        s["formation"]["uav"][1]["speed_max"] = 110.0
    elif how == "turn limit":
        s["formation"]["uav"] = {"speed_min": 80.0, "speed_max": 125.0, "turn_rate_max": 0.04}
    elif how == "sample":
        p["uavs"][2]["samples"][100][4] += 0.5
    elif how == "sample position":
        p["uavs"][0]["samples"][50][1] += 0.01
    elif how == "missing key":
        del p["evaluations"]
    return p, s


@pytest.mark.parametrize("how", ["moved control point", "gap", "kappa_max", "length", "obstacle", "speed limit",
                                 "turn limit", "sample", "sample position", "missing key"])
def test_verifier_catches(plan1, how):
    p, s = _broken(plan1, how)
    rep = verify_plan(p, s)
    assert not rep.ok, how


# ---- settings the trial found missing or unchecked ------------------------------------
TOOLS = os.environ.get("PHF_TEST_TOOLS")


def _core_run(pose, seed, uniform, optimizer=None):
    """The same plan by the core alone: tests/tools/phf_plan_run (the paper
    scenario compiled into C, no JSON, no Python)."""
    exe = Path(TOOLS or "") / "phf_plan_run"
    if not TOOLS or not exe.exists():
        pytest.skip("PHF_TEST_TOOLS/phf_plan_run not built (run `make test-python`)")
    args = [str(exe), str(pose), str(seed), str(int(uniform))] + ([optimizer] if optimizer else [])
    out = subprocess.run(args, capture_output=True, text=True, timeout=120, check=True).stdout
    kv = dict(line.split(" ", 1) for line in out.splitlines())
    assert kv["status"] == "PHF_OK"
    return float(kv["fitness"]), int(kv["evaluations"]), kv["feasible"] == "1"


@pytest.mark.parametrize("optimizer", ["mhpsga", "hpsga"])
def test_uniform_start_changes_the_run_and_is_the_cores(plan1, optimizer):
    """uniform_start (the paper's uniform initial populations, for the
    README's MHPSGA / HPSGA comparison): the run differs from the default
    one on paper pose 1 and is the core's own run with
    phf_plan_settings.uniform_start = 1, bit for bit; set as a plan()
    keyword or on the ScenarioSpec's settings."""
    default = plan1 if optimizer == "mhpsga" else phf.plan(paper(), optimizer=optimizer)
    uniform = phf.plan(paper(), optimizer=optimizer, uniform_start=True)
    assert (uniform["cost"]["fitness"], uniform["evaluations"]) != \
        (default["cost"]["fitness"], default["evaluations"])
    assert uniform["status"] == "ok" and verify_plan(uniform, paper()).ok
    spec = phf.read_scenario(paper())
    spec.settings.uniform_start = 1
    assert phf.plan(spec, optimizer=optimizer)["cost"] == uniform["cost"]
    assert phf.plan(paper(), optimizer=optimizer, uniform_start=False)["cost"] == default["cost"]
    fit, evals, ok = _core_run(1, 1, True, optimizer)
    assert (fit, evals, ok) == (uniform["cost"]["fitness"], uniform["evaluations"], True)
    fit, evals, ok = _core_run(1, 1, False, optimizer)
    assert (fit, evals) == (default["cost"]["fitness"], default["evaluations"])
    with pytest.raises(ValueError, match="uniform_start: must be True or False"):
        phf.plan(paper(), uniform_start="yes")


def test_budget_below_one_population_is_refused_by_name():
    with pytest.raises(ValueError) as ei:
        phf.plan(paper(), budget=5)
    assert str(ei.value).startswith("budget: must be at least populations x particles = 5 x 20 = 100 fitness "
                                    "evaluations per stage")
    assert "got 5" in str(ei.value)
    doc = paper()
    doc["planner"].update(populations=2, particles=3)
    with pytest.raises(ValueError, match=r"budget: must be at least populations x particles = 2 x 3 = 6 "):
        phf.plan(doc, budget=5)
    for bad in (0, -1, 1.5, True, "100"):
        with pytest.raises(ValueError, match="^budget: "):
            phf.plan(paper(), budget=bad)
    p = phf.plan(doc, budget=6)                 # the least budget runs
    assert p["evaluations"] <= 2 * 6 + 2 * 6


def test_warm_start_shape_is_checked(plan1):
    bad = [({"a": 1}, 'warm_start: expected a previous plan (a phf-plan/1 dict with "waypoints")'),
           ([[1, 2, 3, 4]], "warm_start: 2 .. 16 waypoints expected (start first, goal last), got 1"),
           ([[1, 2, 3], [1, 2, 3, 4]], "warm_start[0]: expected [x, y, heading, m]"),
           ([[1, 2, 3, 4], [1, 2, "x", 4]], "warm_start[1]: expected numbers"),
           ([[1, 2, 3, float("nan")], [1, 2, 3, 4]], "warm_start[0]: not finite"),
           ([[1, 2, 3, 0], [1, 2, 3, 4]], "warm_start[0]: the tangent modulus m (4th number) must be > 0"),
           ("abc", "warm_start: expected a list of"),
           ({"waypoints": 5}, "warm_start.waypoints: expected a list of"),
           ([[0, 0, 0, 1]] * 17, "warm_start: 2 .. 16 waypoints expected")]
    for ws, msg in bad:
        with pytest.raises(ValueError) as ei:
            phf.plan(paper(), warm_start=ws)
        assert str(ei.value).startswith(msg), (msg, str(ei.value))
    # a well-formed warm start of another path is not silently dropped
    with pytest.warns(RuntimeWarning, match="warm_start: 2 waypoints, none of which fits this scenario.s graph path of %d in order: "
                      "not used" % len(plan1["waypoints"])):
        phf.plan(paper(), warm_start=[[12, 10, 0, 5], [105, 13, 0, 5]], budget=300)
    # a plan's own waypoints, as a dict or a list, are used: no warning, and the run changes
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a = phf.plan(paper(), warm_start=plan1, budget=300)
        b = phf.plan(paper(), warm_start=plan1["waypoints"], budget=300)
    assert a["cost"] == b["cost"] != phf.plan(paper(), budget=300)["cost"]


def test_g2_warm_start_takes_the_legs_ends():
    """A G2 plan's waypoints are every junction (three pieces a leg); its
    leg_waypoints say which the optimiser placed: those warm-start a G2 run."""
    doc = paper()
    doc["planner"]["continuity"] = "G2"
    g2 = phf.plan(doc, budget=300)
    assert len(g2["leg_waypoints"]) < len(g2["waypoints"])
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        p = phf.plan(doc, warm_start=g2, budget=300)
    assert p["planner"]["continuity"] == "G2"


def test_kappa_max_takes_a_scenario_or_a_formation():
    doc = paper()
    k = phf.kappa_max(doc["formation"])
    assert abs(k - 0.45) < 1e-12
    assert phf.kappa_max(doc) == k
    assert phf.kappa_max(SCENARIOS / "paper-pose1.json") == k
    assert phf.kappa_max(str(SCENARIOS / "paper-pose1.json")) == k
    assert phf.kappa_max(phf.read_scenario(doc)) == k
    assert phf.kappa_max(doc, detail=True)[1]["slot"] == 1
    with pytest.raises(TypeError, match="expected a formation .* or a scenario .*, got list"):
        phf.kappa_max([1, 2])
    with pytest.raises(ValueError, match=r"^formation.safety_radius: missing \(required\)"):
        phf.kappa_max({"slots": [[0, 0]]})
    bad = paper()
    del bad["format"]
    with pytest.raises(ValueError, match=r"^format: missing \(required\)"):
        phf.kappa_max(bad)


# ---- every broken constraint of an infeasible plan ----------------------------------------
def _trial_infeasible():
    """The trial's case: paper pose 1 with turn_rate_max 0.01 rad/s; the
    message names the core's first find (the area), but the path also runs
    through obstacles[7], over kappa_max and over every UAV's turn rate."""
    doc = paper()
    doc["formation"]["uav"]["turn_rate_max"] = 0.01
    return doc


def test_infeasible_plan_lists_every_broken_constraint_at_its_worst():
    doc = _trial_infeasible()
    p = phf.plan(doc)
    assert p["status"] == "infeasible" and p["message"].startswith("area: ")
    v = {x["constraint"]: x for x in p["violations"]}
    assert list(v) == ["clearance", "area", "curvature", "turn_rate"]
    rep = verify_plan(p, doc)              # independent: dense samples, finite differences
    assert v["clearance"]["obstacles"] == sorted({int(m.split("obstacles[")[1].split("]")[0])
                                                  for m in rep.violations if "obstacles[" in m})
    assert 7 in v["clearance"]["obstacles"] and v["clearance"]["obstacle"] in v["clearance"]["obstacles"]
    assert v["clearance"]["value"] < 0 < v["clearance"]["by"]          # signed: inside obstacles[7]
    assert abs(v["area"]["value"] - rep.min_area_slack) < 1e-6 and v["area"]["value"] <= rep.min_area_slack
    assert abs(v["curvature"]["value"] - rep.max_abs_curvature) < 1e-6 * rep.max_abs_curvature
    assert v["curvature"]["value"] <= max(s["max_abs_curvature"] for s in p["segments"])
    assert v["curvature"]["limit"] == p["kappa_max"] == 0.08
    broken = [i for i, u in enumerate(rep.uavs) if u.turn_rate_max > 0.01]
    assert v["turn_rate"]["slots"] == broken == [0, 1, 2]
    worst = max(u.turn_rate_max for u in rep.uavs)          # finite differences: a little high at joints
    assert abs(v["turn_rate"]["value"] - worst) < 1e-3 * worst
    certified = max(u["max_abs_turn_rate"] for u in p["uavs"])
    assert v["turn_rate"]["value"] <= certified <= v["turn_rate"]["value"] * (1 + 2e-6)
    for x in p["violations"]:
        assert abs(x["by"] - abs(x["value"] - x["limit"])) < 1e-12 and x["by"] > 0
        assert 0 <= x["segment"] < len(p["segments"]) and 0 <= x["t"] <= 1
        assert x["message"].startswith(x["constraint"].replace("_", " "))
        assert ", segment %d at t = " % x["segment"] in x["message"]
        assert json.loads(json.dumps(x)) == x
    # the message's own constraint is there, at a value at least as bad
    assert v["area"]["by"] >= float(p["message"].split("(by ")[1].split(" km")[0]) - 1e-3


def test_feasible_plans_and_plans_without_a_path_have_no_violations(plan1):
    assert "violations" not in plan1
    slow = paper()
    slow["formation"]["speed"] = 70.0
    assert "violations" not in phf.plan(slow)


def test_a_speed_violation_names_every_uav():
    doc = paper()
    doc["formation"]["uav"] = [dict(doc["formation"]["uav"]) for _ in range(3)]
    doc["formation"]["uav"][1]["speed_max"] = 104.0     # kappa_max 0.102, which the path breaks
    doc["formation"]["uav"][2]["speed_max"] = 105.0
    doc["planner"].update(generations=5)
    p = phf.plan(doc)
    assert p["status"] == "infeasible" and p["message"].startswith("curvature: ")
    v = {x["constraint"]: x for x in p["violations"]}
    assert list(v) == ["clearance", "curvature", "speed_max"] and v["speed_max"]["slots"] == [1, 2]
    assert v["speed_max"]["message"].startswith("maximum speed of UAV 1: ")
    rep = verify_plan(p, doc)
    hi = [i for i, u in enumerate(p["uavs"]) if u["speed_range"][1] > doc["formation"]["uav"][i]["speed_max"]]
    assert v["speed_max"]["slots"] == hi and v["speed_max"]["slot"] in hi
    excess = {i: p["uavs"][i]["speed_range"][1] - doc["formation"]["uav"][i]["speed_max"] for i in hi}
    assert v["speed_max"]["slot"] == max(excess, key=excess.get)
    assert abs(v["speed_max"]["by"] - max(excess.values())) < 2e-6 * 110     # the range is certified to 1e-6
    assert abs(rep.uavs[v["speed_max"]["slot"]].speed_max - v["speed_max"]["value"]) < 2e-4 * 100
