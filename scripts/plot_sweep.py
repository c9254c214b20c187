#!/usr/bin/python3
"""Plot of `stemcut sweep` from its sweep.csv: per factor, the peak force and the linear-phase
slope against the factor's value (log axes), with the targets. Usage:
plot_sweep.py OUT_DIR TARGET_PEAK_N TARGET_SLOPE_N_PER_MM"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out, peak_t, slope_t = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
rows = [r for r in csv.DictReader(open(os.path.join(out, "sweep.csv"))) if r["peak_N"]]
factors = list(dict.fromkeys(r["factor"] for r in rows))
fig, axes = plt.subplots(2, len(factors), figsize=(3.2 * len(factors), 6), squeeze=False)
for j, f in enumerate(factors):
    pts = sorted((float(r["value"]), float(r["peak_N"]), float(r["slope_N_per_mm"])) for r in rows if r["factor"] == f)
    x = [p[0] for p in pts]
    for i, (col, tgt, label) in enumerate([(1, peak_t, "peak force (N)"), (2, slope_t, "slope (N/mm)")]):
        ax = axes[i][j]
        ax.loglog(x, [p[col] for p in pts], "o-")
        ax.axhline(tgt, color="k", ls="--", lw=0.8)
        ax.set_xlabel(f + " (SI)")
        if j == 0:
            ax.set_ylabel(label)
fig.suptitle("single-factor sweep (dashed: target)")
fig.tight_layout()
fig.savefig(os.path.join(out, "sweep.png"), dpi=110)
print("wrote " + os.path.join(out, "sweep.png"))
