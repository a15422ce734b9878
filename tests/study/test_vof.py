"""The runner on a tiny interFoam run (coarse ogee45_H100, a few steps): the copy of the
case, the cost record, the cache, the overrides; and the comparison of it with a tiny MPS
run on the scene's lines."""
import unittest

from helpers import (SCENE, TINY_END, TINY_MPS_SETS, TINY_VOF_SETS, TempDir, context,
                     need_compare, need_foam, need_wcmps)
from study.comparison import compare
from study.runner import execute
from study.scenes import load_scene
from study.spec import RunSpec


class VofRuns(TempDir, unittest.TestCase):
    def setUp(self):
        need_foam(self)
        need_wcmps(self)
        need_compare(self)
        super().setUp()
        self.ctx = context()
        self.scene = load_scene(SCENE)

    def test_run_cache_and_compare(self):
        spec = RunSpec(self.scene, "vof", "coarse", sets=dict(TINY_VOF_SETS), end_time=TINY_END)
        d = self.tmp / "runs" / "vof_coarse"
        rec = execute(spec, d, self.ctx)
        self.assertEqual(rec["status"], "ok", rec.get("reason"))
        self.assertEqual(rec["size_kind"], "cells")
        self.assertGreater(rec["size"], 500)
        self.assertGreater(rec["steps"], 0)
        self.assertAlmostEqual(rec["sim_time_s"], TINY_END, places=6)
        self.assertGreater(rec["wall_s"], 0)
        self.assertGreater(rec["max_rss_mb"], 10)
        self.assertTrue((d / "case" / "log.interFoam").is_file())
        self.assertFalse((self.scene.foam_case / "log.interFoam").exists()
                         and (self.scene.foam_case / "log.interFoam").stat().st_mtime > rec["started"],
                         "the run must not touch foamCases/")
        self.assertTrue(execute(spec, d, self.ctx)["reused"])
        spec2 = RunSpec(self.scene, "vof", "coarse", sets=dict(TINY_VOF_SETS, nAlphaSubCycles=2),
                        end_time=TINY_END)
        self.assertNotEqual(spec2.key(self.ctx), spec.key(self.ctx))

        mps = execute(RunSpec(self.scene, "mps", "coarse", sets=dict(TINY_MPS_SETS), end_time=TINY_END),
                      self.tmp / "runs" / "mps_coarse", self.ctx)
        self.assertTrue(mps["ok"], mps.get("reason"))
        win = self.scene.window_for(TINY_END)[:2]
        c = compare(self.scene, self.ctx, self.tmp / "cmp", mps=mps, vof=rec, window=win, plots=False)
        self.assertTrue(c["ok"], c.get("reason"))
        self.assertIn("nappe_elevation", c["curves"])
        self.assertIn("rmse", c["curves"]["nappe_elevation"]["mps_vs_vof"])
        self.assertIn("rmse", c["curves"]["nappe_elevation"]["vof_vs_reference"])
        again = compare(self.scene, self.ctx, self.tmp / "cmp", mps=mps, vof=rec, window=win, plots=False)
        self.assertTrue(again["reused"])


if __name__ == "__main__":
    unittest.main()
