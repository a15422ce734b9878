"""The paired study of one scene: both methods at each level, compared, reported.

    scripts/study <scene> [--levels coarse,medium,fine] [--np N] [--jobs J] [--executor local|slurm]
                          [--set KEY=VALUE ... [--variant NAME]]

results/<scene>/
  runs/<method>_<level>/          one run each (run.json: inputs, hash, cost, status)
  compare/<run>_ref/              the run against the lines' references
  compare/<run>_vs_<other>/       the run against the other method's finest run
  runs.csv  report.md  speed_vs_accuracy.png  convergence.png
  study_<variant>/                the same tables for the MPS runs with --set (e.g. the paper's
                                  scheme, --set 'mps.scheme="paper"' --variant paper); its MPS
                                  runs are runs/mps_<level>_s<hash>, the VOF runs are shared
"""
import argparse
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from . import executors, report
from .common import (add_study_arguments, console_log, have_openfoam, results_root, sets_from_args, sets_tag,
                     variant_folder, write_json)
from .comparison import compare, hydraulics
from .runner import Context, run_many
from .scenes import FOAM_LEVELS, LEVELS, level_order, load_scene, paired_scenes
from .spec import RunSpec


def specs_for(scene, levels, methods, np_=1, end_time=None, sets=None, timeout_s=None):
    """The runs of a study. sets: {method: {key: value}}; MPS overrides other than the
    output intervals name the run folder (mps_<level>_s<hash>)."""
    out = []
    tag = "_" + sets_tag((sets or {})["mps"]) if (sets or {}).get("mps") else ""
    iv = scene.output_interval_for(end_time)
    for method in methods:
        extra = dict((sets or {}).get(method, {}))
        if iv is not None:   # a short run: outputs often enough to fill its window
            if method == "mps":
                extra.setdefault("time.output_interval", repr(iv))
                extra.setdefault("time.probe_interval", repr(iv / 10))
            else:
                extra.setdefault("writeInterval", repr(iv))
        for level in level_order(levels):
            if method == "vof" and level not in FOAM_LEVELS:
                continue
            spec = RunSpec(scene, method, level, sets=dict(extra), end_time=end_time,
                           threads=np_, timeout_s=timeout_s)
            if method == "mps":
                spec.name += tag
            out.append(spec)
    return out


def finest_ok(records, method):
    ok = [r for r in records if r and r.get("method") == method and r.get("ok")]
    return min(ok, key=lambda r: r["spacing_m"]) if ok else None


def row_of(rec, ref_cmp, other_cmp, other, scene):
    w = ref_cmp.get("window") if ref_cmp else None
    row = {"scene": scene.name, "method": rec["method"], "level": rec["level"],
           "run": rec["name"], "spacing_m": rec["spacing_m"], "size": rec.get("size"),
           "size_kind": rec.get("size_kind"), "steps": rec.get("steps"),
           "sim_time_s": rec.get("sim_time_s"), "target_end_s": rec.get("target_end_s"),
           "window_start_s": w[0] if w else None, "window_end_s": w[1] if w else None,
           "wall_s": rec.get("wall_s"), "solver_wall_s": rec.get("solver_wall_s"),
           "cpu_s": rec.get("cpu_s"), "max_rss_mb": rec.get("max_rss_mb"),
           "tree_rss_mb": rec.get("tree_rss_mb"), "threads": rec.get("threads"),
           "status": rec.get("status"), "reason": rec.get("reason", ""),
           "reused": rec.get("reused"), "other_run": other["name"] if other else "",
           "hash": (rec.get("hash") or "")[:16]}
    m = rec["method"]
    if ref_cmp and ref_cmp.get("ok"):
        for curve, pairs in ref_cmp["curves"].items():
            for metric, v in (pairs.get(f"{m}_vs_reference") or {}).items():
                row[f"ref.{curve}.{metric}"] = v
        for k, v in hydraulics(scene, ref_cmp, m).items():
            row[f"hyd.{k}"] = v
    if other_cmp and other_cmp.get("ok"):
        for curve, pairs in other_cmp["curves"].items():
            for metric, v in (pairs.get("mps_vs_vof") or {}).items():
                # bias is MPS - VOF; for a VOF row make it this run - the other
                row[f"other.{curve}.{metric}"] = -v if (metric == "bias" and m == "vof") else v
    for k, v in (rec.get("details") or {}).items():
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            row[f"run.{k}"] = v
    # Slurm's own account of the job that made the run (sacct), beside the runner's
    for k in ("job", "state", "elapsed_s", "cpu_s", "max_rss_mb", "node"):
        v = (rec.get("slurm") or {}).get(k)
        if v is not None:
            row[f"slurm.{k}"] = v
    return row


def tables_folder(results, scene_name, mps_sets=None, variant=None):
    """results/<scene>/ for the default scheme, results/<scene>/study_<variant>/ for --set."""
    sub = variant_folder("study", mps_sets, variant)
    base = Path(results or results_root()) / scene_name
    return base if sub == "study" else base / sub


def run_study(scene, levels, methods, np_=1, jobs=1, end_time=None, results=None,
              force=False, plots=True, log=print, ctx=None, timeout_s=None, vof_mesh=None,
              executor=None, mps_sets=None, variant=None):
    tables = tables_folder(results, scene.name, mps_sets, variant)
    results = Path(results or results_root()) / scene.name
    tables.mkdir(parents=True, exist_ok=True)
    ctx = ctx or Context().snapshot(results.parent / ".bin")
    sets = {}
    if vof_mesh:
        sets["vof"] = {"meshType": vof_mesh}
    if mps_sets:
        sets["mps"] = dict(mps_sets)
    specs = specs_for(scene, levels, methods, np_, end_time, sets=sets, timeout_s=timeout_s)
    t0 = time.time()
    records = run_many([(s, results / "runs" / s.name) for s in specs], ctx, jobs, force, log,
                       executor)
    t_runs = time.time() - t0
    finest = {m: finest_ok(records, m) for m in ("mps", "vof")}

    # Comparisons: each run against the references, and against the other's finest.
    tasks = []
    for rec in records:
        if not rec or not rec.get("ok"):
            continue
        win = scene.window_for(rec.get("target_end_s"))
        other_m = "vof" if rec["method"] == "mps" else "mps"
        tasks.append((rec, "ref", None, win))
        if finest[other_m]:
            tasks.append((rec, "other", finest[other_m], win))

    def do(task):
        rec, kind, other, win = task
        mps = rec if rec["method"] == "mps" else other
        vof = rec if rec["method"] == "vof" else other
        if kind == "ref":
            out = results / "compare" / f"{rec['name']}_ref"
            return compare(scene, ctx, out, mps=mps if rec["method"] == "mps" else None,
                           vof=vof if rec["method"] == "vof" else None,
                           window=win[:2], plots=plots, force=force, log=log)
        out = results / "compare" / f"{rec['name']}_vs_{other['name']}"
        return compare(scene, ctx, out, mps=mps, vof=vof, window=win[:2], plots=plots,
                       force=force, log=log)

    with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        cmps = list(ex.map(do, tasks))
    by_run = {}
    for (rec, kind, other, win), c in zip(tasks, cmps):
        by_run.setdefault(rec["name"], {})[kind] = c

    rows = []
    for rec in records:
        if not rec:
            continue
        c = by_run.get(rec["name"], {})
        other_m = "vof" if rec["method"] == "mps" else "mps"
        rows.append(row_of(rec, c.get("ref"), c.get("other"), finest[other_m] if "other" in c else None, scene))
    curve_info = {}
    for c in cmps:
        for curve, v in (c.get("curves") or {}).items():
            curve_info.setdefault(curve, {"kind": v.get("_kind"), "unit": v.get("_unit"),
                                          "reference": v.get("_reference")})
            if v.get("_reference") and not curve_info[curve].get("reference"):
                curve_info[curve]["reference"] = v.get("_reference")
    report.self_convergence(rows, by_run, curve_info)
    meta = {"scene": scene.name, "levels": list(levels), "methods": list(methods), "np": np_,
            "jobs": jobs, "executor": executor.name if executor else "local", "end_time": end_time, "wcmps": str(ctx.wcmps),
            "compare": str(ctx.compare), "runs_wall_s": t_runs, "total_wall_s": time.time() - t0,
            "bed_offset": scene.BED_OFFSET, "window": scene.window,
            "finest": {m: (r["name"] if r else None) for m, r in finest.items()},
            "comparisons_failed": [c.get("out") for c in cmps if not c.get("ok")],
            "cpu_count": os.cpu_count(), "load_average": os.getloadavg(),
            "mps_sets": dict(mps_sets or {}), "variant": variant_folder("study", mps_sets, variant),
            "command": " ".join(sys.argv)}
    report.write_all(tables, scene, rows, curve_info, meta, by_run)
    write_json(tables / "study.json", dict(meta, curve_info=curve_info))
    return rows, meta


def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/study", description=(
        "Paired WC-MPS / interFoam study of a scene: both methods at each resolution, "
        "compared on the quasi-steady window, with cost; writes results/<scene>/."))
    ap.add_argument("scene", help="scene with mpsCases/<scene>.toml, foamCases/<scene>, "
                    "compare/lines/<scene>.toml (" + ", ".join(paired_scenes()) + ")")
    ap.add_argument("--levels", default="coarse,medium,fine",
                    help="resolutions, Δl halving from level to level: "
                    + ", ".join(LEVELS) + " (VOF: coarse, medium, fine); default coarse,medium,fine")
    ap.add_argument("--methods", default="mps,vof", help="mps, vof or both (default)")
    ap.add_argument("--np", type=int, default=1, help="MPS threads / MPI ranks per run (default 1)")
    ap.add_argument("--end-time", type=float, help="simulated end time (default: the case's)")
    ap.add_argument("--timeout", type=float, help="wall-clock limit per run [s]")
    ap.add_argument("--vof-mesh", choices=("cartesian", "bodyFitted"),
                    help="interFoam mesh type (Allrun -meshType): default body-fitted where the "
                         "reconstruct canary passes (the rebuilt solvers), else cartesian; "
                         "cartesian runs are named vof_<level>_cartesian")
    ap.add_argument("--force", action="store_true", help="rerun even what the cache holds")
    ap.add_argument("--no-plots", action="store_true", help="no comparison plots (tables only)")
    add_study_arguments(
        ap, set_help="case override for every MPS run (wcmps --set; TOML value), e.g. "
        "'mps.scheme=\"paper\"'; the tables go to results/<scene>/study_<variant>/",
        variant_help="name of a --set study's folder (default set-<hash>)")
    executors.add_arguments(ap)
    a = ap.parse_args(argv)
    executor = executors.from_args(a, ap)
    try:
        scene = load_scene(a.scene)
    except FileNotFoundError as e:
        ap.error(str(e))
    levels = [l.strip() for l in a.levels.split(",") if l.strip()]
    bad = [l for l in levels if l not in LEVELS]
    if bad:
        ap.error(f"unknown level(s) {', '.join(bad)}; levels: {', '.join(LEVELS)}")
    methods = [m.strip() for m in a.methods.split(",") if m.strip()]
    if any(m not in ("mps", "vof") for m in methods):
        ap.error("--methods takes mps, vof or mps,vof")
    if "vof" in methods and not scene.has_foam():
        ap.error(f"no foamCases/{scene.name}/Allrun (use --methods mps)")
    if "vof" in methods and not have_openfoam():
        ap.error("interFoam is not installed (scripts/deps), or use --methods mps")
    if scene.lines is None:
        ap.error(f"no compare/lines/{scene.name}.toml")

    mps_sets = sets_from_args(a, ap)

    log = console_log("study")
    done, code = executors.run_guarded(
        "study", lambda: run_study(scene, levels, methods, a.np, a.jobs or 1, a.end_time, a.results,
                                   a.force, not a.no_plots, log, timeout_s=a.timeout,
                                   vof_mesh=a.vof_mesh, executor=executor, mps_sets=mps_sets,
                                   variant=a.variant),
        interrupted="interrupted; finished runs are kept and will be reused")
    if code is not None:
        return code
    rows, meta = done
    out = tables_folder(a.results, scene.name, mps_sets, a.variant)
    bad = [r for r in rows if r["status"] != "ok"]
    log(f"{len(rows)} runs ({sum(1 for r in rows if r.get('reused'))} reused), "
        f"{meta['total_wall_s']:.0f} s; report: {out / 'report.md'}")
    for r in bad:
        log(f"  {r['run']}: {r['status']} {r['reason']}")
    return 0 if not bad and not meta["comparisons_failed"] else 1


if __name__ == "__main__":
    sys.exit(main())
