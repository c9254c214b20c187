#!/usr/bin/python3
"""Plots of `stemcut calibrate` from its files: the Pareto chart of the screening (|t| of each
effect on the peak force, with the 5 % t limit), the fitted response surfaces of the
Box-Behnken and central composite stages (contours of the peak force), and predicted against
simulated peak force for every run of every stage. Usage: plot_calibration.py OUT_DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STAGES = ["screening", "box_behnken", "central_composite"]


def coefficients(path):
    return [(r["term"], float(r["estimate"]), float(r["t"])) for r in csv.DictReader(open(path))]


def predict(coef, x):
    """x: dict factor -> coded value (arrays allowed)."""
    y = 0.0
    for term, b, _ in coef:
        if term == "intercept":
            y = y + b
        elif term == "curvature":  # 1 at the centre run, 0 elsewhere
            y = y + b * np.all([np.asarray(v) == 0 for v in x.values()], axis=0)
        elif term.endswith("^2"):
            y = y + b * x[term[:-2]] ** 2
        elif "*" in term:
            a, c = term.split("*")
            y = y + b * x[a] * x[c]
        else:
            y = y + b * x[term]
    return y


def main(out):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2), dpi=110)
    # Pareto chart of the screening
    coef = coefficients(os.path.join(out, "screening", "peak_coefficients.csv"))
    stats = {r["quantity"]: float(r["value"]) for r in csv.DictReader(open(os.path.join(out, "screening", "peak_statistics.csv")))}
    eff = sorted([(abs(t), term) for term, _, t in coef if term not in ("intercept", "curvature")], reverse=True)
    ax = axes[0]
    ax.bar([e[1] for e in eff], [e[0] for e in eff], color="tab:blue")
    ax.axhline(stats["t_limit"], color="tab:red", lw=1, label=f"t limit (5 %) = {stats['t_limit']:.2f}")
    ax.set_ylabel("|t| of the effect on the peak force")
    ax.set_title("screening (Plackett-Burman): Pareto chart")
    ax.tick_params(axis="x", rotation=60)
    ax.legend(fontsize=8)
    # surfaces
    for ax, stage in zip(axes[1:], STAGES[1:]):
        coef = coefficients(os.path.join(out, stage, "peak_coefficients.csv"))
        runs = list(csv.DictReader(open(os.path.join(out, stage, "runs.csv"))))
        factors = [t for t, _, _ in coef if t != "intercept" and "*" not in t and not t.endswith("^2")]
        a, b = factors[0], factors[1]
        lim = 1.41421 if stage == "central_composite" else 1.0
        g = np.linspace(-lim, lim, 81)
        A, B = np.meshgrid(g, g)
        x = {f: 0.0 for f in factors}
        x[a], x[b] = A, B
        cs = ax.contourf(A, B, predict(coef, x), levels=20, cmap="viridis")
        fig.colorbar(cs, ax=ax, label="fitted peak force (N)")
        ax.scatter([float(r[a]) for r in runs], [float(r[b]) for r in runs], c="w", edgecolors="k", s=20, label="runs")
        ax.set_xlabel(f"{a} (coded)")
        ax.set_ylabel(f"{b} (coded)")
        rest = [f for f in factors if f not in (a, b)]
        ax.set_title(f"{stage}: peak surface" + (f" ({', '.join(rest)} = 0)" if rest else ""))
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "pareto_and_surfaces.png"))
    plt.close(fig)
    # predicted vs simulated
    fig, ax = plt.subplots(figsize=(5.5, 5), dpi=110)
    lo, hi = 1e300, 0
    for stage in STAGES:
        coef = coefficients(os.path.join(out, stage, "peak_coefficients.csv"))
        factors = [t for t, _, _ in coef if t not in ("intercept", "curvature") and "*" not in t and not t.endswith("^2")]
        sim, pred = [], []
        for r in csv.DictReader(open(os.path.join(out, stage, "runs.csv"))):
            if not r["peak_N"]:
                continue
            sim.append(float(r["peak_N"]))
            pred.append(predict(coef, {f: float(r[f]) for f in factors}))
        ax.scatter(sim, pred, s=18, label=stage)
        lo, hi = min(lo, min(sim), min(pred)), max(hi, max(sim), max(pred))
    ax.plot([lo, hi], [lo, hi], "k--", lw=0.8)
    ax.set_xlabel("simulated peak force (N)")
    ax.set_ylabel("predicted by the stage's surface (N)")
    ax.set_title("predicted vs simulated")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "predicted_vs_simulated.png"))
    print("wrote", os.path.join(out, "pareto_and_surfaces.png"), "and predicted_vs_simulated.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_calibration.py OUT_DIR (the folder of stemcut calibrate)")
    main(sys.argv[1])
