"""Scenes of a paired study: the MPS case, the foam case, the lines file and what the
hydraulics say the answer should be (method §5).

A scene `S` has mpsCases/S.toml, foamCases/S/Allrun and compare/lines/S.toml. A lean scene
`S_lean` (issue 19: S with only the water its scored lines need) is scored on S's lines
unless it has its own, and reads S's targets. Levels:
Δl (MPS) and the cell size h (VOF) halve from level to level; `medium` is the case file's
spacing (the foam cases' medium mesh has h = Δl, coarse 2 Δl, fine Δl/2).
"""
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .common import ROOT

# Spacing / cell size relative to the case file's (medium) spacing.
LEVELS = {"xcoarse": 4.0, "coarse": 2.0, "medium": 1.0, "fine": 0.5, "xfine": 0.25}
FOAM_LEVELS = ("coarse", "medium", "fine")   # what foamCases/<scene>/Allrun -mesh accepts
G = 9.81           # gravity [m/s²]
RHO = 1000.0       # water density [kg/m³]

# Ogee head-discharge, q = C H_e^1.5 (method §5), the one source of the WES numbers:
# - WES_C_BAND: the target of a scene at its design head, C = 2.18-2.22 m^0.5/s at
#   H/H_d = 1 (USACE/USBR), what Scene.expectations scores against;
# - WES_C_DESIGN, WES_EXPONENT: the WES standard crest's design curve C(H_e) =
#   C_d (H_e/H_d)^0.12 (USACE HDC 111-3 / USBR; the exponent fits it for 0.5 < H_e/H_d < 1.5),
#   C_d = 2.20 m^0.5/s at the design head (wes_coefficient below).
WES_C_BAND = (2.18, 2.22)
WES_C_DESIGN = 2.20
WES_EXPONENT = 0.12
# Curved bed: the paper's measured upstream depths (method §5, Sivakumaran et al. 1983).
CURVED_BED_DEPTH = {"q1115": 0.447, "q0375": 0.378}


def paper_upstream_depth(scene_name):
    """The paper's measured upstream depth of a curved-bed scene (curvedBed_q1115, its lean or
    fine variants), else None."""
    m = re.search(r"_(q\d{4})", scene_name)
    return CURVED_BED_DEPTH.get(m.group(1)) if m else None


def level_order(levels):
    """Levels sorted coarse to fine."""
    return sorted(levels, key=lambda l: -LEVELS[l])


@dataclass
class Scene:
    name: str
    mps_case: Path
    foam_case: Path | None
    lines: Path | None
    spacing: float                  # the case file's Δl (medium) [m]
    end_time: float
    window: tuple                   # [averaging] start, end [s]
    discharge: float | None         # q [m²/s] of the inlet, if any
    bed: dict = field(default_factory=dict)
    gauges: dict = field(default_factory=dict)
    probes: dict = field(default_factory=dict)
    inlet: dict = field(default_factory=dict)
    output_interval: float = None   # [time] output_interval [s]
    mesh: dict = field(default_factory=dict)    # [mesh]: the foam case's blockMesh layout

    @property
    def family(self):
        return re.sub(r"_.*", "", self.name)

    @property
    def full_name(self):
        """The scene a lean variant is cut from (the scene itself if it is not lean)."""
        return full_scene_name(self.name)

    @property
    def upstream_height(self):
        """P: the crest apex above the upstream floor (an ogee's H_p unless the approach is
        shallower, [bed] upstream_height)."""
        return self.bed.get("upstream_height", self.bed.get("weir_height"))

    def spacing_at(self, level):
        return self.spacing * LEVELS[level]

    def has_foam(self):
        return self.foam_case is not None and (self.foam_case / "Allrun").is_file()

    BED_OFFSET = 0.75

    def bed_offset_for(self, *spacings):
        """Distance into the water at which the bed pressure of a comparison is sampled:
        0.75 of the coarser spacing (Δl or h) of the runs compared. On the staircase
        (cartesian) VOF mesh a point more than 0.71 h along the bed normal always lies in a
        fluid cell; the samples approach the wall as the resolution grows."""
        return self.BED_OFFSET * max(s for s in spacings if s)

    def window_for(self, end_time=None):
        """The averaging window of a run that ends at end_time: [averaging] clipped to it.
        A run ended before the window starts is averaged over its last third (flagged by
        the third element, False = not the case's quasi-steady window)."""
        t1 = self.end_time if end_time is None else min(end_time, self.end_time)
        a, b = self.window
        if t1 <= a + 1e-12:
            a, b = t1 * 2.0 / 3.0, t1
            steady = False
        else:
            b, steady = min(b, t1), True
        if b >= t1 - 1e-12:
            # the last output is written at the first step past the end time
            b = t1 + max(0.01 * (b - a), 2e-3)
        return (a, b, steady)

    def output_interval_for(self, end_time=None):
        """The case's output interval, or a shorter one when that would leave fewer than
        three outputs in the window of a run ending at end_time (short test runs)."""
        a, b, _ = self.window_for(end_time)
        b = min(b, self.end_time if end_time is None else end_time)
        iv = self.output_interval or self.end_time / 20.0
        if (b - a) / iv < 3.0:
            return (b - a) / 3.0
        return None

    # --- what the hydraulics say -------------------------------------------------------
    def head_ratio(self):
        """H/H_d of an ogee scene: _H100 = 1.00, _H133 = 1.33; _Hd (design head, q = 2.2
        H_d^1.5) = 1."""
        name = self.full_name
        if name.endswith("_Hd"):
            return 1.0
        m = re.search(r"_H(\d{3})$", name)
        return int(m.group(1)) / 100.0 if m else None

    def expectations(self):
        """Scalar targets (method §5) with how they are read from a run: a list of dicts."""
        out = []
        q = self.discharge
        if self.bed.get("type") == "wes_ogee" and q:
            hd = self.bed["design_head"]
            x_head = self.gauges.get("head", -2.5 * hd)
            ratio = self.head_ratio()
            item = {"name": "discharge_coefficient", "what": "C = q / H_e^1.5, energy head "
                    f"H_e at the upstream gauge x = {x_head:g} m", "x": x_head,
                    "half_width": 0.25 * hd, "upstream_height": self.upstream_height}
            if ratio is not None and abs(ratio - 1.0) < 1e-9:
                item["target"] = WES_C_BAND
                item["source"] = ("WES crest at H/H_d = 1, q = C H^1.5, "
                                  f"C = {WES_C_BAND[0]:.2f}-{WES_C_BAND[1]:.2f} (USACE/USBR)")
            out.append(item)
        if self.bed.get("type") == "hump" and q:
            depth = paper_upstream_depth(self.full_name)
            yc = (q * q / G) ** (1.0 / 3.0)
            item = {"name": "upstream_depth", "what": "mean depth over x in [-1.9, -1.5] m",
                    "x_range": (-1.9, -1.5), "critical_depth": yc}
            if depth is not None:
                item["target"] = (depth, depth)
                item["source"] = (f"the paper's measured upstream depth {depth} m "
                                  "(Sivakumaran et al. 1983), on the project's stand-in hump")
            out.append(item)
        return out


LEAN_SUFFIX = "_lean"


def full_scene_name(name):
    return name[:-len(LEAN_SUFFIX)] if name.endswith(LEAN_SUFFIX) else name


def load_scene(name, mps_dir=None, foam_dir=None, lines_dir=None):
    """The scene `name` from mpsCases/, foamCases/ and compare/lines/ (or the given folders)."""
    mps_dir = Path(mps_dir or ROOT / "mpsCases")
    foam_dir = Path(foam_dir or ROOT / "foamCases")
    lines_dir = Path(lines_dir or ROOT / "compare" / "lines")
    mps_case = mps_dir / f"{name}.toml"
    if not mps_case.is_file():
        raise FileNotFoundError(f"no MPS case {mps_case}")
    with open(mps_case, "rb") as f:
        case = tomllib.load(f)
    end_time = float(case["time"]["end_time"])
    avg = case.get("averaging")
    if avg is not None:
        window = (float(avg.get("start", 0.0)), float(avg.get("end", end_time)))
    elif case.get("inlet", {}).get("type", "none") != "none":
        window = (0.75 * end_time, end_time)     # open channel: its last quarter
    else:
        window = (0.0, end_time)                 # transient scene: all of it
    inlet = case.get("inlet", {})
    q = inlet.get("discharge")
    if q is None and inlet.get("type", "none") != "none" and "velocity" in inlet:
        q = inlet["velocity"] * inlet["depth"]
    foam = foam_dir / name
    lines = lines_dir / f"{name}.toml"
    if not lines.is_file():
        lines = lines_dir / f"{full_scene_name(name)}.toml"
    return Scene(name=name, mps_case=mps_case,
                 foam_case=foam if (foam / "Allrun").is_file() else None,
                 lines=lines if lines.is_file() else None,
                 spacing=float(case["particles"]["spacing"]), end_time=end_time,
                 window=window, discharge=q, bed=case.get("bed", {}),
                 gauges={g["name"]: g["x"] for g in case.get("gauges", [])},
                 probes={p["name"]: tuple(p["position"]) for p in case.get("probes", [])},
                 inlet=inlet, output_interval=case["time"].get("output_interval"),
                 mesh=case.get("mesh", {}))


def paired_scenes():
    """Scenes with an MPS case, a foam case and a lines file (a lean scene: its own or its
    full scene's)."""
    out = []
    for p in sorted((ROOT / "mpsCases").glob("*.toml")):
        s = load_scene(p.stem)
        if s.has_foam() and s.lines is not None:
            out.append(p.stem)
    return out


def fixed_inlet_case(scene):
    """The scene's case with the paper's original inlet: fixed inlet particles (eq. 24) at
    the same depth and mean velocity q/depth (the fixed variant has no discharge mode)."""
    text = scene.mps_case.read_text()
    m = re.search(r"^\[inlet\]\n(.*?)(?=^\[|\Z)", text, re.M | re.S)
    if not m:
        raise ValueError(f"{scene.mps_case}: no [inlet] table")
    block = m.group(1)
    depth = scene.inlet["depth"]
    vel = scene.discharge / depth
    block = re.sub(r'^type\s*=.*$', 'type = "fixed"', block, flags=re.M)
    block = re.sub(r'^mode\s*=.*\n', '', block, flags=re.M)
    block = re.sub(r'^discharge\s*=.*\n', '', block, flags=re.M)
    block = re.sub(r'^velocity\s*=.*\n', '', block, flags=re.M)
    block = re.sub(r'^depth_(gauge_offset|relaxation)\s*=.*\n', '', block, flags=re.M)
    block = block.rstrip("\n") + f"\nmode = \"depth\"\nvelocity = {vel!r}\n\n"
    # The header still names stability.py, where this began: the text is hashed into the
    # cache key of every fixed-inlet run, so changing it would redo them all.
    return (f"# Derived by study/stability.py from {scene.mps_case.name}: fixed inlet particles\n"
            f"# (the paper's original variant) at depth {depth} m, u = q/depth = {vel:.5g} m/s.\n"
            + text[:m.start(1)] + block + text[m.end(1):])


def energy_head(eta, q, weir_height):
    """H_e = h + V²/2g above the crest, h = eta (surface above the apex), V = q/(h + H_p)."""
    v = q / (eta + weir_height)
    return eta + v * v / (2 * G)


def discharge_coefficient(eta, q, weir_height):
    he = energy_head(eta, q, weir_height)
    return q / he ** 1.5 if he > 0 else math.nan


def wes_coefficient(he, hd):
    """WES standard crest: C = WES_C_DESIGN (H_e/H_d)^WES_EXPONENT = 2.20 (H_e/H_d)^0.12 m^0.5/s."""
    return WES_C_DESIGN * (he / hd) ** WES_EXPONENT
