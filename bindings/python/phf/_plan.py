"""phf.plan(): scenario in, phf-plan/1 dict out (the same document the
phf-plan CLI writes, built here in Python from phf_plan_result)."""
import ctypes
import math

from . import _lib as L
from . import LIB, STATUS_CODES, _call, _need, read_scenario, status_name, status_str
from . import _registry, _registry_names, kappa_max
from ._errors import ERROR_CLASSES, PhfError
from ._scenario import ScenarioError, ScenarioSpec

_byref = ctypes.byref
DT_MIN, DT_MAX = 1e-3, 1e6
_UNITS = {1: "1/km", 2: "m/s", 3: "m/s", 4: "rad/s"}


def _num(v):
    """JSON holds no NaN/inf: null, as the CLI writes."""
    return v if math.isfinite(v) else None


def _constraint_str(which):
    return LIB.fn("phf_constraint_str")(which).decode()


def blocked_message(sc, r, detail=None):
    """Why phf_plan said PHF_E_BLOCKED, from r.violation (the CLI's wording,
    cli_blocked_message): the start or the goal itself, or its lead leg of
    one turning radius 1/kappa_max; detail: kappa_max's detail dict (what
    sets it), or None."""
    v = r.violation
    name, pose = ("goal", sc.goal) if v.lead == 1 else ("start", sc.start)
    area, i = v.which == 6, v.obstacle
    if v.lead < 0 or (not area and (v.which != 5 or not 0 <= i < sc.map.n_rects)):
        return ("no path: the start or the goal, or its straight lead leg, comes closer than safety_radius %.4g km "
                "to an obstacle or leaves the area (PHF_E_BLOCKED)" % sc.formation.safety_radius)
    kind = ("no_fly" if sc.map.rect[i].type == 1 else "obstacle") if not area else ""
    if not v.t > 0:                       # the pose itself
        if area:
            return "%s (%.6g, %.6g) is outside the area, %.4g km beyond its edge" % (name, pose.x, pose.y, -v.value)
        if v.value > 0:
            return ("%s (%.6g, %.6g) is %.4g km from obstacles[%d] (%s), closer than safety_radius %.4g km"
                    % (name, pose.x, pose.y, v.value, i, kind, v.limit))
        return "%s (%.6g, %.6g) is inside obstacles[%d] (%s)" % (name, pose.x, pose.y, i, kind)
    msg = "no path: the %s's lead leg (turn radius %.4g km at kappa_max %.4g 1/km" % (name, 1.0 / r.kappa_max,
                                                                                      r.kappa_max)
    limits = {"turn_rate": "turn_rate_max", "speed_min": "speed_min", "speed_max": "speed_max"}
    if detail is not None and detail["slot"] >= 0 and detail["limit"] in limits:
        msg += ", set by UAV %d's %s" % (detail["slot"], limits[detail["limit"]])
    msg += "; straight %s) " % ("into the goal along its heading" if v.lead == 1 else "along the start heading")
    if area:
        return msg + "leaves the area: it ends %.4g km outside, at (%.6g, %.6g)" % (-v.value, v.where.x, v.where.y)
    if v.value < 0:
        return msg + "enters obstacles[%d] (%s), %.4g km deep, near (%.6g, %.6g) km" % (i, kind, -v.value, v.where.x,
                                                                                       v.where.y)
    return msg + ("comes within %.4g km of obstacles[%d] (%s), closer than safety_radius %.4g km, near (%.6g, %.6g) km"
                  % (v.value, i, kind, v.limit, v.where.x, v.where.y))


def input_name(r):
    """r.input with its element: "formation.uav[2].speed_min" (phf_plan.h)."""
    s = r.input.decode() if r.input else "(an input)"
    return s.replace("[]", "[%d]" % r.input_index, 1) if "[]" in s and r.input_index >= 0 else s


def refusal_error(st, r, sc, s):
    """The PhfError for phf_plan's refusal of its arguments, naming the input
    (the CLI's wording, cli_refusal_message): its .input is the name, its
    .input_index the element (-1: none)."""
    name, raw = input_name(r), (r.input.decode() if r.input else None)
    if st == STATUS_CODES["PHF_E_DEGENERATE"] and raw == "goal":
        why = "%s: at the start's position (%.6g, %.6g): a plan joins two distinct points" % (name, sc.goal.x,
                                                                                            sc.goal.y)
    elif st == STATUS_CODES["PHF_E_BAD_ARG"] and raw == "settings.max_evaluations" and s.max_evaluations > 0:
        why = ("%s (budget): %d is below populations x particles = %d x %d = %d, the initial population each "
               "stage evaluates" % (name, s.max_evaluations, s.opt.populations, s.opt.particles,
                                    s.opt.populations * s.opt.particles))
    else:
        why = "%s: %s" % (name, status_str(st))
    err = ERROR_CLASSES.get(st, PhfError)(st, status_name(st), why, "phf_plan")
    err.input, err.input_index = raw, r.input_index
    return err


def violation_message(r):
    """The CLI's wording (cli_violation_message): "turn rate of UAV 1:
    magnitude 0.112 rad/s > limit 0.1 rad/s (by 0.012 rad/s), segment 2 at
    t = 0.4300, near (45.2, 30.1) km"."""
    v = r.violation
    return _message(v.which, v.slot, v.obstacle, v.value, v.limit, v.segment, v.t, (v.where.x, v.where.y),
                    decided=v.decided)


def _message(which, slot, obstacle, value, limit, segment, t, where, decided=True):
    lower = which in (3, 5, 6)
    unit = _UNITS.get(which, "km")
    msg = _constraint_str(which)
    if slot >= 0:
        msg += " of UAV %d" % slot
    if which == 5 and obstacle >= 0:
        msg += " from obstacles[%d]" % obstacle
    absolute = which in (1, 4)          # curvature and turn rate are limited in magnitude
    value = abs(value) if absolute else value
    if not decided:                     # not found broken: not proven (phf_plan.h)
        msg += ": not proven within limit %.6g %s (the certified check could not decide it)" % (limit, unit)
    else:
        msg += ": %s%.6g %s %s limit %.6g %s (by %.3g %s)" % ("magnitude " if absolute else "", value, unit,
                                                              "<" if lower else ">", limit, unit,
                                                              limit - value if lower else value - limit, unit)
    if segment >= 0:
        msg += ", segment %d at t = %.4f" % (segment, t)
    return msg + ", near (%.4g, %.4g) km" % where


#: phf_constraint -> the name of its class in plan["violations"], in the
#: order the core checks them (phf_plan.c verify_segment).
CONSTRAINTS = {5: "clearance", 6: "area", 1: "curvature", 2: "speed_max", 3: "speed_min", 4: "turn_rate"}
CHECK_DEPTH = 20            # the core's depth for its final clearance and area verdicts
VERDICT_SLACK = 1e-12       # the core's verdicts loosen a limit by this (relative), phf_verify.h


def _area_min_slack(ctrl, area):
    """(min over t in [0, 1] of the area slack, t): the slack is the least of
    four sides' distances, each a quintic in t, so its minimum is at an end
    or where a side's derivative vanishes."""
    import numpy as np
    from numpy.polynomial import polynomial as P
    c = np.asarray(ctrl, dtype=float)
    n = len(c) - 1
    coef = np.zeros((n + 1, 2))            # Bernstein -> power basis
    for i in range(n + 1):
        basis = P.polymul(P.polypow([0.0, 1.0], i), P.polypow([1.0, -1.0], n - i)) * math.comb(n, i)
        coef[:len(basis)] += np.outer(basis, c[i])
    best = (math.inf, 0.0)
    for axis, lo, hi in ((0, area[0], area[2]), (1, area[1], area[3])):
        poly = coef[:, axis]
        ts = [0.0, 1.0] + [z.real for z in P.polyroots(P.polyder(poly)) if abs(z.imag) < 1e-9 and 0 < z.real < 1]
        for t in ts:
            x = float(P.polyval(t, poly))
            best = min(best, (min(x - lo, hi - x), float(t)))
    return best


def _violations(sc, r, kmax, ext):
    """Every broken constraint class of an infeasible plan, each at its worst
    value over the whole path: a list of dicts in the core's order (see
    plan()).  ext: the per-UAV extrema of every segment (_extrema)."""
    f, found = sc.formation, {}

    def note(which, value, limit, excess, seg, t, slot=-1, obstacle=-1):
        name = CONSTRAINTS[which]
        v = found.setdefault(name, {"which": which, "excess": -math.inf, "slots": set(), "obstacles": set()})
        if slot >= 0:
            v["slots"].add(slot)
        if obstacle >= 0:
            v["obstacles"].add(obstacle)
        if excess > v["excess"]:
            v.update(excess=excess, value=value, limit=limit, segment=seg, t=t, slot=slot, obstacle=obstacle)

    r_safe = f.safety_radius
    one = L.ThreatMap()                   # one rectangle at a time: every obstacle the path breaks
    for k in range(4):
        one.area[k] = sc.map.area[k]
    one.n_rects, one.n_radars = 1, 0
    cc = L.CurveCheck()
    for i in range(sc.map.n_rects):
        one.rect[0] = sc.map.rect[i]
        for k in range(r.n_segments):
            p = r.segment[k].p
            if LIB.fn("phf_bezier_clearance")(_byref(one), p, 6, r_safe, CHECK_DEPTH, _byref(cc)) == 0 and \
                    cc.verdict == 1:
                continue
            if LIB.fn("phf_bezier_min_distance")(_byref(one), p, 6, 1e-9, L.c_int(24), _byref(cc)) == 0:
                note(5, cc.upper, r_safe, r_safe - cc.upper, k, cc.t, obstacle=i)
    ck = L.Check()
    pm = L.Ph5Kmax()
    for k in range(r.n_segments):
        seg = r.segment[k]
        slack, t = _area_min_slack([(q.x, q.y) for q in seg.p], list(sc.map.area))
        if slack < 0:
            note(6, slack, 0.0, -slack, k, t)
        if LIB.fn("phf_verify_curvature")(seg.w, kmax, _byref(ck)) != 0 or not ck.ok:
            if LIB.fn("phf_ph5_max_curvature")(_byref(seg), 1e-9, _byref(pm)) == 0:
                note(1, pm.value, kmax, pm.value - kmax, k, pm.t_at)
            else:
                note(1, ck.value, kmax, abs(ck.value) - kmax, k, ck.t)
    for u in range(f.n_slots):
        lim = f.uav[u]
        for k, e in enumerate(ext[u]):
            if e is None:
                continue
            if e.speed_hi > lim.speed_max * (1 + VERDICT_SLACK):
                note(2, e.speed_hi, lim.speed_max, e.speed_hi - lim.speed_max, k, e.t_speed_hi, slot=u)
            if e.speed_lo < lim.speed_min * (1 - VERDICT_SLACK):
                note(3, e.speed_lo, lim.speed_min, lim.speed_min - e.speed_lo, k, e.t_speed_lo, slot=u)
            if e.turn_rate > lim.turn_rate_max * (1 + VERDICT_SLACK):
                note(4, e.turn_rate, lim.turn_rate_max, e.turn_rate - lim.turn_rate_max, k, e.t_turn_rate, slot=u)
    v = r.violation                       # the core's own finding is always there
    name = CONSTRAINTS.get(v.which)
    if name is not None and name not in found:
        note(v.which, v.value, v.limit, abs(v.value - v.limit), v.segment, v.t, slot=v.slot, obstacle=v.obstacle)
    out = []
    for which, name in CONSTRAINTS.items():
        if name not in found:
            continue
        v = found[name]
        w = L.Vec2()
        if not (0 <= v["segment"] < r.n_segments and
                LIB.fn("phf_ph5_position")(_byref(r.segment[v["segment"]]), v["t"], _byref(w)) == 0):
            w = L.Vec2(0.0, 0.0)
        item = {"constraint": name, "value": _num(abs(v["value"]) if which in (1, 4) else v["value"]),
                "limit": _num(v["limit"]), "by": _num(max(0.0, v["excess"])), "unit": _UNITS.get(which, "km"),
                "segment": v["segment"], "t": _num(v["t"]), "where": [_num(w.x), _num(w.y)]}
        if which in (2, 3, 4):
            item["slot"], item["slots"] = v["slot"], sorted(v["slots"])
        if which == 5:
            item["obstacle"], item["obstacles"] = v["obstacle"], sorted(v["obstacles"])
        item["message"] = _message(which, v["slot"], v["obstacle"], v["value"], v["limit"], v["segment"], v["t"],
                                   (w.x, w.y))
        out.append(item)
    return out


def _formation_message(f, err):
    d = getattr(err, "detail", None)
    if err.code == STATUS_CODES["PHF_E_INFEASIBLE"] and d and 0 <= d["slot"] < f.n_slots:
        u = f.uav[d["slot"]]
        return ("formation cannot fly: speed %.6g m/s is not strictly inside the speed band [%.6g, %.6g] m/s "
                "of UAV %d (%s)" % (f.speed, u.speed_min, u.speed_max, d["slot"],
                                    "speed_min" if d["limit"] == "speed_min" else "speed_max"))
    return "formation cannot fly: %s" % err.message


def _samples(r, f, slot, dt):
    rows = []

    def on_sample(_data, s):
        s = s.contents
        rows.append([s.t, s.x, s.y, s.heading, s.speed, s.turn_rate])
        return 0
    cb = L.SAMPLE_FN(on_sample)
    _call("phf_plan_sample_uav", _byref(r), _byref(f), slot, float(dt), cb, None)
    return rows


#: relative tolerance of the certified per-UAV bounds (PLAN_EXTREMA_TOL of
#: tools/phf-plan/plan_json.c: the two documents must be identical)
EXTREMA_TOL = 1e-6


def _extrema(r, f, slot):
    """phf_verify_uav_extrema of every segment for one UAV: a list of
    UavExtrema (None where the call failed)."""
    out = []
    for k in range(r.n_segments if r is not None else 0):
        e = L.UavExtrema()
        st = LIB.fn("phf_verify_uav_extrema")(r.segment[k].w, f.slot[slot], f.speed, EXTREMA_TOL, _byref(e))
        out.append(e if st == 0 else None)
    return out


def _uav_bounds(r, f, slot, ext=None):
    """Certified over every segment: (speed_min, speed_max, max |turn rate|),
    or None when there is no path or a segment cannot be bounded within the
    tolerance (as the CLI).  ext: _extrema(r, f, slot), when at hand."""
    if r is None or r.n_segments < 1:
        return None
    lo = hi = om = None
    for e in (_extrema(r, f, slot) if ext is None else ext):
        if e is None or not e.converged:
            return None         # not bounded within the tolerance (maybe not at all: 1e300)
        lo = e.speed_lo_cert if lo is None else min(lo, e.speed_lo_cert)
        hi = e.speed_hi_cert if hi is None else max(hi, e.speed_hi_cert)
        om = e.turn_rate_cert if om is None else max(om, e.turn_rate_cert)
    return lo, hi, om


def _check_int(v, what, lo, hi):
    if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
        raise ValueError("%s: must be an integer in %d .. %d, got %r" % (what, lo, hi, v))
    return v


#: The built-in optimisers need a budget of at least one initial population:
#: populations x particles evaluations per stage (phf_optim.h).
BUDGET_MAX = 2 ** 62


def _check_budget(budget, s):
    """budget (evaluations per stage) against the run's populations x
    particles, which the built-in optimisers need at least (the core's
    phf_plan refuses less with a bare "argument out of range")."""
    pops, parts = s.opt.populations, s.opt.particles
    least = pops * parts
    if isinstance(budget, bool) or not isinstance(budget, int):
        raise ValueError("budget: must be an integer number of fitness evaluations per stage (or None for no "
                         "budget), got %r" % (budget,))
    if budget < least:
        raise ValueError("budget: must be at least populations x particles = %d x %d = %d fitness evaluations per "
                         "stage (planner.populations, planner.particles: one initial population), or None for no "
                         "budget; got %d" % (pops, parts, least, budget))
    if budget > BUDGET_MAX:
        raise ValueError("budget: must be <= %d, got %d" % (BUDGET_MAX, budget))
    return budget


def _warm_waypoints(warm_start):
    """The waypoints of a warm start, checked: a previous plan dict (its
    `waypoints`; of a G2 plan those listed in `leg_waypoints`, the ones the
    optimiser placed) or a list of [x, y, heading, m] (or [x, y, heading,
    m, kappa]) lists, start first, goal last.  ValueError "warm_start...:
    reason" on anything else."""
    what = "warm_start"
    if isinstance(warm_start, dict):
        if "waypoints" not in warm_start:
            raise ValueError('warm_start: expected a previous plan (a phf-plan/1 dict with "waypoints") or a list '
                             'of [x, y, heading, m] waypoints; got a dict without "waypoints" (keys: %s)'
                             % (", ".join(sorted(map(str, warm_start))) or "none"))
        wps, what = warm_start["waypoints"], "warm_start.waypoints"
        legs = warm_start.get("leg_waypoints")
        if isinstance(wps, (list, tuple)) and isinstance(legs, (list, tuple)) and legs and \
                all(isinstance(i, int) and not isinstance(i, bool) and 0 <= i < len(wps) for i in legs) and \
                len(legs) < len(wps):
            wps = [wps[i] for i in legs]          # G2: the legs' ends, not the junctions inside them
    else:
        wps = warm_start
    if isinstance(wps, (str, bytes)) or not hasattr(wps, "__len__") or not hasattr(wps, "__getitem__"):
        raise ValueError("%s: expected a list of [x, y, heading, m] waypoints (start first, goal last), got %s"
                         % (what, type(wps).__name__))
    if not 2 <= len(wps) <= L.MAX_WAYPOINTS:
        raise ValueError("%s: 2 .. %d waypoints expected (start first, goal last), got %d"
                         % (what, L.MAX_WAYPOINTS, len(wps)))
    out = []
    for i, w in enumerate(wps):
        sub = "%s[%d]" % (what, i)
        if isinstance(w, (str, bytes, dict)) or not hasattr(w, "__len__") or len(w) not in (4, 5):
            raise ValueError("%s: expected [x, y, heading, m] (4 numbers, or 5 with kappa), got %r" % (sub, w))
        vals = []
        for v in w:
            if isinstance(v, bool) or not isinstance(v, (int, float)) and not hasattr(v, "__float__"):
                raise ValueError("%s: expected numbers, got %r" % (sub, w))
            v = float(v)
            if not math.isfinite(v):
                raise ValueError("%s: not finite: %r" % (sub, w))
            vals.append(v)
        if not vals[3] > 0:
            raise ValueError("%s: the tangent modulus m (4th number) must be > 0, got %r" % (sub, w))
        out.append(vals)
    return out


def plan(scenario, seed=None, optimizer=None, budget=None, dt=1.0, progress=None, warm_start=None,
         uniform_start=None):
    """Plans a scenario (dict, path or ScenarioSpec) and returns the
    phf-plan/1 dict.

    seed, optimizer: override planner.seed / planner.optimizer.  budget:
    fitness evaluations allowed for each optimisation stage, at least
    populations x particles (None: as many as the generations take).  dt:
    step of the per-UAV samples, s.
    progress: optional callable(stage, generation, evaluations, best) called
    after every generation; a true return value stops the run (the best plan
    so far is returned, with "stopped": true).  warm_start: a previous plan
    dict (its waypoints seed the optimiser) or a list of [x, y, heading, m]
    waypoints; it is used only when its count matches this scenario's graph
    path (a RuntimeWarning says when it is not).  uniform_start: True draws
    each stage's initial population uniformly, as the paper does
    (phf_plan_settings.uniform_start; default False: one heuristic particle).

    Raises ValueError for a bad argument, ScenarioError (a ValueError with
    .path) for a bad scenario ("json.path: reason", an unknown
    planner.optimizer included),
    PhfError when the library rejects the scenario.  A scenario with no path
    (blocked start, unreachable goal, a formation that cannot fly) gives a
    plan with status "infeasible" and a message, as the CLI does.  An
    infeasible plan with a path also has "violations" (the bindings' own
    key; phf-plan does not write it): every broken constraint class, each
    at its worst over the path, where the message names the core's first
    find (doc/PYTHON.md)."""
    _need("plan")
    spec = scenario if isinstance(scenario, ScenarioSpec) else read_scenario(scenario)
    s = L.PlanSettings.from_buffer_copy(spec.settings)
    if seed is not None:
        s.seed = _check_int(seed, "seed", 0, 2 ** 64 - 1)
    if budget is not None:
        s.max_evaluations = _check_budget(budget, s)
    if uniform_start is not None:
        if not isinstance(uniform_start, (bool, int)) or uniform_start not in (0, 1):
            raise ValueError("uniform_start: must be True or False, got %r" % (uniform_start,))
        s.uniform_start = int(uniform_start)
    if not (isinstance(dt, (int, float)) and not isinstance(dt, bool) and math.isfinite(dt)
            and DT_MIN <= dt <= DT_MAX):
        raise ValueError("dt: must be a number of seconds in [%g, %g], got %r" % (DT_MIN, DT_MAX, dt))
    reg = _registry()
    want = optimizer if optimizer is not None else (spec.optimizer or "mhpsga")
    opt = ctypes.POINTER(L.Optimizer)()
    if not isinstance(want, str) or LIB.fn("phf_opt_registry_find")(_byref(reg), want.encode(), _byref(opt)) != 0 \
            or not opt:
        why = 'unknown optimiser "%s" (available: %s)' % (want, _registry_names(reg))
        if optimizer is None:            # from the scenario: a scenario error, as the CLI says
            raise ScenarioError("planner.optimizer", why)
        raise ValueError("optimizer: " + why)
    s.optimizer = opt
    used_name = opt.contents.name.decode()
    failure = []
    if progress is not None:
        def on_progress(_data, stage, generation, evaluations, best):
            try:
                return 1 if progress(stage, generation, evaluations, best) else 0
            except BaseException as exc:  # stop the run, re-raise below
                failure.append(exc)
                return 1
        s.progress = L.PROGRESS_FN(on_progress)
    warm = None
    if warm_start is not None:
        wps = _warm_waypoints(warm_start)
        warm = (L.Waypoint * len(wps))(*[L.Waypoint(*w) for w in wps])
        s.warm_start = ctypes.cast(warm, ctypes.POINTER(L.Waypoint))
        s.n_warm_start = len(wps)

    sc = spec.c
    ws_size = LIB.fn("phf_sizeof_plan_workspace")()
    ws = (ctypes.c_double * (ws_size // 8 + 1))()       # one workspace per call, 8-byte aligned
    r = L.PlanResult()
    st = LIB.fn("phf_plan")(_byref(sc), _byref(s), ws, _byref(r))
    del ws
    if failure:
        raise failure[0]
    f = sc.formation
    try:
        kmax, kdetail = kappa_max(f, detail=True)
        kerr = None
    except Exception as exc:  # PhfError: the formation cannot fly
        kmax, kdetail, kerr = 0.0, None, exc
    if st == 0:
        res, feasible = r, bool(r.feasible)
        kmax = r.kappa_max
        message = None
        if not feasible:
            message = _formation_message(f, kerr) if (r.n_waypoints < 2 and kerr is not None) \
                else violation_message(r)
    elif st in (STATUS_CODES["PHF_E_BLOCKED"], STATUS_CODES["PHF_E_UNREACHABLE"], STATUS_CODES["PHF_E_INFEASIBLE"]):
        res, feasible = None, False
        if st == STATUS_CODES["PHF_E_INFEASIBLE"] and kerr is not None:
            message = _formation_message(f, kerr)
        elif st == STATUS_CODES["PHF_E_BLOCKED"]:
            message = blocked_message(sc, r, kdetail)
        else:
            message = "no path: %s (%s)" % (status_str(st), status_name(st))
    else:
        raise refusal_error(st, r, sc, s)
    if warm is not None and res is not None and res.n_waypoints >= 2 and not res.warm_start_used:
        import warnings
        warnings.warn("warm_start: %d waypoints, none of which fits this scenario's graph path of %d in order: "
                      "not used" % (len(warm), res.n_waypoints), RuntimeWarning, stacklevel=2)
    return _plan_dict(spec, s, res, feasible, message, kmax, used_name, dt)


def _junctions(r):
    """phf_plan_junction for k = 0 .. n_segments: the plan format's waypoints."""
    if r is None or r.n_segments < 1:
        return [], []
    out, legs = [], []
    for k in range(r.n_segments + 1):
        w, is_wp = L.Waypoint(), ctypes.c_int(0)
        _call("phf_plan_junction", ctypes.byref(r), k, ctypes.byref(w), ctypes.byref(is_wp))
        out.append(w)
        if is_wp.value:
            legs.append(k)
    return out, legs


def _plan_dict(spec, s, r, feasible, message, kmax, optimizer, dt):
    f = spec.c.formation
    n_wp = r.n_waypoints if r is not None else 0
    out = {"format": "phf-plan/1", "scenario": spec.name, "status": "ok" if feasible else "infeasible"}
    if not feasible:
        out["message"] = message or "infeasible"
    out["kappa_max"] = _num(kmax)
    out["graph_path"] = [[_num(p.x), _num(p.y)] for p in r.graph_path[:r.n_graph]] if r is not None else []
    # The format's waypoints are the segment ends (segment k runs from waypoint
    # k to k + 1): for G2 the junctions inside each leg too; leg_waypoints (an
    # extra key) lists which of them were optimised.  Same as phf-plan.
    junctions, legs = _junctions(r)
    out["waypoints"] = [[_num(w.x), _num(w.y), _num(w.heading), _num(w.m)] for w in junctions]
    out["leg_waypoints"] = legs
    segs = []
    for k in range(r.n_segments if r is not None else 0):
        seg, info = r.segment[k], r.info[k]
        segs.append({"bezier": [[_num(p.x), _num(p.y)] for p in seg.p], "length": _num(info.length),
                     "max_abs_curvature": _num(info.max_abs_curvature),
                     "bending_energy": _num(info.bending_energy)})
    out["segments"] = segs
    if r is not None:
        c = r.cost
        out["cost"] = {"length": _num(c.length), "bending": _num(c.bending), "radar": _num(c.radar),
                       "penalty": _num(c.penalty), "fitness": _num(c.fitness)}
        out["convergence"] = {"waypoints": [_num(v) for v in r.conv[0][:r.n_conv[0]]],
                              "ph": [_num(v) for v in r.conv[1][:r.n_conv[1]]]}
        out["evaluations"] = int(r.evaluations)
    else:
        out["cost"] = {"length": 0, "bending": 0, "radar": 0, "penalty": 0, "fitness": 0}
        out["convergence"] = {"waypoints": [], "ph": []}
        out["evaluations"] = 0
    joints = []
    for i in range(1, len(junctions) - 1):
        j = r.joint[i]
        joints.append({"curvature_jump": _num(j.curvature_jump),
                       "heading_jumps": [_num(v) for v in j.heading_jump[:f.n_slots]],
                       "speed_jumps": [_num(v) for v in j.speed_jump[:f.n_slots]]})
    out["joints"] = joints
    out["planner"] = {"optimizer": optimizer, "seed": int(s.seed), "continuity": "G2" if s.continuity == 2 else "G1",
                      "dt": dt}
    if r is not None:
        out["kappa_max_exact"] = _num(r.kappa_max_exact)
        out["stopped"] = bool(r.stopped)
        out["warm_start_used"] = bool(r.warm_start_used)
    uavs = []
    ext = [_extrema(r, f, i) for i in range(f.n_slots)]
    for i in range(f.n_slots):
        samples = _samples(r, f, i, dt) if (r is not None and n_wp >= 2) else []
        u = {"slot": i, "offset": [f.slot[i].x, f.slot[i].y]}
        bounds = _uav_bounds(r, f, i, ext[i])
        if bounds is not None:          # extra keys: certified over the whole path
            u["speed_range"] = [_num(bounds[0]), _num(bounds[1])]
            u["max_abs_turn_rate"] = _num(bounds[2])
        u["samples"] = [[_num(v) for v in row] for row in samples]
        uavs.append(u)
    out["uavs"] = uavs
    if not feasible and r is not None and r.n_segments > 0:
        # Bindings only (phf-plan does not write it): every broken constraint
        # class at its worst, where the message names the core's first find.
        out["violations"] = _violations(spec.c, r, kmax, ext)
    return out
