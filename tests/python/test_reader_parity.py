"""The Python scenario reader (phf.read_scenario / phf.plan) and the phf-plan
CLI's (tools/phf-plan/scenario_json.c) give the same answer, message for
message, for the same bad document: every key of the format mutated in
every way that matters (missing, wrong type, out of range, non-finite, an
unknown key beside it, arrays too short / long / empty), plus the CLI's own
list of bad scenarios (tests/python/test_cli.py BAD_SCENARIOS).  Accepted by
one means accepted by the other.  Two readers of one contract drift apart
otherwise (planner.weights.length: 0 and samples_per_segment: 1 once passed
Python's reader and were refused by the core with a bare "argument out of
range")."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "bindings" / "python"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
import phf  # noqa: E402
from test_bindings_scenario import put as mutate  # noqa: E402

PHF_PLAN = Path(os.environ.get("PHF_BIN_DIR") or REPO / "build" / "bin") / "phf-plan"
SCENARIOS = REPO / "examples" / "scenarios"

pytestmark = [pytest.mark.skipif(not PHF_PLAN.exists(), reason="the phf-plan CLI is not built"),
              pytest.mark.skipif(not phf.available("plan"), reason="phf_plan is not in this libphf")]

INF = float("inf")


def base():
    """Paper pose 1 with the smallest planner run, so that a mutation both
    readers accept plans in milliseconds."""
    doc = json.loads((SCENARIOS / "paper-pose1.json").read_text())
    doc["planner"].update(populations=1, particles=2, generations=1)
    return doc


def paths(node, prefix=()):
    """Every key path of the document (objects' keys and arrays' indices)."""
    out = []
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        out.append(prefix + (k,))
        out += paths(v, prefix + (k,))
    return out


def text_of(doc):
    # Infinity is not JSON: 1e999 is, and reads as inf in both readers
    return json.dumps(doc, ensure_ascii=False).replace("-Infinity", "-1e999").replace("Infinity", "1e999")


VALUES = ["x", True, None, [], {}, -1, 0, 0.5, 2.5, 1e300, -INF, INF, 2 ** 70, [1], [1, 2, 3, 4, 5]]


def generated_cases():
    doc = base()
    cases = []
    for path in paths(doc):
        name = ".".join(map(str, path))
        parent = doc
        for k in path[:-1]:
            parent = parent[k]
        if isinstance(parent, dict):
            cases.append(("del:" + name, text_of(mutate(doc, path, ...))))
        for v in VALUES:
            cases.append(("%s=%r" % (name, v), text_of(mutate(doc, path, v))))
        node = parent[path[-1]]
        if isinstance(node, dict):
            for extra in ("zz", str(path[-1]) + "s"):
                cases.append(("%s+%s" % (name, extra), text_of(mutate(doc, path + (extra,), 1))))
        if isinstance(node, list):
            cases.append(("%s+elem" % name, text_of(mutate(doc, path, node + node[-1:]))))
    # values of the right type, but outside their range
    more = [
        (("planner", "weights", "length"), 0), (("planner", "weights", "length"), -0.0),
        (("planner", "weights", "bending"), 0), (("planner", "weights", "radar"), 0),
        (("planner", "samples_per_segment"), 1), (("planner", "samples_per_segment"), 2),
        (("planner", "samples_per_segment"), 10000), (("planner", "samples_per_segment"), 10001),
        (("planner", "populations"), 0), (("planner", "particles"), 1), (("planner", "generations"), 0),
        (("planner", "migration_interval"), -1), (("planner", "seed"), 2 ** 53), (("planner", "seed"), 2 ** 53 + 2),
        (("planner", "optimizer"), "nope"), (("planner", "optimizer"), ""), (("planner", "optimizer"), "a" * 64),
        (("planner", "optimizer"), "hpsga"), (("planner", "continuity"), "G2"), (("planner", "continuity"), "g1"),
        (("formation", "speed"), 0), (("formation", "safety_radius"), 0), (("formation", "uav", "speed_max"), 80),
        (("formation", "slots"), [[0, 0]]), (("formation", "slots"), [[0, 0], [0, 0]]),
        (("formation", "slots"), [[0.1 * k, 0] for k in range(phf.CAPACITIES["PHF_MAX_SLOTS"] + 1)]),
        (("name",), "n" * 1023), (("name",), "n" * 1024), (("name",), "é" * 512),
        (("area",), [0, 0, 0, 1]), (("area",), [0, 1, 1, 1]), (("start",), [-6, 10, 0]),
        (("obstacles", 0, "box"), [1, 1, 1, 1]), (("obstacles", 0, "type"), "no_fly"),
        (("radars", 0, "radius"), 0),
        (("obstacles",), [{"type": "obstacle", "box": [1, 1, 2, 2]}] * (phf.CAPACITIES["PHF_MAX_OBSTACLES"] + 1)),
        (("radars",), [{"center": [1, 1], "radius": 1}] * (phf.CAPACITIES["PHF_MAX_RADARS"] + 1)),
    ]
    for path, v in more:
        cases.append(("%s=%r" % (".".join(map(str, path)), v if not isinstance(v, list) or len(v) < 4 else "[...]"),
                      text_of(mutate(doc, path, v))))
    return cases


def cli_says(tmp_path, text, name="s.json"):
    """(accepted, message) of phf-plan for the document text."""
    f = tmp_path / name
    f.write_bytes(text.encode("utf-8", "surrogatepass"))
    r = subprocess.run([str(PHF_PLAN), str(f), "-o", str(tmp_path / (name + ".out")), "--quiet"],
                       capture_output=True, timeout=120)
    err = r.stderr.decode("utf-8", "surrogateescape")
    if r.returncode != 2:
        return True, err
    line = err.strip().splitlines()[0]
    prefix = "phf-plan: %s: " % f
    assert line.startswith(prefix), line
    return False, line[len(prefix):]


def python_says(tmp_path, text, name="s.json"):
    """(accepted, message) of the bindings for the same file: the reader,
    then plan() (which looks planner.optimizer up in the registry)."""
    f = tmp_path / name
    try:
        spec = phf.read_scenario(f)
        phf.plan(spec)
    except phf.ScenarioError as exc:
        return False, str(exc)
    except phf.PhfError as exc:           # both readers passed it, the core refused it
        return False, "the planner rejected the scenario: %s (%s)" % (exc.message, exc.status)
    return True, ""


def check(tmp_path, text, cli=None, name="s.json"):
    if cli is None:
        cli = cli_says(tmp_path, text, name)
    py = python_says(tmp_path, text, name)
    assert py[0] == cli[0], "python %s, CLI %s" % (py, cli)
    if not cli[0]:
        assert py[1] == cli[1]
    return cli


def check_all(tmp_path, texts):
    """check() on every text, the CLI runs in parallel: the failures."""
    from concurrent.futures import ThreadPoolExecutor
    names = ["%d.json" % i for i in range(len(texts))]
    with ThreadPoolExecutor(max_workers=min(8, os.cpu_count() or 1)) as pool:
        clis = list(pool.map(lambda a: cli_says(tmp_path, *a), zip(texts, names)))
    failures, refused = [], 0
    for text, name, cli in zip(texts, names, clis):
        try:
            refused += not check(tmp_path, text, cli, name)[0]
        except AssertionError as exc:
            failures.append("%s %r: %s" % (name, text[:60], exc))
    return failures, refused


@pytest.fixture(scope="module")
def cases():
    return generated_cases()


def test_every_key_mutated_gives_the_clis_message(tmp_path, cases):
    failures, refused = check_all(tmp_path, [text for _, text in cases])
    names = dict(("%d.json" % i, name) for i, (name, _) in enumerate(cases))
    assert not failures, "\n".join(names[f.split()[0]] + ": " + f for f in failures[:40])
    assert refused > 0.8 * len(cases)      # the generator does produce bad documents


def test_the_clis_bad_scenarios_give_its_messages(tmp_path):
    import test_cli
    failures, refused = check_all(tmp_path, [text() for _, text, _ in test_cli.BAD_SCENARIOS])
    assert not failures, "\n".join(failures)
    assert refused == len(test_cli.BAD_SCENARIOS)


def test_length_weight_zero_and_one_sample_are_refused_by_both(tmp_path):
    """The trial's finding: planner.weights.length 0 passed Python's reader."""
    for path, v, msg in ((("planner", "weights", "length"), 0, "planner.weights.length: must be > 0"),
                         (("planner", "samples_per_segment"), 1, "planner.samples_per_segment: must be >= 2"),
                         (("planner", "samples_per_segment"), 10001, "planner.samples_per_segment: must be <= 10000")):
        doc = mutate(base(), path, v)
        with pytest.raises(phf.ScenarioError) as ei:
            phf.plan(doc)
        assert str(ei.value) == msg
        assert cli_says(tmp_path, text_of(doc)) == (False, msg)


def _doc_text(**changes):
    doc = base()
    doc.update(changes)
    return json.dumps(doc, ensure_ascii=False)


def syntax_cases():
    good = _doc_text()
    cut = good.index('"formation"')
    texts = [
        '{"format": "phf-scen', '{"a": "bc', '{"ab', '{"a": 1, "b": "x\\', '{"a": "x\\u12"}', '{"a": tru}',
        '{"a": [1 2]}', '{"a" 1}', '{"a": 1.2.3}', '{"a": 01}', '{"a": 1e}', '{"a": -}', '{"a": +1}',
        '{"a": .5}', '{"a": 1,, "b": 2}', '{"a": "\\x01"}', '{"a": 0x10}', '{"a": 1}}', '{"a": 1} x',
        '{"a": nul}', '{"a": NaN}', '{"a": -Infinity}', '{"a": [1, Infinity]}', '{"a": 1,}', '{"a": [1,\n ]}',
        '{ ', '', ' ', '[', '{"a": [01, 1,]}', '{"a": 01, "b": }', '{"a": -01.5e3}', '{"a": 1.5E+}',
        '{"é": 1, "b": 02}', '{"é": "ü", "x" 1}', "{\n\n  \"a\": 1,\n  }",
        good[:cut] + '"x": 1e999, ' + good[cut:],                 # not finite: a scenario error, later
        good[:-1] + ", " + '"x": 00}',                              # parses in cJSON, then refused
        good[:-1] + ', "x": ' + "[" * 64 + "]" * 64 + "}",          # as deep as the reader takes
        good[:-1] + ', "x": ' + "[" * 65 + "]" * 65 + "}",          # nested too deeply
        good[:-1] + ', "x": ' + "[" * 999 + "]" * 999 + "}",
        good[:-1] + ', "x": ' + "[" * 1000 + "]" * 1000 + "}",      # past cJSON's nesting limit
        good[:-1] + ', "x": ' + "[" * 1200 + "]" * 1100 + "}",
        good[:-1] + ', "x": ' + "[" * 1001 + "1,]" + "]" * 1000 + "}",
        good[:-1] + ', "y": [1,], "x": ' + "[" * 1001 + "]" * 1001 + "}",
    ]
    # strings as C sees them: cut at a \u0000; control characters taken
    texts += [
        good.replace('"format": "phf-scenario/1"', '"format": "phf-scenario/1\\u0000junk"'),
        good.replace('"radars"', '"radars\\u0000x"'),
        good.replace('"radars"', '"radar\\u0000s"'),
        good.replace('"name": "paper-pose1"', '"name": "a\\u0000b", "name\\u0000x": "c"'),
        good.replace('"type": "no_fly"', '"type": "no_fly\\u0000!"', 1),
        good.replace('"continuity": "G1"', '"continuity": "G2\\u0000"') if '"continuity"' in good else good,
        good.replace('"name": "paper-pose1"', '"name": "a\tb\nc"'),
        good.replace('"name": "paper-pose1"', '"name": "' + "\\u0000" + "n" * 2000 + '"'),
        good.replace('"type": "no_fly"', '"type": "' + "w" * 600 + '"', 1),
        good.replace('"radars"', '"' + "r" * 300 + '"'),
        good.replace('"radars"', '"' + "é" * 200 + '"'),
        good.replace('"name": "paper-pose1"', '"name": "\udcff\udcfe"'),      # bytes that are not UTF-8
        good.replace('"radars"', '"\udcffradars"'),
        good.replace('"speed": 100.0', '"speed": 100.' + "0" * 80),
    ]
    return texts


def test_malformed_and_odd_texts_give_the_clis_message(tmp_path):
    """JSON syntax: the same message, line and column (cJSON's stop, in
    bytes) as the CLI; NUL-cut strings, raw control characters, bytes that
    are not UTF-8, deep nesting, over-long keys and values as the CLI's C
    code sees them."""
    failures, _ = check_all(tmp_path, syntax_cases())
    assert not failures, "\n".join(failures)
