"""What a run is and what identifies it: RunSpec (scene, method, level, overrides, end time,
threads, wall-clock limit), the inputs that it hashes into the cache key (case file or foam
case contents, executable, overrides, level, threads/ranks, end time) and its JSON form for
another process (a Slurm job). foam_generated says which files of a foam case are Allrun's
output, neither inputs nor copied into a run.
"""
import re
from dataclasses import dataclass, field

from .cache import FORMAT
from .common import file_sha256, json_sha256, openfoam_version, tree_sha256
from .scenes import FOAM_LEVELS, LEVELS, Scene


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
        return dict(common, case=str(foam), case_sha=tree_sha256(foam, skip=foam_generated),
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


def foam_generated(rel):
    """What Allrun writes into a case (never part of its inputs, never copied)."""
    first = rel.split("/", 1)[0]
    if _TIME_DIR.match(first) and first != "0.orig" or first.startswith("processor"):
        return True
    if first in ("postProcessing", "dynamicCode", "VTK") or first.startswith("log."):
        return True
    if rel.startswith("constant/polyMesh") or rel.endswith(".run") or _pycache(rel):
        return True
    return rel.endswith(".foam")
