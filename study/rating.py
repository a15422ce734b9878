"""The rating curve of an ogee: C = q/H_e^1.5 against H_e/H_d, both methods beside WES.

    scripts/rating <ogee45|ogee60> [--levels medium] [--methods mps,vof] [--set KEY=VALUE ...]
                   [--variant NAME] [--jobs J] [--results DIR] [--dry-run]

Runs the ogee's scenes at H_e/H_d = 0.5, 0.75, 1, 1.33, 1.5 (RATING_HEADS: <ogee>_H050,
_H075, _Hd (the design head), _H133, _H150) with WC-MPS and interFoam through the study
runner's cache (study/runner.py run_many: a run whose inputs hash the same is reused; the
run folders are the study's and the battery's, results/<scene>/runs/<method>_<level>[_s<hash>],
so whichever tool made a run first, the others reuse it). `--set` goes on the WC-MPS runs
only, as in scripts/study; the interFoam runs are the default study's.

Each run is read as the accuracy battery reads an ogee (study/accuracy.py):
  WC-MPS     η the time mean of probes.csv head.eta over the case's [averaging] window
             (metrics.ogee_gauges), H_e = η + U²/2g with U = q/(η − y_bed) on the bed of
             `wcmps geometry`, C = q/H_e^1.5 (metrics.gauge_metrics); and "C vol", η from
             the water's volume at the gauge over the window's frames (metrics.volume_head)
  interFoam  η from the comparison tool's surface line over x_head ± H_d/4, the study's
             hyd.head_m (accuracy.nappe_scores with method="vof"; comparison.hydraulics),
             then H_e and C by metrics.gauge_metrics at the head gauge, the same formulas
and C against the WES C = 2.20 (H_e/H_d)^0.12 at the head measured (scenes.wes_coefficient).
"C line" is the surface line's C for both methods (the battery's and the study's
hyd.discharge_coefficient), so the two methods can also be compared on one reading.

Writes results/rating/<ogee>/<variant>/ (variant: "default" without --set, else --variant or
set-<hash>): rating.md, rating.csv, rating.json and rating.png / rating.pdf (C against
H_e/H_d, one series per method and level, the WES curve drawn).
"""
import argparse
import csv
import io
import math
import os
import sys
import time
from pathlib import Path

from . import accuracy, executors
from .accuracy import estimated_cpu_s as mps_estimated_cpu_s, nappe_scores, run_name, variant_name, window_of
from .bed import scene_bed
from .metrics import gauge_metrics, head_gauge, ogee_gauges, volume_head
from .run_files import load_frames
from .cache import cached
from .common import console_log, fmt, parse_sets, results_root, write_json, write_text
from .report import METHOD_LABEL, METHOD_STYLE, markdown_table, pyplot
from .runner import Context, run_many
from .scenes import FOAM_LEVELS, LEVELS, level_order, load_scene, wes_coefficient
from .spec import RunSpec

OGEES = ("ogee45", "ogee60")
RATING_HEADS = (0.50, 0.75, 1.00, 1.33, 1.50)     # H_e/H_d of the rating scenes
METHODS = ("mps", "vof")
# interFoam CPU seconds of the medium mesh (body-fitted, one rank, this project's 2-core
# machine), for the dry run's estimates only; another level costs (h_medium/h)^3 as much:
# ogee45_Hd 39 s (foamCases/README.md, 2026-12-20), ogee60_H100 647 s (README "Paired
# studies", 2026-12-18; its coarse run 80 s, not the 81 s the cube gives).
VOF_MEDIUM_CPU_S = {"ogee45": ("ogee45_Hd", 39.0), "ogee60": ("ogee60_H100", 647.0)}
LEVEL_MARKER = {"xcoarse": "v", "coarse": "^", "medium": "o", "fine": "s", "xfine": "D"}


def scene_name(ogee, ratio):
    """<ogee>_Hd at the design head, else <ogee>_H<100 H_e/H_d> (0.5 -> _H050)."""
    return f"{ogee}_Hd" if abs(ratio - 1.0) < 1e-9 else f"{ogee}_H{round(100 * ratio):03d}"


def rating_scenes(ogee):
    """[(scene name, H_e/H_d)] of an ogee's rating curve, low head first."""
    if ogee not in OGEES:
        raise ValueError(f"unknown ogee {ogee!r}: scripts/rating takes one of {', '.join(OGEES)}")
    return [(scene_name(ogee, r), r) for r in RATING_HEADS]


def wes_discharge(ratio, hd):
    """q [m²/s] of the WES crest at H_e = ratio H_d: C H_e^1.5, C = scenes.wes_coefficient
    (2.20 (H_e/H_d)^0.12); the discharge of the rating scenes' case files."""
    he = ratio * hd
    return wes_coefficient(he, hd) * he ** 1.5


def estimated_cpu(scene, method, level):
    """(CPU seconds, what the estimate rests on) of one run: the battery's measured medium
    cost of the scene (accuracy.MEDIUM_CPU_S) or, for a scene it has not measured, of its
    ogee's design-head scene; VOF_MEDIUM_CPU_S for interFoam; (Δ_medium/Δ)^3 per level."""
    ogee = scene.split("_")[0]
    if method == "mps":
        base = scene if scene in accuracy.MEDIUM_CPU_S else f"{ogee}_Hd"
        return mps_estimated_cpu_s(base, level), f"WC-MPS {base} medium"
    base, cpu = VOF_MEDIUM_CPU_S[ogee]
    return cpu / LEVELS[level] ** 3, f"interFoam {base} medium"


def plan(ogee, levels, methods):
    """[{scene, ratio, method, level, run, note, est_cpu_s, basis}] of a rating curve."""
    out = []
    for name, ratio in rating_scenes(ogee):
        for method in methods:
            for level in level_order(levels):
                est, basis = estimated_cpu(name, method, level)
                row = {"scene": name, "ratio": ratio, "method": method, "level": level,
                       "run": True, "note": "", "est_cpu_s": est, "basis": basis}
                if method == "vof" and level not in FOAM_LEVELS:
                    row.update(run=False, note=f"not run: the foam cases have no {level} mesh "
                               f"({', '.join(FOAM_LEVELS)})", est_cpu_s=None)
                out.append(row)
    return out


def make_spec(scene, method, level, sets):
    """The run of one rating point: the WC-MPS run takes the overrides (and the battery's
    folder name for them, accuracy.run_name); the interFoam run is the default study's."""
    if method == "mps":
        return RunSpec(scene, "mps", level, name=run_name(level, sets), sets=dict(sets))
    return RunSpec(scene, "vof", level)


def specs(plan_rows, sets, results):
    """[(spec, run folder)] of the plan's runs, in the plan's order."""
    items = []
    for row in plan_rows:
        if row["run"]:
            spec = make_spec(load_scene(row["scene"]), row["method"], row["level"], sets)
            items.append((spec, Path(results) / row["scene"] / "runs" / spec.name))
    return items


def check_scenes(ogee, methods):
    """Messages for what a rating curve needs and the checkout lacks (an MPS case, a foam
    case for interFoam, a lines file for interFoam's reading); [] when all is there."""
    bad = []
    for name, _ in rating_scenes(ogee):
        try:
            s = load_scene(name)
        except FileNotFoundError as e:
            bad.append(str(e))
            continue
        if s.bed.get("type") != "wes_ogee" or not s.discharge or "head" not in s.gauges:
            bad.append(f"mpsCases/{name}.toml: not an ogee scene with a discharge and a 'head' gauge")
        if "vof" in methods and not s.has_foam():
            bad.append(f"no foamCases/{name}/Allrun (or use --methods mps)")
        if "vof" in methods and s.lines is None:
            bad.append(f"no compare/lines/{name}.toml (interFoam's head is read on its surface line)")
    return bad


# --- reading a run ---------------------------------------------------------------------------

def line_head(scene, hyd, bed):
    """gauge_metrics at the head gauge from the surface line's η (hyd['head_m']), or None."""
    eta = (hyd or {}).get("head_m")
    if eta is None:
        return None
    x = next(e["x"] for e in scene.expectations() if e["name"] == "discharge_coefficient")
    return gauge_metrics(eta, x, scene.discharge, bed, scene.bed["design_head"])


def read_point(scene, rec, window, bed, hyd, frames=()):
    """The rating point of one finished run record, given its surface line's checks `hyd`
    (accuracy.nappe_scores' hyd: head_m, discharge_coefficient), the scene's bed and, for
    WC-MPS, the particle frames of the window: {'head' (gauge_metrics at the head gauge),
    'head_from', 'head_volume' (WC-MPS: gauge_metrics from the water's volume there, as the
    battery's C vol; None without frames), 'C_line', 'window_s'}."""
    out = {"window_s": list(window), "C_line": (hyd or {}).get("discharge_coefficient")}
    if rec["method"] == "mps":
        out["head"] = head_gauge(ogee_gauges(scene, rec["output"], window, bed))
        out["head_from"] = "probes.csv head.eta"
        out["head_volume"] = volume_head(scene, rec["output"], list(frames), rec["spacing_m"], bed,
                                         out["head"]["x_m"])
    else:
        out["head"] = line_head(scene, hyd, bed)
        out["head_from"] = "surface line at the head gauge"
    return out


def measure(scene, rec, ctx, results, log=print):
    """read_point on the case's averaging window, the bed of `wcmps geometry` and the
    run's comparison on the scene's lines (cached in results/<scene>/compare/<run>_ref_acc,
    the battery's folder)."""
    win = window_of(scene, "ogee", rec)
    bed = scene_bed(scene, ctx.wcmps, rec["spacing_m"])
    line = nappe_scores(scene, rec, ctx, Path(results), win, log, method=rec["method"])
    frames = load_frames(rec["output"], win) if rec["method"] == "mps" else ()
    out = read_point(scene, rec, win, bed, line.get("hyd"), frames)
    if line.get("compare_error"):
        out["compare_error"] = line["compare_error"]
    return out


def point_row(plan_row, scene, rec=None, point=None, error=None):
    """One row of the table: the plan's, the run's cost and status, the measured point."""
    head = (point or {}).get("head") or {}
    volume = (point or {}).get("head_volume") or {}
    r = {"scene": plan_row["scene"], "method": plan_row["method"], "level": plan_row["level"],
         "spacing_m": scene.spacing_at(plan_row["level"]), "H_over_H_d_nominal": plan_row["ratio"],
         "q_m2s": scene.discharge, "eta_m": head.get("eta_m"), "H_e_m": head.get("H_e_m"),
         "H_e_over_H_d": head.get("H_e_over_H_d"), "C": head.get("C"), "C_wes": head.get("C_wes"),
         "C_error_pct": head.get("C_error_pct"), "eta_volume_m": volume.get("eta_m"),
         "H_e_volume_over_H_d": volume.get("H_e_over_H_d"), "C_volume": volume.get("C"),
         "C_volume_error_pct": volume.get("C_error_pct"),
         "C_line": (point or {}).get("C_line"),
         "head_from": (point or {}).get("head_from"), "est_cpu_s": plan_row["est_cpu_s"],
         "cpu_s": None, "wall_s": None, "status": None, "note": plan_row["note"], "run": None,
         "reused": None}
    if rec is not None:
        r.update(cpu_s=rec.get("cpu_s"), wall_s=rec.get("wall_s"), status=rec.get("status"),
                 run=rec.get("name"), reused=rec.get("reused"))
        if rec.get("status") != "ok":
            r["note"] = f"{rec.get('status')}: {rec.get('reason', '')}".strip()
    if error:
        r["note"] = error
    elif point and point.get("compare_error"):
        r["note"] = f"no surface line: {point['compare_error']}"
    elif point is not None and not head:
        r["note"] = "no head read: the surface line has no water at the head gauge"
    return r


def run_rating(ogee, levels, methods, sets, variant, jobs=1, results=None, log=print,
               ctx=None, executor=None, force=False):
    results = Path(results or results_root())
    ctx = ctx or Context().snapshot(results / ".bin")
    rows = plan(ogee, levels, methods)
    items = specs(rows, sets, results)
    t0 = time.time()
    recs = iter(run_many(items, ctx, jobs, force, log, executor))
    table = []
    for row in rows:
        scene = load_scene(row["scene"])
        if not row["run"]:
            table.append(point_row(row, scene))
            continue
        rec = next(recs)
        point, error = None, None
        if rec.get("ok"):
            try:
                point = measure(scene, rec, ctx, results, log)
            except Exception as ex:      # a broken reader never hides the other rows
                error = f"reading failed: {type(ex).__name__}: {ex}"
                log(f"{row['scene']}/{rec.get('name')}: {error}")
        table.append(point_row(row, scene, rec, point, error))
    meta = {"ogee": ogee, "variant": variant, "sets": dict(sets), "levels": list(levels),
            "methods": list(methods), "wcmps": str(ctx.wcmps), "command": " ".join(sys.argv),
            "wall_s": time.time() - t0, "load_average": os.getloadavg(),
            "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
            "design_head_m": load_scene(scene_name(ogee, 1.0)).bed["design_head"]}
    out = write_outputs(results / "rating" / ogee / variant, table, meta)
    return table, meta, out


# --- the table and the figure -----------------------------------------------------------------

CSV_COLUMNS = ["scene", "method", "level", "spacing_m", "H_over_H_d_nominal", "q_m2s", "eta_m",
               "H_e_m", "H_e_over_H_d", "C", "C_wes", "C_error_pct", "eta_volume_m",
               "H_e_volume_over_H_d", "C_volume", "C_volume_error_pct", "C_line", "head_from",
               "cpu_s", "wall_s", "est_cpu_s", "status", "reused", "run", "note"]


def _pct(x):
    return "" if x is None or not math.isfinite(x) else f"{x:+.1f}"


def render(table, meta):
    """The markdown of the rating table."""
    hd = meta["design_head_m"]
    L = [f"# Rating curve: {meta['ogee']}, variant `{meta['variant']}`", "",
         f"Overrides (WC-MPS runs): {', '.join(f'`{k}={v}`' for k, v in meta['sets'].items()) or 'none'}; "
         f"levels {', '.join(meta['levels'])}; methods {', '.join(meta['methods'])}; "
         f"H_d = {hd:g} m; solver `{Path(meta['wcmps']).name}`; {meta['date']}; load average "
         + ", ".join(f"{v:.1f}" for v in meta["load_average"]) + ".", "",
         "C = q/H_e^1.5 at the head gauge, H_e = η + U²/2g, U = q/(η − y_bed), over the case's "
         "[averaging] window, read as the accuracy battery reads an ogee: WC-MPS's η from "
         "probes.csv head.eta, interFoam's from the comparison tool's surface line over "
         "x_head ± H_d/4. C WES = 2.20 (H_e/H_d)^0.12 at the H_e/H_d measured; err = C/C WES − 1. "
         "C vol (WC-MPS): η from the water's volume at the gauge, as the battery's C vol "
         "(study/metrics.py volume_surface), err vol against WES at its own H_e/H_d. "
         "C line: the surface line's C for both methods (the study's hyd.discharge_coefficient).", "",
         "![C against H_e/H_d](rating.png)", ""]
    body = []
    for r in table:
        body.append([r["scene"], METHOD_LABEL[r["method"]], r["level"], fmt(r["spacing_m"]),
                     fmt(r["H_over_H_d_nominal"]), fmt(r["q_m2s"], 4), fmt(r["eta_m"], 4),
                     fmt(r["H_e_over_H_d"]), fmt(r["C"]), fmt(r["C_wes"]), _pct(r["C_error_pct"]),
                     fmt(r["C_volume"]), _pct(r["C_volume_error_pct"]), fmt(r["C_line"]), fmt(r["cpu_s"]),
                     (r["note"] or r["status"] or "") + (" (reused)" if r.get("reused") else "")])
    L += [markdown_table(["scene", "method", "level", "Δl or h [m]", "H/H_d (scene)", "q [m²/s]",
                          "η [m]", "H_e/H_d", "C", "C WES", "err [%]", "C vol", "err vol [%]", "C line",
                          "CPU [s]", "status"],
                         body), ""]
    return "\n".join(L)


def write_table_csv(path, table):
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=CSV_COLUMNS, extrasaction="ignore")
    w.writeheader()
    for r in table:
        w.writerow({k: ("" if r.get(k) is None or (isinstance(r.get(k), float) and not math.isfinite(r[k]))
                        else r[k]) for k in CSV_COLUMNS})
    write_text(path, buf.getvalue())


def series(table, reading="top"):
    """{(method, level): [(H_e/H_d, C)]} of the rows with a measured point, by head; reading
    "volume": WC-MPS's rows read from the water's volume (their own H_e/H_d and C)."""
    out = {}
    for r in table:
        if reading == "volume":
            x, c = r.get("H_e_volume_over_H_d"), r.get("C_volume")
        else:
            x, c = r.get("H_e_over_H_d"), r.get("C")
        if x is not None and c is not None and math.isfinite(x) and math.isfinite(c):
            out.setdefault((r["method"], r["level"]), []).append((x, c))
    return {k: sorted(v) for k, v in out.items()}


def plot(path, table, meta):
    """C against H_e/H_d: one series per method and level, the WES curve, the design-head
    band 2.18-2.22 at H_e/H_d = 1. Writes path (.png) and the same figure as .pdf."""
    from .scenes import WES_C_BAND
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.0, 3.4))
    hd = meta["design_head_m"]
    pts = series(table)
    xs_all = [x for v in pts.values() for x, _ in v] + list(RATING_HEADS)
    lo, hi = 0.9 * min(xs_all), 1.05 * max(xs_all)
    n = 200
    xw = [lo + (hi - lo) * i / (n - 1) for i in range(n)]
    ax.plot(xw, [wes_coefficient(x * hd, hd) for x in xw], color="0.2", lw=1.2,
            label=r"WES, $C = 2.20\,(H_e/H_d)^{0.12}$")
    ax.errorbar([1.0], [sum(WES_C_BAND) / 2], yerr=[[(WES_C_BAND[1] - WES_C_BAND[0]) / 2]],
                fmt="none", ecolor="0.5", capsize=4, lw=1.0, label=r"USACE/USBR at $H_d$: 2.18–2.22")
    for (method, level), v in sorted(pts.items(), key=lambda kv: (METHODS.index(kv[0][0]), -LEVELS[kv[0][1]])):
        style = METHOD_STYLE[method]
        spacing = next(r["spacing_m"] for r in table if r["method"] == method and r["level"] == level)
        ax.plot([p[0] for p in v], [p[1] for p in v], color=style["color"], lw=0.8, ls="--" if method == "vof" else "-",
                marker=LEVEL_MARKER.get(level, "o"), ms=5,
                markerfacecolor="white" if method == "vof" else style["color"],
                label=f"{METHOD_LABEL[method]}, {level} "
                      + (rf"($\Delta l$ = {1000 * spacing:g} mm)" if method == "mps" else f"(h = {1000 * spacing:g} mm)"))
    for (method, level), v in series(table, "volume").items():
        ax.plot([p[0] for p in v], [p[1] for p in v], color=METHOD_STYLE[method]["color"], lw=0.8, ls=":",
                marker=LEVEL_MARKER.get(level, "o"), ms=4, markerfacecolor="none",
                label=f"{METHOD_LABEL[method]}, {level}, η from the volume")
    ax.set_xlim(lo, hi)
    ax.set_xlabel(r"$H_e/H_d$")
    ax.set_ylabel(r"$C = q/H_e^{1.5}$ [m$^{0.5}$/s]")
    ax.set_title(f"{meta['ogee']}: discharge coefficient against head"
                 + (f" ({meta['variant']})" if meta["variant"] != "default" else ""), fontsize=10)
    ax.grid(True, alpha=0.3)
    # under the axes, clear of the points
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2, frameon=False)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=200, bbox_inches="tight")
    fig.savefig(path.with_suffix(".pdf"), bbox_inches="tight")
    plt.close(fig)
    return path


def write_outputs(out, table, meta):
    out = Path(out)
    write_text(out / "rating.md", render(table, meta))
    write_table_csv(out / "rating.csv", table)
    write_json(out / "rating.json", {"meta": meta, "rows": table})
    plot(out / "rating.png", table, meta)
    return out


# --- the command --------------------------------------------------------------------------------

def dry_run(ogee, levels, methods, sets, results, out=None):
    """Print the plan: each run, its estimated CPU seconds and whether the cache holds it."""
    out = out or sys.stdout
    rows = plan(ogee, levels, methods)
    try:
        ctx = Context()
    except Exception:              # no executables: the cache cannot be asked
        ctx = None
    total = 0.0
    print(f"{'scene':12s} {'H/H_d':>5s} {'method':6s} {'level':7s} {'Δ [m]':>7s} "
          f"{'est. CPU s':>10s}  cache / note", file=out)
    for row in rows:
        scene = load_scene(row["scene"])
        state = row["note"]
        if row["run"]:
            total += row["est_cpu_s"]
            spec = make_spec(scene, row["method"], row["level"], sets)
            try:
                hit = cached(Path(results) / row["scene"] / "runs" / spec.name, spec.key(ctx))
                state = f"cached ({spec.name})" if hit else f"to run ({spec.name})"
            except Exception:      # an executable not built yet: no key to look up
                state = f"? ({spec.name}; no executable to key the cache)"
            if not row["basis"].endswith(f" {row['scene']} medium"):
                state += f"; est. from {row['basis']}"
        est = f"{row['est_cpu_s']:10.0f}" if row["est_cpu_s"] is not None else f"{'':10s}"
        print(f"{row['scene']:12s} {row['ratio']:5.2f} {row['method']:6s} {row['level']:7s} "
              f"{scene.spacing_at(row['level']):7.4f} {est}  {state}", file=out)
    print(f"total estimated {total:.0f} CPU s ({total / 3600:.2f} CPU h, cached runs included; "
          "from medium-level runs of the default scheme on this project's machine, "
          "(Δ_medium/Δ)^3 per level; the summation scheme takes about half as long)", file=out)
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/rating", description=(
        "The rating curve of an ogee: WC-MPS and interFoam at H_e/H_d = "
        + ", ".join(f"{r:g}" for r in RATING_HEADS) + ", C = q/H_e^1.5 against the WES curve; "
        "writes results/rating/<ogee>/<variant>/ (rating.md, rating.csv, rating.json, rating.png)."))
    ap.add_argument("ogee", help="one of " + ", ".join(OGEES))
    ap.add_argument("--levels", default="medium", help="comma list (coarse = 2 Δl of the case "
                    "file, medium = its Δl, fine = Δl/2; default medium)")
    ap.add_argument("--methods", default="mps,vof", help="mps, vof or mps,vof (default)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="case override for every WC-MPS run (wcmps --set; TOML value), part of "
                    "the cache key and of the run folder's name")
    ap.add_argument("--variant", help="name of the table folder (default 'default' without --set, "
                    "else set-<hash>)")
    ap.add_argument("--jobs", type=int, help=executors.JOBS_HELP)
    ap.add_argument("--results", help="results folder (default results/)")
    ap.add_argument("--force", action="store_true", help="rerun even what the cache holds")
    ap.add_argument("--dry-run", action="store_true", help="list the runs and their estimated "
                    "cost, and exit")
    executors.add_arguments(ap)
    a = ap.parse_args(argv)
    if a.ogee not in OGEES:
        ap.error(f"unknown ogee {a.ogee!r}: scripts/rating takes one of {', '.join(OGEES)}")
    levels = [l.strip() for l in a.levels.split(",") if l.strip()]
    bad = [l for l in levels if l not in LEVELS]
    if bad or not levels:
        ap.error(f"unknown level(s) {', '.join(bad) or '(none given)'}; levels: {', '.join(LEVELS)}")
    methods = [m.strip() for m in a.methods.split(",") if m.strip()]
    if not methods or any(m not in METHODS for m in methods):
        ap.error("--methods takes mps, vof or mps,vof")
    try:
        sets = parse_sets(a.set)
    except ValueError as e:
        ap.error(str(e))
    missing = check_scenes(a.ogee, methods)
    if missing:
        ap.error("the rating scenes are incomplete: " + "; ".join(missing))
    variant = variant_name(sets, a.variant)
    results = Path(a.results or results_root())
    if a.dry_run:
        dry_run(a.ogee, levels, methods, sets, results)
        print(f"tables would go to {results / 'rating' / a.ogee / variant}/")
        return 0
    executor = executors.from_args(a, ap)
    if "vof" in methods:
        from .common import have_openfoam
        if not have_openfoam():
            ap.error("interFoam is not installed (scripts/deps), or use --methods mps")
    log = console_log("rating")
    done, code = executors.run_guarded(
        "rating", lambda: run_rating(a.ogee, levels, methods, sets, variant, a.jobs or 1, results,
                                     log, executor=executor, force=a.force),
        interrupted="interrupted; finished runs are kept and will be reused")
    if code is not None:
        return code
    table, meta, out = done
    print(render(table, meta))
    log(f"wrote {out}/rating.md, rating.csv, rating.json, rating.png, rating.pdf")
    failed = [r for r in table if r["note"] and not r["note"].startswith("not run")]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
