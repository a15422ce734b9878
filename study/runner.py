"""Runs of one method at one resolution, their cost, and the cache that lets a study resume.

A run lives in its own folder with `run.json`: the inputs (case file and foam case
contents, executable, overrides, level, threads/ranks, end time) and their sha256, what
was measured (wall and CPU seconds, peak memory, particles or cells, steps, simulated
time, status) and the solver's own summary. A run whose folder holds a complete run.json
with the same inputs' hash is reused, not rerun; anything else in the folder is removed
and the run starts again.

Cost measurement: wall seconds around the whole command (for VOF: mesh, setFields,
interFoam and reconstructPar; the solver's own seconds are kept beside it), CPU seconds
and the largest single-process resident set from wait4's rusage (the child and every
descendant it waited for), and the peak of the summed resident set of the whole process
group (all MPI ranks together), sampled from /proc every 0.2 s.
"""
import os
import re
import shutil
import signal
import subprocess
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from .common import (ROOT, compare_exe, file_sha256, json_sha256, nice_prefix,
                     openfoam_version, read_json, tree_sha256, wcmps_exe, write_json,
                     foam_solvers_dir)
from .scenes import FOAM_LEVELS, LEVELS, Scene

RUN_JSON = "run.json"
FORMAT = 1     # bump when run.json's meaning changes: every cached run is redone

# wcmps exit codes (src/wcmps/exit_code.hpp; test_units holds this table to it)
MPS_RC = {0: "ok", 2: "bad_input", 3: "unstable", 4: "output_failure", 130: "interrupted"}

_live = set()          # Popen objects of running children (killed on interrupt)
_live_lock = threading.Lock()
# Set once this process has been told to stop (Ctrl-C, or a Slurm job's SIGTERM): a run it
# cut short is then "interrupted" (redone next time), whatever its exit code says.
_interrupted = threading.Event()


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
            dst = folder / f"{exe.name}-{file_sha256(exe)[:16]}"
            if not dst.exists():
                tmp = dst.with_name(dst.name + ".tmp")
                shutil.copy2(exe, tmp)
                os.replace(tmp, dst)
            setattr(self, attr, dst)
        if self.foam_solvers is not None:
            exes = [self.foam_solvers / "interFoam", self.foam_solvers / "potentialFoam"]
            sha = json_sha256([file_sha256(e) for e in exes])[:16]
            dst = folder / f"foam-solvers-{sha}"
            if not dst.exists():
                tmp = dst.with_name(dst.name + ".tmp")
                shutil.rmtree(tmp, ignore_errors=True)
                tmp.mkdir()
                for e in exes:
                    shutil.copy2(e, tmp / e.name)
                st = self.foam_solvers.parent / "status"
                if st.is_file():
                    shutil.copy2(st, tmp / "status")
                os.replace(tmp, dst)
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


@dataclass
class RunSpec:
    scene: Scene
    method: str                      # "mps" | "vof"
    level: str                       # a key of scenes.LEVELS
    name: str = None                 # folder name; default <method>_<level>
    sets: dict = field(default_factory=dict)
    # MPS: case keys for `--set KEY=VALUE` (VALUE in TOML syntax, e.g. '"fixed"', '0.5').
    # VOF: maxCo (maxCo = maxAlphaCo, Allrun -maxCo), maxAlphaCo (alone), maxDeltaT,
    #      nAlphaSubCycles, turbulence (laminar | kOmegaSST), writeInterval.
    case_text: str = None            # MPS: a derived case file (e.g. another inlet variant),
                                     # written to <run>/case.toml and run instead of the scene's
    end_time: float = None           # simulated end time; default the case's
    threads: int = 1                 # MPS --threads, VOF -np
    timeout_s: float = None          # wall-clock limit; a run past it is stopped ("timeout")

    def __post_init__(self):
        if self.method not in ("mps", "vof"):
            raise ValueError(f"method must be mps or vof, not {self.method!r}")
        if self.level not in LEVELS:
            raise ValueError(f"unknown level {self.level!r} (levels: {', '.join(LEVELS)})")
        if self.method == "vof" and self.level not in FOAM_LEVELS:
            raise ValueError(f"the foam cases have meshes {', '.join(FOAM_LEVELS)}, not {self.level!r}")
        if self.method == "vof" and not self.scene.has_foam():
            raise ValueError(f"scene {self.scene.name} has no foam case")
        self.name = self.name or f"{self.method}_{self.level}" + self.name_suffix()

    def name_suffix(self):
        """_T<end> for a run shortened or lengthened from the case's end time, _np<N> for
        more than one thread/rank: runs that differ in those never share a folder."""
        out = ""
        if self.end_time is not None and abs(self.end_time - self.scene.end_time) > 1e-12:
            out += f"_T{self.end_time:g}"
        if self.threads != 1:
            out += f"_np{self.threads}"
        if self.method == "vof" and self.sets.get("meshType") == "cartesian":
            out += "_cartesian"
        return out

    @property
    def spacing(self):
        """Δl (MPS) or the cell size h (VOF) of this level [m]."""
        return self.scene.spacing_at(self.level)

    @property
    def target_end(self):
        return self.end_time if self.end_time is not None else self.scene.end_time

    def mps_sets(self):
        sets = {"particles.spacing": repr(self.spacing)}
        sets.update(self.sets)
        return sets

    def inputs(self, ctx):
        # timeout_s is not an input: a run that finished is valid whatever the limit was
        # (cached() redoes a run that was stopped by a shorter limit than the one asked now)
        common = {"format": FORMAT, "method": self.method, "level": self.level,
                  "spacing": self.spacing, "end_time": self.end_time, "threads": self.threads,
                  "timeout_s": None}
        if self.method == "mps":
            return dict(common, case=str(self.scene.mps_case),
                        case_sha=(file_sha256(self.scene.mps_case) if self.case_text is None
                                  else json_sha256(self.case_text)),
                        sets=sorted(f"{k}={v}" for k, v in self.mps_sets().items()),
                        wcmps_sha=file_sha256(ctx.wcmps))
        foam = self.scene.foam_case
        return dict(common, case=str(foam), case_sha=tree_sha256(foam, skip=_foam_generated),
                    tools_sha=tree_sha256(foam.parent / "tools", skip=_pycache),
                    sets=sorted(f"{k}={v}" for k, v in self.sets.items()),
                    openfoam=openfoam_version(), interfoam=ctx.interfoam_id())

    def key(self, ctx):
        return json_sha256(self.inputs(ctx))

    def to_json(self):
        """What another process needs to make the same spec (a Slurm job, study.run_one):
        the scene by name and the folders it was loaded from."""
        sc = self.scene
        return {"scene": {"name": sc.name, "mps_dir": str(sc.mps_case.parent),
                          "foam_dir": str(sc.foam_case.parent) if sc.foam_case else None,
                          "lines_dir": str(sc.lines.parent) if sc.lines else None},
                "method": self.method, "level": self.level, "name": self.name,
                "sets": dict(self.sets), "case_text": self.case_text, "end_time": self.end_time,
                "threads": self.threads, "timeout_s": self.timeout_s}

    @classmethod
    def from_json(cls, d):
        from .scenes import load_scene
        sc = d["scene"]
        scene = load_scene(sc["name"], mps_dir=sc["mps_dir"], foam_dir=sc["foam_dir"],
                           lines_dir=sc["lines_dir"])
        return cls(scene, d["method"], d["level"], name=d["name"], sets=dict(d["sets"]),
                   case_text=d["case_text"], end_time=d["end_time"], threads=d["threads"],
                   timeout_s=d["timeout_s"])


def _pycache(rel):
    return "__pycache__" in rel or rel.endswith(".pyc")


_TIME_DIR = re.compile(r"^-?[0-9.eE+-]+$")


def _foam_generated(rel):
    """What Allrun writes into a case (never part of its inputs, never copied)."""
    first = rel.split("/", 1)[0]
    if _TIME_DIR.match(first) and first != "0.orig" or first.startswith("processor"):
        return True
    if first in ("postProcessing", "dynamicCode", "VTK") or first.startswith("log."):
        return True
    if rel.startswith("constant/polyMesh") or rel.endswith(".run") or _pycache(rel):
        return True
    return rel.endswith(".foam")


# --- running a command and measuring it -------------------------------------------------

def _session_rss_kb(sid):
    """Summed RSS [kB] of the processes of session sid (the run's process group)."""
    total = 0
    page_kb = os.sysconf("SC_PAGE_SIZE") // 1024
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                s = f.read()
            fields = s[s.rindex(")") + 2:].split()
            if int(fields[3]) != sid:        # field 6 of stat: session id
                continue
            with open(f"/proc/{d}/statm") as f:
                total += int(f.read().split()[1]) * page_kb
        except (OSError, ValueError, IndexError):
            continue
    return total


def measure(cmd, cwd, log_path, env=None, timeout_s=None):
    """Run cmd (stdout and stderr into log_path) in its own session; returns rc (negative:
    killed by that signal), wall_s, cpu_s, max_rss_mb (largest process), tree_rss_mb
    (peak of the session's summed RSS) and timed_out."""
    log = open(log_path, "w")
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=log, stderr=subprocess.STDOUT,
                         stdin=subprocess.DEVNULL, start_new_session=True)
    with _live_lock:
        _live.add(p)
    peak = [0]
    done = threading.Event()
    timed_out = [False]

    def sample():
        while not done.wait(0.2):
            try:
                peak[0] = max(peak[0], _session_rss_kb(p.pid))
            except OSError:
                pass
            if timeout_s is not None and time.monotonic() - t0 > timeout_s and not timed_out[0]:
                timed_out[0] = True
                _kill(p)

    th = threading.Thread(target=sample, daemon=True)
    th.start()
    try:
        _, status, ru = os.wait4(p.pid, 0)
    finally:
        done.set()
        with _live_lock:
            _live.discard(p)
    p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    th.join()
    log.close()
    return {"rc": p.returncode, "wall_s": wall, "cpu_s": ru.ru_utime + ru.ru_stime,
            "max_rss_mb": ru.ru_maxrss / 1024.0, "tree_rss_mb": peak[0] / 1024.0 or None,
            "timed_out": timed_out[0]}


def _kill(p, sig=signal.SIGTERM):
    try:
        os.killpg(p.pid, sig)
    except (ProcessLookupError, PermissionError):
        pass


def interrupt(sig=signal.SIGTERM):
    """Mark this process as stopping and signal every run it started; safe in a signal
    handler (no waiting)."""
    _interrupted.set()
    # not under _live_lock: a handler that interrupts the thread holding it would wait forever
    while True:
        try:
            procs = list(_live)
            break
        except RuntimeError:     # changed size while copied
            continue
    for p in procs:
        _kill(p, sig)
    return procs


def kill_all():
    """Stop every run started by this process (their process groups)."""
    procs = interrupt(signal.SIGTERM)
    time.sleep(1.0)
    for p in procs:
        if p.poll() is None:
            _kill(p, signal.SIGKILL)


# --- one run ----------------------------------------------------------------------------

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


class _RunLock:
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


def execute(spec, run_dir, ctx, force=False, log=None):
    """Run spec in run_dir, or reuse what is there. Returns the run record (dict) with
    'reused' set."""
    with _RunLock(run_dir):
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
        rec = _run_mps(spec, run_dir, ctx)
    else:
        rec = _run_vof(spec, run_dir, ctx)
    if _interrupted.is_set() and rec.get("status") not in ("ok", "interrupted"):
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


def _last_lines(path, n=40):
    try:
        with open(path, errors="replace") as f:
            return f.read().splitlines()[-n:]
    except OSError:
        return []


_FLOAT = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _run_mps(spec, run_dir, ctx):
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
    (run_dir / "command.txt").write_text(" ".join(_quote(c) for c in cmd) + "\n")
    m = measure(cmd, cwd=ROOT, log_path=run_dir / "log.txt", timeout_s=spec.timeout_s)
    summ = read_json(out / "summary.json") or {}
    rc = m["rc"]
    lines = [l for l in _last_lines(run_dir / "log.txt") if l.strip()]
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


def _quote(s):
    return s if re.match(r"^[\w./=:,+-]+$", s) else "'" + s.replace("'", "'\\''") + "'"


def copy_foam_case(src, dst):
    """Copy a foam case without anything an earlier run left in it."""
    src = Path(src)

    def ignore(folder, names):
        rel = Path(folder).relative_to(src).as_posix()
        return [n for n in names if _foam_generated(n if rel == "." else f"{rel}/{n}")]

    shutil.copytree(src, dst, ignore=ignore, symlinks=True)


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


def _run_vof(spec, run_dir, ctx):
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
    (run_dir / "command.txt").write_text("cd case && " + " ".join(_quote(c) for c in cmd) + "\n")
    m = measure(cmd, cwd=case, log_path=run_dir / "log.txt", env=env, timeout_s=spec.timeout_s)
    info = parse_interfoam_log(case / "log.interFoam")
    summ = read_json(case / "postProcessing" / "summary.json") or {}
    cells = summ.get("cells") or _checkmesh_cells(case / "log.checkMesh")
    rc = m["rc"]
    lines = [l for l in _last_lines(run_dir / "log.txt") if l.strip()]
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
