"""Tests of the phf-plan command-line tool (tools/phf-plan).

The binary is found in $PHF_BIN_DIR (set by `make test-python`) or in
build/bin of the repository.  Until the planner (include/phf/phf_plan.h)
has landed the tool cannot be built and every test here is skipped.

What is checked, against FORMATS.md (the phf-scenario/1 and phf-plan/1
contract) and against truth computed here, not against the tool's own
earlier output:
  * every kind of bad input exits 2, names the JSON path and leaves an
    existing output file untouched (no temporary file left behind);
  * --help / --version;
  * a plan of a paper scenario has every required key with its type, its
    segments join (same point, same tangent direction), its curves are
    Pythagorean-hodograph quintics whose length, curvature bound and
    bending energy match quadrature done here, its samples start and end
    at the formation's poses (rigid-body offset in closed form);
  * every number is written with 17 significant digits and re-reads to
    the same double.
"""
import copy
import json
import math
import os
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
BIN_DIR = Path(os.environ.get("PHF_BIN_DIR") or REPO / "build" / "bin")
PHF_PLAN = BIN_DIR / "phf-plan"
SCENARIOS = REPO / "examples" / "scenarios"
PLANNER_HEADER = REPO / "include" / "phf" / "phf_plan.h"

if not PHF_PLAN.exists() and not PLANNER_HEADER.exists():
    pytestmark = pytest.mark.skip(
        reason="phf_plan (include/phf/phf_plan.h) has not landed: phf-plan cannot be built yet")


@pytest.fixture(autouse=True)
def _binary_is_built():
    # Once the planner is there `make` builds the tool: its absence is a failure.
    if not PHF_PLAN.exists():
        pytest.fail(f"{PHF_PLAN} is missing: run `make` (or set PHF_BIN_DIR)")


PRE_EXISTING = "pre-existing content, must survive a failed run\n"


def run(*args, stdin=None, timeout=300, cwd=None):
    return subprocess.run([str(PHF_PLAN), *map(str, args)], input=stdin, capture_output=True,
                          text=True, timeout=timeout, cwd=cwd)


def paper(n=1):
    return json.loads((SCENARIOS / f"paper-pose{n}.json").read_text())


def capacities():
    out = run("--version").stdout
    return {k: int(v) for k, v in re.findall(r"(PHF_MAX_\w+)=(\d+)", out)}


# ---- Bad input ---------------------------------------------------------------

def set_path(doc, path, value):
    """doc[path] = value; path like 'formation.uav.speed_min' or 'obstacles[2].box'."""
    parts = re.findall(r"[^.\[\]]+|\[\d+\]", path)
    node = doc
    for p in parts[:-1]:
        node = node[int(p[1:-1])] if p.startswith("[") else node[p]
    last = parts[-1]
    if last.startswith("["):
        node[int(last[1:-1])] = value
    else:
        node[last] = value


def del_path(doc, path):
    parts = path.split(".")
    node = doc
    for p in parts[:-1]:
        node = node[p]
    del node[parts[-1]]


def mutated(fn):
    doc = paper(1)
    fn(doc)
    return json.dumps(doc)


def many_slots(doc, n):
    doc["formation"]["slots"] = [[0.1 * math.cos(k), 0.1 * math.sin(k)] for k in range(n)]


# (id, scenario text, substring of the error: the JSON path and the reason)
BAD_SCENARIOS = [
    ("unknown-top-key", lambda: mutated(lambda d: d.update(radar=[])),
     'radar: unknown key (did you mean "radars"?)'),
    ("unknown-nested-key", lambda: mutated(lambda d: d["formation"]["uav"].update(speedmin=1)),
     'formation.uav.speedmin: unknown key (did you mean "speed_min"?)'),
    ("unknown-planner-key", lambda: mutated(lambda d: d["planner"]["weights"].update(lenght=1)),
     "planner.weights.lenght: unknown key"),
    ("missing-area", lambda: mutated(lambda d: del_path(d, "area")), "area: missing"),
    ("missing-format", lambda: mutated(lambda d: del_path(d, "format")), "format: missing"),
    ("missing-speed", lambda: mutated(lambda d: del_path(d, "formation.speed")), "formation.speed: missing"),
    ("missing-turn-rate", lambda: mutated(lambda d: del_path(d, "formation.uav.turn_rate_max")),
     "formation.uav.turn_rate_max: missing"),
    ("missing-goal", lambda: mutated(lambda d: del_path(d, "goal")), "goal: missing"),
    ("wrong-format", lambda: mutated(lambda d: d.update(format="phf-scenario/2")), "format:"),
    ("area-string", lambda: mutated(lambda d: d.update(area="big")), "area: expected an array"),
    ("speed-string", lambda: mutated(lambda d: set_path(d, "formation.speed", "100")),
     "formation.speed: expected a number"),
    ("name-number", lambda: mutated(lambda d: d.update(name=3)), "name: expected a string"),
    ("start-short", lambda: mutated(lambda d: d.update(start=[1, 2])), "start: expected 3 numbers"),
    ("box-bool", lambda: mutated(lambda d: set_path(d, "obstacles[1].box[0]", True)),
     "obstacles[1].box[0]: expected a number"),
    ("top-level-array", lambda: "[1, 2]", "expected an object"),
    ("inf-safety-radius", lambda: mutated(lambda d: None).replace('"safety_radius": 0.6', '"safety_radius": 1e999'),
     "formation.safety_radius: not a finite number"),
    ("inf-box", lambda: mutated(lambda d: set_path(d, "obstacles[1].box[2]", 12345.5)).replace("12345.5", "-1e400"),
     "obstacles[1].box[2]: not a finite number"),
    ("negative-radar-radius", lambda: mutated(lambda d: set_path(d, "radars[2].radius", -1)),
     "radars[2].radius: must be > 0"),
    ("negative-safety-radius", lambda: mutated(lambda d: set_path(d, "formation.safety_radius", -0.6)),
     "formation.safety_radius: must be >= 0"),
    ("speed-min-zero", lambda: mutated(lambda d: set_path(d, "formation.uav.speed_min", 0)),
     "formation.uav.speed_min: must be > 0"),
    ("speed-max-below-min", lambda: mutated(lambda d: set_path(d, "formation.uav.speed_max", 70)),
     "formation.uav.speed_max: must be > speed_min"),
    ("per-uav-turn-rate", lambda: mutated(lambda d: set_path(
        d, "formation.uav", [dict(d["formation"]["uav"]), dict(d["formation"]["uav"], turn_rate_max=0),
                             dict(d["formation"]["uav"])])),
     "formation.uav[1].turn_rate_max: must be > 0"),
    ("uav-array-length", lambda: mutated(lambda d: set_path(
        d, "formation.uav", [dict(d["formation"]["uav"])] * 2)), "formation.uav: 2 entries for 3 slots"),
    ("inverted-box", lambda: mutated(lambda d: set_path(d, "obstacles[2].box", [47, 30, 40, 42])),
     "obstacles[2].box: xmin > xmax"),
    ("inverted-box-y", lambda: mutated(lambda d: set_path(d, "obstacles[0].box", [28, 16, 36, 4])),
     "obstacles[0].box: ymin > ymax"),
    ("inverted-area", lambda: mutated(lambda d: d.update(area=[135, -5, -5, 85])), "area: xmin >= xmax"),
    ("unknown-obstacle-type", lambda: mutated(lambda d: set_path(d, "obstacles[3].type", "wall")),
     "obstacles[3].type: unknown type"),
    ("start-outside", lambda: mutated(lambda d: set_path(d, "start", [-6, 10, 0])), "start:"),
    ("goal-outside", lambda: mutated(lambda d: set_path(d, "goal", [105, 86, 0])), "goal:"),
    ("slot-outside-radius", lambda: mutated(lambda d: set_path(d, "formation.slots[1]", [-0.5, 0.4])),
     "formation.slots[1]: "),
    ("slots-empty", lambda: mutated(lambda d: set_path(d, "formation.slots", [])), "formation.slots:"),
    ("slots-same", lambda: mutated(lambda d: set_path(d, "formation.slots[2]", [0.5, 0.0])),
     "formation.slots[2]: same position"),
    ("radar-center-short", lambda: mutated(lambda d: set_path(d, "radars[0].center", [1])),
     "radars[0].center: expected 2 numbers"),
    ("generations-fraction", lambda: mutated(lambda d: set_path(d, "planner.generations", 2.5)),
     "planner.generations: must be an integer"),
    ("weight-negative", lambda: mutated(lambda d: set_path(d, "planner.weights.radar", -0.1)),
     "planner.weights.radar: must be >= 0"),
    ("length-weight-zero", lambda: mutated(lambda d: set_path(d, "planner.weights.length", 0)),
     "planner.weights.length: must be > 0"),
    ("samples-per-segment-one", lambda: mutated(lambda d: set_path(d, "planner.samples_per_segment", 1)),
     "planner.samples_per_segment: must be >= 2"),
    ("continuity-unknown", lambda: mutated(lambda d: set_path(d, "planner.continuity", "G3")),
     "planner.continuity: unknown value"),
    ("seed-negative", lambda: mutated(lambda d: set_path(d, "planner.seed", -1)), "planner.seed: must be >= 0"),
    ("unknown-optimizer", lambda: mutated(lambda d: set_path(d, "planner.optimizer", "nope")),
     "scenario.json: planner.optimizer: unknown optimiser \"nope\" (available: mhpsga"),
    ("duplicate-key", lambda: mutated(lambda d: None).replace('"speed": 100.0', '"speed": 100.0, "speed": 90'),
     "formation.speed: duplicate key"),
    ("duplicate-top-key", lambda: mutated(lambda d: None).replace('"name": ', '"start": [1, 1, 0], "name": '),
     "start: duplicate key"),
    ("duplicate-in-array-element", lambda: mutated(lambda d: None).replace(
        '"type": "no_fly", "box": [48', '"type": "no_fly", "type": "obstacle", "box": [48'),
     "obstacles[1].type: duplicate key"),
    ("truncated", lambda: mutated(lambda d: None)[:200], "malformed JSON: unexpected end of input"),
    ("truncated-in-string", lambda: '{"format": "phf-scen', "malformed JSON"),
    ("malformed", lambda: mutated(lambda d: None).replace('"area": [', '"area": [,'), "malformed JSON at line"),
    ("trailing-garbage", lambda: mutated(lambda d: None) + " }", "malformed JSON"),
    ("trailing-comma", lambda: mutated(lambda d: None).replace('"format": "phf-scenario/1",',
                                                              '"format": "phf-scenario/1", "x": [1,],', 1),
     "malformed JSON at line 1, column 38: a trailing comma before ']'"),
    ("empty", lambda: "", "malformed JSON"),
    ("leading-zero", lambda: mutated(lambda d: None).replace('"safety_radius": 0.6', '"safety_radius": 00.6'),
     "malformed JSON: invalid number at line"),
    ("bare-point", lambda: mutated(lambda d: None).replace('"speed": 100.0', '"speed": 100.'),
     "malformed JSON: invalid number"),
    ("minus-point", lambda: mutated(lambda d: None).replace('"safety_radius": 0.6', '"safety_radius": -.6'),
     "malformed JSON"),
    ("nul-byte", lambda: mutated(lambda d: None).replace('"name"', '"na\x00me"'), "malformed JSON: NUL byte"),
]


def capacity_cases():
    """Scenarios one entry beyond the build's capacities (read from --version)."""
    cap = capacities()
    n_obs, n_rad, n_slots = cap["PHF_MAX_OBSTACLES"] + 1, cap["PHF_MAX_RADARS"] + 1, cap["PHF_MAX_SLOTS"] + 1

    def obstacles(d):
        d["obstacles"] = [{"type": "obstacle", "box": [1.0 + k, 80, 1.5 + k, 81]} for k in range(n_obs)]

    def radars(d):
        d["radars"] = [{"center": [1.0 + k, 80], "radius": 0.5} for k in range(n_rad)]

    return [
        ("too-many-obstacles", mutated(obstacles), "obstacles: %d entries exceed" % n_obs),
        ("too-many-radars", mutated(radars), "radars: %d entries exceed" % n_rad),
        ("too-many-slots", mutated(lambda d: many_slots(d, n_slots)), "formation.slots: %d slots exceed" % n_slots),
        ("too-many-populations", mutated(lambda d: set_path(d, "planner.populations", cap["PHF_MAX_POPULATIONS"] + 1)),
         "planner.populations: %d exceeds" % (cap["PHF_MAX_POPULATIONS"] + 1)),
    ]


def assert_rejected(tmp_path, text, expect, extra=()):
    scen = tmp_path / "scenario.json"
    scen.write_bytes(text.encode("utf-8", "surrogatepass") if isinstance(text, str) else text)
    plan, svg = tmp_path / "plan.json", tmp_path / "plan.svg"
    plan.write_text(PRE_EXISTING)
    svg.write_text(PRE_EXISTING)
    before = sorted(p.name for p in tmp_path.iterdir())
    p = run(scen, "-o", plan, "--svg", svg, *extra)
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert expect in p.stderr, p.stderr
    assert p.stdout == ""
    assert plan.read_text() == PRE_EXISTING and svg.read_text() == PRE_EXISTING
    assert sorted(p.name for p in tmp_path.iterdir()) == before, "a temporary file was left behind"
    return p.stderr


@pytest.mark.parametrize("text,expect", [c[1:] for c in BAD_SCENARIOS], ids=[c[0] for c in BAD_SCENARIOS])
def test_bad_scenario_is_rejected(tmp_path, text, expect):
    assert_rejected(tmp_path, text(), expect)


def test_capacities_are_enforced(tmp_path):
    for name, text, expect in capacity_cases():
        sub = tmp_path / name
        sub.mkdir()
        assert_rejected(sub, text, expect)
        assert "capacity" in expect or "exceed" in expect


def test_every_json_number_spelling_is_accepted(tmp_path):
    text = mutated(lambda d: d["planner"].update(generations=1, populations=1, particles=2))
    text = text.replace('"safety_radius": 0.6', '"safety_radius": 6E-1').replace('"speed": 100.0', '"speed": 1e+2')
    text = text.replace('"turn_rate_max": 0.1', '"turn_rate_max": 0.1e0')
    scen = tmp_path / "s.json"
    scen.write_text(text)
    p = run(scen, "-q", "-o", tmp_path / "plan.json")
    assert p.returncode in (0, 1), p.stderr


def test_capacity_itself_is_accepted_by_the_reader(tmp_path):
    # Exactly PHF_MAX_SLOTS slots is not an error of the reader (the same
    # scenario with one more is): guards against an off-by-one.
    cap = capacities()
    doc = paper(1)
    many_slots(doc, cap["PHF_MAX_SLOTS"])
    doc["planner"].update(populations=1, particles=2, generations=1)
    scen = tmp_path / "s.json"
    scen.write_text(json.dumps(doc))
    p = run(scen, "-q", "-o", tmp_path / "plan.json")
    assert p.returncode in (0, 1), p.stderr


def test_unknown_optimizer_option_lists_the_registry(tmp_path):
    err = assert_rejected(tmp_path, json.dumps(paper(1)), '--optimizer: unknown optimiser "nope"',
                          extra=("--optimizer", "nope"))
    for name in ("mhpsga", "hpsga"):
        assert name in err


@pytest.mark.parametrize("args,expect", [
    (("--dt", "-1"), "--dt"), (("--dt", "nan"), "--dt"), (("--dt", "0"), "--dt"),
    (("--seed", "abc"), "--seed"), (("--seed", "-3"), "--seed"), (("--bogus",), "unknown option --bogus"),
    (("--seed",), "--seed: needs a value"),
], ids=["dt-negative", "dt-nan", "dt-zero", "seed-word", "seed-negative", "unknown-option", "seed-no-value"])
def test_bad_command_line_is_rejected(tmp_path, args, expect):
    assert_rejected(tmp_path, json.dumps(paper(1)), expect, extra=args)


@pytest.mark.parametrize("args,expect", [
    (("-o", "-q"), '-o: "-q" looks like an option'),
    (("--output", "--quiet"), '--output: "--quiet" looks like an option'),
    (("--svg", "-q"), '--svg: "-q" looks like an option'),
    (("--svg", "-o", "x.svg"), '--svg: "-o" looks like an option'),
    (("--optimizer", "-q"), '--optimizer: "-q" looks like an option'),
    (("--optimizer", "-"), '--optimizer: "-" looks like an option'),
    (("--seed", "-q"), '--seed: "-q" is not an integer'),
    (("--dt", "--quiet"), '--dt: "--quiet" is not a number'),
], ids=["o", "output", "svg", "svg-then-o", "optimizer", "optimizer-dash", "seed", "dt"])
def test_option_is_not_taken_as_the_previous_options_value(tmp_path, args, expect):
    """`-o -q` is a forgotten value: refused (exit 2, as --help documents),
    the option named, no file called -q created, the plan not written."""
    assert_rejected(tmp_path, json.dumps(paper(1)), expect, extra=args)
    scen = tmp_path / "scenario.json"
    p = run(scen, *args, cwd=tmp_path)
    assert p.returncode == 2 and expect in p.stderr and p.stdout == ""
    assert not (tmp_path / "-q").exists() and not (tmp_path / "--quiet").exists()
    assert "see --help" in p.stderr or "is not" in p.stderr


def quick_scenario(tmp_path):
    doc = paper(1)
    doc["planner"].update(generations=2, populations=1, particles=2)
    scen = tmp_path / "s.json"
    scen.write_text(json.dumps(doc))
    return scen


def test_a_file_whose_name_starts_with_a_dash(tmp_path):
    scen = quick_scenario(tmp_path)
    p = run(scen, "-q", "-o", "./-q", "--svg", "./-s.svg", cwd=tmp_path)
    assert p.returncode in (0, 1), p.stderr
    assert json.loads((tmp_path / "-q").read_text())["format"] == "phf-plan/1"
    ET.parse(tmp_path / "-s.svg")


def test_svg_to_standard_output(tmp_path):
    scen, plan = quick_scenario(tmp_path), tmp_path / "plan.json"
    p = run(scen, "-q", "-o", plan, "--svg", "-")
    assert p.returncode in (0, 1), p.stderr
    assert ET.fromstring(p.stdout).tag == "{http://www.w3.org/2000/svg}svg"
    assert json.loads(plan.read_text())["format"] == "phf-plan/1"
    for extra in ((), ("-o", "-")):       # the plan is on stdout already: exit 2
        p = run(scen, "-q", "--svg", "-", *extra, cwd=tmp_path)
        assert p.returncode == 2 and "--svg -: the plan already goes to standard output" in p.stderr
        assert p.stdout == "" and not (tmp_path / "-").exists()


def test_closed_standard_output_leaves_no_temporary(tmp_path):
    """`phf-plan s.json --svg x.svg | head -c 1`: SIGPIPE on the plan's
    write must not leave the SVG's temporary behind."""
    scen = quick_scenario(tmp_path)
    proc = subprocess.Popen([str(PHF_PLAN), str(scen), "-q", "--svg", str(tmp_path / "x.svg")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()                    # before the plan is written
    proc.wait(timeout=120)
    proc.stderr.close()
    assert proc.returncode != 0
    assert sorted(q.name for q in tmp_path.iterdir()) == ["s.json"]


def test_same_file_for_plan_and_svg_is_rejected(tmp_path):
    assert_rejected(tmp_path, json.dumps(paper(1)), "same file", extra=("--svg", tmp_path / "plan.json"))


def test_unwritable_output_directory(tmp_path):
    scen = tmp_path / "s.json"
    scen.write_text(json.dumps(paper(1)))
    p = run(scen, "-q", "-o", tmp_path / "no" / "such" / "dir" / "plan.json")
    assert p.returncode == 3 and "cannot create" in p.stderr
    assert sorted(q.name for q in tmp_path.iterdir()) == ["s.json"]


def test_scenario_from_stdin(tmp_path):
    doc = paper(1)
    doc["planner"].update(generations=2, populations=1, particles=2)
    p = run("-", "-q", stdin=json.dumps(doc))
    assert p.returncode in (0, 1), p.stderr
    assert json.loads(p.stdout)["scenario"] == "paper-pose1"


def test_missing_scenario_file(tmp_path):
    plan = tmp_path / "plan.json"
    p = run(tmp_path / "nope.json", "-o", plan)
    assert p.returncode == 2 and "nope.json" in p.stderr
    assert not plan.exists()


# ---- --help, --version --------------------------------------------------------

def test_help():
    p = run("--help")
    assert p.returncode == 0
    for opt in ("-o", "--svg", "--seed", "--optimizer", "--dt", "--quiet", "--help", "--version"):
        assert opt in p.stdout
    assert p.stdout.startswith("usage: phf-plan")


def test_version_matches_the_header():
    header = (REPO / "include" / "phf" / "phf_status.h").read_text()
    version = re.search(r'#define PHF_VERSION_STRING "([^"]+)"', header).group(1)
    p = run("--version")
    assert p.returncode == 0
    assert p.stdout.startswith("phf-plan " + version)
    assert "libphf " + version in p.stdout


# ---- Plans -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def pose1(tmp_path_factory):
    """paper-pose1 planned once with the paper's settings, as the README's quick start does."""
    d = tmp_path_factory.mktemp("pose1")
    plan, svg = d / "plan.json", d / "plan.svg"
    p = run(SCENARIOS / "paper-pose1.json", "-o", plan, "--svg", svg)
    assert p.returncode in (0, 1), p.stderr
    return {"proc": p, "dir": d, "text": plan.read_text(), "plan": json.loads(plan.read_text()),
            "svg": svg, "scenario": paper(1)}


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def num_list(x, n=None):
    return isinstance(x, list) and (n is None or len(x) == n) and all(is_num(v) for v in x)


def angle_diff(a, b):
    return abs(math.remainder(a - b, 2 * math.pi))


def test_plan_has_every_required_key_with_its_type(pose1):
    plan, sc = pose1["plan"], pose1["scenario"]
    assert plan["format"] == "phf-plan/1"
    assert plan["scenario"] == sc["name"]
    assert plan["status"] in ("ok", "infeasible")
    assert pose1["proc"].returncode == (0 if plan["status"] == "ok" else 1)
    if plan["status"] == "infeasible":
        assert isinstance(plan["message"], str) and plan["message"]
    assert is_num(plan["kappa_max"]) and plan["kappa_max"] > 0
    # The paper's formation: Eq. 18 gives 0.45 1/km (V_min of slot 1, see phf_formation.h).
    assert plan["kappa_max"] == pytest.approx(0.45, rel=1e-12)
    assert all(num_list(p, 2) for p in plan["graph_path"]) and len(plan["graph_path"]) >= 2
    assert all(num_list(w, 4) for w in plan["waypoints"]) and len(plan["waypoints"]) >= 2
    assert len(plan["segments"]) == len(plan["waypoints"]) - 1
    for s in plan["segments"]:
        assert len(s["bezier"]) == 6 and all(num_list(p, 2) for p in s["bezier"])
        for k in ("length", "max_abs_curvature", "bending_energy"):
            assert is_num(s[k]) and s[k] >= 0
    assert set(plan["cost"]) >= {"length", "bending", "radar", "penalty", "fitness"}
    assert all(is_num(v) for v in plan["cost"].values())
    gens = sc["planner"]["generations"]
    for stage in ("waypoints", "ph"):
        assert num_list(plan["convergence"][stage]) and len(plan["convergence"][stage]) == gens
        # Best-so-far of a maximisation never decreases.
        c = plan["convergence"][stage]
        assert all(b >= a for a, b in zip(c, c[1:]))
    pops, parts = sc["planner"]["populations"], sc["planner"]["particles"]
    assert isinstance(plan["evaluations"], int) and plan["evaluations"] >= 2 * pops * parts
    slots = sc["formation"]["slots"]
    assert [u["slot"] for u in plan["uavs"]] == list(range(len(slots)))
    assert [u["offset"] for u in plan["uavs"]] == slots
    for u in plan["uavs"]:
        assert len(u["samples"]) >= 2 and all(num_list(s, 6) for s in u["samples"])
    joints = plan.get("joints")
    if joints is not None:
        assert len(joints) == len(plan["waypoints"]) - 2
        for j in joints:
            assert is_num(j["curvature_jump"])
            assert num_list(j["heading_jumps"], len(slots)) and num_list(j["speed_jumps"], len(slots))


def test_path_starts_and_ends_at_the_poses(pose1):
    plan, sc = pose1["plan"], pose1["scenario"]
    for key, first in (("start", 0), ("goal", -1)):
        x, y, h = sc[key]
        assert plan["graph_path"][first] == [x, y]
        wx, wy, wh, wm = plan["waypoints"][first]
        assert (wx, wy) == (x, y) and angle_diff(wh, h) < 1e-12 and wm > 0
    seg = plan["segments"]
    assert seg[0]["bezier"][0] == pytest.approx(sc["start"][:2], abs=1e-9)
    assert seg[-1]["bezier"][5] == pytest.approx(sc["goal"][:2], abs=1e-9)


def test_segments_join_with_the_same_tangent_direction(pose1):
    plan = pose1["plan"]
    seg, wps = plan["segments"], plan["waypoints"]
    for k, s in enumerate(seg):
        p = np.array(s["bezier"])
        # r'(0) = 5 (p1 - p0), r'(1) = 5 (p5 - p4): their direction is the
        # waypoint's heading and their length its tangent modulus m.
        for end, d in ((0, p[1] - p[0]), (1, p[5] - p[4])):
            x, y, h, m = wps[k + end]
            assert p[5 * end] == pytest.approx([x, y], abs=1e-9)
            assert angle_diff(math.atan2(d[1], d[0]), h) < 1e-9
            assert 5 * np.hypot(*d) == pytest.approx(m, rel=1e-9)
    for a, b in zip(seg, seg[1:]):
        pa, pb = np.array(a["bezier"]), np.array(b["bezier"])
        assert pa[5] == pytest.approx(pb[0], abs=1e-9)
        ta, tb = pa[5] - pa[4], pb[1] - pb[0]
        assert abs(ta[0] * tb[1] - ta[1] * tb[0]) <= 1e-9 * np.hypot(*ta) * np.hypot(*tb)
        assert np.dot(ta, tb) > 0


def bernstein(n, t):
    """Bernstein basis of degree n at the parameters t: shape (len(t), n + 1)."""
    t = np.asarray(t, dtype=float)[:, None]
    i = np.arange(n + 1)[None, :]
    return np.array([math.comb(n, k) for k in range(n + 1)])[None, :] * t ** i * (1 - t) ** (n - i)


def bezier_derivs(p, t):
    """r'(t) and r''(t) (shape (len(t), 2)) of the quintic Bezier curve p (6 x 2)."""
    d1 = 5 * np.diff(p, axis=0)
    d2 = 4 * np.diff(d1, axis=0)
    return bernstein(4, t) @ d1, bernstein(3, t) @ d2


def curvature(d1, d2):
    return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.hypot(d1[:, 0], d1[:, 1]) ** 3


def test_segments_are_ph_curves_with_the_reported_measures(pose1):
    plan = pose1["plan"]
    xg, wg = np.polynomial.legendre.leggauss(40)
    for s in plan["segments"]:
        p = np.array(s["bezier"], dtype=float)
        # Pythagorean hodograph: |r'(t)| is a polynomial of degree 4, so a
        # quartic through 5 samples reproduces it everywhere.
        t5 = np.linspace(0, 1, 5)
        d1, _ = bezier_derivs(p, t5)
        quartic = np.polyfit(t5, np.hypot(d1[:, 0], d1[:, 1]), 4)
        tt = np.linspace(0, 1, 101)
        d1, _ = bezier_derivs(p, tt)
        sigma = np.hypot(d1[:, 0], d1[:, 1])
        assert np.max(np.abs(np.polyval(quartic, tt) - sigma)) <= 1e-9 * np.max(sigma)
        # Length and bending energy by Gauss-Legendre on [0, 1].
        tq = 0.5 * (xg + 1)
        d1, d2 = bezier_derivs(p, tq)
        sq = np.hypot(d1[:, 0], d1[:, 1])
        kq = curvature(d1, d2)
        assert s["length"] == pytest.approx(0.5 * np.sum(wg * sq), rel=1e-9)
        assert s["bending_energy"] == pytest.approx(0.5 * np.sum(wg * kq ** 2 * sq), rel=1e-6, abs=1e-12)
        # The certified curvature bound is above every sampled |kappa| and not far above the max.
        kk = np.abs(curvature(*bezier_derivs(p, np.linspace(0, 1, 4001))))
        assert kk.max() <= s["max_abs_curvature"] * (1 + 1e-9) + 1e-12
        assert s["max_abs_curvature"] <= kk.max() * 1.01 + 1e-9
        if plan["status"] == "ok":
            assert s["max_abs_curvature"] <= plan["kappa_max"] * (1 + 1e-9)
    assert plan["cost"]["length"] == pytest.approx(sum(s["length"] for s in plan["segments"]), rel=1e-12)


def test_samples_follow_the_rigid_formation(pose1):
    plan, sc = pose1["plan"], pose1["scenario"]
    vf = sc["formation"]["speed"]
    total_t = 1000 * plan["cost"]["length"] / vf
    for u in plan["uavs"]:
        s = np.array(u["samples"])
        t = s[:, 0]
        assert t[0] == 0
        assert np.allclose(np.diff(t[:-1]), 1.0, atol=1e-9)           # every dt = 1 s ...
        assert 0 < t[-1] - t[-2] <= 1.0 + 1e-9                         # ... the last step shorter
        assert t[-1] == pytest.approx(total_t, rel=1e-9)
        dx, dy = u["offset"]
        for row, key in ((s[0], "start"), (s[-1], "goal")):
            x, y, h = sc[key]
            # Position c + x T + y N of the slot (formation frame x forward, y left).
            ex = x + dx * math.cos(h) - dy * math.sin(h)
            ey = y + dx * math.sin(h) + dy * math.cos(h)
            assert row[1:3] == pytest.approx([ex, ey], abs=1e-9)
        lim = sc["formation"]["uav"]
        if plan["status"] == "ok":
            assert np.all(s[:, 4] >= lim["speed_min"] * (1 - 1e-9))
            assert np.all(s[:, 4] <= lim["speed_max"] * (1 + 1e-9))
            assert np.all(np.abs(s[:, 5]) <= lim["turn_rate_max"] * (1 + 1e-9))


JSON_STRING = re.compile(r'"(?:[^"\\]|\\.)*"')
JSON_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def test_numbers_have_17_significant_digits(pose1):
    text = JSON_STRING.sub('""', pose1["text"])       # numbers only, not digits inside strings
    tokens = JSON_NUMBER.findall(text)
    assert len(tokens) > 100
    for tok in tokens:
        # %.17g of the double the token reads back as is the token itself.
        assert "%.17g" % float(tok) == tok, tok


def test_17_digits_round_trip_through_the_tool(tmp_path):
    doc = paper(1)
    # Coordinates whose shortest repr needs all 17 digits.
    doc["start"] = [12.345678901234567, 0.1 + 0.2 + 9.7, -0.3490658503988659]
    doc["goal"] = [105.00000000000001, 13.000000000000002, -1.0471975511965976]
    doc["planner"].update(generations=3, populations=2, particles=4)
    scen = tmp_path / "s.json"
    scen.write_text(json.dumps(doc))
    p = run(scen, "-q")
    assert p.returncode in (0, 1), p.stderr
    plan = json.loads(p.stdout)            # no -o: the plan on stdout
    assert plan["graph_path"][0] == doc["start"][:2]
    assert plan["graph_path"][-1] == doc["goal"][:2]
    assert plan["waypoints"][0][2] == doc["start"][2]


def test_same_seed_same_plan_and_overrides(tmp_path):
    doc = paper(2)
    doc["planner"].update(generations=4, populations=2, particles=5)
    scen = tmp_path / "s.json"
    scen.write_text(json.dumps(doc))
    a = run(scen, "-q", "--seed", 7, "-o", tmp_path / "a.json")
    b = run(scen, "-q", "--seed", 7, "-o", tmp_path / "b.json")
    c = run(scen, "-q", "--seed", 8, "--optimizer", "hpsga", "--dt", 0.5, "-o", tmp_path / "c.json")
    assert a.returncode in (0, 1) and b.returncode == a.returncode and c.returncode in (0, 1)
    assert a.stderr == "" and b.stderr == ""               # --quiet
    assert (tmp_path / "a.json").read_text() == (tmp_path / "b.json").read_text()
    pa, pc = (json.loads((tmp_path / n).read_text()) for n in ("a.json", "c.json"))
    assert pa["planner"]["seed"] == 7 and pc["planner"]["seed"] == 8
    assert pa["planner"]["optimizer"] == "mhpsga" and pc["planner"]["optimizer"] == "hpsga"
    t = np.array(pc["uavs"][0]["samples"])[:, 0]
    assert np.allclose(np.diff(t[:-1]), 0.5, atol=1e-9)
    assert sorted(q.name for q in tmp_path.iterdir()) == ["a.json", "b.json", "c.json", "s.json"]


def test_progress_and_summary_on_stderr(pose1):
    err = pose1["proc"].stderr
    assert "stage 1" in err and "stage 2" in err and "best fitness" in err
    assert "kappa_max" in err and "UAV 2: speed" in err and "max |turn rate|" in err
    assert re.search(r"\d+\.\d+ s\n", err)


def test_partial_weights_and_planner_keys_are_optional(tmp_path):
    # Every planner key is optional; a partial weights object merges with the defaults.
    results = {}
    for name, planner in (("defaults", None), ("partial", {"weights": {"length": 0.05}, "generations": 3}),
                          ("explicit", {"weights": {"length": 0.05, "bending": 0.03, "radar": 0.1},
                                        "generations": 3, "seed": 1})):
        doc = paper(1)
        del doc["planner"]
        if planner is not None:
            doc["planner"] = planner
        scen = tmp_path / (name + ".json")
        scen.write_text(json.dumps(doc))
        p = run(scen, "-q", "-o", tmp_path / (name + ".plan.json"))
        assert p.returncode in (0, 1), p.stderr
        results[name] = json.loads((tmp_path / (name + ".plan.json")).read_text())
    # The defaults are the paper's 50 generations, seed 1.
    assert len(results["defaults"]["convergence"]["ph"]) == 50
    assert results["defaults"]["planner"]["seed"] == 1
    # Partial weights + default seed == the same settings written out in full ...
    assert results["partial"] == results["explicit"]
    # ... and the weights reach the fitness, 1 / (alpha L + beta E + gamma J_r + penalty).
    for name, alpha in (("defaults", 0.03), ("partial", 0.05)):
        c = results[name]["cost"]
        expect = 1 / (alpha * c["length"] + 0.03 * c["bending"] + 0.1 * c["radar"] + c["penalty"])
        assert c["fitness"] == pytest.approx(expect, rel=1e-9)


def test_formation_that_cannot_fly_plans_infeasible(tmp_path):
    # V_f = 130 m/s is above every UAV's speed_max: a valid scenario, an infeasible plan.
    doc = paper(1)
    doc["formation"]["speed"] = 130.0
    doc["planner"].update(generations=2, populations=1, particles=2)
    scen, plan = tmp_path / "s.json", tmp_path / "plan.json"
    scen.write_text(json.dumps(doc))
    p = run(scen, "-q", "-o", plan)
    assert p.returncode == 1, p.stderr
    out = json.loads(plan.read_text())
    assert out["status"] == "infeasible"
    assert "speed" in out["message"]


def test_blocked_start_plans_infeasible_without_a_path(tmp_path):
    # Inside obstacles[0] (box [28, 4, 36, 16]): valid input, no path.
    doc = paper(1)
    doc["start"] = [30, 10, 0]
    scen, plan, svg = tmp_path / "s.json", tmp_path / "plan.json", tmp_path / "plan.svg"
    scen.write_text(json.dumps(doc))
    p = run(scen, "-q", "-o", plan, "--svg", svg)
    assert p.returncode == 1, p.stderr
    out = json.loads(plan.read_text())
    assert out["status"] == "infeasible" and out["segments"] == [] and out["uavs"][0]["samples"] == []
    assert "start" in out["message"] and "obstacles[0]" in out["message"]
    ET.parse(svg)                          # still a well-formed picture


def test_blocked_lead_leg_says_which_and_why(tmp_path):
    # A narrow speed band: kappa_max 0.0025 1/km, so a 400 km straight lead
    # leg along the start heading, which leaves the area.
    doc = paper(1)
    doc["formation"]["uav"] = {"speed_min": 99.9, "speed_max": 100.1, "turn_rate_max": 0.1}
    scen, plan = tmp_path / "s.json", tmp_path / "plan.json"
    scen.write_text(json.dumps(doc))
    p = run(scen, "-q", "-o", plan)
    assert p.returncode == 1, p.stderr
    out = json.loads(plan.read_text())
    assert out["status"] == "infeasible" and out["segments"] == []
    assert out["message"].startswith("no path: the start's lead leg (turn radius 400.2 km at kappa_max 0.002499 1/km")
    assert "leaves the area" in out["message"] and "warm_start_used" not in out


def test_refused_input_is_named(tmp_path):
    # A goal at the start's position: refused, naming the goal.
    doc = paper(1)
    doc["goal"] = doc["start"][:2] + [0.5]
    scen = tmp_path / "s.json"
    scen.write_text(json.dumps(doc))
    p = run(scen, "-q", "-o", tmp_path / "plan.json")
    assert p.returncode == 2
    assert p.stderr.strip().endswith("the planner rejected the scenario: goal: at the start's position (12, 10): "
                                     "a plan joins two distinct points (PHF_E_DEGENERATE)"), p.stderr
    assert not (tmp_path / "plan.json").exists()


def test_svg_shows_the_scenario_and_the_plan(pose1):
    root = ET.parse(pose1["svg"]).getroot()
    ns = "{http://www.w3.org/2000/svg}"
    sc = pose1["scenario"]
    # The main map: everything but the clipped detail view.
    detail = {id(e) for g in root.iter(ns + "g") if g.get("clip-path") for e in g.iter()}
    main = [e for e in root.iter() if id(e) not in detail]
    assert detail, "no detail view"
    fills = [e.get("fill") for e in main if e.tag == ns + "rect"]
    n_nofly = sum(o["type"] == "no_fly" for o in sc["obstacles"])
    assert fills.count("url(#nofly)") == n_nofly + 1          # + the legend swatch
    assert fills.count("#9a9a9a") == len(sc["obstacles"]) - n_nofly + 1
    radar_circles = [e for e in main if e.tag == ns + "circle" and e.get("stroke") == "#e08a00"]
    assert len(radar_circles) == len(sc["radars"]) + 1
    for c, r in zip(radar_circles, sc["radars"]):
        # Drawn to scale: the area's width maps to the map's width.
        assert float(c.get("r")) / r["radius"] == pytest.approx(900 / max(
            sc["area"][2] - sc["area"][0], sc["area"][3] - sc["area"][1]), rel=1e-3)
    text = " ".join(t.text or "" for t in root.iter(ns + "text"))
    assert sc["name"] in text and "status: " + pose1["plan"]["status"] in text
    assert "\u03ba_max" in text and "%.4f" % pose1["plan"]["kappa_max"] in text
    assert "length: %.3f km" % pose1["plan"]["cost"]["length"] in text
    # The faint Delaunay edges of the threat centres: as many as scipy's triangulation has.
    from scipy.spatial import Delaunay
    centres = [[(o["box"][0] + o["box"][2]) / 2, (o["box"][1] + o["box"][3]) / 2] for o in sc["obstacles"]]
    centres += [r["center"] for r in sc["radars"]]
    tri = Delaunay(np.array(centres))
    edges = {tuple(sorted((int(a), int(b)))) for t in tri.simplices for a, b in ((t[0], t[1]), (t[1], t[2]), (t[0], t[2]))}
    groups = [g for g in root.iter(ns + "g") if g.get("stroke") == "#7d95b5" and id(g) not in detail]
    assert len(groups) == 1 and len(list(groups[0].iter(ns + "line"))) == len(edges)
    # Graph path, PH path and one track per UAV, in the main view.
    lines = [e for e in main if e.tag == ns + "polyline"]
    assert len(lines) == 2 + len(sc["formation"]["slots"])


def test_nlopt_optimizers_are_selectable_when_the_plugin_is_built(tmp_path):
    """With the NLopt plugin built, `--optimizer nlopt:...` plans through it."""
    scen = tmp_path / "s.json"
    scen.write_text(json.dumps(paper(2)))
    listing = run(scen, "--optimizer", "nope", "-o", tmp_path / "x.json").stderr
    if "nlopt:" not in listing:
        pytest.skip("phf-plan built without the NLopt plugin (libnlopt-dev missing)")
    out = tmp_path / "p.json"
    c = run(scen, "-q", "--optimizer", "nlopt:LN_SBPLX", "-o", out)
    assert c.returncode == 0, c.stderr
    plan = json.loads(out.read_text())
    assert plan["planner"]["optimizer"] == "nlopt:LN_SBPLX"
    assert plan["status"] == "ok"


def test_g2_plan_document_keeps_the_format(tmp_path):
    """A G2 plan lists every PH piece, and its waypoints are the pieces' ends,
    so segment k still runs from waypoint k to k + 1 (FORMATS.md); the
    optimised waypoints are named by leg_waypoints; curvature, every UAV's
    heading and speed are continuous at every joint."""
    doc = paper(1)
    doc["planner"]["continuity"] = "G2"
    scen = tmp_path / "g2.json"
    scen.write_text(json.dumps(doc))
    out = tmp_path / "g2plan.json"
    c = run(scen, "-q", "-o", out)
    assert c.returncode == 0, c.stderr
    plan = json.loads(out.read_text())
    segs, wps = plan["segments"], plan["waypoints"]
    assert plan["status"] == "ok" and plan["planner"]["continuity"] == "G2"
    assert len(wps) == len(segs) + 1 and len(plan["joints"]) == len(segs) - 1
    legs = plan["leg_waypoints"]
    assert legs[0] == 0 and legs[-1] == len(segs) and len(segs) % (len(legs) - 1) == 0
    for k, s in enumerate(segs):
        p = s["bezier"]
        assert math.isclose(p[0][0], wps[k][0], abs_tol=1e-9) and math.isclose(p[0][1], wps[k][1], abs_tol=1e-9)
        assert math.isclose(p[5][0], wps[k + 1][0], abs_tol=1e-9) and math.isclose(p[5][1], wps[k + 1][1], abs_tol=1e-9)
        assert math.isclose(5 * math.hypot(p[1][0] - p[0][0], p[1][1] - p[0][1]), wps[k][3], rel_tol=1e-9)
    for j in plan["joints"]:
        assert abs(j["curvature_jump"]) < 1e-9
        assert max(abs(v) for v in j["heading_jumps"]) < 1e-9
        assert max(abs(v) for v in j["speed_jumps"]) < 1e-6


def test_outputs_follow_links_and_leave_devices_alone(tmp_path):
    """-o through a symbolic link replaces the file it points to; "-" is
    standard output; a device such as /dev/null is written, not replaced."""
    scen = tmp_path / "s.json"
    scen.write_text(json.dumps(paper(1)))
    real, link = tmp_path / "real.json", tmp_path / "link.json"
    real.write_text("old")
    link.symlink_to(real.name)
    c = run(scen, "-q", "-o", link)
    assert c.returncode == 0, c.stderr
    assert link.is_symlink() and json.loads(real.read_text())["format"] == "phf-plan/1"
    c = run(scen, "-q", "-o", "-")
    assert c.returncode == 0 and json.loads(c.stdout)["format"] == "phf-plan/1"
    assert not (Path.cwd() / "-").exists()
    c = run(scen, "-q", "-o", "/dev/null")
    assert c.returncode == 0, c.stderr
    assert Path("/dev/null").is_char_device()
