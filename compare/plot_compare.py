#!/usr/bin/python3
"""Plots for mpsvof-compare, in the manner of the paper's figures.

Usage: /usr/bin/python3 plot_compare.py OUT

Reads OUT/metrics.json and the CSVs it lists (OUT/lines/*.csv) and writes, per
curve, into OUT/plots/:
  <line>_<quantity>_profile.png  both methods and the reference along the line
                                 (a vertical profile is drawn value-against-height,
                                 as in Fig. 11; the other lines value-against-x or t)
  <line>_<quantity>_scatter.png  each method against the reference (or MPS against
                                 VOF when there is no reference) with the 45° line
                                 and the RMSE in the legend (Figs. 12, 13, 15, 16)
Each PNG is written under a temporary name and renamed, like the tool's outputs.
Run with the Debian python (/usr/bin/python3): it has matplotlib and numpy.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STYLE = {
    "mps": dict(color="tab:blue", marker="o", markersize=3, linewidth=1.2, label="WC-MPS"),
    "vof": dict(color="tab:orange", marker="", linewidth=1.8, label="VOF (interFoam)"),
}


def read_curve(path):
    """Columns of a result CSV as float arrays, NaN where a cell is empty."""
    with open(path, encoding="utf-8") as f:
        rows = [line.rstrip("\n") for line in f if line.strip() and not line.startswith("#")]
    header = rows[0].split(",")
    cols = {h: [] for h in header}
    for row in rows[1:]:
        for h, cell in zip(header, row.split(",")):
            cols[h].append(float(cell) if cell else math.nan)
    return {h: np.array(v, dtype=float) for h, v in cols.items()}


def save(fig, path):
    tmp = path + ".tmp%d" % os.getpid()
    fig.savefig(tmp, format="png", dpi=120)
    plt.close(fig)
    os.replace(tmp, path)


def axis_label(text, unit):
    return "%s [%s]" % (text, unit)


def has_values(a):
    return a.size > 0 and np.isfinite(a).any()


def profile_plot(scene, entry, curve, path):
    vertical = entry["kind"] == "profile" and entry["coordinate"] in ("y", "s")
    fig, ax = plt.subplots(figsize=(6.0, 4.5))
    coord = curve["coordinate"]
    for key in ("mps", "vof"):
        values = curve[key]
        if has_values(values):
            if vertical:
                ax.plot(values, coord, **STYLE[key])
            else:
                ax.plot(coord, values, **STYLE[key])
    if has_values(curve["reference"]):
        label = entry.get("reference", {}).get("label", "reference")
        ref = curve["reference"]
        if vertical:
            ax.plot(ref, coord, "k--", linewidth=1.0, label=label)
        else:
            ax.plot(coord, ref, "k--", linewidth=1.0, label=label)
    value_axis = axis_label(entry["label"], entry["unit"])
    coord_axis = axis_label(entry["coordinate"], entry["coordinate_unit"])
    ax.set_xlabel(value_axis if vertical else coord_axis)
    ax.set_ylabel(coord_axis if vertical else value_axis)
    ax.set_title("%s: %s, %s" % (scene, entry["line"], entry["label"]))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    save(fig, path)


def scatter_plot(scene, entry, curve, path):
    metrics = entry.get("metrics", {})
    unit = entry["unit"]
    if has_values(curve["reference"]):
        x = curve["reference"]
        xname = entry.get("reference", {}).get("label", "reference")
        pairs = [("mps", "mps_vs_reference"), ("vof", "vof_vs_reference")]
    elif has_values(curve["mps"]) and has_values(curve["vof"]):
        x = curve["vof"]
        xname = STYLE["vof"]["label"]
        pairs = [("mps", "mps_vs_vof")]
    else:
        return False
    fig, ax = plt.subplots(figsize=(5.0, 5.0))
    lo, hi = math.inf, -math.inf
    drawn = False
    for key, name in pairs:
        y = curve[key]
        ok = np.isfinite(x) & np.isfinite(y)
        if not ok.any():
            continue
        m = metrics.get(name, {})
        label = "%s (RMSE = %.3g %s, n = %d)" % (STYLE[key]["label"], m.get("rmse", math.nan), unit, m.get("n", 0))
        ax.scatter(x[ok], y[ok], s=12, color=STYLE[key]["color"], label=label)
        lo = min(lo, x[ok].min(), y[ok].min())
        hi = max(hi, x[ok].max(), y[ok].max())
        drawn = True
    if not drawn:
        plt.close(fig)
        return False
    pad = 0.05 * (hi - lo) if hi > lo else 1.0
    ax.plot([lo - pad, hi + pad], [lo - pad, hi + pad], "k-", linewidth=0.8, label="45° line")
    ax.set_xlim(lo - pad, hi + pad)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_aspect("equal")
    ax.set_xlabel(axis_label("%s, %s" % (entry["label"], xname), unit))
    ax.set_ylabel(axis_label("%s, computed" % entry["label"], unit))
    ax.set_title("%s: %s, %s" % (scene, entry["line"], entry["label"]))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=7)
    fig.tight_layout()
    save(fig, path)
    return True


def main(argv):
    if len(argv) != 2:
        print("usage: plot_compare.py OUT", file=sys.stderr)
        return 2
    out = argv[1]
    metrics_path = os.path.join(out, "metrics.json")
    try:
        with open(metrics_path, encoding="utf-8") as f:
            metrics = json.load(f)
    except (OSError, ValueError) as e:
        print("plot_compare.py: %s: %s" % (metrics_path, e), file=sys.stderr)
        return 2
    plots = os.path.join(out, "plots")
    os.makedirs(plots, exist_ok=True)
    scene = metrics.get("scene", "")
    count = 0
    for entry in metrics.get("results", []):
        curve = read_curve(os.path.join(out, entry["csv"]))
        stem = os.path.join(plots, "%s_%s" % (entry["line"], entry["quantity"]))
        profile_plot(scene, entry, curve, stem + "_profile.png")
        count += 1
        count += scatter_plot(scene, entry, curve, stem + "_scatter.png")
    print("plot_compare.py: %d plots in %s" % (count, plots))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
