"""examples/plots.py runs headless (Agg) and writes every figure as a PNG."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "bindings" / "python"))
import phf  # noqa: E402

pytest.importorskip("matplotlib")
pytestmark = pytest.mark.skipif(not phf.available("plan"), reason="phf_plan (the planner) is not in this libphf yet")


def test_plots_written(tmp_path):
    r = subprocess.run([sys.executable, str(REPO / "examples" / "plots.py"), str(tmp_path), "--poses", "1",
                        "--seeds", "1"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    for name in ("paths_all.png", "paths_pose1.png", "kinematics_pose1.png", "curvature.png", "convergence.png"):
        data = (tmp_path / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000, name
    assert "paper-pose1: ok" in r.stdout


PHF_PLAN = Path(os.environ.get("PHF_BIN_DIR") or REPO / "build" / "bin") / "phf-plan"
SCENARIO = REPO / "examples" / "scenarios" / "paper-pose1.json"


def _png(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000, path


def _plots(*args, cwd=None):
    return subprocess.run([sys.executable, str(REPO / "examples" / "plots.py"), *map(str, args)],
                          capture_output=True, text=True, timeout=300, cwd=cwd)


def test_plot_any_scenario_and_plan(tmp_path):
    """--scenario S --plan P -o out.png: a plan written by phf-plan (or by
    json.dump(phf.plan(...))) of any scenario; without --plan it is planned."""
    import json
    plan = tmp_path / "plan.json"
    if PHF_PLAN.exists():
        r = subprocess.run([str(PHF_PLAN), str(SCENARIO), "-o", str(plan), "--quiet"], capture_output=True,
                           timeout=120)
        assert r.returncode == 0
    else:
        plan.write_text(json.dumps(phf.plan(SCENARIO)))
    r = _plots("--scenario", SCENARIO, "--plan", plan, "-o", tmp_path / "paths.png",
               "--kinematics", tmp_path / "kin.png", "--curvature", tmp_path / "curv.png")
    assert r.returncode == 0, r.stderr
    for name in ("paths.png", "kin.png", "curv.png"):
        _png(tmp_path / name)
    assert "paper-pose1: ok" in r.stdout and "<= kappa_max 0.450" in r.stdout
    r = _plots("--scenario", SCENARIO, cwd=tmp_path)             # planned here, default output name
    assert r.returncode == 0, r.stderr
    _png(tmp_path / "paper-pose1_paths.png")
    bad = _plots("--scenario", SCENARIO, "--plan", SCENARIO, "-o", tmp_path / "x.png")
    assert bad.returncode != 0 and "not a phf-plan/1 document" in bad.stderr
    bad = _plots("-o", tmp_path / "x.png")
    assert bad.returncode != 0 and "go with --scenario" in bad.stderr


def test_the_title_says_what_holds(tmp_path):
    """The paths figure's title: "<=" only when max |kappa| <= kappa_max; an
    infeasible plan is marked and says why."""
    import json
    sys.path.insert(0, str(REPO / "examples"))
    import plots
    doc = json.loads(SCENARIO.read_text())
    ok = phf.plan(doc)
    title, bad = plots.paths_title(doc, ok)
    assert not bad and "<= kappa_max 0.450" in title and "INFEASIBLE" not in title
    doc["formation"]["uav"]["turn_rate_max"] = 0.01          # the trial's infeasible plan
    inf = phf.plan(doc)
    assert inf["status"] == "infeasible"
    title, bad = plots.paths_title(doc, inf)
    assert bad and title.startswith("INFEASIBLE") and "<=" not in title
    assert "max |kappa| 0.140 > kappa_max 0.080 1/km" in title
    assert inf["message"][:60] in title and "clearance, area, curvature, turn_rate" in title
    (tmp_path / "s.json").write_text(json.dumps(doc))
    r = _plots("--scenario", tmp_path / "s.json", "-o", tmp_path / "inf.png")
    assert r.returncode == 0, r.stderr
    _png(tmp_path / "inf.png")
    assert "infeasible" in r.stdout and "every broken constraint, at its worst:" in r.stdout
