"""The rating curve (study/rating.py, scripts/rating): its scenes per ogee, the WES
discharge their case files carry, the runs it plans and their cache folders, the reading of
a run as the accuracy battery reads an ogee, the table and figure from synthetic run
records, and bad input. No solver runs."""
import contextlib
import csv
import io
import json
import math
import re
import subprocess
import tomllib
import unittest
from unittest import mock

import numpy as np

from helpers import TempDir
from study import accuracy as acc
from study import bed as bedmod
from study import metrics
from study import rating
from study.common import ROOT, sets_tag
from study.scenes import G, LEVELS, discharge_coefficient, energy_head, load_scene, wes_coefficient

# The rating scenes made for it from the WES discharge (the design-head ones before them);
# the others are Table 1's (their q is the paper's, not WES's).
WES_DERIVED = ("ogee45_H050", "ogee45_H075", "ogee45_Hd", "ogee45_H150",
               "ogee60_H050", "ogee60_Hd", "ogee60_H133")
TABLE1 = ("ogee45_H133", "ogee60_H075", "ogee60_H150")


def case_of(scene):
    with open(scene.mps_case, "rb") as f:
        return tomllib.load(f)


class Scenes(unittest.TestCase):
    def test_every_head_ratio_has_a_scene_whose_name_parses(self):
        for ogee in rating.OGEES:
            with self.subTest(ogee):
                got = rating.rating_scenes(ogee)
                self.assertEqual([r for _, r in got], [0.5, 0.75, 1.0, 1.33, 1.5])
                self.assertEqual([n for n, _ in got], [f"{ogee}_H050", f"{ogee}_H075", f"{ogee}_Hd",
                                                        f"{ogee}_H133", f"{ogee}_H150"])
                for name, ratio in got:
                    s = load_scene(name)
                    self.assertEqual(s.head_ratio(), ratio, name)     # _H050 -> 0.50, _Hd -> 1
                    self.assertEqual(s.bed["type"], "wes_ogee")
                    self.assertEqual(s.family, ogee)
                    self.assertTrue(s.has_foam(), name)
                    self.assertIsNotNone(s.lines, name)
                    self.assertEqual(s.lines.name, f"{name}.toml")   # its own lines, not a sibling's
                    self.assertIn("head", s.gauges)
                self.assertEqual(rating.check_scenes(ogee, ["mps", "vof"]), [])

    def test_scene_names(self):
        self.assertEqual(rating.scene_name("ogee45", 0.5), "ogee45_H050")
        self.assertEqual(rating.scene_name("ogee60", 1.33), "ogee60_H133")
        self.assertEqual(rating.scene_name("ogee60", 1.0), "ogee60_Hd")
        with self.assertRaisesRegex(ValueError, "unknown ogee 'ogee30'"):
            rating.rating_scenes("ogee30")

    def test_a_missing_scene_is_named(self):
        with mock.patch.object(rating, "RATING_HEADS", (0.6, 1.0)):
            bad = rating.check_scenes("ogee45", ["mps"])
        self.assertEqual(len(bad), 1)
        self.assertIn("ogee45_H060", bad[0])

    def test_the_beds_and_meshes_are_the_siblings(self):
        # a head changes the water, not the weir: the same [bed] and [mesh] in each ogee
        for ogee in rating.OGEES:
            scenes = [load_scene(n) for n, _ in rating.rating_scenes(ogee)]
            for s in scenes[1:]:
                self.assertEqual(s.bed, scenes[0].bed, s.name)
                self.assertEqual(s.mesh, scenes[0].mesh, s.name)
                for f in ("blockMeshDict", "blockMeshDict.coarse", "blockMeshDict.fine"):
                    self.assertEqual((s.foam_case / "system" / f).read_text(),
                                     (scenes[0].foam_case / "system" / f).read_text(), (s.name, f))


class WesDischarge(unittest.TestCase):
    def test_formula(self):
        hd = 0.05
        self.assertAlmostEqual(rating.wes_discharge(1.0, hd), 2.20 * hd ** 1.5, places=12)
        for r in (0.5, 0.75, 1.33, 1.5):
            he = r * hd
            self.assertAlmostEqual(rating.wes_discharge(r, hd), 2.20 * r ** 0.12 * he ** 1.5, places=12)
        # C = 2.20 (H_e/H_d)^0.12: 2.024 at half the design head, 2.310 at 1.5 H_d
        self.assertAlmostEqual(wes_coefficient(0.5 * hd, hd), 2.0244, places=4)
        self.assertAlmostEqual(wes_coefficient(1.5 * hd, hd), 2.3097, places=4)

    def test_the_case_files_carry_the_wes_discharge_at_their_head(self):
        for name in WES_DERIVED:
            with self.subTest(name):
                s = load_scene(name)
                hd, hp = s.bed["design_head"], s.bed["weir_height"]
                r = s.head_ratio()
                q = rating.wes_discharge(r, hd)
                # q to 4 significant digits: within half a unit of the 4th
                self.assertLessEqual(abs(s.discharge - q), 0.5 * 10 ** (math.floor(math.log10(q)) - 3) + 1e-15)
                case = case_of(s)
                eta = case["fluid"][0]["max"][1]
                # the still pool at the level whose energy head is r H_d (eta to 0.1 mm)
                self.assertAlmostEqual(energy_head(eta, s.discharge, hp), r * hd, delta=1e-4)
                self.assertAlmostEqual(case["inlet"]["depth"], eta + hp, places=6)
                self.assertAlmostEqual(case["eos"]["u_max"], math.sqrt(2 * G * (eta + hp)), delta=0.006)
                for p in case["probes"]:
                    if p["name"].startswith("inlet"):       # the pool probes at mid-depth
                        self.assertAlmostEqual(p["position"][1], 0.5 * (eta - hp), delta=1e-4)
                # the foam case: the same discharge and pool level
                allrun = (s.foam_case / "Allrun").read_text()
                self.assertEqual(float(re.search(r"^caseDischarge=(\S+)", allrun, re.M).group(1)), s.discharge)
                sf = (s.foam_case / "system" / "setFieldsDict").read_text()
                self.assertIn(f"box (-10 -10 -1) (0 {eta:g} 1);", sf)
                inflow = (s.foam_case / "0.orig" / "include" / "inflow").read_text()
                self.assertEqual(float(re.search(r"^discharge\s+(\S+);", inflow, re.M).group(1)), s.discharge)

    def test_table1_scenes_keep_the_papers_discharge(self):
        # used as they are: the rating reads the head they reach, not the one they are named by
        self.assertEqual([load_scene(n).discharge for n in TABLE1], [0.039, 0.015, 0.0487])


class Plan(TempDir, unittest.TestCase):
    def test_runs_and_their_folders(self):
        rows = rating.plan("ogee45", ["medium", "coarse", "xcoarse"], ["mps", "vof"])
        self.assertEqual(len(rows), 5 * 2 * 3)
        self.assertEqual([r["level"] for r in rows[:3]], ["xcoarse", "coarse", "medium"])
        off = [r for r in rows if not r["run"]]
        self.assertEqual({(r["method"], r["level"]) for r in off}, {("vof", "xcoarse")})
        self.assertIn("no xcoarse mesh", off[0]["note"])
        items = rating.specs(rows, {}, self.tmp)
        self.assertEqual(len(items), 25)
        names = {(s.scene.name, s.method, s.level): (s.name, d) for s, d in items}
        # the study's and the battery's folders, so their runs are shared
        self.assertEqual(names[("ogee45_H050", "mps", "medium")],
                         ("mps_medium", self.tmp / "ogee45_H050" / "runs" / "mps_medium"))
        self.assertEqual(names[("ogee45_H150", "vof", "coarse")][0], "vof_coarse")
        for s, _ in items:
            self.assertEqual((s.threads, s.end_time), (1, None))

    def test_overrides_go_on_the_mps_runs_only(self):
        sets = {"mps.scheme": '"paper"'}
        rows = rating.plan("ogee60", ["coarse"], ["mps", "vof"])
        items = rating.specs(rows, sets, self.tmp)
        mps = [s for s, _ in items if s.method == "mps"]
        vof = [s for s, _ in items if s.method == "vof"]
        self.assertEqual(len(mps), 5)
        for s in mps:
            self.assertEqual(s.sets, sets)
            self.assertEqual(s.name, acc.run_name("coarse", sets))
            self.assertEqual(s.name, "mps_coarse_" + sets_tag(sets))   # scripts/study's name too
        for s in vof:
            self.assertEqual((s.sets, s.name), ({}, "vof_coarse"))

    def test_estimates(self):
        cpu, basis = rating.estimated_cpu("ogee45_Hd", "mps", "coarse")
        self.assertAlmostEqual(cpu, acc.MEDIUM_CPU_S["ogee45_Hd"] / 8)
        self.assertEqual(basis, "WC-MPS ogee45_Hd medium")
        # a scene the battery has not measured: its ogee's design-head scene
        cpu, basis = rating.estimated_cpu("ogee60_H133", "mps", "fine")
        self.assertAlmostEqual(cpu, acc.MEDIUM_CPU_S["ogee60_Hd"] * 8)
        self.assertIn("ogee60_Hd", basis)
        cpu, _ = rating.estimated_cpu("ogee45_H050", "vof", "medium")
        self.assertEqual(cpu, rating.VOF_MEDIUM_CPU_S["ogee45"][1])
        self.assertAlmostEqual(rating.estimated_cpu("ogee60_H050", "vof", "coarse")[0], 647.0 / 8)
        self.assertEqual(LEVELS["coarse"], 2.0)


def fake_mps_run(folder, scene, eta_window, eta_before=0.2, noise=()):
    """A run folder with probes.csv: head.eta = eta_before before the averaging window, then
    eta_window (+ the offsets of `noise` in turn); crest.eta 0.03; a record like execute's."""
    folder.mkdir(parents=True)
    a, b = scene.window
    lines = ["time,head.eta,crest.eta,inlet010.p"]
    i = 0
    for k in range(int(round(scene.end_time / 0.005)) + 1):
        t = 0.005 * k
        if t < a - 1e-9:
            eta = eta_before
        else:
            eta = eta_window + (noise[i % len(noise)] if noise else 0.0)
            i += 1
        lines.append(f"{t:.4f},{eta!r},0.03,100")
    (folder / "probes.csv").write_text("\n".join(lines) + "\n")
    return {"name": "mps_medium", "method": "mps", "level": "medium", "spacing_m": scene.spacing,
            "status": "ok", "ok": True, "output": str(folder), "target_end_s": scene.end_time,
            "cpu_s": 31.5, "wall_s": 33.0, "reused": False}


def flat_bed(scene):
    hp = scene.bed["weir_height"]
    return bedmod.Bed([[-2.0, -hp], [-0.02, -hp], [-0.0199, 0.0], [0.5, 0.0]])


class Reading(TempDir, unittest.TestCase):
    def test_mps_is_read_at_the_head_gauge_over_the_window(self):
        s = load_scene("ogee45_H050")
        rec = fake_mps_run(self.tmp / "run", s, 0.0262, noise=(0.001, -0.001))
        win = acc.window_of(s, "ogee", rec)
        p = rating.read_point(s, rec, win, flat_bed(s), {"discharge_coefficient": 1.9, "head_m": 0.0265})
        h = p["head"]
        self.assertEqual(p["head_from"], "probes.csv head.eta")
        # before the window the gauge read 0.2 m: left out (the ±1 mm noise averages out to
        # within 1 mm / the number of samples)
        eta = h["eta_m"]
        self.assertAlmostEqual(eta, 0.0262, delta=1e-5)
        q, hp, hd = 0.008002, 0.075, 0.05
        he = eta + (q / (eta + hp)) ** 2 / (2 * G)
        self.assertAlmostEqual(h["H_e_m"], he, places=12)
        self.assertAlmostEqual(h["H_e_over_H_d"], he / hd, places=12)
        self.assertAlmostEqual(h["C"], q / he ** 1.5, places=12)
        self.assertAlmostEqual(h["C_wes"], 2.20 * (he / hd) ** 0.12, places=12)
        self.assertAlmostEqual(h["C_error_pct"], 100 * (h["C"] / h["C_wes"] - 1), places=9)
        self.assertAlmostEqual(h["eta_std_m"], 0.001, delta=1e-5)
        # exactly the battery's reading of the same folder
        self.assertEqual(h, metrics.ogee_gauges(s, rec["output"], win, flat_bed(s))["head"])
        self.assertEqual(p["C_line"], 1.9)          # the surface line's, beside it
        self.assertIsNone(p["head_volume"])         # no frames: no volume reading

    def test_mps_is_read_from_the_volume_too(self):
        # a still lattice of N rows over the pool's floor around the gauge, at p = 0: the
        # window's volume per width is N dl exactly (the lattice symmetric about the gauge)
        s = load_scene("ogee45_H050")
        rec = fake_mps_run(self.tmp / "run", s, 0.0262)
        win = acc.window_of(s, "ogee", rec)
        dl, hp, rows = s.spacing, s.bed["weir_height"], 20
        x0 = s.gauges["head"]
        xs, ys = np.meshgrid(x0 + dl * np.arange(-12, 13), -hp + dl * (np.arange(rows) + 0.5))
        n = xs.size
        frame = {"x": xs.ravel(), "y": ys.ravel(), "kind": np.zeros(n, dtype=int),
                 "u": np.zeros(n), "v": np.zeros(n), "p": np.zeros(n)}
        p = rating.read_point(s, rec, win, flat_bed(s), {}, [(2.5, frame), (2.6, frame)])
        v = p["head_volume"]
        self.assertAlmostEqual(v["eta_m"], -hp + rows * dl, places=12)
        self.assertAlmostEqual(v["C"], metrics.gauge_metrics(-hp + rows * dl, x0, s.discharge, flat_bed(s), 0.05)["C"],
                               places=9)
        row = rating.point_row({"scene": s.name, "ratio": 0.5, "method": "mps", "level": "medium",
                                "note": "", "est_cpu_s": 30.0}, s, rec, p)
        self.assertEqual((row["C_volume"], row["C_volume_error_pct"], row["H_e_volume_over_H_d"]),
                         (v["C"], v["C_error_pct"], v["H_e_over_H_d"]))
        self.assertEqual(rating.series([row], "volume"), {("mps", "medium"): [(v["H_e_over_H_d"], v["C"])]})

    def test_vof_is_read_on_the_surface_line_with_the_same_formulas(self):
        s = load_scene("ogee60_H133")
        rec = {"name": "vof_medium", "method": "vof", "level": "medium", "spacing_m": 0.005,
               "target_end_s": None, "output": str(self.tmp)}
        eta = 0.0701
        c_line = discharge_coefficient(eta, s.discharge, s.upstream_height)   # comparison.hydraulics
        p = rating.read_point(s, rec, (3.0, 4.0), flat_bed(s), {"head_m": eta, "discharge_coefficient": c_line})
        h = p["head"]
        self.assertEqual(p["head_from"], "surface line at the head gauge")
        self.assertEqual(h["x_m"], s.gauges["head"])
        self.assertAlmostEqual(h["C"], c_line, places=12)
        self.assertAlmostEqual(h["H_e_m"], energy_head(eta, s.discharge, 0.38), places=12)
        self.assertAlmostEqual(h["C_wes"], wes_coefficient(h["H_e_m"], 0.051), places=12)
        # a line with no water at the gauge: no point, and the row says why
        p = rating.read_point(s, rec, (3.0, 4.0), flat_bed(s), {})
        self.assertIsNone(p["head"])
        row = rating.point_row({"scene": s.name, "ratio": 1.33, "method": "vof", "level": "medium",
                                "note": "", "est_cpu_s": 647.0}, s, dict(rec, status="ok", cpu_s=600.0), p)
        self.assertIsNone(row["C"])
        self.assertIn("no head read", row["note"])


class Table(TempDir, unittest.TestCase):
    def rows(self):
        """Rows of ogee45 from synthetic records: MPS and VOF points, a failed run, a level
        the foam cases do not have."""
        out = []
        bed = {}
        for i, (name, ratio) in enumerate(rating.rating_scenes("ogee45")):
            s = load_scene(name)
            bed[name] = flat_bed(s)
            plan = {"scene": name, "ratio": ratio, "method": "mps", "level": "medium", "note": "",
                    "est_cpu_s": 33.0}
            if name == "ogee45_H150":
                rec = {"name": "mps_medium", "status": "unstable", "ok": False, "reason": "NaN at step 12",
                       "cpu_s": 5.0, "reused": False}
                out.append(rating.point_row(plan, s, rec))
            else:
                eta = case_of(s)["fluid"][0]["max"][1] + 0.001
                rec = fake_mps_run(self.tmp / name, s, eta)
                p = rating.read_point(s, rec, acc.window_of(s, "ogee", rec), bed[name], {"discharge_coefficient": 2.0})
                out.append(rating.point_row(plan, s, dict(rec, reused=(i == 0)), p))
            vplan = dict(plan, method="vof", est_cpu_s=39.0)
            vrec = {"name": "vof_medium", "method": "vof", "status": "ok", "ok": True, "cpu_s": 40.0 + i,
                    "wall_s": 50.0, "reused": False}
            eta = case_of(s)["fluid"][0]["max"][1] - 0.002
            c = discharge_coefficient(eta, s.discharge, s.upstream_height)
            p = rating.read_point(s, dict(vrec, spacing_m=0.005), (2.0, 3.0), bed[name],
                                  {"head_m": eta, "discharge_coefficient": c})
            out.append(rating.point_row(vplan, s, vrec, p))
        s = load_scene("ogee45_Hd")
        out.append(rating.point_row({"scene": "ogee45_Hd", "ratio": 1.0, "method": "vof", "level": "xcoarse",
                                     "note": "not run: the foam cases have no xcoarse mesh", "est_cpu_s": None}, s))
        return out

    def meta(self):
        return {"ogee": "ogee45", "variant": "default", "sets": {}, "levels": ["medium"],
                "methods": ["mps", "vof"], "wcmps": "/x/wcmps-abc", "load_average": (1.0, 0.5, 0.2),
                "date": "2026-12-21 12:00:00 UTC", "design_head_m": 0.05}

    def test_rows(self):
        rows = self.rows()
        self.assertEqual(len(rows), 11)
        by = {(r["scene"], r["method"], r["level"]): r for r in rows}
        r = by[("ogee45_H050", "mps", "medium")]
        self.assertEqual((r["H_over_H_d_nominal"], r["q_m2s"], r["spacing_m"]), (0.5, 0.008002, 0.005))
        self.assertAlmostEqual(r["eta_m"], 0.0257, places=9)
        he = 0.0257 + (0.008002 / 0.1007) ** 2 / (2 * G)
        self.assertAlmostEqual(r["H_e_over_H_d"], he / 0.05, places=9)
        self.assertAlmostEqual(r["C_error_pct"], 100 * (r["C"] / r["C_wes"] - 1), places=9)
        self.assertEqual((r["cpu_s"], r["status"], r["reused"], r["C_line"]), (31.5, "ok", True, 2.0))
        f = by[("ogee45_H150", "mps", "medium")]
        self.assertIsNone(f["C"])
        self.assertEqual(f["note"], "unstable: NaN at step 12")
        v = by[("ogee45_Hd", "vof", "medium")]
        self.assertAlmostEqual(v["C"], v["C_line"], places=12)
        self.assertEqual(by[("ogee45_Hd", "vof", "xcoarse")]["status"], None)
        # the figure's series: a measured point per run that has one, by head
        ser = rating.series(rows)
        self.assertEqual(set(ser), {("mps", "medium"), ("vof", "medium")})
        self.assertEqual(len(ser[("mps", "medium")]), 4)
        self.assertEqual(len(ser[("vof", "medium")]), 5)
        xs = [x for x, _ in ser[("vof", "medium")]]
        self.assertEqual(xs, sorted(xs))

    def test_files(self):
        rows = self.rows()
        out = rating.write_outputs(self.tmp / "rating" / "ogee45" / "default", rows, self.meta())
        md = (out / "rating.md").read_text()
        self.assertIn("# Rating curve: ogee45, variant `default`", md)
        self.assertIn("| ogee45_H050 | WC-MPS | medium | 0.005 | 0.5 | 0.008002 | 0.0257 |", md)
        self.assertIn("unstable: NaN at step 12", md)
        self.assertIn("not run: the foam cases have no xcoarse mesh", md)
        self.assertIn("ok (reused)", md)
        self.assertIn("![C against H_e/H_d](rating.png)", md)
        with open(out / "rating.csv") as f:
            table = list(csv.DictReader(f))
        self.assertEqual(len(table), 11)
        self.assertEqual(list(table[0]), rating.CSV_COLUMNS)
        r = next(t for t in table if t["scene"] == "ogee45_H133" and t["method"] == "vof")
        j = json.loads((out / "rating.json").read_text())
        jr = next(t for t in j["rows"] if t["scene"] == "ogee45_H133" and t["method"] == "vof")
        self.assertAlmostEqual(float(r["C"]), jr["C"], places=12)
        self.assertAlmostEqual(float(r["C_error_pct"]), jr["C_error_pct"], places=9)
        self.assertEqual(r["head_from"], "surface line at the head gauge")
        self.assertEqual(j["meta"]["ogee"], "ogee45")
        for name in ("rating.png", "rating.pdf"):
            self.assertGreater((out / name).stat().st_size, 5000, name)
        self.assertEqual((out / "rating.png").read_bytes()[:8], b"\x89PNG\r\n\x1a\n")


class BadInput(TempDir, unittest.TestCase):
    def main(self, *argv):
        err, out = io.StringIO(), io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
            try:
                code = rating.main(list(argv))
            except SystemExit as e:
                code = e.code
        return code, out.getvalue(), err.getvalue()

    def test_unknown_ogee_exits_2_naming_the_choices(self):
        code, _, err = self.main("ogee90")
        self.assertEqual(code, 2)
        self.assertIn("unknown ogee 'ogee90': scripts/rating takes one of ogee45, ogee60", err)
        # the command itself
        p = subprocess.run([str(ROOT / "scripts" / "rating"), "ogee90", "--dry-run"],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("unknown ogee 'ogee90'", p.stderr)
        self.assertEqual(p.stdout, "")

    def test_bad_levels_methods_and_sets(self):
        for argv, msg in ((("ogee45", "--levels", "medium,huge"), "unknown level(s) huge"),
                          (("ogee45", "--methods", "sph"), "--methods takes mps, vof or mps,vof"),
                          (("ogee45", "--set", "mps.beta"), "--set takes key=value")):
            with self.subTest(argv):
                code, _, err = self.main(*argv)
                self.assertEqual(code, 2)
                self.assertIn(msg, err)

    def test_missing_scene_exits_2(self):
        with mock.patch.object(rating, "RATING_HEADS", (0.6,)):
            code, _, err = self.main("ogee60", "--dry-run", "--results", str(self.tmp))
        self.assertEqual(code, 2)
        self.assertIn("the rating scenes are incomplete", err)
        self.assertIn("ogee60_H060", err)

    def test_dry_run_lists_the_runs_and_writes_nothing(self):
        code, out, _ = self.main("ogee45", "--dry-run", "--levels", "coarse,medium", "--results", str(self.tmp))
        self.assertEqual(code, 0)
        lines = [l for l in out.splitlines() if l.startswith("ogee45_")]
        self.assertEqual(len(lines), 20)
        self.assertTrue(all(re.search(r"\s\d+\s+(to run|cached|\?) \((mps|vof)_(coarse|medium)[;)]", l)
                            for l in lines), lines)
        self.assertIn("total estimated", out)
        self.assertIn(str(self.tmp / "rating" / "ogee45" / "default"), out)
        self.assertEqual(list(self.tmp.iterdir()), [])


if __name__ == "__main__":
    unittest.main()
