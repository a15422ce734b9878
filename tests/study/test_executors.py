"""The executors without a cluster: the Slurm job script, what is read from sbatch, squeue
and sacct, the time limits, the round trip of a run through its batch file, the options'
checks, and that the local executor is the thread pool it always was."""
import argparse
import os
import subprocess
import sys
import unittest
from pathlib import Path

from helpers import SCENE, TINY_END, TINY_MPS_SETS, TempDir, context, need_wcmps
from study import executors as ex
from study.common import ROOT, write_json
from study.cache import cached
from study.runner import Context, run_many
from study.scenes import load_scene
from study.spec import RunSpec

# What sacct printed for a two-task array on the single-node cluster of scripts/slurm-local
# (`sacct -n -P --format=SACCT_FIELDS`), task 1 cancelled while it ran.
SACCT = """\
7_0|8|COMPLETED|0:0|4|00:02.787||localhost|2026-12-16T17:58:45|2026-12-16T17:58:46|2026-12-16T17:58:50
7_0.batch|8.batch|COMPLETED|0:0|4|00:02.787|63812K|localhost|2026-12-16T17:58:46|2026-12-16T17:58:46|2026-12-16T17:58:50
7_0.extern|8.extern|COMPLETED|0:0|4|00:00:00|1.5M|localhost|2026-12-16T17:58:46|2026-12-16T17:58:46|2026-12-16T17:58:50
7_1|7|CANCELLED by 0|0:15|65|01:02:03||localhost|2026-12-16T17:58:45|2026-12-16T17:58:46|2026-12-16T17:59:51
7_1.batch|7.batch|CANCELLED|0:15|65|1-00:00:01.5|2G|localhost|2026-12-16T17:58:46|2026-12-16T17:58:46|2026-12-16T17:59:51
7_[2-5%2]|7|PENDING|0:0|0|00:00:00||None assigned|2026-12-16T17:58:45|Unknown|Unknown
"""


class Parsing(unittest.TestCase):
    def test_sacct(self):
        acc = ex.parse_sacct(SACCT)
        self.assertEqual(sorted(acc), [(7, 0), (7, 1)])
        a = acc[(7, 0)]
        self.assertEqual(a["state"], "COMPLETED")
        self.assertEqual(a["job"], "7_0")
        self.assertEqual(a["elapsed_s"], 4.0)
        self.assertAlmostEqual(a["cpu_s"], 2.787)
        self.assertAlmostEqual(a["max_rss_mb"], 63812 / 1024)    # the largest of its steps
        self.assertEqual(a["node"], "localhost")
        b = acc[(7, 1)]
        self.assertEqual(b["state"], "CANCELLED")
        self.assertEqual(b["state_detail"], "CANCELLED by 0")
        self.assertEqual(b["exit_code"], "0:15")
        self.assertEqual(b["cpu_s"], 3723.0)
        self.assertEqual(b["max_rss_mb"], 2048.0)

    def test_times_and_memory(self):
        self.assertAlmostEqual(ex.parse_cpu_time("00:02.787"), 2.787)
        self.assertEqual(ex.parse_cpu_time("01:02:03"), 3723)
        self.assertEqual(ex.parse_cpu_time("2-00:00:10"), 2 * 86400 + 10)
        self.assertIsNone(ex.parse_cpu_time(""))
        self.assertEqual(ex.parse_memory_mb("1024K"), 1.0)
        self.assertEqual(ex.parse_memory_mb("3M"), 3.0)
        self.assertEqual(ex.parse_memory_mb("1048576"), 1.0)       # bytes
        self.assertIsNone(ex.parse_memory_mb(""))

    def test_squeue_and_sbatch(self):
        st = ex.parse_squeue("12_0|COMPLETED\n12_1|RUNNING\n  12_2|PENDING\n13_0|CANCELLED\n")
        self.assertEqual(st, {(12, 0): "COMPLETED", (12, 1): "RUNNING", (12, 2): "PENDING",
                              (13, 0): "CANCELLED"})
        self.assertEqual(ex.parse_job_id("123\n"), 123)
        self.assertEqual(ex.parse_job_id("123;cluster"), 123)
        with self.assertRaises(RuntimeError):
            ex.parse_job_id("sbatch: error: invalid partition")

    def test_time_limits(self):
        for ok in ("30", "30:00", "2:00:00", "1-0", "1-12:00", "2-00:00:00", "UNLIMITED"):
            self.assertTrue(ex.valid_time_limit(ok), ok)
        for bad in ("", "abc", "1h", "-5", "1:2:3:4"):
            self.assertFalse(ex.valid_time_limit(bad), bad)


class Specs(TempDir, unittest.TestCase):
    def setUp(self):
        super().setUp()
        self.scene = load_scene(SCENE)

    def spec(self, method="mps", **kw):
        return RunSpec(self.scene, method, "coarse", end_time=kw.pop("end_time", TINY_END), **kw)

    def test_resources_and_time_limit(self):
        self.assertEqual(ex.resources(self.spec(threads=4)), (1, 4))            # MPS threads
        if self.scene.has_foam():
            self.assertEqual(ex.resources(self.spec("vof", threads=4)), (4, 1))  # MPI ranks
        runs = [self.spec(timeout_s=900), self.spec(timeout_s=30)]
        self.assertEqual(ex.time_limit_for(runs, env={}), "25")      # 15 min + 10
        self.assertEqual(ex.time_limit_for(runs, "1:00:00", env={}), "1:00:00")
        self.assertIsNone(ex.time_limit_for(runs, env={"SBATCH_TIMELIMIT": "5"}))
        self.assertIsNone(ex.time_limit_for([self.spec()], env={}))

    def test_job_script(self):
        s = ex.job_script(Path("res dir/.slurm/b/batch.json"), 3, 1, 4, "study-x",
                          Path("res dir/.slurm/b"), max_running=2, python="/usr/bin/python3",
                          root=Path("src tree"))
        lines = s.splitlines()
        self.assertEqual(lines[0], "#!/bin/bash")
        for want in ("#SBATCH --array=0-2%2", "#SBATCH --nodes=1", "#SBATCH --ntasks=1",
                     "#SBATCH --cpus-per-task=4", "#SBATCH --job-name=study-x",
                     "#SBATCH --output=res dir/.slurm/b/slurm-%A_%a.out"):
            self.assertIn(want, lines)
        self.assertIn("export PYTHONPATH='src tree'${PYTHONPATH:+:$PYTHONPATH}", lines)
        self.assertEqual(lines[-1], "exec /usr/bin/python3 -m study.run_one "
                                    "'res dir/.slurm/b/batch.json' \"$SLURM_ARRAY_TASK_ID\"")
        # no directive after the first command: sbatch would not read it
        first_cmd = next(i for i, l in enumerate(lines) if l and not l.startswith("#"))
        self.assertFalse(any(l.startswith("#SBATCH") for l in lines[first_cmd:]))
        self.assertIn("#SBATCH --array=0-2", ex.job_script(Path("b.json"), 3, 2, 1, "x", Path(".")).splitlines())
        # partition, account and limit go on the command line (over $SBATCH_*)
        e = ex.SlurmExecutor(partition="short", account="proj", time_limit="10",
                             sbatch_args=["--qos=low"])
        self.assertEqual(e.submit_args([self.spec()]),
                         ["--partition=short", "--account=proj", "--time=10", "--qos=low"])

    def test_spec_round_trip(self):
        sp = self.spec(sets=dict(TINY_MPS_SETS), threads=2, timeout_s=60, name="x",
                       case_text="# a derived case\n")
        ctx = Context(wcmps=ROOT / "no-wcmps", compare=ROOT / "no-compare", nice=["nice"])
        back = RunSpec.from_json(sp.to_json())
        self.assertEqual(back, sp)
        ctx2 = Context.from_json(ctx.to_json())
        self.assertEqual(ctx2.to_json(), ctx.to_json())
        ctx.foam_solvers = None
        self.assertIsNone(Context.from_json(ctx.to_json()).foam_solvers)    # stock stays stock

    def test_options(self):
        def parse(*argv):
            ap = argparse.ArgumentParser()
            ap.add_argument("--jobs", type=int)
            ex.add_arguments(ap)
            a = ap.parse_args(list(argv))
            return ex.from_args(a, ap)
        e = parse()
        self.assertIsInstance(e, ex.LocalExecutor)
        self.assertEqual(e.jobs, 1)
        self.assertEqual(parse("--jobs", "3").jobs, 3)
        for bad in (["--executor", "slurm", "--time-limit", "1h"],
                    ["--executor", "slurm", "--sbatch-arg", "qos=x"],
                    ["--executor", "pbs"]):
            with self.assertRaises(SystemExit) as c, open(os.devnull, "w") as null:
                sys.stderr, old = null, sys.stderr
                try:
                    parse(*bad)
                finally:
                    sys.stderr = old
            self.assertEqual(c.exception.code, 2, bad)

    def test_record_of_an_ended_job(self):
        sp = self.spec()
        d = self.tmp / "runs" / sp.name
        d.mkdir(parents=True)
        out = self.tmp / "slurm-7_0.out"
        out.write_text("ogee45_H100/x: running\nslurmstepd: error: *** JOB 8 CANCELLED ***\n")
        e = ex.SlurmExecutor()
        acc = {"job": "7_0", "state": "CANCELLED", "state_detail": "CANCELLED by 0",
               "exit_code": "0:15", "output": str(out)}
        # nothing written: the job's last words
        r = e._record(sp, d, "k", acc)
        self.assertEqual((r["status"], r["ok"], r["reused"]), ("failed", False, False))
        self.assertEqual(r["reason"], "Slurm job 7_0 CANCELLED by 0, exit code 0:15; "
                                      "slurmstepd: error: *** JOB 8 CANCELLED ***")
        # an interrupted run: its own status and cost
        write_json(d / "run.json", {"hash": "k", "complete": False, "status": "interrupted",
                                    "reason": "stopped", "wall_s": 3.0})
        r = e._record(sp, d, "k", acc)
        self.assertEqual(r["status"], "failed")
        self.assertIn("interrupted: stopped", r["reason"])
        self.assertEqual(r["wall_s"], 3.0)
        # an older run of other inputs, the job cancelled before it ran: not "other inputs"
        write_json(d / "run.json", {"hash": "old", "complete": True, "status": "ok"})
        r = e._record(sp, d, "k", acc)
        self.assertEqual(r["status"], "failed")
        self.assertNotIn("other inputs", r["reason"])
        self.assertNotIn("wall_s", r)
        # ... but a job that completed with other inputs is an error
        r = e._record(sp, d, "k", dict(acc, state="COMPLETED", state_detail="COMPLETED"))
        self.assertEqual(r["status"], "error")
        self.assertIn("other inputs", r["reason"])
        # a complete run of these inputs is the result, whatever the job's state
        write_json(d / "run.json", {"hash": "k", "complete": True, "status": "unstable", "ok": False})
        r = e._record(sp, d, "k", acc)
        self.assertEqual(r["status"], "unstable")
        self.assertFalse(r["reused"])

    def test_bad_batch_file(self):
        bad = self.tmp / "batch.json"
        write_json(bad, {"format": 1, "runs": []})
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        p = subprocess.run([sys.executable, "-m", "study.run_one", str(bad), "0"], env=env,
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("not 0", p.stderr)
        bad.write_text("{")
        p = subprocess.run([sys.executable, "-m", "study.run_one", str(bad), "0"], env=env,
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("not a batch file", p.stderr)


class JobSide(TempDir, unittest.TestCase):
    """study.run_one on a batch file: the same folder and record as runner.execute."""

    def setUp(self):
        need_wcmps(self)
        super().setUp()
        self.scene = load_scene(SCENE)

    def test_run_one_is_a_local_run(self):
        ctx = context()
        sp = RunSpec(self.scene, "mps", "coarse", sets=dict(TINY_MPS_SETS), end_time=TINY_END)
        d = self.tmp / "runs" / sp.name
        write_json(self.tmp / "batch.json", {"format": 1, "force": False, "ctx": ctx.to_json(),
                                             "runs": [{"spec": sp.to_json(), "run_dir": str(d),
                                                       "key": sp.key(ctx)}]})
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        p = subprocess.run([sys.executable, "-m", "study.run_one", str(self.tmp / "batch.json"), "0"],
                           env=env, capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        rec = cached(d, sp.key(ctx))
        self.assertIsNotNone(rec)
        self.assertEqual(rec["status"], "ok")
        local = run_many([(sp, self.tmp / "local" / sp.name)], ctx, log=lambda m: None)[0]
        for k in ("hash", "steps", "size", "sim_time_s", "status", "inputs"):
            self.assertEqual(rec[k], local[k], k)
        self.assertEqual(sorted(p.name for p in d.iterdir()),
                         sorted(p.name for p in (self.tmp / "local" / sp.name).iterdir()))
        # the local executor reuses what the job made
        again = run_many([(sp, d)], ctx, log=lambda m: None)[0]
        self.assertTrue(again["reused"])


if __name__ == "__main__":
    unittest.main()
