"""The runner and its cache on tiny MPS runs (a few steps of the coarse ogee45_H100):
what a run records, reuse when nothing changed, a rerun when the case, an override or the
executable changed, an interrupted run redone, and a run that goes unstable classified
'failed' with the solver's reason and the time it failed."""
import os
import shutil
import threading
import unittest

from helpers import SCENE, TINY_END, TINY_MPS_SETS, TempDir, context, need_wcmps
from study.common import ROOT, read_json
from study.cache import cached
from study.runner import execute, run_many
from study.scenes import load_scene
from study.spec import RunSpec
from study.stability import classify


class MpsRuns(TempDir, unittest.TestCase):
    def setUp(self):
        need_wcmps(self)
        super().setUp()
        self.ctx = context()
        # a private copy of the case, so that editing it is allowed
        self.cases = self.tmp / "mpsCases"
        self.cases.mkdir()
        shutil.copy(ROOT / "mpsCases" / f"{SCENE}.toml", self.cases)
        self.scene = load_scene(SCENE, mps_dir=self.cases)

    def spec(self, **kw):
        sets = dict(TINY_MPS_SETS)
        sets.update(kw.pop("sets", {}))
        return RunSpec(self.scene, "mps", kw.pop("level", "coarse"), sets=sets,
                       end_time=kw.pop("end_time", TINY_END), **kw)

    def test_record_and_cache(self):
        d = self.tmp / "runs" / "mps_coarse"
        rec = execute(self.spec(), d, self.ctx)
        self.assertEqual(rec["status"], "ok", rec.get("reason"))
        self.assertFalse(rec["reused"])
        for k in ("wall_s", "cpu_s", "max_rss_mb", "size", "steps", "sim_time_s"):
            self.assertIsNotNone(rec[k], k)
        self.assertGreater(rec["steps"], 10)
        self.assertLess(rec["steps"], 100)
        self.assertGreater(rec["size"], 500)        # fluid + wall + dummy + buffer, no storage
        self.assertGreaterEqual(rec["sim_time_s"], TINY_END)
        self.assertAlmostEqual(rec["spacing_m"], 0.01)
        self.assertGreater(rec["max_rss_mb"], 1)
        self.assertTrue((d / "out" / "particles.pvd").is_file())
        stored = read_json(d / "run.json")
        self.assertEqual(stored["hash"], rec["hash"])
        self.assertIn("particles.spacing=0.01", stored["inputs"]["sets"])
        mtime = (d / "run.json").stat().st_mtime_ns

        again = execute(self.spec(), d, self.ctx)
        self.assertTrue(again["reused"])
        self.assertEqual((d / "run.json").stat().st_mtime_ns, mtime)

        # an override changes the inputs
        other = execute(self.spec(sets={"mps.beta": "0.95"}), d, self.ctx)
        self.assertFalse(other["reused"])
        self.assertNotEqual(other["hash"], rec["hash"])
        # so does the case file (even a comment: the hash is of its bytes) ...
        case = self.cases / f"{SCENE}.toml"
        case.write_text(case.read_text() + "\n# edited\n")
        edited = execute(self.spec(sets={"mps.beta": "0.95"}), d, self.ctx)
        self.assertFalse(edited["reused"])
        # ... and the thread count and the end time
        self.assertNotEqual(self.spec(threads=2).key(self.ctx), self.spec().key(self.ctx))
        self.assertNotEqual(self.spec(end_time=0.002).key(self.ctx), self.spec().key(self.ctx))

    def test_executable_is_an_input(self):
        ctx2 = context()
        ctx2.wcmps = self.tmp / "wcmps-copy"
        shutil.copy(self.ctx.wcmps, ctx2.wcmps)
        self.assertEqual(self.spec().key(ctx2), self.spec().key(self.ctx))    # same bytes
        with open(ctx2.wcmps, "ab") as f:
            f.write(b"\0")
        self.assertNotEqual(self.spec().key(ctx2), self.spec().key(self.ctx))
        snap = context().snapshot(self.tmp / "bin")
        self.assertTrue(snap.wcmps.is_file())
        self.assertTrue(snap.wcmps.name.startswith("wcmps-"))
        self.assertEqual(self.spec().key(snap), self.spec().key(self.ctx))
        # a snapshot given as the executable (WCMPS_EXE=results/.bin/wcmps-<sha>) is itself again
        again = context()
        again.wcmps = snap.wcmps
        self.assertEqual(again.snapshot(self.tmp / "bin").wcmps, snap.wcmps)

    def test_studies_started_together_snapshot_the_same_executables(self):
        # two studies launched at once used to share one temporary name, and one of them
        # failed (FileNotFoundError) when the other moved the half-written copy away
        folder = self.tmp / "bin-together"
        results, errors = [], []

        def snap():
            try:
                results.append(context().snapshot(folder))
            except Exception as e:  # noqa: BLE001 - the test reports any failure
                errors.append(e)
        threads = [threading.Thread(target=snap) for _ in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(errors, [])
        self.assertEqual(len({r.wcmps for r in results}), 1)
        self.assertTrue(os.access(results[0].wcmps, os.X_OK))
        self.assertEqual(sorted(p.name for p in folder.iterdir() if "." in p.name.split("-")[-1]), [])

    def test_interrupted_run_is_redone(self):
        d = self.tmp / "runs" / "x"
        rec = execute(self.spec(), d, self.ctx)
        # what a killed study leaves: started.json, no complete run.json
        (d / "run.json").unlink()
        (d / "started.json").write_text("{}")
        again = execute(self.spec(), d, self.ctx)
        self.assertFalse(again["reused"])
        self.assertEqual(again["hash"], rec["hash"])
        self.assertFalse((d / "started.json").exists())

    def test_unstable_run(self):
        # C = 2 breaks the Courant bound of eq. (21), and the plain difference form of (9)
        # clumps the particles (tensile instability): a particle moves more than Δl/2 within
        # 12 steps. (The default conservative form alone runs C = 2 to 0.05 s.)
        spec = self.spec(sets={"time.courant": "2.0", "mps.pressure_gradient": '"difference"'},
                         end_time=0.05, name="bad")
        rec = execute(spec, self.tmp / "runs" / "bad", self.ctx)
        self.assertEqual(rec["status"], "unstable")
        self.assertEqual(rec["rc"], 3)
        self.assertIsNotNone(rec["failure_time_s"])
        self.assertLess(rec["failure_time_s"], 0.05)
        cls, why = classify(rec, self.scene)
        self.assertEqual(cls, "failed")
        self.assertTrue(why, "a reason")
        # reused like any finished run (the map does not redo its failures)
        self.assertTrue(execute(spec, self.tmp / "runs" / "bad", self.ctx)["reused"])

    def test_names_and_timeouts(self):
        self.assertEqual(self.spec().name, f"mps_coarse_T{TINY_END:g}")
        self.assertEqual(RunSpec(self.scene, "mps", "fine").name, "mps_fine")
        self.assertEqual(RunSpec(self.scene, "mps", "fine", threads=2).name, "mps_fine_np2")
        # the wall-clock limit is not an input ...
        self.assertEqual(self.spec(timeout_s=5).key(self.ctx), self.spec().key(self.ctx))
        # ... but a run stopped by a limit is redone when a longer one is asked
        d = self.tmp / "runs" / "slow"
        rec = execute(self.spec(timeout_s=0.01, end_time=0.5, name="slow"), d, self.ctx)
        self.assertEqual(rec["status"], "timeout")
        self.assertTrue(execute(self.spec(timeout_s=0.01, end_time=0.5, name="slow"), d, self.ctx)["reused"])
        self.assertIsNone(cached(d, rec["hash"], 60))
        self.assertIsNone(cached(d, rec["hash"], None))

    def test_side_by_side(self):
        specs = [self.spec(name=f"r{i}", sets={"mps.beta": b}) for i, b in enumerate(("0.9", "0.95", "0.97"))]
        recs = run_many([(s, self.tmp / "runs" / s.name) for s in specs], self.ctx, jobs=2, log=lambda m: None)
        self.assertEqual([r["name"] for r in recs], ["r0", "r1", "r2"])
        self.assertTrue(all(r["status"] == "ok" for r in recs))
        self.assertEqual(len({r["hash"] for r in recs}), 3)


if __name__ == "__main__":
    unittest.main()
