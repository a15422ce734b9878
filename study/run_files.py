"""Reading a WC-MPS run folder: the particle frames (particles.pvd and its .vtp files) and
probes.csv, for the accuracy battery and the tools built on it."""
import csv
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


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
