"""Lean scenes, accepted by measurement (issue 19, parts 1-2).

    scripts/lean [--scenes S_lean,...] [--levels medium] [--methods mps,vof] [--jobs J]

A lean scene S_lean (mpsCases/S_lean.toml, foamCases/S_lean) is the scene S with only the
water its scored lines need; its case file says which cuts it makes and why. For each lean
scene, level and method this runs S and S_lean through the study runner's cache, compares
each run on S's lines over the averaging window and over the window's two halves, and
tabulates the cost (particles or cells, steps, CPU s per simulated second) and every scored
quantity of both:

  C              q / H_e^1.5 from the surface line at the head gauge (Scene.expectations)
  upstream depth the curved beds' mean depth over x in [-1.9, -1.5] m
  nappe          RMSE against the lines' reference, and the lean surface against the full one
  crest profile  the speed profile over the crest, lean against full
  bed pressure   along the crest and the chute, lean against full

A quantity passes when the lean run differs from the full one by no more than the larger of
the full run's noise and 1 % of its scale. The noise is the larger of two: the run-to-run
noise, the largest difference between the full run and its reruns with a time step 2 %
shorter and 2 % longer (Courant number 0.49 and 0.51 instead of both methods' default 0.5:
the same physics, trajectories that part from the first within the averaging window, as a
particle run's does from any change),
and the window mean's own, half the difference of the means over the window's two halves.
The scales: the value itself for
scalars, H_d (or the critical depth) for surfaces and their errors, the full profile's largest
speed, rho g H_d (or rho g y_c) for bed pressures and their errors. The lean variant is kept
when every quantity passes.

Writes results/lean/<S_lean>/<method>_<level>.md and lean.json beside it.
"""
import argparse
import math
import sys
from pathlib import Path

import numpy as np

from .common import (LOCAL_JOBS_HELP, ROOT, add_study_arguments, console_log, results_root, sets_tag,
                     write_json, write_text)
from .comparison import compare, curve_columns, hydraulics
from .runner import Context, run_many
from .scenes import FOAM_LEVELS, G, LEAN_SUFFIX, LEVELS, RHO, full_scene_name, load_scene
from .spec import RunSpec

FLOOR = 0.01        # the 1 % floor of the acceptance
# The reruns that measure the full run's run-to-run noise: Courant 0.49 and 0.51 against the
# default 0.5 of both methods ([time] courant; controlDict maxCo = maxAlphaCo).
NOISE_SETS = {"mps": ({"time.courant": "0.49"}, {"time.courant": "0.51"}),
              "vof": ({"maxCo": "0.49"}, {"maxCo": "0.51"})}


def lean_scenes():
    """The lean scenes: mpsCases/*_lean.toml whose full scene exists."""
    return [p.stem for p in sorted((ROOT / "mpsCases").glob(f"*{LEAN_SUFFIX}.toml"))
            if (ROOT / "mpsCases" / f"{full_scene_name(p.stem)}.toml").is_file()]


def scales(scene):
    """(length, pressure) scales of a scene's 1 % floor: H_d and rho g H_d on an ogee, the
    critical depth y_c and rho g y_c on a curved bed."""
    hd = scene.bed.get("design_head")
    if hd is None and scene.discharge:
        hd = (scene.discharge ** 2 / G) ** (1.0 / 3.0)
    if not hd:
        raise ValueError(f"{scene.name}: no design head and no discharge to scale the 1 % floor by")
    return hd, RHO * G * hd


def halves(window):
    a, b = window
    m = 0.5 * (a + b)
    return (a, m), (m, b)


def curve_map(cmp, method):
    """{curve: (coordinates, values)} of one comparison; a surface with a reference keeps
    only the stations where the reference has values, where it is scored (upstream of
    them a shallower approach lowers the level by its larger velocity head: the energy
    head, which C reads, is what the two runs share there)."""
    out = {}
    for curve in cmp.get("curves", {}):
        data = curve_columns(cmp, curve)
        if data is None:
            continue
        x, y = np.asarray(data["coordinate"], float), np.asarray(data[method], float)
        keep = np.isfinite(np.asarray(data["reference"], float))
        if curve.endswith("_elevation") and keep.any():
            x, y = x[keep], y[keep]
        out[curve] = (x, y)
    return out


def kind_of(curve):
    return "surface" if curve.endswith("_elevation") else \
        "pressure" if curve.endswith("_p") else \
        "profile" if curve.endswith("_speed") else None


def rms_difference(a, b):
    """RMS of a - b over the stations where both have values (NaN when none)."""
    (xa, ya), (xb, yb) = a, b
    if len(xa) != len(xb) or not np.allclose(xa, xb):
        yb = np.interp(xa, xb, yb, left=np.nan, right=np.nan)
    ok = np.isfinite(ya) & np.isfinite(yb)
    return float(np.sqrt(np.mean((ya[ok] - yb[ok]) ** 2))) if ok.any() else math.nan


def vof_clip_top(full, lean, level):
    """Where the lean scene's VOF domain is lower than the full one's ([mesh] top), the y
    both are compared under: half a cell below the lean top (the lines were drawn for the
    full domain; above the lean top there is only the full run's air). None otherwise."""
    top_full, top_lean = full.mesh.get("top"), lean.mesh.get("top")
    if top_full is None or top_lean is None or top_lean >= top_full:
        return None
    return top_lean - 0.5 * lean.spacing_at(level)


def run_scores(scene, rec, method, ctx, out_root, log, with_halves=True, clip_top=None):
    """The comparisons of one run on its scene's lines (clipped to y <= clip_top if given):
    {'all'} and, with_halves, {'half1', 'half2'}, each {'hyd', 'ref', 'curves', 'window'}
    (a noise rerun needs only 'all')."""
    win = scene.window_for(rec.get("target_end_s"))[:2]
    windows = (("all", win),) + (tuple(zip(("half1", "half2"), halves(win))) if with_halves else ())
    out = {}
    for tag, w in windows:
        folder = f"{rec['name']}_lean_{tag}" + (f"_under{clip_top:g}" if clip_top is not None else "")
        cmp = compare(scene, ctx, out_root / folder, **{method: rec},
                      window=w, plots=False, log=log, clip_top=clip_top)
        if not cmp.get("ok"):
            raise RuntimeError(f"{scene.name}/{rec['name']}: comparison failed: {cmp.get('reason')}")
        ref = {c: m.get(f"{method}_vs_reference") for c, m in cmp["curves"].items()}
        out[tag] = {"hyd": hydraulics(scene, cmp, method), "ref": ref,
                    "curves": curve_map(cmp, method), "window": list(w)}
    return out


def noise_of(s, get, reruns=(), distance=lambda a, b: abs(a - b)):
    """max(half the distance of the two half-window values, the distance of each rerun's to
    the run's): `get` picks a value (a number, or a curve with distance=rms_difference) from
    one window's scores, None when it has none."""
    def d(a, b):
        return math.nan if a is None or b is None else distance(a, b)
    out = [0.5 * d(get(s["half1"]), get(s["half2"]))] + [d(get(r["all"]), get(s["all"])) for r in reruns]
    out = [x for x in out if math.isfinite(x)]
    return max(out) if out else math.nan


def judge(full, lean, scale_len, scale_p, reruns=()):
    """Rows [quantity, unit, full, lean, difference, noise, tolerance, pass] of two
    run_scores (reruns: the scores of the full run's noise reruns)."""
    rows = []

    def add(name, unit, f, l, diff, noise, scale):
        tol = max(noise if math.isfinite(noise) else 0.0, FLOOR * abs(scale))
        ok = math.isfinite(diff) and abs(diff) <= tol
        rows.append({"quantity": name, "unit": unit, "full": f, "lean": l, "difference": diff,
                     "noise": noise, "tolerance": tol, "pass": ok})

    fa, la = full["all"], lean["all"]
    for key, label, unit in (("discharge_coefficient", "C at the head gauge", "m^0.5/s"),
                             ("upstream_depth_m", "upstream depth", "m")):
        if key in fa["hyd"]:
            f, l = fa["hyd"][key], la["hyd"].get(key, math.nan)
            add(label, unit, f, l, l - f, noise_of(full, lambda s: s["hyd"].get(key), reruns), f)
    for curve, m in sorted(fa["ref"].items()):
        if not m or "rmse" not in m:
            continue
        lm = la["ref"].get(curve) or {}
        f, l = m["rmse"], lm.get("rmse", math.nan)
        # an error is held to 1 % of its curve's scale, not of itself
        scale = {"surface": scale_len, "pressure": scale_p}.get(kind_of(curve), f)
        add(f"{curve} RMSE against the reference", "", f, l, l - f,
            noise_of(full, lambda s: (s["ref"].get(curve) or {}).get("rmse"), reruns), scale)
    for curve, c in sorted(fa["curves"].items()):
        kind = kind_of(curve)
        if kind is None or curve not in la["curves"]:
            continue
        diff = rms_difference(la["curves"][curve], c)
        noise = noise_of(full, lambda s: s["curves"].get(curve), reruns, rms_difference)
        scale = {"surface": scale_len, "pressure": scale_p,
                 "profile": float(np.nanmax(np.abs(c[1]))) if np.isfinite(c[1]).any() else math.nan}[kind]
        add(f"{curve}, lean against full (RMS)", "", math.nan, math.nan, diff, noise, scale)
    return rows


def cost_of(rec):
    t = rec.get("sim_time_s") or rec.get("target_end_s")
    return {"size": rec.get("size"), "steps": rec.get("steps"), "cpu_s": rec.get("cpu_s"),
            "sim_time_s": t, "cpu_s_per_sim_s": rec["cpu_s"] / t if rec.get("cpu_s") and t else None}


def _g(x, d=4):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return ""
    return f"{x:.{d}g}" if isinstance(x, float) else str(x)


def render(lean_name, method, level, costs, rows):
    kept = all(r["pass"] for r in rows)
    L = [f"# {lean_name} against {full_scene_name(lean_name)}: {method}, {level}", "",
         "| | full | lean | lean / full |", "|---|---|---|---|"]
    for key, label in (("size", "particles" if method == "mps" else "cells"), ("steps", "steps"),
                       ("cpu_s", "CPU s"), ("cpu_s_per_sim_s", "CPU s per simulated s")):
        f, l = costs["full"].get(key), costs["lean"].get(key)
        ratio = l / f if f and l else None
        L.append(f"| {label} | {_g(f)} | {_g(l)} | {_g(ratio, 3)} |")
    L += ["", "| quantity | full | lean | difference | noise | tolerance | |",
          "|---|---|---|---|---|---|---|"]
    for r in rows:
        L.append(f"| {r['quantity']} | {_g(r['full'])} | {_g(r['lean'])} | {_g(r['difference'], 3)} "
                 f"| {_g(r['noise'], 3)} | {_g(r['tolerance'], 3)} | {'pass' if r['pass'] else 'FAIL'} |")
    L += ["", f"Verdict: **{'kept' if kept else 'not kept'}** (every quantity within max(noise, "
          f"{FLOOR:.0%} of its scale) of the full run's)."]
    return "\n".join(L) + "\n", kept


def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/lean", description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", help="comma list of lean scenes (default: all, " +
                    ", ".join(lean_scenes()) + ")")
    ap.add_argument("--levels", default="medium", help="comma list (default medium)")
    ap.add_argument("--methods", default="mps", help="mps, vof or mps,vof (default mps)")
    ap.add_argument("--no-rerun", action="store_true", help="no noise rerun of the full scene "
                    "(the noise is then the window mean's only)")
    add_study_arguments(ap, jobs_help=LOCAL_JOBS_HELP)   # lean runs here only: no --executor
    a = ap.parse_args(argv)
    names = [s.strip() for s in a.scenes.split(",")] if a.scenes else lean_scenes()
    unknown = [s for s in names if s not in lean_scenes()]
    if unknown:
        ap.error(f"not a lean scene: {', '.join(unknown)} (lean scenes: {', '.join(lean_scenes())})")
    levels = [l.strip() for l in a.levels.split(",") if l.strip()]
    methods = [m.strip() for m in a.methods.split(",") if m.strip()]
    for l in levels:
        if l not in LEVELS:
            ap.error(f"unknown level {l!r}")
    for m in methods:
        if m not in ("mps", "vof"):
            ap.error(f"unknown method {m!r}")
    results = Path(a.results or results_root())
    log = console_log("lean")
    ctx = Context().snapshot(results / ".bin")
    items, keys = [], []
    for name in names:
        for scene in (load_scene(full_scene_name(name)), load_scene(name)):
            for method in methods:
                for level in levels:
                    if method == "vof" and (level not in FOAM_LEVELS or not scene.has_foam()):
                        continue
                    spec = RunSpec(scene, method, level)
                    items.append((spec, results / scene.name / "runs" / spec.name))
                    keys.append((scene.name, method, level))
                    for i, sets in enumerate(NOISE_SETS[method] if scene.name != name and not a.no_rerun else ()):
                        spec = RunSpec(scene, method, level, sets=dict(sets),
                                       name=f"{method}_{level}_{sets_tag(sets)}")
                        items.append((spec, results / scene.name / "runs" / spec.name))
                        keys.append((scene.name, method, level, "rerun", i))
    recs = dict(zip(keys, run_many(items, ctx, a.jobs or 1, False, log)))
    failed = 0
    for name in names:
        full_scene, lean_scene = load_scene(full_scene_name(name)), load_scene(name)
        ls, ps = scales(full_scene)
        for method in methods:
            for level in levels:
                fr, lr = recs.get((full_scene.name, method, level)), recs.get((name, method, level))
                if fr is None or lr is None:
                    log(f"{name}: {method} {level}: no run pair (no foam case or level)")
                    continue
                if not (fr.get("ok") and lr.get("ok")):
                    log(f"{name}: {method} {level}: a run failed ({fr.get('status')}, {lr.get('status')})")
                    failed += 1
                    continue
                top = vof_clip_top(full_scene, lean_scene, level) if method == "vof" else None
                fs = run_scores(full_scene, fr, method, ctx, results / full_scene.name / "compare", log,
                                clip_top=top)
                lsc = run_scores(lean_scene, lr, method, ctx, results / name / "compare", log,
                                 clip_top=top)
                rr = [recs.get((full_scene.name, method, level, "rerun", i))
                      for i in range(len(NOISE_SETS[method]))]
                if any(not (r and r.get("ok")) for r in rr):
                    log(f"{name}: {method} {level}: a noise rerun failed; the noise is that of the others")
                rr = [r for r in rr if r and r.get("ok")]
                rs = [run_scores(full_scene, r, method, ctx, results / full_scene.name / "compare", log,
                                 with_halves=False, clip_top=top) for r in rr]
                rows = judge(fs, lsc, ls, ps, rs)
                costs = {"full": cost_of(fr), "lean": cost_of(lr)}
                md, kept = render(name, method, level, costs, rows)
                out = results / "lean" / name
                write_text(out / f"{method}_{level}.md", md)
                write_json(out / f"{method}_{level}.json", {
                    "lean": name, "full": full_scene.name, "method": method, "level": level,
                    "costs": costs, "rows": rows, "kept": kept,
                    "runs": {"full": fr.get("output"), "lean": lr.get("output"),
                             "reruns": [r.get("output") for r in rr]}})
                print(md)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
