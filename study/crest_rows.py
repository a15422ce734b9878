"""Where a run loses head, row by row: fluid particles followed by id through a run's frames.

Those that cross the section x0 once (in the flow's direction) are grouped by their height
above the bed there (row k: k dl to (k + 1) dl above the bed), and each
one's head E = (y - bed) + p / (rho g) + |u|^2 / 2g is read where its path crosses each
station, linearly between the two frames that bracket the crossing. A row whose E falls
along the way loses head there; rows that keep it are inviscid in effect (mpsCases/README.md,
"Where the head goes"). Needs frames close enough that a particle moves less than a few
spacings between them (`--set time.output_interval=0.004` at 1 m/s and 5 mm); the table says
how far the crossings were interpolated.

    scripts/crest-rows RUN_DIR --window T0 T1 [--spacing DL] [--x0 0] [--stations X ...] [--bed-y Y] [--json F]
"""
from pathlib import Path
import argparse
import json
import math
import sys
import warnings
import xml.etree.ElementTree as ET

import numpy as np

from .run_files import frames_in, read_vtp
from .scenes import G, RHO

FLUID = 0
SOLID = (1, 2)
DEFAULT_STATIONS = (-0.10, -0.06, -0.04, -0.03, -0.02, -0.01, 0.0, 0.02, 0.04)


def frames_of(run_dir, window):
    """[(time, frame)] of particles.pvd inside window, in time order, ids and flags read too."""
    return [(t, read_vtp(p, with_ids=True)) for t, p in frames_in(run_dir, window)]


def bed_height(frames, dl, x0):
    """The wall line at x0 in the default (geometry) wall layout: the highest wall particle
    within dl/2 of x0 plus dl/2, its first layer lying dl/2 behind the wall line (the paper's
    bed_line layout puts it on the line: pass bed_y)."""
    _, f = frames[0]
    sel = ((f["kind"] == SOLID[0]) | (f["kind"] == SOLID[1])) & (np.abs(f["x"] - x0) < 0.5 * dl)
    if not sel.any():
        raise ValueError(f"no wall particle within dl/2 of x = {x0}")
    return float(f["y"][sel].max()) + 0.5 * dl


def trajectories(frames):
    """{id: array of rows (t, x, y, u, v, p, surface)} of fluid particles, in time order."""
    out = {}
    for t, f in frames:
        fl = np.nonzero(f["kind"] == FLUID)[0]
        for j in fl:
            out.setdefault(int(f["id"][j]), []).append(
                (t, f["x"][j], f["y"][j], f["u"][j], f["v"][j], f["p"][j], f["surface"][j]))
    return {k: np.array(v) for k, v in out.items()}


def passes(track, dl):
    """A trajectory cut where its id was recycled (a jump of more than 10 dl between frames)."""
    jumps = np.nonzero(np.hypot(np.diff(track[:, 1]), np.diff(track[:, 2])) > 10.0 * dl)[0]
    return np.split(track, jumps + 1)


def crossing(track, x):
    """The state row (t, x, y, u, v, p, surface) interpolated where the path first crosses x
    going downstream, and the distance interpolated over; None when it does not cross."""
    xs = track[:, 1]
    idx = np.nonzero((xs[:-1] < x) & (xs[1:] >= x))[0]
    if len(idx) == 0:
        return None
    i = idx[0]
    w = (x - xs[i]) / (xs[i + 1] - xs[i])
    state = (1.0 - w) * track[i] + w * track[i + 1]
    gap = float(math.hypot(xs[i + 1] - xs[i], track[i + 1, 2] - track[i, 2]))
    return state, gap


def row_heads(frames, dl, x0=0.0, stations=DEFAULT_STATIONS, bed_y=None, rho=RHO, g=G):
    """Per row at x0: particles, and at each station the mean head, height, speed, pressure
    and free-surface fraction of those particles (NaN where none crossed it)."""
    bed = bed_height(frames, dl, x0) if bed_y is None else bed_y
    rows = {}
    largest_gap = 0.0
    for track in trajectories(frames).values():
        for seg in passes(track, dl):
            if len(seg) < 2:
                continue
            xs = seg[:, 1]
            if np.count_nonzero((xs[:-1] < x0) & (xs[1:] >= x0)) != 1:
                continue  # not a single clean passage of x0
            at0, _ = crossing(seg, x0)
            row = int(math.floor((at0[2] - bed) / dl))
            values = []
            for s in stations:
                c = crossing(seg, s)
                if c is None:
                    values.append((math.nan,) * 5)
                    continue
                st, gap = c
                largest_gap = max(largest_gap, gap)
                speed = math.hypot(st[3], st[4])
                head = (st[2] - bed) + st[5] / (rho * g) + speed * speed / (2.0 * g)
                values.append((head, st[2] - bed, speed, st[5], st[6]))
            rows.setdefault(row, []).append(values)
    table = []
    for row in sorted(rows):
        a = np.array(rows[row], dtype=float)  # particles x stations x 5
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", category=RuntimeWarning)  # a station no particle crossed
            mean = np.nanmean(a, axis=0)
        counts = np.sum(~np.isnan(a[:, :, 0]), axis=0)
        table.append({"row": row, "particles": int(a.shape[0]), "counts": counts.tolist(),
                      "head_m": mean[:, 0].tolist(), "height_m": mean[:, 1].tolist(),
                      "speed_ms": mean[:, 2].tolist(), "p_pa": mean[:, 3].tolist(),
                      "surface_fraction": mean[:, 4].tolist()})
    return {"x0_m": x0, "bed_m": bed, "spacing_m": dl, "stations_m": list(stations),
            "frames": len(frames), "largest_interpolation_m": largest_gap, "rows": table}


def render(res):
    st = res["stations_m"]
    head = ["row at x0", "particles"] + [f"E at {s:+.3f}" for s in st]
    lines = [f"Heads [m] above the bed at x0 = {res['x0_m']} m "
             f"(y = {res['bed_m']:+.4f} m), {res['frames']} frames; crossings interpolated over "
             f"at most {res['largest_interpolation_m'] / res['spacing_m']:.1f} spacings.", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in res["rows"]:
        cells = [str(r["row"]), str(r["particles"])] + ["" if math.isnan(v) else f"{v:.4f}" for v in r["head_m"]]
        lines.append("| " + " | ".join(cells) + " |")
    i0 = min(range(len(st)), key=lambda i: abs(st[i] - res["x0_m"]))
    lines += ["", f"At x = {st[i0]:+.3f}: row, height above the bed [m], speed [m/s], p [Pa], "
              "free-surface fraction", ""]
    for r in res["rows"]:
        lines.append(f"  {r['row']:2d}  {r['height_m'][i0]:+.4f}  {r['speed_ms'][i0]:.3f}  "
                     f"{r['p_pa'][i0]:7.1f}  {r['surface_fraction'][i0]:.2f}")
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(prog="crest-rows", description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--spacing", type=float, help="the run's particle spacing [m] (default: summary.json's)")
    ap.add_argument("--window", type=float, nargs=2, required=True, metavar=("T0", "T1"))
    ap.add_argument("--x0", type=float, default=0.0, help="the section the rows are taken at [m]")
    ap.add_argument("--stations", type=float, nargs="+", default=list(DEFAULT_STATIONS))
    ap.add_argument("--bed-y", type=float, help="the bed's height at x0 [m] (default: from the wall particles)")
    ap.add_argument("--json", help="also write the table as JSON here")
    a = ap.parse_args(argv)
    if a.spacing is None:
        try:
            a.spacing = float(json.loads((Path(a.run_dir) / "summary.json").read_text())["spacing"])
        except (OSError, ValueError, KeyError) as e:
            print(f"crest-rows: {a.run_dir}/summary.json: no spacing ({e}); pass --spacing", file=sys.stderr)
            return 2
    try:
        frames = frames_of(a.run_dir, a.window)
    except (OSError, ET.ParseError) as e:
        print(f"crest-rows: {a.run_dir}: cannot read particles.pvd: {e}", file=sys.stderr)
        return 2
    if len(frames) < 2:
        print(f"crest-rows: {a.run_dir}: fewer than two frames in {a.window}", file=sys.stderr)
        return 2
    try:
        res = row_heads(frames, a.spacing, a.x0, a.stations, bed_y=a.bed_y)
    except ValueError as e:
        print(f"crest-rows: {a.run_dir}: {e}", file=sys.stderr)
        return 2
    sys.stdout.write(render(res))
    if a.json:
        Path(a.json).write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
