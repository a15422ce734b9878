"""One run of a batch, in the process that a Slurm job starts (study/executors.py):

    python3 -m study.run_one BATCH.json INDEX

does what a local run does, runner.execute on the batch's run INDEX: the cache check, the
run folder, run.json and the cost. A SIGTERM (scancel, the time limit) stops the solver and
leaves the run "interrupted", which the cache redoes. Exit 0 when the run left a complete
run.json (whatever its status: an unstable run is a result), 1 when not, 2 on bad input.
"""
import argparse
import signal
import sys

from .common import read_json
from .measure import interrupt
from .runner import Context, execute
from .spec import RunSpec


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m study.run_one", description=(
        "Run one run of a study runner's batch file (a Slurm job's command)."))
    ap.add_argument("batch", help="batch.json written by the Slurm executor")
    ap.add_argument("index", type=int, help="which run (the array task's index)")
    a = ap.parse_args(argv)
    batch = read_json(a.batch)
    if not batch or batch.get("format") != 1 or "runs" not in batch:
        ap.error(f"{a.batch}: not a batch file of the study runner")
    if not 0 <= a.index < len(batch["runs"]):
        ap.error(f"{a.batch} has runs 0-{len(batch['runs']) - 1}, not {a.index}")
    item = batch["runs"][a.index]
    try:
        spec = RunSpec.from_json(item["spec"])
        ctx = Context.from_json(batch["ctx"])
    except (KeyError, ValueError, FileNotFoundError) as e:
        ap.error(f"{a.batch} run {a.index}: {e}")
    if spec.key(ctx) != item["key"]:
        # inputs that differ from the runner's (a case edited while the job was queued):
        # run them anyway, the runner sees the other hash and says so
        print(f"run_one: the inputs' hash is not the runner's ({item['key'][:16]})", flush=True)

    signal.signal(signal.SIGTERM, lambda sig, frame: interrupt(signal.SIGTERM))
    rec = execute(spec, item["run_dir"], ctx, force=batch.get("force", False),
                  log=lambda m: print(m, flush=True))
    if rec.get("reused"):
        print(f"{spec.scene.name}/{spec.name}: reused ({rec.get('status')})", flush=True)
    return 0 if rec.get("complete") else 1


if __name__ == "__main__":
    sys.exit(main())
