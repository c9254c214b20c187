#!/usr/bin/python3
"""Plot of `stemcut joint` from its errors.csv: the error of each targeted response for the
study's own model, the bending-only route, the joint route and the leave-one-test-out
prediction, on a symmetric log scale. Usage: plot_joint.py OUT_DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "errors.csv"))))
cols = [("study_error_pct", "study (magnitude)"), ("bending_only_error_pct", "bending-only route"),
        ("joint_error_pct", "joint route"), ("left_out_error_pct", "left out, predicted")]
fig, ax = plt.subplots(figsize=(9, 4.5))
w = 0.2
x = np.arange(len(rows))
for k, (c, label) in enumerate(cols):
    v = [float(r[c]) if r[c] else np.nan for r in rows]
    ax.bar(x + (k - 1.5) * w, v, w, label=label)
ax.set_yscale("symlog", linthresh=10)
ax.axhline(0, color="k", lw=0.8)
ax.set_xticks(x)
ax.set_xticklabels([r["response"] for r in rows])
ax.set_ylabel("error against the physical test (%)")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out, "errors.png"), dpi=110)
print("wrote " + os.path.join(out, "errors.png"))
