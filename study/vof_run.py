"""One interFoam (VOF) run: the scene's foam case copied without an earlier run's output
(copy_foam_case), the overrides Allrun has no option for written into the copy
(apply_foam_sets), Allrun run and measured, and its record from interFoam's log
(parse_interfoam_log), checkMesh's cell count and the case's postProcessing/summary.json.
"""
import os
import re
import shutil
from pathlib import Path

from .common import read_json
from .measure import command_text, last_lines, measure
from .spec import foam_generated


def copy_foam_case(src, dst):
    """Copy a foam case without anything an earlier run left in it, its links into
    foamCases/common (the shared dictionaries) copied as the files they point to."""
    src = Path(src)

    def ignore(folder, names):
        rel = Path(folder).relative_to(src).as_posix()
        return [n for n in names if foam_generated(n if rel == "." else f"{rel}/{n}")]

    shutil.copytree(src, dst, ignore=ignore, symlinks=False)


def apply_foam_sets(case, sets):
    """Overrides that Allrun has no option for, applied to the run's copy of the case."""
    case = Path(case)
    if "nAlphaSubCycles" in sets:
        fv = case / "system" / "fvSolution"
        text = fv.read_text()
        new, n = re.subn(r"(\bnAlphaSubCycles\s+)\d+(\s*;)", rf"\g<1>{int(sets['nAlphaSubCycles'])}\g<2>", text)
        if n == 0:
            raise ValueError(f"{fv}: no nAlphaSubCycles entry to override")
        fv.write_text(new)
    for key in ("maxAlphaCo", "maxDeltaT"):
        if key in sets:
            # After Allrun's '#sinclude controlDict.run': the later entry wins.
            cd = case / "system" / "controlDict"
            with open(cd, "a") as f:
                f.write(f"\n// scripts/study override\n{key:<15} {float(sets[key])!r};\n")


ALLRUN_OPTIONS = {"maxCo": "-maxCo", "turbulence": "-turbulence", "writeInterval": "-writeInterval",
                  "meshType": "-meshType"}


def run_vof(spec, run_dir, ctx):
    case = run_dir / "case"
    copy_foam_case(spec.scene.foam_case, case)
    unknown = set(spec.sets) - set(ALLRUN_OPTIONS) - {"nAlphaSubCycles", "maxAlphaCo", "maxDeltaT"}
    if unknown:
        raise ValueError(f"unknown VOF override(s): {', '.join(sorted(unknown))}")
    apply_foam_sets(case, spec.sets)
    cmd = ctx.nice + ["bash", "./Allrun", "-mesh", spec.level, "-np", str(spec.threads)]
    if spec.end_time is not None:
        cmd += ["-endTime", repr(float(spec.end_time))]
    for k, opt in ALLRUN_OPTIONS.items():
        if k in spec.sets:
            cmd += [opt, str(spec.sets[k])]
    env = dict(os.environ, FOAMCASES_TOOLS=str((spec.scene.foam_case.parent / "tools").resolve()),
               WCMPS_FOAM_SOLVERS=str(Path(ctx.foam_solvers).resolve()) if ctx.foam_solvers else "stock")
    (run_dir / "command.txt").write_text("cd case && " + command_text(cmd) + "\n")
    m = measure(cmd, cwd=case, log_path=run_dir / "log.txt", env=env, timeout_s=spec.timeout_s)
    info = parse_interfoam_log(case / "log.interFoam")
    summ = read_json(case / "postProcessing" / "summary.json") or {}
    cells = summ.get("cells") or _checkmesh_cells(case / "log.checkMesh")
    rc = m["rc"]
    lines = [l for l in last_lines(run_dir / "log.txt") if l.strip()]
    if m["timed_out"]:
        status, reason = "timeout", f"stopped after {spec.timeout_s:g} s wall"
    elif rc == 0 and summ.get("ended", True):
        status, reason = "ok", ""
    else:
        status = "failed"
        if info.get("fatal"):
            reason = "FOAM FATAL: " + info["fatal"]
        elif info.get("nan"):
            reason = f"NaN in the solution at t = {info.get('last_time')}"
        elif info.get("signal"):
            reason = info["signal"]
        else:
            reason = next((l.strip() for l in lines if "Allrun:" in l and "failed" in l),
                          lines[-1].strip() if lines else f"exit code {rc}")
        if rc < 0:
            reason = f"killed by signal {-rc}; " + reason
    wall_times = {}
    try:
        with open(case / "log.wallTimes") as f:
            for l in f:
                k, v = l.split()
                wall_times[k] = float(v)
    except (OSError, ValueError):
        pass
    rec = dict(m, status=status, ok=status == "ok", reason=reason, size=cells,
               size_kind="cells", steps=info.get("steps"), sim_time_s=info.get("last_time"),
               failure_time_s=info.get("last_time") if status != "ok" else None,
               solver_wall_s=summ.get("interFoam_wall_s", wall_times.get("interFoam")),
               solver_cpu_s=summ.get("interFoam_cpu_s"), output=str(case))
    rec["details"] = {
        "max_courant": info.get("max_courant"), "max_alpha_courant": info.get("max_alpha_courant"),
        "last_dt": info.get("last_dt"), "discharge_in": summ.get("discharge_in_m2s"),
        "discharge_out": summ.get("discharge_out_m2s"),
        "discharge_target": summ.get("discharge_target_m2s"),
        "water_balance_error": (summ.get("water_balance") or {}).get("error_rel_throughflow"),
        "continuity_max": summ.get("continuity_sum_local_max"), "step_wall_s": wall_times,
        "mesh_type": summ.get("mesh_type"), "interFoam": summ.get("interFoam"),
        "canary": summ.get("canary"),
        "levels": {k: v.get("surface_mean_m") for k, v in (summ.get("levels") or {}).items()}}
    return rec


def _checkmesh_cells(path):
    try:
        with open(path) as f:
            for l in f:
                m = re.match(r"^\s+cells:\s+(\d+)", l)
                if m:
                    return int(m.group(1))
    except OSError:
        pass
    return None


def parse_interfoam_log(path):
    """Steps, last time, largest Courant numbers, NaN and fatal errors of log.interFoam."""
    out = {"steps": 0, "last_time": None, "max_courant": None, "max_alpha_courant": None,
           "nan": False, "fatal": None, "signal": None, "last_dt": None}
    try:
        f = open(path, errors="replace")
    except OSError:
        return out
    fatal_next = 0
    with f:
        for line in f:
            if line.startswith("Time = "):
                try:
                    out["last_time"] = float(line.split()[2])
                    out["steps"] += 1
                except (IndexError, ValueError):
                    pass
            elif line.startswith("Courant Number mean:"):
                v = float(line.split()[-1])
                out["max_courant"] = max(out["max_courant"] or 0.0, v)
            elif line.startswith("Interface Courant Number mean:"):
                v = float(line.split()[-1])
                out["max_alpha_courant"] = max(out["max_alpha_courant"] or 0.0, v)
            elif line.startswith("deltaT = "):
                try:
                    out["last_dt"] = float(line.split()[2])
                except (IndexError, ValueError):
                    pass
            elif "FOAM FATAL" in line:
                fatal_next = 4
                out["fatal"] = ""
                continue
            elif "Floating point exception" in line or "sigFpe" in line and "Trapped" in line:
                out["signal"] = "floating point exception (sigFpe)"
            elif "Segmentation fault" in line or "sigSegv" in line:
                out["signal"] = "segmentation fault"
            if fatal_next:
                s = line.strip()
                if s and not s.startswith("From ") and not s.startswith("in file"):
                    out["fatal"] = (out["fatal"] + " " + s).strip()
                fatal_next -= 1
            if re.search(r"\b(nan|-nan|inf)\b", line, re.I) and ("residual" in line.lower()
                                                               or "Courant" in line):
                out["nan"] = True
    return out
