#!/usr/bin/python3
"""Plot c_D against Re from a `clumpflow drag --sweep-*` CSV: one line per (model, angle).

Usage: plot_drag_sweep.py SWEEP.csv OUT.png [TITLE]
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    if len(sys.argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    series = defaultdict(list)
    with open(sys.argv[1], newline="") as handle:
        for row in csv.DictReader(handle):
            series[(row["model"], float(row["angle_deg"]))].append((float(row["re"]), float(row["cd"])))
    models = sorted({model for model, _ in series})
    angles = sorted({angle for _, angle in series})
    styles = ["-", "--", "-.", ":"]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    figure, axes = plt.subplots(figsize=(8, 5.5))
    for (model, angle), points in sorted(series.items()):
        points.sort()
        colour = colours[models.index(model) % len(colours)]
        style = styles[angles.index(angle) % len(styles)]
        axes.plot([p[0] for p in points], [p[1] for p in points], style, color=colour, marker="o", markersize=3,
                  label=f"{model}, {angle:g}°")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("Re (on $d_V$)")
    axes.set_ylabel("$c_D$ (on $\\pi d_V^2/4$)")
    if len(sys.argv) == 4:
        axes.set_title(sys.argv[3])
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=7, ncol=2)
    figure.tight_layout()
    figure.savefig(sys.argv[2], dpi=120, format="png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
