"""The paper's claims, measured: scripts/claims regenerates results/claims.md.

1. The buffer-zone inlet has much smaller pressure oscillation near the inlet than the
   fixed-particle inlet (std of the probe pressure 0.2 m and 0.5 m downstream of the inlet,
   both variants, same scene and resolution).
2. The log-law wall function brings the crest velocity profile closer to the reference
   (RMSE with and without: --set turbulence.wall_law=false).
3. WC-MPS predicts the free surface, the velocity profile and the bed pressure at least as
   well as VOF (both against the references, at matched resolution and at matched cost),
   from the runs.csv of the studies that exist (scripts/study <scene>).

The runs it needs beyond the studies are made (or reused) under results/<scene>/runs/.
With --set KEY=VALUE (e.g. --set 'mps.scheme="paper"' --variant paper) every MPS run takes
the overrides (run folders mps_<level>..._s<hash>), claim 3 reads the studies made with the
same --set and --variant (results/<scene>/study_<variant>/runs.csv), and the claims go to
results/claims_<variant>.md: the paper's scheme and the default side by side.
"""
import argparse
import csv
import math
import statistics
import sys
import time
from pathlib import Path

from .common import (ROOT, add_study_arguments, console_log, fmt, have_openfoam, read_json, results_root,
                     sets_from_args, sets_tag, variant_folder, write_json, write_text)
from .comparison import compare, curve_values
from .report import METHOD_LABEL, markdown_table, pyplot, read_csv
from . import executors
from .runner import Context, run_many
from .scenes import WES_C_BAND, fixed_inlet_case, level_order, load_scene
from .spec import RunSpec
from .study import tables_folder

MUCH_SMALLER = 0.5     # claim 1: "much smaller" = buffer std below half the fixed one
EQUAL_Q = 0.2          # claim 1: both variants carry q within 20 %
SAME = 0.05            # claims 2-3: errors within 5 % count as equal


# --- verdict logic (tested in tests/study/test_study.py) --------------------------------

def inlet_verdict(std_buffer, std_fixed, q_buffer, q_fixed, q, fixed_status=None):
    """Claim 1 from the probe-pressure std of both variants and their outflows."""
    if std_fixed is None or not std_fixed:
        return "mixed", (f"the fixed-particle inlet did not run to the end ({fixed_status}); "
                         "the buffer zone did — better in the stronger sense, but there is no "
                         "oscillation to compare")
    ratios = {k: std_buffer[k] / std_fixed[k] for k in std_buffer if k in std_fixed and std_fixed[k]}
    smaller = all(r < MUCH_SMALLER for r in ratios.values())
    larger = all(r >= 1.0 for r in ratios.values())
    rtxt = ", ".join(f"{k}: buffer/fixed = {r:.2f}" for k, r in ratios.items())
    equal_q = (q_fixed is not None and q_buffer is not None and
               abs(q_fixed - q) <= EQUAL_Q * q and abs(q_buffer - q) <= EQUAL_Q * q)
    if not equal_q:
        frac = f"{100 * q_fixed / q:.0f} %" if q_fixed is not None else "?"
        return "mixed", (f"not at equal discharge: the fixed inlet carries {frac} of q (the "
                         f"buffer {100 * q_buffer / q:.0f} %), so the fixed-inlet channel is "
                         f"nearly still and its pressure quiet; {rtxt}. The buffer zone is the "
                         "better inlet in the stronger sense that only it carries the flow")
    if smaller:
        return "confirmed", f"{rtxt} (< {MUCH_SMALLER}) at equal discharge"
    if larger:
        return "not confirmed", f"{rtxt}: the buffer's oscillation is not smaller"
    return "not confirmed" if not any(r < 1 for r in ratios.values()) else "mixed", \
        f"{rtxt}: smaller, but not by a factor {1 / MUCH_SMALLER:g} at every probe"


def closer_verdict(with_law, without_law):
    """Claim 2: the wall law brings the profile closer (by more than SAME)."""
    if with_law is None or without_law is None:
        return None
    if with_law < (1 - SAME) * without_law:
        return "confirmed"
    if with_law > (1 + SAME) * without_law:
        return "not confirmed"
    return "mixed"


def better_verdict(mps, vof):
    """Claim 3: MPS at least as good as VOF (within SAME)."""
    if mps is None or vof is None or not (math.isfinite(mps) and math.isfinite(vof)):
        return None
    return "confirmed" if mps <= (1 + SAME) * vof else "not confirmed"


def combine(verdicts):
    v = [x for x in verdicts if x and x != "not tested"]
    if not v:
        return "not tested"
    if all(x == "confirmed" for x in v):
        return "confirmed"
    if all(x == "not confirmed" for x in v):
        return "not confirmed"
    return "mixed"


# --- helpers ----------------------------------------------------------------------------

def probe_series(rec, probe):
    path = Path(rec["output"]) / "probes.csv"
    t, p = [], []
    try:
        with open(path) as f:
            r = csv.DictReader(f)
            for row in r:
                v = row.get(f"{probe}.p")
                if v not in (None, ""):
                    t.append(float(row["time"]))
                    p.append(float(v))
    except OSError:
        pass
    return t, p


def window_stats(t, p, w0, w1):
    sel = [v for a, v in zip(t, p) if w0 <= a <= w1 and math.isfinite(v)]
    if len(sel) < 3:
        return None
    return {"mean": statistics.fmean(sel), "std": statistics.pstdev(sel), "n": len(sel)}


def interp_loglog(x, xs, ys):
    """ys(x) along a polyline in log-log, only inside [min xs, max xs]."""
    pts = sorted((a, b) for a, b in zip(xs, ys) if a and b and a > 0 and b > 0)
    if len(pts) < 2 or not (pts[0][0] <= x <= pts[-1][0]):
        return None
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x0 <= x <= x1:
            if x1 == x0:
                return y0
            f = (math.log(x) - math.log(x0)) / (math.log(x1) - math.log(x0))
            return math.exp(math.log(y0) + f * (math.log(y1) - math.log(y0)))
    return None


# --- claim 1 ----------------------------------------------------------------------------

INLET_PAIRS = {
    # id: buffer scene, level, probes near the inlet, fixed variant (None: the buffer case with
    # its [inlet] switched to fixed particles, everything else equal; or a scene of its own)
    "channel": ("channel", "medium", ("inlet020", "inlet050"), None),
    "channel_fixed": ("channel", "medium", ("inlet020", "inlet050"), "channel_fixed"),
    "ogee60_H100": ("ogee60_H100", "coarse", ("inlet020", "inlet050"), None),
    "ogee60_H100_medium": ("ogee60_H100", "medium", ("inlet020", "inlet050"), None),
    "ogee45_H100": ("ogee45_H100", "coarse", ("inlet010", "inlet020"), None),
}


def mps_spec(scene, level, sets=None, name=None, extra=None, **kw):
    """An MPS run with the variant's overrides (sets) and the claim's own (extra); the
    variant's overrides name the folder (<name or mps_<level>>_s<hash>)."""
    spec = RunSpec(scene, "mps", level, name=name, sets=dict(sets or {}, **(extra or {})), **kw)
    if sets:
        spec.name += "_" + sets_tag(sets)
    return spec


def claim_inlet(ctx, results, jobs, threads, log, ids, executor=None, sets=None, plot_suffix=""):
    out = []
    items = []
    for pid in ids:
        name, level, probes, fixed = INLET_PAIRS[pid]
        scene = load_scene(name)
        buf = mps_spec(scene, level, sets, threads=threads)
        if fixed is None:
            fix = mps_spec(scene, level, sets, name=f"mps_{level}_inletfixed",
                           case_text=fixed_inlet_case(scene), threads=threads)
            fdir = results / name / "runs" / fix.name
        else:
            fix = mps_spec(load_scene(fixed), level, sets, threads=threads)
            fdir = results / fixed / "runs" / fix.name
        items += [(buf, results / name / "runs" / buf.name), (fix, fdir)]
    recs = run_many(items, ctx, jobs, log=log, executor=executor)
    for i, pid in enumerate(ids):
        name, level, probes, fixed = INLET_PAIRS[pid]
        scene = load_scene(name)
        rb, rf = recs[2 * i], recs[2 * i + 1]
        w0, w1, _ = scene.window_for(None)
        stats = {"buffer": {}, "fixed": {}}
        series = {}
        for label, rec in (("buffer", rb), ("fixed", rf)):
            if not rec or not rec.get("output"):
                continue
            for pr in probes:
                t, p = probe_series(rec, pr)
                series[(label, pr)] = (t, p)
                s = window_stats(t, p, w0, w1) if rec.get("ok") else None
                if s:
                    stats[label][pr] = s
        q = scene.discharge
        qb = (rb.get("details") or {}).get("q_out") if rb and rb.get("ok") else None
        qf = (rf.get("details") or {}).get("q_out") if rf and rf.get("ok") else None
        sb = {k: v["std"] for k, v in stats["buffer"].items()}
        sf = {k: v["std"] for k, v in stats["fixed"].items()} or None
        if not sb:
            verdict, why = "not tested", (f"the buffer-inlet run failed ({rb.get('status')}: "
                                          f"{rb.get('reason')}, at t = {fmt(rb.get('failure_time_s'))} s)")
        else:
            verdict, why = inlet_verdict(sb, sf, qb, qf, q,
                                         fixed_status=(f"{rf.get('status')}: {rf.get('reason')}, at t = "
                                                       f"{fmt(rf.get('failure_time_s'))} s") if rf else None)
        png = plot_inlet(results / f"claims_inlet_{pid}{plot_suffix}.png", pid, series, probes, (w0, w1))
        what = ("the same case with fixed inlet particles (eq. 24), outlet unchanged" if fixed is None
                else f"mpsCases/{fixed}.toml (fixed inlet particles and the depth-controlled outlet)")
        out.append({"id": pid, "scene": name, "level": level, "spacing": scene.spacing_at(level),
                    "window": (w0, w1), "probes": probes, "stats": stats, "q": q, "q_buffer": qb,
                    "q_fixed": qf, "buffer": rb, "fixed": rf, "verdict": verdict, "why": why,
                    "plot": png, "fixed_what": what})
    return out


def plot_inlet(path, name, series, probes, window):
    if not series:
        return None
    plt = pyplot()
    fig, axes = plt.subplots(1, len(probes), figsize=(5.5 * len(probes), 3.6), squeeze=False)
    for ax, pr in zip(axes.flat, probes):
        for label, colour in (("buffer", "tab:blue"), ("fixed", "tab:red")):
            t, p = series.get((label, pr), ([], []))
            if t:
                ax.plot(t, p, color=colour, lw=0.7, label=f"{label} inlet")
        ax.axvspan(*window, color="0.9", zorder=0, label="averaging window")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("p [Pa]")
        ax.set_title(f"{name}: probe {pr}", fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


# --- claim 2 ----------------------------------------------------------------------------

def near_wall_rmse(cmp_rec, curve, fraction=0.25):
    """RMSE of MPS against VOF over the lowest `fraction` of the wet profile points."""
    a = curve_values(cmp_rec, curve, "mps")
    b = curve_values(cmp_rec, curve, "vof")
    if not a or not b:
        return None
    pts = [(y, m, v) for y, m, v in zip(a[0], a[1], b[1]) if math.isfinite(m) and math.isfinite(v)]
    if not pts:
        return None
    pts.sort()
    k = max(2, int(math.ceil(fraction * len(pts))))
    sel = pts[:k]
    return math.sqrt(sum((m - v) ** 2 for _, m, v in sel) / len(sel))


def claim_wall_law(ctx, results, jobs, threads, log, scene_name, levels, reference, executor=None,
                   sets=None):
    scene = load_scene(scene_name)
    items = []
    for lvl in level_order(levels):
        on = mps_spec(scene, lvl, sets, threads=threads)
        off = mps_spec(scene, lvl, sets, name=f"mps_{lvl}_nowalllaw",
                       extra={"turbulence.wall_law": "false"}, threads=threads)
        items += [(on, results / scene_name / "runs" / on.name), (off, results / scene_name / "runs" / off.name)]
    if reference is None:
        ref = RunSpec(scene, "vof", "medium", threads=threads)
        items.append((ref, results / scene_name / "runs" / ref.name))
    recs = run_many(items, ctx, jobs, log=log, executor=executor)
    if reference is None:
        reference = recs[-1]
        recs = recs[:-1]
    rows = []
    if not reference or not reference.get("ok"):
        return {"scene": scene_name, "verdict": "not tested", "rows": [],
                "why": f"the reference VOF run failed: {reference and reference.get('reason')}",
                "reference": reference}
    curve = "crest_speed_norm"
    for lvl, (on, off) in zip(level_order(levels), zip(recs[0::2], recs[1::2])):
        row = {"level": lvl, "spacing": scene.spacing_at(lvl)}
        for label, rec in (("with", on), ("without", off)):
            if not rec or not rec.get("ok"):
                row[label] = None
                row[f"{label}_status"] = f"{rec.get('status')}: {rec.get('reason')}" if rec else "missing"
                continue
            win = scene.window_for(rec.get("target_end_s"))[:2]
            c = compare(scene, ctx, results / scene_name / "compare" / f"{rec['name']}_vs_{reference['name']}",
                        mps=rec, vof=reference, window=win, plots=True, log=log)
            m = (c.get("curves", {}).get(curve, {}).get("mps_vs_vof") or {}) if c.get("ok") else {}
            row[label] = m.get("rmse")
            row[f"{label}_near"] = near_wall_rmse(c, curve) if c.get("ok") else None
            row[f"{label}_plot"] = str(Path(c["out"]) / "plots" / f"{curve}_profile.png") if c.get("ok") else None
        row["verdict"] = closer_verdict(row.get("with"), row.get("without"))
        row["verdict_near"] = closer_verdict(row.get("with_near"), row.get("without_near"))
        rows.append(row)
    v = [x for r in rows for x in (r["verdict"], r["verdict_near"]) if x]
    overall = ("not tested" if not v else "confirmed" if all(x == "confirmed" for x in v)
               else "not confirmed" if "confirmed" not in v else "mixed")
    return {"scene": scene_name, "rows": rows, "verdict": overall, "reference": reference, "curve": curve,
            "why": ("no level and no part of the profile is closer with the wall law by more than 5 %"
                    if overall == "not confirmed" else "")}


# --- claim 3 ----------------------------------------------------------------------------

QUANTITIES = (("surface", "free surface"), ("profile", "velocity profile"), ("bed_pressure", "bed pressure"))


def claim_accuracy(results, scenes, sets=None, variant=None):
    out = []
    for name in scenes:
        tables = tables_folder(results, name, sets, variant)
        path = tables / "runs.csv"
        if not path.is_file():
            continue
        rows = [r for r in read_csv(path) if r.get("status") == "ok"]
        info = (read_json(tables / "study.json") or {}).get("curve_info", {})
        for kind, label in QUANTITIES:
            curves = [c for c, i in info.items() if i.get("kind") == kind and
                      (kind != "profile" or c.endswith("_speed_norm"))]
            for curve in curves:
                col = f"ref.{curve}.rmse"
                mps = {r["level"]: r for r in rows if r["method"] == "mps" and r.get(col) is not None}
                vof = {r["level"]: r for r in rows if r["method"] == "vof" and r.get(col) is not None}
                item = {"scene": name, "quantity": label, "curve": curve,
                        "reference": info[curve].get("reference"), "res": [], "cost": []}
                if not mps or not vof:
                    item["verdict"] = "not tested"
                    item["why"] = ("no reference for this curve here (scored only method against "
                                   "method in the study report)" if not info[curve].get("reference")
                                   else "one of the methods has no scored run")
                    o = f"other.{curve}.rmse"
                    item["agreement"] = [(r["method"], r["level"], r.get(o)) for r in rows if r.get(o) is not None]
                    out.append(item)
                    continue
                for lvl in level_order(set(mps) & set(vof)):
                    item["res"].append((lvl, mps[lvl][col], vof[lvl][col], better_verdict(mps[lvl][col], vof[lvl][col])))
                vw = [vof[l]["wall_s"] for l in vof]
                ve = [vof[l][col] for l in vof]
                for lvl, r in mps.items():
                    e_vof = interp_loglog(r["wall_s"], vw, ve)
                    if e_vof is not None:
                        item["cost"].append((lvl, r["wall_s"], r[col], e_vof, better_verdict(r[col], e_vof)))
                vc = [vof[l]["cpu_s"] for l in vof]
                item["cost_cpu"] = []
                for lvl, r in mps.items():
                    e_vof = interp_loglog(r["cpu_s"], vc, ve)
                    if e_vof is not None:
                        item["cost_cpu"].append((lvl, r["cpu_s"], r[col], e_vof, better_verdict(r[col], e_vof)))
                item["verdict_res"] = combine([x[3] for x in item["res"]])
                item["verdict_cost"] = combine([x[4] for x in item["cost"]] + [x[4] for x in item["cost_cpu"]])
                item["verdict"] = combine([item["verdict_res"], item["verdict_cost"]])
                out.append(item)
        hyd = [r for r in rows if r.get("hyd.discharge_coefficient") is not None or r.get("hyd.upstream_depth_m") is not None]
        if hyd:
            out.append({"scene": name, "quantity": "hydraulics", "rows": hyd})
    return out


# --- the report -------------------------------------------------------------------------

STAND_INS = [
    "**Free surface of the ogees**: the USACE Hydraulic Design Criteria upper nappe of the "
    "WES crest at H/H_d = 1 (`compare/lines/refs/wes_upper_nappe_Hd1.csv`, normalised by "
    "H_d) — a standard design profile, not the paper's lab data (Kim & Park 2005; Chatila & "
    "Tabbara 2004 are not available here). Only H/H_d = 1 is scored against it.",
    "**Velocity profile**: no measured profile is available; claim 2 uses the finest "
    "interFoam run (k-ω SST with wall functions) as the stand-in reference, which tests "
    "agreement with VOF, not with the experiment.",
    "**Bed pressure of the ogees**: the stand-in 'p ≈ 0 on the crest at the design head' "
    "(the WES crest is the lower nappe of a ventilated sharp-crested weir at H_d; USACE HDC "
    "111-16 gives |p| < 0.1 ρ g H_d there) over x/H_d = 0 … 1.",
    "**Curved bed**: the bed is the project's stand-in hump with the paper's dimensions "
    "(`docs/method.md` §5), scored only on the paper's measured upstream depths 0.447 m (q = 0.1115) "
    "and 0.378 m (q = 0.0375) over the approach reach.",
    f"**Ogee head–discharge**: q = C H^1.5 with C ≈ {WES_C_BAND[0]:.2f}–{WES_C_BAND[1]:.2f} at H/H_d = 1 (USACE/USBR); "
    "the energy head H_e is read at the upstream gauge.",
]


def write_claims(path, c1, c2, c3, meta):
    """claims.md at path, and beside it (.json) its meta: the date and solver that
    scripts/validation stamps the page's copy with."""
    write_json(Path(path).with_suffix(".json"), {"meta": meta})
    md = ["# The paper's claims, measured", "",
          f"Regenerated {meta['date']} by `{meta['command']}` from the runs "
          f"under `{meta['results']}` (solver `{Path(meta['wcmps']).name}`).", "",
          (f"WC-MPS overrides on every run: {', '.join(f'`{k}={v}`' for k, v in meta['sets'].items())} "
           f"(variant `{meta['variant']}`)." if meta.get("sets") else
           "WC-MPS: the case files as they are (the project's default scheme; "
           "`--set 'mps.scheme=\"paper\"' --variant paper` gives the paper's)."), "",
          "## What the references are", ""] + [f"- {s}" for s in STAND_INS] + [""]

    md += ["## 1. The buffer-zone inlet oscillates much less than the fixed-particle inlet", "",
           "Standard deviation of the kernel-interpolated probe pressure 0.2 m and 0.5 m "
           "downstream of the inlet over the averaging window, the same scene and resolution "
           "with the buffer zone (the paper's improved inlet) and with fixed inlet particles "
           "(the original variant, eq. 24, same depth and mean velocity). `mpsCases/README.md` "
           "records that the fixed inlet built as the paper describes it does not carry the "
           "flow in this code: held back until a new particle has room it stalls at about a "
           "tenth of q, and placed earlier it blows up. The numbers below say what it did here.", ""]
    for r in c1:
        body = []
        for label in ("buffer", "fixed"):
            rec = r[label]
            for pr in r["probes"]:
                s = r["stats"][label].get(pr)
                qv = r[f"q_{label}"]
                body.append([label, pr, fmt(s["mean"]) if s else "", fmt(s["std"]) if s else "",
                             fmt(qv) if qv is not None else "", f"{100 * qv / r['q']:.0f} %" if qv is not None else "",
                             f"{rec.get('status')}" + (f": {rec.get('reason')}" if rec.get("reason") else "") if rec else "missing"])
        scene = load_scene(r["scene"])
        dist = ", ".join(f"{pr} {scene.probes[pr][0] - scene.inlet['x']:.2f} m" for pr in r["probes"]
                         if pr in scene.probes)
        md += [f"### {r['id']}: buffer zone against {r['fixed_what']} ({r['level']}, Δl = {r['spacing']:g} m, window {r['window'][0]:g}–{r['window'][1]:g} s; "
               f"probes downstream of the inlet: {dist})", "",
               markdown_table(["inlet", "probe", "mean p [Pa]", "std p [Pa]", "q_out [m²/s]", "of q", "run"], body), "",
               f"**Verdict: {r['verdict']}** — {r['why']}.", ""]
        if r.get("plot"):
            md += [f"![inlet pressure {r['scene']}]({Path(r['plot']).name})", ""]
    v1 = combine([r["verdict"] for r in c1])
    md += [f"**Claim 1 overall: {v1}.**", ""]

    md += ["## 2. The log-law wall function brings the crest velocity profile closer to the reference", ""]
    if c2:
        ref = c2.get("reference") or {}
        md += [f"Scene {c2['scene']}; profile `{c2.get('curve')}` (|u| / max |u| at the crest, paper Fig. 11). "
               f"Reference: the interFoam run `{ref.get('name')}` (h = {fmt(ref.get('spacing_m'))} m) — a "
               "stand-in, see above. RMSE over the whole wet profile and over its lowest quarter "
               "(where the wall law acts). Equal within 5 % counts as no change (mixed).", ""]
        body = [[r["level"], fmt(r["spacing"]), fmt(r.get("with")), fmt(r.get("without")), r.get("verdict") or "",
                 fmt(r.get("with_near")), fmt(r.get("without_near")), r.get("verdict_near") or ""]
                for r in c2.get("rows", [])]
        md += [markdown_table(["level", "Δl [m]", "RMSE with", "RMSE without", "verdict",
                               "near-wall RMSE with", "without", "verdict"], body), ""]
        for r in c2.get("rows", []):
            for lab in ("with", "without"):
                if r.get(f"{lab}_status"):
                    md.append(f"- {r['level']} {lab} the wall law: {r[f'{lab}_status']}")
        md += ["", f"**Claim 2 overall: {c2['verdict']}**" + (f" — {c2['why']}" if c2.get("why") else "") + ".", ""]
        pics = [r.get("with_plot") for r in c2.get("rows", []) if r.get("with_plot")]
        pics += [r.get("without_plot") for r in c2.get("rows", []) if r.get("without_plot")]
        for p in pics:
            md.append(f"![profile]({Path(p).relative_to(Path(path).parent)})")
        md.append("")

    md += ["## 3. WC-MPS predicts the free surface, velocity profile and bed pressure at least as well as VOF", "",
           "From each study's `runs.csv` (`scripts/study <scene>`): the RMSE of each method "
           "against the reference, at matched resolution (Δl = h, the same level) and at "
           "matched cost (each MPS run against the VOF error interpolated, log-log, at the same "
           "wall seconds and at the same CPU seconds, where the VOF runs span it). 'At least as well' = MPS RMSE ≤ 1.05 × VOF RMSE.", ""]
    verdicts3 = []
    for it in c3:
        if it["quantity"] == "hydraulics":
            body = []
            for r in it["rows"]:
                body.append([METHOD_LABEL[r["method"]], r["level"], fmt(r.get("hyd.head_m"), 4),
                             fmt(r.get("hyd.discharge_coefficient"), 4), fmt(r.get("hyd.upstream_depth_m"), 4),
                             fmt(r.get("hyd.upstream_depth_error_m"), 3)])
            md += [f"### {it['scene']}: hydraulic checks", "",
                   markdown_table(["method", "level", "head over crest [m]", "C = q/H_e^1.5",
                                   "upstream depth [m]", "depth error [m]"], body), ""]
            continue
        md += [f"### {it['scene']}: {it['quantity']} (`{it['curve']}`)", ""]
        if it["verdict"] == "not tested":
            md += [f"Not tested: {it['why']}."]
            if it.get("agreement"):
                md += ["Method-against-method RMSE (against the other method's finest run): " +
                       ", ".join(f"{m} {l} {fmt(e)}" for m, l, e in it["agreement"]) + "."]
            md.append("")
            continue
        verdicts3.append(it["verdict"])
        md += [f"Reference: {it['reference']}.", "",
               markdown_table(["level", "MPS RMSE", "VOF RMSE", "verdict"],
                              [[l, fmt(a), fmt(b), v or ""] for l, a, b, v in it["res"]]), ""]
        if it["cost"] or it.get("cost_cpu"):
            md += [markdown_table(["MPS level", "cost", "MPS RMSE", "VOF RMSE at that cost", "verdict"],
                                  [[l, f"{fmt(w)} s wall", fmt(a), fmt(b), v or ""] for l, w, a, b, v in it["cost"]] +
                                  [[l, f"{fmt(w)} s CPU", fmt(a), fmt(b), v or ""] for l, w, a, b, v in it.get("cost_cpu", [])]), ""]
        else:
            md += ["No matched-cost pair: the MPS runs' costs lie outside the VOF runs' range.", ""]
        md += [f"Matched resolution: {it['verdict_res']}; matched cost: {it.get('verdict_cost', 'not tested')}; "
               f"**verdict: {it['verdict']}**.", ""]
    md += [f"**Claim 3 overall: {combine(verdicts3)}**"
           + (" (only the quantities with a reference here)." if verdicts3 else
              ": no study with both methods and a reference was found (run scripts/study first)."), ""]
    if not c3:
        md += ["No `results/<scene>/runs.csv` found: run `scripts/study ogee45_H100` first.", ""]
    write_text(path, "\n".join(md))


def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/claims", description=(
        "Regenerate results/claims.md: the paper's claims with measured numbers and verdicts."))
    ap.add_argument("--inlet-pairs", default=",".join(INLET_PAIRS),
                    help="claim 1 pairs (default " + ",".join(INLET_PAIRS) + ")")
    ap.add_argument("--wall-law-scene", default="ogee45_H100")
    ap.add_argument("--wall-law-levels", default="coarse,medium")
    ap.add_argument("--study-scenes", help="claim 3 scenes (default: every results/<scene>/runs.csv)")
    ap.add_argument("--claims", default="1,2,3", help="which claims (default 1,2,3)")
    ap.add_argument("--np", type=int, default=1)
    add_study_arguments(
        ap, set_help="case override for every MPS run (wcmps --set; TOML value); claim 3 reads "
        "the studies made with the same --set/--variant; writes results/claims_<variant>.md",
        variant_help="name of a --set variant (default set-<hash>)")
    executors.add_arguments(ap)
    a = ap.parse_args(argv)
    executor = executors.from_args(a, ap)
    sets = sets_from_args(a, ap)
    suffix = variant_folder("", sets, a.variant)  # "" for the default, "_<variant>" for a --set
    jobs = a.jobs or 1
    results = Path(a.results or results_root())
    results.mkdir(parents=True, exist_ok=True)
    ctx = Context().snapshot(results / ".bin")
    log = console_log("claims")
    which = set(a.claims.split(","))

    def claims():
        c1 = claim_inlet(ctx, results, jobs, a.np, log, a.inlet_pairs.split(","),
                         executor, sets, suffix) if "1" in which else []
        c2 = None
        if "2" in which:
            scene = a.wall_law_scene
            ref = None
            study = read_json(tables_folder(results, scene, sets, a.variant) / "study.json") or {}
            fin = (study.get("finest") or {}).get("vof")
            if fin:
                ref = read_json(results / scene / "runs" / fin / "run.json")
            if ref is None and not have_openfoam():
                c2 = {"scene": scene, "verdict": "not tested", "rows": [], "why": "no VOF reference run and no OpenFOAM"}
            else:
                c2 = claim_wall_law(ctx, results, jobs, a.np, log, scene,
                                    a.wall_law_levels.split(","), ref, executor, sets)
        if a.study_scenes:
            scenes = a.study_scenes.split(",")
        else:
            sub = variant_folder("study", sets, a.variant)
            found = results.glob("*/runs.csv") if sub == "study" else results.glob(f"*/{sub}/runs.csv")
            scenes = sorted(p.relative_to(results).parts[0] for p in found)
        c3 = claim_accuracy(results, scenes, sets, a.variant) if "3" in which else []
        return c1, c2, c3

    done, code = executors.run_guarded("claims", claims)
    if code is not None:
        return code
    c1, c2, c3 = done
    # The results folder within the checkout as a relative path (the file is copied into the
    # validation pages, which name no machine's paths); the date and solver also beside it,
    # for scripts/validation's stamp.
    shown = results.resolve().relative_to(ROOT) if results.resolve().is_relative_to(ROOT) else results
    meta = {"command": " ".join(["scripts/claims"] + (argv if argv is not None else sys.argv[1:])),
            "results": shown.as_posix(), "wcmps": str(ctx.wcmps), "sets": sets,
            "variant": suffix[1:], "date": time.strftime("%Y-%m-%d %H:%M %Z")}
    write_claims(results / f"claims{suffix}.md", c1, c2, c3, meta)
    log(f"written {results / f'claims{suffix}.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
