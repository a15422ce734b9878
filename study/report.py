"""runs.csv, report.md and the plots of a study (speed against accuracy, convergence)."""
import csv
import math
import os
import time
from pathlib import Path

from .common import ROOT, fmt, write_text
from .comparison import curve_values
from .scenes import LEAN_SUFFIX, WES_C_BAND, WES_C_DESIGN, WES_EXPONENT, energy_head, wes_coefficient

METHOD_LABEL = {"mps": "WC-MPS", "vof": "interFoam (VOF)"}
METHOD_STYLE = {"mps": dict(color="tab:blue", marker="o"), "vof": dict(color="tab:red", marker="s")}
KIND_LABEL = {"surface": "free-surface elevation", "profile": "velocity profile",
              "bed_pressure": "bed pressure", "gauge": "gauge depth", "front": "front position"}
KIND_ORDER = ["surface", "profile", "bed_pressure", "gauge", "front"]
METRICS = ["n", "rmse", "nrmse", "r2", "max_abs_error", "bias"]


def primary_curves(curve_info):
    """The curves a study scores on, in order: the free surface, the normalised crest
    speed profile (paper Fig. 11), the bed pressure, gauges and fronts."""
    out = []
    for curve, info in curve_info.items():
        k = info.get("kind")
        if k == "profile" and not curve.endswith("_speed_norm"):
            continue
        if k in KIND_ORDER:
            out.append(curve)
    return sorted(out, key=lambda c: (KIND_ORDER.index(curve_info[c]["kind"]), c))


def curve_label(curve, info):
    k = info.get("kind")
    base = KIND_LABEL.get(k, curve)
    if k == "profile":
        base = "velocity |u|/max|u|"
    return f"{base} ({curve})"


def yardsticks(rows, curve, info):
    out = []
    if any(f"ref.{curve}.rmse" in r for r in rows):
        out.append(("ref", "against " + (info.get("reference") or "the reference")))
    if any(f"other.{curve}.rmse" in r for r in rows):
        out.append(("other", "against the other method's finest run"))
    if any(f"self.{curve}.rmse" in r for r in rows):
        out.append(("self", "against the same method one level finer"))
    return out


def observed_order(h, e):
    """Least-squares slope of log e against log h (None with fewer than 2 usable points)."""
    pts = [(math.log(a), math.log(b)) for a, b in zip(h, e)
           if a and b and a > 0 and b > 0 and math.isfinite(a) and math.isfinite(b)]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def _rmse_diff(a, b):
    d = [(x - y) ** 2 for x, y in zip(a, b) if math.isfinite(x) and math.isfinite(y)]
    return (math.sqrt(sum(d) / len(d)), len(d)) if d else (None, 0)


def self_convergence(rows, by_run, curve_info):
    """rows[i]['self.<curve>.rmse']: RMSE between a run's curve and that of the same
    method one level finer (same points: the lines and the bed offset do not depend on the
    level). Richardson's observed order from three levels is log2(d_coarse / d_medium)."""
    for method in ("mps", "vof"):
        mine = [r for r in rows if r["method"] == method and r["status"] == "ok"
                and by_run.get(r["run"], {}).get("ref", {}).get("ok")]
        mine = sorted(mine, key=lambda r: -r["spacing_m"])
        for curve in primary_curves(curve_info):
            for a, b in zip(mine, mine[1:]):
                va = curve_values(by_run[a["run"]]["ref"], curve, method)
                vb = curve_values(by_run[b["run"]]["ref"], curve, method)
                if not va or not vb or len(va[0]) != len(vb[0]):
                    continue
                if any(abs(x - y) > 1e-9 * (1 + abs(x)) for x, y in zip(va[0], vb[0])
                       if math.isfinite(x) and math.isfinite(y)):
                    continue          # transient curves on different time axes
                d, n = _rmse_diff(va[1], vb[1])
                if d is not None:
                    a[f"self.{curve}.rmse"] = d
                    a[f"self.{curve}.n"] = n
                    a[f"self.{curve}.finer"] = b["run"]


def orders(rows, curve_info):
    """{(curve, yardstick, method): (order, pairwise orders)}."""
    out = {}
    for curve in primary_curves(curve_info):
        for y, _ in yardsticks(rows, curve, curve_info[curve]):
            for method in ("mps", "vof"):
                pts = sorted([(r["spacing_m"], r.get(f"{y}.{curve}.rmse")) for r in rows
                              if r["method"] == method and r.get(f"{y}.{curve}.rmse") is not None],
                             key=lambda p: -p[0])
                if len(pts) < 2:
                    continue
                pair = [observed_order([p[0], q[0]], [p[1], q[1]]) for p, q in zip(pts, pts[1:])]
                out[(curve, y, method)] = (observed_order([p[0] for p in pts], [p[1] for p in pts]), pair)
    return out


# --- files ------------------------------------------------------------------------------

# runs.csv's first columns, in this order; write_csv adds the others sorted after them
BASE_COLUMNS = ["scene", "method", "level", "run", "spacing_m", "size", "size_kind", "steps",
                "sim_time_s", "target_end_s", "window_start_s", "window_end_s", "wall_s",
                "solver_wall_s", "cpu_s", "max_rss_mb", "tree_rss_mb", "threads", "status",
                "reason", "reused", "other_run", "hash"]


def write_csv(path, rows, base_columns):
    extra = sorted({k for r in rows for k in r} - set(base_columns))
    cols = base_columns + extra
    tmp = Path(str(path) + ".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in cols})
    os.replace(tmp, path)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k, v in list(r.items()):
            if v == "":
                r[k] = None
                continue
            if "_" in v:     # a name such as a Slurm job 12_3, not 1_000-style digits
                continue
            try:
                r[k] = float(v) if k not in ("steps", "size", "threads") else int(float(v))
            except (TypeError, ValueError):
                pass
    return rows


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _grid(n, width, height):
    """A figure of n panels, at most three to a row."""
    plt = pyplot()
    cols = min(n, 3)
    nrows = (n + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(width * cols, height * nrows), squeeze=False)
    return plt, fig, axes


def _save(plt, fig, axes, n, title, path):
    """Blanks the unused panels, titles and writes the figure."""
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _plain_number(v):
    """A tick label without an exponent: 20, 0.0025, 1500."""
    if v == 0 or not math.isfinite(v):
        return f"{v:g}"
    v = float(f"{v:.6g}")
    digits = max(0, 5 - math.floor(math.log10(abs(v))))
    return f"{v:.{digits}f}".rstrip("0").rstrip(".")


def _short_log_ticks(lo, hi):
    """Tick positions for a log axis from lo to hi with fewer than two powers of ten on it: the first
    of 1-2-5, 1-2-3-5, 1...9 x 10^k, then evenly spaced round numbers, that puts three or more
    ticks on it no closer together than an eighth of its length (so that plain labels fit)."""
    span = math.log10(hi / lo)

    def fits(ticks):
        gaps = [math.log10(b / a) for a, b in zip(ticks, ticks[1:])]
        return len(ticks) >= 3 and min(gaps) >= span / 8

    k0, k1 = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
    tried = []
    for subs in ((1, 2, 5), (1, 2, 3, 5), range(1, 10)):
        tried.append([m * 10.0 ** k for k in range(k0, k1 + 1) for m in subs if lo <= m * 10.0 ** k <= hi])
        if fits(tried[-1]):
            return tried[-1]
    from matplotlib.ticker import MaxNLocator
    for nbins in (4, 6, 8):
        tried.append([t for t in MaxNLocator(nbins=nbins, steps=[1, 2, 2.5, 5, 10]).tick_values(lo, hi)
                      if lo <= t <= hi])
        if fits(tried[-1]):
            return tried[-1]
    return max(tried[:3], key=len) or tried[-1]


def _decades_on(lo, hi):
    """How many powers of ten lie in [lo, hi]."""
    return max(0, math.floor(math.log10(hi) + 1e-9) - math.ceil(math.log10(lo) - 1e-9) + 1)


def _readable_log_axes(ax):
    """On a log axis that spans less than a decade matplotlib labels the minor ticks in
    scientific notation, and the labels run into each other ("2×10¹3×10¹4×10¹"); on one with
    a single power of ten it labels that one only. On an axis with fewer than two powers of
    ten, then: plain numbers at a few round positions. Call after the data are drawn (the
    axis limits are final)."""
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter
    for axis, (lo, hi), scale in ((ax.xaxis, ax.get_xlim(), ax.get_xscale()),
                                  (ax.yaxis, ax.get_ylim(), ax.get_yscale())):
        lo, hi = min(lo, hi), max(lo, hi)
        if scale != "log" or not (0 < lo < hi) or _decades_on(lo, hi) >= 2:
            continue
        axis.set_major_locator(FixedLocator(_short_log_ticks(lo, hi)))
        axis.set_major_formatter(FuncFormatter(lambda v, _: _plain_number(v)))
        axis.set_minor_formatter(NullFormatter())


def _method_points(rows, method, x, key):
    """(x, rmse, level) of one method's runs that have a positive value of key, by x."""
    return sorted([(r[x], r[key], r["level"]) for r in rows
                   if r["method"] == method and r.get(key) is not None and r.get(x) and r[key] > 0],
                  key=lambda p: p[0])


def _panels(rows, curve_info):
    out = []
    for curve in primary_curves(curve_info):
        for y, label in yardsticks(rows, curve, curve_info[curve]):
            if y != "self":
                out.append((curve, y, label))
    return out


def head_discharge_error_pct(row, scene):
    """100 (C / C_WES - 1) of a run: C = the row's hyd.discharge_coefficient (the study's
    C from the surface line at the head gauge), C_WES = the WES design curve
    (scenes.wes_coefficient) at the run's own H_e / H_d, H_e from hyd.head_m. None where the
    scene is no ogee or the row has no C."""
    c, eta = row.get("hyd.discharge_coefficient"), row.get("hyd.head_m")
    hd = (scene.bed or {}).get("design_head") if scene is not None else None
    if not (hd and scene.discharge and isinstance(c, (int, float)) and isinstance(eta, (int, float))):
        return None
    he = energy_head(eta, scene.discharge, scene.upstream_height)
    if not (he > 0 and math.isfinite(c)):
        return None
    return 100.0 * (c / wes_coefficient(he, hd) - 1.0)


def _at_design_head(scene):
    """An ogee scene at H/H_d = 1, the one that Scene.expectations gives the band C = 2.18-2.22."""
    ratio = scene.head_ratio()
    return ratio is not None and abs(ratio - 1.0) < 1e-9


def _cost_label(cost):
    return "wall time of the run [s]" if cost == "wall_s" else "CPU time of the run [s]"


def _plot_head_discharge(ax, rows, scene, cost):
    """The head-discharge panel: C against WES in % (linear: 0 is the WES curve, the sign
    says which side) against the run's cost; the band C = 2.18-2.22 at a design-head scene."""
    for method, variant in (("mps", "full"), ("vof", "full"), ("mps", "lean"), ("vof", "lean")):
        pts = sorted((r[cost], head_discharge_error_pct(r, scene), r["level"]) for r in rows
                     if r["method"] == method and r.get("variant", "full") == variant and r.get(cost)
                     and head_discharge_error_pct(r, scene) is not None)
        if not pts:
            continue
        style = dict(METHOD_STYLE[method])
        if variant == "lean":
            style.update(markerfacecolor="none", linestyle="--")
        ax.plot([p[0] for p in pts], [p[1] for p in pts],
                label=METHOD_LABEL[method] + (" lean" if variant == "lean" else ""), **style)
        for p in pts:
            ax.annotate(p[2], (p[0], p[1]), textcoords="offset points", xytext=(4, 4),
                        fontsize=8, color=METHOD_STYLE[method]["color"])
    ax.axhline(0.0, color="0.3", linewidth=0.8)
    if _at_design_head(scene):
        lo, hi = (100.0 * (c / WES_C_DESIGN - 1.0) for c in WES_C_BAND)
        ax.axhspan(lo, hi, color="0.85", zorder=0,
                   label=f"C = {WES_C_BAND[0]:.2f}–{WES_C_BAND[1]:.2f} (H/H_d = 1)")
    ax.set_xscale("log")
    ax.set_xlabel(_cost_label(cost))
    ax.set_ylabel("C against WES [%]")
    ax.set_title("head–discharge: C = q / H_e^1.5\nagainst the WES curve "
                 f"{WES_C_DESIGN:.2f} (H_e/H_d)^{WES_EXPONENT:g} at the run's H_e", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)


def has_head_discharge(rows, scene, cost="wall_s"):
    """Whether the speed-against-accuracy chart gets the head-discharge panel: an ogee scene
    with runs that have the study's C and a cost."""
    return scene is not None and any(r.get(cost) and head_discharge_error_pct(r, scene) is not None
                                     for r in rows)


def plot_speed_accuracy(path, scene_name, rows, curve_info, note="", cost="wall_s", scene=None):
    """Error against wall seconds (or cost = "cpu_s"), one line per method, log axes,
    points labelled by level; with the scene (an ogee) and runs that have the study's C,
    one more panel: C against the WES curve in %."""
    panels = _panels(rows, curve_info)
    head_discharge = has_head_discharge(rows, scene, cost)
    if not panels and not head_discharge:
        return None
    n = len(panels) + (1 if head_discharge else 0)
    plt, fig, axes = _grid(n, 4.6, 3.9)
    if head_discharge:
        _plot_head_discharge(list(axes.flat)[len(panels)], rows, scene, cost)
        _readable_log_axes(list(axes.flat)[len(panels)])
    for ax, (curve, y, label) in zip(axes.flat, panels):
        info = curve_info[curve]
        for method, variant in (("mps", "full"), ("vof", "full"), ("mps", "lean"), ("vof", "lean")):
            pts = _method_points([r for r in rows if r.get("variant", "full") == variant],
                                 method, cost, f"{y}.{curve}.rmse")
            if not pts:
                continue
            style = dict(METHOD_STYLE[method])
            if variant == "lean":
                style.update(markerfacecolor="none", linestyle="--")
            ax.plot([p[0] for p in pts], [p[1] for p in pts],
                    label=METHOD_LABEL[method] + (" lean" if variant == "lean" else ""), **style)
            for p in pts:
                ax.annotate(p[2], (p[0], p[1]), textcoords="offset points", xytext=(4, 4),
                            fontsize=8, color=METHOD_STYLE[method]["color"])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(_cost_label(cost))
        ax.set_ylabel(f"RMSE [{info.get('unit') or ''}]")
        ax.set_title(f"{curve_label(curve, info)}\n{label}", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        _readable_log_axes(ax)
    return _save(plt, fig, axes, n, f"{scene_name}: speed against accuracy (lower left is better){note}", path)


def plot_convergence(path, scene_name, rows, curve_info, ords):
    curves = [c for c in primary_curves(curve_info) if yardsticks(rows, c, curve_info[c])]
    if not curves:
        return None
    n = len(curves)
    plt, fig, axes = _grid(n, 4.8, 4.0)
    styles = {"ref": "-", "other": "--", "self": ":"}
    ylab = {"ref": "ref", "other": "other's finest", "self": "next finer"}
    for ax, curve in zip(axes.flat, curves):
        info = curve_info[curve]
        for y, _ in yardsticks(rows, curve, info):
            for method in ("mps", "vof"):
                pts = _method_points(rows, method, "spacing_m", f"{y}.{curve}.rmse")
                if not pts:
                    continue
                o = observed_order([p[0] for p in pts], [p[1] for p in pts])
                ax.plot([p[0] for p in pts], [p[1] for p in pts], linestyle=styles[y],
                        label=f"{method.upper()} vs {ylab[y]}" + (f", p = {o:.2f}" if o is not None else ""),
                        **METHOD_STYLE[method])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("Δl (MPS) or cell size h (VOF) [m]")
        ax.set_ylabel(f"RMSE [{info.get('unit') or ''}]")
        ax.set_title(curve_label(curve, info), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        _readable_log_axes(ax)
    return _save(plt, fig, axes, n, f"{scene_name}: convergence (p = observed order, slope of log RMSE on log Δ)",
                 path)


def _rel(p):
    if p is None:
        return "-"
    try:
        return os.path.relpath(p, ROOT)
    except ValueError:
        return str(p)


def markdown_table(header, rows):
    """A Markdown table: the header's cells, then one row a list of cells (str() of each)."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def cpu_to_reach(points, target):
    """CPU seconds one method needs for an error `target`, from its runs' (cpu_s, error):
    log-log interpolation between the two cheapest successive runs whose errors bracket it.
    Returns (cpu_s, how): how is "interpolated", "at most" (its cheapest run is already at
    least as accurate: cpu_s is that run's) or "not reached" (cpu_s None)."""
    pts = sorted((c, e) for c, e in points if c and e and c > 0 and e > 0)
    if not pts:
        return None, "not reached"
    if pts[0][1] <= target:
        return pts[0][0], "at most"
    for (c0, e0), (c1, e1) in zip(pts, pts[1:]):
        if e1 <= target < e0:
            f = math.log(target / e0) / math.log(e1 / e0)
            return math.exp(math.log(c0) + f * math.log(c1 / c0)), "interpolated"
    return None, "not reached"


def equal_accuracy(rows, curve_info):
    """Per scored curve (against the lines' reference) and variant (full; lean where the
    lean scene's runs are given): the error both methods reach (the larger of their best
    errors), the CPU seconds each needs for it and the ratio MPS / VOF."""
    out = []
    for curve in primary_curves(curve_info):
        key = f"ref.{curve}.rmse"
        for variant in ("full", "lean"):
            pts = {m: [(r.get("cpu_s"), r.get(key)) for r in rows if r["method"] == m
                       and r.get("variant", "full") == variant and r["status"] == "ok"
                       and r.get(key) is not None]
                   for m in ("mps", "vof")}
            if not pts["mps"] or not pts["vof"]:
                continue
            target = max(min(e for _, e in pts["mps"]), min(e for _, e in pts["vof"]))
            (cm, hm), (cv, hv) = cpu_to_reach(pts["mps"], target), cpu_to_reach(pts["vof"], target)
            ratio = cm / cv if cm and cv else None
            out.append({"curve": curve, "variant": variant, "error": target,
                        "unit": curve_info[curve].get("unit") or "", "mps_cpu_s": cm, "mps_how": hm,
                        "vof_cpu_s": cv, "vof_how": hv, "ratio": ratio,
                        "ratio_how": "at least" if hv == "at most" and hm == "interpolated" else
                        "at most" if hm == "at most" and hv == "interpolated" else
                        "cheapest runs" if hm == hv == "at most" else ""})
    return out


def equal_accuracy_table(items):
    def cpu(c, how):
        return "" if c is None else (f"≤ {fmt(c)}" if how == "at most" else fmt(c))
    body = [[it["curve"], it["variant"], f"{fmt(it['error'])} {it['unit']}".strip(),
             cpu(it["mps_cpu_s"], it["mps_how"]) or it["mps_how"],
             cpu(it["vof_cpu_s"], it["vof_how"]) or it["vof_how"],
             (f"{it['ratio_how']} " if it["ratio_how"] else "") + fmt(it["ratio"]) if it["ratio"] else ""]
            for it in items]
    return markdown_table(["curve (against the reference)", "scene", "error both reach", "WC-MPS CPU [s]",
                           "interFoam CPU [s]", "MPS / VOF"], body)


def cost_table(rows):
    body = []
    for r in rows:
        body.append([METHOD_LABEL[r["method"]], r["level"], fmt(r["spacing_m"]),
                     f"{r.get('size') or ''} {r.get('size_kind') or ''}".strip(), r.get("steps") or "",
                     fmt(r.get("sim_time_s")), fmt(r.get("wall_s")), fmt(r.get("solver_wall_s")),
                     fmt(r.get("cpu_s")), fmt(r.get("max_rss_mb")), fmt(r.get("tree_rss_mb")),
                     r.get("threads") or "", r["status"] + (" (reused)" if r.get("reused") else "")])
    return markdown_table(["method", "level", "Δl or h [m]", "particles / cells", "steps", "sim. time [s]",
                           "wall [s]", "solver wall [s]", "CPU [s]", "max RSS [MB]", "group RSS [MB]",
                           "threads/ranks", "status"], body)


def lean_rows(scene_name, results):
    """The runs of the scene's lean variant, from its own study (results/<S>_lean/runs.csv),
    marked variant = "lean"; [] when it has none."""
    path = Path(results) / f"{scene_name}{LEAN_SUFFIX}" / "runs.csv"
    if scene_name.endswith(LEAN_SUFFIX) or not path.is_file():
        return []
    rows = read_csv(path)
    for r in rows:
        r["variant"] = "lean"
    return [r for r in rows if r.get("status") == "ok"]


def write_all(out, scene, rows, curve_info, meta, by_run):
    out = Path(out)
    write_csv(out / "runs.csv", rows, BASE_COLUMNS)
    ords = orders(rows, curve_info)
    ok_rows = [r for r in rows if r["status"] == "ok"]
    lean = lean_rows(scene.name, out.parent)
    sa = plot_speed_accuracy(out / "speed_vs_accuracy.png", scene.name, ok_rows + lean, curve_info,
                             scene=scene)
    sa_cpu = plot_speed_accuracy(out / "speed_vs_accuracy_cpu.png", scene.name, ok_rows + lean, curve_info,
                                 note=" — CPU seconds", cost="cpu_s", scene=scene)
    eq = equal_accuracy(ok_rows + lean, curve_info)
    cv = plot_convergence(out / "convergence.png", scene.name, ok_rows, curve_info, ords)
    md = [f"# Paired study: {scene.name}", "",
          f"Written {time.strftime('%Y-%m-%d %H:%M')} by `{meta.get('command') or 'scripts/study'}`. "
          f"Machine: {meta.get('cpu_count')} cores, load average at the end "
          f"{', '.join(f'{x:.1f}' for x in meta.get('load_average', ()))} "
          "(wall seconds depend on what else runs; CPU seconds less so).", "",
          f"- MPS case `{_rel(scene.mps_case)}`, foam case `{_rel(scene.foam_case)}`, lines "
          f"`{_rel(scene.lines)}`; "
          f"Δl(medium) = {scene.spacing} m. Levels: Δl and h halve from level to level "
          "(coarse = 2 Δl, fine = Δl/2; the foam meshes: coarse h = 2 Δl, medium h = Δl, fine h = Δl/2).",
          f"- Averaging window (the case's [averaging]): {scene.window[0]}–{scene.window[1]} s; "
          "each run is compared over that part of it that it reached.",
          f"- Bed pressure sampled {scene.BED_OFFSET:g} × the coarser spacing of the runs "
          "compared into the water along the bed normal (a point that far from the bed is "
          "always inside a fluid cell of the staircase VOF mesh), so the samples approach the "
          "wall as the resolution grows.",
          f"- Executables: `{meta.get('wcmps')}`, `{meta.get('compare')}`.",
          f"- This invocation: runs {meta.get('runs_wall_s', 0):.0f} s wall (jobs {meta.get('jobs')}, "
          f"{meta.get('np')} threads/ranks per run); study total {meta.get('total_wall_s', 0):.0f} s.",
          "", "## Cost", "", cost_table(rows), "",
          "Wall: the whole command (VOF: mesh, setFields, interFoam, reconstruct); solver wall: "
          "the solver's own seconds. max RSS: the largest single process (wait4); group RSS: the "
          "peak of all the run's processes together (all MPI ranks), sampled every 0.2 s.", ""]
    failed = [r for r in rows if r["status"] != "ok"]
    if failed:
        md += ["Runs that did not finish: " + "; ".join(f"`{r['run']}`: {r['status']} — {r['reason']}"
                                                      for r in failed), ""]
    if sa:
        md += ["## Speed against accuracy", "", f"![speed vs accuracy]({sa.name})", "",
               "Each point is one run: its wall seconds against its RMSE on the curve named "
               "above the panel. A point further down is more accurate, further left is "
               "cheaper; the labels are the resolution levels. Compare the two lines at the "
               "same height (cost of a given accuracy) or at the same abscissa (accuracy for a "
               "given cost). 'Against the other method's finest run' measures agreement, not "
               "truth.", ""]
        if has_head_discharge(ok_rows + lean, scene):
            md += [f"The last panel is the head–discharge relation: each run's C = q/H_e^1.5 (the "
                   f"hydraulic check below) against the WES curve C = {WES_C_DESIGN:.2f} "
                   f"(H_e/H_d)^{WES_EXPONENT:g} at that run's own H_e/H_d, in %; 0 is the curve, "
                   "below it the run needs more head for its discharge"
                   + (f", and the grey band is C = {WES_C_BAND[0]:.2f}–{WES_C_BAND[1]:.2f} at the "
                      "design head." if _at_design_head(scene) else "."), ""]
        if sa_cpu:
            md += [f"The same against CPU seconds (less sensitive to what else runs on the "
                   f"machine): [{sa_cpu.name}]({sa_cpu.name}).", ""]
    if eq:
        md += ["## Cost of equal accuracy", "", equal_accuracy_table(eq), "",
               "For each curve scored against the lines' reference: the error both methods "
               "reach (the larger of their best errors over the levels run), the CPU seconds "
               "each needs for it, interpolated log-log between its two levels that bracket "
               "it (≤: its cheapest run is already that accurate), and their ratio. "
               + ("'lean' is the scene's lean variant (its own study, results/"
                  f"{scene.name}{LEAN_SUFFIX}/)." if lean else ""), ""]
    if cv:
        md += ["## Convergence", "", f"![convergence]({cv.name})", ""]
        if ords:
            body = []
            for (curve, y, method), (o, pair) in sorted(ords.items()):
                body.append([curve, {"ref": "reference", "other": "other's finest",
                                     "self": "one level finer"}[y], method.upper(),
                             fmt(o), ", ".join(fmt(p) for p in pair)])
            md += [markdown_table(["curve", "against", "method", "observed order (fit)",
                                   "between successive levels"], body), "",
                   "Self-convergence ('one level finer') with three levels: the order between "
                   "successive differences is Richardson's observed order, log2(d₁/d₂). An order "
                   "near 0 against a reference means the error is dominated by something "
                   "resolution does not remove (a stand-in reference, a modelling difference).", ""]
    md += ["## Errors, metric by metric", ""]
    for curve in primary_curves(curve_info):
        info = curve_info[curve]
        for y, label in yardsticks(rows, curve, info):
            sel = [r for r in rows if r.get(f"{y}.{curve}.rmse") is not None]
            if not sel:
                continue
            body = []
            for r in sel:
                body.append([METHOD_LABEL[r["method"]], r["level"], fmt(r["spacing_m"]),
                             fmt(r.get("wall_s"))] +
                            [fmt(r.get(f"{y}.{curve}.{m}")) for m in METRICS if y != "self" or m in ("n", "rmse")])
            head = ["method", "level", "Δl or h [m]", "wall [s]"] + \
                   [m for m in METRICS if y != "self" or m in ("n", "rmse")]
            md += [f"### {curve_label(curve, info)}, {label} [{info.get('unit') or ''}]", "",
                   markdown_table(head, body), ""]
    hyd = sorted({k for r in rows for k in r if k.startswith("hyd.")})
    if hyd:
        body = [[METHOD_LABEL[r["method"]], r["level"]] + [fmt(r.get(k), 4) for k in hyd] for r in rows
                if any(r.get(k) is not None for k in hyd)]
        md += ["## Hydraulic checks (docs/method.md §5)", "", markdown_table(["method", "level"] + [k[4:] for k in hyd], body), ""]
        for e in scene.expectations():
            if "target" in e:
                md.append(f"- {e['name']}: {e['what']}; target {e['target'][0]:g}"
                          + (f"–{e['target'][1]:g}" if e['target'][1] != e['target'][0] else "")
                          + f" ({e['source']}).")
            else:
                md.append(f"- {e['name']}: {e['what']}; no target value at this head.")
            if "critical_depth" in e:
                md.append(f"  Critical depth over the crest (q²/g)^(1/3) = {e['critical_depth']:.4f} m.")
        md.append("")
    refs = {c: i.get("reference") for c, i in curve_info.items() if i.get("reference")}
    md += ["## References", ""]
    if refs:
        md += [f"- `{c}`: {r}" for c, r in sorted(refs.items())]
    md += ["- Curves without a reference are scored only method against method.",
           "- See docs/method.md §5: the curved bed is a stand-in hump with the paper's "
           "dimensions; the paper's own measurements are not available here.", ""]
    pics = []
    for rname, c in sorted(by_run.items()):
        o = c.get("other")
        if o and o.get("ok") and rname.startswith("mps_"):
            pdir = Path(o["out"]) / "plots"
            for curve in primary_curves(curve_info):
                p = pdir / f"{curve}_profile.png"
                if p.is_file():
                    pics.append((rname, os.path.relpath(p, out)))
    if pics:
        finest_mps = meta.get("finest", {}).get("mps")
        sel = [p for p in pics if p[0] == finest_mps] or pics
        md += ["## Profiles of the finest MPS run against the finest VOF run", ""]
        md += [f"![{Path(p).stem}]({p})" for _, p in sel] + [""]
    md += ["## Files", "", "- `runs.csv`: one row per run, cost and every metric "
           "(`ref.<curve>.<metric>`: against the lines' reference; `other.<curve>.<metric>`: "
           "against the other method's finest run, bias = this run − the other; "
           "`self.<curve>.rmse`: against the same method one level finer; `hyd.*`: the checks of docs/method.md §5; "
           "`run.*`: the solver's own numbers).",
           "- `runs/<run>/run.json`: inputs, their hash, cost; `runs/<run>/log.txt`, `command.txt`.",
           "- `compare/<run>_ref/`, `compare/<run>_vs_<other>/`: mpsvof-compare output "
           "(metrics.json, lines/*.csv, plots/).", ""]
    write_text(out / "report.md", "\n".join(md))
