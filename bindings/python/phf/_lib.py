"""Loading libphf and mirroring its structs with ctypes.

Layouts follow include/phf/*.h field for field.  At load time every mirrored
struct is compared with the library's own ``phf_sizeof_*()``, a few
behavioural probes check field offsets, and, when the headers are at hand
(the source tree, $PHF_INCLUDE, or <prefix>/include beside the library),
every mirror's field names and their order are compared with the struct's
members there, which catches a member the sizes cannot see (one that fits
in the tail padding); see :func:`check_layouts`.  Any mismatch raises
ImportError instead of letting a call corrupt memory.  (The library itself
has no table of member offsets to compare with: tests/python compare every
offset with the C compiler's.)

Capacities (PHF_MAX_SLOTS, ...) size the mirrors.  They come from the
library itself (phf_get_capacities()), so a library built with other values
(``make CPPFLAGS=-DPHF_MAX_OBSTACLES=128``) just works.  For an older library
without that query they are read from include/phf/phf_config.h of the source
tree (or $PHF_INCLUDE), else the defaults below; the environment variable
PHF_CAPACITIES (``PHF_MAX_OBSTACLES=128,...``) overrides those, and when the
library does report its capacities PHF_CAPACITIES must agree with them.
"""
import ctypes
import ctypes.util
import os
from pathlib import Path

#: PHF_ABI_VERSION of the headers these mirrors were written from.
ABI_VERSION = 5

# ---- Capacities (include/phf/phf_config.h defaults) -------------------------
_DEFAULT_CAPACITIES = {
    "PHF_MAX_SLOTS": 8,
    "PHF_MAX_OBSTACLES": 64,
    "PHF_MAX_RADARS": 32,
    "PHF_DT_MAX_POINTS": 256,
    "PHF_MAX_GRAPH_VERTICES": 128,
    "PHF_MAX_WAYPOINTS": 16,
    "PHF_MAX_POPULATIONS": 8,
    "PHF_MAX_PARTICLES": 32,
    "PHF_MAX_GENERATIONS": 256,
    "PHF_MAX_OPTIMIZERS": 16,
}


def _header_defaults(env):
    """Defaults from include/phf/phf_config.h when the headers are at hand
    ($PHF_INCLUDE, else the source tree this package lives in): the
    capacities follow the tree the library is built from."""
    import re
    inc = env.get("PHF_INCLUDE")
    path = Path(inc) if inc else Path(__file__).resolve().parents[3] / "include"
    cfg = path / "phf" / "phf_config.h"
    found = {}
    try:
        text = cfg.read_text()
    except OSError:
        return found
    for name, value in re.findall(r"^#define\s+(PHF_\w+)\s+(\d+)\s*$", text, re.M):
        if name in _DEFAULT_CAPACITIES:
            found[name] = int(value)
    return found


def _env_capacities(env):
    """PHF_CAPACITIES parsed: {name: value}."""
    caps = {}
    text = env.get("PHF_CAPACITIES", "").strip()
    for item in filter(None, (t.strip() for t in text.replace(";", ",").split(","))):
        name, sep, value = item.partition("=")
        name = name.strip()
        if name.startswith("-D"):
            name = name[2:]
        if not sep or name not in _DEFAULT_CAPACITIES or not value.strip().isdigit():
            raise ImportError("PHF_CAPACITIES: cannot read %r (expected NAME=N with NAME one of %s)"
                              % (item, ", ".join(sorted(_DEFAULT_CAPACITIES))))
        caps[name] = int(value)
    return caps


#: phf_capacities fields (phf_status.h) -> phf_config.h names.
_CAPACITY_FIELDS = (("max_slots", "PHF_MAX_SLOTS"), ("max_obstacles", "PHF_MAX_OBSTACLES"),
                    ("max_radars", "PHF_MAX_RADARS"), ("dt_max_points", "PHF_DT_MAX_POINTS"),
                    ("dt_max_triangles", None), ("dt_max_edges", None),
                    ("max_graph_vertices", "PHF_MAX_GRAPH_VERTICES"), ("max_waypoints", "PHF_MAX_WAYPOINTS"),
                    ("max_dim", None), ("max_populations", "PHF_MAX_POPULATIONS"),
                    ("max_particles", "PHF_MAX_PARTICLES"), ("max_generations", "PHF_MAX_GENERATIONS"),
                    ("max_optimizers", "PHF_MAX_OPTIMIZERS"), ("real_size", None))


def library_capacities(cdll):
    """The library's own capacities (phf_get_capacities), every field of
    phf_capacities by its C name, or None for a library without the query."""
    fn = getattr(cdll, "phf_get_capacities", None)
    if fn is None:
        return None
    buf = (ctypes.c_int * 64)()         # room to spare should the struct grow at its end
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_void_p]
    if fn(buf) != 0:
        raise ImportError("phf_get_capacities failed")
    return {name: buf[i] for i, (name, _) in enumerate(_CAPACITY_FIELDS)}


def capacities(env, lib_caps):
    """The capacities to size the mirrors with: the library's when it reports
    them (PHF_CAPACITIES, if set, must agree), else phf_config.h's defaults
    overridden by PHF_CAPACITIES."""
    wanted = _env_capacities(env)
    if lib_caps is None:
        caps = dict(_DEFAULT_CAPACITIES)
        caps.update(_header_defaults(env))
        caps.update(wanted)
        return caps
    if lib_caps.get("real_size") != 8:
        raise ImportError("libphf was built with phf_real of %s bytes; the bindings support double only"
                          % lib_caps.get("real_size"))
    caps = {cname: lib_caps[field] for field, cname in _CAPACITY_FIELDS if cname}
    wrong = ["%s: PHF_CAPACITIES says %d, the library %d" % (k, v, caps[k]) for k, v in wanted.items()
             if caps[k] != v]
    if wrong:
        raise ImportError("libphf's capacities differ from PHF_CAPACITIES (%s)" % "; ".join(wrong))
    derived = {"dt_max_triangles": 2 * (caps["PHF_DT_MAX_POINTS"] + 3), "dt_max_edges": 3 * caps["PHF_DT_MAX_POINTS"],
               "max_dim": 3 * caps["PHF_MAX_WAYPOINTS"]}
    for k, v in derived.items():
        if lib_caps[k] != v:
            raise ImportError("libphf reports %s = %d, the bindings derive %d from phf_config.h's rule: "
                              "update the bindings" % (k, lib_caps[k], v))
    return caps


def _candidates(env):
    """Where to look for the library, in order."""
    explicit = env.get("PHF_LIBRARY")
    if explicit:
        return [Path(explicit)], True
    here = Path(__file__).resolve()
    out = []
    # bindings/python/phf/_lib.py -> the repository root is three levels up.
    for root in here.parents[3:4]:
        out.append(root / "build" / "lib" / "libphf.so")
    # The system's libphf: find_library gives a bare soname ("libphf.so.4")
    # that the dynamic loader resolves (ldconfig cache, LD_LIBRARY_PATH), not
    # a path to test for existence.  A str, not a Path: open_library passes
    # it to CDLL as it is.
    found = ctypes.util.find_library("phf")
    if found:
        out.append(found)
    return out, False


class _DlInfo(ctypes.Structure):
    _fields_ = [("dli_fname", ctypes.c_char_p), ("dli_fbase", ctypes.c_void_p),
                ("dli_sname", ctypes.c_char_p), ("dli_saddr", ctypes.c_void_p)]


def _loaded_path(cdll):
    """The file the dynamic loader opened for cdll (dladdr of one of its
    symbols), as a Path; None when that cannot be told.  A library found by
    soname ("libphf.so.4") is then known by its real place, where its
    headers and the NLopt plugin are looked for."""
    try:
        dladdr = ctypes.CDLL(None).dladdr
        dladdr.restype = ctypes.c_int
        dladdr.argtypes = [ctypes.c_void_p, ctypes.POINTER(_DlInfo)]
        info = _DlInfo()
        if dladdr(ctypes.cast(cdll.phf_abi_version, ctypes.c_void_p), ctypes.byref(info)) and info.dli_fname:
            where = Path(os.fsdecode(info.dli_fname))
            return where if where.is_absolute() else None
    except (AttributeError, OSError, ValueError):
        pass
    return None


def open_library(path=None, env=None):
    """(CDLL, path) of libphf: path, else $PHF_LIBRARY, else the build tree,
    else the system's libphf.  ImportError when none can be opened."""
    env = os.environ if env is None else env
    if path is not None:
        cands, explicit = [Path(path)], True
    else:
        cands, explicit = _candidates(env)
    errors = []
    for cand in cands:
        if not explicit and isinstance(cand, Path) and not cand.exists():
            errors.append("%s: not found" % cand)
            continue
        try:
            cdll = ctypes.CDLL(str(cand))
            return cdll, (_loaded_path(cdll) or cand)
        except OSError as exc:
            errors.append("%s: %s" % (cand, exc))
    raise ImportError("libphf not found (%s). Build it with `make` (it goes to build/lib/libphf.so), "
                      "set PHF_LIBRARY to the path of libphf.so, or install it (`make install`) where the "
                      "dynamic loader finds it (ldconfig, LD_LIBRARY_PATH)." % "; ".join(errors))


_CDLL, _PATH = open_library()
CAPACITIES = capacities(os.environ, library_capacities(_CDLL))
MAX_SLOTS = CAPACITIES["PHF_MAX_SLOTS"]
MAX_OBSTACLES = CAPACITIES["PHF_MAX_OBSTACLES"]
MAX_RADARS = CAPACITIES["PHF_MAX_RADARS"]
DT_MAX_POINTS = CAPACITIES["PHF_DT_MAX_POINTS"]
DT_MAX_TRIANGLES = 2 * (DT_MAX_POINTS + 3)
DT_EDGE_CAPACITY = 3 * DT_MAX_POINTS
MAX_GRAPH_VERTICES = CAPACITIES["PHF_MAX_GRAPH_VERTICES"]
MAX_WAYPOINTS = CAPACITIES["PHF_MAX_WAYPOINTS"]
G2_PIECES = 3                      # PHF_G2_PIECES (phf_g2.h): PH quintics per G2 leg
MAX_SEGMENTS = G2_PIECES * (MAX_WAYPOINTS - 1)
MAX_DIM = 3 * MAX_WAYPOINTS
MAX_POPULATIONS = CAPACITIES["PHF_MAX_POPULATIONS"]
MAX_PARTICLES = CAPACITIES["PHF_MAX_PARTICLES"]
MAX_GENERATIONS = CAPACITIES["PHF_MAX_GENERATIONS"]
MAX_OPTIMIZERS = CAPACITIES["PHF_MAX_OPTIMIZERS"]
OPT_NAME_MAX = 64

real = ctypes.c_double
c_int = ctypes.c_int
c_long = ctypes.c_long
c_short = ctypes.c_short
c_size_t = ctypes.c_size_t


class Vec2(ctypes.Structure):
    _fields_ = [("x", real), ("y", real)]


# ---- phf_formation.h ----------------------------------------------------------
class UavLimits(ctypes.Structure):
    _fields_ = [("speed_min", real), ("speed_max", real), ("turn_rate_max", real)]


class Formation(ctypes.Structure):
    _fields_ = [("n_slots", c_int), ("slot", Vec2 * MAX_SLOTS), ("uav", UavLimits * MAX_SLOTS),
                ("speed", real), ("safety_radius", real)]


class KappaDetail(ctypes.Structure):
    _fields_ = [("slot", c_int), ("limit", c_int), ("turn_sign", c_int),
                ("kappa_turn", real), ("kappa_speed", real)]


class CentreState(ctypes.Structure):
    _fields_ = [("pos", Vec2), ("heading", real), ("kappa", real), ("dkappa", real)]


class UavState(ctypes.Structure):
    _fields_ = [("pos", Vec2), ("heading", real), ("speed", real), ("turn_rate", real)]


# ---- phf_geom.h -----------------------------------------------------------------
class Rect(ctypes.Structure):
    _fields_ = [("xmin", real), ("ymin", real), ("xmax", real), ("ymax", real), ("type", c_int)]


class Radar(ctypes.Structure):
    _fields_ = [("center", Vec2), ("radius", real)]


class ThreatMap(ctypes.Structure):
    _fields_ = [("area", real * 4), ("n_rects", c_int), ("rect", Rect * MAX_OBSTACLES),
                ("n_radars", c_int), ("radar", Radar * MAX_RADARS)]


class CurveCheck(ctypes.Structure):
    _fields_ = [("verdict", c_int), ("lower", real), ("upper", real), ("rect", c_int), ("t", real),
                ("pieces", c_int)]


# ---- phf_delaunay.h ---------------------------------------------------------------
class _DelaunayWork(ctypes.Structure):
    _fields_ = [("scale", real * 2), ("mark", c_int * DT_MAX_TRIANGLES),
                ("stack", c_int * DT_MAX_TRIANGLES), ("cavity", c_int * DT_MAX_TRIANGLES),
                ("bnd", c_int * (3 * (DT_MAX_TRIANGLES + 2))), ("vmap", c_int * (DT_MAX_POINTS + 1))]


class Delaunay(ctypes.Structure):
    _fields_ = [("pts", Vec2 * DT_MAX_POINTS), ("n_points", c_int),
                ("tri", c_int * (3 * DT_MAX_TRIANGLES)), ("adj", c_int * (3 * DT_MAX_TRIANGLES)),
                ("n_triangles", c_int), ("edges", c_int * (2 * DT_EDGE_CAPACITY)), ("n_edges", c_int),
                ("dup_of", c_int * DT_MAX_POINTS), ("n_duplicates", c_int), ("dim", c_int),
                ("work", _DelaunayWork)]


# ---- phf_graph.h ----------------------------------------------------------------------
class Apsp(ctypes.Structure):
    _fields_ = [("n", c_int), ("dist", real * (MAX_GRAPH_VERTICES * MAX_GRAPH_VERTICES)),
                ("next", c_short * (MAX_GRAPH_VERTICES * MAX_GRAPH_VERTICES))]


class Sssp(ctypes.Structure):
    _fields_ = [("n", c_int), ("source", c_int), ("dist", real * MAX_GRAPH_VERTICES),
                ("prev", c_short * MAX_GRAPH_VERTICES), ("done", ctypes.c_ubyte * MAX_GRAPH_VERTICES)]


class Candidate(ctypes.Structure):
    _fields_ = [("p", Vec2), ("a", Vec2), ("b", Vec2), ("lambda_", real), ("kind", c_int), ("threat", c_int * 2)]


MAX_CANDIDATES = MAX_GRAPH_VERTICES - 4


class Candidates(ctypes.Structure):
    _fields_ = [("n", c_int), ("c", Candidate * MAX_CANDIDATES)]


class GraphParams(ctypes.Structure):
    _fields_ = [("safety_radius", real), ("kappa_max", real), ("w_length", real), ("w_radar", real),
                ("w_turn", real), ("radar_d_min", real)]


class Graph(ctypes.Structure):
    _fields_ = [("n", c_int), ("params", GraphParams), ("start", Vec2), ("goal", Vec2), ("start_heading", real),
                ("goal_heading", real), ("vertex", Candidate * MAX_GRAPH_VERTICES),
                ("cost", real * (MAX_GRAPH_VERTICES * MAX_GRAPH_VERTICES)), ("sssp", Sssp), ("cand", Candidates),
                ("dt", Delaunay)]


class GraphPath(ctypes.Structure):
    _fields_ = [("n", c_int), ("vertex", c_int * MAX_WAYPOINTS), ("wp", Candidate * MAX_WAYPOINTS), ("cost", real)]


# ---- phf_ph.h -------------------------------------------------------------------------
class Ph5(ctypes.Structure):
    _fields_ = [("p", Vec2 * 6), ("w", Vec2 * 3), ("sigma", real * 5), ("s", real * 6),
                ("knum", real * 3), ("length", real)]


class Ph5Point(ctypes.Structure):
    _fields_ = [("t", real), ("s", real), ("pos", Vec2), ("d1", Vec2), ("d2", Vec2), ("tangent", Vec2),
                ("heading", real), ("sigma", real), ("kappa", real), ("dkappa_ds", real)]


class Ph5Kmax(ctypes.Structure):
    _fields_ = [("bound", real), ("value", real), ("t_at", real), ("intervals", c_int)]


# ---- phf_optim.h ----------------------------------------------------------------------
class OptSettings(ctypes.Structure):
    _fields_ = [("populations", c_int), ("particles", c_int), ("generations", c_int),
                ("migration_interval", c_int), ("crossover_min", real), ("crossover_max", real),
                ("mutation_min", real), ("mutation_max", real)]


class Optimizer(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("description", ctypes.c_char_p),
                ("run", ctypes.c_void_p), ("config", ctypes.c_void_p)]


class OptRegistry(ctypes.Structure):
    _fields_ = [("entries", Optimizer * MAX_OPTIMIZERS), ("count", c_int)]


class OptResult(ctypes.Structure):
    _fields_ = [("x", real * MAX_DIM), ("fitness", real), ("dim", c_int), ("evaluations", c_long),
                ("generations", c_int), ("termination", c_int), ("history", real * MAX_GENERATIONS),
                ("diversity", real * MAX_GENERATIONS)]


# ---- phf_plan.h -----------------------------------------------------------------------
class Pose(ctypes.Structure):
    _fields_ = [("x", real), ("y", real), ("heading", real)]


class Scenario(ctypes.Structure):
    _fields_ = [("formation", Formation), ("map", ThreatMap), ("start", Pose), ("goal", Pose)]


class Waypoint(ctypes.Structure):
    _fields_ = [("x", real), ("y", real), ("heading", real), ("m", real), ("kappa", real)]


PROGRESS_FN = ctypes.CFUNCTYPE(c_int, ctypes.c_void_p, c_int, c_int, c_long, real)


class PlanSettings(ctypes.Structure):
    _fields_ = [("seed", ctypes.c_uint64), ("opt", OptSettings), ("w_length", real), ("w_bending", real),
                ("w_radar", real), ("samples_per_segment", c_int), ("continuity", c_int),
                ("max_evaluations", c_long), ("optimizer", ctypes.POINTER(Optimizer)),
                ("progress", PROGRESS_FN), ("progress_data", ctypes.c_void_p),
                ("warm_start", ctypes.POINTER(Waypoint)), ("n_warm_start", c_int), ("uniform_start", c_int)]


class SegmentInfo(ctypes.Structure):
    _fields_ = [("length", real), ("max_abs_curvature", real), ("bending_energy", real)]


class PlanCost(ctypes.Structure):
    _fields_ = [("length", real), ("bending", real), ("radar", real), ("penalty", real), ("fitness", real)]


class Joint(ctypes.Structure):
    _fields_ = [("curvature_jump", real), ("heading_jump", real * MAX_SLOTS),
                ("speed_jump", real * MAX_SLOTS), ("turn_rate_jump", real * MAX_SLOTS)]


class PlanViolation(ctypes.Structure):
    _fields_ = [("which", c_int), ("segment", c_int), ("slot", c_int), ("obstacle", c_int), ("t", real),
                ("where", Vec2), ("value", real), ("limit", real), ("decided", c_int), ("lead", c_int)]


class PlanResult(ctypes.Structure):
    _fields_ = [("feasible", c_int), ("violation", PlanViolation), ("stopped", c_int),
                ("kappa_max", real), ("kappa_max_exact", real), ("n_graph", c_int),
                ("graph_path", Vec2 * MAX_WAYPOINTS), ("n_waypoints", c_int),
                ("waypoint", Waypoint * MAX_WAYPOINTS), ("n_segments", c_int), ("segment", Ph5 * MAX_SEGMENTS),
                ("info", SegmentInfo * MAX_SEGMENTS), ("cost", PlanCost), ("joint", Joint * MAX_SEGMENTS),
                ("n_conv", c_int * 2), ("conv", (real * MAX_GENERATIONS) * 2), ("evaluations", c_long),
                ("rate_steps", c_int), ("warm_start_used", c_int), ("input", ctypes.c_char_p),
                ("input_index", c_int)]


# ---- phf_verify.h ------------------------------------------------------------------
class Check(ctypes.Structure):
    _fields_ = [("ok", c_int), ("which", c_int), ("t", real), ("value", real), ("limit", real),
                ("decided", c_int)]


class UavExtrema(ctypes.Structure):
    _fields_ = [("speed_lo_cert", real), ("speed_lo", real), ("speed_hi", real), ("speed_hi_cert", real),
                ("turn_rate", real), ("turn_rate_cert", real), ("t_speed_lo", real), ("t_speed_hi", real),
                ("t_turn_rate", real), ("converged", c_int), ("questions", c_int)]


class UavSample(ctypes.Structure):
    _fields_ = [("t", real), ("x", real), ("y", real), ("heading", real), ("speed", real),
                ("turn_rate", real), ("curvature", real)]


SAMPLE_FN = ctypes.CFUNCTYPE(c_int, ctypes.c_void_p, ctypes.POINTER(UavSample))

#: mirrored struct -> the library's layout query.  A query the library does
#: not export means that module has not landed in this build: its functions
#: are then unavailable (see Library.has).
LAYOUTS = {
    "uav_limits": UavLimits, "formation": Formation, "kappa_detail": KappaDetail,
    "centre_state": CentreState, "uav_state": UavState,
    "rect": Rect, "radar": Radar, "threat_map": ThreatMap,
    "delaunay": Delaunay, "apsp": Apsp, "sssp": Sssp,
    "candidates": Candidates, "graph": Graph, "graph_path": GraphPath,
    "ph5": Ph5, "ph5_point": Ph5Point, "ph5_kmax": Ph5Kmax,
    "opt_settings": OptSettings, "optimizer": Optimizer, "opt_registry": OptRegistry,
    "opt_result": OptResult,
    "scenario": Scenario, "plan_settings": PlanSettings, "plan_result": PlanResult,
    "uav_extrema": UavExtrema, "check": Check,
}
#: mirror (a name in this module) -> the C struct it mirrors, for the field
#: check against the headers (see check_fields).  phf_capacities is read by
#: position (_CAPACITY_FIELDS), so its field names are checked too.
C_STRUCTS = {
    "Vec2": "phf_vec2", "UavLimits": "phf_uav_limits", "Formation": "phf_formation",
    "KappaDetail": "phf_kappa_detail", "CentreState": "phf_centre_state", "UavState": "phf_uav_state",
    "Rect": "phf_rect", "Radar": "phf_radar", "ThreatMap": "phf_threat_map", "Delaunay": "phf_delaunay",
    "Apsp": "phf_apsp", "Sssp": "phf_sssp", "Candidate": "phf_candidate", "Candidates": "phf_candidates",
    "GraphParams": "phf_graph_params", "Graph": "phf_graph", "GraphPath": "phf_graph_path",
    "Ph5": "phf_ph5", "Ph5Point": "phf_ph5_point", "Ph5Kmax": "phf_ph5_kmax",
    "OptSettings": "phf_opt_settings", "Optimizer": "phf_optimizer", "OptRegistry": "phf_opt_registry",
    "OptResult": "phf_opt_result", "Pose": "phf_pose", "Scenario": "phf_scenario", "Waypoint": "phf_waypoint",
    "PlanSettings": "phf_plan_settings", "SegmentInfo": "phf_segment_info", "PlanCost": "phf_plan_cost",
    "Joint": "phf_joint", "PlanViolation": "phf_plan_violation", "PlanResult": "phf_plan_result",
    "UavExtrema": "phf_uav_extrema", "UavSample": "phf_uav_sample", "CurveCheck": "phf_curve_check",
    "Check": "phf_check",
}

#: Structs another layout query must exist for before the module is usable:
#: the planner needs the PH segment and scenario layouts too.
MODULES = {
    "formation": ("formation", "kappa_detail", "centre_state", "uav_state"),
    "geom": ("rect", "radar", "threat_map"),
    "delaunay": ("delaunay",),
    "graph": ("apsp", "sssp"),
    "waypoint_graph": ("candidates", "graph", "graph_path", "threat_map", "delaunay"),
    "ph": ("ph5", "ph5_point", "ph5_kmax"),
    "optim": ("opt_settings", "optimizer", "opt_registry"),
    "plan": ("scenario", "plan_settings", "plan_result", "ph5", "threat_map", "formation", "uav_extrema", "check"),
}

P = ctypes.POINTER
_vp = ctypes.c_void_p
# name -> (restype, argtypes); status-returning functions have restype c_int.
PROTOTYPES = {
    "phf_status_str": (ctypes.c_char_p, [c_int]),
    "phf_status_name": (ctypes.c_char_p, [c_int]),
    "phf_abi_version": (c_int, []),
    "phf_version": (ctypes.c_char_p, []),
    "phf_sin": (real, [real]), "phf_cos": (real, [real]),
    "phf_atan2": (real, [real, real]), "phf_wrap_angle": (real, [real]),
    "phf_formation_validate": (c_int, [P(Formation)]),
    "phf_formation_kappa_max": (c_int, [P(Formation), P(real), P(KappaDetail)]),
    "phf_formation_kappa_exact": (c_int, [P(Formation), P(real), P(KappaDetail)]),
    "phf_uav_state_exact": (c_int, [Vec2, real, P(CentreState), P(UavState)]),
    "phf_uav_state_approx": (c_int, [Vec2, real, P(CentreState), P(UavState)]),
    "phf_threat_map_validate": (c_int, [P(ThreatMap)]),
    "phf_point_rect_distance": (c_int, [Vec2, P(Rect), P(real)]),
    "phf_point_area_slack": (c_int, [P(ThreatMap), Vec2, P(real)]),
    "phf_constraint_str": (ctypes.c_char_p, [c_int]),
    "phf_verify_curvature": (c_int, [P(Vec2), real, P(Check)]),
    "phf_verify_uav": (c_int, [P(Vec2), Vec2, real, real, real, real, P(Check)]),
    "phf_verify_eval": (c_int, [P(Vec2), Vec2, real, real, P(real), P(real), P(real)]),
    "phf_verify_uav_extrema": (c_int, [P(Vec2), Vec2, real, real, P(UavExtrema)]),
    "phf_verify_curvature": (c_int, [P(Vec2), real, P(Check)]),
    "phf_bezier_clearance": (c_int, [P(ThreatMap), P(Vec2), c_int, real, c_int, P(CurveCheck)]),
    "phf_bezier_min_distance": (c_int, [P(ThreatMap), P(Vec2), c_int, real, c_int, P(CurveCheck)]),
    "phf_delaunay_build": (c_int, [P(Delaunay), P(Vec2), c_int]),
    "phf_delaunay_validate": (c_int, [P(Delaunay)]),
    "phf_floyd_warshall": (c_int, [c_int, P(real), P(Apsp)]),
    "phf_apsp_path": (c_int, [P(Apsp), c_int, c_int, P(c_int), c_int, P(c_int)]),
    "phf_dijkstra": (c_int, [c_int, P(real), c_int, P(Sssp)]),
    "phf_sssp_path": (c_int, [P(Sssp), c_int, P(c_int), c_int, P(c_int)]),
    "phf_graph_build": (c_int, [P(ThreatMap), P(GraphParams), Vec2, real, Vec2, real, P(Graph)]),
    "phf_graph_search": (c_int, [P(Graph), P(GraphPath)]),
    "phf_ph5_from_preimage": (c_int, [Vec2, Vec2, Vec2, Vec2, P(Ph5)]),
    "phf_ph5_hermite": (c_int, [Vec2, real, real, Vec2, real, real, P(Ph5)]),
    "phf_ph5_hermite_candidates": (c_int, [Vec2, real, real, Vec2, real, real, P(Ph5)]),
    "phf_ph5_eval": (c_int, [P(Ph5), real, P(Ph5Point)]),
    "phf_ph5_position": (c_int, [P(Ph5), real, P(Vec2)]),
    "phf_ph5_arc_length": (c_int, [P(Ph5), real, P(real)]),
    "phf_ph5_param_at_length": (c_int, [P(Ph5), real, P(real)]),
    "phf_ph5_eval_at_length": (c_int, [P(Ph5), real, P(Ph5Point)]),
    "phf_ph5_total_turning": (c_int, [P(Ph5), P(real)]),
    "phf_ph5_bending_energy": (c_int, [P(Ph5), real, P(real), P(real)]),
    "phf_ph5_max_curvature": (c_int, [P(Ph5), real, P(Ph5Kmax)]),
    "phf_ph5_split": (c_int, [P(Ph5), real, P(Ph5), P(Ph5)]),
    "phf_opt_settings_default": (c_int, [P(OptSettings)]),
    "phf_opt_registry_init": (c_int, [P(OptRegistry)]),
    "phf_opt_registry_find": (c_int, [P(OptRegistry), ctypes.c_char_p, P(P(Optimizer))]),
    "phf_opt_registry_names": (c_int, [P(OptRegistry), ctypes.c_char_p, c_size_t]),
    "phf_plan_settings_default": (c_int, [P(PlanSettings)]),
    "phf_plan": (c_int, [P(Scenario), P(PlanSettings), _vp, P(PlanResult)]),
    "phf_plan_sample_uav": (c_int, [P(PlanResult), P(Formation), c_int, real, SAMPLE_FN, _vp]),
    "phf_plan_junction": (c_int, [P(PlanResult), c_int, P(Waypoint), P(c_int)]),
    "phf_sizeof_plan_workspace": (c_size_t, []),
}


class Library:
    """One loaded libphf: the CDLL with prototypes set, and what it offers."""

    def __init__(self, cdll, path):
        self.cdll = cdll
        self.path = str(path)
        self.sizes = {}
        self.modules = set()
        for name, (restype, argtypes) in PROTOTYPES.items():
            fn = getattr(cdll, name, None)
            if fn is not None:
                fn.restype = restype
                fn.argtypes = argtypes

    def has(self, symbol):
        return hasattr(self.cdll, symbol)

    def fn(self, symbol):
        return getattr(self.cdll, symbol)


def _sizeof(cdll, name):
    fn = getattr(cdll, "phf_sizeof_" + name, None)
    if fn is None:
        return None
    fn.restype = c_size_t
    fn.argtypes = []
    return int(fn())


def _raw(lib, name, restype=c_int):
    """A fresh function pointer without argtypes: the probes pass whatever
    struct classes are current (so a test can swap in a wrong mirror)."""
    fn = lib.cdll[name]
    fn.restype = restype
    return fn


def _probe_formation(lib):
    """kappa_max of the paper's formation: 0.45 1/km set by V_min of slot 1."""
    f = Formation()
    f.n_slots = 3
    for i, (x, y) in enumerate([(0.5, 0.0), (-0.3, 0.4), (-0.3, -0.4)]):
        f.slot[i] = Vec2(x, y)
        f.uav[i] = UavLimits(80.0, 125.0, 0.1)
    f.speed, f.safety_radius = 100.0, 0.6
    k, d = real(0.0), KappaDetail()
    st = _raw(lib, "phf_formation_kappa_max")(ctypes.byref(f), ctypes.byref(k), ctypes.byref(d))
    ok = st == 0 and abs(k.value - 0.45) < 1e-12 and d.slot == 1 and d.limit == 2 and \
        abs(d.kappa_turn - 0.8) < 1e-12
    return ok, "phf_formation_kappa_max on the paper's formation gave status %d, %r, slot %d" % (
        st, k.value, d.slot)


def _probe_delaunay(lib):
    """Unit square and its centre: 4 triangles, 8 edges, every point used."""
    pts = (Vec2 * 5)(Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0.5, 0.5))
    dt = Delaunay()
    st = _raw(lib, "phf_delaunay_build")(ctypes.byref(dt), pts, 5)
    ok = st == 0 and dt.n_points == 5 and dt.dim == 2 and dt.n_triangles == 4 and dt.n_edges == 8 \
        and dt.n_duplicates == 0 and list(dt.dup_of[:5]) == [0, 1, 2, 3, 4] and dt.pts[4].x == 0.5
    return ok, "phf_delaunay_build on a square gave status %d, %d points, %d triangles, dim %d" % (
        st, dt.n_points, dt.n_triangles, dt.dim)


def _probe_ph(lib):
    """w = (1, 1, 1): the unit segment from p0, sigma = 1, length 1."""
    seg = Ph5()
    one = Vec2(1.0, 0.0)
    st = _raw(lib, "phf_ph5_from_preimage")(Vec2(2.0, 3.0), one, one, one, ctypes.byref(seg))
    ok = st == 0 and seg.p[0].x == 2.0 and seg.p[0].y == 3.0 and abs(seg.p[5].x - 3.0) < 1e-15 \
        and abs(seg.length - 1.0) < 1e-15 and abs(seg.s[5] - 1.0) < 1e-15 and seg.w[2].x == 1.0 \
        and all(abs(v - 1.0) < 1e-15 for v in seg.sigma) and all(v == 0.0 for v in seg.knum)
    return ok, "phf_ph5_from_preimage on a straight line gave status %d, length %r" % (st, seg.length)


def _probe_plan(lib):
    """Default planner settings are the paper's values; and sampling a
    hand-made one-segment result (a 1 km straight line from (1, 2) heading
    +x) gives the UAV at (1 + s, 2.1) every 0.5 km at 100 m/s, turning at 0:
    checks PlanResult.n_waypoints / .n_segments / .segment and UavSample."""
    s = PlanSettings()
    st = _raw(lib, "phf_plan_settings_default")(ctypes.byref(s))
    ok = st == 0 and s.seed == 1 and s.opt.populations == 5 and s.opt.particles == 20 \
        and s.opt.generations == 50 and s.opt.migration_interval == 5 and s.w_length == 0.03 \
        and s.w_bending == 0.03 and s.w_radar == 0.1 and s.samples_per_segment == 50 \
        and s.continuity == 1 and s.max_evaluations == 0 and not s.optimizer and s.n_warm_start == 0 \
        and getattr(s, "uniform_start", 0) == 0
    if not ok:
        return False, "phf_plan_settings_default gave status %d, populations %d, samples %d" % (
            st, s.opt.populations, s.samples_per_segment)
    r = PlanResult()
    r.n_waypoints = 2
    r.n_segments = 1
    one = Vec2(1.0, 0.0)
    st = _raw(lib, "phf_ph5_from_preimage")(Vec2(1.0, 2.0), one, one, one, ctypes.byref(r.segment[0]))
    f = Formation()
    f.n_slots, f.speed, f.safety_radius = 1, 100.0, 0.2
    f.slot[0] = Vec2(0.0, 0.1)
    f.uav[0] = UavLimits(50.0, 150.0, 0.1)
    rows = []

    def on_sample(_data, p):
        q = p.contents
        rows.append((q.t, q.x, q.y, q.heading, q.speed, q.turn_rate))
        return 0
    cb = ctypes.CFUNCTYPE(c_int, ctypes.c_void_p, ctypes.POINTER(UavSample))(on_sample)
    fn = _raw(lib, "phf_plan_sample_uav")
    st2 = fn(ctypes.byref(r), ctypes.byref(f), 0, real(5.0), cb, None)
    want = [(0.0, 1.0, 2.1), (5.0, 1.5, 2.1), (10.0, 2.0, 2.1)]
    ok = st == 0 and st2 == 0 and len(rows) == 3 and all(
        abs(a[0] - b[0]) < 1e-9 and abs(a[1] - b[1]) < 1e-12 and abs(a[2] - b[2]) < 1e-12
        and abs(a[4] - 100.0) < 1e-9 and abs(a[5]) < 1e-12 and abs(a[3]) < 1e-12 for a, b in zip(rows, want))
    return ok, "phf_plan_sample_uav on a straight segment gave status %d, samples %s" % (st2, rows[:3])


PROBES = {"formation": _probe_formation, "delaunay": _probe_delaunay, "ph": _probe_ph,
          "plan": _probe_plan}


def _strip_c_comments(text):
    import re
    return re.sub(r"//[^\n]*", "", re.sub(r"/\*.*?\*/", " ", text, flags=re.S))


def _decl_names(decl):
    """Member names of one C declaration ("phf_real x, y[3]", "struct {...} work",
    "int (*fn)(void)"), or None when it cannot be read."""
    import re
    decl = " ".join(decl.split())
    if not decl:
        return []
    if "{" in decl:                     # a nested struct or union: the names after its body
        decl = "int " + decl[decl.rindex("}") + 1:]
    fp = re.findall(r"\(\s*\*\s*(\w+)\s*\)\s*\(", decl)
    if fp:
        return fp if len(fp) == 1 else None
    decl = re.sub(r"\[[^\]]*\]", "", decl)          # array sizes
    decl = re.sub(r":\s*\w+", "", decl)               # bit fields
    names = []
    for i, part in enumerate(decl.split(",")):
        words = re.findall(r"\w+", part)
        if not words or (i == 0 and len(words) < 2):
            return None
        names.append(words[-1])
    return names


def header_struct_fields(include_dir):
    """{C struct name: [member names in order]} of every struct defined in
    include_dir/phf/*.h.  A struct whose body has preprocessor lines or a
    member this reader cannot name is left out (it is then not checked)."""
    import re
    out = {}
    for h in sorted(Path(include_dir, "phf").glob("*.h")):
        try:
            text = _strip_c_comments(h.read_text())
        except (OSError, UnicodeDecodeError):
            continue
        for m in re.finditer(r"\bstruct\s+(\w+)\s*\{", text):
            depth, i = 0, m.end() - 1
            for i in range(m.end() - 1, len(text)):
                depth += {"{": 1, "}": -1}.get(text[i], 0)
                if depth == 0:
                    break
            body = text[m.end():i]
            if depth != 0 or "#" in body:
                continue
            decls, cur, d = [], [], 0
            for ch in body:
                d += {"{": 1, "}": -1}.get(ch, 0)
                if ch == ";" and d == 0:
                    decls.append("".join(cur))
                    cur = []
                else:
                    cur.append(ch)
            names = []
            for decl in decls:
                got = _decl_names(decl)
                if got is None:
                    names = None
                    break
                names += got
            if names:
                out[m.group(1)] = names
    return out


def include_dir(env, lib_path):
    """The headers the mirrors are checked against: $PHF_INCLUDE, else the
    source tree this package lives in, else <prefix>/include beside the
    loaded library's <prefix>/lib; None when none has phf/phf.h."""
    cands = []
    if env.get("PHF_INCLUDE"):
        cands.append(Path(env["PHF_INCLUDE"]))
    cands.append(Path(__file__).resolve().parents[3] / "include")
    if lib_path is not None:
        lib = Path(lib_path)
        if lib.is_absolute():
            cands.append(lib.resolve().parent.parent / "include")
    for c in cands:
        if (c / "phf" / "phf.h").is_file():
            return c
    return None


def _mirror_names(cls):
    # ctypes names that are C keywords in Python get a trailing "_" (lambda_)
    return [f[0][:-1] if f[0].endswith("_") else f[0] for f in cls._fields_]


def check_fields(fields, mirrors=None):
    """Compares each mirror's field names, in order, with its C struct's
    members as the headers declare them ({C name: [names]}, see
    header_struct_fields): a list of the differences, empty when they agree.
    The sizes cannot see a member missing from the mirror when it fits in
    the struct's tail padding (phf_plan_settings.uniform_start did)."""
    g = globals()
    mirrors = C_STRUCTS if mirrors is None else mirrors
    wrong = []
    pairs = [("%s (%s)" % (c, py), _mirror_names(g[py]), c) for py, c in mirrors.items()]
    pairs.append(("phf_capacities (_CAPACITY_FIELDS)", [f for f, _ in _CAPACITY_FIELDS], "phf_capacities"))
    for label, have, cname in pairs:
        want = fields.get(cname)
        if want is None or have == want:
            continue
        missing = [n for n in want if n not in have]
        extra = [n for n in have if n not in want]
        why = []
        if missing:
            why.append("the mirror lacks %s" % ", ".join(missing))
        if extra:
            why.append("the header has no %s" % ", ".join(extra))
        if not why:
            why.append("members in another order: header %s, mirror %s" % (", ".join(want), ", ".join(have)))
        wrong.append("%s: %s" % (label, "; ".join(why)))
    return wrong


def check_layouts(lib, layouts=None, probes=None, headers=None):
    """Compares every mirrored struct with the library (its sizes, then the
    behavioural probes) and, when headers (an include directory) is given,
    every mirror's field names with the struct's members there; raises
    ImportError on any mismatch.  Fills lib.sizes and lib.modules (the
    modules usable)."""
    layouts = LAYOUTS if layouts is None else layouts
    probes = PROBES if probes is None else probes
    abi = lib.fn("phf_abi_version")()
    if abi != ABI_VERSION:
        raise ImportError("libphf at %s has ABI version %d, these bindings were written for %d: "
                          "rebuild the library or update the bindings" % (lib.path, abi, ABI_VERSION))
    wrong = []
    for name, cls in layouts.items():
        size = _sizeof(lib.cdll, name)
        lib.sizes[name] = size
        if size is not None and size != ctypes.sizeof(cls):
            wrong.append("%s: library %d bytes, binding %d" % (name, size, ctypes.sizeof(cls)))
    if wrong:
        raise ImportError("libphf at %s does not match the Python mirrors of its structs (%s). The "
                          "library was probably built with other capacities (set PHF_CAPACITIES, "
                          "e.g. PHF_CAPACITIES=PHF_MAX_OBSTACLES=128) or from other headers. "
                          "Refusing to run." % (lib.path, "; ".join(wrong)))
    for module, needs in MODULES.items():
        if all(lib.sizes.get(n) is not None for n in needs):
            lib.modules.add(module)
    for module, probe in probes.items():
        if module in lib.modules:
            ok, what = probe(lib)
            if not ok:
                raise ImportError("libphf at %s: field layout check failed for module %s (%s). "
                                  "Refusing to run." % (lib.path, module, what))
    if headers is not None:
        wrong = check_fields(header_struct_fields(headers))
        if wrong:
            raise ImportError("the Python mirrors of libphf's structs do not match the headers in %s (%s): "
                              "update bindings/python/phf/_lib.py. Refusing to run." % (headers, "; ".join(wrong)))
    return lib


def open_plugin(lib_path, env=None):
    """(CDLL, path) of the NLopt optimiser plugin (plugins/nlopt), or
    (None, None) when there is none: $PHF_NLOPT_LIBRARY (an error if it
    cannot be opened), else libphf_nlopt.so beside libphf.  The plugin
    links against libphf's soname, so it shares the libphf loaded here."""
    env = os.environ if env is None else env
    explicit = env.get("PHF_NLOPT_LIBRARY")
    cand = Path(explicit) if explicit else Path(lib_path).with_name("libphf_nlopt.so")
    if not explicit and not cand.exists():
        return None, None
    try:
        cdll = ctypes.CDLL(str(cand))
        cdll.phf_nlopt_register.restype = ctypes.c_int
        cdll.phf_nlopt_register.argtypes = [ctypes.c_void_p]
        return cdll, cand
    except (OSError, AttributeError) as exc:
        if explicit:
            raise ImportError("PHF_NLOPT_LIBRARY=%s: %s" % (cand, exc)) from None
        return None, None


def load(path=None, env=None):
    """Loads and checks libphf (path, else the library found at import).
    Raises ImportError when it is missing or does not match the mirrors."""
    if path is None:
        cdll, where = _CDLL, _PATH
    else:
        cdll, where = open_library(path, env)
    lib_caps = library_capacities(cdll)
    if lib_caps is not None:
        caps = capacities({}, lib_caps)
        if caps != CAPACITIES:
            diff = ", ".join("%s %d (mirrors %d)" % (k, caps[k], CAPACITIES[k]) for k in caps if caps[k] != CAPACITIES[k])
            raise ImportError("libphf at %s was built with other capacities than the mirrors of this process "
                              "(%s): load it in a fresh process" % (where, diff))
    return check_layouts(Library(cdll, where), headers=include_dir(os.environ if env is None else env, where))
