"""Runs of one method at one resolution, side by side: the executables a set of runs uses
(Context), one run in its folder or its reuse from the cache (execute), and many runs at
once through an executor (run_many), longest first (estimated_cost).

What a run is and what identifies it lies in spec.py, the cache in cache.py, the running
and measuring of a command in measure.py, and the two solvers' runs in mps_run.py and
vof_run.py.
"""
import os
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from .cache import RUN_JSON, RunLock, attach_accounting, cached
from .common import (compare_exe, file_sha256, foam_solvers_dir, json_sha256, nice_prefix, wcmps_exe,
                     write_json)
from .measure import interrupted
from .mps_run import run_mps
from .scenes import LEVELS
from .vof_run import run_vof


@dataclass
class Context:
    """Executables and folders a set of runs uses. Executables are snapshotted (copied
    under results/.bin by sha256) so that a rebuild in the middle of a study does not mix
    two solvers in one table."""
    wcmps: Path = None
    compare: Path = None
    nice: list = field(default_factory=nice_prefix)
    # interFoam and potentialFoam rebuilt by foamCases/solvers (a folder holding both), or
    # None for the stock ones on PATH (foam_solvers_dir())
    foam_solvers: Path = None

    def __post_init__(self):
        self.wcmps = Path(self.wcmps or wcmps_exe())
        self.compare = Path(self.compare or compare_exe())
        if self.foam_solvers is None:
            self.foam_solvers = foam_solvers_dir()

    def snapshot(self, folder):
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        for attr in ("wcmps", "compare"):
            exe = getattr(self, attr)
            if not exe.is_file():
                continue
            sha = file_sha256(exe)[:16]
            # (a snapshot given as the executable, $WCMPS_EXE=results/.bin/wcmps-<sha>, keeps its name)
            name = exe.name[:-len(sha) - 1] if exe.name.endswith("-" + sha) else exe.name
            dst = folder / f"{name}-{sha}"
            if not dst.exists():
                # a temporary name of its own: two studies started together snapshot the same
                # executable, and a shared name lets one move the other's half-written copy
                fd, tmp = tempfile.mkstemp(dir=folder, prefix=dst.name + ".")
                os.close(fd)
                shutil.copy2(exe, tmp)
                os.replace(tmp, dst)
            setattr(self, attr, dst)
        if self.foam_solvers is not None:
            exes = [self.foam_solvers / "interFoam", self.foam_solvers / "potentialFoam"]
            sha = json_sha256([file_sha256(e) for e in exes])[:16]
            dst = folder / f"foam-solvers-{sha}"
            if not dst.exists():
                tmp = Path(tempfile.mkdtemp(dir=folder, prefix=dst.name + "."))
                for e in exes:
                    shutil.copy2(e, tmp / e.name)
                st = self.foam_solvers.parent / "status"
                if st.is_file():
                    shutil.copy2(st, tmp / "status")
                try:
                    os.replace(tmp, dst)
                except OSError:  # another study put the same snapshot there first
                    shutil.rmtree(tmp, ignore_errors=True)
                    if not dst.is_dir():
                        raise
            self.foam_solvers = dst.resolve()
        return self

    def to_json(self):
        return {"wcmps": str(self.wcmps), "compare": str(self.compare), "nice": list(self.nice),
                "foam_solvers": str(self.foam_solvers) if self.foam_solvers else None}

    @classmethod
    def from_json(cls, d):
        ctx = cls(wcmps=d["wcmps"], compare=d["compare"], nice=list(d["nice"]))
        # None is the stock solvers here, not __post_init__'s "look for a build"
        ctx.foam_solvers = Path(d["foam_solvers"]) if d["foam_solvers"] else None
        return ctx

    def interfoam_id(self):
        """What identifies the interFoam of the VOF runs: the rebuilt one's sha256, or "stock"."""
        if self.foam_solvers is None:
            return "stock"
        return "rebuilt:" + file_sha256(self.foam_solvers / "interFoam")


# --- one run ----------------------------------------------------------------------------

def execute(spec, run_dir, ctx, force=False, log=None):
    """Run spec in run_dir, or reuse what is there. Returns the run record (dict) with
    'reused' set."""
    with RunLock(run_dir):
        return _execute(spec, Path(run_dir), ctx, force, log)


def _execute(spec, run_dir, ctx, force, log):
    key = spec.key(ctx)
    if not force:
        rec = cached(run_dir, key, spec.timeout_s)
        if rec is not None:
            rec["reused"] = True
            return attach_accounting(rec, run_dir)
    if run_dir.exists():
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True)
    started = time.time()
    write_json(run_dir / "started.json", {"hash": key, "inputs": spec.inputs(ctx),
                                          "started": started})
    if log:
        log(f"{spec.scene.name}/{spec.name}: running ({spec.method}, {spec.level}, "
            f"{'Δl' if spec.method == 'mps' else 'h'} = {spec.spacing:g} m"
            + (f", {', '.join(f'{k}={v}' for k, v in spec.sets.items())}" if spec.sets else "")
            + ")")
    if spec.method == "mps":
        rec = run_mps(spec, run_dir, ctx)
    else:
        rec = run_vof(spec, run_dir, ctx)
    if interrupted() and rec.get("status") not in ("ok", "interrupted"):
        # a VOF run's exit code does not say that it was stopped (killed by SIGTERM)
        rec["reason"] = f"stopped by an interrupt ({rec.get('status')}: {rec.get('reason')})"
        rec["status"], rec["ok"] = "interrupted", False
    rec.update({"name": spec.name, "scene": spec.scene.name, "method": spec.method,
                "level": spec.level, "spacing_m": spec.spacing, "threads": spec.threads,
                "sets": dict(spec.sets), "target_end_s": spec.target_end, "hash": key,
                "timeout_limit_s": spec.timeout_s,
                "inputs": spec.inputs(ctx), "started": started, "finished": time.time(),
                "complete": rec.get("status") != "interrupted"})
    write_json(run_dir / RUN_JSON, rec)
    (run_dir / "started.json").unlink(missing_ok=True)
    rec["reused"] = False
    if log:
        log(summary_line(spec, rec))
    return rec


def summary_line(spec, rec):
    """How a finished run is logged."""
    wall = rec.get("wall_s")
    return (f"{spec.scene.name}/{spec.name}: {rec['status']}"
            + (f" ({rec['reason']})" if rec.get("reason") else "")
            + (f", {wall:.1f} s wall" if wall is not None else "")
            + f", {rec.get('size') or '?'} {rec.get('size_kind', '')}")


# --- many runs side by side -------------------------------------------------------------

def estimated_cost(spec):
    """Relative cost for scheduling (longest first): (1/Δl)^3 in 2D with Δt ∝ Δl."""
    return (1.0 / LEVELS[spec.level]) ** 3 * (spec.target_end or 1.0)


def failed_record(spec, status, reason, **extra):
    """The record of a run that left no run.json of its own (an error, a killed job)."""
    return dict({"name": spec.name, "scene": spec.scene.name, "method": spec.method,
                 "level": spec.level, "spacing_m": spec.spacing, "threads": spec.threads,
                 "status": status, "ok": False, "reason": reason, "sets": dict(spec.sets),
                 "target_end_s": spec.target_end, "reused": False}, **extra)


def run_many(items, ctx, jobs=1, force=False, log=print, executor=None):
    """Run [(spec, run_dir), ...]: by `executor` (study.executors), default side by side
    here, at most `jobs` at a time, longest first. Returns the records in the order given."""
    if executor is None:
        from .executors import LocalExecutor
        executor = LocalExecutor(jobs)
    return executor.run(items, ctx, force=force, log=log)
