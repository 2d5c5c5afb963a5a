"""The strict phf-scenario/1 reader (/work/shared/FORMATS.md), in Python.

It follows the phf-plan CLI's reader (tools/phf-plan/scenario_json.c) rule for
rule and message for message: the first problem is reported as
``"json.path: reason"`` in a ValueError.
"""
import difflib
import json
import math
import re
import sys
from pathlib import Path

from . import _lib as L

EXACT_INT_MAX = 9007199254740992.0
NAME_MAX = 1024
#: The CLI's limits on what it says (scenario_json.c PATH_MAX_LEN, cli.h
#: CLI_ERR_MAX): a JSON path is cut to 255 bytes, a message to 511.
PATH_MAX_BYTES = 255
MESSAGE_MAX_BYTES = 511
#: cJSON's nesting limit (CJSON_NESTING_LIMIT): deeper is malformed JSON.
CJSON_NESTING_LIMIT = 1000
#: The CLI's reader says "nested too deeply" below this depth.
NESTING_MAX = 64


def _utf8(s):
    try:
        return s.encode("utf-8", "surrogateescape")
    except UnicodeEncodeError:
        return s.encode("utf-8", "surrogatepass")


def _cut(s, n):
    """s cut to n UTF-8 bytes, less a sequence the cut splits at the end:
    the CLI's rule (scenario_json.c utf8_trim)."""
    b = _utf8(s)
    if len(b) <= n:
        return s
    b = b[:n]
    i = len(b)
    while i > 0 and len(b) - i < 3 and b[i - 1] & 0xC0 == 0x80:
        i -= 1
    if i > 0:
        lead = b[i - 1]
        need = 4 if lead >= 0xF0 else 3 if lead >= 0xE0 else 2 if lead >= 0xC0 else 1
        if lead >= 0xC0 and len(b) - (i - 1) < need:
            b = b[:i - 1]
    return b.decode("utf-8", "surrogateescape")


class ScenarioError(ValueError):
    """A scenario that breaks FORMATS.md; ``path`` is the JSON path ("" for
    the whole document, None for text that is not JSON at all)."""

    def __init__(self, path, reason, cut=True):
        self.path = path
        self.reason = reason
        text = reason if path is None else "%s: %s" % (path or "(document)", reason)
        super().__init__(_cut(text, MESSAGE_MAX_BYTES) if cut else text)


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
    return _cut("%s.%s" % (path, key) if path else key, PATH_MAX_BYTES)


def _index(path, i):
    return _cut("%s[%d]" % (path, i), PATH_MAX_BYTES)


class _DupDict(dict):
    """An object with a duplicate key: its pairs in document order."""
    pairs = ()


class _BadConstant(Exception):
    pass


def _c_string(v):
    """A string as the CLI's C code sees it: up to its first NUL ("\\u0000")."""
    return v.split("\0", 1)[0] if isinstance(v, str) and "\0" in v else v


def _pairs(pairs):
    out = {}
    pairs = [(_c_string(k), _c_string(v)) for k, v in pairs]
    for k, v in pairs:
        if k in out:
            d = _DupDict(pairs)
            d.pairs = pairs
            return d
        out[k] = v
    return out


def _bad_constant(name):
    raise _BadConstant(name)


def _find_duplicate(v, path, depth=0):
    """(path, reason) of the first duplicate key or too deep a value, in the
    order the CLI's reader checks them (scenario_json.c check_duplicates)."""
    if depth > NESTING_MAX:
        return path, "nested too deeply"
    if isinstance(v, dict):
        pairs = v.pairs if isinstance(v, _DupDict) else list(v.items())
        seen = set()
        for k, c in pairs:
            sub = _key(path, k)
            if k in seen:
                return sub, "duplicate key"
            seen.add(k)
            found = _find_duplicate(c, sub, depth + 1)
            if found is not None:
                return found
    elif isinstance(v, list):
        for i, c in enumerate(v):
            found = _find_duplicate(c, _index(path, i), depth + 1)
            if found is not None:
                return found
    return None


def _line_col(text, off):
    """Line and column (1-based) of offset off, the column in bytes, as the
    CLI counts them."""
    b = _utf8(text[:off])
    return b.count(b"\n") + 1, len(b) - (b.rfind(b"\n") + 1) + 1


def _trailing_comma(text, off):
    """The CLI's rule (scenario_json.c trailing_comma): from the parser's
    stop, back over white space to a closing bracket whose previous
    non-space character is a comma ("[1, 2,]"): the bracket's offset, else
    None."""
    i = min(off, len(text) - 1)
    while i > 0 and text[i] in " \t\n\r":
        i -= 1
    if i < 0 or text[i] not in "}]":
        return None
    bracket = i
    while i > 0 and text[i - 1] in " \t\n\r":
        i -= 1
    return bracket if i > 0 and text[i - 1] == "," else None


def _skip_string(t, i):
    """t[i] is a quote: the offset after the string's closing quote."""
    i += 1
    while i < len(t) and t[i] != '"':
        i += 2 if t[i] == "\\" else 1
    return i + 1


def _bad_number(t):
    """The CLI's check after cJSON has parsed the text (scenario_json.c
    bad_number): the offset of the first number token outside strings that
    breaks JSON's grammar (cJSON's strtod takes "01", "1." and "-.5"), else
    None.  A token is bad when the grammar does not match at its start, or
    when a number character follows what it matches."""
    i, n = 0, len(t)
    while i < n:
        c = t[i]
        if c == '"':
            i = _skip_string(t, i)
        elif c == "-" or c in "0123456789":
            m = _JSON_NUMBER.match(t, i)
            if m is None or (m.end() < n and t[m.end()] in _NUMBER_CHARS):
                return i
            i = m.end()
        else:
            i += 1
    return None


_NUMBER_CHARS = frozenset("0123456789+-eE.")
_STRTOD = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_JSON_NUMBER = re.compile(r"-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?")


def _cjson_number(t, pos):
    """(start, end) of the number cJSON reads where Python's parser stopped
    at pos, when it is one JSON does not allow ("01", "1.", "-.5"); else
    None.  cJSON takes the run of number characters at a value and hands it
    to strtod, which reads what it can."""
    start = min(pos, len(t))
    while start > 0 and t[start - 1] in _NUMBER_CHARS:
        start -= 1
    if start >= len(t) or not (t[start] == "-" or t[start].isdigit()):
        return None
    end = start
    while end < len(t) and t[end] in _NUMBER_CHARS:
        end += 1
    m = _STRTOD.match(t, start, end)
    if not m or m.end() < pos or _JSON_NUMBER.fullmatch(m.group()):
        return None
    return start, m.end()


def _constant_offset(t):
    """Offset of the first NaN / Infinity / -Infinity outside strings (not
    JSON: cJSON stops there)."""
    i = 0
    while i < len(t):
        if t[i] == '"':
            i = _skip_string(t, i)
            continue
        if t.startswith(("NaN", "Infinity", "-Infinity"), i):
            return i
        i += 1
    return len(t)


def _too_deep(t):
    """Offset of the first array or object that opens deeper than cJSON's
    nesting limit (the document's own object is depth 1), else None."""
    depth, i = 0, 0
    while i < len(t):
        c = t[i]
        if c == '"':
            i = _skip_string(t, i)
            continue
        if c in "[{":
            depth += 1
            if depth > CJSON_NESTING_LIMIT:
                return i
        elif c in "]}":
            depth -= 1
        i += 1
    return None


def _cjson_offset(exc):
    """Where cJSON's parser stops for the error Python's stopped at: one past
    the opening quote of a string it cannot read (or of a key that is not a
    string), at the backslash of a bad \\u escape, else the same place."""
    if exc.msg.startswith(("Unterminated string", "Expecting property name")):
        return exc.pos + 1
    if exc.msg.startswith("Invalid \\uXXXX escape"):
        return exc.pos - 1
    return exc.pos


def _malformed(text, off):
    """The CLI's message for a parse that stopped at offset off."""
    bracket = _trailing_comma(text, off) if text else None
    if bracket is not None:
        line, col = _line_col(text, bracket)
        return ScenarioError(None, "malformed JSON at line %d, column %d: a trailing comma before '%s'"
                             % (line, col, text[bracket]))
    line, col = _line_col(text, off)
    if off >= len(text):
        return ScenarioError(None, "malformed JSON: unexpected end of input (truncated?) at line %d, column %d"
                             % (line, col))
    return ScenarioError(None, "malformed JSON at line %d, column %d" % (line, col))


def _loads(text):
    limit = sys.getrecursionlimit()
    try:    # cJSON nests up to 1000 deep: so may Python's parser, here
        sys.setrecursionlimit(max(limit, CJSON_NESTING_LIMIT + 500))
        return json.loads(text, object_pairs_hook=_pairs, parse_constant=_bad_constant, strict=False)
    finally:
        sys.setrecursionlimit(limit)


def parse_json(text):
    """JSON text -> Python, as the CLI's reader (cJSON and its checks) takes
    it, with the same message for the first problem: a NUL byte, malformed
    JSON where cJSON stops (NaN and Infinity are not JSON; control
    characters inside strings are taken, as cJSON takes them), numbers JSON
    does not allow ("01", "1.": "invalid number"), duplicate keys, more than
    64 levels of nesting ("nested too deeply").  A string is cut at a
    "\\u0000", as C strings end there.  ScenarioError, a ValueError."""
    if "\0" in text:
        line, col = _line_col(text, text.index("\0"))
        raise ScenarioError(None, "malformed JSON: NUL byte at line %d, column %d" % (line, col))
    deep = _too_deep(text)
    src = text if deep is None else text[:deep]
    work = src                     # src with the numbers cJSON takes (and JSON does not) made JSON
    for _ in range(len(src) + 1):
        try:
            doc = _loads(work)
        except _BadConstant:
            raise _malformed(text, _constant_offset(work)) from None
        except json.JSONDecodeError as exc:
            num = _cjson_number(work, exc.pos)
            if num is not None:
                a, b = num
                work = work[:a] + "0" + " " * (b - a - 1) + work[b:]
                continue
            off = _cjson_offset(exc)
            raise _malformed(text, deep if deep is not None and off >= len(src) else off) from None
        break
    if deep is not None:
        raise _malformed(text, deep)
    bad = _bad_number(text)
    if bad is not None:
        line, col = _line_col(text, bad)
        raise ScenarioError(None, "malformed JSON: invalid number at line %d, column %d" % (line, col))
    found = _find_duplicate(doc, "")
    if found is not None:
        raise ScenarioError(*found)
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
    close = difflib.get_close_matches(_utf8(key), [a.encode() for a in allowed], n=1)
    return ' (did you mean "%s"?)' % close[0].decode() if close else ""


#: An optional key that is absent (None is JSON's null, a value of the wrong type).
ABSENT = object()


def _get(obj, path, key, required):
    if key not in obj:
        if required:
            raise ScenarioError(_key(path, key), "missing (required)")
        return ABSENT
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
    # The planner's range of N_p (phf_plan.c check_settings), as the CLI's reader.
    ("samples_per_segment", 2.0, 10000.0, None),
)


def _planner(p, s):
    """Merges the `planner` object into the PlanSettings s; returns the
    optimizer name ("" when absent)."""
    _check_object(p, "planner", ("seed", "populations", "particles", "generations", "migration_interval",
                                 "weights", "samples_per_segment", "optimizer", "continuity"))
    for key, lo, hi, cap in _PLANNER_INTS:
        v = _get(p, "planner", key, False)
        if v is ABSENT:
            continue
        v = _integer(v, "planner." + key, lo, hi, cap)
        if key == "seed":
            s.seed = v
        elif key == "samples_per_segment":
            s.samples_per_segment = v
        else:
            setattr(s.opt, key, v)
    w = _get(p, "planner", "weights", False)
    if w is not ABSENT:
        _check_object(w, "planner.weights", ("length", "bending", "radar"))
        for key in ("length", "bending", "radar"):
            if key in w:
                # alpha > 0 (the fitness must stay finite), beta, gamma >= 0: as the CLI's reader
                setattr(s, "w_" + key, _positive(w, "planner.weights", key, key == "length"))
    name = ""
    opt = _get(p, "planner", "optimizer", False)
    if opt is not ABSENT:
        if not isinstance(opt, str):
            raise ScenarioError("planner.optimizer", "expected a string, got %s" % _type_name(opt))
        if not 1 <= len(_utf8(opt)) < L.OPT_NAME_MAX:
            raise ScenarioError("planner.optimizer", "name must have 1 to %d characters" % (L.OPT_NAME_MAX - 1))
        name = opt
    cont = _get(p, "planner", "continuity", False)
    if cont is not ABSENT:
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
            text = Path(src).read_bytes()
        if isinstance(text, bytes):     # bytes that are not UTF-8 kept, as the CLI keeps them
            text = text.decode("utf-8", "surrogateescape")
        doc = parse_json(text)
    if not isinstance(doc, dict):
        raise ScenarioError("", "expected an object, got %s" % _type_name(doc))
    fmt = _get(doc, "", "format", True)
    if fmt != "phf-scenario/1":
        raise ScenarioError("format", 'expected the string "phf-scenario/1"')
    _check_object(doc, "", ("format", "name", "area", "formation", "start", "goal", "obstacles", "radars",
                            "planner"))
    name = _get(doc, "", "name", False)
    if name is ABSENT:
        name = ""
    elif not isinstance(name, str):
        raise ScenarioError("name", "expected a string, got %s" % _type_name(name))
    elif len(_utf8(name)) >= NAME_MAX:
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
