#!/usr/bin/python3
"""The log-log plot of scripts/bench-scale.sh: wall time per run (s) and peak RSS (MiB) of
`hillshadow mask` against the DEM's pixel count, each with an ideal-linear line through the
2048^2 point (and the 20 bytes/pixel memory target). Debian's interpreter, for which
python3-matplotlib is installed.
usage: plot-scale.py SCALE.csv OUT.png   (CSV columns: size,pixels,wall_s,rss_mib)"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
px = [int(r["pixels"]) for r in rows]
ref = next((r for r in rows if r["size"] == "2048"), rows[0])
fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)
for ax, key, label in ((axes[0], "wall_s", "wall time per run (s)"), (axes[1], "rss_mib", "peak RSS (MiB)")):
    y = [float(r[key]) for r in rows]
    ax.loglog(px, y, "o-", label="measured")
    k = float(ref[key]) / int(ref["pixels"])
    ax.loglog(px, [k * p for p in px], "--", color="gray", label=f"linear through {ref['size']}\u00b2")
    if key == "rss_mib":
        ax.loglog(px, [20 * p / 2**20 for p in px], ":", color="red", label="target: 20 bytes/pixel")
    ax.set_xlabel("DEM pixels")
    ax.set_ylabel(label)
    ax.set_xticks(px, [f"{r['size']}\u00b2" for r in rows])
    ax.minorticks_off()
    ax.yaxis.set_major_locator(LogLocator(subs=(1, 2, 5)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.grid(True, which="major", alpha=0.3)
    ax.legend()
fig.suptitle("hillshadow mask -az 315 -alt 15 on fBm DEMs")
fig.savefig(sys.argv[2], dpi=110)
