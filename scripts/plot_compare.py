#!/usr/bin/env python3
"""Plots of `stemcut compare` (docs/compare.md). Usage: plot_compare.py OUT_DIR
Writes force_overlay_edge.png, force_overlay_radial.png (clamp and sensor force against travel)
and metrics_vs_angle.png (peak force, stubble Rq, damage depth against the radial and bevel angles)."""
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

d = sys.argv[1]
rows = [r for r in csv.DictReader(open(os.path.join(d, "compare.csv"))) if r["status"] == "complete"]
def curve(case):
    f = open(os.path.join(d, case, "curve.csv"))
    next(f)
    head = next(f).strip().split(",")
    x, fs, fc = [], [], []
    for line in f:
        v = line.strip().split(",")
        x.append(float(v[head.index("travel_m")]) * 1e3)
        fs.append(float(v[head.index("sensor_force_N")]))
        fc.append(float(v[head.index("clamp_force_N")]))
    return x, fs, fc
written = []
for group, name in (("edge", "force_overlay_edge.png"), ("radial_angle", "force_overlay_radial.png"), ("bevel_angle", "force_overlay_bevel.png")):
    sel = [r for r in rows if r["group"] == group]
    if not sel:
        continue
    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for r in sel:
        x, fs, fc = curve(r["run"])  # the run folder (a case may be the run of an earlier one)
        lab = r["case"].split("_", 1)[1]
        ax[0].plot(x, fc, label=lab)
        ax[1].plot(x, fs, label=lab)
    ax[0].set_ylabel("stem on the clamp (N)")
    ax[1].set_ylabel("sensor (N)")
    ax[1].set_xlabel("carriage travel (mm)")
    ax[0].legend(fontsize=8)
    ax[0].set_title(f"cutting force against travel: {group.replace('_', ' ')}")
    fig.tight_layout()
    p = os.path.join(d, name)
    fig.savefig(p, dpi=110)
    plt.close(fig)
    written.append(p)
metrics = [("peak_force", "peak sensor force (N)"), ("peak_clamp_force", "peak clamp force (N)"),
           ("stubble_rq", "stubble Rq (mm)"), ("stubble_damage_mean", "stubble damage depth, mean (mm)")]
groups = [g for g in ("radial_angle", "bevel_angle") if any(r["group"] == g for r in rows)]
if groups:
    fig, ax = plt.subplots(len(metrics), len(groups), figsize=(5 * len(groups), 2.6 * len(metrics)), squeeze=False)
    for j, g in enumerate(groups):
        sel = sorted((r for r in rows if r["group"] == g), key=lambda r: float(r["angle_deg"]))
        a = [float(r["angle_deg"]) for r in sel]
        for i, (k, lab) in enumerate(metrics):
            ax[i][j].plot(a, [float(r[k]) for r in sel], "o-")
            ax[i][j].set_ylabel(lab, fontsize=8)
        ax[-1][j].set_xlabel(g.replace("_", " ") + " (deg)")
    fig.tight_layout()
    p = os.path.join(d, "metrics_vs_angle.png")
    fig.savefig(p, dpi=110)
    plt.close(fig)
    written.append(p)
print("wrote " + ", ".join(written))
