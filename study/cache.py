"""The cache that lets a study resume. A run lives in its own folder with run.json
(RUN_JSON): its inputs and their sha256, what was measured and the solver's own summary;
cached() gives that record when it is complete and its inputs' hash is the one asked (the
run is then reused, not rerun; runner.execute removes anything else and runs again).
RunLock keeps two studies off one run folder at a time; a Slurm job's accounting
(SLURM_JSON) lies beside its run.json.
"""
from pathlib import Path

from .common import read_json

RUN_JSON = "run.json"
FORMAT = 1     # bump when run.json's meaning changes: every cached run is redone

SLURM_JSON = "slurm.json"     # a Slurm job's accounting (sacct), beside its run.json


def attach_accounting(rec, run_dir):
    """rec with what Slurm measured of the job that made it, if a job did (rec["slurm"])."""
    acc = read_json(Path(run_dir) / SLURM_JSON)
    if acc and acc.get("hash") == rec.get("hash"):
        rec["slurm"] = acc
    return rec


def cached(run_dir, key, timeout_s=None):
    """The stored result of run_dir if it is complete and its inputs' hash is key (a run
    stopped at a wall-clock limit counts only if the limit asked now is not longer)."""
    rec = read_json(Path(run_dir) / RUN_JSON)
    if rec and rec.get("hash") == key and rec.get("complete"):
        if rec.get("status") == "timeout":
            old = rec.get("timeout_limit_s")
            if timeout_s is None or old is None or timeout_s > old:
                return None
        return rec
    return None


class RunLock:
    """An exclusive lock on a run folder (a sibling .<name>.lock file), so that two studies
    that need the same run do not run it twice or remove each other's output."""

    def __init__(self, run_dir):
        self.path = Path(run_dir).parent / f".{Path(run_dir).name}.lock"

    def __enter__(self):
        import fcntl
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.f = open(self.path, "w")
        fcntl.flock(self.f, fcntl.LOCK_EX)
        return self

    def __exit__(self, *exc):
        import fcntl
        fcntl.flock(self.f, fcntl.LOCK_UN)
        self.f.close()
