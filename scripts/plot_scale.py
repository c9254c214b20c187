#!/usr/bin/env python3
"""Log-log plot of `stemcut bench --scale --out CSV`: ns per particle-step and bytes per sphere
against the number of spheres, one line per thread count.

Usage: plot_scale.py SCALE.csv OUT.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    rows = list(csv.DictReader(open(sys.argv[1], newline="", encoding="utf-8-sig")))
    if not rows:
        sys.exit(f"plot_scale.py: {sys.argv[1]}: no rows")
    fig, (ax, am) = plt.subplots(1, 2, figsize=(10, 4))
    for t in sorted({int(r["threads"]) for r in rows}):
        sel = [r for r in rows if int(r["threads"]) == t]
        n = [int(r["particles"]) for r in sel]
        ax.loglog(n, [float(r["ns_per_particle_step"]) for r in sel], "o-", label=f"{t} thread{'s' if t > 1 else ''}")
        am.semilogx(n, [float(r["bytes_per_sphere"]) for r in sel], "o-", label=f"{t} thread{'s' if t > 1 else ''}")
    ax.set_xlabel("spheres")
    ax.set_ylabel("ns per particle-step")
    ax.set_title("cost per sphere and step (flat = linear cost)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    am.set_xlabel("spheres")
    am.set_ylabel("anonymous resident bytes per sphere")
    am.axhline(2048, color="grey", ls="--", lw=1, label="2 kB")
    am.set_title("memory per sphere")
    am.grid(True, which="both", alpha=0.3)
    am.legend()
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)
    print(f"wrote {sys.argv[2]}")


if __name__ == "__main__":
    main()
