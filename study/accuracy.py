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
(hydrostatic: its last 0.5 s). Bed-relative quantities use the bed geometry
(`wcmps geometry CASE --csv`, or the [[walls]] of a case without a [bed]), never the wall
particles' positions: wall particles may sit on the bed or half a spacing behind it.
"""
import argparse
import csv
import io
import math
import os
import subprocess
import sys
import time
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from .common import (add_study_arguments, console_log, fmt, read_json, results_root, sets_from_args, sets_hash,
                     sets_tag, write_json, write_text)
from .comparison import compare, hydraulics
from . import executors
from .runner import Context, run_many
from .scenes import (G, LEAN_SUFFIX, LEVELS, RHO, WES_C_DESIGN, WES_EXPONENT, discharge_coefficient,
                     energy_head, level_order, load_scene, wes_coefficient)
from .spec import RunSpec

# RHO, WES_C_DESIGN, WES_EXPONENT and wes_coefficient (the WES standard crest's
# C(H_e) = C_d (H_e/H_d)^0.12, C_d = 2.20 m^0.5/s) are study.scenes' and importable from here too.
WES_CURVE = f"{WES_C_DESIGN:.2f} (H_e/H_d)^{WES_EXPONENT:g}"     # "2.20 (H_e/H_d)^0.12", for the tables
# Martin & Moyce (1952) plot Z* = x/a against T* = t sqrt(2g/a); the battery prints Z* at
# these T* (no digitised table of the measurements is kept here).
DAM_T_STAR = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
HYDRO_FRACTIONS = (0.25, 0.5, 0.75)
HYDRO_WINDOW = 0.5          # s: the hydrostatic tank is averaged over its last 0.5 s
# The paper's measured upstream depths over the hump (Sivakumaran et al. 1983, method §5).
CURVED_BED_PAPER = {"curvedBed_q1115": 0.447, "curvedBed_q0375": 0.378}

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
# of 2026-12-18 on solver 13dc90b, the default time step C 0.5 on c0 + |u|max, two runs side by
# side; the dam break to 0.9 s), for the budget's estimates only; another level costs
# (Δl_medium/Δl)^3 as much (2D, Δt ∝ Δl). The paper's scheme (C 0.2 on c0) takes about 2.3x.
MEDIUM_CPU_S = {"hydrostatic": 8.0, "damBreak": 40.0, "ogee45_H100": 36.0, "ogee45_Hd": 33.0,
                "ogee60_H100": 490.0, "ogee60_Hd": 510.0, "ogee60_H100_lean": 250.0, "curvedBed_q1115": 70.0,
                "curvedBed_q0375": 53.0}


def estimated_cpu_s(scene, level):
    return MEDIUM_CPU_S.get(scene, 600.0) / LEVELS[level] ** 3


# --- reading a run folder -----------------------------------------------------------------

def pvd_frames(run_dir):
    """[(time, path)] of particles.pvd, in time order."""
    run_dir = Path(run_dir)
    root = ET.parse(run_dir / "particles.pvd").getroot()
    out = [(float(d.get("timestep")), run_dir / d.get("file")) for d in root.iter("DataSet")]
    return sorted(out, key=lambda f: f[0])


def frames_in(run_dir, window, eps=1e-6):
    a, b = window
    return [(t, p) for t, p in pvd_frames(run_dir) if a - eps <= t <= b + eps]


def read_vtp(path, with_ids=False):
    """A particle frame as {'x', 'y', 'kind', 'u', 'v', 'p'} numpy arrays, and 'id' and
    'surface' (the free-surface flag) when with_ids (study/crest_rows.py follows particles)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(str(path))
    r.Update()
    o = r.GetOutput()
    pd = o.GetPointData()
    xy = vtk_to_numpy(o.GetPoints().GetData())
    vel = vtk_to_numpy(pd.GetArray("velocity"))
    frame = {"x": xy[:, 0].astype(float), "y": xy[:, 1].astype(float),
             "kind": vtk_to_numpy(pd.GetArray("kind")).astype(int),
             "u": vel[:, 0].astype(float), "v": vel[:, 1].astype(float),
             "p": vtk_to_numpy(pd.GetArray("pressure")).astype(float)}
    if with_ids:
        frame["id"] = vtk_to_numpy(pd.GetArray("id")).astype(np.int64)
        frame["surface"] = vtk_to_numpy(pd.GetArray("free_surface")).astype(float)
    return frame


def load_frames(run_dir, window):
    """[(time, frame)] of the frames in window."""
    return [(t, read_vtp(p)) for t, p in frames_in(run_dir, window)]


def read_probes(run_dir):
    """probes.csv as {column: numpy array} (time first)."""
    with open(Path(run_dir) / "probes.csv") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = np.array([[float(v) if v not in ("", "nan") else math.nan for v in r]
                     for r in rows[1:] if len(r) == len(head)], dtype=float)
    if data.size == 0:
        data = np.zeros((0, len(head)))
    return {h: data[:, i] for i, h in enumerate(head)}


def window_mean(probes, column, window):
    """Time mean (and std) of a probes.csv column over window."""
    t = probes["time"]
    sel = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9) & np.isfinite(probes[column])
    if not sel.any():
        return math.nan, math.nan
    v = probes[column][sel]
    return float(v.mean()), float(v.std())


# --- the bed ---------------------------------------------------------------------------

class Bed:
    """The bed y_b(x) of a polyline that runs monotonically in x apart from vertical faces
    (the ogee's upstream face): a vertical run of points at one x becomes a step, the
    value left of it that of the point the path enters it by, right of it the one it leaves
    by (1e-9 m apart)."""

    def __init__(self, points):
        pts = np.asarray(points, dtype=float)
        if pts[-1, 0] < pts[0, 0]:
            pts = pts[::-1]
        xs, ys = [], []
        i, n = 0, len(pts)
        while i < n:
            j = i
            while j + 1 < n and abs(pts[j + 1, 0] - pts[i, 0]) < 1e-12:
                j += 1
            xs.append(pts[i, 0])
            ys.append(pts[i, 1])
            if j > i:                     # a vertical face: step to its last point
                xs.append(pts[i, 0] + 1e-9)
                ys.append(pts[j, 1])
            i = j + 1
        self.x, self.y = np.array(xs), np.array(ys)
        if np.any(np.diff(self.x) <= 0):
            raise ValueError("the bed polyline must run monotonically in x (vertical faces apart)")

    def __call__(self, x):
        return np.interp(x, self.x, self.y)


_bed_cache = {}


def scene_bed(scene, wcmps_exe, spacing):
    """Bed of a scene: `wcmps geometry CASE --csv` for a case with a [bed], else the lowest
    horizontal segment of its [[walls]] (the tank floor)."""
    key = (str(scene.mps_case), str(wcmps_exe), spacing)
    if key in _bed_cache:
        return _bed_cache[key]
    if scene.bed:
        out = subprocess.run([str(wcmps_exe), "geometry", str(scene.mps_case), "--csv",
                              "--set", f"particles.spacing={spacing!r}"],
                             capture_output=True, text=True, check=True).stdout
        pts = np.loadtxt(io.StringIO(out), delimiter=",", skiprows=1)
        bed = Bed(pts)
    else:
        with open(scene.mps_case, "rb") as f:
            case = tomllib.load(f)
        bed = walls_floor(case)
    _bed_cache[key] = bed
    return bed


def walls_floor(case):
    """The floor of a tank case: its lowest horizontal wall segment, as a Bed."""
    best = None
    for w in case.get("walls", []):
        pts = w["points"]
        for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
            if abs(y1 - y0) < 1e-12 and (best is None or y0 < best[1]):
                best = (sorted((x0, x1)), y0)
    if best is None:
        raise ValueError(f"{case.get('name')}: no [bed] and no horizontal wall")
    (x0, x1), y = best
    return Bed([[x0, y], [x1, y]])


def tank_extent(case):
    xs = [p[0] for w in case.get("walls", []) for p in w["points"]]
    return min(xs), max(xs)


# --- the metrics (pure functions of frames; unit-tested on synthetic frames) -----------------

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
        hd = scene.bed["design_head"]
        q = scene.discharge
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
        paper = CURVED_BED_PAPER.get(scene.name)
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


# --- the table ------------------------------------------------------------------------------------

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
