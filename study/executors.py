"""Where a study's runs run: side by side on this machine (LocalExecutor, the default), or
as the jobs of a Slurm cluster (SlurmExecutor). Both take [(spec, run_dir), ...] and give
back the records in that order. Either way the run folder, run.json and the cost are
written by runner.execute in the process that runs the solver (here, or the job's
`python3 -m study.run_one`), so the cache, the resume rule and the reports do not know
which executor ran a run.

With Slurm the runner submits one job array per batch of runs that ask for the same
resources (MPS: one task of --np CPUs; VOF: --np tasks of one CPU, on one node), waits for
it (squeue every few seconds, progress in the log), reads what each job wrote, and keeps
Slurm's accounting of each job (sacct: elapsed, CPU time, MaxRSS) in <run>/slurm.json;
Ctrl-C cancels its jobs (scancel). The results folder, the source tree and the executables'
snapshot (results/.bin) must be on a file system the compute nodes share.
"""
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

from .common import JOBS_HELP as common_jobs_help, PYTHON, ROOT, read_json, write_json
from .cache import RUN_JSON, SLURM_JSON, attach_accounting, cached
from .measure import kill_all
from .runner import estimated_cost, execute, failed_record, summary_line

EXECUTORS = ("local", "slurm")


def add_arguments(ap):
    """The executor options of scripts/study, stability, claims and accuracy."""
    g = ap.add_argument_group("where the runs run (README \"Studies on a cluster\")")
    g.add_argument("--executor", choices=EXECUTORS, default="local",
                   help="local: side by side on this machine (default); slurm: one sbatch "
                        "job per run, job arrays, waited for here")
    g.add_argument("--partition", help="Slurm partition (default $SBATCH_PARTITION, else "
                                       "the cluster's default)")
    g.add_argument("--account", help="Slurm account (default $SBATCH_ACCOUNT)")
    g.add_argument("--time-limit", help="Slurm time limit of each run's job, e.g. 2:00:00 "
                   "(default $SBATCH_TIMELIMIT, else the run's wall-clock limit plus 10 min "
                   "where it has one, else the partition's)")
    g.add_argument("--sbatch-arg", action="append", default=[], metavar="OPTION",
                   help="one more sbatch option, e.g. --sbatch-arg=--qos=short (repeatable)")


JOBS_HELP = common_jobs_help   # --jobs' help (study.common.add_study_arguments); kept importable here


def from_args(a, ap):
    """The executor that the parsed options ask for (a.jobs: None = the default)."""
    if a.executor == "local":
        return LocalExecutor(a.jobs or 1)
    if a.jobs is not None and a.jobs < 1:
        ap.error("--jobs must be at least 1")
    if a.time_limit and not valid_time_limit(a.time_limit):
        ap.error(f"--time-limit {a.time_limit!r}: not a Slurm time "
                 "(minutes, [days-]hours:minutes:seconds, ...)")
    for arg in a.sbatch_arg:
        if not arg.startswith("-") or "\n" in arg:
            ap.error(f"--sbatch-arg {arg!r}: an sbatch option such as --qos=short")
    missing = [t for t in ("sbatch", "squeue", "scancel") if not shutil.which(t)]
    if missing:
        ap.error(f"--executor slurm: no {', '.join(missing)} on PATH (run on a Slurm "
                 "cluster's login node; scripts/slurm-local makes one on this machine)")
    return SlurmExecutor(partition=a.partition, account=a.account, time_limit=a.time_limit,
                         max_running=a.jobs, sbatch_args=a.sbatch_arg)


class LocalExecutor:
    """At most `jobs` runs side by side in threads of this process, longest first."""
    name = "local"

    def __init__(self, jobs=1):
        self.jobs = max(1, jobs)

    def run(self, items, ctx, force=False, log=print):
        order = sorted(range(len(items)), key=lambda i: -estimated_cost(items[i][0]))
        results = [None] * len(items)
        with ThreadPoolExecutor(max_workers=self.jobs) as ex:
            futs = {ex.submit(execute, items[i][0], items[i][1], ctx, force, log): i
                    for i in order}
            try:
                for fut in as_completed(futs):
                    i = futs[fut]
                    try:
                        results[i] = fut.result()
                    except Exception as e:   # a broken run never stops the others
                        spec = items[i][0]
                        log(f"{spec.scene.name}/{spec.name}: error: {e}")
                        results[i] = failed_record(spec, "error", str(e))
            except KeyboardInterrupt:
                kill_all()
                for f in futs:
                    f.cancel()
                raise
        return results


# --- Slurm: the job script, and what squeue and sacct say ------------------------------

# States after which a job runs no more (squeue --states=all, sacct); the rest wait.
TERMINAL = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "OUT_OF_MEMORY", "NODE_FAIL",
            "PREEMPTED", "BOOT_FAIL", "DEADLINE", "REVOKED", "SPECIAL_EXIT"}

_TIME_LIMIT = re.compile(r"^(?:\d+|\d+:\d{1,2}|\d+:\d{1,2}:\d{1,2}|\d+-\d+(?::\d{1,2}){0,2}"
                         r"|UNLIMITED|INFINITE)$")


def valid_time_limit(s):
    return bool(_TIME_LIMIT.match(s))


def resources(spec):
    """(ntasks, cpus per task) of a run: the MPS threads share one process; interFoam's
    ranks are MPI processes (Allrun's mpirun, on the one node of the job)."""
    return (spec.threads, 1) if spec.method == "vof" else (1, spec.threads)


def time_limit_for(specs, given=None, env=os.environ):
    """The --time of a batch's jobs, or None for sbatch's own default: the option, else
    $SBATCH_TIMELIMIT (sbatch reads it itself), else the largest wall-clock limit of the
    runs plus 10 minutes (so that a run stops itself at its limit, as here, and is
    recorded as "timeout" rather than killed), else none."""
    if given:
        return given
    if env.get("SBATCH_TIMELIMIT"):
        return None
    limits = [s.timeout_s for s in specs]
    if limits and all(l is not None for l in limits):
        return str(int(math.ceil(max(limits) / 60.0)) + 10)
    return None


def job_script(batch_json, n, ntasks, cpus, job_name, out_dir, max_running=None,
               python=PYTHON, root=ROOT):
    """The sbatch script of a batch of n runs: an array, task i runs batch_json's run i.
    Partition, account and time limit are not here but on sbatch's command line, where
    they take precedence over $SBATCH_* as the options of the scripts should."""
    array = f"0-{n - 1}" + (f"%{max_running}" if max_running else "")
    q = shlex.quote
    return "\n".join([
        "#!/bin/bash",
        f"#SBATCH --job-name={job_name}",
        f"#SBATCH --array={array}",
        "#SBATCH --nodes=1",
        f"#SBATCH --ntasks={ntasks}",
        f"#SBATCH --cpus-per-task={cpus}",
        f"#SBATCH --output={out_dir}/slurm-%A_%a.out",
        "# One run of the study runner (study/executors.py): the array task's index picks",
        "# the run in batch.json; study.run_one writes its folder exactly as a local run.",
        f"export PYTHONPATH={q(str(root))}${{PYTHONPATH:+:$PYTHONPATH}}",
        f"exec {q(str(python))} -m study.run_one {q(str(batch_json))} \"$SLURM_ARRAY_TASK_ID\"",
        ""])


def parse_job_id(out):
    """The job id of `sbatch --parsable` ("123" or "123;cluster")."""
    s = out.strip().split(";")[0]
    if not s.isdigit():
        raise SlurmError(f"sbatch said {out.strip()!r}, not a job id")
    return int(s)


def parse_squeue(text):
    """{(job, task): state} of `squeue -h -r -t all -o %i|%T` (one array task a line)."""
    out = {}
    for line in text.splitlines():
        m = re.match(r"^\s*(\d+)_(\d+)\|(\w+)", line)
        if m:
            out[(int(m.group(1)), int(m.group(2)))] = m.group(3)
    return out


SACCT_FIELDS = "JobID,JobIDRaw,State,ExitCode,ElapsedRaw,TotalCPU,MaxRSS,NodeList,Submit,Start,End"


def parse_cpu_time(s):
    """Seconds of a Slurm time such as 00:02.787, 01:02:03 or 1-02:03:04."""
    s = (s or "").strip()
    if not s or s in ("INVALID", "Unknown"):
        return None
    days = 0
    if "-" in s:
        d, s = s.split("-", 1)
        days = int(d)
    parts = [float(p) for p in s.split(":")]
    secs = 0.0
    for p in parts:
        secs = secs * 60 + p
    return days * 86400 + secs


_UNITS = {"": 1, "K": 1024, "M": 1024 ** 2, "G": 1024 ** 3, "T": 1024 ** 4, "P": 1024 ** 5}


def parse_memory_mb(s):
    """MiB of a sacct memory field (63812K, 1.5G; bytes without a suffix)."""
    m = re.match(r"^\s*([0-9.]+)\s*([KMGTP]?)\s*$", s or "")
    if not m:
        return None
    return float(m.group(1)) * _UNITS[m.group(2)] / 1024 ** 2


def parse_sacct(text):
    """{(job, task): accounting} of `sacct -n -P --format=SACCT_FIELDS`: the state, exit
    code, elapsed seconds and CPU seconds of the job, and the largest MaxRSS of its steps
    (the job's own line has none)."""
    jobs = {}
    keys = SACCT_FIELDS.split(",")
    for line in text.splitlines():
        f = line.split("|")
        if len(f) < len(keys):
            continue
        r = dict(zip(keys, f))
        m = re.match(r"^(\d+)_(\d+)(?:\.(\S+))?$", r["JobID"])
        if not m:            # a pending array's 123_[4-7], or not ours
            continue
        key = (int(m.group(1)), int(m.group(2)))
        acc = jobs.setdefault(key, {"job": f"{key[0]}_{key[1]}", "max_rss_mb": None})
        rss = parse_memory_mb(r["MaxRSS"])
        if rss is not None:
            acc["max_rss_mb"] = max(acc["max_rss_mb"] or 0.0, rss)
        if m.group(3) is None:
            elapsed = r["ElapsedRaw"].strip()
            acc.update({"job_id_raw": r["JobIDRaw"], "state": r["State"].split()[0],
                        "state_detail": r["State"], "exit_code": r["ExitCode"],
                        "elapsed_s": float(elapsed) if elapsed.isdigit() else None,
                        "cpu_s": parse_cpu_time(r["TotalCPU"]), "node": r["NodeList"],
                        "submit": r["Submit"], "start": r["Start"], "end": r["End"]})
    return jobs


class SlurmError(RuntimeError):
    """Slurm refused or lost the jobs (a bad partition, account or time limit; no
    controller): the scripts say so and exit 2."""


class SlurmExecutor:
    """Each run a task of a Slurm job array; see the module's docstring."""
    name = "slurm"

    def __init__(self, partition=None, account=None, time_limit=None, max_running=None,
                 sbatch_args=(), poll_s=None, accounting_wait_s=60.0, squeue_patience_s=600.0):
        self.partition, self.account, self.time_limit = partition, account, time_limit
        self.max_running = max_running
        self.sbatch_args = list(sbatch_args)
        self.poll_s = float(poll_s or os.environ.get("STUDY_SLURM_POLL_S", 5.0))
        self.accounting_wait_s = accounting_wait_s
        self.squeue_patience_s = squeue_patience_s

    def submit_args(self, specs):
        args = []
        if self.partition:
            args.append(f"--partition={self.partition}")
        if self.account:
            args.append(f"--account={self.account}")
        t = time_limit_for(specs, self.time_limit)
        if t:
            args.append(f"--time={t}")
        return args + self.sbatch_args

    def run(self, items, ctx, force=False, log=print):
        results = [None] * len(items)
        todo = []
        for i, (spec, run_dir) in enumerate(items):
            try:
                key = spec.key(ctx)
            except Exception as e:
                log(f"{spec.scene.name}/{spec.name}: error: {e}")
                results[i] = failed_record(spec, "error", str(e))
                continue
            rec = None if force else cached(run_dir, key, spec.timeout_s)
            if rec is not None:
                rec["reused"] = True
                results[i] = attach_accounting(rec, run_dir)
            else:
                todo.append((i, key))
        if not todo:
            return results
        todo.sort(key=lambda t: -estimated_cost(items[t[0]][0]))
        groups = {}
        for i, key in todo:
            groups.setdefault(resources(items[i][0]), []).append((i, key))
        tasks = {}            # (job, task) -> (item index, key, the job's output file)
        jobs = []
        try:
            for (ntasks, cpus), members in groups.items():
                job, folder = self._submit(items, members, ctx, force, ntasks, cpus, log)
                jobs.append(job)
                for t, (i, key) in enumerate(members):
                    tasks[(job, t)] = (i, key, folder / f"slurm-{job}_{t}.out")
            states = self._wait(jobs, tasks, log, lambda jt, st: log(
                self._ended_line(items[tasks[jt][0]], tasks[jt][1], jt, st)))
        except (KeyboardInterrupt, SlurmError):
            # none of a batch half submitted or abandoned keeps running
            if jobs:
                subprocess.run(["scancel", *map(str, jobs)], capture_output=True)
                log(f"slurm: cancelled job(s) {', '.join(map(str, jobs))}")
            raise
        acc = self._accounting(jobs, set(tasks), log)
        for jt, (i, key, out) in tasks.items():
            spec, run_dir = items[i]
            a = dict(acc.get(jt) or {"job": f"{jt[0]}_{jt[1]}"}, output=str(out))
            a["state"] = a.get("state") or states.get(jt) or "UNKNOWN"
            rec = self._record(spec, Path(run_dir), key, a)
            if Path(run_dir).is_dir():
                write_json(Path(run_dir) / SLURM_JSON, dict(a, hash=key))
            rec["slurm"] = dict(a, hash=key)
            results[i] = rec
            if not rec.get("ok"):
                log(summary_line(spec, rec))
        return results

    @staticmethod
    def _ended_line(item, key, jt, state):
        """How a task that has just ended is logged: what its run.json says, if it wrote one."""
        spec, run_dir = item
        rec = read_json(Path(run_dir) / RUN_JSON) or {}
        head = f"[Slurm job {jt[0]}_{jt[1]} {state}] "
        if rec.get("hash") != key:
            return head + f"{spec.scene.name}/{spec.name}: no run.json of its own"
        return head + summary_line(spec, rec)

    def _submit(self, items, members, ctx, force, ntasks, cpus, log):
        parents = [str(Path(items[i][1]).resolve().parent) for i, _ in members]
        stamp = time.strftime("%Y%m%d-%H%M%S")
        base = Path(os.path.commonpath(parents)) / ".slurm"
        base.mkdir(parents=True, exist_ok=True)
        k = 0
        while (base / f"{stamp}-{os.getpid()}-{k}").exists():
            k += 1
        folder = base / f"{stamp}-{os.getpid()}-{k}"
        folder.mkdir()
        runs = [{"spec": items[i][0].to_json(), "run_dir": str(Path(items[i][1]).resolve()),
                 "key": key} for i, key in members]
        write_json(folder / "batch.json", {"format": 1, "force": force, "ctx": ctx.to_json(),
                                           "runs": runs})
        scenes = sorted({items[i][0].scene.name for i, _ in members})
        name = "study-" + (scenes[0] if len(scenes) == 1 else f"{len(scenes)}scenes")
        (folder / "job.sh").write_text(job_script(folder / "batch.json", len(members), ntasks,
                                                  cpus, name, folder, self.max_running))
        cmd = ["sbatch", "--parsable", f"--chdir={folder}", *self.submit_args(
            [items[i][0] for i, _ in members]), str(folder / "job.sh")]
        (folder / "submit.txt").write_text(" ".join(shlex.quote(c) for c in cmd) + "\n")
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            raise SlurmError(f"sbatch refused the job ({p.returncode}): {p.stderr.strip()} "
                             f"(the batch: {folder})")
        job = parse_job_id(p.stdout)
        log(f"slurm: job {job}: {len(members)} run(s) of {ntasks} task(s) x {cpus} CPU(s) "
            f"({folder})")
        return job, folder

    def _wait(self, jobs, tasks, log, on_end):
        """Until every task has ended (on_end(task, state) as each does); {(job, task): last
        state seen}."""
        seen = {}
        ended = set()
        last = None
        missing_since = {}
        failing_since = None
        while len(ended) < len(tasks):
            p = subprocess.run(["squeue", "-h", "-r", "-t", "all", "-j", ",".join(map(str, jobs)),
                                "-o", "%i|%T"], capture_output=True, text=True)
            now = parse_squeue(p.stdout) if p.returncode == 0 else None
            if now is None:
                # a controller that restarts is a pause; one gone for good is an error
                if failing_since is None:
                    failing_since = time.monotonic()
                    log(f"slurm: squeue failed ({p.stderr.strip()}); trying again")
                elif time.monotonic() - failing_since > self.squeue_patience_s:
                    raise SlurmError(f"squeue has failed for {self.squeue_patience_s:.0f} s "
                                       f"({p.stderr.strip()}); jobs {jobs} left as they are")
            else:
                failing_since = None
            for jt in tasks:
                if jt in ended:
                    continue
                st = (now or {}).get(jt)
                if st:
                    seen[jt] = st
                    missing_since.pop(jt, None)
                if st in TERMINAL:
                    ended.add(jt)
                    on_end(jt, st)
                elif now is not None and st is None:
                    # gone from squeue without an end seen (purged, or a lost poll): after
                    # a few polls, sacct says what became of it
                    t0 = missing_since.setdefault(jt, time.monotonic())
                    if time.monotonic() - t0 > 3 * self.poll_s + 5:
                        ended.add(jt)
                        on_end(jt, seen.get(jt, "gone from squeue"))
            counts = {}
            for jt in tasks:
                s = "done" if jt in ended else (seen.get(jt) or "submitted").lower()
                counts[s] = counts.get(s, 0) + 1
            msg = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
            if msg != last:
                log(f"slurm: {len(ended)}/{len(tasks)} runs done ({msg})")
                last = msg
            if len(ended) < len(tasks):
                time.sleep(self.poll_s)
        return seen

    def _accounting(self, jobs, want, log):
        """sacct's lines of the tasks in want, once they all have an end (the controller
        hands them to the database a little after the job ends); {} without accounting
        (a cluster without slurmdbd: the runs keep only the runner's own measurement)."""
        t0 = time.monotonic()
        acc = {}
        while True:
            try:
                p = subprocess.run(["sacct", "-n", "-P", "-j", ",".join(map(str, jobs)),
                                    f"--format={SACCT_FIELDS}"], capture_output=True, text=True)
                err = p.stderr.strip() if p.returncode != 0 else None
            except OSError as e:
                err = str(e)
            if err is not None:
                log(f"slurm: no accounting from sacct ({err}); runs.csv has the runner's "
                    "own measurement only")
                return {}
            acc = parse_sacct(p.stdout)
            if all(acc.get(jt, {}).get("state") in TERMINAL for jt in want):
                return acc
            if time.monotonic() - t0 > self.accounting_wait_s:
                return acc
            time.sleep(2.0)

    def _record(self, spec, run_dir, key, acc):
        rec = cached(run_dir, key, spec.timeout_s)
        if rec is not None:
            rec["reused"] = False
            return rec
        stored = read_json(run_dir / RUN_JSON) or {}
        state = acc.get("state")
        what = f"Slurm job {acc['job']} {acc.get('state_detail') or state}" + \
            (f", exit code {acc['exit_code']}" if acc.get("exit_code") else "")
        if stored.get("hash") != key:
            if stored.get("hash") and state == "COMPLETED":
                return failed_record(spec, "error", f"{what}: the job ran other inputs (hash "
                                     f"{stored['hash'][:16]}; did the sources change while it "
                                     "was queued?)")
            stored = {}    # an older run's, the job never got to it
        if stored:         # an interrupted run: the job was stopped while it ran
            why = f"{stored.get('status')}: {stored.get('reason')}"
        else:
            why = _last_line(Path(acc["output"])) or "no run.json"
        extra = {k: stored.get(k) for k in ("wall_s", "cpu_s", "max_rss_mb", "steps",
                                            "sim_time_s", "hash") if stored.get(k) is not None}
        return failed_record(spec, "failed", f"{what}; {why}", **extra)


def _last_line(path):
    """The last non-empty line of a job's output (what it said as it failed)."""
    try:
        lines = [l.strip() for l in path.read_text(errors="replace").splitlines() if l.strip()]
    except OSError:
        return ""
    return lines[-1] if lines else ""


def run_guarded(tool, work, interrupted=None):
    """(work(), None), or (None, exit code): 2 when Slurm refused a job (its message
    printed), 130 on Ctrl-C (every run stopped; `interrupted`, when given, printed)."""
    try:
        return work(), None
    except SlurmError as e:
        print(f"{tool}: {e}", file=sys.stderr)
        return None, 2
    except KeyboardInterrupt:
        kill_all()
        if interrupted:
            print(f"{tool}: {interrupted}", file=sys.stderr)
        return None, 130
