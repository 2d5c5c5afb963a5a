"""phf -- thin ctypes bindings of libphf (formation reference paths with
quintic Pythagorean-hodograph curves).

Units as in the C library: lengths km, speeds m/s, turn rates rad/s, angles
rad (from +x, counter-clockwise), curvature 1/km, time s.  World frame x
east, y north; formation frame x forward, y left.  See doc/PYTHON.md.
"""
import ctypes
import math
import os

import numpy as np

from . import _lib as L
from ._errors import (ERROR_CLASSES, STATUS_CODES, BadArgError, BlockedError, CapacityError,  # noqa: F401
                      DegenerateError, InfeasibleError, NoConvergenceError, NonFiniteError,
                      NotAvailableError, NotFoundError, NullError, PhfError, StoppedError,
                      UnreachableError)
from ._scenario import ScenarioError, ScenarioSpec, parse_json  # noqa: F401
from . import _scenario

__version__ = "0.1.0"

#: The loaded library (phf._lib.Library): .path, .modules, .sizes.
LIB = L.load()
_byref = ctypes.byref
_MISSING = object()

CAPACITIES = dict(L.CAPACITIES)


# ---- status, version ---------------------------------------------------------------
def status_name(code):
    """Symbolic name of a phf_status code ("PHF_E_BAD_ARG")."""
    return LIB.fn("phf_status_name")(int(code)).decode()


def status_str(code):
    """The library's English description of a status."""
    return LIB.fn("phf_status_str")(int(code)).decode()


def error_for(code, function=""):
    """The PhfError (subclass) for a status code."""
    cls = ERROR_CLASSES.get(code, PhfError)
    return cls(code, status_name(code), status_str(code), function)


def _call(name, *args, ok=(0,)):
    """Calls a status-returning function; raises PhfError unless the status is in ok."""
    st = LIB.fn(name)(*args)
    if st not in ok:
        raise error_for(st, name)
    return st


def version():
    """The library's version string."""
    return LIB.fn("phf_version")().decode()


def abi_version():
    """The library's PHF_ABI_VERSION."""
    return LIB.fn("phf_abi_version")()


def available(module):
    """True when the loaded library contains `module` (formation, geom,
    delaunay, graph, ph, optim, plan)."""
    return module in LIB.modules


def _need(module):
    if module not in LIB.modules:
        raise NotAvailableError("module %r is not in the loaded libphf (%s)" % (module, LIB.path))


# ---- maths --------------------------------------------------------------------------
def _vectorize(fn, *xs):
    arrs = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in xs])
    out = np.empty(arrs[0].shape)
    flat = [a.ravel() for a in arrs]
    for i in range(out.size):
        out.flat[i] = fn(*[float(a[i]) for a in flat])
    return out if out.ndim else float(out)


def sin(x):
    """The core's own sine (bit-identical on every target), rad."""
    return _vectorize(LIB.fn("phf_sin"), x)


def cos(x):
    """The core's own cosine, rad."""
    return _vectorize(LIB.fn("phf_cos"), x)


def atan2(y, x):
    """The core's own atan2, rad in (-pi, pi]."""
    return _vectorize(LIB.fn("phf_atan2"), y, x)


def wrap_angle(x):
    """x wrapped to (-pi, pi]."""
    return _vectorize(LIB.fn("phf_wrap_angle"), x)


# ---- helpers ------------------------------------------------------------------------
def _vec(v, what="point"):
    a = np.asarray(v, dtype=float)
    if a.shape != (2,):
        raise ValueError("%s must be 2 numbers (x, y), got shape %s" % (what, a.shape))
    return L.Vec2(float(a[0]), float(a[1]))


def _points(points, what="points"):
    a = np.ascontiguousarray(points, dtype=float)
    if a.ndim != 2 or a.shape[1] != 2:
        if a.size == 0:
            a = a.reshape(0, 2)
        else:
            raise ValueError("%s must be an (n, 2) array, got shape %s" % (what, a.shape))
    return a


def _vec2_array(a):
    arr = (L.Vec2 * max(1, len(a)))()
    for i, (x, y) in enumerate(a):
        arr[i] = L.Vec2(float(x), float(y))
    return arr


# ---- formation ------------------------------------------------------------------------
def _formation_status_message(f):
    st = LIB.fn("phf_formation_validate")(_byref(f))
    return None if st == 0 else status_str(st)


def _is_scenario(d):
    return isinstance(d, (ScenarioSpec, str, bytes, os.PathLike)) or hasattr(d, "read") or \
        (isinstance(d, dict) and ("format" in d or "formation" in d))


def formation(d):
    """The phf_formation (ctypes) of a FORMATS.md formation dict, or of a
    scenario (a phf-scenario/1 dict, path, file or ScenarioSpec: its
    `formation`).  Raises ValueError ("formation.slots[1]: ...") on a bad
    one, TypeError for anything else."""
    _need("formation")
    if isinstance(d, L.Formation):
        return d
    if isinstance(d, ScenarioSpec):
        return d.c.formation
    if _is_scenario(d):
        return read_scenario(d).c.formation
    if not isinstance(d, dict):
        raise TypeError("expected a formation (a dict with slots, safety_radius, speed, uav) or a scenario "
                        "(a phf-scenario/1 dict, path or ScenarioSpec), got %s" % type(d).__name__)
    return _scenario.read_formation(d, "formation", _formation_status_message)


def _detail_dict(d):
    limits = {0: "none", 1: "turn_rate", 2: "speed_min", 3: "speed_max"}
    return {"slot": d.slot, "limit": limits.get(d.limit, str(d.limit)), "turn_sign": d.turn_sign,
            "kappa_turn": d.kappa_turn, "kappa_speed": d.kappa_speed}


def kappa_max(formation_, exact=False, detail=False):
    """The formation's curvature bound, 1/km: the paper's Eq. 18
    (exact=False) or the exact bound of the unlinearised speeds (exact=True).
    formation_: a formation dict, or a scenario (dict, path or ScenarioSpec)
    whose formation is taken, as formation() reads them.
    With detail=True returns (kappa, detail dict: slot, limit, turn_sign,
    kappa_turn, kappa_speed).  A formation whose speed is outside a UAV's
    band raises InfeasibleError (with .detail)."""
    f = formation(formation_)
    k, d = L.real(0.0), L.KappaDetail()
    name = "phf_formation_kappa_exact" if exact else "phf_formation_kappa_max"
    st = LIB.fn(name)(_byref(f), _byref(k), _byref(d))
    if st != 0:
        err = error_for(st, name)
        if st == STATUS_CODES["PHF_E_INFEASIBLE"]:
            err.detail = _detail_dict(d)
        raise err
    return (k.value, _detail_dict(d)) if detail else k.value


def uav_state(slot, speed, pos, heading, kappa, dkappa=0.0, exact=True):
    """State of the UAV in `slot` (x forward, y left, km) when the centre,
    flying at `speed` m/s, is at pos (km) with heading (rad), curvature kappa
    (1/km) and dkappa/ds (1/km^2): dict pos, heading, speed (m/s),
    turn_rate (rad/s).  exact=False: the paper's small-formation model."""
    _need("formation")
    c = L.CentreState(_vec(pos, "pos"), float(heading), float(kappa), float(dkappa))
    out = L.UavState()
    name = "phf_uav_state_exact" if exact else "phf_uav_state_approx"
    _call(name, _vec(slot, "slot"), float(speed), _byref(c), _byref(out))
    return {"pos": np.array([out.pos.x, out.pos.y]), "heading": out.heading, "speed": out.speed,
            "turn_rate": out.turn_rate}


# ---- PH curves ---------------------------------------------------------------------
def _heading_modulus(d, what):
    a = np.asarray(d, dtype=float)
    if a.shape != (2,):
        raise ValueError("%s must be 2 numbers (an end derivative vector), got shape %s" % (what, a.shape))
    return math.atan2(a[1], a[0]), math.hypot(a[0], a[1])


class PH5:
    """One quintic PH segment (a read-only phf_ph5).  Build it with
    PH5.hermite(), PH5.hermite_candidates() or PH5.from_preimage()."""

    def __init__(self, struct):
        self._c = struct

    @classmethod
    def from_preimage(cls, p0, w):
        """Start p0 (km) and the preimage w = 3 complex numbers (sqrt(km))."""
        _need("ph")
        w = np.asarray(w, dtype=complex)
        if w.shape != (3,):
            raise ValueError("w must be 3 complex numbers, got shape %s" % (w.shape,))
        seg = L.Ph5()
        _call("phf_ph5_from_preimage", _vec(p0, "p0"), *[L.Vec2(z.real, z.imag) for z in w], _byref(seg))
        return cls(seg)

    @classmethod
    def hermite(cls, p0, d0, p1, d1):
        """The good C1 Hermite interpolant: r(0) = p0, r(1) = p1 (km),
        r'(0) = d0, r'(1) = d1 (end derivative vectors, km per unit
        parameter; heading atan2(d), modulus |d|)."""
        _need("ph")
        (t0, m0), (t1, m1) = _heading_modulus(d0, "d0"), _heading_modulus(d1, "d1")
        seg = L.Ph5()
        _call("phf_ph5_hermite", _vec(p0, "p0"), t0, m0, _vec(p1, "p1"), t1, m1, _byref(seg))
        return cls(seg)

    @classmethod
    def hermite_candidates(cls, p0, d0, p1, d1):
        """All four Hermite interpolants, in the library's fixed order."""
        _need("ph")
        (t0, m0), (t1, m1) = _heading_modulus(d0, "d0"), _heading_modulus(d1, "d1")
        segs = (L.Ph5 * 4)()
        _call("phf_ph5_hermite_candidates", _vec(p0, "p0"), t0, m0, _vec(p1, "p1"), t1, m1, segs)
        return [cls(segs[i]) for i in range(4)]

    @property
    def control_points(self):
        """(6, 2) Bezier control points, km."""
        return np.array([[p.x, p.y] for p in self._c.p])

    @property
    def preimage(self):
        """(3,) complex preimage coefficients w0, w1, w2, sqrt(km)."""
        return np.array([complex(w.x, w.y) for w in self._c.w])

    @property
    def length(self):
        """Arc length, km (closed form)."""
        return self._c.length

    def _each(self, fn, ts):
        ts = np.asarray(ts, dtype=float)
        out = [fn(float(t)) for t in ts.ravel()]
        return ts, out

    def eval(self, t):
        """Everything at parameter(s) t in [0, 1]: dict of arrays t, s, pos
        (n, 2), d1, d2, tangent, heading, sigma, kappa, dkappa_ds."""
        fn = LIB.fn("phf_ph5_eval")

        def one(tt):
            p = L.Ph5Point()
            st = fn(_byref(self._c), tt, _byref(p))
            if st != 0:
                raise error_for(st, "phf_ph5_eval")
            return p
        ts, pts = self._each(one, t)
        shape = ts.shape
        vec = lambda name: np.array([[getattr(p, name).x, getattr(p, name).y] for p in pts]).reshape(shape + (2,))
        sca = lambda name: np.array([getattr(p, name) for p in pts]).reshape(shape)
        return {"t": sca("t"), "s": sca("s"), "pos": vec("pos"), "d1": vec("d1"), "d2": vec("d2"),
                "tangent": vec("tangent"), "heading": sca("heading"), "sigma": sca("sigma"),
                "kappa": sca("kappa"), "dkappa_ds": sca("dkappa_ds")}

    def points(self, t):
        """r(t), km: shape t.shape + (2,)."""
        fn = LIB.fn("phf_ph5_position")

        def one(tt):
            v = L.Vec2()
            st = fn(_byref(self._c), tt, _byref(v))
            if st != 0:
                raise error_for(st, "phf_ph5_position")
            return (v.x, v.y)
        ts, out = self._each(one, t)
        return np.array(out, dtype=float).reshape(ts.shape + (2,))

    def curvature(self, t):
        """Signed curvature kappa(t), 1/km."""
        return self.eval(t)["kappa"]

    def _scalar(self, name, xs):
        fn = LIB.fn(name)

        def one(x):
            v = L.real()
            st = fn(_byref(self._c), x, _byref(v))
            if st != 0:
                raise error_for(st, name)
            return v.value
        xs, out = self._each(one, xs)
        out = np.array(out, dtype=float).reshape(xs.shape)
        return out if out.ndim else float(out)

    def arc_length(self, t):
        """s(t), km, exact."""
        return self._scalar("phf_ph5_arc_length", t)

    def param_at_length(self, s):
        """The parameter t where the arc length is s (km)."""
        return self._scalar("phf_ph5_param_at_length", s)

    def total_turning(self):
        """Integral of |kappa| ds, rad."""
        v = L.real()
        _call("phf_ph5_total_turning", _byref(self._c), _byref(v))
        return v.value

    def bending_energy(self, rtol=1e-10):
        """(energy, error estimate): integral of kappa^2 ds, 1/km."""
        e, err = L.real(), L.real()
        _call("phf_ph5_bending_energy", _byref(self._c), float(rtol), _byref(e), _byref(err))
        return e.value, err.value

    def max_curvature(self, rtol=1e-9):
        """(value, bound, t): value <= max |kappa| <= bound (certified), 1/km."""
        k = L.Ph5Kmax()
        _call("phf_ph5_max_curvature", _byref(self._c), float(rtol), _byref(k))
        return k.value, k.bound, k.t_at

    def split(self, t):
        """The two halves at t in (0, 1), both PH5."""
        a, b = L.Ph5(), L.Ph5()
        _call("phf_ph5_split", _byref(self._c), float(t), _byref(a), _byref(b))
        return PH5(a), PH5(b)

    def __repr__(self):
        return "PH5(length=%.6g km, p0=%s, p5=%s)" % (self.length, self.control_points[0].tolist(),
                                                      self.control_points[5].tolist())


def ph5_hermite(p0, d0, p1, d1):
    """Control points (6, 2) of the good quintic PH Hermite interpolant with
    r(0) = p0, r(1) = p1 (km) and end derivatives d0, d1 (vectors, km)."""
    return PH5.hermite(p0, d0, p1, d1).control_points


# ---- Delaunay -------------------------------------------------------------------------
class Triangulation:
    """Result of triangulate(): triangles (m, 3) CCW, neighbors (m, 3) (-1 on
    the hull; neighbours[t, i] is across the edge triangles[t, i] ->
    triangles[t, (i+1) % 3]), edges (k, 2) with i < j, dup_of (n,), dim."""

    def __init__(self, triangles, neighbors, edges, dup_of, dim):
        self.triangles, self.neighbors, self.edges, self.dup_of, self.dim = \
            triangles, neighbors, edges, dup_of, dim


def _build_dt(points):
    _need("delaunay")
    a = _points(points)
    dt = L.Delaunay()
    _call("phf_delaunay_build", _byref(dt), _vec2_array(a), int(len(a)))
    return dt, len(a)


def triangulate(points):
    """Delaunay triangulation of (n, 2) points, as a Triangulation."""
    dt, n = _build_dt(points)
    m, k = dt.n_triangles, dt.n_edges
    tri = np.ctypeslib.as_array(dt.tri)[:3 * m].reshape(m, 3).astype(np.intc)
    adj = np.ctypeslib.as_array(dt.adj)[:3 * m].reshape(m, 3).astype(np.intc)
    edges = np.ctypeslib.as_array(dt.edges)[:2 * k].reshape(k, 2).astype(np.intc)
    dup = np.ctypeslib.as_array(dt.dup_of)[:n].astype(np.intc)
    return Triangulation(tri, adj, edges, dup, dt.dim)


def delaunay(points):
    """Triangles (m, 3) (np.intc, counter-clockwise vertex indices into
    points) of the Delaunay triangulation of (n, 2) points."""
    return triangulate(points).triangles


# ---- graph ------------------------------------------------------------------------------
def _cost_matrix(cost):
    c = np.array(cost, dtype=float)
    if c.ndim != 2 or c.shape[0] != c.shape[1]:
        raise ValueError("cost must be a square (n, n) matrix, got shape %s" % (c.shape,))
    c[np.isposinf(c)] = -1.0     # scipy's "no edge" -> the library's
    return np.ascontiguousarray(c), c.shape[0]


def _dist(d):
    d = np.array(d, dtype=float)
    d[d < 0] = np.inf
    return d


def floyd_warshall(cost):
    """All-pairs cheapest paths of an (n, n) cost matrix (inf or < 0: no
    edge; diagonal ignored).  Returns (dist (n, n), inf when unreachable;
    next (n, n): the vertex after i on the path i -> j, -1 if none)."""
    _need("graph")
    c, n = _cost_matrix(cost)
    out = L.Apsp()
    _call("phf_floyd_warshall", n, c.ctypes.data_as(ctypes.POINTER(L.real)), _byref(out))
    dist = np.ctypeslib.as_array(out.dist)[:n * n].reshape(n, n)
    nxt = np.ctypeslib.as_array(out.next)[:n * n].reshape(n, n).astype(int)
    return _dist(dist), nxt


def dijkstra(cost, source):
    """Cheapest paths from `source`: (dist (n,), inf when unreachable;
    prev (n,), -1 for the source and unreachable vertices)."""
    _need("graph")
    c, n = _cost_matrix(cost)
    out = L.Sssp()
    _call("phf_dijkstra", n, c.ctypes.data_as(ctypes.POINTER(L.real)), int(source), _byref(out))
    return _dist(np.ctypeslib.as_array(out.dist)[:n]), np.ctypeslib.as_array(out.prev)[:n].astype(int)


def shortest_path(cost, source, target, method="dijkstra"):
    """Vertices of the cheapest path source -> target (list); raises
    UnreachableError when there is none.  method: dijkstra or floyd."""
    _need("graph")
    c, n = _cost_matrix(cost)
    buf, length = (ctypes.c_int * max(1, n))(), ctypes.c_int()
    if method == "floyd":
        a = L.Apsp()
        _call("phf_floyd_warshall", n, c.ctypes.data_as(ctypes.POINTER(L.real)), _byref(a))
        _call("phf_apsp_path", _byref(a), int(source), int(target), buf, n, _byref(length))
    elif method == "dijkstra":
        s = L.Sssp()
        _call("phf_dijkstra", n, c.ctypes.data_as(ctypes.POINTER(L.real)), int(source), _byref(s))
        _call("phf_sssp_path", _byref(s), int(target), buf, n, _byref(length))
    else:
        raise ValueError("method must be 'dijkstra' or 'floyd', got %r" % (method,))
    return list(buf[:length.value])


# ---- the waypoint graph ------------------------------------------------------------------
VERTEX_KINDS = ("start", "goal", "lead_out", "lead_in", "delaunay", "outer", "corner")


def waypoint_graph(scenario, radar_d_min=0.05):
    """The planner's waypoint graph of a scenario (dict, path or
    ScenarioSpec), built as phf_plan builds it (kappa_max of Eq. 18, the
    planner's w_length and w_radar, w_turn = w_length, radar_d_min km as in
    src/phf_plan.c).  A dict: vertices (n, 2) km, kinds (n,) names,
    intervals (n, 2, 2) (sliding interval a, b), threats (n, 2), cost (n, n)
    of Eq. 19 with inf for no edge (diagonal 0), and path: the cheapest
    path's vertex indices (start 0 first, goal 1 last) and its cost.
    Raises BlockedError / UnreachableError like the planner."""
    _need("waypoint_graph")
    spec = scenario if isinstance(scenario, ScenarioSpec) else read_scenario(scenario)
    sc, s = spec.c, spec.settings
    params = L.GraphParams(sc.formation.safety_radius, kappa_max(sc.formation), s.w_length, s.w_radar, s.w_length,
                           float(radar_d_min))
    g = L.Graph()
    _call("phf_graph_build", _byref(sc.map), _byref(params), L.Vec2(sc.start.x, sc.start.y), sc.start.heading,
          L.Vec2(sc.goal.x, sc.goal.y), sc.goal.heading, _byref(g))
    path = L.GraphPath()
    st = LIB.fn("phf_graph_search")(_byref(g), _byref(path))
    n = g.n
    cost = np.ctypeslib.as_array(g.cost)[:n * n].reshape(n, n).copy()
    cost[cost < 0] = np.inf
    np.fill_diagonal(cost, 0.0)
    verts = g.vertex[:n]
    out = {"vertices": np.array([[v.p.x, v.p.y] for v in verts]),
           "kinds": [VERTEX_KINDS[v.kind] if 0 <= v.kind < len(VERTEX_KINDS) else str(v.kind) for v in verts],
           "intervals": np.array([[[v.a.x, v.a.y], [v.b.x, v.b.y]] for v in verts]),
           "threats": np.array([list(v.threat) for v in verts], dtype=int).reshape(n, 2),
           "cost": cost}
    if st != 0:
        raise error_for(st, "phf_graph_search")
    out["path"] = list(path.vertex[:path.n])
    out["path_cost"] = path.cost
    return out


# ---- optimisers, scenarios, plans ----------------------------------------------------------
# The NLopt plugin, when it is built next to libphf (or named by
# $PHF_NLOPT_LIBRARY): kept referenced, since registries point into it.
_PLUGIN, PLUGIN_PATH = L.open_plugin(LIB.path)


def _registry():
    """The built-in optimisers, then the NLopt plugin's when it is loaded."""
    _need("optim")
    reg = L.OptRegistry()
    _call("phf_opt_registry_init", _byref(reg))
    if _PLUGIN is not None:
        st = _PLUGIN.phf_nlopt_register(ctypes.addressof(reg))
        if st != 0:
            raise error_for(st, "phf_nlopt_register")
    return reg


def _registry_names(reg):
    buf = ctypes.create_string_buffer(4096)
    LIB.fn("phf_opt_registry_names")(_byref(reg), buf, len(buf))
    return buf.value.decode()


def optimizers():
    """Names of the optimisers the library registers: the built-ins, then
    the NLopt plugin's ("nlopt:...") when it is loaded (PLUGIN_PATH)."""
    return [s for s in _registry_names(_registry()).split(", ") if s]


def _default_settings():
    s = L.PlanSettings()
    if "plan" in LIB.modules:
        _call("phf_plan_settings_default", _byref(s))
    return s


def read_scenario(src):
    """Reads and checks a phf-scenario/1 document (dict, path or file):
    a ScenarioSpec (.name, .doc, .c, .settings, .optimizer).  Raises
    ValueError "json.path: reason" exactly like the phf-plan CLI."""
    return _scenario.read_scenario(src, _default_settings, _formation_status_message)


from ._plan import plan  # noqa: E402,F401
