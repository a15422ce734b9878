"""The wall law in a uniform open channel (issue 3): mpsCases/channel.toml tilted so that
gravity balances the log-law wall shear of its inflow (S = u_tau^2 / (g h), u_tau from the
log law at the first particle row for U = 0.5 m/s: 0.0265 m/s), run with and without
`wall_law`; the time-mean velocity of each particle row over x = 1.0-1.4 m and 6-8 s as
u+ = u / u_tau against (1/kappa) ln(y+) + C+, with u_tau = sqrt(g S h) from the momentum
balance of the uniform flow (not from the wall law itself).

    /usr/bin/python3 -m study.wall_law_profile RUN_WITH RUN_WITHOUT G_X
(scripts/wall-law-profile runs both cases with gravity [G_X, -9.81] and calls this)."""
import json
import math
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

NU, KAPPA, C_PLUS, G = 1.0e-6, 0.41, 5.2, 9.81
X_RANGE, WINDOW = (1.0, 1.4), (6.0, 8.0)   # m, s


def frames_in_window(run):
    """The particle files of particles.pvd whose time lies in WINDOW."""
    collection = ET.parse(f"{run}/particles.pvd").getroot()
    eps = 1e-3  # a frame is written at the first step at or past its time (within a step)
    return [f"{run}/{d.get('file')}" for d in collection.iter("DataSet")
            if WINDOW[0] - eps <= float(d.get("timestep")) <= WINDOW[1] + eps]


def row_means(run, dl):
    rows, tops = {}, []
    for f in frames_in_window(run):
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(f)
        r.Update()
        out = r.GetOutput()
        xy = vtk_to_numpy(out.GetPoints().GetData())
        kind = vtk_to_numpy(out.GetPointData().GetArray("kind"))
        u = vtk_to_numpy(out.GetPointData().GetArray("velocity"))[:, 0]
        fluid = (kind == 0) & (xy[:, 0] > X_RANGE[0]) & (xy[:, 0] < X_RANGE[1])
        tops.append(xy[fluid, 1].max())
        for row in range(1, 12):
            sel = fluid & (np.abs(xy[:, 1] - row * dl) < dl / 2)
            rows.setdefault(row, []).extend(u[sel].tolist())
    if not tops:
        sys.exit(f"wall_law_profile: {run}: no output frames in {WINDOW[0]:g}-{WINDOW[1]:g} s")
    return {k: float(np.mean(v)) for k, v in rows.items() if v}, float(np.mean(tops)) + dl / 2


def main(with_law, without_law, g_x):
    slope = g_x / G
    for label, run in (("wall_law = true", with_law), ("wall_law = false", without_law)):
        with open(f"{run}/summary.json") as f:
            dl = json.load(f)["spacing"]
        u, depth = row_means(run, dl)
        u_tau = math.sqrt(G * slope * depth)
        print(f"{label}: depth {depth:.4f} m, u_tau (momentum balance) {u_tau:.4f} m/s")
        print("  row   y+     u [m/s]  u+     log law  u+ - log law")
        for row in range(1, 6):
            y_plus = row * dl * u_tau / NU
            u_plus = u[row] / u_tau
            law = math.log(y_plus) / KAPPA + C_PLUS
            print(f"  {row:3d} {y_plus:6.0f}   {u[row]:.4f}  {u_plus:5.2f}  {law:5.2f}    {u_plus - law:+.2f}")
        print("  rows 6-10 u:", " ".join(f"{u[r]:.3f}" for r in range(6, 11) if r in u))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]))
