"""scripts/study and scripts/stability end to end on tiny runs (coarse ogee45_H100, a few
steps): the files they write, the reuse on a second call, the classification of a tiny
sweep; and scripts/claims' verdict logic."""
import os
import subprocess
import unittest

from helpers import SCENE, TINY_END, TempDir, need_compare, need_wcmps
from study.common import ROOT, have_openfoam
from study import claims
from study.report import read_csv


def run(script, *args, env=None):
    e = dict(os.environ, **(env or {}))
    return subprocess.run([str(ROOT / "scripts" / script), *args], capture_output=True,
                          text=True, env=e, timeout=600)


class EndToEnd(TempDir, unittest.TestCase):
    def setUp(self):
        need_wcmps(self)
        need_compare(self)
        super().setUp()

    def test_study(self):
        methods = "mps,vof" if have_openfoam() and (ROOT / "foamCases" / SCENE / "Allrun").is_file() else "mps"
        p = run("study", SCENE, "--levels", "coarse", "--methods", methods, "--end-time", str(TINY_END),
                "--jobs", "2", "--results", str(self.tmp))
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        out = self.tmp / SCENE
        for f in ("runs.csv", "report.md", "speed_vs_accuracy.png", "convergence.png"):
            self.assertTrue((out / f).is_file(), f)
        rows = read_csv(out / "runs.csv")
        self.assertEqual(sorted(r["method"] for r in rows), sorted(methods.split(",")))
        for r in rows:
            self.assertEqual(r["status"], "ok")
            self.assertIsNotNone(r["ref.nappe_elevation.rmse"])
            self.assertIsNotNone(r["wall_s"])
            if methods == "mps,vof":
                self.assertIsNotNone(r["other.nappe_elevation.rmse"])
        self.assertIn("report:", p.stdout)
        p2 = run("study", SCENE, "--levels", "coarse", "--methods", methods, "--end-time", str(TINY_END),
                 "--results", str(self.tmp))
        self.assertEqual(p2.returncode, 0, p2.stdout + p2.stderr)
        self.assertIn(f"({len(rows)} reused)", p2.stdout)

    def test_study_variant(self):
        # --set/--variant: the MPS runs with the overrides in their own folders, the tables in
        # study_<variant>/, the default study's tables untouched
        p = run("study", SCENE, "--levels", "coarse", "--methods", "mps", "--end-time", str(TINY_END),
                "--set", 'mps.scheme="paper"', "--variant", "paper", "--results", str(self.tmp))
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        out = self.tmp / SCENE / "study_paper"
        for f in ("runs.csv", "report.md", "study.json"):
            self.assertTrue((out / f).is_file(), f)
        self.assertFalse((self.tmp / SCENE / "runs.csv").exists())
        rows = read_csv(out / "runs.csv")
        self.assertEqual(len(rows), 1)
        self.assertRegex(rows[0]["run"], rf"^mps_coarse_T{TINY_END:g}_s[0-9a-f]{{8}}$")
        self.assertEqual(rows[0]["status"], "ok")
        cmd = (self.tmp / SCENE / "runs" / rows[0]["run"] / "command.txt").read_text()
        self.assertIn('mps.scheme="paper"', cmd)

    def test_stability_sweep(self):
        p = run("stability", SCENE, "--methods", "mps", "--sweeps", "mps_beta", "--end-time",
                str(TINY_END), "--jobs", "2", "--results", str(self.tmp))
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        out = self.tmp / SCENE / "stability"
        for f in ("stability.csv", "stability.md", "map_mps.png"):
            self.assertTrue((out / f).is_file(), f)
        rows = read_csv(out / "stability.csv")
        self.assertEqual(len(rows), 6)
        for r in rows:
            self.assertIn(r["class"], ("stable", "inaccurate", "failed"))
        self.assertEqual(next(r for r in rows if r["param.beta"] == 0.97)["run"], f"mps_coarse_T{TINY_END:g}")

    def test_bad_scene(self):
        p = run("study", "noSuchScene")
        self.assertEqual(p.returncode, 2)
        self.assertIn("no MPS case", p.stderr)


class Verdicts(unittest.TestCase):
    def test_inlet(self):
        v, why = claims.inlet_verdict({"inlet020": 50.0, "inlet050": 40.0}, {"inlet020": 200.0, "inlet050": 150.0},
                                      q_buffer=0.031, q_fixed=0.030, q=0.031)
        self.assertEqual(v, "confirmed")
        v, why = claims.inlet_verdict({"inlet020": 200.0, "inlet050": 140.0}, {"inlet020": 140.0, "inlet050": 100.0},
                                      q_buffer=0.031, q_fixed=0.003, q=0.031)
        self.assertEqual(v, "mixed")
        self.assertIn("10 %", why)
        v, _ = claims.inlet_verdict({"inlet020": 200.0, "inlet050": 140.0}, {"inlet020": 140.0, "inlet050": 100.0},
                                    q_buffer=0.031, q_fixed=0.031, q=0.031)
        self.assertEqual(v, "not confirmed")
        v, why = claims.inlet_verdict({"inlet020": 50.0}, None, q_buffer=0.031, q_fixed=None, q=0.031,
                                      fixed_status="unstable: speed exceeds c0")
        self.assertEqual(v, "mixed")
        self.assertIn("unstable", why)

    def test_better(self):
        self.assertEqual(claims.better_verdict(0.9, 1.0), "confirmed")
        self.assertEqual(claims.better_verdict(1.0, 1.0), "confirmed")     # 'at least as well'
        self.assertEqual(claims.better_verdict(1.3, 1.0), "not confirmed")
        self.assertEqual(claims.better_verdict(1.04, 1.0), "confirmed")    # within 5 %
        self.assertIsNone(claims.better_verdict(None, 1.0))
        self.assertEqual(claims.combine(["confirmed", "confirmed"]), "confirmed")
        self.assertEqual(claims.combine(["confirmed", "not confirmed"]), "mixed")
        self.assertEqual(claims.combine(["not confirmed", None]), "not confirmed")
        self.assertEqual(claims.combine([None]), "not tested")


if __name__ == "__main__":
    unittest.main()
