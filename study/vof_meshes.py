"""Staircase (cartesian) against body-fitted interFoam, side by side, from two studies'
runs.csv: `scripts/study S --methods vof` (body-fitted where the canary passes) into one
results folder and `scripts/study S --methods vof --vof-mesh cartesian` into another.

    python3 -m study.vof_meshes --body results --stair results-cartesian S [S ...] > table.md

Per scene and level: cells, steps, CPU s, C = q/H_e^1.5 or the upstream depth, the free
surface RMSE against the reference (nappe / surface), the bed pressure RMSE against its
stand-in, the crest profile's change to the next finer level of the same mesh type, the
water balance error and the discharges in/out of the body-fitted run's summary.
"""
import argparse
import csv
import json
import sys
from pathlib import Path


def rows_of(folder, scene):
    p = Path(folder) / scene / "runs.csv"
    if not p.is_file():
        return {}
    with open(p) as f:
        return {r["level"]: r for r in csv.DictReader(f) if r["method"] == "vof"}


def num(r, *keys):
    for k in keys:
        v = r.get(k) if r else None
        if v not in (None, ""):
            try:
                return float(v)
            except ValueError:
                return None
    return None


def pick(r, prefix, suffix):
    """The first column prefix*suffix of a row (the curve names differ by scene)."""
    for k in sorted(r or {}):
        if k.startswith(prefix) and k.endswith(suffix) and r[k] not in (None, ""):
            return float(r[k])
    return None


def fmt(v, spec):
    return "–" if v is None else format(v, spec)


def summary(folder, scene, run):
    p = Path(folder) / scene / "runs" / run / "case" / "postProcessing" / "summary.json"
    try:
        return json.loads(p.read_text())
    except (OSError, ValueError):
        return {}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--body", default="results")
    ap.add_argument("--stair", default="results-cartesian")
    ap.add_argument("scenes", nargs="+")
    a = ap.parse_args(argv)
    out = ["| scene | level | mesh | cells | steps | CPU [s] | C (upstream head [m]) or upstream depth [m] | "
           "surface RMSE vs ref [mm] | bed p RMSE vs stand-in [Pa] | crest \\|u\\| self RMSE | "
           "water balance (of throughflow) | q in / out [m²/s] | status |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for scene in a.scenes:
        body, stair = rows_of(a.body, scene), rows_of(a.stair, scene)
        for level in ("coarse", "medium", "fine"):
            for label, rows, folder in (("body-fitted", body, a.body), ("staircase", stair, a.stair)):
                r = rows.get(level)
                if r is None:
                    continue
                s = summary(folder, scene, r["run"])
                c = num(r, "hyd.discharge_coefficient")
                hy = (f"{fmt(c, '.3f')} (H {fmt(num(r, 'hyd.head_m'), '.4f')})" if c is not None
                      else fmt(num(r, "hyd.upstream_depth_m"), ".4f"))
                surf = pick(r, "ref.", "_elevation.rmse")
                bal = (s.get("water_balance") or {}).get("error_rel_throughflow")
                out.append("| " + " | ".join([
                    scene, level, label, r.get("size") or "–", r.get("steps") or "–",
                    fmt(num(r, "cpu_s"), ".0f"), hy,
                    fmt(surf * 1e3 if surf is not None else None, ".1f"),
                    fmt(pick(r, "ref.bed", ".rmse"), ".0f"),
                    fmt(pick(r, "self.crest", ".rmse"), ".3f"),
                    fmt(bal, ".2g"),
                    f"{fmt(s.get('discharge_in_m2s'), '.4f')} / {fmt(s.get('discharge_out_m2s'), '.4f')}",
                    r.get("status", "")]) + " |")
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
