"""One WC-MPS run: the wcmps command of a RunSpec (its case file or derived case text, the
level's particle spacing and the --set overrides), run and measured, and its record from
the exit code (MPS_RC), the log and the solver's summary.json: status and reason, failure
time, particles, steps and the solver's own details.
"""
import re
import signal

from .common import ROOT, read_json
from .measure import command_text, last_lines, measure

# wcmps exit codes (src/wcmps/exit_code.hpp; test_units holds this table to it)
MPS_RC = {0: "ok", 2: "bad_input", 3: "unstable", 4: "output_failure", 130: "interrupted"}

_FLOAT = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def run_mps(spec, run_dir, ctx):
    out = run_dir / "out"
    case = spec.scene.mps_case
    if spec.case_text is not None:
        case = run_dir / "case.toml"
        case.write_text(spec.case_text)
    cmd = ctx.nice + [str(ctx.wcmps), "run", str(case), "--out", str(out),
                      "--threads", str(spec.threads)]
    if spec.end_time is not None:
        cmd += ["--end-time", repr(float(spec.end_time))]
    for k, v in spec.mps_sets().items():
        cmd += ["--set", f"{k}={v}"]
    (run_dir / "command.txt").write_text(command_text(cmd) + "\n")
    m = measure(cmd, cwd=ROOT, log_path=run_dir / "log.txt", timeout_s=spec.timeout_s)
    summ = read_json(out / "summary.json") or {}
    rc = m["rc"]
    lines = [l for l in last_lines(run_dir / "log.txt") if l.strip()]
    message = next((l for l in reversed(lines) if "wcmps" in l or "error" in l.lower()),
                   lines[-1] if lines else "")
    if m["timed_out"]:
        status, reason = "timeout", f"stopped after {spec.timeout_s:g} s wall"
    elif rc in MPS_RC:
        status = MPS_RC[rc]
        reason = "" if rc == 0 else message.strip()
        # The run's own summary, where it wrote one, names the status more closely than
        # the exit code (exit 2 is also a storage pool found too small during the run).
        if summ.get("status", "ok") not in ("ok", status):
            status = summ["status"]
            if rc == 0:
                reason = "summary status " + status
    elif rc < 0 or rc >= 128:
        sig = -rc if rc < 0 else rc - 128
        try:
            name = signal.Signals(sig).name
        except ValueError:
            name = f"signal {sig}"
        status = "crashed"
        reason = f"killed by {name}" + (f": {message.strip()}" if message else "") + \
            (" (summary.json says ok)" if summ.get("status") == "ok" else "")
    else:
        status, reason = "failed", f"exit code {rc}: {message.strip()}"
    parts = summ.get("particles", {})
    active = (parts.get("total", 0) - parts.get("storage", 0)) if parts else None
    fail_time = None
    inst = summ.get("instability")
    if inst:
        what = f"{inst.get('reason')} (particle {inst.get('particle')} at "\
               f"({inst.get('x', 0):.4g}, {inst.get('y', 0):.4g}) m, step {inst.get('step')})"
        reason = f"{reason}; {what}" if status == "crashed" else what
    elif summ.get("failure") and status != "ok":
        reason = summ["failure"]
    if status in ("unstable", "crashed", "storage_exhausted", "timeout"):
        if inst and inst.get("time") is not None:
            fail_time = inst["time"]
        else:
            mt = re.search(r"\bt(?:ime)?\s*=\s*(" + _FLOAT + ")", message)
            fail_time = float(mt.group(1)) if mt else summ.get("end_time")
    rec = dict(m, status=status, ok=status == "ok", reason=reason, size=active,
               size_kind="particles", steps=summ.get("steps"),
               sim_time_s=summ.get("end_time"), failure_time_s=fail_time,
               solver_wall_s=summ.get("wall_s"), solver_cpu_s=summ.get("cpu_s"),
               output=str(out), message=message.strip())
    rec["details"] = {k: summ.get(k) for k in (
        "c0", "dt_last", "dt_bound_last", "max_density_error", "final_density_error",
        "q_in", "q_out", "inlet_depth", "particle_steps_per_s", "storage_min",
        "inflow_particles", "outflow_particles") if k in summ}
    rec["details"]["particles"] = parts
    if summ.get("particle_steps_per_s") and summ.get("wall_s"):
        rec["details"]["particle_steps"] = summ["particle_steps_per_s"] * summ["wall_s"]
    return rec
