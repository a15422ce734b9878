"""The Slurm executor on a real Slurm: a single-node cluster on this machine
(scripts/slurm-local: munged, MariaDB, slurmdbd, slurmctld and slurmd, every file in a
temporary folder), started here and stopped afterwards. A short study of two scenes run
through it gives the runs.csv of the local executor (every metric and the inputs' hash),
with Slurm's accounting beside the runner's own measurement; a second call submits
nothing; a job killed while it runs is reported failed and is not cached; Ctrl-C on the
study cancels its jobs.

Skipped, with the reason, where Slurm is not installed or the test is not root; with
STUDY_SLURM_REQUIRED=1 (.ci/run) those are failures instead."""
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import unittest
from pathlib import Path

from helpers import SCENE, TINY_END, TINY_MPS_SETS, TempDir, context, need_compare, need_wcmps
from study import executors
from study.common import ROOT, have_openfoam, read_json
from study.report import read_csv
from study.cache import RUN_JSON, SLURM_JSON, cached
from study.scenes import load_scene
from study.spec import RunSpec

SLURM_LOCAL = ROOT / "scripts" / "slurm-local"
CLUSTER = None
# the two scenes of the study, each a few steps at the coarse level
SCENES = [(SCENE, TINY_END), ("ogee60_H100", TINY_END)]
# what differs between two runs of the same inputs: the cost, and where it ran
TIMING = {"wall_s", "solver_wall_s", "cpu_s", "max_rss_mb", "tree_rss_mb", "reused",
          "run.particle_steps_per_s", "run.particle_steps"}


def _why_not():
    missing = [t for t in ("sbatch", "squeue", "sacct", "slurmctld", "slurmd", "slurmdbd",
                           "munged", "mariadbd") if not shutil.which(t)]
    if missing:
        return f"Slurm is not installed (no {', '.join(missing)}; scripts/deps installs it)"
    if os.geteuid() != 0:
        return "the single-node Slurm needs root (slurmd starts the jobs)"
    return None


def setUpModule():
    global CLUSTER
    why = _why_not()
    if why:
        if os.environ.get("STUDY_SLURM_REQUIRED") == "1":
            raise RuntimeError(why)
        raise unittest.SkipTest(why)
    CLUSTER = Path(tempfile.mkdtemp(prefix="slurm_cluster_"))
    unittest.addModuleCleanup(_down)
    # --owner: should this process be killed (ctest's timeout), the cluster stops itself
    p = subprocess.run([str(SLURM_LOCAL), "up", str(CLUSTER), "--owner", str(os.getpid())],
                       capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise RuntimeError(f"scripts/slurm-local up failed ({p.returncode}):\n{p.stderr}")
    os.environ["SLURM_CONF"] = str(CLUSTER / "etc" / "slurm.conf")
    os.environ["STUDY_SLURM_POLL_S"] = "1"


def _down():
    subprocess.run([str(SLURM_LOCAL), "down", str(CLUSTER)], capture_output=True, timeout=120)
    if os.environ.get("STUDY_KEEP_TMP"):
        print(f"kept {CLUSTER}")
    else:
        shutil.rmtree(CLUSTER, ignore_errors=True)


def study(*args):
    return subprocess.run([str(ROOT / "scripts" / "study"), *args], capture_output=True,
                          text=True, timeout=600)


def squeue(*jobs):
    p = subprocess.run(["squeue", "-h", "-r", "-t", "all", "-j", ",".join(map(str, jobs)),
                        "-o", "%i|%T"], capture_output=True, text=True)
    return executors.parse_squeue(p.stdout)


def wait_until(what, cond, timeout=120):
    t0 = time.monotonic()
    while not cond():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"not {what} after {timeout} s")
        time.sleep(0.5)


class SlurmStudy(TempDir, unittest.TestCase):
    def setUp(self):
        need_wcmps(self)
        need_compare(self)
        super().setUp()

    def test_same_runs_as_local(self):
        for scene, end in SCENES:
            methods = "mps,vof" if have_openfoam() and load_scene(scene).has_foam() else "mps"
            args = [scene, "--levels", "coarse", "--methods", methods, "--end-time", str(end),
                    "--no-plots"]
            local = study(*args, "--results", str(self.tmp / "local"))
            self.assertEqual(local.returncode, 0, local.stdout + local.stderr)
            slurm = study(*args, "--results", str(self.tmp / "slurm"), "--executor", "slurm")
            self.assertEqual(slurm.returncode, 0, slurm.stdout + slurm.stderr)
            self.assertIn("slurm: job", slurm.stdout)
            a = {r["run"]: r for r in read_csv(self.tmp / "local" / scene / "runs.csv")}
            b = {r["run"]: r for r in read_csv(self.tmp / "slurm" / scene / "runs.csv")}
            self.assertEqual(sorted(a), sorted(b))
            self.assertEqual(len(a), len(methods.split(",")))
            for run, ra in a.items():
                rb = b[run]
                metrics = {k for k in ra if k not in TIMING and not k.startswith("slurm.")}
                self.assertEqual(metrics, {k for k in rb if k not in TIMING and not k.startswith("slurm.")})
                self.assertTrue(any(k.startswith("ref.") and ra[k] is not None for k in ra), run)
                for k in sorted(metrics):
                    self.assertEqual(ra[k], rb[k], f"{scene}/{run}: {k}")
                # Slurm's accounting beside the runner's measurement
                self.assertEqual(rb["slurm.state"], "COMPLETED")
                self.assertRegex(str(rb["slurm.job"]), r"^\d+_\d+$")
                self.assertIsNotNone(rb["slurm.elapsed_s"])
                self.assertIsNotNone(rb["slurm.cpu_s"])
                self.assertIsNotNone(rb["wall_s"])
                self.assertNotIn("slurm.job", ra)
                acc = read_json(self.tmp / "slurm" / scene / "runs" / run / SLURM_JSON)
                self.assertEqual(acc["state"], "COMPLETED")
            # the cache does not know which executor made a run: a second call, either
            # executor, runs nothing
            again = study(*args, "--results", str(self.tmp / "slurm"), "--executor", "slurm")
            self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
            self.assertNotIn("slurm: job", again.stdout)
            self.assertIn(f"({len(a)} reused)", again.stdout)
            here = study(*args, "--results", str(self.tmp / "slurm"))
            self.assertIn(f"({len(a)} reused)", here.stdout, here.stdout + here.stderr)
            c = {r["run"]: r for r in read_csv(self.tmp / "slurm" / scene / "runs.csv")}
            for run in a:     # a reused run keeps the accounting of the job that made it
                self.assertEqual(c[run]["slurm.job"], b[run]["slurm.job"])

    def test_killed_job_is_failed_not_cached(self):
        scene = load_scene(SCENE)
        ctx = context()
        # two runs far longer than the test: one killed outright (SIGKILL of its processes,
        # as a lost node), one cancelled (SIGTERM, as scancel and the time limit do); one
        # after the other, so that a node of one CPU does as well
        specs = [RunSpec(scene, "mps", "coarse", name=f"long{i}", sets=dict(TINY_MPS_SETS),
                         end_time=5.0) for i in range(2)]
        items = [(s, self.tmp / "runs" / s.name) for s in specs]
        logs = []
        out = {}
        th = threading.Thread(target=lambda: out.update(recs=executors.SlurmExecutor().run(
            items, ctx, log=logs.append)))
        th.start()

        def running(task):
            wait_until(f"task {task} running", lambda: squeue(job).get((job, task)) == "RUNNING"
                       and (items[task][1] / "started.json").is_file())
            time.sleep(2.0)      # long enough for a sample of its memory

        try:
            wait_until("submitted", lambda: any(m.startswith("slurm: job") for m in logs), 60)
            job = int(re.search(r"slurm: job (\d+)", "\n".join(logs)).group(1))
            running(0)
            # (scancel --signal=KILL is a plain cancel: SIGKILL its processes instead)
            raw = subprocess.run(["squeue", "-h", "-j", f"{job}_0", "-o", "%A"], check=True,
                                 capture_output=True, text=True).stdout.strip()
            pids = subprocess.run(["scontrol", "listpids", raw], check=True, capture_output=True,
                                  text=True).stdout.splitlines()[1:]
            for line in pids:
                if line.split() and line.split()[0].isdigit():
                    try:
                        os.kill(int(line.split()[0]), signal.SIGKILL)
                    except ProcessLookupError:
                        pass
            running(1)
            subprocess.run(["scancel", f"{job}_1"], check=True)
        finally:
            th.join(300)
        self.assertFalse(th.is_alive())
        recs = out["recs"]
        for (spec, d), rec in zip(items, recs):
            self.assertEqual(rec["status"], "failed", rec)
            self.assertFalse(rec["ok"])
            self.assertFalse(rec["reused"])
            self.assertIn(f"Slurm job {job}_", rec["reason"])
            self.assertIsNone(cached(d, spec.key(ctx)), spec.name)
            self.assertIn(rec["slurm"]["state"], executors.TERMINAL)
            self.assertNotEqual(rec["slurm"]["state"], "COMPLETED")
            self.assertIsNotNone(rec["slurm"]["elapsed_s"])
            self.assertEqual(read_json(d / SLURM_JSON)["job"], rec["slurm"]["job"])
        # the killed one left only what a run has while it runs
        self.assertFalse((items[0][1] / RUN_JSON).exists())
        self.assertTrue((items[0][1] / "started.json").exists())
        # the cancelled one stopped itself: its run.json says interrupted, incomplete
        self.assertIn("CANCELLED", recs[1]["reason"])
        stored = read_json(items[1][1] / RUN_JSON)
        self.assertEqual(stored["status"], "interrupted")
        self.assertFalse(stored["complete"])
        self.assertTrue(any("failed" in m for m in logs))

    def test_bad_partition(self):
        p = study(SCENE, "--levels", "coarse", "--methods", "mps", "--end-time", str(TINY_END),
                  "--results", str(self.tmp), "--executor", "slurm", "--partition", "nosuch")
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        self.assertIn("sbatch refused the job", p.stderr)
        self.assertIn("nosuch", p.stderr)

    def test_interrupt_cancels_jobs(self):
        p = subprocess.Popen([str(ROOT / "scripts" / "study"), SCENE, "--levels", "coarse",
                              "--methods", "mps", "--end-time", "5", "--results", str(self.tmp),
                              "--executor", "slurm"], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        lines = []
        try:
            for line in p.stdout:
                lines.append(line)
                m = re.search(r"slurm: job (\d+)", line)
                if m:
                    job = int(m.group(1))
                    break
            else:
                self.fail("no job submitted:\n" + "".join(lines))
            wait_until("running", lambda: set(squeue(job).values()) == {"RUNNING"})
            p.send_signal(signal.SIGINT)
            rest, _ = p.communicate(timeout=120)
        finally:
            if p.poll() is None:
                p.kill()
        self.assertEqual(p.returncode, 130, "".join(lines) + rest)
        self.assertIn(f"cancelled job(s) {job}", rest)
        wait_until("cancelled", lambda: set(squeue(job).values()) <= executors.TERMINAL, 60)
        self.assertNotIn("COMPLETED", squeue(job).values())


if __name__ == "__main__":
    unittest.main()
