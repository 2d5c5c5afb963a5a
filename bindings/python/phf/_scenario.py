"""The strict phf-scenario/1 reader (/work/shared/FORMATS.md), in Python.

It follows the phf-plan CLI's reader (tools/phf-plan/scenario_json.c) rule for
rule and message for message: the first problem is reported as
``"json.path: reason"`` in a ValueError.
"""
import difflib
import json
import math
from pathlib import Path

from . import _lib as L

EXACT_INT_MAX = 9007199254740992.0
NAME_MAX = 1024


class ScenarioError(ValueError):
    """A scenario that breaks FORMATS.md; ``path`` is the JSON path ("" for
    the whole document, None for text that is not JSON at all)."""

    def __init__(self, path, reason):
        self.path = path
        self.reason = reason
        super().__init__(reason if path is None else "%s: %s" % (path or "(document)", reason))


def _g(v):
    """v for a human: the shortest %.Ng (N <= 17) that reads back as v (0.6,
    not 0.59999999999999998), without an exponent below 1e16 (80, not
    8e+01), as the CLI's reader says it (scenario_json.c num())."""
    for p in range(1, 18):
        s = "%.*g" % (p, v)
        if float(s) == v:
            break
    if "e+" in s and int(s.split("e+")[1]) < 16:
        s = "%.*g" % (int(s.split("e+")[1]) + 1, v)
    return s


def _type_name(v):
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, (int, float)):
        return "a number"
    if isinstance(v, str):
        return "a string"
    if v is None:
        return "null"
    if isinstance(v, list):
        return "an array"
    if isinstance(v, dict):
        return "an object"
    return "an invalid value"


def _key(path, key):
    return "%s.%s" % (path, key) if path else key


class _DupDict(dict):
    """An object with a duplicate key: its pairs in document order."""
    pairs = ()


class _BadConstant(Exception):
    pass


def _pairs(pairs):
    out = {}
    for k, v in pairs:
        if k in out:
            d = _DupDict(pairs)
            d.pairs = pairs
            return d
        out[k] = v
    return out


def _bad_constant(name):
    raise _BadConstant(name)


def _find_duplicate(v, path):
    """Path of the first duplicate key, in the order cJSON's reader checks."""
    if isinstance(v, dict):
        pairs = v.pairs if isinstance(v, _DupDict) else list(v.items())
        seen = set()
        for k, c in pairs:
            sub = _key(path, k)
            if k in seen:
                return sub
            seen.add(k)
            found = _find_duplicate(c, sub)
            if found is not None:
                return found
    elif isinstance(v, list):
        for i, c in enumerate(v):
            found = _find_duplicate(c, "%s[%d]" % (path, i))
            if found is not None:
                return found
    return None


def _line_col(text, off):
    line = text.count("\n", 0, off) + 1
    col = off - (text.rfind("\n", 0, off) + 1) + 1
    return line, col


def _trailing_comma(text, pos):
    """The offset of the closing bracket at pos whose previous non-space
    character is a comma ("[1, 2,]"), else None; the CLI's reader
    (tools/phf-plan/scenario_json.c) applies the same rule."""
    if pos >= len(text) or text[pos] not in "}]":
        return None
    before = text[:pos].rstrip(" \t\n\r")
    return pos if before.endswith(",") else None


def parse_json(text):
    """JSON text -> Python; duplicate keys, NaN and Infinity are refused
    (ScenarioError, a ValueError)."""
    if "\0" in text:
        line, col = _line_col(text, text.index("\0"))
        raise ScenarioError(None, "malformed JSON: NUL byte at line %d, column %d" % (line, col))
    try:
        doc = json.loads(text, object_pairs_hook=_pairs, parse_constant=_bad_constant)
    except _BadConstant as exc:
        raise ScenarioError(None, "malformed JSON: %s is not a JSON value" % exc.args[0]) from None
    except json.JSONDecodeError as exc:
        bracket = _trailing_comma(text, exc.pos)
        if bracket is not None:
            line, col = _line_col(text, bracket)
            raise ScenarioError(None, "malformed JSON at line %d, column %d: a trailing comma before '%s'"
                                % (line, col, text[bracket])) from None
        if exc.pos >= len(text.rstrip()):
            raise ScenarioError(None, "malformed JSON: unexpected end of input (truncated?) at line %d, "
                                    "column %d" % (exc.lineno, exc.colno)) from None
        raise ScenarioError(None, "malformed JSON at line %d, column %d" % (exc.lineno, exc.colno)) from None
    dup = _find_duplicate(doc, "")
    if dup is not None:
        raise ScenarioError(dup, "duplicate key")
    return doc


def _check_object(obj, path, allowed):
    if not isinstance(obj, dict):
        raise ScenarioError(path, "expected an object, got %s" % _type_name(obj))
    for k in obj:
        if k not in allowed:
            raise ScenarioError(_key(path, k), "unknown key" + _did_you_mean(k, allowed))


def _did_you_mean(key, allowed):
    """' (did you mean "radars"?)' when an allowed key is close to key
    (difflib.get_close_matches), else "".  On the UTF-8 bytes, as the CLI's
    reader (scenario_json.c close_match) compares them."""
    close = difflib.get_close_matches(key.encode("utf-8", "surrogatepass"), [a.encode() for a in allowed], n=1)
    return ' (did you mean "%s"?)' % close[0].decode() if close else ""


def _get(obj, path, key, required):
    if key not in obj:
        if required:
            raise ScenarioError(_key(path, key), "missing (required)")
        return None
    return obj[key]


def _number(v, path):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ScenarioError(path, "expected a number, got %s" % _type_name(v))
    v = float(v) if not isinstance(v, int) or abs(v) < 1e308 else float("inf")
    if not math.isfinite(v):
        raise ScenarioError(path, "not a finite number")
    return v


def _numbers(v, path, n):
    if not isinstance(v, list):
        raise ScenarioError(path, "expected an array of %d numbers, got %s" % (n, _type_name(v)))
    if len(v) != n:
        raise ScenarioError(path, "expected %d numbers, got %d" % (n, len(v)))
    return [_number(x, "%s[%d]" % (path, i)) for i, x in enumerate(v)]


def _integer(v, path, lo, hi, capacity=None):
    x = _number(v, path)
    if math.floor(x) != x:
        raise ScenarioError(path, "must be an integer")
    if x < lo:
        raise ScenarioError(path, "must be >= %s" % _g(lo))
    if x > hi:
        if capacity:
            raise ScenarioError(path, "%s exceeds this build's capacity %s = %s" % (_g(x), capacity, _g(hi)))
        raise ScenarioError(path, "must be <= %s" % _g(hi))
    return int(v) if isinstance(v, int) else int(x)


def _positive(obj, path, key, strict):
    sub = _key(path, key)
    x = _number(_get(obj, path, key, True), sub)
    if not (x > 0.0 if strict else x >= 0.0):
        raise ScenarioError(sub, "must be > 0" if strict else "must be >= 0")
    return x


def _box(v, path, strict):
    b = _numbers(v, path, 4)
    if b[0] > b[2] or (strict and not b[0] < b[2]):
        raise ScenarioError(path, "xmin >= xmax" if strict else "xmin > xmax")
    if b[1] > b[3] or (strict and not b[1] < b[3]):
        raise ScenarioError(path, "ymin >= ymax" if strict else "ymin > ymax")
    return b


def _limits(v, path):
    _check_object(v, path, ("speed_min", "speed_max", "turn_rate_max"))
    lo = _positive(v, path, "speed_min", True)
    hi = _positive(v, path, "speed_max", True)
    w = _positive(v, path, "turn_rate_max", True)
    if not hi > lo:
        raise ScenarioError(_key(path, "speed_max"), "must be > speed_min (%s)" % _g(lo))
    return L.UavLimits(lo, hi, w)


def read_formation(fo, path="formation", validate=None):
    """The `formation` object -> phf_formation (ctypes).  validate: a callable
    taking the struct and returning a status message or None."""
    _check_object(fo, path, ("slots", "safety_radius", "speed", "uav"))
    slots = _get(fo, path, "slots", True)
    r = _positive(fo, path, "safety_radius", False)
    v = _positive(fo, path, "speed", True)
    uav = _get(fo, path, "uav", True)
    spath = _key(path, "slots")
    upath = _key(path, "uav")
    if not isinstance(slots, list):
        raise ScenarioError(spath, "expected an array of [x, y], got %s" % _type_name(slots))
    n = len(slots)
    if n < 1:
        raise ScenarioError(spath, "needs at least one slot")
    if n > L.MAX_SLOTS:
        raise ScenarioError(spath, "%d slots exceed this build's capacity PHF_MAX_SLOTS = %d" % (n, L.MAX_SLOTS))
    f = L.Formation()
    f.n_slots, f.speed, f.safety_radius = n, v, r
    seen = []
    for i, s in enumerate(slots):
        sub = "%s[%d]" % (spath, i)
        x, y = _numbers(s, sub, 2)
        d = math.sqrt(x * x + y * y)
        if d > r * (1.0 + 1e-12):
            raise ScenarioError(sub, "%s km from the centre, outside safety_radius %s km" % (_g(d), _g(r)))
        for j, (px, py) in enumerate(seen):
            if px == x and py == y:
                raise ScenarioError(sub, "same position as %s[%d]" % (spath, j))
        seen.append((x, y))
        f.slot[i] = L.Vec2(x, y)
    if isinstance(uav, list):
        if len(uav) != n:
            raise ScenarioError(upath, "%d entries for %d slots" % (len(uav), n))
        for i, u in enumerate(uav):
            f.uav[i] = _limits(u, "%s[%d]" % (upath, i))
    elif isinstance(uav, dict):
        lim = _limits(uav, upath)
        for i in range(n):
            f.uav[i] = L.UavLimits(lim.speed_min, lim.speed_max, lim.turn_rate_max)
    else:
        raise ScenarioError(upath, "expected an object or an array of objects, got %s" % _type_name(uav))
    if validate is not None:
        why = validate(f)
        if why:
            raise ScenarioError(path, "rejected by the library: %s" % why)
    return f


def _pose(v, path, area):
    x, y, h = _numbers(v, path, 3)
    if x < area[0] or x > area[2] or y < area[1] or y > area[3]:
        raise ScenarioError(path, "(%s, %s) lies outside the area [%s, %s] x [%s, %s]"
                            % (_g(x), _g(y), _g(area[0]), _g(area[2]), _g(area[1]), _g(area[3])))
    return L.Pose(x, y, h)


def _array(arr, path, cap, cap_name):
    if not isinstance(arr, list):
        raise ScenarioError(path, "expected an array, got %s" % _type_name(arr))
    if len(arr) > cap:
        raise ScenarioError(path, "%d entries exceed this build's capacity %s = %d" % (len(arr), cap_name, cap))


def _obstacles(arr, m):
    _array(arr, "obstacles", L.MAX_OBSTACLES, "PHF_MAX_OBSTACLES")
    for i, o in enumerate(arr):
        sub = "obstacles[%d]" % i
        _check_object(o, sub, ("type", "box"))
        t = _get(o, sub, "type", True)
        box = _get(o, sub, "box", True)
        if not isinstance(t, str):
            raise ScenarioError(sub + ".type", "expected a string, got %s" % _type_name(t))
        if t not in ("obstacle", "no_fly"):
            raise ScenarioError(sub + ".type", 'unknown type "%s" (expected "obstacle" or "no_fly")' % t)
        b = _box(box, sub + ".box", False)
        m.rect[i] = L.Rect(b[0], b[1], b[2], b[3], 0 if t == "obstacle" else 1)
    m.n_rects = len(arr)


def _radars(arr, m):
    _array(arr, "radars", L.MAX_RADARS, "PHF_MAX_RADARS")
    for i, o in enumerate(arr):
        sub = "radars[%d]" % i
        _check_object(o, sub, ("center", "radius"))
        c = _numbers(_get(o, sub, "center", True), sub + ".center", 2)
        r = _positive(o, sub, "radius", True)
        m.radar[i] = L.Radar(L.Vec2(c[0], c[1]), r)
    m.n_radars = len(arr)


_PLANNER_INTS = (
    ("seed", 0.0, EXACT_INT_MAX, None),
    ("populations", 1.0, L.MAX_POPULATIONS, "PHF_MAX_POPULATIONS"),
    ("particles", 2.0, L.MAX_PARTICLES, "PHF_MAX_PARTICLES"),
    ("generations", 1.0, L.MAX_GENERATIONS, "PHF_MAX_GENERATIONS"),
    ("migration_interval", 0.0, L.MAX_GENERATIONS, None),
    ("samples_per_segment", 1.0, 100000.0, None),
)


def _planner(p, s):
    """Merges the `planner` object into the PlanSettings s; returns the
    optimizer name ("" when absent)."""
    _check_object(p, "planner", ("seed", "populations", "particles", "generations", "migration_interval",
                                 "weights", "samples_per_segment", "optimizer", "continuity"))
    for key, lo, hi, cap in _PLANNER_INTS:
        v = _get(p, "planner", key, False)
        if v is None:
            continue
        v = _integer(v, "planner." + key, lo, hi, cap)
        if key == "seed":
            s.seed = v
        elif key == "samples_per_segment":
            s.samples_per_segment = v
        else:
            setattr(s.opt, key, v)
    w = _get(p, "planner", "weights", False)
    if w is not None:
        _check_object(w, "planner.weights", ("length", "bending", "radar"))
        for key in ("length", "bending", "radar"):
            if key in w:
                setattr(s, "w_" + key, _positive(w, "planner.weights", key, False))
    name = ""
    opt = _get(p, "planner", "optimizer", False)
    if opt is not None:
        if not isinstance(opt, str):
            raise ScenarioError("planner.optimizer", "expected a string, got %s" % _type_name(opt))
        if not 1 <= len(opt.encode()) < L.OPT_NAME_MAX:
            raise ScenarioError("planner.optimizer", "name must have 1 to %d characters" % (L.OPT_NAME_MAX - 1))
        name = opt
    cont = _get(p, "planner", "continuity", False)
    if cont is not None:
        if not isinstance(cont, str):
            raise ScenarioError("planner.continuity", "expected a string, got %s" % _type_name(cont))
        if cont not in ("G1", "G2"):
            raise ScenarioError("planner.continuity", 'unknown value "%s" (expected "G1" or "G2")' % cont)
        s.continuity = 1 if cont == "G1" else 2
    return name


class ScenarioSpec:
    """A read and checked scenario: ``name``, ``doc`` (the dict), ``c`` (the
    phf_scenario), ``settings`` (phf_plan_settings: defaults merged with the
    `planner` block) and ``optimizer`` ("" when absent: mhpsga)."""

    def __init__(self, name, doc, c, settings, optimizer):
        self.name, self.doc, self.c, self.settings, self.optimizer = name, doc, c, settings, optimizer


def read_scenario(src, default_settings=None, validate_formation=None):
    """src: a dict, a path (str or Path) or a file object.  Returns a
    ScenarioSpec; raises ValueError (ScenarioError) with "path: reason"."""
    if isinstance(src, dict):
        doc = src
    else:
        if hasattr(src, "read"):
            text = src.read()
        else:
            text = Path(src).read_text(encoding="utf-8")
        if isinstance(text, bytes):
            text = text.decode("utf-8")
        doc = parse_json(text)
    if not isinstance(doc, dict):
        raise ScenarioError("", "expected an object, got %s" % _type_name(doc))
    fmt = _get(doc, "", "format", True)
    if fmt != "phf-scenario/1":
        raise ScenarioError("format", 'expected the string "phf-scenario/1"')
    _check_object(doc, "", ("format", "name", "area", "formation", "start", "goal", "obstacles", "radars",
                            "planner"))
    name = _get(doc, "", "name", False)
    if name is None:
        name = ""
    elif not isinstance(name, str):
        raise ScenarioError("name", "expected a string, got %s" % _type_name(name))
    elif len(name.encode()) >= NAME_MAX:
        raise ScenarioError("name", "longer than %d bytes" % (NAME_MAX - 1))
    area = _box(_get(doc, "", "area", True), "area", True)
    sc = L.Scenario()
    for k in range(4):
        sc.map.area[k] = area[k]
    sc.formation = read_formation(_get(doc, "", "formation", True), "formation", validate_formation)
    sc.start = _pose(_get(doc, "", "start", True), "start", area)
    sc.goal = _pose(_get(doc, "", "goal", True), "goal", area)
    if "obstacles" in doc:
        _obstacles(doc["obstacles"], sc.map)
    if "radars" in doc:
        _radars(doc["radars"], sc.map)
    settings = default_settings() if default_settings is not None else L.PlanSettings()
    optimizer = ""
    if "planner" in doc:
        optimizer = _planner(doc["planner"], settings)
    return ScenarioSpec(name, doc, sc, settings, optimizer)
