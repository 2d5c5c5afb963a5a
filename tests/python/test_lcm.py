"""LCM broadcasting of reference paths: tools/phf-lcm-pub, lcm/phf/*.lcm,
examples/lcm_listener.py (doc/LCM.md).

Every test gives an explicit LCM URL: file:// logs, or udpm:// with ttl=0
inside a network namespace the test creates (only `lo`, a multicast route
on it), so that nothing is ever sent on the host's network.  Skipped with
the reason when liblcm/lcm-gen were not found at build time, and the
namespace tests when this machine does not allow network namespaces.

Truth: the phf-plan/1 document phf-plan writes for the same scenario and
seed (control points, bounds, every UAV sample, 17 significant digits),
the rigid-body offset of the slots at start and goal in closed form, the
kinematic identity omega = v kappa, and LCM's own log reader (lcm.EventLog,
PyPI `lcm`) against the listener's reader of the log format.
"""
import importlib.util
import json
import math
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BIN_DIR = Path(os.environ.get("PHF_BIN_DIR") or REPO / "build" / "bin")
PUB = Path(os.environ.get("PHF_LCM_PUB") or BIN_DIR / "phf-lcm-pub")
PHF_PLAN = BIN_DIR / "phf-plan"
TYPES_DIR = Path(os.environ.get("PHF_LCM_PYTHONPATH") or REPO / "build" / "gen" / "lcm" / "python")
SCENARIO = REPO / "examples" / "scenarios" / "paper-pose1.json"
LISTENER = REPO / "examples" / "lcm_listener.py"
LCM_LOGGER = shutil.which("lcm-logger", path="/usr/bin") or shutil.which("lcm-logger")
GEN_C_DIR = TYPES_DIR.parent
UDPM_URL = "udpm://239.255.76.67:7667?ttl=0"

if not PUB.exists() or not (TYPES_DIR / "phf_lcm").is_dir():
    pytestmark = pytest.mark.skip(reason="phf-lcm-pub not built (liblcm-dev / liblcm-bin missing at build time)")

try:
    import lcm  # PyPI `lcm`: live listening and LCM's own log reader
except ImportError:  # pragma: no cover - depends on the machine
    lcm = None


def _listener():
    spec = importlib.util.spec_from_file_location("lcm_listener", LISTENER)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


L = _listener()


@pytest.fixture(scope="module")
def T():
    return L.load_types(str(TYPES_DIR))


def _env(**extra):
    env = {k: v for k, v in os.environ.items() if k != "LCM_DEFAULT_URL"}
    env.update(extra)
    return env


def run_pub(*args, env=None, timeout=60, stdin=None, cwd=None):
    return subprocess.run([str(PUB), *map(str, args)], input=stdin, capture_output=True, text=True,
                          env=env if env is not None else _env(), timeout=timeout, cwd=cwd)


@pytest.fixture(scope="module")
def plan(tmp_path_factory):
    """phf-plan's document for the scenario (dt 1 s, the default of both tools)."""
    out = tmp_path_factory.mktemp("plan") / "plan.json"
    r = subprocess.run([str(PHF_PLAN), str(SCENARIO), "-o", str(out), "-q"], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return out, json.loads(out.read_text())


def decode_log(T, path):
    """[(channel, message)] of a log, in order; event numbers must run 0, 1, ..."""
    msgs = []
    for k, (num, _ts, channel, data) in enumerate(L.read_log(path)):
        assert num == k
        if channel.startswith("PHF_UAV_"):
            msgs.append((channel, T.uav_path_t.decode(data)))
        elif channel == "PHF_FORMATION":
            msgs.append((channel, T.formation_path_t.decode(data)))
        else:
            msgs.append((channel, data))
    return msgs


def check_against_plan(msgs, doc, plan_id, rounds=1):
    """Every message, field by field, against the phf-plan/1 document."""
    segs, uavs = doc["segments"], doc["uavs"]
    form = [m for c, m in msgs if c == "PHF_FORMATION"]
    assert len(form) == rounds
    assert [m.seq for m in form] == list(range(rounds))
    for m in form:
        assert m.plan_id == plan_id
        assert m.status == T_STATUS[doc["status"]]
        assert m.kappa_max == doc["kappa_max"]
        assert m.n_segments == len(segs) == len(m.segments)
        for s, js in zip(m.segments, segs):
            assert list(zip(s.x, s.y)) == [tuple(p) for p in js["bezier"]]
            assert s.length == js["length"]
            assert s.max_abs_curvature == js["max_abs_curvature"]
        assert math.isclose(m.length, sum(js["length"] for js in segs), rel_tol=1e-12)
        assert [[x, y] for x, y in zip(m.offset_x, m.offset_y)] == [u["offset"] for u in uavs]
    for u in uavs:
        ch = f"PHF_UAV_{u['slot']}"
        pages = [m for c, m in msgs if c == ch]
        n = len(u["samples"])
        n_pages = max(1, -(-n // 128))
        assert len(pages) == rounds * n_pages
        assert [m.seq for m in pages] == list(range(len(pages)))      # no gap
        for r in range(rounds):
            got = []
            this = pages[r * n_pages:(r + 1) * n_pages]
            # Round r sends the pages in turn from page floor(frac(r g) n_pages) (g = 0.618...).
            start = pages_start(r, n_pages)
            assert [m.page for m in this] == [(start + q) % n_pages for q in range(n_pages)]
            for k, m in enumerate(sorted(this, key=lambda m: m.page)):
                assert (m.page, m.n_pages, m.first, m.n_total) == (k, n_pages, 128 * k, n)
                assert m.plan_id == plan_id and m.slot == u["slot"] and list(m.offset) == u["offset"]
                assert m.n_samples == len(m.samples) <= 128
                got += m.samples
            assert len(got) == n
            for s, js in zip(got, u["samples"]):
                assert [s.t, s.x, s.y, s.heading, s.speed, s.turn_rate] == js
                assert math.isclose(s.turn_rate, s.speed * s.curvature / 1000.0, rel_tol=1e-9, abs_tol=1e-15)


T_STATUS = {"ok": 0, "infeasible": 1}


def pages_start(r, n_pages):
    """The first page of round r (doc/LCM.md, "Page order"): floor(frac(r g) n), in integers."""
    return ((((r * 0x9E3779B97F4A7C15) & (2**64 - 1)) >> 32) * n_pages) >> 32


def test_rigid_offsets_at_start_and_goal(T, tmp_path):
    """The first and last samples of every UAV: start/goal pose plus the slot
    offset rotated by the pose's heading (closed form)."""
    sc = json.loads(SCENARIO.read_text())
    log = tmp_path / "a.lcmlog"
    r = run_pub(SCENARIO, "--url", f"file://{log}?mode=w", "-q")
    assert r.returncode == 0, r.stderr
    msgs = decode_log(T, log)
    for slot, (dx, dy) in enumerate(sc["formation"]["slots"]):
        pages = [m for c, m in msgs if c == f"PHF_UAV_{slot}"]
        first, last = pages[0].samples[0], pages[-1].samples[-1]
        for s, (x, y, h) in ((first, sc["start"]), (last, sc["goal"])):
            assert math.isclose(s.x, x + dx * math.cos(h) - dy * math.sin(h), abs_tol=1e-9)
            assert math.isclose(s.y, y + dx * math.sin(h) + dy * math.cos(h), abs_tol=1e-9)


def test_refuses_without_url(tmp_path):
    r = run_pub(SCENARIO)
    assert r.returncode == 2
    assert "no LCM URL" in r.stderr and "multicast" in r.stderr
    r = subprocess.run([sys.executable, str(LISTENER), "--types", str(TYPES_DIR), "--timeout", "0.1"],
                       capture_output=True, text=True, env=_env(), timeout=30)
    assert r.returncode == 2 and "no LCM URL" in r.stderr
    # LCM_DEFAULT_URL is honoured when set.
    log = tmp_path / "env.lcmlog"
    r = run_pub(SCENARIO, "-q", env=_env(LCM_DEFAULT_URL=f"file://{log}?mode=w"))
    assert r.returncode == 0, r.stderr
    assert log.stat().st_size > 0


def test_bad_inputs_exit_2(tmp_path):
    url = f"file://{tmp_path}/x.lcmlog?mode=w"
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "phf-plan/1", "status": "ok", "kappa_max": 0.4, "segments": [{"bezier": [[0, 0]]}]}')
    r = run_pub("--plan", bad, "--url", url)
    assert r.returncode == 2 and "segments[0].bezier" in r.stderr
    for args in (["--rate", "0"], ["--count", "-1"], ["--replan", "--plan", bad], ["--bogus"]):
        r = run_pub(*([] if "--plan" in args else [SCENARIO]), *args, "--url", url)
        assert r.returncode == 2, (args, r.stderr)


# Every option that takes a value (the synopsis of --help, checked below), and
# whether its value is a file, URL or channel name (refused when it starts
# with "-", phf-plan's rule) or a number (a bad value).
VALUED = {"--plan": "name", "--url": "name", "--channel": "name", "--prefix": "name",
          "--pose-channel": "name", "--rate": "number", "--count": "number", "--duration": "number",
          "--dt": "number", "--seed": "number", "--plan-id": "number", "--budget": "number",
          "--replans": "number", "--pace": "number"}


def test_valued_options_are_those_of_help():
    r = run_pub("--help")
    assert r.returncode == 0
    synopsis = r.stdout.split("\n\n")[0]
    assert set(re.findall(r"(--[a-z-]+) [A-Z]", synopsis)) == set(VALUED)


@pytest.mark.parametrize("opt,value", [(o, v) for o in sorted(VALUED) for v in ("-q", "--quiet", "-")
                                       if (o, v) != ("--plan", "-")])    # stdin: the test below
def test_option_is_not_taken_as_the_previous_options_value(plan, tmp_path, opt, value):
    """`--channel -q` is a forgotten value: refused (exit 2, as --help
    documents), the option named, nothing published.  An explicit file://
    URL comes first and LCM_DEFAULT_URL is a file:// log too, so that even a
    swallowed --url publishes nowhere but here.  For --plan a valid plan
    file called -q (--quiet) is there, that the bug would publish."""
    url = f"file://{tmp_path}/x.lcmlog?mode=w"
    env = _env(LCM_DEFAULT_URL=f"file://{tmp_path}/env.lcmlog?mode=w")
    src = [] if opt == "--plan" else [SCENARIO]
    plan_text = plan[0].read_text()
    for name in ("-q", "--quiet"):
        (tmp_path / name).write_text(plan_text)
    r = run_pub(*src, "--url", url, opt, value, env=env, cwd=tmp_path, stdin="")
    if VALUED[opt] == "name":
        expect = f'{opt}: "{value}" looks like an option'
    else:
        expect = f'{opt}: bad value "{value}"'
    assert r.returncode == 2, r.stderr
    assert expect in r.stderr and "see --help" in r.stderr, r.stderr
    assert r.stdout == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["--quiet", "-q"]    # no log written
    assert all((tmp_path / n).read_text() == plan_text for n in ("-q", "--quiet"))


def test_plan_file_from_stdin_or_named_with_a_dash(T, plan, tmp_path):
    """What a value may still be: "--plan -" (stdin, as --help says), a file
    whose name starts with "-" as ./-q, a negative --plan-id."""
    path, doc = plan
    (tmp_path / "-q").write_text(path.read_text())
    for args, stdin in ((["--plan", "./-q"], None), (["--plan", "-"], path.read_text())):
        log = tmp_path / "a.lcmlog"
        r = run_pub(*args, "--url", f"file://{log}?mode=w", "--plan-id", "-5", "-q", cwd=tmp_path, stdin=stdin)
        assert r.returncode == 0, (args, r.stderr)
        check_against_plan(decode_log(T, log), doc, -5)
        log.unlink()


def test_file_log_field_by_field(T, plan, tmp_path):
    _, doc = plan
    log = tmp_path / "plan.lcmlog"
    r = run_pub(SCENARIO, "--url", f"file://{log}?mode=w", "--plan-id", "42", "-q")
    assert r.returncode == 0, r.stderr
    msgs = decode_log(T, log)
    check_against_plan(msgs, doc, 42)
    if lcm is not None:   # LCM's own reader sees the same events as ours
        ours = [(n, c, d) for n, _, c, d in L.read_log(log)]
        theirs = [(e.eventnum, e.channel, e.data) for e in lcm.EventLog(str(log), "r")]
        assert ours == theirs


def test_plan_file_mode_same_messages(T, plan, tmp_path):
    path, doc = plan
    a, b = tmp_path / "a.lcmlog", tmp_path / "b.lcmlog"
    assert run_pub(SCENARIO, "--url", f"file://{a}?mode=w", "--plan-id", "5", "-q").returncode == 0
    r = run_pub("--plan", path, "--url", f"file://{b}?mode=w", "--plan-id", "5", "-q")
    assert r.returncode == 0, r.stderr
    ma, mb = decode_log(T, a), decode_log(T, b)
    check_against_plan(mb, doc, 5)
    assert [c for c, _ in ma] == [c for c, _ in mb]
    for (c, x), (_, y) in zip(ma, mb):
        if c == "PHF_FORMATION":
            assert math.isclose(x.speed, y.speed, rel_tol=1e-9)   # V_f = L / t_goal from the file
            assert x.kappa_max == y.kappa_max and x.status == y.status
        else:
            assert math.isclose(x.dt, y.dt, rel_tol=1e-12)
            for s, t in zip(x.samples, y.samples):
                # the planner's exact curvature vs 1000 omega / v from the file
                assert math.isclose(s.curvature, t.curvature, rel_tol=1e-9, abs_tol=1e-12)


def test_rate_repeats_and_loss_detection(T, tmp_path):
    log = tmp_path / "rate.lcmlog"
    t0 = time.monotonic()
    r = run_pub(SCENARIO, "--url", f"file://{log}?mode=w", "--rate", "20", "--count", "3", "--plan-id", "8", "-q")
    assert r.returncode == 0, r.stderr
    assert time.monotonic() - t0 >= 0.09          # 3 rounds 50 ms apart
    events = list(L.read_log(log))
    form = [(ts, T.formation_path_t.decode(d)) for _, ts, c, d in events if c == "PHF_FORMATION"]
    assert [m.seq for _, m in form] == [0, 1, 2] and {m.plan_id for _, m in form} == {8}
    assert all(b[0] - a[0] >= 40000 for a, b in zip(form, form[1:]))   # us
    assert all(b[1].utime - a[1].utime >= 40000 for a, b in zip(form, form[1:]))
    # The listener: one new plan, two repeats, each UAV complete once, no loss ...
    lines = []
    rx = L.Receiver(T, out=lines.append)
    for _, _, c, d in events:
        rx.handle(c, d)
    assert [ln.split()[3] for ln in lines if ln.startswith("FORMATION")] == ["new", "repeat", "repeat"]
    assert len([ln for ln in lines if ln.startswith("UAV ")]) == 3
    assert not [ln for ln in lines if ln.startswith("LOST")]
    # ... and with two messages of UAV 1 dropped, exactly that loss reported.
    lines.clear()
    rx = L.Receiver(T, out=lines.append)
    u1 = [i for i, (_, _, c, _) in enumerate(events) if c == "PHF_UAV_1"]
    drop = {u1[3], u1[4]}
    for i, (_, _, c, d) in enumerate(events):
        if i not in drop:
            rx.handle(c, d)
    assert [ln for ln in lines if ln.startswith("LOST")] == ["LOST PHF_UAV_1 2 message(s) (seq 5 after 2)"]
    assert rx.lost == {"PHF_UAV_1": 2}
    # UAV 1's path still completes from a later repeat's pages.
    assert rx.paths[1][0] == 8 and len(rx.paths[1][1]) == len(rx.paths[0][1])


def test_listener_reports_a_channel_that_lost_everything(T, tmp_path):
    """A UAV channel of which nothing arrives has no seq gap to show: the
    listener used to print no LOST line at all for it (UAVs 4 and 5 of a
    new user's six).  Now each round without a message on a slot's channel
    is reported, and the UAVs left without their path at the end."""
    log = tmp_path / "rate.lcmlog"
    r = run_pub(SCENARIO, "--url", f"file://{log}?mode=w", "--rate", "20", "--count", "3", "--plan-id", "8", "-q")
    assert r.returncode == 0, r.stderr
    events = list(L.read_log(log))
    lines = []
    rx = L.Receiver(T, out=lines.append)
    for _, _, c, d in events:
        if c != "PHF_UAV_2":
            rx.handle(c, d)
    assert [ln for ln in lines if ln.startswith("LOST")] == [
        "LOST PHF_UAV_2 everything since formation seq 0 (no message for a whole round)",
        "LOST PHF_UAV_2 everything since formation seq 1 (no message for a whole round)"]
    assert rx.silent == {"PHF_UAV_2": 2} and rx.lost == {}
    assert rx.missing() == [(2, 8, 0, None)]
    # The same from the command line, with --complete: exit 1 and the UAV named.
    cut = tmp_path / "cut.lcmlog"
    with open(cut, "wb") as f:
        for num, ts, c, d in events:
            if c != "PHF_UAV_2":
                f.write(struct.pack(">IqqiI", L.LOG_SYNC, num, ts, len(c), len(d)) + c.encode() + d)
    r = subprocess.run([sys.executable, str(LISTENER), "--types", str(TYPES_DIR), "--log", str(cut), "--complete"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1, r.stderr
    assert "INCOMPLETE UAV 2 plan=8: 0 of ? pages" in r.stdout
    r = subprocess.run([sys.executable, str(LISTENER), "--types", str(TYPES_DIR), "--log", str(log), "--complete"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.count(" complete samples=") == 3 and "INCOMPLETE" not in r.stdout


@pytest.mark.parametrize("cut", [1, 20, 27, 40, 500])
def test_listener_log_with_a_truncated_last_event(T, tmp_path, cut):
    """An lcm-logger killed while writing leaves a partial last event: the
    listener warns and keeps every event before it (it died with a
    traceback).  cut: bytes of the last event left (header is 28)."""
    log = tmp_path / "a.lcmlog"
    r = run_pub(SCENARIO, "--url", f"file://{log}?mode=w", "--plan-id", "3", "-q")
    assert r.returncode == 0, r.stderr
    events = list(L.read_log(log))
    data = log.read_bytes()
    last = events[-1]
    last_size = 28 + len(last[2]) + len(last[3])
    assert cut < last_size
    short = tmp_path / "short.lcmlog"
    short.write_bytes(data[:len(data) - last_size + cut])
    warned = []
    assert list(L.read_log(short, warn=warned.append)) == events[:-1]
    assert len(warned) == 1 and "a killed logger?" in warned[0] and f"{len(events) - 1} event(s) read" in warned[0]
    r = subprocess.run([sys.executable, str(LISTENER), "--types", str(TYPES_DIR), "--log", str(short)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr and "warning:" in r.stderr and "partial one ignored" in r.stderr
    assert r.stdout.count(" complete samples=") == 2             # UAVs 0 and 1; UAV 2 lacks its last page
    assert "INCOMPLETE UAV 2 plan=3" in r.stdout
    # A bad sync word is an error, not a traceback either.
    bad = tmp_path / "bad.lcmlog"
    bad.write_bytes(b"\0" * 40)
    r = subprocess.run([sys.executable, str(LISTENER), "--types", str(TYPES_DIR), "--log", str(bad)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "bad sync word" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("edit,where", [
    ("empty0", "uavs[0].samples: 0 sample(s), but the plan has"),      # the new user's file
    ("empty1", "uavs[1].samples: 0 sample(s), but the plan has"),
    ("one1", "uavs[1].samples: 1 sample(s)"),
    ("short2", "uavs[2].samples: 970 samples, uavs[0] has 971"),
    ("shift1", "uavs[1].samples: sample 5 at t = "),
    ("t0", "uavs[0].samples: the first sample's t must be 0"),
    ("no_segments", "uavs[0].samples: samples, but no segments"),
])
def test_plan_file_inconsistent_samples_refused(plan, tmp_path, edit, where):
    """A phf-plan/1 file with a path in which a UAV has no samples (or other
    samples than the others) was published as an "ok" plan, that UAV with
    an empty path (and dt and V_f 0 when it was UAV 0).  phf-plan never
    writes such a file (empty samples only without a path): refused, exit
    2, nothing published."""
    _, doc = plan
    doc = json.loads(json.dumps(doc))
    u = doc["uavs"]
    if edit.startswith("empty"):
        u[int(edit[-1])]["samples"] = []
    elif edit == "one1":
        u[1]["samples"] = u[1]["samples"][:1]
    elif edit == "short2":
        u[2]["samples"] = u[2]["samples"][:-1]
    elif edit == "shift1":
        u[1]["samples"][5][0] += 0.25
    elif edit == "t0":
        for x in u:
            x["samples"][0][0] = 0.5
    else:
        doc["segments"] = []
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    log = tmp_path / "x.lcmlog"
    r = run_pub("--plan", bad, "--url", f"file://{log}?mode=w")
    assert r.returncode == 2, r.stderr
    assert where in r.stderr, r.stderr
    assert not log.exists()
    # Without a path (no segments) and without samples: a no-path plan, published.
    if edit == "no_segments":
        for x in u:
            x["samples"] = []
        bad.write_text(json.dumps(doc))
        r = run_pub("--plan", bad, "--url", f"file://{log}?mode=w")
        assert r.returncode == 0 and "(no path)" in r.stderr, r.stderr


# ---- Fingerprints: doc/LCM.md's table, lcm-gen's rule, the generated code -------
PRIMITIVE = {"int8_t", "int16_t", "int32_t", "int64_t", "byte", "float", "double", "string", "boolean"}


def _lcm_members(text):
    """(type, name, [dimension]) of a struct's members (constants left out)."""
    text = re.sub(r"//[^\n]*", "", text)
    members = []
    for decl in text[text.index("{") + 1:text.rindex("}")].split(";"):
        decl = decl.strip()
        if decl and not decl.startswith("const"):
            typ, name, dims = re.match(r"(\w+)\s+(\w+)\s*((?:\[[^\]]+\]\s*)*)$", decl).groups()
            members.append((typ, name, [d.strip() for d in re.findall(r"\[([^\]]+)\]", dims)]))
    return members


def _hash_update(v, c):
    """lcm-gen: v = ((v << 8) ^ (v >> 55)) + c on a signed int64 (>> arithmetic)."""
    v = (((v << 8) ^ (v >> 55)) + c) % 2**64
    return v - 2**64 if v >= 2**63 else v


def _hash_string(v, s):
    v = _hash_update(v, len(s))
    for ch in s:
        v = _hash_update(v, ord(ch))
    return v


def _base_hash(members):
    v = 0x12345678
    for typ, name, dims in members:
        v = _hash_string(v, name)
        if typ in PRIMITIVE:
            v = _hash_string(v, typ)
        v = _hash_update(v, len(dims))
        for d in dims:
            v = _hash_update(v, 0 if d.isdigit() else 1)     # LCM_CONST 0, LCM_VAR 1
            v = _hash_string(v, d)
    return v % 2**64


def _fingerprint(types, name, parents=()):
    if name in parents:
        return 0
    h = _base_hash(types[name])
    for typ, _, _ in types[name]:
        if typ not in PRIMITIVE:
            h += _fingerprint(types, typ, parents + (name,))
    h %= 2**64
    return ((h << 1) + (h >> 63)) % 2**64


def test_doc_fingerprints_are_the_generated_ones(T, tmp_path):
    """doc/LCM.md's table of base hashes and wire fingerprints: recomputed
    here from lcm/phf/*.lcm by lcm-gen's rule, equal to the generated
    Python's _get_packed_fingerprint(), the generated C's constant, and the
    first 8 bytes of what the publisher sends."""
    doc = (REPO / "doc" / "LCM.md").read_text()
    rows = re.findall(r"^\| `phf\.(\w+)` \| `0x([0-9a-f]{16})` \| `0x([0-9a-f]{16})` \|", doc, re.M)
    types = {p.stem: _lcm_members(p.read_text()) for p in (REPO / "lcm" / "phf").glob("*.lcm")}
    assert sorted(n for n, _, _ in rows) == sorted(types)
    for name, base, wire in rows:
        base, wire = int(base, 16), int(wire, 16)
        assert _base_hash(types[name]) == base, name
        assert _fingerprint(types, name) == wire, name
        assert getattr(T, name)._get_packed_fingerprint() == wire.to_bytes(8, "big"), name
        c = (GEN_C_DIR / f"phf_{name}.c").read_text()
        assert f"(uint64_t)0x{base:016x}LL" in c, name
    fp = {name: int(wire, 16).to_bytes(8, "big") for name, _, wire in rows}
    log = tmp_path / "a.lcmlog"
    assert run_pub(SCENARIO, "--url", f"file://{log}?mode=w", "-q").returncode == 0
    for _, _, c, d in L.read_log(log):
        assert d[:8] == fp["formation_path_t" if c == "PHF_FORMATION" else "uav_path_t"]


ARM_GCC = shutil.which("arm-none-eabi-gcc")


@pytest.mark.skipif(ARM_GCC is None, reason="arm-none-eabi-gcc not installed")
def test_firmware_encode_links_without_heap_or_libc(tmp_path):
    """tests/lcm/fw_encode.c with the generated C, for Cortex-M7, linked with
    -nostdlib and --gc-sections: nothing undefined, so encoding needs no
    malloc, no libc and no liblcm (the decoders, which do allocate, are
    dropped)."""
    inc = tmp_path / "inc" / "lcm"
    inc.mkdir(parents=True)
    shutil.copy("/usr/include/lcm/lcm_coretypes.h", inc)   # header-only inline helpers
    flags = ["-mcpu=cortex-m7", "-mthumb", "-mfpu=fpv5-d16", "-mfloat-abi=hard", "-Os", "-std=c99",
             "-ffunction-sections", "-fdata-sections", "-Wall", "-Wno-unused-parameter",
             f"-I{tmp_path / 'inc'}", f"-I{GEN_C_DIR}"]
    objs = []
    for src in [REPO / "tests" / "lcm" / "fw_encode.c", *sorted(GEN_C_DIR.glob("phf_*.c"))]:
        obj = tmp_path / (src.stem + ".o")
        subprocess.run([ARM_GCC, *flags, "-c", str(src), "-o", str(obj)], check=True, timeout=60)
        objs.append(str(obj))
    elf = tmp_path / "fw.elf"
    r = subprocess.run([ARM_GCC, *flags, "-nostdlib", "-nostartfiles", "-Wl,--gc-sections", "-Wl,-e,fw_entry",
                        *objs, "-o", str(elf), "-lgcc"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    nm = shutil.which("arm-none-eabi-nm")
    undefined = subprocess.run([nm, "-u", str(elf)], capture_output=True, text=True, check=True).stdout.split()
    assert undefined == []
    syms = subprocess.run([nm, str(elf)], capture_output=True, text=True, check=True).stdout
    assert "phf_uav_path_t_encode" in syms and "phf_formation_path_t_encode" in syms
    assert "malloc" not in syms and "free" not in syms and "decode" not in syms


# ---- Inside a network namespace: udpm with ttl=0 on `lo` only ----------------------
def _netns_reason():
    if shutil.which("unshare") is None or shutil.which("ip") is None:
        return "unshare or ip not installed"
    try:
        r = subprocess.run(["unshare", "--net", "sh", "-c", "ip link set lo up && ip route add 224.0.0.0/4 dev lo"],
                           capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired) as e:
        return f"unshare --net failed: {e}"
    if r.returncode != 0:
        return f"network namespaces not permitted here: {r.stderr.strip() or r.returncode}"
    return None


NETNS_REASON = _netns_reason() if PUB.exists() else "not built"
needs_netns = pytest.mark.skipif(NETNS_REASON is not None, reason=str(NETNS_REASON))
needs_logger = pytest.mark.skipif(LCM_LOGGER is None, reason="lcm-logger (liblcm-bin) not installed")


def in_netns(script, env, timeout=90):
    """Runs the shell script in a fresh network namespace holding only `lo`
    (up, with the multicast route): publisher and listeners all inside."""
    pre = "set -eu\nip link set lo up\nip route add 224.0.0.0/4 dev lo\n"
    r = subprocess.run(["unshare", "--net", "sh", "-c", pre + script], capture_output=True, text=True,
                       env=env, timeout=timeout)
    assert r.returncode == 0, f"stdout:\n{r.stdout}\nstderr:\n{r.stderr}"
    return r


@needs_netns
@needs_logger
def test_udpm_inside_network_namespace(T, plan, tmp_path):
    _, doc = plan
    log, out = tmp_path / "udpm.lcmlog", tmp_path / "listener.txt"
    listen = (f'"$PY" "$LISTENER" --types "$TYPES" --url "$URL" --count 2 --timeout 20 > "$OUT" & LST=$!\n'
              if lcm is not None else "LST=\n")
    script = (
        '"$LOGGER" -q -f --lcm-url="$URL" "$LOG" & LOGGER_PID=$!\n' + listen +
        "sleep 1\n"
        'timeout 30 "$PUB" "$SCENARIO" --url "$URL" --rate 4 --count 4 --plan-id 77 -q\n'
        'if [ -n "$LST" ]; then wait $LST; fi\n'
        "sleep 0.3\n"
        "kill -INT $LOGGER_PID\nwait $LOGGER_PID || true\n")
    in_netns(script, _env(URL=UDPM_URL, LOG=str(log), OUT=str(out), PY=sys.executable, LISTENER=str(LISTENER),
                          TYPES=str(TYPES_DIR), PUB=str(PUB), SCENARIO=str(SCENARIO), LOGGER=LCM_LOGGER))
    # lcm-logger recorded our types: all four rounds, each the plan.
    msgs = decode_log(T, log)
    check_against_plan(msgs, doc, 77, rounds=4)
    if lcm is not None:   # the listener example, live on udpm
        text = out.read_text()
        assert "FORMATION plan=77 seq=" in text and " new " in text
        for u in doc["uavs"]:
            assert f"UAV {u['slot']} plan=77 complete samples={len(u['samples'])} " in text
        assert "LOST" not in text


@needs_netns
@needs_logger
@pytest.mark.skipif(lcm is None, reason="the Python `lcm` module (PyPI lcm) is needed to send pose updates")
def test_replan_from_pose_inside_network_namespace(T, plan, tmp_path):
    _, doc = plan
    x, y, h, _m = doc["waypoints"][1]          # the formation has reached waypoint 1
    log = tmp_path / "replan.lcmlog"
    sender = tmp_path / "send_pose.py"
    sender.write_text(
        "import os, subprocess, sys, time\n"
        f"sys.path.insert(0, {str(TYPES_DIR)!r})\n"
        "import lcm\nfrom phf_lcm.phf import formation_pose_t\n"
        "lc = lcm.LCM(os.environ['URL'])\n"
        "pub = subprocess.Popen(sys.argv[1:])\n"
        "seq = 0\n"
        "for _ in range(120):\n"          # bounded: 30 s at most
        "    if pub.poll() is not None: break\n"
        "    time.sleep(0.25)\n"
        "    m = formation_pose_t(); m.utime = int(time.time() * 1e6); m.seq = seq; seq += 1\n"
        f"    m.plan_id = 100; m.x = {x!r}; m.y = {y!r}; m.heading = {h!r}\n"
        "    lc.publish('PHF_POSE', m.encode())\n"
        "else:\n    pub.kill()\n"
        "sys.exit(pub.wait(timeout=30))\n")
    script = ('"$LOGGER" -q -f --lcm-url="$URL" "$LOG" & LOGGER_PID=$!\n'
              "sleep 0.5\n"
              'timeout 60 "$PY" "$SENDER" "$PUB" "$SCENARIO" --url "$URL" --replan --replans 1 --budget 800 '
              "--duration 40 --plan-id 100 -q\n"
              "sleep 0.3\n"
              "kill -INT $LOGGER_PID\nwait $LOGGER_PID || true\n")
    in_netns(script, _env(URL=UDPM_URL, LOG=str(log), PY=sys.executable, SENDER=str(sender), PUB=str(PUB),
                          SCENARIO=str(SCENARIO), LOGGER=LCM_LOGGER))
    msgs = decode_log(T, log)
    form = [m for c, m in msgs if c == "PHF_FORMATION"]
    ids = [m.plan_id for m in form]
    assert ids[-1] == 101 and set(ids) <= {100, 101}
    assert all(b.seq == a.seq + 1 for a, b in zip(form, form[1:]))   # one channel, no gap
    new = form[-1]
    assert new.n_segments >= 1
    assert (new.segments[0].x[0], new.segments[0].y[0]) == (x, y)
    assert math.isclose(math.atan2(new.segments[0].y[1] - y, new.segments[0].x[1] - x), h, abs_tol=1e-9)
    assert (new.segments[-1].x[5], new.segments[-1].y[5]) == tuple(doc["segments"][-1]["bezier"][5])
    poses = [c for c, _ in msgs if c == "PHF_POSE"]
    assert poses                                   # the logger saw the update the publisher used
    # Every UAV got the new plan's path, starting at the pose plus its offset.
    for u in doc["uavs"]:
        pages = [m for c, m in msgs if c == f"PHF_UAV_{u['slot']}" and m.plan_id == 101]
        assert pages and pages[0].page == 0
        dx, dy = u["offset"]
        s0 = pages[0].samples[0]
        assert math.isclose(s0.x, x + dx * math.cos(h) - dy * math.sin(h), abs_tol=1e-9)
        assert math.isclose(s0.y, y + dx * math.sin(h) + dy * math.cos(h), abs_tol=1e-9)


SIX_SLOTS = [[0.5, 0.0], [-0.3, 0.4], [-0.3, -0.4], [-0.5, 0.1], [0.2, 0.3], [0.2, -0.3]]
SIX_DT = 0.25     # s: 3882 samples, 31 pages per UAV, 187 messages (1.3 MB) a round


@needs_netns
@needs_logger
@pytest.mark.skipif(lcm is None, reason="the Python `lcm` module (PyPI lcm) is needed to receive live")
def test_six_uavs_small_dt_every_path_complete_over_udpm(T, tmp_path):
    """The new user's loss, for real: six UAVs at dt 0.25 s, two rounds on
    udpm inside the namespace, at the default pace.  Three receivers at
    once: the listener (--complete), a receiver (the listener's Receiver
    class) that writes every UAV's reassembled path, and lcm-logger.
    Every UAV's path must be complete and equal, sample for sample, to
    phf-plan's for the same scenario and dt; the logger must have every
    message of both rounds.  The old publisher sent a round as one burst
    (UAV after UAV, page after page): the receivers' buffers (LCM's queue
    of 30 messages a subscription, the kernel's ~200 kB) overflowed at the
    same place every round, so UAVs 3-5 never completed (and the logger
    got about 30 of 187 messages)."""
    sc = json.loads(SCENARIO.read_text())
    sc["formation"]["slots"] = SIX_SLOTS
    scen = tmp_path / "six.json"
    scen.write_text(json.dumps(sc))
    planned = tmp_path / "six_plan.json"
    r = subprocess.run([str(PHF_PLAN), str(scen), "--dt", str(SIX_DT), "-o", str(planned), "-q"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    doc = json.loads(planned.read_text())
    assert len(doc["uavs"]) == 6 and all(len(u["samples"]) > 30 * 128 for u in doc["uavs"])
    log, out, dump, done = (tmp_path / n for n in ("six.lcmlog", "listener.txt", "paths.json", "done"))
    receiver = tmp_path / "receive.py"
    receiver.write_text(
        "import importlib.util, json, os, sys, time\n"
        "import lcm\n"
        "spec = importlib.util.spec_from_file_location('lcm_listener', os.environ['LISTENER'])\n"
        "L = importlib.util.module_from_spec(spec); spec.loader.exec_module(L)\n"
        "T = L.load_types(os.environ['TYPES'])\n"
        "lines = []\n"
        "rx = L.Receiver(T, out=lines.append)\n"
        "lc = lcm.LCM(os.environ['URL'])\n"
        "lc.subscribe('PHF_.*', lambda c, d: rx.handle(c, d))\n"
        "end = time.monotonic() + 40\n"
        "while time.monotonic() < end and not os.path.exists(os.environ['DONE']):\n"
        "    lc.handle_timeout(100)\n"
        "while lc.handle_timeout(300) > 0:\n"      # what is still queued
        "    pass\n"
        "paths = {s: [p, [[x.t, x.x, x.y, x.heading, x.speed, x.turn_rate] for x in smp]]\n"
        "         for s, (p, smp) in rx.paths.items()}\n"
        "json.dump({'paths': paths, 'lost': rx.lost, 'silent': rx.silent, 'lines': lines,\n"
        "           'formation_msgs': rx.formation_msgs}, open(os.environ['DUMP'], 'w'))\n")
    script = (
        '"$LOGGER" -q -f --lcm-url="$URL" "$LOG" & LOGGER_PID=$!\n'
        '"$PY" "$LISTENER" --types "$TYPES" --url "$URL" --complete --timeout 40 > "$OUT" & LST=$!\n'
        '"$PY" "$RECEIVER" & RCV=$!\n'
        "sleep 1.5\n"
        'timeout 60 "$PUB" "$SCEN" --url "$URL" --dt "$DT" --rate 2 --count 2 --plan-id 66 -q\n'
        "sleep 0.5\n"
        'touch "$DONE"\n'
        "LST_RC=0; wait $LST || LST_RC=$?\n"
        "wait $RCV\n"
        "kill -INT $LOGGER_PID\nwait $LOGGER_PID || true\n"
        'echo "listener exit $LST_RC"\n')
    r = in_netns(script, _env(URL=UDPM_URL, LOG=str(log), OUT=str(out), PY=sys.executable, LISTENER=str(LISTENER),
                              TYPES=str(TYPES_DIR), PUB=str(PUB), SCEN=str(scen), LOGGER=LCM_LOGGER,
                              RECEIVER=str(receiver), DUMP=str(dump), DONE=str(done), DT=str(SIX_DT)),
                 timeout=150)
    got = json.loads(dump.read_text())
    text = out.read_text()
    msgs = [(c, m) for c, m in decode_log(T, log) if c.startswith("PHF_")]   # not LCM_SELF_TEST
    per_round = 1 + sum(max(1, -(-len(u["samples"]) // 128)) for u in doc["uavs"])
    report = (f"receiver: {sorted(got['paths'])} complete, lost {got['lost']}, silent {got['silent']}; "
              f"logger {len(msgs)} of {2 * per_round} messages; listener:\n{text[-2000:]}")
    # The receiver: every UAV's whole path, the plan's samples bit for bit.
    assert sorted(got["paths"]) == [str(u["slot"]) for u in doc["uavs"]], report
    for u in doc["uavs"]:
        plan_id, samples = got["paths"][str(u["slot"])]
        assert plan_id == 66 and samples == u["samples"], report
    # The listener: six complete lines, nothing incomplete, exit 0.
    for u in doc["uavs"]:
        assert f"UAV {u['slot']} plan=66 complete samples={len(u['samples'])} " in text, report
    assert "INCOMPLETE" not in text and "listener exit 0" in r.stdout, report
    # lcm-logger: both rounds, every message (the pages of a round in the order of doc/LCM.md).
    assert len(msgs) == 2 * per_round, report
    check_against_plan(msgs, doc, 66, rounds=2)
