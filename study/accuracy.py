"""The accuracy battery (issue 15, part 3): one table per solver variant that every change
to the WC-MPS physics is judged by.

    scripts/accuracy [--levels coarse,medium,fine] [--set key=value ...] [--variant NAME]
                     [--scenes a,b,...] [--jobs J] [--budget CPU_S]

It runs, through the study runner's cache (study/cache.py: a run whose inputs -- case
file, solver, overrides, level, end time -- hash the same is reused; the --set overrides
are part of that hash and of the run folder's name, so variants never share a run):

  hydrostatic      Δl 0.02 and 0.01 m (medium, fine): the time-mean pressure at 1/4, 1/2,
                   3/4 depth against ρg(S - y), S the time-mean free surface, and its std
  damBreak         front x(t) and Z* = x/a against T* = t sqrt(2g/a) (a = column width)
  ogee45_H100, ogee60_H100, ogee45_Hd, ogee60_Hd
                   η and H_e at each gauge, C = q/H_e^1.5 against WES C = 2.20 (H_e/H_d)^0.12,
                   the crest bottom-row speed against sqrt(2g(H_e - y)), the particle area
                   fraction over the crest, the nappe RMSE against the lines' reference
  curvedBed_q1115, curvedBed_q0375 (coarse, medium)
                   the upstream depth against the paper and against critical-flow theory

at the levels asked for (coarse = 2 Δl of the case file, medium = its Δl, fine = Δl/2)
that fit the CPU budget per run (default 3600 s, estimated from the measured cost of the
medium level; a level that does not fit is listed in the table as not run, with its
estimate), and writes results/accuracy/<variant>/ (table.md, table.csv, accuracy.json).

Every number is read from the run folders (particles.pvd and its .vtp frames, probes.csv
with the NAME.eta gauges, summary.json / run.json) over the case's [averaging] window
(hydrostatic: its last 0.5 s) by study/run_files.py; bed-relative quantities use the bed
geometry of study/bed.py; the metrics are study/metrics.py's, the table
study/accuracy_table.py's. This module plans the runs, runs them and measures each.
"""
import argparse
import math
import os
import sys
import time
import tomllib
from pathlib import Path


from .accuracy_table import render, write_csv
from .bed import scene_bed, tank_extent
from .common import (add_study_arguments, console_log, results_root, sets_from_args, sets_hash, sets_tag,
                     write_json, write_text)
from .comparison import compare, hydraulics
from . import executors
from .runner import Context, run_many
from .metrics import (HYDRO_WINDOW, area_fraction, crest_bottom_row, critical_flow_depth, dambreak_metrics,
                      head_gauge, hydrostatic_metrics, ogee_gauges, upstream_depth, volume_head)
from .run_files import load_frames, read_probes, window_mean
from .scenes import G, LEAN_SUFFIX, LEVELS, RHO, level_order, load_scene, paper_upstream_depth
from .spec import RunSpec


# The battery: scene, kind, levels it may run at (the list).
BATTERY = [
    ("hydrostatic", "hydrostatic", ("medium", "fine")),          # Δl 0.02, 0.01 m
    ("damBreak", "dambreak", ("coarse", "medium", "fine")),
    ("ogee45_H100", "ogee", ("coarse", "medium", "fine")),
    ("ogee45_Hd", "ogee", ("coarse", "medium", "fine")),
    ("ogee60_H100", "ogee", ("coarse", "medium", "fine")),
    ("ogee60_Hd", "ogee", ("coarse", "medium", "fine")),
    # lean variants (issue 19): run only when named (--scenes, --only), judged against
    # their full scene by scripts/lean
    ("ogee60_H100_lean", "ogee", ("coarse", "medium", "fine")),
    ("curvedBed_q1115", "curved", ("coarse", "medium")),
    ("curvedBed_q0375", "curved", ("coarse", "medium")),
]
# Overrides the battery itself puts on a scene's runs (before --set's): the hydrostatic
# tank writes a frame every 0.025 s (20 in its last 0.5 s, not commensurate with its
# acoustic period 4 H / c0 = 0.065 s) instead of the case's 0.1 s, so that the time mean and
# the std of the particle pressures are not those of 5 aliased samples.
BATTERY_SETS = {"hydrostatic": {"time.output_interval": "0.025"}}

# CPU seconds of the medium level, one thread, on this project's 2-core machine (the battery
# of the default scheme, generalized, of 2026-12-25, two runs side by side; the dam break to
# 0.9 s; the lean scene scaled from its full scene), for the budget's estimates only; another
# level costs (Δl_medium/Δl)^3 as much (2D, Δt ∝ Δl). The summation scheme takes about 0.5-0.65 of
# these on the flowing scenes, the paper's (C 0.2 on c0) about 2.3 times the summation scheme's.
MEDIUM_CPU_S = {"hydrostatic": 8.5, "damBreak": 64.0, "ogee45_H100": 49.0, "ogee45_Hd": 45.0,
                "ogee60_H100": 890.0, "ogee60_Hd": 880.0, "ogee60_H100_lean": 450.0, "curvedBed_q1115": 107.0,
                "curvedBed_q0375": 76.0}


def estimated_cpu_s(scene, level):
    return MEDIUM_CPU_S.get(scene, 600.0) / LEVELS[level] ** 3


# --- the battery ------------------------------------------------------------------------------

def variant_name(sets, variant=None):
    if variant:
        return variant
    if not sets:
        return "default"
    return "set-" + sets_hash(sets)


def run_name(level, sets):
    """Run folder: mps_<level> (shared with scripts/study) without overrides, else
    mps_<level>_s<hash of the overrides>: different variants never share a folder."""
    name = f"mps_{level}"
    if sets:
        name += "_" + sets_tag(sets)
    return name


def plan(levels, scenes=None, budget_s=3600.0, only=None):
    """[(scene, kind, level, run?, note)] for the levels asked (only: a set of
    (scene, level) pairs to keep, for a reduced battery)."""
    out = []
    named = set(scenes or ()) | {s for s, _ in (only or ())}
    for scene, kind, allowed in BATTERY:
        if scenes and scene not in scenes:
            continue
        if scene.endswith(LEAN_SUFFIX) and scene not in named:
            continue            # the lean variants run only when asked for by name
        for level in level_order([l for l in levels if l in allowed]):
            est = estimated_cpu_s(scene, level)
            if only is not None and (scene, level) not in only:
                out.append((scene, kind, level, False, "not run: left out of this reduced "
                            f"battery (--only; about {est / 60:.1f} CPU min estimated)"))
            elif est > budget_s:
                out.append((scene, kind, level, False,
                            f"not run: about {est / 60:.0f} CPU min estimated, over the "
                            f"{budget_s / 60:.0f} min budget"))
            else:
                out.append((scene, kind, level, True, ""))
    return out


def specs(plan_rows, sets, results):
    items = []
    for scene_name, kind, level, run, _ in plan_rows:
        if not run:
            continue
        scene = load_scene(scene_name)
        all_sets = dict(BATTERY_SETS.get(scene_name, {}), **sets)
        spec = RunSpec(scene, "mps", level, name=run_name(level, all_sets), sets=all_sets)
        items.append((spec, results / scene_name / "runs" / spec.name))
    return items


def window_of(scene, kind, rec):
    if kind == "hydrostatic":
        t1 = rec.get("sim_time_s") or scene.end_time
        return (t1 - HYDRO_WINDOW, t1 + 1e-3)
    a, b, _ = scene.window_for(rec.get("target_end_s"))
    return (a, b)


def measure_run(scene, kind, rec, ctx, results, log=print):
    """The battery's numbers of one finished run record."""
    out_dir = Path(rec["output"])
    dl = rec["spacing_m"]
    win = window_of(scene, kind, rec)
    with open(scene.mps_case, "rb") as f:
        case = tomllib.load(f)
    bed = scene_bed(scene, ctx.wcmps, dl)
    res = {"window_s": list(win)}
    if kind == "hydrostatic":
        x0, x1 = tank_extent(case)
        lo, hi = x0 + 0.2 * (x1 - x0), x1 - 0.2 * (x1 - x0)
        frames = load_frames(out_dir, win)
        res.update(hydrostatic_metrics(frames, dl, float(bed(0.5 * (lo + hi))), lo, hi))
        res["interior_m"] = [lo, hi]
        res["surface_from"] = ("mean over the interior columns of the top fluid particle "
                               "+ Δl/2, time-mean over the window")
        # the kernel-interpolated probes at their fixed heights, as a cross-check
        try:
            pr = read_probes(out_dir)
            res["probes"] = {}
            for p, (px, py) in scene.probes.items():
                pm, ps = window_mean(pr, f"{p}.p", win)
                exact = RHO * G * (res["surface_m"] - py)
                res["probes"][p] = {"y_m": py, "p_mean_pa": pm, "p_exact_pa": exact,
                                    "error_pct_local": 100.0 * (pm - exact) / exact,
                                    "std_pct_rhogH": 100.0 * ps / (RHO * G * res["depth_m"])}
        except (OSError, KeyError, IndexError):
            pass
    elif kind == "dambreak":
        x0, x1 = tank_extent(case)
        blk = case["fluid"][0]
        width = blk["max"][0] - blk["min"][0]
        frames = load_frames(out_dir, (0.0, scene.end_time + 1.0))
        res.update(dambreak_metrics(frames, dl, x0, width, x_end=x1))
        res["window_s"] = [0.0, frames[-1][0] if frames else None]
    elif kind == "ogee":
        res["gauges"] = ogee_gauges(scene, out_dir, win, bed)
        head = head_gauge(res["gauges"])
        frames = load_frames(out_dir, win)
        speed, y_row, h_row, n = crest_bottom_row(frames, dl, bed)
        he = head["H_e_m"]
        ideal = math.sqrt(2 * G * (he - y_row)) if he > y_row else math.nan
        res["crest_row"] = {"speed_ms": speed, "y_m": y_row, "height_above_bed_m": h_row,
                            "samples": n, "ideal_ms": ideal, "H_e_m": he,
                            "ratio": speed / ideal if ideal else math.nan}
        res["head_volume"] = volume_head(scene, out_dir, frames, dl, bed, head["x_m"])
        res["area_fraction"] = area_fraction(frames, dl, bed)
        res["area_fraction_bed_half"] = area_fraction(frames, dl, bed, bed_offset=0.5 * dl)
        res["frames"] = len(frames)
        res.update(nappe_scores(scene, rec, ctx, results, win, log))
    elif kind == "curved":
        frames = load_frames(out_dir, win)
        d = upstream_depth(frames, dl, bed, -1.9, -1.5)
        paper = paper_upstream_depth(scene.name)
        theory = critical_flow_depth(scene.discharge, scene.bed.get("height", 0.30))
        res["upstream_depth"] = {
            "depth_m": d, "x_range_m": [-1.9, -1.5], "paper_m": paper, "theory_m": theory,
            "error_pct_paper": 100.0 * (d / paper - 1.0) if paper else math.nan,
            "error_pct_theory": 100.0 * (d / theory - 1.0)}
        res["frames"] = len(frames)
        res.update(nappe_scores(scene, rec, ctx, results, win, log))
    return res


def nappe_scores(scene, rec, ctx, results, win, log, method="mps"):
    """The comparison tool's scores against the lines' references (no plots; cached in
    results/<scene>/compare/<run>_ref_acc) and the study's hyd.* checks from its surface,
    of an MPS run record (or, with method="vof", of an interFoam one)."""
    if scene.lines is None:
        return {}
    cmp = compare(scene, ctx, results / scene.name / "compare" / f"{rec['name']}_ref_acc",
                  window=win, plots=False, log=log, **{method: rec})
    if not cmp.get("ok"):
        return {"compare_error": cmp.get("reason")}
    out = {"ref": {}, "hyd": hydraulics(scene, cmp, method)}
    for curve, pairs in cmp["curves"].items():
        m = pairs.get(f"{method}_vs_reference")
        if m:
            out["ref"][curve] = dict(m, kind=pairs.get("_kind"), reference=pairs.get("_reference"))
    return out


def run_battery(levels, sets, variant, scenes=None, jobs=1, budget_s=3600.0, results=None,
                log=print, ctx=None, force=False, only=None, executor=None):
    results = Path(results or results_root())
    ctx = ctx or Context().snapshot(results / ".bin")
    rows = plan(levels, scenes, budget_s, only)
    items = specs(rows, sets, results)
    t0 = time.time()
    recs = run_many(items, ctx, jobs, force, log, executor)
    by_key = {(s.scene.name, s.level): r for (s, _), r in zip(items, recs)}
    entries = []
    for scene_name, kind, level, run, note in rows:
        scene = load_scene(scene_name)
        e = {"scene": scene_name, "kind": kind, "level": level,
             "spacing_m": scene.spacing_at(level), "note": note,
             "estimated_cpu_s": estimated_cpu_s(scene_name, level)}
        rec = by_key.get((scene_name, level))
        if rec is not None:
            e.update({"run": rec.get("name"), "status": rec.get("status"),
                      "reason": rec.get("reason", ""), "cpu_s": rec.get("cpu_s"),
                      "wall_s": rec.get("wall_s"), "reused": rec.get("reused"),
                      "particles": rec.get("size"), "steps": rec.get("steps"),
                      "hash": (rec.get("hash") or "")[:16]})
            # the dam break's front is read from the frames written before a failure too
            # (a splash leaving the box late in the run leaves the front's T* range intact)
            partial = kind == "dambreak" and rec.get("status") == "unstable" and \
                (Path(rec.get("output", "")) / "particles.pvd").is_file()
            if rec.get("ok") or partial:
                try:
                    e["metrics"] = measure_run(scene, kind, rec, ctx, results, log)
                except Exception as ex:      # a broken reader never hides the other rows
                    e["metrics_error"] = f"{type(ex).__name__}: {ex}"
                    log(f"{scene_name}/{rec.get('name')}: metrics failed: {e['metrics_error']}")
        entries.append(e)
    meta = {"variant": variant, "sets": sets, "levels": list(levels), "budget_cpu_s": budget_s,
            "wcmps": str(ctx.wcmps), "command": " ".join(sys.argv), "wall_s": time.time() - t0,
            "load_average": os.getloadavg(), "date": time.strftime("%Y-%m-%d %H:%M:%S %Z")}
    out = results / "accuracy" / variant
    md, table = render(entries, meta)
    write_text(out / "table.md", md)
    write_csv(out / "table.csv", table)
    write_json(out / "accuracy.json", {"meta": meta, "entries": entries})
    return entries, meta, md


def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/accuracy", description=(
        "The accuracy battery: hydrostatic tank, dam break, ogees (H/H_d = 1 of Table 1 and "
        "the design-head scenes) and curved beds with WC-MPS at each level that fits the "
        "budget; writes results/accuracy/<variant>/ (table.md, table.csv, accuracy.json)."))
    ap.add_argument("--levels", default="coarse,medium,fine",
                    help="levels (coarse = 2 Δl of the case file, medium = its Δl, fine = Δl/2); "
                    "each scene runs those of its own (hydrostatic: medium, fine = Δl 0.02, "
                    "0.01 m; curved beds: coarse, medium) that fit --budget")
    ap.add_argument("--scenes", help="comma list, a subset of: " + ", ".join(s for s, _, _ in BATTERY))
    ap.add_argument("--only", help="comma list of SCENE:LEVEL pairs: a reduced battery "
                    "(e.g. ogee60_H100:coarse,hydrostatic:medium)")
    ap.add_argument("--budget", type=float, default=3600.0,
                    help="CPU seconds one run may be estimated to take (default 3600)")
    ap.add_argument("--force", action="store_true", help="rerun even what the cache holds")
    ap.add_argument("--dry-run", action="store_true", help="print the plan and exit")
    add_study_arguments(
        ap, set_help="case override for every run (wcmps --set; TOML value), part of the "
        "cache key and of the run folder's name",
        variant_help="name of the table (results/accuracy/NAME); default "
        "'default' without --set, else set-<hash>")
    executors.add_arguments(ap)
    a = ap.parse_args(argv)
    executor = executors.from_args(a, ap)
    levels = [l.strip() for l in a.levels.split(",") if l.strip()]
    bad = [l for l in levels if l not in LEVELS]
    if bad:
        ap.error(f"unknown level(s) {', '.join(bad)}; levels: {', '.join(LEVELS)}")
    scenes = [s.strip() for s in a.scenes.split(",")] if a.scenes else None
    known = {s for s, _, _ in BATTERY}
    if scenes and any(s not in known for s in scenes):
        ap.error(f"unknown scene(s) {', '.join(s for s in scenes if s not in known)}")
    sets = sets_from_args(a, ap)
    variant = variant_name(sets, a.variant)
    only = None
    if a.only:
        only = set()
        for item in a.only.split(","):
            s, _, l = item.strip().partition(":")
            if s not in known or l not in LEVELS:
                ap.error(f"--only takes SCENE:LEVEL pairs, not {item!r}")
            only.add((s, l))
    if a.dry_run:
        for scene, kind, level, run, note in plan(levels, scenes, a.budget, only):
            print(f"{scene:18s} {level:7s} {'run' if run else note}"
                  + (f"  (est. {estimated_cpu_s(scene, level):.0f} CPU s)" if run else ""))
        return 0
    log = console_log("accuracy")
    done, code = executors.run_guarded(
        "accuracy", lambda: run_battery(levels, sets, variant, scenes, a.jobs or 1, a.budget,
                                        a.results, log, force=a.force, only=only, executor=executor),
        interrupted="interrupted; finished runs are kept and will be reused")
    if code is not None:
        return code
    entries, meta, md = done
    print(md)
    out = Path(a.results or results_root()) / "accuracy" / variant
    log(f"wrote {out}/table.md, table.csv, accuracy.json")
    failed = [e for e in entries if e.get("status") not in (None, "ok") or "metrics_error" in e]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
