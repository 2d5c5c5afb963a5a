"""The Python phf-scenario/1 reader: strict validation with "json.path:
reason" messages (FORMATS.md), and the same message as the phf-plan CLI
for the same document when the CLI is built."""
import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "bindings" / "python"))
import phf  # noqa: E402

SCENARIOS = REPO / "examples" / "scenarios"
PHF_PLAN = Path(os.environ.get("PHF_BIN_DIR") or REPO / "build" / "bin") / "phf-plan"


def paper(n=1):
    return json.loads((SCENARIOS / ("paper-pose%d.json" % n)).read_text())


def put(doc, path, value):
    """doc with the value at path (a list of keys/indices) set, or deleted for ..."""
    d = copy.deepcopy(doc)
    node = d
    for k in path[:-1]:
        node = node[k]
    if value is Ellipsis:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return d


BAD = [
    (["format"], ..., "format: missing (required)"),
    (["format"], "phf-scenario/2", 'format: expected the string "phf-scenario/1"'),
    (["radar"], [], 'radar: unknown key (did you mean "radars"?)'),
    (["area"], [0, 0, 0, 10], "area: xmin >= xmax"),
    (["area"], [0, 0, 10], "area: expected 4 numbers, got 3"),
    (["formation", "uav", "speed_min"], 0, "formation.uav.speed_min: must be > 0"),
    (["formation", "uav", "speed_max"], 50.0, "formation.uav.speed_max: must be > speed_min (80)"),
    (["formation", "uav", "turn"], 1, "formation.uav.turn: unknown key"),    # nothing close: no hint
    (["formation", "speeed"], 1, 'formation.speeed: unknown key (did you mean "speed"?)'),
    (["formation", "uav", "speedmin"], 1, 'formation.uav.speedmin: unknown key (did you mean "speed_min"?)'),
    (["obstacle"], [], 'obstacle: unknown key (did you mean "obstacles"?)'),
    (["planner", "optimiser"], "hpsga", 'planner.optimiser: unknown key (did you mean "optimizer"?)'),
    (["formation", "uav"], [{"speed_min": 80, "speed_max": 125, "turn_rate_max": 0.1}],
     "formation.uav: 1 entries for 3 slots"),
    (["formation", "uav"], "fast", "formation.uav: expected an object or an array of objects, got a string"),
    (["formation", "slots"], [], "formation.slots: needs at least one slot"),
    (["formation", "slots", 2], [-0.3, 0.4], "formation.slots[2]: same position as formation.slots[1]"),
    (["formation", "slots", 0], [0.7, 0.0],
     "formation.slots[0]: 0.7 km from the centre, outside safety_radius 0.6 km"),
    # numbers are shown as the shortest text that reads back as the same double
    (["formation", "slots", 0], [0.6, 1e-6], "formation.slots[0]: 0.6000000000008333 km from the centre, "
     "outside safety_radius 0.6 km"),
    (["start"], [1e20, 0.30000000000000004, 0],
     "start: (1e+20, 0.30000000000000004) lies outside the area [-5, 135] x [-5, 85]"),
    (["goal"], [12345678901234.5, 1.5e-7, 0],
     "goal: (12345678901234.5, 1.5e-07) lies outside the area [-5, 135] x [-5, 85]"),
    (["planner", "seed"], 2.0 ** 60, "planner.seed: must be <= 9007199254740992"),
    (["formation", "speed"], True, "formation.speed: expected a number, got a boolean"),
    (["formation", "speed"], float("inf"), "formation.speed: not a finite number"),
    (["formation", "safety_radius"], ..., "formation.safety_radius: missing (required)"),
    (["start"], [500, 10, 0], "start: (500, 10) lies outside the area [-5, 135] x [-5, 85]"),
    (["goal"], [1, 2], "goal: expected 3 numbers, got 2"),
    (["obstacles", 2, "box"], [10, 0, 5, 1], "obstacles[2].box: xmin > xmax"),
    (["obstacles", 0, "type"], "wall", 'obstacles[0].type: unknown type "wall" (expected "obstacle" or "no_fly")'),
    (["obstacles", 1, "kind"], "x", "obstacles[1].kind: unknown key"),
    (["obstacles"], {}, "obstacles: expected an array, got an object"),
    (["radars", 0, "radius"], -1, "radars[0].radius: must be > 0"),
    (["radars", 3, "center"], [1], "radars[3].center: expected 2 numbers, got 1"),
    (["radars", 1, "center", 1], "x", "radars[1].center[1]: expected a number, got a string"),
    (["planner", "populations"], 99, "planner.populations: 99 exceeds this build's capacity PHF_MAX_POPULATIONS = %d"
     % phf.CAPACITIES["PHF_MAX_POPULATIONS"]),
    (["planner", "generations"], 1.5, "planner.generations: must be an integer"),
    (["planner", "particles"], 1, "planner.particles: must be >= 2"),
    (["planner", "seed"], -1, "planner.seed: must be >= 0"),
    (["planner", "weights", "lenght"], 0.1, 'planner.weights.lenght: unknown key (did you mean "length"?)'),
    (["planner", "weights", "radar"], -0.1, "planner.weights.radar: must be >= 0"),
    (["planner", "continuity"], "G3", 'planner.continuity: unknown value "G3" (expected "G1" or "G2")'),
    (["planner", "optimizer"], "", "planner.optimizer: name must have 1 to 63 characters"),
    (["planner", "optimizer"], 3, "planner.optimizer: expected a string, got a number"),
    (["name"], 5, "name: expected a string, got a number"),
]


def cli_message(tmp_path, text):
    f = tmp_path / "bad.json"
    f.write_text(text)
    r = subprocess.run([str(PHF_PLAN), str(f), "-o", str(tmp_path / "out.json"), "--quiet"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    prefix = "phf-plan: %s: " % f
    line = r.stderr.strip().splitlines()[0]
    assert line.startswith(prefix), line
    return line[len(prefix):]


@pytest.mark.parametrize("path, value, message", BAD, ids=[m.split(":")[0] + "-%d" % i for i, (_, _, m) in enumerate(BAD)])
def test_bad_scenarios(path, value, message, tmp_path):
    doc = put(paper(), path, value)
    with pytest.raises(ValueError) as ei:
        phf.read_scenario(doc)
    assert str(ei.value) == message
    assert isinstance(ei.value, phf.ScenarioError) and ei.value.path == message.split(":")[0]
    # the same document as a file gives the same message
    text = json.dumps(doc).replace("Infinity", "1e999")
    f = tmp_path / "s.json"
    f.write_text(text)
    with pytest.raises(ValueError) as ei:
        phf.read_scenario(f)
    assert str(ei.value) == message
    if PHF_PLAN.exists():
        assert cli_message(tmp_path, text) == message


def test_numbers_in_messages_are_the_shortest_that_round_trip():
    import random
    from phf._scenario import _g
    rng = random.Random(5)
    values = [0.6, 0.1 + 0.2, 80.0, 500.0, 1e15, 1e16, 2.0 ** 53, 1e-5, 1.5e-7, -3.25, 5e-324, 1.7976931348623157e308]
    values += [rng.uniform(-200, 200) for _ in range(300)] + [10 ** rng.uniform(-8, 20) for _ in range(300)]
    for v in values:
        t = _g(v)
        assert float(t) == v, (v, t)
        # as few significant digits as Python's repr (the shortest round trip)
        digits = lambda x: len(x.lower().split("e")[0].lstrip("-").replace(".", "").strip("0"))
        assert digits(t) == digits(repr(v)), (v, t, repr(v))
        if 1e-4 <= abs(v) < 1e16:
            assert "e" not in t, (v, t)            # 80, not 8e+01


def _keys_of_the_format():
    """Where each object's allowed keys live, as (path to the object, keys)."""
    return [([], ("format", "name", "area", "formation", "start", "goal", "obstacles", "radars", "planner")),
            (["formation"], ("slots", "safety_radius", "speed", "uav")),
            (["formation", "uav"], ("speed_min", "speed_max", "turn_rate_max")),
            (["obstacles", 0], ("type", "box")), (["radars", 1], ("center", "radius")),
            (["planner"], ("seed", "populations", "particles", "generations", "migration_interval", "weights",
                           "samples_per_segment", "optimizer", "continuity")),
            (["planner", "weights"], ("length", "bending", "radar"))]


def test_did_you_mean_matches_the_cli(tmp_path):
    """Misspelt keys (a letter dropped, doubled, swapped, changed; a prefix;
    noise): the hint is difflib.get_close_matches' and the CLI's is the same."""
    import difflib
    import random
    rng = random.Random(11)
    cases = []
    for where, keys in _keys_of_the_format():
        for key in keys:
            for _ in range(4):
                w, i = list(key), rng.randrange(len(key))
                op = rng.randrange(5)
                if op == 0:
                    del w[i]
                elif op == 1:
                    w.insert(i, w[i])
                elif op == 2 and i + 1 < len(w):
                    w[i], w[i + 1] = w[i + 1], w[i]
                elif op == 3:
                    w[i] = rng.choice("abcdefgz_")
                else:
                    w = list(key[:rng.randrange(1, len(key) + 1)] + rng.choice(["", "s", "_x", "é"]))
                word = "".join(w)
                if word not in keys:
                    cases.append((where, word, keys))
        cases.append((where, "zzzz", keys))
    hinted = 0
    for n, (where, word, keys) in enumerate(cases):
        doc = put(paper(), where + [word], 1)
        with pytest.raises(phf.ScenarioError) as ei:
            phf.read_scenario(doc)
        close = difflib.get_close_matches(word, keys, n=1)
        path = ".".join(str(p) for p in where).replace(".0", "[0]").replace(".1", "[1]")
        path = (path + "." if path else "") + word
        expect = "%s: unknown key" % path + (' (did you mean "%s"?)' % close[0] if close else "")
        assert str(ei.value) == expect
        hinted += bool(close)
        if PHF_PLAN.exists():
            sub = tmp_path / str(n)
            sub.mkdir()
            assert cli_message(sub, json.dumps(doc, ensure_ascii=False)) == expect
    assert hinted > len(cases) // 2 and hinted < len(cases)


TEXTS = [
    ('{"format": "phf-scenario/1", "name": "a", "name": "b"}', "name: duplicate key"),
    ('{"format": "phf-scenario/1", "formation": {"speed": 1, "speed": 2}}', "formation.speed: duplicate key"),
    ('{"format": "phf-scenario/1", "area": [0, 0, 1', "malformed JSON: unexpected end of input (truncated?)"),
    # where cJSON stops: one past the character that cannot start a key
    ('{"format": "phf-scenario/1",, }', "malformed JSON at line 1, column 30"),
    # a trailing comma is named, at its bracket, identically by both readers
    ('{"format": "phf-scenario/1", "name": "x",}',
     "malformed JSON at line 1, column 42: a trailing comma before '}'"),
    ('{"format": "phf-scenario/1", "area": [0, 0, 1, 1,\n  ]}',
     "malformed JSON at line 2, column 3: a trailing comma before ']'"),
    ('[1, 2]', "(document): expected an object, got an array"),
]


@pytest.mark.parametrize("text, message", TEXTS)
def test_bad_texts(text, message, tmp_path):
    f = tmp_path / "s.json"
    f.write_text(text)
    with pytest.raises(ValueError) as ei:
        phf.read_scenario(f)
    assert str(ei.value).startswith(message)
    if PHF_PLAN.exists():           # the CLI says the same, column included
        assert cli_message(tmp_path, text) == str(ei.value)


def test_nan_and_infinity_tokens_are_not_json(tmp_path):
    f = tmp_path / "s.json"
    f.write_text(json.dumps(paper()).replace('"speed": 100.0', '"speed": NaN'))
    with pytest.raises(ValueError, match="malformed JSON"):
        phf.read_scenario(f)


def test_good_scenario_fields():
    for n in (1, 2, 3, 4):
        spec = phf.read_scenario(SCENARIOS / ("paper-pose%d.json" % n))
        doc = paper(n)
        assert spec.name == doc["name"]
        c = spec.c
        assert c.map.n_rects == len(doc["obstacles"]) and c.map.n_radars == len(doc["radars"])
        for i, o in enumerate(doc["obstacles"]):
            r = c.map.rect[i]
            assert [r.xmin, r.ymin, r.xmax, r.ymax] == o["box"]
            assert r.type == (1 if o["type"] == "no_fly" else 0)
        assert [c.start.x, c.start.y, c.start.heading] == doc["start"]
        assert c.formation.n_slots == len(doc["formation"]["slots"])
        assert c.formation.uav[2].speed_max == doc["formation"]["uav"]["speed_max"]


def test_planner_defaults_and_partial_weights():
    doc = paper()
    doc["planner"] = {"weights": {"bending": 0.5}, "seed": 42, "optimizer": "hpsga"}
    spec = phf.read_scenario(doc)
    s = spec.settings
    assert s.seed == 42 and s.w_bending == 0.5 and spec.optimizer == "hpsga"
    if phf.available("plan"):   # the rest is the library's defaults (the paper's values)
        assert s.w_length == 0.03 and s.w_radar == 0.1 and s.opt.populations == 5 and s.samples_per_segment == 50
    del doc["planner"]
    assert phf.read_scenario(doc).optimizer == ""


def test_optional_keys_absent():
    doc = paper()
    for k in ("name", "obstacles", "radars", "planner"):
        del doc[k]
    spec = phf.read_scenario(doc)
    assert spec.name == "" and spec.c.map.n_rects == 0 and spec.c.map.n_radars == 0


def test_formation_rejected_by_library():
    doc = put(paper(), ["formation", "slots"], [[0.0, 0.0], [0.0, 0.0]])
    with pytest.raises(ValueError, match=r"formation.slots\[1\]: same position"):
        phf.read_scenario(doc)
