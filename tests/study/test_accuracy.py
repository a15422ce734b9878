"""The accuracy battery's metrics (study/metrics.py) on small synthetic particle frames
whose answer is known, so that a wrong metric fails here; and the battery's plan, run
names and table. One end-to-end test runs the reduced battery on a few steps."""
import math
import tomllib
import unittest

import numpy as np

from helpers import WCMPS, TempDir, need_compare, need_wcmps
from study import accuracy as acc
from study import accuracy_table
from study import bed as bedmod
from study import metrics
from study import run_files
from study.common import ROOT
from study.runner import Context
from study.scenes import G, RHO, discharge_coefficient, energy_head, load_scene, wes_coefficient


def frame(x, y, u=None, v=None, p=None, kind=None):
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = x.size
    z = np.zeros(n)
    return {"x": x, "y": y, "u": z if u is None else np.asarray(u, float),
            "v": z if v is None else np.asarray(v, float),
            "p": z if p is None else np.asarray(p, float),
            "kind": np.zeros(n, int) if kind is None else np.asarray(kind, int)}


def lattice(x0, x1, y0, rows, dl, dy=None):
    """Particles at x0 + (i + 1/2) dl, y0 + (k + 1/2) dy."""
    dy = dl if dy is None else dy
    xs = x0 + (np.arange(int(round((x1 - x0) / dl))) + 0.5) * dl
    ys = y0 + (np.arange(rows) + 0.5) * dy
    X, Y = np.meshgrid(xs, ys)
    return X.ravel(), Y.ravel()


def with_walls(fr, bed_y, dl, offset):
    """Add a row of wall particles (kind 1) at bed_y - offset: the metrics must ignore it."""
    wx = np.arange(-1.0, 1.0, dl)
    out = {k: np.concatenate([fr[k], np.full(wx.size, 0.0 if k != "kind" else 1)])
           for k in ("u", "v", "p", "kind")}
    out["x"] = np.concatenate([fr["x"], wx])
    out["y"] = np.concatenate([fr["y"], np.full(wx.size, bed_y - offset)])
    out["kind"] = out["kind"].astype(int)
    return out


class Hydrostatic(unittest.TestCase):
    dl = 0.02

    def tank(self, bias_pa):
        """25 rows over the floor y = 0 (surface S = 0.5): p = rho g (S - y) + bias."""
        x, y = lattice(0.0, 1.0, 0.0, 25, self.dl)
        return frame(x, y, p=RHO * G * (0.5 - y) + bias_pa)

    def test_exact_field_has_no_error(self):
        frames = [(t, self.tank(0.0)) for t in (1.5, 1.6, 1.7)]
        m = metrics.hydrostatic_metrics(frames, self.dl, 0.0, 0.2, 0.8)
        self.assertAlmostEqual(m["surface_m"], 0.5, places=12)
        self.assertAlmostEqual(m["depth_m"], 0.5, places=12)
        for f in ("0.25", "0.5", "0.75"):
            self.assertAlmostEqual(m["levels"][f]["error_pct_local"], 0.0, places=9)
            self.assertAlmostEqual(m["levels"][f]["std_pct_rhogH"], 0.0, places=9)
        self.assertAlmostEqual(m["levels"]["0.25"]["y_m"], 0.375)

    def test_weight_above_is_rho_g_depth_on_the_lattice(self):
        # each particle a dl x dl cell: the weight above y is rho g (S - y) at any y,
        # a row's centre or between rows, and the exact field has no error against it
        fr = self.tank(0.0)
        for y0 in (0.375, 0.25, 0.1234):
            self.assertAlmostEqual(metrics.weight_above(fr, y0, self.dl, 0.2, 0.8), RHO * G * (0.5 - y0), places=6)
        m = metrics.hydrostatic_metrics([(0.0, fr)], self.dl, 0.0, 0.2, 0.8)
        for f in ("0.25", "0.5", "0.75"):
            self.assertAlmostEqual(m["levels"][f]["error_pct_weight"], 0.0, places=6)

    def test_weight_does_not_see_a_squeezed_top_row(self):
        # the top row 0.2 dl lower: S (top + dl/2) drops by 0.2 dl, the weight above does not
        fr = self.tank(0.0)
        top = fr["y"] > fr["y"].max() - 1e-9
        fr["y"][top] -= 0.2 * self.dl
        self.assertAlmostEqual(metrics.free_surface(fr, self.dl, 0.2, 0.8), 0.5 - 0.2 * self.dl, places=9)
        self.assertAlmostEqual(metrics.weight_above(fr, 0.25, self.dl, 0.2, 0.8), RHO * G * 0.25, places=6)

    def test_bias_and_std(self):
        # frame biases 100 and 300 Pa: mean error 200 Pa, std 100 Pa
        frames = [(1.5, self.tank(100.0)), (1.6, self.tank(300.0))]
        m = metrics.hydrostatic_metrics(frames, self.dl, 0.0, 0.2, 0.8)
        rgh = RHO * G * 0.5
        for f, frac in (("0.25", 0.25), ("0.5", 0.5), ("0.75", 0.75)):
            lv = m["levels"][f]
            self.assertAlmostEqual(lv["error_pct_local"], 100 * 200 / (frac * rgh), places=6)
            self.assertAlmostEqual(lv["error_pct_rhogH"], 100 * 200 / rgh, places=6)
            self.assertAlmostEqual(lv["std_pct_rhogH"], 100 * 100 / rgh, places=6)

    def test_odd_even_rows_cancel(self):
        # a row-alternating pressure +-10 % of rho g H about the exact field: no bias
        fr = self.tank(0.0)
        k = np.round(fr["y"] / self.dl - 0.5).astype(int)
        fr["p"] = fr["p"] + np.where(k % 2 == 0, 1.0, -1.0) * 0.1 * RHO * G * 0.5
        m = metrics.hydrostatic_metrics([(0.0, fr)], self.dl, 0.0, 0.2, 0.8)
        for f in ("0.25", "0.5", "0.75"):
            self.assertAlmostEqual(m["levels"][f]["error_pct_rhogH"], 0.0, places=6)

    def test_wall_particles_and_walls_are_ignored(self):
        fr = with_walls(self.tank(0.0), 0.0, self.dl, 0.5 * self.dl)
        fr["p"][fr["kind"] == 1] = 1e6
        m = metrics.hydrostatic_metrics([(0.0, fr)], self.dl, 0.0, 0.2, 0.8)
        self.assertAlmostEqual(m["levels"]["0.75"]["error_pct_local"], 0.0, places=9)

    def test_surface_from_interior_columns(self):
        x, y = lattice(0.0, 1.0, 0.0, 25, self.dl)
        y = y + np.where(x < 0.1, 0.2, 0.0)     # a wall-side bump outside the interior lines
        self.assertAlmostEqual(metrics.free_surface(frame(x, y), self.dl, 0.2, 0.8), 0.5)

    def test_floor_and_extent_of_the_tank_case(self):
        with open(ROOT / "mpsCases" / "hydrostatic.toml", "rb") as f:
            case = tomllib.load(f)
        self.assertEqual(bedmod.tank_extent(case), (0.0, 1.0))
        self.assertAlmostEqual(float(bedmod.walls_floor(case)(0.5)), 0.0)


class DamBreak(unittest.TestCase):
    dl = 0.02

    def test_front_skips_lone_spray(self):
        x, y = lattice(0.0, 1.4, 0.0, 5, self.dl)
        fr = frame(np.r_[x, 2.5], np.r_[y, 0.05])
        self.assertAlmostEqual(metrics.front_position(fr, self.dl, 0.0), 1.4, places=9)
        self.assertAlmostEqual(metrics.front_position(fr, self.dl, -0.1), 1.5, places=9)

    def test_z_star_at_t_star(self):
        # front x = 1 + 2 t (m), frames every 0.02 s
        frames = []
        for t in np.arange(0.0, 1.0, 0.02):
            x, y = lattice(0.0, 1.0 + 2.0 * t, 0.0, 3, self.dl)
            # the lattice rounds its width to whole spacings; shift it to the exact front
            x = x + (1.0 + 2.0 * t - (x.max() + 0.5 * self.dl))
            frames.append((float(t), frame(x, y)))
        m = metrics.dambreak_metrics(frames, self.dl, 0.0, 1.0, x_end=4.0)
        s = math.sqrt(2 * G / 1.0)
        for T in (0.5, 1.0, 2.0):
            t = T / s
            self.assertAlmostEqual(m["Z_star"][f"{T:g}"], 1.0 + 2.0 * t, places=6)
        # the front reaches x = 4 m at t = 1.5 s, past the last frame: T* beyond is NaN
        self.assertTrue(math.isnan(m["Z_star"]["3"]) or m["Z_star"]["3"] <= 4.0)


class Ogee(unittest.TestCase):
    dl = 0.005

    def bed(self):
        # flat approach at -0.075, vertical face at x = -0.0141, crest y = -x^2 / (2 R)
        xs = np.linspace(-0.0141, 0.05, 100)
        pts = [[-0.25, -0.075], [-0.0141, -0.075]] + [[x, -x * x / 0.05] for x in xs]
        return bedmod.Bed(pts)

    def test_bed_envelope(self):
        b = self.bed()
        self.assertAlmostEqual(float(b(-0.125)), -0.075)
        self.assertAlmostEqual(float(b(0.0)), 0.0, places=5)
        self.assertAlmostEqual(float(b(0.02)), -0.008, places=5)

    def test_gauge_reuses_energy_head_and_discharge_coefficient(self):
        g = metrics.gauge_metrics(0.05, -0.125, 0.031, self.bed(), 0.05)
        self.assertAlmostEqual(g["H_e_m"], energy_head(0.05, 0.031, 0.075))
        self.assertAlmostEqual(g["H_e_m"], 0.05 + (0.031 / 0.125) ** 2 / (2 * G))
        self.assertAlmostEqual(g["C"], discharge_coefficient(0.05, 0.031, 0.075))
        self.assertAlmostEqual(g["C_wes"], 2.20 * (g["H_e_m"] / 0.05) ** 0.12)
        self.assertAlmostEqual(g["C_error_pct"], 100 * (g["C"] / g["C_wes"] - 1))
        # at the design head the WES coefficient is 2.20 and q = 2.2 H_d^1.5 scores 0 %
        self.assertAlmostEqual(wes_coefficient(0.05, 0.05), 2.20)
        hd = 0.05
        q = 2.2 * hd ** 1.5
        eta = hd
        for _ in range(60):
            eta = hd - (q / (eta + 0.075)) ** 2 / (2 * G)
        g = metrics.gauge_metrics(eta, -0.125, q, self.bed(), hd)
        self.assertAlmostEqual(g["H_e_over_H_d"], 1.0, places=9)
        self.assertAlmostEqual(g["C_error_pct"], 0.0, places=6)

    def crest_frame(self, first_row, dy=None, speeds=(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)):
        """Columns over the crest bed y_b(x), rows at y_b + first_row + k dy, speed by row."""
        dy = self.dl if dy is None else dy
        b = self.bed()
        xs = (np.arange(-6, 6) + 0.5) * self.dl
        X, K = np.meshgrid(xs, np.arange(len(speeds)))
        X, K = X.ravel(), K.ravel()
        Y = b(X) + first_row + K * dy
        U = np.asarray(speeds)[K]
        return frame(X, Y, u=U * 0.6, v=-U * 0.8)

    def test_crest_row_either_layout(self):
        b = self.bed()
        for first in (0.5 * self.dl, 1.0 * self.dl):      # wall Δl/2 behind the bed / on it
            fr = with_walls(self.crest_frame(first), 0.0, self.dl, first)
            speed, y, h, n = metrics.crest_bottom_row([(0.0, fr)], self.dl, b)
            self.assertAlmostEqual(speed, 1.0)
            self.assertAlmostEqual(h, first)
            self.assertEqual(n, 2)      # two columns within 0.75 Δl of x = 0

    def test_area_fraction(self):
        b = self.bed()
        # cells filling the bed-to-surface strip exactly: fraction 1
        fr = with_walls(self.crest_frame(0.5 * self.dl), 0.0, self.dl, 0.5 * self.dl)
        self.assertAlmostEqual(metrics.area_fraction([(0.0, fr)], self.dl, b), 1.0, delta=0.01)
        # rows 1.25 Δl apart (bulked): N dl^2 over the larger area, 0.8 in the limit
        fr = self.crest_frame(0.625 * self.dl, dy=1.25 * self.dl, speeds=[1.0] * 20)
        self.assertAlmostEqual(metrics.area_fraction([(0.0, fr)], self.dl, b), 0.8, delta=0.01)
        # the paper layout (first row 1 Δl above the bed): 1 from bed + Δl/2
        fr = self.crest_frame(1.0 * self.dl, speeds=[1.0] * 8)
        self.assertAlmostEqual(metrics.area_fraction([(0.0, fr)], self.dl, b, bed_offset=0.5 * self.dl),
                               1.0, delta=0.01)
        self.assertLess(metrics.area_fraction([(0.0, fr)], self.dl, b), 0.96)


    def test_volume_surface(self):
        b = bedmod.Bed([[-1, -0.075], [1, -0.075]])
        dl = self.dl
        hw = 8 * dl
        xs = (np.arange(-10, 10) + 0.5) * dl - 0.125
        # ten full rows from the bed: the volume's surface is bed + 10 Δl, as the top particle's
        X, K = np.meshgrid(xs, np.arange(10))
        Y = -0.075 + (K + 0.5) * dl
        fr = frame(X.ravel(), Y.ravel())
        self.assertAlmostEqual(metrics.volume_surface([(0.0, fr)], dl, b, -0.125, hw), -0.075 + 10 * dl)
        # the lattice drifted by 0.3 Δl: the window still reads 10 Δl (a 4 Δl hard strip
        # would count whole columns in or out)
        fr = frame(X.ravel() + 0.3 * dl, Y.ravel())
        self.assertAlmostEqual(metrics.volume_surface([(0.0, fr)], dl, b, -0.125, hw), -0.075 + 10 * dl,
                               delta=0.01 * dl)
        # compressed by 1 % (p = 0.01 ρ₀c₀²): the water's volume, and its surface, 1 % lower
        c0 = 20.0
        fr = frame(X.ravel(), Y.ravel())
        fr["p"] = np.full(X.size, 0.01 * 1000.0 * c0 * c0)
        self.assertAlmostEqual(metrics.volume_surface([(0.0, fr)], dl, b, -0.125, hw, c0), -0.075 + 10 * dl / 1.01)
        # the top row packed to 0.8 Δl over the one below: the top particle + Δl/2 reads 0.2 Δl
        # low, the volume does not
        Y = np.where(K == 9, Y - 0.2 * dl, Y)
        fr = frame(X.ravel(), Y.ravel())
        self.assertAlmostEqual(metrics.volume_surface([(0.0, fr)], dl, b, -0.125, hw), -0.075 + 10 * dl)
        self.assertAlmostEqual(metrics.free_surface(fr, dl, -0.125 - 2 * dl, -0.125 + 2 * dl),
                               -0.075 + 9.8 * dl)


class CurvedBed(unittest.TestCase):
    def test_critical_flow_theory(self):
        self.assertAlmostEqual(metrics.critical_flow_depth(0.1115, 0.30), 0.459, delta=0.001)
        self.assertAlmostEqual(metrics.critical_flow_depth(0.0375, 0.30), 0.378, delta=0.001)
        y = metrics.critical_flow_depth(0.1115, 0.30)
        yc = (0.1115 ** 2 / G) ** (1 / 3)
        self.assertAlmostEqual(y + 0.1115 ** 2 / (2 * G * y * y), 0.30 + 1.5 * yc, places=9)

    def test_upstream_depth_from_the_bed(self):
        dl = 0.02
        bed = bedmod.Bed([[-3.0, 0.01], [0.0, 0.01]])
        x, y = lattice(-2.2, -1.2, 0.01, 22, dl)           # surface 0.01 + 0.44
        d = metrics.upstream_depth([(0.0, frame(x, y))], dl, bed, -1.9, -1.5)
        self.assertAlmostEqual(d, 0.44, places=9)


class Battery(TempDir, unittest.TestCase):
    def test_plan_budget_and_only(self):
        rows = acc.plan(["coarse", "medium", "fine"])
        got = {(s, l): run for s, _, l, run, _ in rows}
        self.assertFalse(got[("ogee60_H100", "fine")])
        self.assertTrue(got[("ogee60_H100", "medium")])
        self.assertTrue(got[("ogee45_H100", "fine")])
        self.assertNotIn(("hydrostatic", "coarse"), got)      # Δl 0.02 and 0.01 only
        self.assertNotIn(("curvedBed_q1115", "fine"), got)
        rows = acc.plan(["coarse", "medium"], only={("ogee45_Hd", "coarse")})
        self.assertEqual([(s, l) for s, _, l, run, _ in rows if run], [("ogee45_Hd", "coarse")])
        self.assertIn("--only", dict(((s, l), n) for s, _, l, _, n in rows)[("ogee45_Hd", "medium")])

    def test_overrides_name_and_key_the_runs(self):
        self.assertEqual(acc.run_name("coarse", {}), "mps_coarse")
        a = acc.run_name("coarse", {"mps.beta": "0.9"})
        b = acc.run_name("coarse", {"mps.beta": "0.95"})
        self.assertNotEqual(a, b)
        self.assertTrue(a.startswith("mps_coarse_s"))
        self.assertEqual(acc.variant_name({}), "default")
        self.assertEqual(acc.variant_name({"a": "1"}, "paper"), "paper")
        items = acc.specs([("ogee45_Hd", "ogee", "coarse", True, "")], {"mps.beta": "0.9"}, self.tmp)
        items0 = acc.specs([("ogee45_Hd", "ogee", "coarse", True, "")], {}, self.tmp)
        (spec, d), (_, d0) = items[0], items0[0]
        self.assertNotEqual(d, d0)
        self.assertIn("mps.beta=0.9", spec.inputs(Context(wcmps=__file__, compare=__file__))["sets"])

    def test_battery_sets_come_before_the_users(self):
        row = [("hydrostatic", "hydrostatic", "fine", True, "")]
        (spec, d), = acc.specs(row, {}, self.tmp)
        self.assertEqual(spec.sets["time.output_interval"], "0.025")
        self.assertNotEqual(spec.name, "mps_fine")     # never the plain case's folder
        (spec2, _), = acc.specs(row, {"time.output_interval": "0.05"}, self.tmp)
        self.assertEqual(spec2.sets["time.output_interval"], "0.05")
        self.assertNotEqual(spec2.name, spec.name)

    def test_design_head_scenes(self):
        for name, hd in (("ogee45_Hd", 0.05), ("ogee60_Hd", 0.051)):
            s = load_scene(name)
            self.assertAlmostEqual(s.discharge, 2.2 * hd ** 1.5, delta=5e-6)
            self.assertEqual(s.head_ratio(), 1.0)
            e = {x["name"]: x for x in s.expectations()}
            self.assertIn("target", e["discharge_coefficient"])
            # the still pool and the inlet depth are those of H_e = H_d
            with open(s.mps_case, "rb") as f:
                case = tomllib.load(f)
            eta = case["fluid"][0]["max"][1]
            hp = s.bed["weir_height"]
            self.assertAlmostEqual(energy_head(eta, s.discharge, hp), hd, delta=3e-4)
            self.assertAlmostEqual(case["inlet"]["depth"], eta + hp, places=6)
            self.assertIsNotNone(s.lines)
            self.assertIn('file = "refs/wes_upper_nappe_Hd1.csv"', s.lines.read_text())

    def test_render(self):
        entries = [
            {"scene": "hydrostatic", "kind": "hydrostatic", "level": "medium", "spacing_m": 0.02,
             "note": "", "status": "ok", "cpu_s": 10.0,
             "metrics": {"surface_m": 0.5, "levels": {"0.25": {"error_pct_local": 4.9, "error_pct_rhogH": 1.2, "std_pct_rhogH": 0.3}}}},
            {"scene": "ogee60_H100", "kind": "ogee", "level": "fine", "spacing_m": 0.0025,
             "note": "not run: about 220 CPU min estimated, over the 60 min budget"},
            {"scene": "ogee45_Hd", "kind": "ogee", "level": "medium", "spacing_m": 0.005,
             "note": "", "status": "ok", "cpu_s": 74.0,
             "metrics": {"gauges": {"head": metrics.gauge_metrics(0.0547, -0.125, 0.0246, bedmod.Bed([[-1, -0.075], [0, -0.075]]), 0.05)},
                         "crest_row": {"speed_ms": 0.64, "ideal_ms": 1.0, "ratio": 0.64, "y_m": 0.0054},
                         "area_fraction": 0.872, "area_fraction_bed_half": 0.924,
                         "ref": {"nappe_elevation": {"rmse": 0.00727, "kind": "surface", "reference": "USACE"}},
                         "hyd": {"discharge_coefficient": 1.86}}},
            {"scene": "damBreak", "kind": "dambreak", "level": "medium", "spacing_m": 0.02, "note": "",
             "status": "unstable", "reason": "left the domain box", "cpu_s": 112.0,
             "metrics": {"Z_star": {"1": 1.5}, "t_s": [0.0, 0.1], "front_m": [1.01, 1.12], "window_s": [0.0, 1.04]}},
            {"scene": "curvedBed_q1115", "kind": "curved", "level": "coarse", "spacing_m": 0.04, "note": "",
             "status": "ok", "cpu_s": 22.5,
             "metrics": {"upstream_depth": {"depth_m": 0.4776, "paper_m": 0.447, "theory_m": 0.4593,
                                            "error_pct_paper": 6.8, "error_pct_theory": 4.0}}}]
        md, rows = accuracy_table.render(entries, {"variant": "x", "sets": {}, "levels": ["medium"],
                                        "budget_cpu_s": 3600, "wcmps": "wcmps", "date": "now",
                                        "load_average": (1.0, 1.0, 1.0)})
        self.assertIn("+4.9", md)
        self.assertIn("not run: about 220 CPU min", md)
        self.assertIn("hydrostatic.p_error_local@0.25", [r["quantity"] for r in rows])
        self.assertIn("| ogee45_Hd | 0.005 | head | -0.125 | 0.0547 |", md)
        self.assertIn("| 7.27 |", md)                    # nappe RMSE in mm
        self.assertIn("measured on the frames before it (to t = 1.04 s)", md)
        self.assertIn("+6.8", md)
        q = {r["quantity"]: r for r in rows}
        self.assertAlmostEqual(q["ogee.nappe_rmse"]["value"], 0.00727)
        self.assertAlmostEqual(q["curved.upstream_depth_vs_theory"]["reference"], 0.4593)


class Files(TempDir, unittest.TestCase):
    def test_pvd_and_vtp_round_trip(self):
        import vtk
        from vtk.util.numpy_support import numpy_to_vtk
        run = self.tmp / "run"
        run.mkdir()
        for i, t in enumerate((0.0, 0.5, 1.0)):
            pts = vtk.vtkPoints()
            for x, y in ((0.1, 0.2), (0.3, 0.4)):
                pts.InsertNextPoint(x, y + t, 0.0)
            poly = vtk.vtkPolyData()
            poly.SetPoints(pts)
            for name, arr in (("velocity", np.array([[1.0, 2.0, 0.0], [3.0, 4.0, 0.0]])),
                              ("pressure", np.array([5.0, 6.0])), ("kind", np.array([0, 1], dtype=np.int32))):
                a = numpy_to_vtk(arr, deep=True)
                a.SetName(name)
                poly.GetPointData().AddArray(a)
            w = vtk.vtkXMLPolyDataWriter()
            w.SetFileName(str(run / f"particles_{i:06d}.vtp"))
            w.SetInputData(poly)
            w.Write()
        (run / "particles.pvd").write_text(
            '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1"><Collection>\n'
            + "".join(f'<DataSet timestep="{t}" group="" part="0" file="particles_{i:06d}.vtp"/>\n'
                      for i, t in enumerate((0.0, 0.5, 1.0))) + "</Collection></VTKFile>\n")
        fr = run_files.load_frames(run, (0.4, 1.0))
        self.assertEqual([t for t, _ in fr], [0.5, 1.0])
        self.assertAlmostEqual(fr[1][1]["y"][1], 1.4)
        self.assertEqual(list(fr[0][1]["kind"]), [0, 1])
        self.assertEqual(list(fr[0][1]["v"]), [2.0, 4.0])
        (run / "probes.csv").write_text("time,a.p,head.eta\n0,1,0.05\n1,3,0.07\n2,5,0.09\n")
        pr = run_files.read_probes(run)
        m, s = run_files.window_mean(pr, "head.eta", (1.0, 2.0))
        self.assertAlmostEqual(m, 0.08)
        self.assertAlmostEqual(s, 0.01)


class EndToEnd(TempDir, unittest.TestCase):
    def setUp(self):
        need_wcmps(self)
        need_compare(self)
        super().setUp()

    def test_bed_from_the_geometry(self):
        s = load_scene("ogee45_Hd")
        bed = bedmod.scene_bed(s, WCMPS, 0.01)
        self.assertAlmostEqual(float(bed(-0.125)), -0.075, places=6)
        self.assertAlmostEqual(float(bed(0.0)), 0.0, places=4)

    def test_measure_tiny_runs(self):
        """The battery's readers on real run folders: a few steps of ogee45_Hd (coarse) and
        of the hydrostatic tank, measured as the battery measures them."""
        from helpers import COMPARE, TINY_END, TINY_MPS_SETS
        from study.runner import execute
        from study.spec import RunSpec
        ctx = Context(wcmps=WCMPS, compare=COMPARE, nice=[])
        for name, kind, level in (("ogee45_Hd", "ogee", "coarse"), ("hydrostatic", "hydrostatic", "medium")):
            with self.subTest(name):
                s = load_scene(name)
                spec = RunSpec(s, "mps", level, sets=dict(TINY_MPS_SETS), end_time=TINY_END)
                rec = execute(spec, self.tmp / name / "runs" / spec.name, ctx)
                self.assertEqual(rec["status"], "ok", rec.get("reason"))
                m = acc.measure_run(s, kind, rec, ctx, self.tmp, log=lambda *_: None)
                if kind == "ogee":
                    g = m["gauges"]["head"]
                    # a still pool at the design level: H_e ~ H_d at the start
                    self.assertAlmostEqual(g["eta_m"], 0.048, delta=0.006)
                    self.assertTrue(0.8 < g["H_e_over_H_d"] < 1.2)
                    # (no water over the crest yet: the pool ends upstream of the apex)
                    self.assertIn("area_fraction", m)
                    self.assertIn("crest_row", m)
                    self.assertIn("nappe_elevation", m.get("ref", {}), m)
                else:
                    self.assertAlmostEqual(m["surface_m"], 0.5, delta=0.011)
                    self.assertEqual(set(m["levels"]), {"0.25", "0.5", "0.75"})
