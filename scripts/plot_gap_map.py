#!/usr/bin/python3
"""The gap map of `stemcut gap` (docs/gap.md): tests x features, each cell coloured by
z = (simulated - measured) / measured sd and labelled with the relative error; a cell with an
error but no measured scatter is hatched, one with nothing to compare is grey. Reads only
gap_map.csv; writes gap_map.png beside it."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402


def num(s):
    return float(s) if s not in ("", None) else math.nan


def main(out):
    rows = list(csv.DictReader(open(os.path.join(out, "gap_map.csv"))))
    tests = list(dict.fromkeys(r["test"] for r in rows))
    features = list(dict.fromkeys(f'{r["feature"]} ({r["unit"]})' for r in rows))
    z = [[math.nan] * len(features) for _ in tests]
    err = [[math.nan] * len(features) for _ in tests]
    for r in rows:
        i, j = tests.index(r["test"]), features.index(f'{r["feature"]} ({r["unit"]})')
        z[i][j], err[i][j] = num(r["z"]), num(r["rel_error_pct"])
    lim = max([abs(v) for row in z for v in row if not math.isnan(v)] + [3.0])
    fig, ax = plt.subplots(figsize=(1.1 * len(features) + 2.5, 0.8 * len(tests) + 2.2), dpi=120)
    masked = [[v if not math.isnan(v) else math.nan for v in row] for row in z]
    im = ax.imshow(masked, cmap="RdBu_r", norm=TwoSlopeNorm(vcenter=0, vmin=-lim, vmax=lim), aspect="auto")
    for i in range(len(tests)):
        for j in range(len(features)):
            if math.isnan(z[i][j]):
                hatch = "///" if not math.isnan(err[i][j]) else None
                ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, facecolor="0.85", hatch=hatch, edgecolor="0.6", lw=0))
            if not math.isnan(err[i][j]):
                text = f"{err[i][j]:+.0f} %"
                if not math.isnan(z[i][j]):
                    text += f"\nz {z[i][j]:+.1f}"
                ax.text(j, i, text, ha="center", va="center", fontsize=7)
    ax.set_xticks(range(len(features)), features, rotation=40, ha="right", fontsize=8)
    ax.set_yticks(range(len(tests)), tests, fontsize=8)
    fig.colorbar(im, ax=ax, label="z = (simulated - measured) / measured sd")
    ax.set_title("gap map: relative error and z (hatched: no measured scatter; grey: not compared)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "gap_map.png"))


if __name__ == "__main__":
    main(sys.argv[1])
