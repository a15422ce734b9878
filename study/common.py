"""Paths, executables, hashing and small file helpers shared by the study modules."""
import hashlib
import json
import math
import os
import shutil
import subprocess
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# The project's Python: Debian's, to which scripts/deps gives numpy, matplotlib and vtk (the
# python3 first on PATH may lack them), else python3 on PATH. The same rule as
# scripts/lib/python.sh (the shell scripts) and cmake/WcmpsPython.cmake (the comparison tool).
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else "python3"


def build_dir():
    return Path(os.environ.get("WCMPS_BUILD_DIR", ROOT / "build"))


def wcmps_exe():
    """The wcmps driver: $WCMPS_EXE, else <build>/bin/wcmps."""
    return Path(os.environ.get("WCMPS_EXE", build_dir() / "bin" / "wcmps"))


def foam_solvers_dir():
    """The rebuilt interFoam/potentialFoam (foamCases/solvers): $WCMPS_FOAM_SOLVERS ("stock":
    none), else <build>/openfoam/bin when it holds both; None: the stock ones on PATH."""
    d = os.environ.get("WCMPS_FOAM_SOLVERS")
    if d == "stock":
        return None
    d = Path(d) if d else build_dir() / "openfoam" / "bin"
    if (d / "interFoam").is_file() and (d / "potentialFoam").is_file():
        return d.resolve()
    return None


def compare_exe():
    """The comparison tool: $MPSVOF_COMPARE, else <build>/bin/mpsvof-compare."""
    return Path(os.environ.get("MPSVOF_COMPARE", build_dir() / "bin" / "mpsvof-compare"))


def results_root():
    return Path(os.environ.get("STUDY_RESULTS", ROOT / "results"))


def nice_prefix():
    """Commands run under `nice -n N` (N = $STUDY_NICE, default 10; 0 = no nice): the
    machine is shared, and a study should not starve interactive work."""
    n = int(os.environ.get("STUDY_NICE", "10"))
    return ["nice", "-n", str(n)] if n > 0 and shutil.which("nice") else []


_file_hash_cache = {}


def file_sha256(path):
    """sha256 of a file's bytes (cached by path, size and mtime)."""
    path = Path(path)
    st = path.stat()
    key = (str(path.resolve()), st.st_size, st.st_mtime_ns)
    h = _file_hash_cache.get(key)
    if h is None:
        d = hashlib.sha256()
        with open(path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                d.update(chunk)
        h = d.hexdigest()
        _file_hash_cache[key] = h
    return h


def tree_sha256(root, skip=lambda rel: False):
    """sha256 over the relative paths and contents of the files under root, in sorted
    order; skip(rel) leaves out a relative path (str, '/'-separated)."""
    root = Path(root)
    d = hashlib.sha256()
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        rel = path.relative_to(root).as_posix()
        if skip(rel):
            continue
        d.update(rel.encode() + b"\0" + file_sha256(path).encode() + b"\0")
    return d.hexdigest()


def json_sha256(obj):
    return hashlib.sha256(json.dumps(obj, sort_keys=True, default=str).encode()).hexdigest()


def write_json(path, obj):
    """Write JSON under a temporary name and rename it into place."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=True, default=_json_default)
        f.write("\n")
    os.replace(tmp, path)


def _json_default(o):
    if isinstance(o, Path):
        return str(o)
    if hasattr(o, "item"):
        return o.item()
    raise TypeError(f"not JSON serialisable: {type(o)}")


def read_json(path, default=None):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return default


def write_text(path, text):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


_openfoam_version = None


def openfoam_version():
    """The installed OpenFOAM package version (dpkg), or the interFoam path."""
    global _openfoam_version
    if _openfoam_version is None:
        try:
            out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "openfoam"],
                                 capture_output=True, text=True, timeout=30)
            _openfoam_version = out.stdout.strip() or "unknown"
        except (OSError, subprocess.SubprocessError):
            _openfoam_version = shutil.which("interFoam") or "none"
    return _openfoam_version


def have_openfoam():
    return shutil.which("interFoam") is not None and \
        os.path.isfile(os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam") + "/etc/controlDict")


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def fmt(x, digits=3):
    """A number for a table: 3 significant digits, '' for missing."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return ""
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if x == 0:
            return "0"
        a = abs(x)
        if 1e-3 <= a < 1e5:
            return f"{x:.{digits}g}" if a < 10 ** digits else f"{x:.0f}"
        return f"{x:.{digits - 1}e}"
    return str(x)


def console_log(tool):
    """log(msg) for a command-line tool: '[tool HH:MM:SS] msg', whole lines from any thread."""
    lock = threading.Lock()

    def log(msg):
        with lock:
            print(f"[{tool} {time.strftime('%H:%M:%S')}] {msg}", flush=True)

    return log


def sets_hash(sets):
    """8 hex digits of the sorted overrides: what tells one variant's runs and tables from another's."""
    return json_sha256(sorted(sets.items()))[:8]


def sets_tag(sets):
    """s<sets_hash>: what names a variant's run folders (mps_<level>_s<hash>), so that runs of
    different variants never share a folder."""
    return "s" + sets_hash(sets)


def variant_folder(prefix, sets, variant=None):
    """Where a tool writes its tables: <prefix> for the default scheme (no --set), else
    <prefix>_<variant>, or <prefix>_set-<hash> when the variant has no name."""
    if not sets:
        return prefix
    return f"{prefix}_{variant or 'set-' + sets_hash(sets)}"


JOBS_HELP = ("runs side by side (default 1); with --executor slurm, at most this many jobs "
             "at a time (default no limit)")
LOCAL_JOBS_HELP = "runs side by side (default 1)"


def add_study_arguments(ap, set_help=None, variant_help=None, jobs_help=JOBS_HELP):
    """Adds the options the study entry points share (scripts/study, stability, claims,
    accuracy, lean) to the argparse parser ap, in a group of their own, and returns it:
    --jobs J and --results DIR always; --set KEY=VALUE (repeatable, a.set: a list; read it
    with sets_from_args) and --variant NAME where set_help is given. Their help texts are the
    tool's own: what the overrides apply to and where its tables go differ from tool to tool."""
    g = ap.add_argument_group("runs and results (the options every study tool shares)")
    g.add_argument("--jobs", type=int, metavar="J", help=jobs_help)
    g.add_argument("--results", metavar="DIR",
                   help="results folder (default results/, or $STUDY_RESULTS)")
    if set_help is not None:
        g.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=set_help)
        g.add_argument("--variant", metavar="NAME", help=variant_help)
    return g


def sets_from_args(a, ap):
    """{key: value} of the parsed --set options; a malformed one is ap's usage error."""
    try:
        return parse_sets(a.set)
    except ValueError as e:
        ap.error(str(e))


def parse_sets(items):
    """{key: value} of `--set key=value` options (wcmps --set; the value TOML)."""
    out = {}
    for s in items or []:
        if "=" not in s:
            raise ValueError(f"--set takes key=value, not {s!r}")
        k, v = s.split("=", 1)
        out[k.strip()] = v.strip()
    return out
