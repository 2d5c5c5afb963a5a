"""phf bindings: loading, ABI and layout checks, status -> exceptions, maths."""
import ctypes
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "bindings" / "python"))
import phf  # noqa: E402
from phf import _lib  # noqa: E402


def _run_import(env_extra, code="import phf; print(phf.LIB.path)"):
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "bindings" / "python")
    env.update(env_extra)
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60)


def test_version_and_abi():
    assert phf.abi_version() == _lib.ABI_VERSION
    assert phf.version().count(".") == 2
    assert Path(phf.LIB.path).exists()
    # every module the library exports passed its size check
    for name, size in phf.LIB.sizes.items():
        if size is not None:
            assert size == ctypes.sizeof(_lib.LAYOUTS[name]), name
    assert {"formation", "delaunay", "graph"} <= phf.LIB.modules


def test_status_names_round_trip():
    for name, code in phf.STATUS_CODES.items():
        assert phf.status_name(code) == name
        assert phf.status_str(code)
    assert phf.status_name(-1234) != "PHF_OK"


def test_abi_mismatch_refused(monkeypatch):
    monkeypatch.setattr(_lib, "ABI_VERSION", _lib.ABI_VERSION + 1)
    with pytest.raises(ImportError, match="ABI version"):
        _lib.load(phf.LIB.path)


def test_size_mismatch_refused(monkeypatch):
    class Bigger(ctypes.Structure):
        _fields_ = _lib.Formation._fields_ + [("extra", ctypes.c_double)]
    layouts = dict(_lib.LAYOUTS, formation=Bigger)
    monkeypatch.setattr(_lib, "LAYOUTS", layouts)
    with pytest.raises(ImportError, match="formation: library 344 bytes, binding 352|formation: library"):
        _lib.load(phf.LIB.path)


def _swap_fields(monkeypatch, cls_name, layout, a, b):
    """Installs a mirror of the same size with fields a and b swapped."""
    cls = getattr(_lib, cls_name)
    fields = list(cls._fields_)
    names = [f[0] for f in fields]
    i, j = names.index(a), names.index(b)
    fields[i], fields[j] = fields[j], fields[i]
    swapped = type("Swapped" + cls_name, (ctypes.Structure,), {"_fields_": fields})
    assert ctypes.sizeof(swapped) == ctypes.sizeof(cls)
    monkeypatch.setattr(_lib, cls_name, swapped)
    if layout is not None:      # a struct without a layout query of its own
        monkeypatch.setattr(_lib, "LAYOUTS", dict(_lib.LAYOUTS, **{layout: swapped}))


@pytest.mark.parametrize("cls_name, layout, a, b", [
    ("Formation", "formation", "speed", "safety_radius"),
    ("Delaunay", "delaunay", "n_triangles", "n_edges"),
    ("Ph5", "ph5", "sigma", "knum"),
    ("PlanSettings", "plan_settings", "w_length", "w_radar"),
    ("PlanResult", "plan_result", "n_graph", "n_waypoints"),
    ("UavSample", None, "x", "y"),
])
def test_offset_mismatch_refused(monkeypatch, cls_name, layout, a, b):
    """Same size, two fields swapped: only the behavioural probes can see it."""
    module = {"formation": "formation", "delaunay": "delaunay", "ph5": "ph", "plan_settings": "plan",
              "plan_result": "plan", None: "plan"}[layout]
    if not phf.available(module):
        pytest.skip("module %s is not in this libphf yet" % module)
    _swap_fields(monkeypatch, cls_name, layout, a, b)
    with pytest.raises(ImportError, match="field layout check failed for module %s" % module):
        _lib.load(phf.LIB.path)


def test_import_refuses_other_capacities():
    """PHF_CAPACITIES that contradict the library's own capacities: refused."""
    r = _run_import({"PHF_LIBRARY": phf.LIB.path, "PHF_CAPACITIES": "PHF_MAX_SLOTS=4"})
    assert r.returncode != 0
    assert "ImportError" in r.stderr and "PHF_MAX_SLOTS" in r.stderr


LIB_CAPS = dict(max_slots=4, max_obstacles=100, max_radars=7, dt_max_points=200, dt_max_triangles=406,
                dt_max_edges=600, max_graph_vertices=60, max_waypoints=10, max_dim=30, max_populations=3,
                max_particles=9, max_generations=77, max_optimizers=5, real_size=8)


def test_capacities_from_the_library():
    caps = _lib.capacities({}, LIB_CAPS)
    assert caps["PHF_MAX_OBSTACLES"] == 100 and caps["PHF_MAX_GENERATIONS"] == 77 and caps["PHF_MAX_SLOTS"] == 4
    assert _lib.capacities({"PHF_CAPACITIES": "PHF_MAX_RADARS=7"}, LIB_CAPS) == caps
    with pytest.raises(ImportError, match="PHF_MAX_RADARS: PHF_CAPACITIES says 8, the library 7"):
        _lib.capacities({"PHF_CAPACITIES": "PHF_MAX_RADARS=8"}, LIB_CAPS)
    with pytest.raises(ImportError, match="double only"):
        _lib.capacities({}, dict(LIB_CAPS, real_size=4))
    with pytest.raises(ImportError, match="max_dim"):
        _lib.capacities({}, dict(LIB_CAPS, max_dim=31))
    if _lib.library_capacities(phf.LIB.cdll) is not None:
        lib = _lib.library_capacities(phf.LIB.cdll)
        assert _lib.capacities({}, lib) == phf.CAPACITIES
        assert lib["max_slots"] == _lib.MAX_SLOTS and lib["max_generations"] == _lib.MAX_GENERATIONS


def test_capacities_without_the_library_query(tmp_path):
    """An older library (no phf_get_capacities): phf_config.h of $PHF_INCLUDE, then PHF_CAPACITIES."""
    cfg = (REPO / "include" / "phf" / "phf_config.h").read_text()
    assert "#define PHF_MAX_RADARS 32" in cfg
    (tmp_path / "phf").mkdir()
    (tmp_path / "phf" / "phf_config.h").write_text(cfg.replace("#define PHF_MAX_RADARS 32", "#define PHF_MAX_RADARS 31"))
    env = {"PHF_INCLUDE": str(tmp_path)}
    assert _lib.capacities(env, None)["PHF_MAX_RADARS"] == 31
    assert _lib.capacities(dict(env, PHF_CAPACITIES="PHF_MAX_RADARS=5, -DPHF_MAX_SLOTS=2"), None)["PHF_MAX_SLOTS"] == 2
    assert _lib.capacities({"PHF_INCLUDE": str(tmp_path / "none")}, None) == _lib._DEFAULT_CAPACITIES


def test_import_bad_capacities_text():
    r = _run_import({"PHF_LIBRARY": phf.LIB.path, "PHF_CAPACITIES": "PHF_MAX_NOTHING=3"})
    assert r.returncode != 0 and "PHF_CAPACITIES" in r.stderr


def test_import_missing_library():
    r = _run_import({"PHF_LIBRARY": "/nonexistent/libphf.so"})
    assert r.returncode != 0 and "ImportError" in r.stderr and "/nonexistent/libphf.so" in r.stderr


def test_import_finds_library_from_env():
    r = _run_import({"PHF_LIBRARY": phf.LIB.path})
    assert r.returncode == 0 and r.stdout.strip() == phf.LIB.path


def test_error_classes():
    e = phf.error_for(phf.STATUS_CODES["PHF_E_BAD_ARG"], "phf_x")
    assert isinstance(e, phf.BadArgError) and isinstance(e, ValueError) and isinstance(e, phf.PhfError)
    assert e.status == "PHF_E_BAD_ARG" and e.code == -2 and "phf_x" in str(e)
    assert isinstance(phf.error_for(-8), LookupError)
    assert type(phf.error_for(-999)) is phf.PhfError


def test_math_against_numpy():
    x = np.linspace(-20, 20, 4001)
    assert np.max(np.abs(phf.sin(x) - np.sin(x))) <= 4e-16 * 20
    assert np.max(np.abs(phf.cos(x) - np.cos(x))) <= 4e-16 * 20
    y = np.linspace(-3, 3, 61)
    yy, xx = np.meshgrid(y, y)
    assert np.max(np.abs(phf.atan2(yy, xx) - np.arctan2(yy, xx))) <= 1e-15
    w = phf.wrap_angle(x)
    assert np.all(w > -math.pi) and np.all(w <= math.pi)
    assert np.max(np.abs(np.sin(w) - np.sin(x))) < 1e-13
    assert isinstance(phf.sin(0.5), float)


# ---- every member of every mirrored struct, against the headers and the C compiler ----
def test_a_member_in_the_tail_padding_is_refused(monkeypatch):
    """phf_plan_settings.uniform_start (an int after n_warm_start) fits in the
    struct's tail padding: a mirror without it has the library's size and
    passes the probes, so only the check against the headers' members sees
    it (spec.settings.uniform_start = 1 once did nothing at all)."""
    fields = [f for f in _lib.PlanSettings._fields_ if f[0] != "uniform_start"]
    assert len(fields) == len(_lib.PlanSettings._fields_) - 1
    short = type("PlanSettings", (ctypes.Structure,), {"_fields_": fields})
    assert ctypes.sizeof(short) == ctypes.sizeof(_lib.PlanSettings)
    monkeypatch.setattr(_lib, "PlanSettings", short)
    monkeypatch.setattr(_lib, "LAYOUTS", dict(_lib.LAYOUTS, plan_settings=short))
    with pytest.raises(ImportError, match=r"phf_plan_settings \(PlanSettings\): the mirror lacks uniform_start"):
        _lib.load(phf.LIB.path)


def test_renamed_or_reordered_members_are_refused(monkeypatch):
    fields = list(_lib.Waypoint._fields_)
    fields[3], fields[4] = fields[4], fields[3]            # m and kappa: same type, same size
    monkeypatch.setattr(_lib, "Waypoint", type("Waypoint", (ctypes.Structure,), {"_fields_": fields}))
    with pytest.raises(ImportError, match=r"phf_waypoint \(Waypoint\): members in another order"):
        _lib.load(phf.LIB.path)


def test_import_checks_the_headers_of_the_source_tree():
    """The import-time check finds the headers and reads every mirrored
    struct from them (a struct it could not read would go unchecked)."""
    inc = _lib.include_dir({}, phf.LIB.path)
    assert inc is not None and (inc / "phf" / "phf_plan.h").is_file()
    fields = _lib.header_struct_fields(inc)
    assert set(_lib.C_STRUCTS.values()) <= set(fields)
    assert fields["phf_plan_settings"][-1] == "uniform_start"
    assert _lib.check_fields(fields) == []


def _c_layouts(tmp_path):
    """{C struct: (size, [(member, offset, size, nested)])} of every mirrored
    struct, from the DWARF of a program compiled with the library's
    capacities (gdb's Python API), nested anonymous structs included."""
    cc, gdb = shutil.which("cc") or shutil.which("gcc"), shutil.which("gdb")
    if not cc or not gdb:
        pytest.skip("needs a C compiler and gdb")
    names = sorted(set(_lib.C_STRUCTS.values()) | {"phf_capacities"})
    src = tmp_path / "layouts.c"
    src.write_text('#include "phf/phf.h"\n' + "".join("%s v_%s;\n" % (n, n) for n in names)
                   + "int main(void) { return 0; }\n")
    caps = ["-D%s=%d" % (k, v) for k, v in phf.CAPACITIES.items()]
    exe = tmp_path / "layouts"
    subprocess.run([cc, "-g", "-std=c99", "-I", str(REPO / "include"), *caps, str(src), "-o", str(exe)],
                   check=True, capture_output=True, timeout=120)
    script = tmp_path / "dump.py"
    script.write_text('''
import gdb, json
def members(t):
    t = t.strip_typedefs()
    out = []
    for f in t.fields():
        ft = f.type.strip_typedefs()
        nested = members(ft) if ft.code == gdb.TYPE_CODE_STRUCT and not f.type.name else None
        out.append([f.name, f.bitpos // 8, f.type.sizeof, nested])
    return out
names = %r
print("JSON" + json.dumps({n: [gdb.lookup_type(n).sizeof, members(gdb.lookup_type(n))] for n in names}))
''' % names)
    r = subprocess.run([gdb, "-batch", "-nx", "-x", str(script), str(exe)], capture_output=True, text=True,
                       timeout=120)
    line = [ln for ln in r.stdout.splitlines() if ln.startswith("JSON")]
    if r.returncode != 0 or not line:
        pytest.skip("gdb could not read the program's types: %s" % r.stderr[-300:])
    import json
    return json.loads(line[0][4:])


def _compare(cls, size, members, where):
    wrong = []
    if ctypes.sizeof(cls) != size:
        wrong.append("%s: C %d bytes, mirror %d" % (where, size, ctypes.sizeof(cls)))
    have = [(f[0][:-1] if f[0].endswith("_") else f[0], f[1]) for f in cls._fields_]
    if [m[0] for m in members] != [h[0] for h in have]:
        wrong.append("%s: C members %s, mirror %s" % (where, [m[0] for m in members], [h[0] for h in have]))
        return wrong
    for (name, off, msize, nested), (pyname, ptype) in zip(members, have):
        field = getattr(cls, cls._fields_[[h[0] for h in have].index(name)][0])
        if field.offset != off or field.size != msize:
            wrong.append("%s.%s: C offset %d size %d, mirror offset %d size %d"
                         % (where, name, off, msize, field.offset, field.size))
        if nested is not None:
            wrong += _compare(ptype, msize, nested, "%s.%s" % (where, name))
    return wrong


def test_every_member_offset_matches_the_c_compiler(tmp_path):
    """Every member of every mirrored struct (nested ones too): the same
    name, order, offset and size as the C compiler lays it out, with this
    library's capacities.  The library has no offset table of its own to
    compare with at import (see _lib.check_layouts)."""
    layouts = _c_layouts(tmp_path)
    wrong = []
    for py, cname in _lib.C_STRUCTS.items():
        wrong += _compare(getattr(_lib, py), *layouts[cname], where="%s (%s)" % (cname, py))
    size, members = layouts["phf_capacities"]
    if [m[0] for m in members] != [f for f, _ in _lib._CAPACITY_FIELDS]:
        wrong.append("phf_capacities: C %s, _CAPACITY_FIELDS %s" % ([m[0] for m in members],
                                                                    [f for f, _ in _lib._CAPACITY_FIELDS]))
    assert all(m[2] == 4 and m[1] == 4 * i for i, m in enumerate(members)) and size <= 64 * 4
    assert not wrong, "\n".join(wrong)


def test_the_import_time_header_reader_sees_every_member(tmp_path):
    """The header reader the import relies on names exactly the members the
    compiler sees, for every mirrored struct."""
    layouts = _c_layouts(tmp_path)
    fields = _lib.header_struct_fields(REPO / "include")
    for cname, (_, members) in layouts.items():
        assert fields.get(cname) == [m[0] for m in members], cname


def test_installed_package_finds_the_system_library(tmp_path):
    """The documented last resort: a package outside the source tree (as
    `pip install bindings/python` puts it) and libphf installed with `make
    install PREFIX=...`, found by the dynamic loader through LD_LIBRARY_PATH
    alone.  find_library gives a bare soname ("libphf.so.4"), which once
    went through Path.exists() and was never opened.  The library is then
    known by its real path, and the mirrors are checked against the
    headers installed beside it."""
    prefix, site = tmp_path / "prefix", tmp_path / "site"
    build = Path(phf.LIB.path).resolve().parent.parent
    subprocess.run(["make", "-s", "-C", str(REPO), "install", "PREFIX=%s" % prefix, "BUILD=%s" % build],
                   check=True, capture_output=True, timeout=300)
    shutil.copytree(REPO / "bindings" / "python" / "phf", site / "phf",
                    ignore=shutil.ignore_patterns("__pycache__"))
    env = {k: v for k, v in os.environ.items() if k not in ("PHF_LIBRARY", "PHF_INCLUDE", "PYTHONPATH",
                                                            "LD_LIBRARY_PATH", "PHF_NLOPT_LIBRARY")}
    env.update(PYTHONPATH=str(site), LD_LIBRARY_PATH=str(prefix / "lib"))
    code = ("import phf, phf._lib as L, os; print(phf.LIB.path); print(L.include_dir(os.environ, phf.LIB.path)); "
            "print(phf.version(), phf.kappa_max({'slots': [[0.5, 0]], 'safety_radius': 0.6, 'speed': 100, "
            "'uav': {'speed_min': 80, 'speed_max': 125, 'turn_rate_max': 0.1}}))")
    r = subprocess.run([sys.executable, "-c", code], env=env, cwd=str(tmp_path), capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    path, inc, last = r.stdout.splitlines()
    assert Path(path) == prefix / "lib" / ("libphf.so.%d" % phf.abi_version())
    assert Path(inc) == prefix / "include"
    assert last.split()[0] == phf.version()
    import ctypes.util
    if ctypes.util.find_library("phf") is None:      # no libphf of the system's own: then none is found
        env.pop("LD_LIBRARY_PATH")
        r = subprocess.run([sys.executable, "-c", "import phf"], env=env, cwd=str(tmp_path), capture_output=True,
                           text=True, timeout=60)
        assert r.returncode != 0 and "libphf not found" in r.stderr and "LD_LIBRARY_PATH" in r.stderr
