"""The accuracy battery's table: results/accuracy/<variant>/table.md and table.csv from the
measured entries (study/accuracy.py measure_run)."""
import csv
import io
import math
from pathlib import Path

import numpy as np

from .common import fmt, write_text
from .metrics import DAM_T_STAR, HYDRO_WINDOW
from .scenes import WES_C_DESIGN, WES_EXPONENT

WES_CURVE = f"{WES_C_DESIGN:.2f} (H_e/H_d)^{WES_EXPONENT:g}"     # "2.20 (H_e/H_d)^0.12", for the tables


def _f(x, d=3):
    return fmt(x, d) if x is not None else ""


def _row(cells):
    """A markdown table row."""
    return "| " + " | ".join(cells) + " |"


def _head(columns):
    """A markdown table's header row and its rule."""
    return [_row(columns), "|" + "---|" * len(columns)]


def _pct(x):
    return "" if x is None or not np.isfinite(x) else f"{x:+.1f}"


def render(entries, meta):
    """(markdown, long-format rows for table.csv) of the battery's entries."""
    csv_rows = []

    def put(e, quantity, value, reference=None, error_pct=None, unit="", note=""):
        csv_rows.append({"scene": e["scene"], "level": e["level"], "spacing_m": e["spacing_m"],
                         "quantity": quantity, "value": value, "reference": reference,
                         "error_pct": error_pct, "unit": unit, "note": note})

    L = [f"# Accuracy battery: variant `{meta['variant']}`", "",
         f"Overrides: {', '.join(f'`{k}={v}`' for k, v in meta['sets'].items()) or 'none'}; "
         f"levels {', '.join(meta['levels'])}; CPU budget per run {meta['budget_cpu_s']:.0f} s; "
         f"solver `{Path(meta['wcmps']).name}`; {meta['date']}; load average "
         + ", ".join(f"{v:.1f}" for v in meta["load_average"]) + ".", ""]

    def status_of(e):
        if e.get("note"):
            return e["note"]
        if e.get("status") != "ok":
            return f"{e.get('status')}: {e.get('reason', '')}" + (
                f"; measured on the frames before it (to t = {e['metrics']['window_s'][1]:g} s)"
                if e.get("metrics") else "")
        if "metrics_error" in e:
            return "metrics failed: " + e["metrics_error"]
        return ""

    # hydrostatic
    hy = [e for e in entries if e["kind"] == "hydrostatic"]
    if hy:
        L += ["## Hydrostatic tank (hydrostatic.toml)", "",
              "Time-mean pressure on the interior lines (middle 60 % of the tank) over the last "
              f"{HYDRO_WINDOW:g} s, at 1/4, 1/2, 3/4 of the depth below the surface S, against "
              "ρg(S − y). S: the time-mean free surface from the particles (the mean over the "
              "interior Δl-wide columns of the top fluid particle + Δl/2); H = S − floor. "
              "Pressure at y: weighted least-squares line through the fluid particles within 2 Δl "
              "(triangular weights, which cancel an odd–even row oscillation of the pressure). "
              "Error in % of the local ρg(S − y) and of ρgH; std: of the frame values over "
              "time, % of ρgH. Against weight: the same time-mean pressure against the weight of "
              "the water above y on those columns (ρ g Δl² per particle, the cell straddling y "
              "counted by its part above), still water's exact pressure whichever height one "
              "takes for a particle set's surface. Probes: the case's kernel-interpolated "
              "probes at x = 0.5 m, fixed y.", "",
              *_head(["Δl [m]", "S [m]", "err 1/4 [% local]", "err 1/2", "err 3/4", "err 1/4 [% ρgH]",
                     "err 1/2", "err 3/4", "std 1/4 [% ρgH]", "std 1/2", "std 3/4",
                     "against weight [% local] 1/4 / 1/2 / 3/4",
                     "probes err [% local] q / h / tq", "CPU [s]", "note"])]
        for e in hy:
            m = e.get("metrics") or {}
            lv = m.get("levels", {})
            cells = [_f(e["spacing_m"]), _f(m.get("surface_m"), 4)]
            for k in ("error_pct_local", "error_pct_rhogH", "std_pct_rhogH"):
                for f in ("0.25", "0.5", "0.75"):
                    v = lv.get(f, {}).get(k)
                    cells.append(_pct(v) if k != "std_pct_rhogH" else _f(v, 2))
            cells.append(" / ".join(_pct(lv.get(f, {}).get("error_pct_weight")) for f in ("0.25", "0.5", "0.75")))
            prb = m.get("probes", {})
            cells.append(" / ".join(_pct(prb[p]["error_pct_local"]) for p in prb))
            cells += [_f(e.get("cpu_s")), status_of(e)]
            L.append(_row(cells))
            for f, d in lv.items():
                put(e, f"hydrostatic.p_error_local@{f}", d["error_pct_local"], unit="%",
                    note="time-mean p vs rho g (S - y), % of local rho g (S - y)")
                put(e, f"hydrostatic.p_error_rhogH@{f}", d["error_pct_rhogH"], unit="%")
                put(e, f"hydrostatic.p_std_rhogH@{f}", d["std_pct_rhogH"], unit="%")
                if "error_pct_weight" in d:
                    put(e, f"hydrostatic.p_error_weight@{f}", d["error_pct_weight"], unit="%",
                        note="time-mean p vs the weight of the water above, % of it")
            if m:
                put(e, "hydrostatic.surface", m.get("surface_m"), unit="m")
        L.append("")

    # dam break
    db = [e for e in entries if e["kind"] == "dambreak"]
    if db:
        L += ["## Dam break (damBreak.toml)", "",
              "Front: the farthest fluid particle with at least 2 fluid neighbours within "
              "1.5 Δl, + Δl/2, from the left wall. Z* = x_front/a, T* = t √(2g/a), a = 1 m "
              "(column width, column height 2a). Compare with Martin & Moyce (1952), n² = 2 "
              "(their plot of Z against T; not tabulated here). T* after the front reaches the "
              "far wall: empty.", "",
              *_head(["Δl [m]"] + [f"Z*({t:g})" for t in DAM_T_STAR] + ["CPU [s]", "note"])]
        for e in db:
            m = e.get("metrics") or {}
            z = m.get("Z_star", {})
            L.append(_row([_f(e["spacing_m"])] + [_f(z.get(f"{t:g}")) for t in DAM_T_STAR]
                                       + [_f(e.get("cpu_s")), status_of(e)]))
            for t in DAM_T_STAR:
                if f"{t:g}" in z:
                    put(e, f"dambreak.Z_star@T*={t:g}", z[f"{t:g}"], note="Z* = x_front / a")
        for e in db:
            m = e.get("metrics") or {}
            if m.get("t_s"):
                L += ["", f"Front x(t), Δl = {e['spacing_m']:g} m: " + ", ".join(
                    f"{t:.2f} s {x:.3f} m" for t, x in list(zip(m["t_s"], m["front_m"]))[::5])]
        L.append("")

    # ogees
    og = [e for e in entries if e["kind"] == "ogee"]
    if og:
        L += ["## Ogees", "",
              "η: the time-mean surface above the crest apex at the gauge (probes.csv NAME.eta: "
              "the top fluid particle within Δl of x + Δl/2). H_e = η + U²/2g, U = q/(η − y_bed) "
              "(y_bed from `wcmps geometry --csv`). C = q/H_e^1.5 at each gauge, against the WES "
              f"C = {WES_CURVE} at that H_e/H_d. Crest row: mean |u| of the lowest fluid "
              "row over the crest (|x| ≤ 0.75 Δl) against √(2g(H_e − y)) at that row's height, "
              "H_e of the head gauge. Area fraction: N Δl² of the fluid particles with |x| < Δl "
              "over the area between the bed and the surface (top particle + Δl/2) there; 1 = "
              "no bulking (in brackets: from bed + Δl/2, the paper layout's first fluid cell "
              "edge). C line: C from the comparison tool's surface line over x_head ± H_d/4 (the "
              "study's hyd.discharge_coefficient). η vol, C vol: the same at the head gauge from the "
              "surface the water's volume gives (bed + the water's volume per unit width under a "
              "triangular window of half-width min(8 Δl, H_d), each particle Δl² / (1 + p/ρ₀c₀²), its "
              "compressed volume; for the paper layout add Δl/2), which does not depend on where the top "
              "particle's surface is drawn; C vol err against the WES C at its own H_e/H_d. Nappe: RMSE "
              "of the time-mean surface against the lines' reference (USACE upper nappe, H/H_d = 1).", "",
              *_head(["scene", "Δl [m]", "gauge", "x [m]", "η [m]", "H_e [m]", "H_e/H_d", "C", "C WES",
                     "C err [%]", "C line", "η vol [m]", "C vol", "C vol err [%]",
                     "crest row \\|u\\| [m/s]", "√(2g(H_e−y))", "ratio", "row y [m]",
                     "area fraction", "nappe RMSE [mm]", "CPU [s]", "note"])]
        for e in og:
            m = e.get("metrics") or {}
            gauges = m.get("gauges") or {"": {}}
            cr = m.get("crest_row", {})
            nappe = next((v for k, v in (m.get("ref") or {}).items() if v.get("kind") == "surface"), {})
            first = True
            for gname, gm in gauges.items():
                cells = [e["scene"], _f(e["spacing_m"]), gname, _f(gm.get("x_m")),
                         _f(gm.get("eta_m"), 4), _f(gm.get("H_e_m"), 4),
                         _f(gm.get("H_e_over_H_d")), _f(gm.get("C")), _f(gm.get("C_wes")),
                         _pct(gm.get("C_error_pct"))]
                if first:
                    af = m.get("area_fraction")
                    hv = m.get("head_volume") or {}
                    cells += [_f((m.get("hyd") or {}).get("discharge_coefficient")),
                              _f(hv.get("eta_m"), 4), _f(hv.get("C")), _pct(hv.get("C_error_pct")),
                              _f(cr.get("speed_ms")), _f(cr.get("ideal_ms")), _f(cr.get("ratio")),
                              _f(cr.get("y_m"), 3),
                              (_f(af) + (f" ({_f(m.get('area_fraction_bed_half'))})" if af is not None else "")),
                              _f(1000 * nappe["rmse"]) if nappe.get("rmse") is not None else "",
                              _f(e.get("cpu_s")), status_of(e)]
                else:
                    cells += [""] * 12
                L.append(_row(cells))
                first = False
                if gm:
                    put(e, f"ogee.{gname}.eta", gm["eta_m"], unit="m", note="surface above the crest apex")
                    put(e, f"ogee.{gname}.H_e", gm["H_e_m"], unit="m", note="eta + U^2/2g")
                    put(e, f"ogee.{gname}.C", gm["C"], reference=gm["C_wes"], error_pct=gm["C_error_pct"],
                        unit="m^0.5/s", note=f"WES {WES_CURVE}")
            hv = m.get("head_volume")
            if hv and finite_(hv.get("C")):
                put(e, "ogee.head.eta_volume", hv["eta_m"], unit="m", note="bed + the water's volume per width under the gauge's window")
                put(e, "ogee.head.C_volume", hv["C"], reference=hv["C_wes"], error_pct=hv["C_error_pct"],
                    unit="m^0.5/s", note=f"from the volume surface; WES {WES_CURVE}")
            if m:
                put(e, "ogee.crest_row_speed", cr.get("speed_ms"), reference=cr.get("ideal_ms"),
                    error_pct=100 * (cr["ratio"] - 1) if finite_(cr.get("ratio")) else None,
                    unit="m/s", note="sqrt(2 g (H_e - y_row))")
                put(e, "ogee.crest_area_fraction", m.get("area_fraction"), reference=1.0,
                    note="from the bed")
                put(e, "ogee.crest_area_fraction_bed_half", m.get("area_fraction_bed_half"),
                    note="from bed + dl/2")
                if nappe.get("rmse") is not None:
                    put(e, "ogee.nappe_rmse", nappe["rmse"], unit="m", note=nappe.get("reference") or "")
        L.append("")

    cb = [e for e in entries if e["kind"] == "curved"]
    if cb:
        L += ["## Curved beds", "",
              "Upstream depth: time-mean over x = −1.9 … −1.5 m of the columns' top fluid "
              "particle + Δl/2 minus the bed; against the paper's measured 0.447 / 0.378 m and "
              "hydrostatic critical-flow theory (y + q²/2gy² = z_hump + 1.5 y_c). "
              "Line: the same from the comparison tool's surface line (the study's hyd.upstream_depth_m).", "",
              *_head(["scene", "Δl [m]", "depth [m]", "paper [m]", "err [%]", "theory [m]", "err [%]",
                     "line [m]", "CPU [s]", "note"])]
        for e in cb:
            m = e.get("metrics") or {}
            u = m.get("upstream_depth", {})
            L.append(_row([e["scene"], _f(e["spacing_m"]), _f(u.get("depth_m"), 4),
                                        _f(u.get("paper_m")), _pct(u.get("error_pct_paper")),
                                        _f(u.get("theory_m"), 4), _pct(u.get("error_pct_theory")),
                                        _f((m.get("hyd") or {}).get("upstream_depth_m"), 4),
                                        _f(e.get("cpu_s")), status_of(e)]))
            if u:
                put(e, "curved.upstream_depth", u["depth_m"], reference=u["paper_m"],
                    error_pct=u["error_pct_paper"], unit="m", note="paper")
                put(e, "curved.upstream_depth_vs_theory", u["depth_m"], reference=u["theory_m"],
                    error_pct=u["error_pct_theory"], unit="m", note="critical-flow theory")
        L.append("")

    L += ["## Runs", ""] + _head(["scene", "level", "Δl [m]", "run", "status", "particles", "steps",
                                  "CPU [s]", "wall [s]", "reused", "est. CPU [s]"])
    for e in entries:
        L.append(_row([e["scene"], e["level"], _f(e["spacing_m"]), e.get("run", ""),
                                    e.get("status") or status_of(e), _f(e.get("particles")),
                                    _f(e.get("steps")), _f(e.get("cpu_s")), _f(e.get("wall_s")),
                                    _f(e.get("reused")), _f(e.get("estimated_cpu_s"))]))
        put(e, "cpu_s", e.get("cpu_s"), unit="s", note=e.get("status") or e.get("note", ""))
    L.append("")
    return "\n".join(L), csv_rows


def finite_(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


def write_csv(path, rows):
    cols = ["scene", "level", "spacing_m", "quantity", "value", "reference", "error_pct", "unit", "note"]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols)
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r.get(k) is None or (isinstance(r.get(k), float) and not math.isfinite(r[k]))
                        else r[k]) for k in cols})
    write_text(path, buf.getvalue())
