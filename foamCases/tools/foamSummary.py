#!/usr/bin/env python3
"""Summary of an interFoam run of a foamCases case: water balance, discharges, levels,
steady state, cost. Standard library only.

    foamSummary.py CASE [--json FILE] [--window T0 T1]
                        [--check-balance TOL] [--check-continuity TOL]

Reads what system/sampling writes (postProcessing/waterVolume, <patch>Flux, lines) and the
logs (log.interFoam, log.checkMesh, log.wallTimes), prints a report and writes
CASE/postProcessing/summary.json (or --json FILE).

Water balance: the change of the water volume V (volIntegrate alpha.water) between the first
and the last logged step against the water that crossed the boundaries,
  dV + sum_n dt_n F_n,   F = sum over inlet, outlet, atmosphere of alphaPhi0.water (outward),
each step's flux times that step's dt (alphaPhi0.water is the flux that advected alpha in
that step, so for a conservative scheme the sum is exact up to the alpha solver's
tolerance and bounding). The error is reported relative to V at the first step.

Levels: the free-surface elevation at each vertical line of 'lines' is
y_start + integral(alpha dy) along it (the water depth above the line's first point);
heads and depths follow from the crest and bed elevations given in the sampling comments
(the SCENES table of this file).

Exit 0; 1 when a --check fails; 2 on bad arguments.
"""
import argparse
import glob
import json
import math
import os
import re
import sys

# Station elevations of each scene: crest of the weir/hump and bed at the gauges [m].
# (Bed of the upstream gauge: the floor of the pool.)
SCENES = {
    "ogee45": {"crest": 0.0, "bed": {"upstream": -0.075, "crest": 0.0, "downstream": -0.075}},
    "ogee60": {"crest": 0.0, "bed": {"upstream": -0.38, "crest": 0.0, "downstream": -0.38}},
    "curvedBed": {"crest": 0.30, "bed": {"upstream": 0.0012, "crest": 0.30, "downstream": 0.0}},
    "damBreak": {"crest": None, "bed": {"H1": 0.0, "H2": 0.0}},
}


def sceneOf(name):
    for k in SCENES:
        if name.startswith(k):
            return k
    return None


def readTable(pattern):
    """Rows of the .dat files matching pattern (all restart folders), by time, unique."""
    rows = {}
    for path in sorted(glob.glob(pattern)):
        for line in open(path):
            if line.startswith("#") or not line.strip():
                continue
            vals = line.split()
            try:
                rows[float(vals[0])] = [float(v) for v in vals[1:]]
            except ValueError:
                pass
    return sorted(rows.items())


def readDict(path, key):
    if not os.path.exists(path):
        return None
    m = re.search(r"^\s*%s\s+([^;]+);" % re.escape(key), open(path).read(), re.M)
    return m.group(1).strip() if m else None


def lineLevel(path):
    """y_start + integral(alpha dy) of a raw set file 'x y z alpha p'."""
    pts = []
    for line in open(path):
        v = line.split()
        if len(v) >= 4:
            pts.append((float(v[1]), float(v[3])))
    if len(pts) < 2:
        return None
    pts.sort()
    a = [min(max(p[1], 0.0), 1.0) for p in pts]
    s = sum(0.5 * (a[i] + a[i + 1]) * (pts[i + 1][0] - pts[i][0]) for i in range(len(pts) - 1))
    return pts[0][0] + s


def parser():
    """The command line: the module docstring's first paragraph above the options, its
    paragraphs after the usage lines below them."""
    paras = __doc__.strip().split("\n\n")
    ap = argparse.ArgumentParser(prog="foamSummary.py", description=paras[0],
                                 epilog="\n\n".join(paras[2:]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", metavar="CASE", help="the case folder (Allrun: '.')")
    ap.add_argument("--json", metavar="FILE", help="where the summary goes "
                    "(default CASE/postProcessing/summary.json)")
    ap.add_argument("--window", nargs=2, type=float, metavar=("T0", "T1"),
                    help="the averaging window [s] of the discharges and levels "
                         "(default: the last quarter of the run)")
    ap.add_argument("--check-balance", type=float, metavar="TOL", dest="balance",
                    help="exit 1 when |balance error| / V_first > TOL")
    ap.add_argument("--check-continuity", type=float, metavar="TOL", dest="continuity",
                    help="exit 1 when the largest 'sum local' continuity error > TOL")
    return ap


def main(argv):
    ap = parser()
    if len(argv) < 2:      # no arguments: the help, as before argparse
        ap.print_help()
        return 0
    opts = vars(ap.parse_args(argv[1:]))
    if opts["window"] is not None:
        opts["window"] = tuple(opts["window"])
    case = os.path.abspath(opts["case"])
    name = os.path.basename(case)
    pp = os.path.join(case, "postProcessing")
    out = {"case": name}

    thickness = float(readDict(os.path.join(case, "0", "include", "inflow"), "thickness") or "nan")
    q = float(readDict(os.path.join(case, "0", "include", "inflow"), "discharge") or "0")
    out["thickness_m"] = thickness
    out["discharge_target_m2s"] = q

    # --- which interFoam, its canary, the mesh type (Allrun's log.solver) -------------
    solver = {}
    if os.path.exists(os.path.join(case, "log.solver")):
        for line in open(os.path.join(case, "log.solver")):
            k, _, v = line.strip().partition(" ")
            solver[k] = v
    out["interFoam"] = solver.get("interFoam")
    out["canary"] = solver.get("canary")
    out["mesh_type"] = solver.get("meshType")

    # --- cost ---------------------------------------------------------------------
    log = os.path.join(case, "log.interFoam")
    text = open(log).read() if os.path.exists(log) else ""
    m = re.search(r"^\s*cells:\s+(\d+)", open(os.path.join(case, "log.checkMesh")).read(), re.M) \
        if os.path.exists(os.path.join(case, "log.checkMesh")) else None
    out["cells"] = int(m.group(1)) if m else None
    out["time_steps"] = len(re.findall(r"^Time = ", text, re.M))
    clocks = re.findall(r"ExecutionTime = ([\d.eE+-]+) s\s+ClockTime = (\d+) s", text)
    out["interFoam_cpu_s"] = float(clocks[-1][0]) if clocks else None
    out["interFoam_wall_s"] = int(clocks[-1][1]) if clocks else None
    m = re.search(r"^nProcs\s*:\s*(\d+)", text, re.M)
    out["ranks"] = int(m.group(1)) if m else 1
    cont = [float(x) for x in re.findall(r"continuity errors : sum local = ([\d.eE+-]+)", text)]
    out["continuity_sum_local_max"] = max(cont) if cont else None
    out["ended"] = bool(re.search(r"^End\s*$", text, re.M))

    # --- water balance ----------------------------------------------------------------
    vol = readTable(os.path.join(pp, "waterVolume", "*", "volFieldValue.dat"))
    fluxes = {}
    for patch in ("inlet", "outlet", "atmosphere"):
        t = readTable(os.path.join(pp, patch + "Flux", "*", "surfaceFieldValue.dat"))
        if t:
            fluxes[patch] = dict((tt, v[0]) for tt, v in t)
    bal = {}
    if len(vol) >= 2:
        times = [t for t, _ in vol]
        V = [v[0] for _, v in vol]
        net = 0.0
        through = {p: 0.0 for p in fluxes}
        for n in range(1, len(times)):
            dt = times[n] - times[n - 1]
            for p, f in fluxes.items():
                F = f.get(times[n], 0.0)
                net += dt * F
                through[p] += dt * F
        dV = V[-1] - V[0]
        err = dV + net
        bal = {
            "t_first": times[0], "t_last": times[-1],
            "V_first_m3": V[0], "V_last_m3": V[-1], "dV_m3": dV,
            "boundary_water_m3": {p: -v for p, v in through.items()},  # into the domain
            "error_m3": err,
            "error_rel_V_first": err / V[0] if V[0] else None,
            "error_rel_throughflow": (err / max(sum(abs(v) for v in through.values()), 1e-300)
                                      if through else None),
        }
    out["water_balance"] = bal

    # --- discharges -------------------------------------------------------------------
    tEnd = vol[-1][0] if vol else 0.0
    window = opts["window"] or (0.75 * tEnd, tEnd)
    out["window_s"] = list(window)

    def meanFlux(patch, sign):
        f = fluxes.get(patch)
        if not f:
            return None
        ts = sorted(f)
        acc = w = 0.0
        for a, b in zip(ts, ts[1:]):
            if a >= window[0] and b <= window[1] + 1e-12:
                acc += (b - a) * f[b]; w += b - a
        return sign * acc / w / thickness if w > 0 else None
    out["discharge_in_m2s"] = meanFlux("inlet", -1.0)
    out["discharge_out_m2s"] = meanFlux("outlet", 1.0)

    # --- levels -----------------------------------------------------------------------
    scene = sceneOf(name)
    levels = {}
    for d in sorted(glob.glob(os.path.join(pp, "lines", "*")), key=lambda p: float(os.path.basename(p))):
        t = float(os.path.basename(d))
        for f in glob.glob(os.path.join(d, "*_alpha.water_p.xy")):
            st = os.path.basename(f).split("_alpha.water")[0]
            lv = lineLevel(f)
            if lv is not None:
                levels.setdefault(st, []).append((t, lv))
    out["levels"] = {}
    for st, series in levels.items():
        inWin = [l for t, l in series if window[0] - 1e-9 <= t <= window[1] + 1e-9]
        mean = sum(inWin) / len(inWin) if inWin else None
        info = {"surface_mean_m": mean, "series": series}
        if scene and mean is not None:
            bed = SCENES[scene]["bed"].get(st)
            if bed is not None:
                info["depth_mean_m"] = mean - bed
            crest = SCENES[scene]["crest"]
            if crest is not None:
                info["head_over_crest_mean_m"] = mean - crest
        out["levels"][st] = info

    # --- steady state -----------------------------------------------------------------
    steady = {}
    up = levels.get("upstream")
    if up and q > 0 and out["levels"]["upstream"]["surface_mean_m"] is not None:
        ref = out["levels"]["upstream"]["surface_mean_m"]
        crest = SCENES.get(scene, {}).get("crest") or 0.0
        tolL = max(0.0005, 0.01 * abs(ref - crest))
        ts = None
        for k in range(len(up)):
            if all(abs(l - ref) <= tolL for _, l in up[k:]):
                ts = up[k][0]; break
        fo = fluxes.get("outlet", {})
        tq = None
        if fo:
            tt = sorted(fo)
            # outlet discharge averaged over each write interval of the lines
            marks = [t for t, _ in up]
            avg = []
            for a, b in zip(marks, marks[1:]):
                sel = [(x, fo[x]) for x in tt if a < x <= b]
                if len(sel) > 1:
                    acc = sum((sel[j][0] - sel[j - 1][0]) * sel[j][1] for j in range(1, len(sel)))
                    avg.append((b, acc / (sel[-1][0] - sel[0][0]) / thickness))
            for k in range(len(avg)):
                if all(abs(v - q) <= 0.02 * q for _, v in avg[k:]):
                    tq = avg[k][0]; break
        steady = {"level_tolerance_m": tolL, "level_steady_from_s": ts,
                  "outflow_within_2pct_from_s": tq,
                  "steady_from_s": (max(ts, tq) if ts is not None and tq is not None else None)}
    out["steady_state"] = steady

    # --- report -----------------------------------------------------------------------
    jpath = opts["json"] or os.path.join(pp, "summary.json")
    os.makedirs(os.path.dirname(jpath), exist_ok=True)
    json.dump(out, open(jpath, "w"), indent=1)

    def f(v, fmt="%.5g"):
        return "-" if v is None else fmt % v
    print("summary of %s (%s)" % (name, jpath))
    if out["interFoam"]:
        print("  interFoam %s" % out["interFoam"])
        print("  canary: %s; mesh %s" % (out["canary"], out["mesh_type"]))
    print("  cells %s, time steps %s, ranks %s, interFoam wall %s s (cpu %s s), ended %s"
          % (out["cells"], out["time_steps"], out["ranks"], f(out["interFoam_wall_s"], "%d"),
             f(out["interFoam_cpu_s"], "%.1f"), out["ended"]))
    print("  continuity: largest 'sum local' %s" % f(out["continuity_sum_local_max"], "%.3g"))
    if bal:
        print("  water balance %.4g..%.4g s: dV %.6g m3, boundary inflow %s, error %.3g m3"
              " (%.3g of V, %s of throughflow)"
              % (bal["t_first"], bal["t_last"], bal["dV_m3"],
                 ", ".join("%s %.6g" % kv for kv in bal["boundary_water_m3"].items()),
                 bal["error_m3"], bal["error_rel_V_first"] or 0.0,
                 f(bal["error_rel_throughflow"], "%.3g")))
    if q > 0:
        print("  discharge (mean over %.3g..%.3g s): target %.5g, in %s, out %s m2/s"
              % (window[0], window[1], q, f(out["discharge_in_m2s"]), f(out["discharge_out_m2s"])))
    for st, info in out["levels"].items():
        extra = ""
        if "head_over_crest_mean_m" in info:
            extra += ", head over crest %s m" % f(info["head_over_crest_mean_m"], "%.4f")
        if "depth_mean_m" in info:
            extra += ", depth %s m" % f(info["depth_mean_m"], "%.4f")
        print("  %-10s surface %s m%s" % (st, f(info["surface_mean_m"], "%.4f"), extra))
    if steady:
        print("  steady: upstream level within %.2g m of its mean from %s s; outflow within 2%% of q"
              " from %s s" % (steady["level_tolerance_m"], f(steady["level_steady_from_s"], "%.3g"),
                              f(steady["outflow_within_2pct_from_s"], "%.3g")))

    rc = 0
    if opts["balance"] is not None:
        e = bal.get("error_rel_V_first")
        if e is None or not abs(e) <= opts["balance"]:
            print("CHECK FAILED: water balance error %s of V > %g" % (e, opts["balance"]))
            rc = 1
        else:
            print("check: water balance error %.3g of V <= %g" % (abs(e), opts["balance"]))
    if opts["continuity"] is not None:
        c = out["continuity_sum_local_max"]
        if c is None or not c <= opts["continuity"] or not math.isfinite(c):
            print("CHECK FAILED: continuity 'sum local' %s > %g" % (c, opts["continuity"]))
            rc = 1
        else:
            print("check: continuity 'sum local' %.3g <= %g" % (c, opts["continuity"]))
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv))
