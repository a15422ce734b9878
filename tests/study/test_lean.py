"""Lean scenes (study/lean.py, study/scenes.py): a lean scene reads its full scene's lines
and targets and its own approach height; the acceptance passes what differs by less than
max(noise, 1 %) and fails what differs by more, on synthetic comparisons whose answer is
known."""
import dataclasses
import math
import tomllib
import unittest

import numpy as np

from study import lean
from study.comparison import clip_lines_top
from study.scenes import energy_head, full_scene_name, load_scene


def scores(c, rmse, surface, speed, pressure, half_shift=0.0):
    """run_scores()-shaped scores of a run whose two window halves differ by
    ±half_shift in every value."""
    xs = np.linspace(-0.5, 0.6, 23)
    ys = np.linspace(0.0, 0.1, 11)

    def one(s):
        return {"hyd": {"discharge_coefficient": c + s},
                "ref": {"nappe_elevation": {"rmse": rmse + s * 1e-3}},
                "curves": {"nappe_elevation": (xs, surface + s * 1e-3 + 0 * xs),
                           "crest_speed": (ys, speed + s + 0 * ys),
                           "bed_p": (xs, pressure + 100 * s + 0 * xs)}}
    return {"all": one(0.0), "half1": one(-half_shift), "half2": one(half_shift)}


class LeanScenes(unittest.TestCase):
    def test_lean_scene_reads_its_full_scenes_lines_and_targets(self):
        self.assertIn("ogee60_H100_lean", lean.lean_scenes())
        full, lean_ = load_scene("ogee60_H100"), load_scene("ogee60_H100_lean")
        self.assertEqual(full_scene_name(lean_.name), "ogee60_H100")
        self.assertEqual(lean_.lines, full.lines)
        self.assertEqual(lean_.head_ratio(), 1.0)
        self.assertEqual([e.get("target") for e in lean_.expectations()],
                         [e.get("target") for e in full.expectations()])
        self.assertEqual(full.upstream_height, full.bed["weir_height"])
        self.assertEqual(lean_.upstream_height, 0.20)
        self.assertEqual(lean_.expectations()[0]["upstream_height"], 0.20)
        self.assertTrue(lean_.has_foam())

    def test_lean_pool_starts_at_the_full_scenes_level_and_discharge(self):
        full, lean_ = load_scene("ogee60_H100"), load_scene("ogee60_H100_lean")
        cases = []
        for s in (full, lean_):
            with open(s.mps_case, "rb") as f:
                cases.append(tomllib.load(f))
        cf, cl = cases
        self.assertEqual(cl["fluid"][0]["max"], cf["fluid"][0]["max"])
        self.assertEqual(lean_.discharge, full.discharge)
        self.assertAlmostEqual(cl["inlet"]["depth"], cl["fluid"][0]["max"][1] + lean_.upstream_height)
        self.assertAlmostEqual(cl["inlet"]["bed"], -lean_.upstream_height)
        # the WES coefficient no longer depends on P above P/H_d = 1.33
        self.assertGreater(lean_.upstream_height / lean_.bed["design_head"], 1.33)
        # the energy head takes the faster approach into account: the same level gives a
        # higher H_e over the shallow pool
        eta = cf["fluid"][0]["max"][1]
        self.assertGreater(energy_head(eta, lean_.discharge, lean_.upstream_height),
                           energy_head(eta, full.discharge, full.upstream_height))


class Acceptance(unittest.TestCase):
    def test_lines_clipped_to_a_lower_top_keep_the_same_sample_points(self):
        text = load_scene("ogee60_H100").lines.read_text()
        full, clipped = tomllib.loads(text), tomllib.loads(clip_lines_top(text, 0.0975))

        def samples(profile):
            return np.linspace(profile["start"][1], profile["end"][1], profile["points"])
        before, after = samples(full["profile"][0]), samples(clipped["profile"][0])
        self.assertTrue(np.all(after <= 0.0975))
        self.assertEqual(len(after), int(np.sum(before <= 0.0975)))
        np.testing.assert_allclose(after, before[:len(after)], rtol=0, atol=1e-12)
        self.assertEqual(clipped["surface"][0]["y"], [full["surface"][0]["y"][0], 0.0975])
        self.assertEqual(clipped["surface"][0]["x"], full["surface"][0]["x"])
        self.assertEqual(clipped["bed_pressure"], full["bed_pressure"])
        self.assertEqual(clip_lines_top(text, 0.2), text)        # nothing above: unchanged
        with self.assertRaisesRegex(ValueError, "profile 'crest'"):
            clip_lines_top(text, -0.5)                           # the profile starts above it

    def test_vof_lines_are_clipped_only_under_a_lower_lean_top(self):
        full, lean_ = load_scene("ogee60_H100"), load_scene("ogee60_H100_lean")
        lower = dataclasses.replace(lean_, mesh=dict(lean_.mesh, top=0.10))
        self.assertAlmostEqual(lean.vof_clip_top(full, lower, "medium"), 0.10 - 0.0025)
        self.assertAlmostEqual(lean.vof_clip_top(full, lower, "coarse"), 0.10 - 0.005)
        self.assertEqual(lean_.mesh["top"], full.mesh["top"])       # the committed lean top
        self.assertIsNone(lean.vof_clip_top(full, lean_, "medium"))
        self.assertIsNone(lean.vof_clip_top(full, full, "medium"))

    def test_rms_difference_on_shared_and_interpolated_stations(self):
        x = np.linspace(0, 1, 11)
        self.assertAlmostEqual(lean.rms_difference((x, x + 0.5), (x, x)), 0.5)
        y = np.where(x > 0.5, np.nan, x)
        self.assertAlmostEqual(lean.rms_difference((x, y + 0.2), (x, x)), 0.2)
        xf = np.linspace(0, 1, 21)
        self.assertAlmostEqual(lean.rms_difference((x, 2 * x), (xf, 2 * xf)), 0.0)
        self.assertTrue(math.isnan(lean.rms_difference((x, x * np.nan), (x, x))))

    def test_identical_runs_pass(self):
        s = scores(2.0, 0.004, 0.05, 0.8, 10.0, half_shift=0.01)
        rows = lean.judge(s, s, 0.051, 500.0)
        self.assertEqual(len(rows), 5)
        self.assertTrue(all(r["pass"] for r in rows), rows)

    def test_a_difference_within_the_noise_passes_and_beyond_it_fails(self):
        full = scores(2.0, 0.004, 0.05, 0.8, 10.0, half_shift=0.05)   # C noise 0.05 (2.5 %)
        ok = scores(2.04, 0.004, 0.05, 0.8, 10.0)
        bad = scores(2.08, 0.004, 0.05, 0.8, 10.0)
        c_row = lambda rows: next(r for r in rows if r["quantity"].startswith("C "))
        r = c_row(lean.judge(full, ok, 0.051, 500.0))
        self.assertAlmostEqual(r["noise"], 0.05)
        self.assertTrue(r["pass"])
        self.assertFalse(c_row(lean.judge(full, bad, 0.051, 500.0))["pass"])

    def test_the_reruns_scatter_is_part_of_the_noise(self):
        full = scores(2.0, 0.004, 0.05, 0.8, 10.0, half_shift=0.001)
        reruns = [scores(2.01, 0.004, 0.05, 0.8, 10.0), scores(1.97, 0.004, 0.05, 0.8, 40.0)]
        lean_ = scores(2.025, 0.004, 0.05, 0.8, 35.0)
        rows = {r["quantity"]: r for r in lean.judge(full, lean_, 0.051, 500.0, reruns)}
        c = rows["C at the head gauge"]
        self.assertAlmostEqual(c["noise"], 0.03)              # the larger rerun difference
        self.assertTrue(c["pass"])
        p = rows["bed_p, lean against full (RMS)"]
        self.assertAlmostEqual(p["noise"], 30.0)
        self.assertTrue(p["pass"])
        self.assertFalse(lean.judge(full, lean_, 0.051, 500.0)[0]["pass"])   # without them: 1 %

    def test_a_steady_full_run_is_held_to_one_percent(self):
        full = scores(2.0, 0.004, 0.05, 0.8, 10.0)                      # no noise at all
        rows = {r["quantity"]: r for r in lean.judge(full, scores(2.019, 0.004, 0.05, 0.8, 10.0), 0.051, 500.0)}
        self.assertTrue(rows["C at the head gauge"]["pass"])
        self.assertAlmostEqual(rows["C at the head gauge"]["tolerance"], 0.02)
        rows = {r["quantity"]: r for r in lean.judge(full, scores(2.0, 0.004, 0.05, 0.8, 16.0), 0.051, 500.0)}
        p = rows["bed_p, lean against full (RMS)"]
        self.assertAlmostEqual(p["difference"], 6.0)
        self.assertAlmostEqual(p["tolerance"], 5.0)           # 1 % of rho g H_d
        self.assertFalse(p["pass"])
        s = rows["crest_speed, lean against full (RMS)"]
        self.assertAlmostEqual(s["tolerance"], 0.008)         # 1 % of the largest speed
        md, kept = lean.render("ogee60_H100_lean", "mps", "medium",
                               {"full": {"size": 100, "steps": 10, "cpu_s": 4.0, "cpu_s_per_sim_s": 1.0},
                                "lean": {"size": 50, "steps": 10, "cpu_s": 2.0, "cpu_s_per_sim_s": 0.5}},
                               list(rows.values()))
        self.assertFalse(kept)
        self.assertIn("| particles | 100 | 50 | 0.5 |", md)
        self.assertIn("FAIL", md)
        self.assertIn("**not kept**", md)


if __name__ == "__main__":
    unittest.main()


class CostOfEqualAccuracy(unittest.TestCase):
    def test_cpu_to_reach_interpolates_log_log_between_bracketing_levels(self):
        from study.report import cpu_to_reach
        pts = [(10.0, 8.0), (80.0, 4.0), (640.0, 2.0)]     # error halves per 8x the CPU
        c, how = cpu_to_reach(pts, 4.0 / math.sqrt(2.0))
        self.assertEqual(how, "interpolated")
        self.assertAlmostEqual(c, 80.0 * math.sqrt(8.0))
        self.assertEqual(cpu_to_reach(pts, 9.0), (10.0, "at most"))
        self.assertEqual(cpu_to_reach(pts, 1.0), (None, "not reached"))
        # a level that gets worse is skipped over to the pair that brackets the target
        self.assertEqual(cpu_to_reach([(10.0, 8.0), (80.0, 9.0), (640.0, 2.0)], 4.0)[1], "interpolated")

    def test_equal_accuracy_takes_the_error_both_methods_reach(self):
        from study.report import equal_accuracy, equal_accuracy_table
        info = {"nappe_elevation": {"kind": "surface", "unit": "m"}}
        rows = [{"method": "mps", "status": "ok", "cpu_s": c, "ref.nappe_elevation.rmse": e}
                for c, e in ((100.0, 0.008), (800.0, 0.004))]
        rows += [{"method": "vof", "status": "ok", "cpu_s": c, "ref.nappe_elevation.rmse": e}
                 for c, e in ((50.0, 0.006), (400.0, 0.001))]
        rows += [{"method": "mps", "status": "ok", "cpu_s": 200.0, "ref.nappe_elevation.rmse": 0.004,
                  "variant": "lean"},
                 {"method": "vof", "status": "ok", "cpu_s": 20.0, "ref.nappe_elevation.rmse": 0.003,
                  "variant": "lean"}]
        full, lean_ = equal_accuracy(rows, info)
        self.assertEqual(full["error"], 0.004)
        self.assertAlmostEqual(full["mps_cpu_s"], 800.0)
        # VOF: 0.004 between 0.006 (50 s) and 0.001 (400 s), log-log
        f = math.log(0.004 / 0.006) / math.log(0.001 / 0.006)
        self.assertAlmostEqual(full["vof_cpu_s"], math.exp(math.log(50.0) + f * math.log(8.0)))
        self.assertAlmostEqual(full["ratio"], 800.0 / full["vof_cpu_s"])
        self.assertEqual((lean_["variant"], lean_["error"], lean_["ratio_how"]), ("lean", 0.004, "cheapest runs"))
        self.assertIn("| nappe_elevation | full | 0.004 m | 800 |", equal_accuracy_table([full, lean_]))
