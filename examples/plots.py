#!/usr/bin/env python3
"""Figures of a plan, and of the seed paper's experiments, drawn from phf.plan() results.

Your own scenario and plan (any phf-scenario/1 and phf-plan/1 JSON; the plan
from `phf-plan S -o P` or `json.dump(phf.plan(S), ...)`; without --plan the
scenario is planned here):

    python3 examples/plots.py --scenario S.json [--plan P.json] [-o paths.png]
                              [--kinematics kin.png] [--curvature curv.png] [--dt 0.5]

The paper's figures:

    PYTHONPATH=bindings/python python3 examples/plots.py [OUTDIR] [--seeds N] [--poses 1 2 3 4]

writes PNGs to OUTDIR (default build/plots):
  paths_all.png          all the poses' paths together in their shared environment,
                         as the paper's Fig. 4
  paths_poseN.png        scenario and paths, one pose: obstacles, no-fly
                         zones, radars, Delaunay edges of the threat centres,
                         graph path, final PH path, every UAV's own track
  curvature.png          curvature along each final path against +-kappa_max (Fig. 5)
  convergence.png        best fitness per generation, MHPSGA vs HPSGA over
                         several seeds (Fig. 6)
  kinematics_poseN.png   each UAV's speed and turn rate along its path against its limits
Units: km, m/s, rad/s, 1/km, s.
"""
import argparse
import json
import math
import os
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "bindings" / "python"))
import phf  # noqa: E402

SCENARIOS = REPO / "examples" / "scenarios"
UAV_COLOURS = ["tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray"]


def bezier(ctrl, t, deriv=0):
    c = np.asarray(ctrl, dtype=float)
    n = len(c) - 1
    for _ in range(deriv):
        c, n = n * (c[1:] - c[:-1]), n - 1
    return sum(math.comb(n, i) * (t ** i * (1 - t) ** (n - i))[:, None] * c[i] for i in range(n + 1))


def path_curvature(plan, per_segment=400):
    """Arc length s (km) and curvature kappa (1/km) along the centre path,
    from the control points; NaN between segments so a jump shows as a gap."""
    s_all, k_all, s0 = [], [], 0.0
    t = np.linspace(0, 1, per_segment)
    for seg in plan["segments"]:
        d1, d2 = bezier(seg["bezier"], t, 1), bezier(seg["bezier"], t, 2)
        speed = np.hypot(d1[:, 0], d1[:, 1])
        k = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / speed ** 3
        ds = np.concatenate([[0], np.cumsum((speed[1:] + speed[:-1]) / 2 * np.diff(t))])
        s_all += [s0 + ds, [np.nan]]
        k_all += [k, [np.nan]]
        s0 += seg["length"]
    return np.concatenate(s_all), np.concatenate(k_all)


def draw_threats(ax, sc):
    """Obstacles (grey), no-fly zones (hatched) and radar circles."""
    for o in sc.get("obstacles", []):
        x0, y0, x1, y1 = o["box"]
        nofly = o["type"] == "no_fly"
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor="mistyrose" if nofly else "0.6",
                               edgecolor="firebrick" if nofly else "0.3", hatch="//" if nofly else None, lw=1,
                               label=("no-fly zone" if nofly else "obstacle")))
    for r in sc.get("radars", []):
        ax.add_patch(Circle(r["center"], r["radius"], facecolor="gold", alpha=0.15, edgecolor="darkgoldenrod",
                            ls="--", label="radar"))
        ax.plot(*r["center"], marker="^", color="darkgoldenrod", ms=5)


def finish_map(ax, sc, plan=None):
    """Area limits (widened to a path that leaves the area), equal axes in
    km, one legend entry per label beside the map."""
    x0, y0, x1, y1 = sc["area"]
    if plan is not None and plan["segments"]:
        c = np.concatenate([np.asarray(s["bezier"], dtype=float) for s in plan["segments"]])
        pad = 0.02 * max(x1 - x0, y1 - y0)
        if c[:, 0].min() < x0 or c[:, 1].min() < y0 or c[:, 0].max() > x1 or c[:, 1].max() > y1:
            x0, y0 = min(x0, c[:, 0].min() - pad), min(y0, c[:, 1].min() - pad)
            x1, y1 = max(x1, c[:, 0].max() + pad), max(y1, c[:, 1].max() + pad)
            ax.add_patch(Rectangle(sc["area"][:2], sc["area"][2] - sc["area"][0], sc["area"][3] - sc["area"][1],
                                   fill=False, edgecolor="red", ls="--", lw=1, label="area"))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (km, east)")
    ax.set_ylabel("y (km, north)")
    handles, labels = ax.get_legend_handles_labels()
    uniq = dict(zip(labels, handles))
    ax.legend(uniq.values(), uniq.keys(), fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))


def draw_scenario(ax, sc, plan, inset=False):
    draw_threats(ax, sc)
    centres = [[(o["box"][0] + o["box"][2]) / 2, (o["box"][1] + o["box"][3]) / 2] for o in sc.get("obstacles", [])]
    centres += [r["center"] for r in sc.get("radars", [])]
    if len(centres) >= 3:
        pts = np.array(centres, dtype=float)
        tris = phf.delaunay(pts)
        edges = {tuple(sorted((int(t[i]), int(t[(i + 1) % 3])))) for t in tris for i in range(3)}
        for n, (a, b) in enumerate(sorted(edges)):
            ax.plot(*pts[[a, b]].T, color="0.75", lw=0.6, zorder=1, label="Delaunay edge" if n == 0 else None)
    g = np.array(plan["graph_path"])
    if len(g):
        ax.plot(g[:, 0], g[:, 1], "k--", marker="o", ms=3, lw=1, label="graph path", zorder=3)
    t = np.linspace(0, 1, 200)
    for k, seg in enumerate(plan["segments"]):
        p = bezier(seg["bezier"], t)
        ax.plot(p[:, 0], p[:, 1], color="tab:blue", lw=2, label="final PH path" if k == 0 else None, zorder=4)
    for u in plan["uavs"]:
        smp = np.array(u["samples"])
        if len(smp):
            ax.plot(smp[:, 1], smp[:, 2], color=UAV_COLOURS[u["slot"] % 8], lw=0.7, zorder=5,
                    label="UAV %d track (offset %s km)" % (u["slot"], u["offset"]))
    wps = np.array(plan["waypoints"])
    if len(wps):
        ax.plot(wps[1:-1, 0], wps[1:-1, 1], "s", color="tab:blue", ms=4, label="final waypoints", zorder=6)
    for name, pose, colour in (("start", sc["start"], "green"), ("goal", sc["goal"], "red")):
        ax.plot(pose[0], pose[1], "o", color=colour, ms=8, zorder=7, label=name)
        if inset:
            continue
        ax.annotate("", xy=(pose[0] + 5 * math.cos(pose[2]), pose[1] + 5 * math.sin(pose[2])), xytext=pose[:2],
                    arrowprops=dict(arrowstyle="->", color=colour, lw=1.5), zorder=7)
    if inset:
        ax.set_aspect("equal")
        return
    mark_violations(ax, plan)
    finish_map(ax, sc, plan)


def sharpest_point(plan):
    """Centre-path point of the largest |curvature|, km."""
    t = np.linspace(0, 1, 400)
    best, where = -1.0, None
    for seg in plan["segments"]:
        d1, d2 = bezier(seg["bezier"], t, 1), bezier(seg["bezier"], t, 2)
        k = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.hypot(d1[:, 0], d1[:, 1]) ** 3
        i = int(np.argmax(k))
        if k[i] > best:
            best, where = k[i], bezier(seg["bezier"], t[i:i + 1])[0]
    return where


def _free_corner(sc, plan, w=0.29, h=0.39):
    """Inset position (axes fraction) in the corner with the least drawn
    content (path samples, tracks, threats)."""
    x0, y0, x1, y1 = sc["area"]
    pts = [np.array(u["samples"])[:, 1:3] for u in plan["uavs"] if u["samples"]]
    pts += [np.array([[(o["box"][0] + o["box"][2]) / 2, (o["box"][1] + o["box"][3]) / 2]
                      for o in sc.get("obstacles", [])]).reshape(-1, 2)]
    pts += [np.array([r["center"] for r in sc.get("radars", [])]).reshape(-1, 2)]
    pts += [np.array([sc["start"][:2], sc["goal"][:2]]) ]
    p = np.concatenate(pts)
    fx, fy = (p[:, 0] - x0) / (x1 - x0), (p[:, 1] - y0) / (y1 - y0)
    best = None
    for cx, cy in ((1 - w - 0.01, 1 - h - 0.01), (1 - w - 0.01, 0.06), (0.05, 0.06), (0.05, 1 - h - 0.01)):
        n = int(np.sum((fx > cx - 0.03) & (fx < cx + w + 0.03) & (fy > cy - 0.03) & (fy < cy + h + 0.03)))
        if best is None or n < best[0]:
            best = (n, [cx, cy, w, h])
    return best[1]


def fig_paths(sc, plan, out):
    fig, ax = plt.subplots(figsize=(13.5, 7.5))
    draw_scenario(ax, sc, plan)
    where = sharpest_point(plan) if plan["segments"] else None
    if where is not None:
        # the UAV tracks are 0.4-0.5 km apart: zoom on the sharpest turn to tell them apart
        ins = ax.inset_axes(_free_corner(sc, plan))
        draw_scenario(ins, sc, plan, inset=True)
        half = 2.5
        ins.set_xlim(where[0] - half, where[0] + half)
        ins.set_ylim(where[1] - half, where[1] + half)
        ins.set_xlabel("")
        ins.set_ylabel("")
        ins.tick_params(labelsize=6)
        ins.text(0.02, 0.98, "zoom on the sharpest turn, %.0f x %.0f km" % (2 * half, 2 * half), fontsize=7,
                 transform=ins.transAxes, va="top", bbox=dict(facecolor="white", alpha=0.8, lw=0))
        ax.indicate_inset_zoom(ins, edgecolor="0.3")
    title, bad = paths_title(sc, plan)
    ax.set_title(title, color="firebrick" if bad else "black", fontsize=10 if bad else None)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def curvature_text(plan):
    """"max |kappa| 0.140 > kappa_max 0.080 1/km": the largest certified
    max_abs_curvature of the segments against kappa_max, "<=" only when it
    holds."""
    k = max((s["max_abs_curvature"] for s in plan["segments"]), default=0.0)
    kmax = plan["kappa_max"]
    return "max |kappa| %.3f %s kappa_max %.3f 1/km" % (k, "<=" if k <= kmax else ">", kmax)


def paths_title(sc, plan, width=110):
    """(title, infeasible): the paths figure's title, with a second line
    saying why an infeasible plan is (its message, cut to width)."""
    name = sc.get("name", "") or plan.get("scenario", "")
    title = "%s: status %s, length %.1f km, %s" % (name, plan["status"], plan["cost"]["length"],
                                                   curvature_text(plan))
    if plan["status"] == "ok":
        return title, False
    why = plan.get("message", "infeasible")
    if len(why) > width:
        why = why[:width - 3] + "..."
    n = len(plan.get("violations", []))
    if n > 1:
        why += "\n%d constraint classes broken: %s (x on the map: each at its worst)" % (
            n, ", ".join(v["constraint"] for v in plan["violations"]))
    return "INFEASIBLE -- " + title + "\n" + why, True


def mark_violations(ax, plan):
    """An infeasible plan's broken constraints (phf.plan()'s "violations",
    bindings only: each class at its worst) as red crosses on the map."""
    for n, v in enumerate(plan.get("violations", [])):
        x, y = v["where"]
        if x is None or y is None:
            continue
        ax.plot(x, y, "x", color="red", ms=11, mew=2.5, zorder=8, label="broken constraint" if n == 0 else None)
        what = v["constraint"].replace("_", " ")
        if v.get("obstacle") is not None:
            what += " obstacles[%d]" % v["obstacle"]
        if v.get("slot") is not None:
            what += " UAV %d" % v["slot"]
        ax.annotate(what, (x, y), xytext=(6, 6), textcoords="offset points", fontsize=8, color="red", zorder=8)


POSE_COLOURS = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown"]


def fig_all_paths(results, out):
    """Every pose's final path over the environment they share (paper Fig. 4)."""
    fig, ax = plt.subplots(figsize=(12, 7.5))
    sc0 = results[0][1]
    draw_threats(ax, sc0)
    t = np.linspace(0, 1, 200)
    for k, (name, sc, plan) in enumerate(results):
        colour = POSE_COLOURS[k % len(POSE_COLOURS)]
        for j, seg in enumerate(plan["segments"]):
            p = bezier(seg["bezier"], t)
            ax.plot(p[:, 0], p[:, 1], color=colour, lw=2,
                    label=("%s: %s, %.1f km" % (name, plan["status"], plan["cost"]["length"])) if j == 0 else None)
        for pose, marker in ((sc["start"], "o"), (sc["goal"], "s")):
            ax.plot(pose[0], pose[1], marker, color=colour, ms=7, mec="k")
            ax.annotate("", xy=(pose[0] + 4 * math.cos(pose[2]), pose[1] + 4 * math.sin(pose[2])), xytext=pose[:2],
                        arrowprops=dict(arrowstyle="->", color=colour, lw=1.5))
    ax.set_title("paper poses 1-4: formation-centre PH paths (o start, [] goal, arrows: headings)")
    finish_map(ax, sc0)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def fig_curvature(results, out):
    fig, ax = plt.subplots(figsize=(10, 5))
    kmax = None
    for (name, _, plan), colour in zip(results, plt.cm.tab10.colors):
        s, k = path_curvature(plan)
        ax.plot(s, k, color=colour, lw=1.5, label=name)
        kmax = plan["kappa_max"]
    if kmax is not None:
        ax.axhline(kmax, color="red", ls="--", lw=1.2, label="+kappa_max = %.3f 1/km" % kmax)
        ax.axhline(-kmax, color="red", ls=":", lw=1.2, label="-kappa_max")
        ax.set_ylim(-1.25 * kmax, 1.25 * kmax)
    ax.axhline(0, color="0.5", lw=0.5)
    ax.set_xlabel("arc length of the centre path s (km)")
    ax.set_ylabel("curvature kappa (1/km, > 0 left)")
    ax.set_title("Curvature along the final paths (PH quintics, G1 joins: jumps at waypoints)")
    ax.legend(fontsize=8, loc="lower left", ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def fig_convergence(doc, seeds, out):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    for opt, colour in (("mhpsga", "tab:blue"), ("hpsga", "tab:red")):
        runs = [phf.plan(doc, seed=s, optimizer=opt) for s in seeds]
        for ax, stage, title in ((axes[0], "waypoints", "stage 1: waypoints on Delaunay edges"),
                                 (axes[1], "ph", "stage 2: PH tangent moduli and headings")):
            h = np.array([r["convergence"][stage] for r in runs])
            g = np.arange(1, h.shape[1] + 1)
            for row in h:
                ax.plot(g, row, color=colour, lw=0.5, alpha=0.35)
            ax.plot(g, h.mean(axis=0), color=colour, lw=2.2,
                    label="%s: mean of %d seeds (final %.4f)" % (opt.upper(), len(seeds), h[:, -1].mean()))
            ax.fill_between(g, h.min(axis=0), h.max(axis=0), color=colour, alpha=0.12)
            ax.set_title(title)
            ax.set_xlabel("generation")
            ax.set_ylabel("best fitness 1/(aL + bE + cJr + penalty)")
            ax.grid(alpha=0.3)
    for ax in axes:
        ax.legend(fontsize=8, loc="lower right")
    fig.suptitle("Convergence on %s, MHPSGA vs HPSGA (same particles and evaluations; thin: single seeds, "
                 "band: min..max)" % doc.get("name", ""), fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def fig_kinematics(sc, plan, out):
    f = sc["formation"]
    limits = f["uav"] if isinstance(f["uav"], list) else [f["uav"]] * len(f["slots"])
    fig, axes = plt.subplots(2, 1, figsize=(13.5, 7), sharex=True)
    for u in plan["uavs"]:
        smp = np.array(u["samples"])
        if not len(smp):
            continue
        c = UAV_COLOURS[u["slot"] % 8]
        lab = "UAV %d (x %.2g, y %.2g km)" % (u["slot"], *u["offset"])
        axes[0].plot(smp[:, 0], smp[:, 4], color=c, lw=1.2, label=lab)
        axes[1].plot(smp[:, 0], smp[:, 5], color=c, lw=1.2, label=lab)
    lim0 = limits[0]
    same = all(l == lim0 for l in limits)
    for i, lim in enumerate([lim0] if same else limits):
        who = "every UAV" if same else "UAV %d" % i
        c = "red" if same else UAV_COLOURS[i % 8]
        axes[0].axhline(lim["speed_min"], color=c, ls="--", lw=1, label="speed_min / speed_max (%s)" % who)
        axes[0].axhline(lim["speed_max"], color=c, ls="--", lw=1)
        axes[1].axhline(lim["turn_rate_max"], color=c, ls="--", lw=1, label="+-turn_rate_max (%s)" % who)
        axes[1].axhline(-lim["turn_rate_max"], color=c, ls="--", lw=1)
    axes[0].axhline(f["speed"], color="0.4", ls=":", lw=1, label="formation speed V_f")
    axes[0].set_ylabel("speed (m/s)")
    axes[1].set_ylabel("turn rate (rad/s, > 0 left)")
    axes[1].set_xlabel("time t = s / V_f (s)")
    title = "%s: each UAV's exact speed and turn rate along its own path" % sc.get("name", "")
    if plan["status"] != "ok":
        title = "INFEASIBLE -- " + title + "\n" + plan.get("message", "infeasible")[:110]
    axes[0].set_title(title, color="black" if plan["status"] == "ok" else "firebrick")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def _read_json(path, what):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError) as exc:
        raise SystemExit("plots.py: %s %s: %s" % (what, path, exc))


def plot_one(args):
    """--scenario S [--plan P]: the figures of one scenario's plan."""
    try:
        spec = phf.read_scenario(args.scenario)
    except (OSError, ValueError) as exc:
        raise SystemExit("plots.py: %s: %s" % (args.scenario, exc))
    sc = spec.doc
    if args.plan:
        plan = _read_json(args.plan, "plan")
        if not isinstance(plan, dict) or plan.get("format") != "phf-plan/1":
            raise SystemExit("plots.py: %s: not a phf-plan/1 document" % args.plan)
        if plan.get("scenario", "") != spec.name:
            print("plots.py: warning: %s is a plan of scenario %r, %s is %r" % (args.plan, plan.get("scenario"),
                                                                             args.scenario, spec.name),
                  file=sys.stderr)
    else:
        plan = phf.plan(spec, dt=args.dt)
    out = args.output or Path(args.scenario).stem + "_paths.png"
    fig_paths(sc, plan, out)
    written = [out]
    if args.kinematics:
        fig_kinematics(sc, plan, args.kinematics)
        written.append(args.kinematics)
    if args.curvature:
        fig_curvature([(spec.name or Path(args.scenario).stem, sc, plan)], args.curvature)
        written.append(args.curvature)
    print("%s: %s, %.2f km, %s" % (spec.name or args.scenario, plan["status"], plan["cost"]["length"],
                                   curvature_text(plan)))
    if plan["status"] != "ok":
        print("  " + plan.get("message", "infeasible"))
        if plan.get("violations"):
            print("  every broken constraint, at its worst:")
            for v in plan["violations"]:
                print("    " + v["message"])
    print("written: " + ", ".join(str(w) for w in written))
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog="With --scenario: the figures of that scenario's plan; without: the paper's.")
    ap.add_argument("outdir", nargs="?", default=str(REPO / "build" / "plots"),
                    help="where the paper's PNGs go (without --scenario)")
    ap.add_argument("--poses", type=int, nargs="+", default=[1, 2, 3, 4], help="paper poses to plan")
    ap.add_argument("--seeds", type=int, default=5, help="seeds per optimiser in convergence.png")
    ap.add_argument("--dt", type=float, default=0.5, help="per-UAV sample step, s (when planning here)")
    ap.add_argument("--scenario", help="a phf-scenario/1 JSON file: plot its plan")
    ap.add_argument("--plan", help="with --scenario: a phf-plan/1 JSON file of it (default: plan it here)")
    ap.add_argument("-o", "--output", help="with --scenario: the paths figure (default: <scenario>_paths.png)")
    ap.add_argument("--kinematics", help="with --scenario: also each UAV's speed and turn rate, to this PNG")
    ap.add_argument("--curvature", help="with --scenario: also the curvature along the path, to this PNG")
    args = ap.parse_args(argv)
    if args.scenario:
        return plot_one(args)
    if args.plan or args.output or args.kinematics or args.curvature:
        ap.error("--plan, -o, --kinematics and --curvature go with --scenario")
    out = Path(args.outdir)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    for n in args.poses:
        path = SCENARIOS / ("paper-pose%d.json" % n)
        sc = json.loads(path.read_text())
        plan = phf.plan(sc, dt=args.dt)
        results.append((sc.get("name", path.stem), sc, plan))
        fig_paths(sc, plan, out / ("paths_pose%d.png" % n))
        fig_kinematics(sc, plan, out / ("kinematics_pose%d.png" % n))
        print("%s: %s, %.2f km, fitness %.5f" % (sc.get("name"), plan["status"], plan["cost"]["length"],
                                                 plan["cost"]["fitness"]))
    fig_all_paths(results, out / "paths_all.png")
    fig_curvature(results, out / "curvature.png")
    first = json.loads((SCENARIOS / ("paper-pose%d.json" % args.poses[0])).read_text())
    fig_convergence(first, list(range(1, args.seeds + 1)), out / "convergence.png")
    print("plots written to %s" % os.path.relpath(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
