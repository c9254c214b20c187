#!/usr/bin/python3
"""Plots of `stemcut validate`: one PNG per lab test, the simulated F-x curve (one per specimen
when run per specimen) and the physical peak as a band of mean +- sd. Reads only the run's
files: validation.csv, specimens.csv (if any) and each run's curve.csv."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_curve(path):
    d, f = [], []
    with open(path) as fh:
        rows = csv.reader(line for line in fh if not line.startswith("#"))
        next(rows)
        for r in rows:
            d.append(float(r[1]) * 1e3)
            f.append(float(r[2]))
    return d, f


def main(out):
    tests = list(csv.DictReader(open(os.path.join(out, "validation.csv"))))
    specimens = []
    sp_path = os.path.join(out, "specimens.csv")
    if os.path.exists(sp_path):
        specimens = list(csv.DictReader(open(sp_path)))
    for t in tests:
        name = t["run_dir"].split("/")[0]
        fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
        mean, sd = float(t["physical_mean_N"]), float(t["physical_sd_N"] or 0)
        if sd > 0:
            ax.axhspan(mean - sd, mean + sd, color="tab:orange", alpha=0.25, label=f"physical peak {mean:.1f} +- {sd:.1f} N")
            ax.axhline(mean, color="tab:orange", lw=1)
        else:
            ax.axhline(mean, color="tab:orange", lw=1.5, label=f"physical peak {mean:.1f} N (sd not published)")
        mine = [s for s in specimens if s["test"] == t["test"]]
        for k, s in enumerate(mine):
            d, f = read_curve(os.path.join(out, s["run_dir"], "curve.csv"))
            scale = float(s.get("force_scale") or 1)  # compression: force of the real 20 mm segment
            f = [scale * x for x in f]
            ax.plot(d, f, lw=0.8, color="tab:gray", alpha=0.7,
                    label="specimens (own diameters)" if k == 0 else None)
        d, f = read_curve(os.path.join(out, t["run_dir"], "curve.csv"))
        ax.plot(d, f, lw=1.6, color="tab:blue",
                label=f"simulated, nominal: peak {float(t['simulated_N']):.1f} N ({float(t['error_pct']):+.1f} %)")
        ax.set_xlabel("crosshead displacement (mm)")
        ax.set_ylabel("force (N)")
        ax.set_title(t["test"].replace("_", " "))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        png = os.path.join(out, name + ".png")
        fig.savefig(png)
        plt.close(fig)
        print("wrote", png)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_validation.py OUT_DIR (the folder of stemcut validate)")
    main(sys.argv[1])
