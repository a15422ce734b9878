"""Pure logic of the study layer: levels and windows, hashing rules, lines-file copies,
log parsing, the classification, the observed order, the report files, and the
measurement of a child process."""
import sys
import time
import tomllib
import unittest
from pathlib import Path

from helpers import SCENE, TempDir
from study import report
from study.common import ROOT
from study.comparison import flatten, lines_copy, referenced_files
from study.cache import RUN_JSON, cached
from study.measure import measure
from study.mps_run import MPS_RC
from study.scenes import LEVELS, discharge_coefficient, energy_head, fixed_inlet_case, load_scene, wes_coefficient
from study.spec import foam_generated
from study.stability import classify, defaults, map_folder, same_flow_rule, short_reason, spec_for
from study.vof_run import apply_foam_sets, copy_foam_case, parse_interfoam_log


class Scenes(unittest.TestCase):
    def test_levels_halve(self):
        s = load_scene(SCENE)
        self.assertAlmostEqual(s.spacing, 0.005)
        self.assertAlmostEqual(s.spacing_at("coarse"), 0.01)
        self.assertAlmostEqual(s.spacing_at("fine"), 0.0025)
        names = sorted(LEVELS, key=lambda l: -LEVELS[l])
        for a, b in zip(names, names[1:]):
            self.assertAlmostEqual(LEVELS[a] / LEVELS[b], 2.0)

    def test_window(self):
        s = load_scene(SCENE)             # [averaging] 2..3 s, end_time 3 s
        a, b, steady = s.window_for(None)
        self.assertEqual((a, steady), (2.0, True))
        self.assertGreater(b, 3.0)        # the last output lands one step past the end
        self.assertLess(b, 3.05)
        a, b, steady = s.window_for(2.5)
        self.assertEqual(a, 2.0)
        self.assertTrue(2.5 < b < 2.52)
        a, b, steady = s.window_for(0.3)  # before the window: the last third, flagged
        self.assertFalse(steady)
        self.assertAlmostEqual(a, 0.2)
        self.assertIsNone(s.output_interval_for(None))
        self.assertAlmostEqual(s.output_interval_for(0.3), (0.3 - 0.2) / 3, places=6)

    def test_expectations(self):
        s = load_scene(SCENE)
        e = {x["name"]: x for x in s.expectations()}
        self.assertEqual(e["discharge_coefficient"]["target"], (2.18, 2.22))
        # H = 0.05 above the crest, H_p = 0.075, q = 0.031: C from the energy head
        c = discharge_coefficient(0.05, 0.031, 0.075)
        he = 0.05 + (0.031 / 0.125) ** 2 / (2 * 9.81)
        self.assertAlmostEqual(c, 0.031 / he ** 1.5)
        cb = load_scene("curvedBed_q1115")
        e = {x["name"]: x for x in cb.expectations()}
        self.assertEqual(e["upstream_depth"]["target"], (0.447, 0.447))
        self.assertAlmostEqual(e["upstream_depth"]["critical_depth"], (0.1115 ** 2 / 9.81) ** (1 / 3))
        self.assertEqual(load_scene("ogee45_H133").expectations()[0].get("target"), None)

    def test_bed_offset(self):
        s = load_scene(SCENE)
        self.assertAlmostEqual(s.bed_offset_for(0.0025, 0.01), 0.0075)
        self.assertAlmostEqual(s.bed_offset_for(0.005, None), 0.00375)


class LinesFiles(TempDir, unittest.TestCase):
    def test_every_paired_scene_has_lines_and_references(self):
        for p in sorted((ROOT / "compare" / "lines").glob("*.toml")):
            with open(p, "rb") as f:
                tomllib.load(f)
            for ref in referenced_files(p):
                self.assertTrue(ref.is_file(), f"{p}: {ref} missing")

    def test_copy_sets_offset_and_absolute_paths(self):
        s = load_scene(SCENE)
        out = lines_copy(s.lines, 0.0025, 0.0075, self.tmp / "l.toml")
        with open(out, "rb") as f:
            d = tomllib.load(f)
        self.assertAlmostEqual(d["bed_pressure"][0]["offset"], 3.0)
        self.assertTrue(Path(d["bed_pressure"][0]["csv"]).is_absolute())
        self.assertTrue(Path(d["bed_pressure"][0]["csv"]).is_file())
        self.assertTrue(Path(d["surface"][0]["reference"][0]["file"]).is_file())

    def test_bed_curves_are_the_geometry_modules(self):
        # compare/lines/beds/*.csv: x,y from `wcmps geometry --csv`, x increasing on average
        for name in ("ogee45", "ogee60", "hump"):
            rows = (ROOT / "compare" / "lines" / "beds" / f"{name}.csv").read_text().split()
            self.assertEqual(rows[0], "x,y")
            xs = [float(r.split(",")[0]) for r in rows[1:]]
            self.assertLess(xs[0], xs[-1])

    def test_flatten(self):
        m = {"results": [{"line": "nappe", "quantity": "elevation", "kind": "surface", "unit": "m",
                          "csv": "lines/nappe_elevation.csv",
                          "metrics": {"mps_vs_reference": {"rmse": 0.01, "n": 3}}}]}
        f = flatten(m)
        self.assertEqual(f["nappe_elevation"]["mps_vs_reference"]["rmse"], 0.01)
        self.assertEqual(f["nappe_elevation"]["_kind"], "surface")


class Foam(TempDir, unittest.TestCase):
    def test_generated_files_are_not_inputs(self):
        for rel in ("0/U", "0.075/alpha.water", "log.interFoam", "postProcessing/x",
                    "processor0/0/U", "constant/polyMesh/points", "system/controlDict.run",
                    "system/blockMeshDict.cartesian.run"):
            self.assertTrue(foam_generated(rel), rel)
        for rel in ("0.orig/U", "system/controlDict", "constant/g", "Allrun",
                    "system/blockMeshDict.coarse"):
            self.assertFalse(foam_generated(rel), rel)

    def test_overrides_go_into_the_copy_only(self):
        src = ROOT / "foamCases" / SCENE
        if not (src / "Allrun").is_file():
            self.skipTest("no foam case")
        dst = self.tmp / "case"
        copy_foam_case(src, dst)
        apply_foam_sets(dst, {"nAlphaSubCycles": 3, "maxAlphaCo": 2.0})
        self.assertIn("nAlphaSubCycles 3;", (dst / "system" / "fvSolution").read_text())
        self.assertNotIn("nAlphaSubCycles 3;", (src / "system" / "fvSolution").read_text())
        cd = (dst / "system" / "controlDict").read_text()
        self.assertGreater(cd.rindex("maxAlphaCo      2.0;"), cd.index('#sinclude       "controlDict.run"'))

    def test_log_parsing(self):
        log = self.tmp / "log.interFoam"
        log.write_text("Courant Number mean: 0.01 max: 0.4\nInterface Courant Number mean: 0 max: 0.3\n"
                       "deltaT = 0.001\nTime = 0.001\n\nsmoothSolver:  Solving for alpha.water\n"
                       "Courant Number mean: 0.02 max: 0.45\ndeltaT = 0.0012\nTime = 0.0022\n"
                       "DICPCG:  Solving for p_rgh, Initial residual = nan, Final residual = nan\n"
                       "--> FOAM FATAL ERROR: \nMaximum number of iterations exceeded\n\n"
                       "    From function foo\n")
        info = parse_interfoam_log(log)
        self.assertEqual(info["steps"], 2)
        self.assertAlmostEqual(info["last_time"], 0.0022)
        self.assertAlmostEqual(info["max_courant"], 0.45)
        self.assertAlmostEqual(info["max_alpha_courant"], 0.3)
        self.assertTrue(info["nan"])
        self.assertIn("Maximum number of iterations", info["fatal"])


class Classification(unittest.TestCase):
    def setUp(self):
        self.scene = load_scene(SCENE)       # q = 0.031

    def rec(self, method="mps", ok=True, **details):
        return {"method": method, "ok": ok, "status": "ok" if ok else "unstable",
                "reason": "" if ok else "speed 20 m/s exceeds the speed of sound c0 = 15.7 m/s",
                "spacing_m": 0.01, "details": details}

    def test_failed(self):
        cls, why = classify(self.rec(ok=False), self.scene)
        self.assertEqual(cls, "failed")
        self.assertIn("speed of sound", why)
        self.assertEqual(short_reason(cls, why), "u>c0")
        cls, why = classify({"method": "vof", "ok": False, "status": "timeout",
                             "reason": "stopped after 900 s wall"}, self.scene)
        self.assertEqual((cls, short_reason(cls, why)), ("failed", "time"))

    def test_inaccurate(self):
        cls, why = classify(self.rec(q_out=0.0031, final_density_error=0.01), self.scene)
        self.assertEqual(cls, "inaccurate")
        self.assertIn("10 % of q", why)
        cls, why = classify(self.rec(q_out=0.031, final_density_error=0.2), self.scene)
        self.assertEqual((cls, short_reason(cls, why)), ("inaccurate", "ρ"))
        cls, why = classify(self.rec(q_out=0.031, final_density_error=0.01), self.scene,
                            surface_dev=0.02)
        self.assertEqual((cls, short_reason(cls, why)), ("inaccurate", "η"))
        cls, why = classify(self.rec("vof", discharge_out=0.031, water_balance_error=0.01), self.scene)
        self.assertEqual((cls, short_reason(cls, why)), ("inaccurate", "V"))

    def test_stable(self):
        cls, why = classify(self.rec(q_out=0.030, final_density_error=0.03), self.scene,
                            surface_dev=0.005)
        self.assertEqual((cls, why), ("stable", ""))
        self.assertEqual(classify(None, self.scene)[0], None)

    def test_identical_flow_keeps_the_default_class(self):
        base = dict(self.rec(q_out=0.031, final_density_error=0.02), steps=100)
        run = dict(self.rec(q_out=0.031, final_density_error=0.2), steps=100)
        cls, why = classify(run, self.scene, 0.0)
        self.assertEqual(cls, "inaccurate")
        cls, why = same_flow_rule(cls, why, run, base, 0.0, self.scene)
        self.assertEqual(cls, "stable")
        self.assertIn("identical", why)
        self.assertIn("density-error diagnostic", why)
        moved = dict(run, steps=101)
        self.assertEqual(same_flow_rule("inaccurate", "x", moved, base, 0.0, self.scene)[0], "inaccurate")
        self.assertEqual(same_flow_rule("inaccurate", "x", run, base, 1e-6, self.scene)[0], "inaccurate")

    def test_default_points_are_one_run(self):
        d = defaults(self.scene)
        # the solver's own defaults (wcmps check), not copies of them
        self.assertEqual((d["mps"]["C"], d["mps"]["ratio"], d["mps"]["beta"]), (0.5, 10.0, 0.97))
        self.assertEqual(defaults(self.scene, {"mps.scheme": '"paper"'})["mps"]["C"], 0.2)
        a = spec_for(self.scene, "mps", {"C": 0.5, "ratio": 10.0, "level": "coarse"}, d["mps"], None, 1, None)
        b = spec_for(self.scene, "mps", {"beta": 0.97, "level": "coarse"}, d["mps"], None, 1, None)
        self.assertEqual(a.name, "mps_coarse")
        self.assertEqual(a.name, b.name)
        self.assertEqual(a.sets, b.sets)
        c = spec_for(self.scene, "mps", {"C": 0.2, "ratio": 3, "level": "coarse"}, d["mps"], None, 1, None)
        self.assertEqual(c.name, "mps_coarse_C0.2_ratio3")
        self.assertEqual(c.sets, {"time.courant": "0.2", "eos.ratio": "3.0"})
        v = spec_for(self.scene, "vof", {"maxCo": 2, "nAlpha": 4, "level": "coarse"}, d["vof"], None, 1, None)
        self.assertEqual(v.sets, {"maxCo": "2.0", "nAlphaSubCycles": "4"})

    def test_set_overrides_name_the_mps_runs_and_the_map(self):
        # --set: on every MPS run (own folders, hashed as the accuracy battery's), never on VOF
        d = defaults(self.scene)
        sets = {"mps.pressure_gradient": '"conservative"'}
        a = spec_for(self.scene, "mps", {"C": 0.2, "level": "coarse"}, d["mps"], None, 1, None, sets)
        self.assertEqual(a.sets, {"mps.pressure_gradient": '"conservative"', "time.courant": "0.2"})
        self.assertRegex(a.name, r"^mps_coarse_C0\.2_s[0-9a-f]{8}$")
        base = spec_for(self.scene, "mps", {"level": "coarse"}, d["mps"], None, 1, None, sets)
        self.assertNotEqual(base.name, "mps_coarse")
        v = spec_for(self.scene, "vof", {"maxCo": 2, "level": "coarse"}, d["vof"], None, 1, None, sets)
        self.assertEqual(v.sets, {"maxCo": "2.0"})
        self.assertEqual(map_folder({}), "stability")
        self.assertEqual(map_folder(sets, "cons"), "stability_cons")
        self.assertRegex(map_folder(sets), r"^stability_set-[0-9a-f]{8}$")

    def test_set_overrides_name_the_study_and_claims_runs_and_tables(self):
        # scripts/study and scripts/claims --set: the MPS runs get their own folders (the
        # battery's names, so the cache is shared), the VOF runs stay shared, the tables go to
        # study_<variant>/ and claims_<variant>.md
        from study import claims
        from study.common import variant_folder
        from study.study import specs_for, tables_folder
        sets = {"mps.scheme": '"paper"'}
        specs = specs_for(self.scene, ["coarse", "medium"], ["mps", "vof"], sets={"mps": sets})
        names = {(s.method, s.level): s.name for s in specs}
        self.assertRegex(names[("mps", "coarse")], r"^mps_coarse_s[0-9a-f]{8}$")
        self.assertEqual(names[("mps", "coarse")][len("mps_coarse"):], names[("mps", "medium")][len("mps_medium"):])
        self.assertEqual(names[("vof", "coarse")], "vof_coarse")
        mps = next(s for s in specs if s.method == "mps")
        self.assertEqual(mps.sets, sets)
        self.assertEqual([s.name for s in specs_for(self.scene, ["coarse"], ["mps"])], ["mps_coarse"])
        self.assertEqual(tables_folder("/r", SCENE), Path("/r") / SCENE)
        self.assertEqual(tables_folder("/r", SCENE, sets, "paper"), Path("/r") / SCENE / "study_paper")
        self.assertRegex(tables_folder("/r", SCENE, sets).name, r"^study_set-[0-9a-f]{8}$")
        off = claims.mps_spec(self.scene, "coarse", sets, name="mps_coarse_nowalllaw",
                              extra={"turbulence.wall_law": "false"})
        self.assertEqual(off.sets, dict(sets, **{"turbulence.wall_law": "false"}))
        self.assertEqual(off.name, "mps_coarse_nowalllaw" + names[("mps", "coarse")][len("mps_coarse"):])
        self.assertEqual(claims.mps_spec(self.scene, "coarse").name, "mps_coarse")
        # the claims file and its plots: claims.md for the default, claims_<variant>.md for --set
        self.assertEqual(variant_folder("", {}, "paper"), "")
        self.assertEqual(variant_folder("", sets, "paper"), "_paper")

    def test_fixed_inlet_case(self):
        text = fixed_inlet_case(self.scene)
        case = tomllib.loads(text)
        inlet = case["inlet"]
        self.assertEqual(inlet["type"], "fixed")
        self.assertEqual(inlet["mode"], "depth")
        self.assertNotIn("discharge", inlet)
        self.assertAlmostEqual(inlet["velocity"] * inlet["depth"], 0.031)
        self.assertEqual(case["outlet"], tomllib.loads(self.scene.mps_case.read_text())["outlet"])


class Report(TempDir, unittest.TestCase):
    def test_observed_order(self):
        self.assertAlmostEqual(report.observed_order([0.04, 0.02, 0.01], [16, 4, 1]), 2.0)
        self.assertAlmostEqual(report.observed_order([0.02, 0.01], [3, 3]), 0.0)
        self.assertIsNone(report.observed_order([0.02], [1]))
        self.assertIsNone(report.observed_order([0.02, 0.01], [0, 0]))

    def test_files(self):
        scene = load_scene(SCENE)
        rows = []
        for m, walls in (("mps", (2, 15, 120)), ("vof", (3, 20, 200))):
            for lvl, h, w in zip(("coarse", "medium", "fine"), (0.01, 0.005, 0.0025), walls):
                rows.append({"scene": SCENE, "method": m, "level": lvl, "run": f"{m}_{lvl}",
                             "spacing_m": h, "wall_s": w, "status": "ok", "size": 100, "size_kind": "x",
                             "ref.nappe_elevation.rmse": 40 * h * h if m == "mps" else 2 * h,
                             "other.bed_p.rmse": 1000 * h, "self.nappe_elevation.rmse": h})
        info = {"nappe_elevation": {"kind": "surface", "unit": "m", "reference": "USACE"},
                "bed_p": {"kind": "bed_pressure", "unit": "Pa"},
                "crest_u": {"kind": "profile", "unit": "m/s"}}
        meta = {"command": "test", "cpu_count": 2, "load_average": (1, 1, 1), "total_wall_s": 1}
        report.write_all(self.tmp, scene, rows, info, meta, {})
        for f in ("runs.csv", "report.md", "speed_vs_accuracy.png", "convergence.png"):
            self.assertTrue((self.tmp / f).is_file(), f)
        back = report.read_csv(self.tmp / "runs.csv")
        self.assertEqual(len(back), 6)
        self.assertAlmostEqual(back[0]["ref.nappe_elevation.rmse"], 0.004)
        ords = report.orders(rows, info)
        self.assertAlmostEqual(ords[("nappe_elevation", "ref", "mps")][0], 2.0)
        self.assertAlmostEqual(ords[("nappe_elevation", "ref", "vof")][0], 1.0)
        md = (self.tmp / "report.md").read_text()
        self.assertIn("![speed vs accuracy](speed_vs_accuracy.png)", md)
        self.assertIn("| WC-MPS | fine |", md)
        self.assertNotIn("crest_u", report.primary_curves(info))
        self.assertNotIn("head–discharge", md)      # the rows have no C: no such panel

    def test_head_discharge_panel(self):
        """C against the WES curve at the run's own H_e/H_d, in %, from the rows' hyd.*."""
        scene = load_scene(SCENE)
        eta = 0.05
        he = energy_head(eta, scene.discharge, scene.upstream_height)
        c_wes = wes_coefficient(he, scene.bed["design_head"])
        row = {"method": "mps", "level": "coarse", "wall_s": 10.0, "cpu_s": 12.0,
               "hyd.head_m": eta, "hyd.discharge_coefficient": 0.95 * c_wes}
        self.assertAlmostEqual(report.head_discharge_error_pct(row, scene), -5.0)
        self.assertIsNone(report.head_discharge_error_pct({"hyd.head_m": eta}, scene))
        self.assertIsNone(report.head_discharge_error_pct(row, load_scene("curvedBed_q1115")))
        self.assertTrue(report.has_head_discharge([row], scene))
        self.assertFalse(report.has_head_discharge([dict(row, wall_s=None)], scene))
        # the chart with that panel only (no curve scored), and the report says what it is
        rows = [dict(row, level=l, run=f"{m}_{l}", method=m, wall_s=w, status="ok", spacing_m=h,
                     **{"hyd.discharge_coefficient": f * c_wes})
                for m, fs in (("mps", (0.9, 0.95, 0.97)), ("vof", (0.97, 0.98, 0.99)))
                for l, h, w, f in zip(("coarse", "medium", "fine"), (0.01, 0.005, 0.0025), (20, 30, 45), fs)]
        self.assertTrue(report.plot_speed_accuracy(self.tmp / "sa.png", SCENE, rows, {}, scene=scene).is_file())
        self.assertIsNone(report.plot_speed_accuracy(self.tmp / "none.png", SCENE, rows, {}))
        meta = {"command": "test", "cpu_count": 2, "load_average": (1, 1, 1), "total_wall_s": 1}
        report.write_all(self.tmp, scene, rows, {}, meta, {})
        md = (self.tmp / "report.md").read_text()
        self.assertIn("The last panel is the head–discharge relation", md)
        self.assertIn("C = 2.18–2.22 at the design head", md)

    def test_log_axes_under_a_decade_have_plain_labels(self):
        """A log axis that spans less than a decade: a few plain labels, no 'a×10^b' minor
        labels running into each other; one that spans more keeps matplotlib's labels."""
        from matplotlib.ticker import LogFormatterSciNotation, NullFormatter
        plt = report.pyplot()
        fig, (ax, wide) = plt.subplots(1, 2)
        ax.loglog([21, 28, 37, 45], [0.0031, 0.0024, 0.0019, 0.0022], "o-")
        wide.loglog([2, 15, 120], [0.004, 0.001, 0.0004], "o-")
        for a in (ax, wide):
            report._readable_log_axes(a)
        fig.canvas.draw()
        for axis in (ax.xaxis, ax.yaxis):
            labels = [t.get_text() for t in axis.get_ticklabels() if t.get_text()]
            self.assertGreaterEqual(len(labels), 3, labels)
            for text in labels:
                self.assertRegex(text, r"^[0-9.]+$")
            self.assertIsInstance(axis.get_minor_formatter(), NullFormatter)
        self.assertEqual([t.get_text() for t in ax.xaxis.get_ticklabels() if t.get_text()],
                         ["25", "30", "35", "40", "45"])
        self.assertIsInstance(wide.xaxis.get_major_formatter(), LogFormatterSciNotation)
        plt.close(fig)
        self.assertEqual(report._plain_number(0.0025), "0.0025")
        self.assertEqual(report._plain_number(1500.0), "1500")
        self.assertEqual(report._plain_number(3e-5), "0.00003")


class Cache(TempDir, unittest.TestCase):
    """A run folder that is missing, half-written or from other inputs is not reused:
    the study runs it again instead of comparing a broken run."""
    def test_missing_truncated_incomplete_or_stale_runs_are_not_reused(self):
        run = self.tmp / "mps_medium"
        self.assertIsNone(cached(run, "abc"))                       # no folder
        run.mkdir()
        self.assertIsNone(cached(run, "abc"))                       # no run.json
        good = '{"hash": "abc", "complete": true, "status": "ok"}'
        (run / RUN_JSON).write_text(good[: len(good) // 2])        # killed while writing
        self.assertIsNone(cached(run, "abc"))
        (run / RUN_JSON).write_text('{"hash": "abc", "complete": false, "status": "interrupted"}')
        self.assertIsNone(cached(run, "abc"))
        (run / RUN_JSON).write_text(good)
        self.assertIsNone(cached(run, "other inputs"))
        self.assertEqual(cached(run, "abc")["status"], "ok")


class Measure(TempDir, unittest.TestCase):
    def test_exit_code_and_cost(self):
        m = measure([sys.executable, "-c", "import sys; sys.exit(3)"], self.tmp, self.tmp / "log")
        self.assertEqual(m["rc"], 3)
        self.assertFalse(m["timed_out"])
        m = measure([sys.executable, "-c",
                     "b = bytearray(80 * 2**20)\nimport time; t = time.process_time()\n"
                     "while time.process_time() - t < 0.3: pass\ntime.sleep(0.5)"],
                    self.tmp, self.tmp / "log")
        self.assertEqual(m["rc"], 0)
        self.assertGreater(m["max_rss_mb"], 80)
        self.assertGreater(m["tree_rss_mb"], 80)
        self.assertGreater(m["cpu_s"], 0.25)
        self.assertGreater(m["wall_s"], 0.75)

    def test_exit_codes_are_the_drivers(self):
        """mps_run.MPS_RC names exactly the driver's exit codes (src/wcmps/exit_code.hpp)
        but the internal error, which the runner reports as "failed" with the code."""
        import re
        text = (ROOT / "src" / "wcmps" / "exit_code.hpp").read_text()
        body = text[text.index("enum class ExitCode"):]
        body = body[:body.index("};")]
        codes = {int(v): name for name, v in re.findall(r"^\s*(\w+)\s*=\s*(\d+)", body, re.M)}
        self.assertEqual(codes.pop(1), "InternalError")
        self.assertEqual(set(MPS_RC), set(codes))
        for rc, name in codes.items():  # BadInput -> bad_input
            self.assertEqual(MPS_RC[rc], re.sub(r"(?<!^)([A-Z])", r"_\1", name).lower(), rc)

    def test_signal_and_timeout(self):
        m = measure([sys.executable, "-c", "import os, signal; os.kill(os.getpid(), signal.SIGABRT)"],
                    self.tmp, self.tmp / "log")
        self.assertEqual(m["rc"], -6)
        t0 = time.monotonic()
        m = measure(["sh", "-c", "sleep 30 & sleep 30"], self.tmp, self.tmp / "log", timeout_s=0.5)
        self.assertTrue(m["timed_out"])
        self.assertLess(time.monotonic() - t0, 10)


if __name__ == "__main__":
    unittest.main()
