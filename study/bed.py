"""The bed under a scene's water, from its geometry (`wcmps geometry CASE --csv`, or the
[[walls]] of a case without a [bed]), never from the wall particles' positions: wall
particles may sit on the bed or half a spacing behind it."""
import io
import subprocess
import tomllib

import numpy as np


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
