"""Stability map of a scene: sweep the parameters under which each method fails, classify
every run as stable / inaccurate / failed with the reason, and draw the map.

    scripts/stability <scene> [--methods mps,vof] [--jobs J] [--end-time T] [--sweeps a,b]

MPS sweeps: Courant number C × sound-speed ratio c0/U_max (coarse), C × resolution,
β (the free-surface threshold), the inlet variant (buffer zone / fixed particles).
VOF sweeps: maxCo (= maxAlphaCo) × mesh, maxCo × nAlphaSubCycles (coarse), and maxCo × mesh
with the cases' Δt cap (maxDeltaT 0.01 s) lifted.

Classes (THRESHOLDS below, stated in the report):
  failed      the run did not finish: NaN, a particle faster than c0 or through a wall
              (wcmps exit 3), storage exhausted, a crash, a FOAM FATAL error, no 'End', or
              the wall-clock limit;
  inaccurate  it finished, but the time-mean free surface differs from the default-parameter
              run at the same resolution by more than one spacing (RMSE), the outflow is off
              the inlet discharge by more than 10 % over the last quarter of the run, the MPS
              density error at the end is above 5 % (method §3 asks c0 to keep it below 1 %), or the
              VOF water balance is off by more than 0.1 % of the throughflow;
  stable      neither.
"""
import argparse
import json
import math
import re
import sys
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from .common import (add_study_arguments, console_log, fmt, have_openfoam, results_root, sets_from_args,
                     sets_tag, variant_folder, wcmps_exe, write_json, write_text)
from .comparison import compare, curve_values
from . import executors
from .report import markdown_table, pyplot, write_csv
from .runner import Context, run_many
from .scenes import fixed_inlet_case, load_scene
from .spec import RunSpec

THRESHOLDS = {
    "surface_vs_baseline_spacings": 1.0,
    "discharge_rel": 0.10,
    "density_error": 0.05,
    "water_balance_rel": 1e-3,
}
CLASSES = ("stable", "inaccurate", "failed")
CLASS_COLOUR = {"stable": "#4daf4a", "inaccurate": "#ff9f1c", "failed": "#e41a1c", None: "#cccccc"}

# Parameters: name -> (label, how it is applied)
MPS_PARAMS = {"C": ("Courant number C", "time.courant"),
              "ratio": ("c0 / U_max", "eos.ratio"),
              "beta": ("β (free surface n* ≤ β n0)", "mps.beta"),
              "level": ("resolution", None),
              "inlet": ("inlet variant", None)}
VOF_PARAMS = {"maxCo": ("maxCo = maxAlphaCo", "maxCo"),
              "dtMax": ("maxDeltaT [s]", "maxDeltaT"),
              "nAlpha": ("nAlphaSubCycles", "nAlphaSubCycles"),
              "level": ("mesh", None)}


@dataclass
class Sweep:
    name: str
    method: str
    x: tuple            # (param, [values])
    y: tuple = None     # (param, [values]) or None for a 1-D sweep
    fixed: dict = None  # other parameters held at a value

    def points(self):
        ys = self.y[1] if self.y else [None]
        for yv in ys:
            for xv in self.x[1]:
                p = dict(self.fixed or {})
                p[self.x[0]] = xv
                if self.y:
                    p[self.y[0]] = yv
                yield p


def sweeps_for(scene, methods=("mps", "vof")):
    out = []
    if "mps" in methods:
        C = [0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
        out += [Sweep("mps_C_ratio", "mps", ("C", C), ("ratio", [3, 5, 10, 20, 40]), {"level": "coarse"}),
                Sweep("mps_C_level", "mps", ("C", C), ("level", ["xcoarse", "coarse", "medium"])),
                Sweep("mps_beta", "mps", ("beta", [0.80, 0.85, 0.90, 0.95, 0.97, 0.99]), None, {"level": "coarse"})]
        if scene.inlet.get("type") in ("buffer", "fixed"):
            out.append(Sweep("mps_inlet", "mps", ("inlet", ["buffer", "fixed"]), ("level", ["coarse", "medium"])))
    if "vof" in methods and scene.has_foam():
        out += [Sweep("vof_maxCo_mesh", "vof", ("maxCo", [0.1, 0.25, 0.5, 1.0, 2.0, 5.0]), ("level", ["coarse", "medium"])),
                Sweep("vof_maxCo_nAlpha", "vof", ("maxCo", [0.5, 1.0, 2.0, 5.0]), ("nAlpha", [1, 2, 4]), {"level": "coarse"}),
                # the cases cap Δt at maxDeltaT = 0.01 s, which at the coarse mesh binds from
                # maxCo ≈ 2: lift it to find where the Courant number itself breaks the run
                Sweep("vof_maxCo_uncapped", "vof", ("maxCo", [1.0, 2.0, 5.0, 10.0, 20.0]),
                      ("level", ["coarse", "medium"]), {"dtMax": 1.0})]
    return out


def resolved_mps(case_file, sets=None, exe=None):
    """C, c0/U_max and β as the solver resolves the case (with `sets`): `wcmps check
    --json`, so that a default the case leaves out is the loader's, not a copy of it."""
    cmd = [str(exe or wcmps_exe()), "check", str(case_file), "--json"]
    for k, v in (sets or {}).items():
        cmd += ["--set", f"{k}={v}"]
    out = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)
    return {"C": out["courant"], "ratio": out.get("sound_speed_ratio"), "beta": out["beta"]}


def defaults(scene, sets=None, exe=None):
    """The case's own values of the swept parameters (what 'default' means in the map),
    as the solver resolves them with the map's --set overrides."""
    d = dict(resolved_mps(scene.mps_case, sets, exe), inlet=scene.inlet.get("type", "none"), level="medium")
    vof = {"maxCo": 0.5, "nAlpha": 1, "level": "medium", "dtMax": 0.01}
    if scene.has_foam():
        cd = (scene.foam_case / "system" / "controlDict").read_text()
        m = re.search(r"^\s*maxCo\s+([0-9.eE+-]+)\s*;", cd, re.M)
        if m:
            vof["maxCo"] = float(m.group(1))
        m = re.search(r"^\s*maxDeltaT\s+([0-9.eE+-]+)\s*;", cd, re.M)
        if m:
            vof["dtMax"] = float(m.group(1))
        fv = (scene.foam_case / "system" / "fvSolution").read_text()
        m = re.search(r"\bnAlphaSubCycles\s+(\d+)\s*;", fv)
        if m:
            vof["nAlpha"] = int(m.group(1))
    return {"mps": d, "vof": vof}


def _num(v):
    return f"{v:g}" if isinstance(v, (int, float)) else str(v)


def spec_for(scene, method, params, dflt, end_time, threads, timeout_s, mps_sets=None):
    """RunSpec of one point; parameters at their defaults are left out, so that the
    default point of every sweep is the same run (and the study's run of that level).
    mps_sets: case overrides on every MPS run (--set), named in the run folder by their
    hash (mps_<level>_..._s<hash>, as scripts/accuracy names its variants' runs)."""
    level = params.get("level", dflt["level"])
    sets, tags, case_text = {}, [], None
    if method == "mps" and mps_sets:
        sets.update(mps_sets)
    table = MPS_PARAMS if method == "mps" else VOF_PARAMS
    for k in sorted(params):
        v = params[k]
        if k == "level":
            continue
        d = dflt.get(k)
        same = (isinstance(v, (int, float)) and isinstance(d, (int, float)) and abs(v - d) < 1e-12) or v == d
        if same:
            continue
        if k == "inlet":
            if v == "fixed":
                case_text = fixed_inlet_case(scene)
            tags.append(f"inlet{v}")
            continue
        key = table[k][1]
        sets[key] = repr(float(v)) if k != "nAlpha" else str(int(v))
        tags.append(f"{k}{_num(v)}")
    iv = scene.output_interval_for(end_time)
    if iv is not None:
        if method == "mps":
            sets.setdefault("time.output_interval", repr(iv))
            sets.setdefault("time.probe_interval", repr(iv / 10))
        else:
            sets.setdefault("writeInterval", repr(iv))
    sp = RunSpec(scene, method, level, sets=sets, case_text=case_text,
                 end_time=end_time, threads=threads, timeout_s=timeout_s)
    if method == "mps" and mps_sets:
        tags.append(sets_tag(mps_sets))
    sp.name = "_".join([method, level] + tags) + sp.name_suffix()
    return sp


def baseline_params(params, dflt):
    """The default-parameter point at the same resolution."""
    return {"level": params.get("level", dflt["level"])}


# --- classification ---------------------------------------------------------------------

def surface_deviation(cmp, base_cmp, method):
    """RMSE between the time-mean free surfaces of two comparisons (same stations)."""
    if not cmp or not base_cmp or not cmp.get("ok") or not base_cmp.get("ok"):
        return None
    curve = next((c for c, v in cmp["curves"].items() if v.get("_kind") == "surface"), None)
    if curve is None:
        return None
    a = curve_values(cmp, curve, method)
    b = curve_values(base_cmp, curve, method)
    if not a or not b:
        return None
    d = [(x - y) ** 2 for x, y in zip(a[1], b[1]) if math.isfinite(x) and math.isfinite(y)]
    # stations dry in one run and wet in the other count as a full-depth miss: skip them,
    # but a run with no surface left at all is not comparable
    return math.sqrt(sum(d) / len(d)) if d else None


def classify(rec, scene, surface_dev=None, thresholds=THRESHOLDS):
    """(class, reason) of a run record (runner.execute) — 'failed' when it did not finish,
    'inaccurate' when a THRESHOLDS criterion is past its limit, else 'stable'."""
    if rec is None:
        return None, "not run"
    if not rec.get("ok"):
        status = rec.get("status", "?")
        reason = rec.get("reason") or status
        return "failed", f"{status}: {reason}" if status not in reason else reason
    d = rec.get("details") or {}
    why = []
    q = scene.discharge
    if rec["method"] == "mps":
        qo = d.get("q_out")
        err = d.get("final_density_error")
        if err is not None and err > thresholds["density_error"]:
            why.append(f"density error {err:.3g} > {thresholds['density_error']:g}")
    else:
        qo = d.get("discharge_out")
        wb = d.get("water_balance_error")
        if wb is not None and abs(wb) > thresholds["water_balance_rel"]:
            why.append(f"water balance off by {wb:.2g} of the throughflow")
    if q and qo is not None and math.isfinite(qo):
        rel = (qo - q) / q
        if abs(rel) > thresholds["discharge_rel"]:
            why.append(f"outflow {qo:.4g} m²/s = {100 * (1 + rel):.0f} % of q")
    if surface_dev is not None:
        lim = thresholds["surface_vs_baseline_spacings"] * rec["spacing_m"]
        if surface_dev > lim:
            why.append(f"surface {surface_dev * 1000:.1f} mm from the default run (> {lim * 1000:.1f} mm)")
    if why:
        return "inaccurate", "; ".join(why)
    return "stable", ""


def same_flow_rule(cls, reason, rec, base_rec, dev, scene):
    """A run whose flow is identical to the default run's (same steps, surface deviation
    exactly 0) takes the default run's class: the parameter changed nothing the flow sees
    (e.g. β when the EOS clips tension to zero: every particle below β n0 < n0 has p = 0
    anyway), only a diagnostic that depends on it (the interior density error) moved."""
    if not (dev == 0.0 and rec and base_rec and rec.get("ok") and rec.get("steps") == base_rec.get("steps")):
        return cls, reason
    bcls, breason = classify(base_rec, scene, 0.0)
    note = "the flow is identical to the default run's (same steps, same surface)"
    if cls != bcls:
        note += f"; only the density-error diagnostic moved ({reason})"
    return bcls, "; ".join(x for x in (breason, note) if x)


def short_reason(cls, reason):
    """A code for the map cell: η surface, q outflow, ρ density, V water balance, u>c0,
    Δx (moved more than Δl/2), wall, out (left the domain), NaN, storage, FATAL, crash, time."""
    r = (reason or "").lower()
    if cls == "stable":
        return ""
    for pattern, code in ((r"timeout|stopped after", "time"), (r"\bnan\b", "NaN"),
                          (r"faster than|speed of sound", "u>c0"), (r"moved more", "Δx"),
                          (r"through (a|the) wall|wall", "wall"), (r"domain", "out"),
                          (r"storage", "storage"), (r"fatal", "FATAL"),
                          (r"killed|crash|signal", "crash"), (r"outflow", "q"),
                          (r"density", "ρ"), (r"surface", "η"), (r"balance", "V")):
        if re.search(pattern, r):
            return code
    return cls[:4]


# --- running a map ----------------------------------------------------------------------

def map_folder(sets, variant=None):
    """stability/ for the default scheme; stability_<variant>/ (or stability_set-<hash>/)
    for a map with --set, so that a variant's map never overwrites the default's."""
    return variant_folder("stability", sets, variant)


def run_stability(scene, methods, jobs=1, end_time=None, threads=1, results=None,
                  only=None, timeout_s=900.0, log=print, ctx=None, dry_run=False, executor=None,
                  mps_sets=None, variant=None):
    results = Path(results or results_root()) / scene.name
    out = results / map_folder(mps_sets, variant)
    ctx = ctx or Context().snapshot(results.parent / ".bin")
    dflt = defaults(scene, mps_sets, ctx.wcmps)
    sweeps = [s for s in sweeps_for(scene, methods) if not only or s.name in only]
    specs, points = {}, []
    for sw in sweeps:
        for p in sw.points():
            sp = spec_for(scene, sw.method, p, dflt[sw.method], end_time, threads, timeout_s, mps_sets)
            specs.setdefault(sp.name, sp)
            bp = spec_for(scene, sw.method, baseline_params(p, dflt[sw.method]), dflt[sw.method],
                          end_time, threads, timeout_s, mps_sets)
            specs.setdefault(bp.name, bp)
            points.append((sw, p, sp.name, bp.name))
    if dry_run:
        for name, sp in sorted(specs.items()):
            print(name, sp.sets, "fixed inlet" if sp.case_text else "")
        return None
    t0 = time.time()
    names = sorted(specs)
    recs = run_many([(specs[n], results / "runs" / n) for n in names], ctx, jobs, False, log,
                    executor)
    by_name = dict(zip(names, recs))
    t_runs = time.time() - t0

    def do(name):
        rec = by_name[name]
        if not rec or not rec.get("ok"):
            return name, None
        win = scene.window_for(rec.get("target_end_s"))
        kw = {"mps": rec} if rec["method"] == "mps" else {"vof": rec}
        return name, compare(scene, ctx, out / "compare" / name, window=win[:2], plots=False,
                             log=log, **kw)

    with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        cmps = dict(ex.map(do, names))
    rows = []
    for sw, p, name, base in points:
        rec = by_name.get(name)
        dev = surface_deviation(cmps.get(name), cmps.get(base), sw.method) if name != base else (0.0 if rec and rec.get("ok") else None)
        cls, reason = classify(rec, scene, dev)
        d = (rec or {}).get("details") or {}
        if name != base:
            cls, reason = same_flow_rule(cls, reason, rec, by_name.get(base), dev, scene)
        rows.append({"sweep": sw.name, "method": sw.method, "run": name, "baseline": base,
                     **{f"param.{k}": v for k, v in p.items()},
                     "class": cls, "reason": reason, "status": (rec or {}).get("status"),
                     "wall_s": (rec or {}).get("wall_s"), "cpu_s": (rec or {}).get("cpu_s"),
                     "sim_time_s": (rec or {}).get("sim_time_s"),
                     "failure_time_s": (rec or {}).get("failure_time_s"),
                     "target_end_s": (rec or {}).get("target_end_s"),
                     "surface_dev_m": dev, "spacing_m": (rec or {}).get("spacing_m"),
                     "density_error": d.get("final_density_error"),
                     "dt_bound": d.get("dt_bound_last"), "max_courant": d.get("max_courant"),
                     "steps": (rec or {}).get("steps"),
                     "q_out": d.get("q_out", d.get("discharge_out")),
                     "reused": (rec or {}).get("reused")})
    meta = {"scene": scene.name, "methods": list(methods), "end_time": end_time,
            "threads": threads, "jobs": jobs, "executor": executor.name if executor else "local",
            "timeout_s": timeout_s, "defaults": dflt, "mps_sets": dict(mps_sets or {}),
            "thresholds": THRESHOLDS, "runs_wall_s": t_runs, "total_wall_s": time.time() - t0,
            "cost_serial_s": sum((r or {}).get("wall_s") or 0 for r in recs),
            "cost_cpu_s": sum((r or {}).get("cpu_s") or 0 for r in recs),
            "runs": len(names), "reused": sum(1 for r in recs if r and r.get("reused")),
            "wcmps": str(ctx.wcmps), "command": " ".join(sys.argv)}
    write_outputs(out, scene, sweeps, rows, meta)
    return rows, meta


def write_outputs(out, scene, sweeps, rows, meta):
    out.mkdir(parents=True, exist_ok=True)
    base = ["sweep", "method", "run", "baseline"]
    write_csv(out / "stability.csv", rows, base)
    pngs = []
    for method in ("mps", "vof"):
        sw = [s for s in sweeps if s.method == method]
        if sw:
            p = plot_map(out / f"map_{method}.png", scene.name, method, sw, rows)
            if p:
                pngs.append(p)
    ttf = plot_time_to_failure(out / "time_to_failure.png", scene.name, sweeps, rows)
    md = [f"# Stability map: {scene.name}", "",
          f"`{meta.get('command') or 'scripts/stability'}` — {meta['runs']} runs "
          f"({meta['reused']} reused), end time {meta['end_time'] or 'the case’s'} s each, "
          f"{meta['jobs']} side by side, {meta['threads']} thread(s)/rank(s) per run. "
          f"This invocation: {meta['total_wall_s']:.0f} s; the runs' own wall seconds sum to "
          f"{meta['cost_serial_s']:.0f} s (the serial cost of the whole map; "
          f"{meta.get('cost_cpu_s', 0):.0f} CPU seconds).", "",
          "## Classes", "",
          "- **failed**: the run did not finish (NaN, a particle faster than c₀ or through a wall, "
          "storage exhausted, crash, FOAM FATAL, no `End`, or past the wall-clock limit of "
          f"{meta['timeout_s']:g} s).",
          "- **inaccurate**: it finished, but " + "; ".join([
              f"the time-mean free surface is more than {THRESHOLDS['surface_vs_baseline_spacings']:g} "
              "spacing (RMSE) from the default-parameter run at the same resolution (η)",
              f"the outflow over the last quarter of the run is off q by more than "
              f"{100 * THRESHOLDS['discharge_rel']:.0f} % (q)",
              f"the MPS density error |n/n⁰ − 1| at the end is above {THRESHOLDS['density_error']:g} (ρ)",
              f"the VOF water balance is off by more than {THRESHOLDS['water_balance_rel']:g} of the throughflow (V)"]) + ".",
          "- **stable**: neither.", "",
          "Defaults (the case files): MPS " + ", ".join(f"{k} = {v}" for k, v in meta["defaults"]["mps"].items())
          + "; VOF " + ", ".join(f"{k} = {v}" for k, v in meta["defaults"]["vof"].items()) + ".", ""]
    for p in pngs:
        md += [f"![{p.stem}]({p.name})", ""]
    if ttf:
        md += [f"![time to failure]({ttf.name})", "",
               "Simulated time at which each failed run stopped (the end time for a run that "
               "finished).", ""]
    for sw in sweeps:
        sel = [r for r in rows if r["sweep"] == sw.name]
        body = []
        for r in sel:
            body.append([f"{r.get('param.' + sw.x[0])}"] + ([f"{r.get('param.' + sw.y[0])}"] if sw.y else []) +
                        [r["class"] or "", fmt(r.get("failure_time_s")), fmt(r.get("wall_s")),
                         r.get("steps") or "",
                         (r.get("dt_bound") or "") if sw.method == "mps" else fmt(r.get("max_courant")),
                         fmt(r.get("surface_dev_m"))] +
                        ([fmt(r.get("density_error"))] if sw.method == "mps" else []) +
                        [fmt(r.get("q_out")), (r.get("reason") or "").replace("|", "/")[:200]])
        head = [sw.x[0]] + ([sw.y[0]] if sw.y else []) + [
            "class", "failed at [s]", "wall [s]", "steps",
            "Δt bound (last)" if sw.method == "mps" else "max Co reached", "surface dev. [m]"] + \
            (["density err."] if sw.method == "mps" else []) + ["q_out", "reason"]
        md += [f"## {sw.name}", "", markdown_table(head, body), ""]
    write_text(out / "stability.md", "\n".join(md))
    write_json(out / "stability.json", meta)


def _label(method, p):
    t = MPS_PARAMS if method == "mps" else VOF_PARAMS
    return t.get(p, (p,))[0]


def plot_map(path, scene_name, method, sweeps, rows):
    plt = pyplot()
    from matplotlib.patches import Patch, Rectangle
    n = len(sweeps)
    fig, axes = plt.subplots(1, n, figsize=(4.4 * n, 3.8), squeeze=False)
    for ax, sw in zip(axes.flat, sweeps):
        xs = sw.x[1]
        ys = sw.y[1] if sw.y else [None]
        for j, yv in enumerate(ys):
            for i, xv in enumerate(xs):
                r = next((r for r in rows if r["sweep"] == sw.name and r.get("param." + sw.x[0]) == xv
                          and (yv is None or r.get("param." + sw.y[0]) == yv)), None)
                cls = r["class"] if r else None
                ax.add_patch(Rectangle((i - 0.5, j - 0.5), 1, 1, facecolor=CLASS_COLOUR[cls],
                                       edgecolor="white", linewidth=2))
                if r:
                    txt = short_reason(cls, r["reason"])
                    if cls == "failed" and r.get("failure_time_s") is not None:
                        txt += f"\n{r['failure_time_s']:.2g} s"
                    ax.text(i, j, txt, ha="center", va="center", fontsize=7)
        ax.set_xlim(-0.5, len(xs) - 0.5)
        ax.set_ylim(-0.5, len(ys) - 0.5)
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([_num(v) for v in xs], fontsize=8)
        ax.set_xlabel(_label(method, sw.x[0]))
        if sw.y:
            ax.set_yticks(range(len(ys)))
            ax.set_yticklabels([_num(v) for v in ys], fontsize=8)
            ax.set_ylabel(_label(method, sw.y[0]))
        else:
            ax.set_yticks([])
        fixed = ", ".join(f"{k} {v}" for k, v in (sw.fixed or {}).items())
        ax.set_title(sw.name + (f" ({fixed})" if fixed else ""), fontsize=9)
    handles = [Patch(color=CLASS_COLOUR[c], label=c) for c in CLASSES]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8)
    fig.suptitle(f"{scene_name}: {'WC-MPS' if method == 'mps' else 'interFoam (VOF)'} stability map "
                 "(codes: η surface, q outflow, ρ density, V water balance, u>c0, wall, NaN, time)",
                 fontsize=9)
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_time_to_failure(path, scene_name, sweeps, rows):
    failed = [r for r in rows if r["class"] == "failed" and r.get("failure_time_s") is not None]
    if not failed:
        return None
    plt = pyplot()
    sws = [s for s in sweeps if any(r["sweep"] == s.name for r in failed)]
    fig, axes = plt.subplots(1, len(sws), figsize=(4.4 * len(sws), 3.6), squeeze=False)
    for ax, sw in zip(axes.flat, sws):
        ys = sw.y[1] if sw.y else [None]
        for yv in ys:
            pts = []
            for xv in sw.x[1]:
                r = next((r for r in rows if r["sweep"] == sw.name and r.get("param." + sw.x[0]) == xv
                          and (yv is None or r.get("param." + sw.y[0]) == yv)), None)
                if r is None:
                    continue
                t = r.get("failure_time_s") if r["class"] == "failed" else r.get("target_end_s")
                if t is not None:
                    pts.append((sw.x[1].index(xv), t, r["class"] == "failed"))
            if not pts:
                continue
            line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], "-",
                            label=f"{sw.y[0]} = {_num(yv)}" if sw.y else None)
            ax.plot([p[0] for p in pts if p[2]], [p[1] for p in pts if p[2]], "x",
                    color=line.get_color(), markersize=8)
        ax.set_xticks(range(len(sw.x[1])))
        ax.set_xticklabels([_num(v) for v in sw.x[1]], fontsize=8)
        ax.set_xlabel(_label(sw.method, sw.x[0]))
        ax.set_ylabel("simulated time reached [s] (x: failed)")
        ax.set_title(sw.name, fontsize=9)
        ax.grid(True, alpha=0.3)
        if sw.y:
            ax.legend(fontsize=7)
    fig.suptitle(f"{scene_name}: time to failure", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/stability", description=(
        "Stability map of a scene: parameter sweeps of each method, every run classified "
        "stable / inaccurate / failed with the reason; writes results/<scene>/stability/."))
    ap.add_argument("scene")
    ap.add_argument("--methods", default="mps,vof")
    ap.add_argument("--np", type=int, default=1, help="threads / ranks per run (default 1)")
    ap.add_argument("--end-time", type=float, help="simulated end time of every run (default: the case's)")
    ap.add_argument("--sweeps", help="comma-separated sweep names (default all): "
                    "mps_C_ratio, mps_C_level, mps_beta, mps_inlet, vof_maxCo_mesh, vof_maxCo_nAlpha, "
                    "vof_maxCo_uncapped")
    ap.add_argument("--timeout", type=float, default=900.0, help="wall-clock limit per run [s] (default 900)")
    ap.add_argument("--dry-run", action="store_true", help="list the runs and stop")
    add_study_arguments(
        ap, set_help="case override for every MPS run (wcmps --set; TOML value); the map "
        "goes to results/<scene>/stability_<variant>/",
        variant_help="name of a --set map's folder (default set-<hash>)")
    executors.add_arguments(ap)
    a = ap.parse_args(argv)
    executor = executors.from_args(a, ap)
    mps_sets = sets_from_args(a, ap)
    scene = load_scene(a.scene)
    methods = [m for m in a.methods.split(",") if m]
    if "vof" in methods and not (scene.has_foam() and have_openfoam()):
        print("stability: no foam case or no interFoam: MPS only", file=sys.stderr)
        methods = [m for m in methods if m != "vof"]
    only = set(a.sweeps.split(",")) if a.sweeps else None
    log = console_log("stability")
    res, code = executors.run_guarded(
        "stability", lambda: run_stability(scene, methods, a.jobs or 1, a.end_time, a.np, a.results, only,
                                           a.timeout, log, dry_run=a.dry_run, executor=executor,
                                           mps_sets=mps_sets, variant=a.variant))
    if code is not None:
        return code
    if res is None:
        return 0
    rows, meta = res
    out = Path(a.results or results_root()) / scene.name / map_folder(mps_sets, a.variant)
    counts = {c: sum(1 for r in rows if r["class"] == c) for c in CLASSES}
    log(f"{meta['runs']} runs, {meta['total_wall_s']:.0f} s ({meta['cost_serial_s']:.0f} s of runs); "
        + ", ".join(f"{v} {k}" for k, v in counts.items()) + f"; map: {out / 'stability.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
