"""Refreshes the tables of the documentation pages from the results files (scripts/validation).

The pages (README.md, docs/validation/*.md, docs/user-guide/*.md) carry marked blocks:

    <!-- generated: results/accuracy/default_today/table.md -->
    ...
    <!-- end generated -->

and this replaces each block's body by the named file's content, stamped with where it comes
from, the date it was made and the solver that made it. Why a marked block and not a whole
generated page: a page is a set-up, a command, a table and a discussion, and only the table
comes from a results folder; the discussion is written by hand around it.

Sources a marker may name (paths relative to the checkout's root, results/ by default):

- `FILE` (any text file, typically a `table.md`, `rating.md`, `claims.md`, `stability.md`):
  its whole content, the first `# ` title line dropped (the page has its own heading);
- `FILE#Heading`: only the section of FILE under the heading whose text is `Heading` (any
  level), up to the next heading of the same or a higher level, the heading itself dropped;
- `status:SCENE,SCENE,...`: the README's status table, composed from each scene's study
  (`results/<scene>/runs.csv`, scripts/study): C, the nappe against its reference or the
  upstream depth, and CPU seconds of the medium level (the case file's spacing), both methods.

The stamp: the date is the results' own (the `meta.date` of the JSON the same command wrote
beside the file: accuracy.json, rating.json, ...; else the file's modification time), the
solver the executable snapshot the results name (`meta.wcmps`, `results/.bin/wcmps-<sha>`, a
hash of the executable, not a git commit); where the results name none the stamp gives the
date only.

results/ is not tracked, so on a fresh clone no results exist: a block whose file is absent is
left as it is (the committed table stays) with a warning on stderr. `--check` changes nothing
and exits 1 if any page would change (0 otherwise), so CI or a reviewer can tell that the
committed tables are those of the results at hand.
"""
import argparse
import datetime as _dt
import json
import re
import sys
from pathlib import Path

from .common import ROOT, fmt
from .report import head_discharge_error_pct, read_csv
from .scenes import load_scene, paper_upstream_depth

# The pages scanned when none is named.
DEFAULT_PAGES = ("README.md", "docs/validation/*.md", "docs/user-guide/*.md")

BEGIN = re.compile(r"^<!-- generated: (?P<src>\S.*?) -->[ \t]*$", re.M)
END = "<!-- end generated -->"

# The JSON each results-writing command leaves beside its markdown (its meta has date, wcmps).
SIDECARS = ("accuracy.json", "rating.json", "stability.json", "claims.json", "lean.json")


class Warn:
    """Collects the warnings (absent files) so the caller and the tests can see them."""

    def __init__(self, stream=None):
        self.messages = []
        self.stream = stream

    def __call__(self, msg):
        self.messages.append(msg)
        if self.stream is not None:
            print(f"validation: warning: {msg}", file=self.stream)


# --- sources ------------------------------------------------------------------------------------

def _meta_of(path):
    """(date, solver) of a results file from the JSON written beside it, else (mtime, None)."""
    for name in SIDECARS + (path.with_suffix(".json").name,):
        side = path.parent / name
        if side.is_file():
            try:
                meta = json.loads(side.read_text()).get("meta") or {}
            except (OSError, ValueError, AttributeError):
                continue
            if meta.get("date"):
                solver = Path(meta["wcmps"]).name if meta.get("wcmps") else None
                return str(meta["date"]), solver
    mtime = _dt.datetime.fromtimestamp(path.stat().st_mtime, _dt.timezone.utc)
    return mtime.strftime("%Y-%m-%d %H:%M UTC"), None


def _section(text, heading):
    """The body of the section under `heading` (without the heading line), or None."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        m = re.match(r"^(#+)\s+(.*?)\s*$", line)
        if m and m.group(2) == heading:
            level = len(m.group(1))
            body = []
            for rest in lines[i + 1:]:
                n = re.match(r"^(#+)\s", rest)
                if n and len(n.group(1)) <= level:
                    break
                body.append(rest)
            return "\n".join(body).strip("\n")
    return None


def _drop_title(text):
    lines = text.strip("\n").splitlines()
    if lines and lines[0].startswith("# "):
        lines = lines[1:]
    return "\n".join(lines).strip("\n")


def _drop_local_images(text):
    """The text without its image lines that name a file by a path relative to the results
    file (`![..](rating.png)`, `![..](ogee45_H100/compare/.../plot.png)`): results/ is not
    tracked, so from a page such a link is broken. Links to addresses stay."""
    kept = [line for line in text.splitlines() if not re.fullmatch(r"\s*!\[[^\]]*\]\((?![a-z]+://)[^()\s]+\)\s*", line)]
    return re.sub(r"\n{3,}", "\n\n", "\n".join(kept)).strip("\n")


def _float(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


def _g(x, digits=3):
    """x to `digits` significant figures (the study report's rule); '' for None."""
    return fmt(x, digits)


METHODS = (("mps", "WC-MPS"), ("vof", "interFoam"))


def status_table(results, scenes, level="medium"):
    """(markdown, newest runs.csv path or None, missing scenes) of the README's status table.

    One row per scene and method at `level`: C = q/H_e^1.5 at the head gauge with its error
    against WES at the run's H_e (ogees; report.head_discharge_error_pct), the upstream depth
    with its error against the paper's (curved beds), or the surge front's mean offset from the
    other method's and its RMSE (the dam break), the nappe's RMSE against its reference
    (the comparison tool's metrics are in SI units, compare/README.md; shown in mm), CPU
    seconds and CPU seconds per simulated second."""
    rows, newest, missing = [], None, []
    for scene in scenes:
        path = Path(results) / scene / "runs.csv"
        if not path.is_file():
            missing.append(scene)
            continue
        if newest is None or path.stat().st_mtime > newest.stat().st_mtime:
            newest = path
        runs = [r for r in read_csv(path) if r.get("level") == level]
        try:
            info = load_scene(scene)
        except FileNotFoundError:
            info = None
        for method, label in METHODS:
            r = next((r for r in runs if r.get("method") == method and r.get("status") == "ok"
                      and not r.get("run", "").endswith("_cartesian")), None)
            if r is None:
                rows.append(f"| {scene} | {label} | not run | | | | |")
                continue
            c = _float(r.get("hyd.discharge_coefficient"))
            depth = _float(r.get("hyd.upstream_depth_m"))
            nappe = _float(r.get("ref.nappe_elevation.rmse"))
            cpu, sim = _float(r.get("cpu_s")), _float(r.get("sim_time_s"))
            if c is not None:
                err = head_discharge_error_pct(r, info)
                result = f"C {_g(c)}" + (f" ({err:+.1f} % vs WES)" if err is not None else "")
            elif depth is not None:
                paper = paper_upstream_depth(scene)
                result = f"depth {_g(depth, 4)} m" + (f" ({100.0 * (depth / paper - 1.0):+.1f} % vs {paper:g})" if paper else "")
            else:
                # A transient scene without a measured reference here (the dam break): its surge
                # front against the other method's, mean offset and RMSE over the run.
                bias, rmse = _float(r.get("other.surge_position.bias")), _float(r.get("other.surge_position.rmse"))
                other = next(l for m, l in METHODS if m != method)
                result = (f"front {bias:+.2g} m vs {other} (RMSE {_g(rmse, 2)} m)"
                          if bias is not None and rmse is not None else "")
            per_s = _g(cpu / sim) if cpu is not None and sim else ""
            rows.append(f"| {scene} | {label} | {_g(_float(r.get('spacing_m')))} | {result} | "
                        f"{_g(nappe * 1000) if nappe is not None else ''} | {_g(cpu)} | {per_s} |")
    head = ["| scene | method | Δl or h [m] | C = q/H_e^1.5, upstream depth or surge front | nappe RMSE vs USACE [mm] "
            "| CPU [s] | CPU per simulated s |",
            "|---|---|---|---|---|---|---|"]
    return "\n".join(head + rows), newest, missing


def render_source(src, root, results_root=None):
    """(body text, stamp) for a marker's source, or (None, reason) where it is absent."""
    root = Path(root)
    if src.startswith("status:"):
        results = Path(results_root) if results_root else root / "results"
        scenes = [s for s in src[len("status:"):].split(",") if s]
        md, newest, missing = status_table(results, scenes)
        if newest is None:
            return None, f"no results/<scene>/runs.csv for {', '.join(scenes)}"
        if missing:
            return None, f"no runs.csv for {', '.join(missing)} (the table needs every scene)"
        date, _ = _meta_of(newest)
        return md, f"composed from `results/<scene>/runs.csv` (scripts/study); newest {date}"
    name, _, heading = src.partition("#")
    path = root / name
    if results_root and name.startswith("results/"):
        path = Path(results_root) / name[len("results/"):]
    if not path.is_file():
        return None, f"{name} absent"
    text = path.read_text()
    body = _section(text, heading) if heading else _drop_title(text)
    if body is None:
        return None, f"{name} has no section '{heading}'"
    body = _drop_local_images(body)
    date, solver = _meta_of(path)
    stamp = f"from `{src}`, {date}" + (f", solver `{solver}`" if solver else " (the results name no solver)")
    return body, stamp


# --- pages --------------------------------------------------------------------------------------

def refresh(text, root, warn, results_root=None, page="page"):
    """The page's text with every generated block refreshed."""
    out, pos = [], 0
    for m in BEGIN.finditer(text):
        if m.start() < pos:
            continue
        end = text.find(END, m.end())
        if end < 0:
            warn(f"{page}: block '{m.group('src')}' has no '{END}': left as it is")
            continue
        out.append(text[pos:m.end()])
        old_body = text[m.end():end]
        body, stamp = render_source(m.group("src"), root, results_root)
        if body is None:
            warn(f"{page}: {stamp}: the committed block is kept")
            out.append(old_body)
        else:
            out.append(f"\n_Generated by `scripts/validation` {stamp}._\n\n{body}\n")
        pos = end
    out.append(text[pos:])
    return "".join(out)


def pages(root, names=None):
    root = Path(root)
    if names:
        return [Path(n) if Path(n).is_absolute() else root / n for n in names]
    found = []
    for pattern in DEFAULT_PAGES:
        found += sorted(root.glob(pattern))
    return found


def run(root=ROOT, names=None, check=False, results_root=None, warn=None, log=print):
    """Refreshes (or with check, compares) the pages; returns the list of pages that change."""
    warn = warn or Warn(sys.stderr)
    changed = []
    for path in pages(root, names):
        if not path.is_file():
            warn(f"{path}: no such page")
            continue
        text = path.read_text()
        new = refresh(text, root, warn, results_root, page=str(path.relative_to(root)) if
                      path.is_relative_to(root) else str(path))
        if new != text:
            changed.append(path)
            if check:
                log(f"validation: {path.relative_to(root) if path.is_relative_to(root) else path} would change")
            else:
                path.write_text(new)
                log(f"validation: refreshed {path.relative_to(root) if path.is_relative_to(root) else path}")
    return changed


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="scripts/validation",
        description=("Replaces the body of every '<!-- generated: SOURCE -->' ... '<!-- end generated -->' "
                     "block of the documentation pages (README.md, docs/validation/*.md, docs/user-guide/*.md) "
                     "by the results file it names, stamped with its date and solver. A block whose file is "
                     "absent is kept, with a warning."))
    ap.add_argument("pages", nargs="*", help="pages to refresh (default: README.md, docs/validation/*.md, "
                    "docs/user-guide/*.md)")
    ap.add_argument("--check", action="store_true",
                    help="change nothing; exit 1 if a page would change, 0 otherwise")
    ap.add_argument("--results", metavar="DIR",
                    help="read results/... sources from DIR instead of the checkout's results/")
    ap.add_argument("--root", metavar="DIR", default=str(ROOT), help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    changed = run(Path(a.root), a.pages or None, a.check, a.results)
    if a.check and changed:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
