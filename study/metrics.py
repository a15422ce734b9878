"""The accuracy battery's metrics: pure functions of particle frames, probes and the bed
(unit-tested on synthetic frames, tests/study/test_accuracy.py), for the still tank, the
dam break, the ogees' gauges and crest and the curved beds' upstream depth."""
import math
from pathlib import Path

import numpy as np

from .common import read_json
from .run_files import read_probes, window_mean
from .scenes import G, RHO, discharge_coefficient, energy_head, wes_coefficient

# Martin & Moyce (1952) plot Z* = x/a against T* = t sqrt(2g/a); the battery prints Z* at
# these T* (no digitised table of the measurements is kept here).
DAM_T_STAR = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
HYDRO_FRACTIONS = (0.25, 0.5, 0.75)
HYDRO_WINDOW = 0.5          # s: the hydrostatic tank is averaged over its last 0.5 s


def column_tops(x, y, dl, lo, hi):
    """The top fluid particle of each Δl-wide column in [lo, hi]: (column centres, tops)."""
    sel = (x >= lo) & (x <= hi)
    if not sel.any():
        return np.array([]), np.array([])
    col = np.floor((x[sel] - lo) / dl).astype(int)
    tops = np.full(col.max() + 1, -np.inf)
    np.maximum.at(tops, col, y[sel])
    ok = np.isfinite(tops)
    return lo + (np.nonzero(ok)[0] + 0.5) * dl, tops[ok]


def free_surface(frame, dl, lo, hi):
    """Free-surface elevation of a frame over [lo, hi]: the mean of the columns' top fluid
    particle + Δl/2 (each particle stands for a Δl × Δl cell)."""
    fl = frame["kind"] == 0
    _, tops = column_tops(frame["x"][fl], frame["y"][fl], dl, lo, hi)
    return float(tops.mean() + 0.5 * dl) if tops.size else math.nan


def pressure_at(frame, y0, dl, lo, hi):
    """Pressure at height y0 on the interior lines x in [lo, hi]: the weighted least-squares
    line p = a + b (y - y0) through the fluid particles within 2 Δl of y0, triangular
    weights 1 - |y - y0|/(2 Δl); returns a. The weights of the rows at y0 and y0 ± Δl
    (1, 1/2, 1/2) cancel an odd-even row oscillation of the pressure, which a plain
    average over an odd number of rows would turn into a bias."""
    fl = frame["kind"] == 0
    dy = frame["y"] - y0
    sel = fl & (frame["x"] >= lo) & (frame["x"] <= hi) & (np.abs(dy) < 2.0 * dl)
    if sel.sum() < 3:
        return math.nan
    dy = dy[sel]
    p = frame["p"][sel]
    w = 1.0 - np.abs(dy) / (2.0 * dl)
    if np.ptp(dy) < 1e-12:
        return float(np.average(p, weights=w))
    b, a = np.polyfit(dy, p, 1, w=np.sqrt(w))
    return float(a)


def weight_above(frame, y0, dl, lo, hi, rho=RHO, g=G):
    """Weight per unit area of the water above height y0 on the interior columns [lo, hi]:
    ρ g Δl² per fluid particle (its mass, whatever its compression), a particle's cell
    [y - Δl/2, y + Δl/2] counted by the part of it above y0. Still water's exact pressure
    at y0, wherever one draws the free surface of a particle set."""
    fl = (frame["kind"] == 0) & (frame["x"] >= lo) & (frame["x"] < hi)
    above = np.clip((frame["y"][fl] + 0.5 * dl - y0) / dl, 0.0, 1.0)
    return float(rho * g * dl * dl * above.sum() / (hi - lo))


def hydrostatic_metrics(frames, dl, bed_y, lo, hi, fractions=HYDRO_FRACTIONS, rho=RHO, g=G):
    """Pressure against ρg(S - y) at the given fractions of the depth below the surface.
    S = time mean of free_surface() over the frames (interior columns [lo, hi]), H = S - bed.
    For each fraction f at y_f = S - f H: the frame pressures pressure_at(y_f); the time-mean
    error (p̄ - ρg f H) as % of ρg f H (the local hydrostatic pressure) and as % of ρgH, and
    the std of the frame pressures over time as % of ρgH."""
    surf = np.array([free_surface(fr, dl, lo, hi) for _, fr in frames])
    s = float(np.nanmean(surf))
    depth = s - bed_y
    out = {"surface_m": s, "surface_std_m": float(np.nanstd(surf)), "depth_m": depth,
           "frames": len(frames), "levels": {}}
    for f in fractions:
        y0 = s - f * depth
        ps = np.array([pressure_at(fr, y0, dl, lo, hi) for _, fr in frames])
        exact = rho * g * f * depth
        pm = float(np.nanmean(ps))
        weight = float(np.nanmean([weight_above(fr, y0, dl, lo, hi, rho, g) for _, fr in frames]))
        out["levels"][f"{f:g}"] = {
            "y_m": y0, "p_mean_pa": pm, "p_exact_pa": exact, "p_weight_pa": weight,
            "error_pct_weight": 100.0 * (pm - weight) / weight,
            "error_pct_local": 100.0 * (pm - exact) / exact,
            "error_pct_rhogH": 100.0 * (pm - exact) / (rho * g * depth),
            "std_pct_rhogH": 100.0 * float(np.nanstd(ps)) / (rho * g * depth)}
    return out


def front_position(frame, dl, x_wall, neighbours=2):
    """Dam-break front: the largest x of a fluid particle that has at least `neighbours`
    other fluid particles within 1.5 Δl (lone spray ahead of the front is not the front),
    + Δl/2 (the particle's cell), measured from the wall at x_wall."""
    fl = frame["kind"] == 0
    x, y = frame["x"][fl], frame["y"][fl]
    if x.size == 0:
        return math.nan
    for i in np.argsort(-x)[:200]:
        d2 = (x - x[i]) ** 2 + (y - y[i]) ** 2
        if (d2 <= (1.5 * dl) ** 2).sum() - 1 >= neighbours:
            return float(x[i] + 0.5 * dl - x_wall)
    return float(x.max() + 0.5 * dl - x_wall)


def dambreak_metrics(frames, dl, x_wall, width, x_end=None, t_star=DAM_T_STAR, g=G):
    """Front x(t) of each frame, and Z* = x/a interpolated at the given T* = t sqrt(2g/a);
    T* past the frame at which the front reaches the far wall (x_end) is left out."""
    ts = np.array([t for t, _ in frames])
    xs = np.array([front_position(fr, dl, x_wall) for _, fr in frames])
    scale = math.sqrt(2 * g / width)
    out = {"t_s": ts.tolist(), "front_m": xs.tolist(), "a_m": width, "Z_star": {}}
    tst = ts * scale
    reach = len(ts)
    if x_end is not None:
        hit = np.nonzero(xs >= (x_end - x_wall) - 1.5 * dl)[0]
        if hit.size:
            reach = hit[0] + 1
    for T in t_star:
        if reach and tst[0] - 1e-9 <= T <= tst[reach - 1] + 1e-9:
            out["Z_star"][f"{T:g}"] = float(np.interp(T, tst[:reach], xs[:reach]) / width)
        else:
            out["Z_star"][f"{T:g}"] = math.nan
    return out


def gauge_metrics(eta, x, q, bed, hd):
    """η (surface above the crest apex, y = 0) at a gauge at x, the energy head
    H_e = η + U²/2g with U = q/(η - y_b(x)) (scenes.energy_head), C = q/H_e^1.5
    (scenes.discharge_coefficient), and the WES C at that H_e/H_d with the error in %."""
    hp = -float(bed(x))          # depth of the bed below the apex at the gauge
    he = energy_head(eta, q, hp)
    c = discharge_coefficient(eta, q, hp)
    cw = wes_coefficient(he, hd)
    return {"x_m": x, "eta_m": eta, "bed_m": -hp, "depth_m": eta + hp, "U_ms": q / (eta + hp),
            "H_e_m": he, "H_e_over_H_d": he / hd, "C": c, "C_wes": cw,
            "C_error_pct": 100.0 * (c / cw - 1.0)}


def ogee_gauges(scene, run_dir, window, bed):
    """{gauge: gauge_metrics} of an ogee run at each of its [[gauges]]: η the time mean of
    probes.csv NAME.eta over window (its std as eta_std_m), H_e and C from it on the bed."""
    hd = scene.bed["design_head"]
    pr = read_probes(run_dir)
    out = {}
    for name, x in scene.gauges.items():
        eta, eta_std = window_mean(pr, f"{name}.eta", window)
        out[name] = dict(gauge_metrics(eta, x, scene.discharge, bed, hd), eta_std_m=eta_std)
    return out


def head_gauge(gauges):
    """The gauge C is read at: 'head', else the first."""
    return gauges.get("head") or next(iter(gauges.values()))


def crest_bottom_row(frames, dl, bed, x0=0.0, half_width=None):
    """Mean |u| and height of the lowest fluid row over the crest: per frame the fluid
    particles with |x - x0| <= half_width (default 0.75 Δl), their height above the bed
    h = y - y_b(x), the row h < min(h) + Δl/2. Returns (mean |u|, mean y, mean h, count)."""
    hw = 0.75 * dl if half_width is None else half_width
    speeds, ys, hs = [], [], []
    for _, fr in frames:
        sel = (fr["kind"] == 0) & (np.abs(fr["x"] - x0) <= hw)
        if not sel.any():
            continue
        h = fr["y"][sel] - bed(fr["x"][sel])
        row = h < h.min() + 0.5 * dl
        speeds.extend(np.hypot(fr["u"][sel][row], fr["v"][sel][row]).tolist())
        ys.extend(fr["y"][sel][row].tolist())
        hs.extend(h[row].tolist())
    if not speeds:
        return math.nan, math.nan, math.nan, 0
    return float(np.mean(speeds)), float(np.mean(ys)), float(np.mean(hs)), len(speeds)


def strip_bed(bed, x0, hw):
    """Mean bed height under the strip |x - x0| < hw."""
    return float(np.mean(bed(np.linspace(x0 - hw, x0 + hw, 41))))


def strip_fluid(frame, x0, hw):
    """The fluid particles of a frame in the strip |x - x0| < hw (a mask)."""
    return (frame["kind"] == 0) & (np.abs(frame["x"] - x0) < hw)


def area_fraction(frames, dl, bed, x0=0.0, half_width=None, bed_offset=0.0):
    """Particle area fraction over the crest: per frame N Δl² of the fluid particles with
    |x - x0| < half_width (default Δl) over the area between the bed (+ bed_offset) and the
    surface (top particle + Δl/2) on that strip; the mean over frames. 1 = no bulking."""
    hw = dl if half_width is None else half_width
    yb = strip_bed(bed, x0, hw) + bed_offset
    fr_vals = []
    for _, fr in frames:
        sel = strip_fluid(fr, x0, hw)
        if not sel.any():
            continue
        top = fr["y"][sel].max() + 0.5 * dl
        fr_vals.append(sel.sum() * dl * dl / ((top - yb) * 2 * hw))
    return float(np.mean(fr_vals)) if fr_vals else math.nan


def volume_surface(frames, dl, bed, x0, half_width, c0=None, rho0=1000.0):
    """The surface the water's volume gives at a gauge: per frame the bed plus the water's
    volume per unit width, both under the triangular window w = max(0, 1 - |x - x0| / hw)
    (∫w dx = hw), each particle's volume Δl² / (1 + p / (ρ₀c₀²)) (its compressed volume,
    the equation of state to first order; Δl² without c0); the mean over frames. Where the
    column is water from the bed up (the pool), it does not depend on where one puts the
    top particle's surface, which the gauge's top particle + Δl/2 does: a top row packed
    closer than Δl reads low there. Why the window and the volumes: a hard-edged strip a
    few Δl wide counts whole columns of a lattice in or out as they drift across its edges
    (frame to frame ±2 % of a deep pool's particles: ±6 mm on ogee60's 0.43 m), and Δl²
    a particle counts the pool's compression (gD/2c₀² of its depth D: +1 mm there) as
    surface."""
    hw = half_width
    xs = np.linspace(x0 - hw, x0 + hw, 81)
    ws = np.maximum(0.0, 1.0 - np.abs(xs - x0) / hw)
    yb = float(np.sum(ws * bed(xs)) / np.sum(ws))
    vals = []
    for _, fr in frames:
        fl = fr["kind"] == 0
        w = np.maximum(0.0, 1.0 - np.abs(fr["x"][fl] - x0) / hw)
        if not (w > 0).any():
            continue
        vol = dl * dl if not c0 else dl * dl / (1.0 + fr["p"][fl] / (rho0 * c0 * c0))
        vals.append(yb + float(np.sum(w * vol)) / hw)
    return float(np.mean(vals)) if vals else math.nan


def volume_head(scene, out_dir, frames, dl, bed, x):
    """gauge_metrics of an ogee run at the gauge x from the water's volume (volume_surface)
    over the frames: the window 8 Δl each side (a few columns' drift averages out), within
    H_d of the gauge, where the approach surface is still flat; c0 from the run's
    summary.json. None without frames."""
    if not frames:
        return None
    hd = scene.bed["design_head"]
    c0 = (read_json(Path(out_dir) / "summary.json") or {}).get("c0")
    eta = volume_surface(frames, dl, bed, x, min(8.0 * dl, hd), c0)
    return gauge_metrics(eta, x, scene.discharge, bed, hd)


def critical_flow_depth(q, hump_height, g=G):
    """Upstream depth of subcritical flow over a hump with critical depth at its top:
    y + q²/(2g y²) = hump_height + 1.5 y_c, y_c = (q²/g)^(1/3), the subcritical root."""
    yc = (q * q / g) ** (1.0 / 3.0)
    e = hump_height + 1.5 * yc
    lo, hi = yc, e
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid + q * q / (2 * g * mid * mid) > e:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def upstream_depth(frames, dl, bed, lo, hi):
    """Time-mean depth over x in [lo, hi]: the columns' top fluid particle + Δl/2 minus the
    bed under each column."""
    ds = []
    for _, fr in frames:
        fl = fr["kind"] == 0
        xc, tops = column_tops(fr["x"][fl], fr["y"][fl], dl, lo, hi)
        if tops.size:
            ds.append(float(np.mean(tops + 0.5 * dl - bed(xc))))
    return float(np.mean(ds)) if ds else math.nan
