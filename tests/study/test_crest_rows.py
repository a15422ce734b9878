"""The row-by-row head reader (study/crest_rows.py) on synthetic frames whose heads are known:
rows of particles gliding over a flat wall at their own speeds, one of them losing head
linearly along the way, one id recycled from the outlet to the inlet."""
import math
import tempfile
import unittest

import numpy as np

from study import crest_rows
from study.scenes import G, RHO

DL = 0.005
SURFACE = 0.05  # the pressure is hydrostatic below it


def frames(speeds, times, lossy_row=None, loss_per_m=0.0, recycle=None):
    """Rows j = 0.. at y = (j + 1/2) DL over a wall layer at y = -DL/2 (the wall line y = 0),
    three particles a row starting at x = -0.12, -0.10, -0.08, each moving at its row's speed;
    in lossy_row the pressure falls by rho g loss_per_m per metre travelled past x = -0.06.
    recycle = (id, t): that particle jumps back to x = -0.2 from time t on."""
    out = []
    walls_x = np.arange(-0.15, 0.15, DL)
    for t in times:
        x, y, u, v, p, kind, ids, surface = [], [], [], [], [], [], [], []
        for wx in walls_x:
            x.append(wx); y.append(-0.5 * DL); u.append(0.0); v.append(0.0); p.append(0.0)
            kind.append(1); ids.append(100000 + len(ids)); surface.append(0.0)
        pid = 0
        for j, U in enumerate(speeds):
            yj = (j + 0.5) * DL
            for x0 in (-0.12, -0.10, -0.08):
                xj = x0 + U * t
                if recycle and pid == recycle[0] and t >= recycle[1]:
                    xj = -0.2 + U * (t - recycle[1])
                pj = RHO * G * (SURFACE - yj)
                if j == lossy_row:
                    pj -= RHO * G * loss_per_m * max(0.0, xj + 0.06)
                x.append(xj); y.append(yj); u.append(U); v.append(0.0); p.append(pj)
                kind.append(0); ids.append(pid); surface.append(1.0 if j == len(speeds) - 1 else 0.0)
                pid += 1
        out.append((t, {k: np.array(a, dtype=float if k not in ("kind", "id") else int)
                        for k, a in zip(("x", "y", "u", "v", "p", "kind", "id", "surface"),
                                        (x, y, u, v, p, kind, ids, surface))}))
    return out


class RowHeads(unittest.TestCase):
    def test_each_row_keeps_its_own_head_and_the_bed_comes_from_the_walls(self):
        speeds = [0.5, 0.7, 0.9]
        fr = frames(speeds, np.arange(0.0, 0.40, 0.004))
        res = crest_rows.row_heads(fr, DL, x0=0.0, stations=(-0.06, -0.02, 0.0, 0.03))
        self.assertAlmostEqual(res["bed_m"], 0.0, places=12)
        self.assertEqual([r["row"] for r in res["rows"]], [0, 1, 2])
        for r, U in zip(res["rows"], speeds):
            self.assertEqual(r["particles"], 3)
            # y + p/(rho g) = SURFACE for every row: the head is the surface plus the speed's
            for h in r["head_m"]:
                self.assertAlmostEqual(h, SURFACE + U * U / (2 * G), places=9)
            self.assertAlmostEqual(r["speed_ms"][2], U, places=9)
        self.assertAlmostEqual(res["rows"][2]["surface_fraction"][2], 1.0)
        self.assertLess(res["largest_interpolation_m"], DL)

    def test_a_row_that_loses_head_shows_where(self):
        fr = frames([0.6, 0.6], np.arange(0.0, 0.40, 0.004), lossy_row=0, loss_per_m=0.25)
        st = (-0.08, -0.04, 0.0, 0.04)
        res = crest_rows.row_heads(fr, DL, x0=0.0, stations=st)
        lossy, kept = res["rows"]
        base = SURFACE + 0.36 / (2 * G)
        for s, h in zip(st, lossy["head_m"]):
            self.assertAlmostEqual(h, base - 0.25 * max(0.0, s + 0.06), places=9)
        for h in kept["head_m"]:
            self.assertAlmostEqual(h, base, places=9)

    def test_a_recycled_id_counts_once_and_an_uncrossed_station_is_nan(self):
        # particle 0 (row 0, from x = -0.12 at 0.5 m/s) crosses x0 = 0 at t = 0.24 and is
        # recycled to x = -0.2 at t = 0.30: its second pass does not reach x0 in the window
        fr = frames([0.5], np.arange(0.0, 0.40, 0.004), recycle=(0, 0.30))
        res = crest_rows.row_heads(fr, DL, x0=0.0, stations=(-0.10, 0.0, 0.5))
        (row,) = res["rows"]
        self.assertEqual(row["particles"], 3)
        self.assertEqual(row["counts"][1], 3)
        self.assertTrue(math.isnan(row["head_m"][2]))
        self.assertIn("| 0 | 3 |", crest_rows.render(res))

    def test_bad_input_exits_2_with_the_folder_named(self):
        with tempfile.TemporaryDirectory() as d:
            self.assertEqual(crest_rows.main([d, "--spacing", "0.005", "--window", "0", "1"]), 2)
            self.assertEqual(crest_rows.main([d, "--window", "0", "1"]), 2)  # no summary.json


if __name__ == "__main__":
    unittest.main()
