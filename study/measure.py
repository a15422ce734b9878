"""Running one command and measuring what it cost, and stopping every command this process
started (interrupt, kill_all; a run cut short that way is "interrupted", see interrupted()).

Cost measurement: wall seconds around the whole command (for VOF: mesh, setFields,
interFoam and reconstructPar; the solver's own seconds are kept beside it), CPU seconds
and the largest single-process resident set from wait4's rusage (the child and every
descendant it waited for), and the peak of the summed resident set of the whole process
group (all MPI ranks together), sampled from /proc every 0.2 s.
"""
import os
import re
import signal
import subprocess
import threading
import time

_live = set()          # Popen objects of running children (killed on interrupt)
_live_lock = threading.Lock()
# Set once this process has been told to stop (Ctrl-C, or a Slurm job's SIGTERM): a run it
# cut short is then "interrupted" (redone next time), whatever its exit code says.
_interrupted = threading.Event()


def interrupted():
    """Whether this process has been told to stop (interrupt())."""
    return _interrupted.is_set()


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


def last_lines(path, n=40):
    try:
        with open(path, errors="replace") as f:
            return f.read().splitlines()[-n:]
    except OSError:
        return []


def command_text(cmd):
    """cmd as one shell line (a run's command.txt)."""
    return " ".join(_quote(c) for c in cmd)


def _quote(s):
    return s if re.match(r"^[\w./=:,+-]+$", s) else "'" + s.replace("'", "'\\''") + "'"
