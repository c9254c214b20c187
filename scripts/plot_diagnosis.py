#!/usr/bin/python3
"""The diagnosis's plots of `stemcut gap` (docs/gap.md): effect_curves.png, per test the measured
curves (or the measured peaks, when only peaks were handed over), the base model's curve and the
base plus the answer (or the best effect); effects.png, the misfit before and after each
effect's fit, fitted and held out. Reads effect_curves.csv and effects.csv in OUT and the
measured data in MEASURED; writes the PNGs beside the CSVs."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def num(s):
    return float(s) if s not in ("", None) else math.nan


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def curves_plot(out, measured):
    curves = {}
    for r in rows_of(os.path.join(out, "effect_curves.csv")):
        curves.setdefault(r["test"], {}).setdefault(r["curve"], ([], []))
        x, f = curves[r["test"]][r["curve"]]
        x.append(num(r["displacement_mm"]))
        f.append(num(r["force_N"]))
    specimens = rows_of(os.path.join(measured, "specimens.csv"))
    tests = sorted(curves, key=lambda t: (t == "cutting", t))  # the lab tests, then the bench
    fig, axes = plt.subplots(1, len(tests), figsize=(4.2 * len(tests), 3.6), dpi=110, squeeze=False)
    for ax, test in zip(axes[0], tests):
        for s in (s for s in specimens if s["test"] == test):
            path = os.path.join(measured, "curves", test, s["specimen"] + ".csv")
            if os.path.exists(path):
                c = rows_of(path)
                ax.plot([num(r["displacement_mm"]) for r in c], [num(r["force_N"]) for r in c], color="0.75", lw=0.7)
            else:
                x = num(s.get("displacement_at_peak_mm"))
                ax.axhline(num(s["peak_N"]), color="0.8", lw=0.6) if math.isnan(x) else ax.plot(x, num(s["peak_N"]), "o", color="0.6", ms=3)
        for name, (x, f) in curves[test].items():
            ax.plot(x, f, lw=1.4, label=name, color="C0" if name == "base" else "C3")
        ax.set_title(test, fontsize=9)
        ax.set_xlabel("displacement (mm)")
        ax.set_ylabel("force (N)")
        ax.legend(fontsize=7, title="grey: measured", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "effect_curves.png"))


def effects_plot(out):
    rows = [r for r in rows_of(os.path.join(out, "effects.csv")) if r["rank"] not in ("answer",)]
    names = [r["effect"] for r in rows]
    keys = [("misfit_before", "before", "0.7"), ("misfit_after", "after (fitted)", "C0"), ("heldout_after", "after (held out)", "C1")]
    fig, ax = plt.subplots(figsize=(max(6, 0.9 * len(names) + 2), 4), dpi=110)
    w = 0.27
    for k, (key, label, colour) in enumerate(keys):
        ax.bar([i + (k - 1) * w for i in range(len(names))], [max(num(r[key]), 1e-3) for r in rows], w, label=label, color=colour)
    ax.set_yscale("log")
    ax.set_xticks(range(len(names)), names, rotation=35, ha="right", fontsize=8)
    ax.set_ylabel("misfit J = sum of z^2")
    ax.set_title("misfit before and after each effect (effects.csv; lower is better)", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "effects.png"))


if __name__ == "__main__":
    curves_plot(sys.argv[1], sys.argv[2])
    effects_plot(sys.argv[1])
