#!/usr/bin/env python3
"""Log-log plot of `stemcut bench --scale --out CSV`: ns per particle-step and bytes per sphere
against the number of spheres, one line per thread count (and per `--bond-prefetch`,
`--bond-stores` and `--large-pages` setting where the CSV has several; CSVs from before the
`bond_prefetch` column read as 0, from before `bond_stores` as "cached", from before `large_pages`
as "off").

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
    def setting(r):
        return int(r.get("bond_prefetch") or 0), r.get("bond_stores") or "cached", r.get("large_pages") or "off"

    settings = sorted({setting(r) for r in rows})
    prefetches = {d for d, _, _ in settings}
    stores = {m for _, m, _ in settings}
    pages = {g for _, _, g in settings}
    for t in sorted({int(r["threads"]) for r in rows}):
        for d, m, g in settings:
            sel = [r for r in rows if int(r["threads"]) == t and setting(r) == (d, m, g)]
            if not sel:
                continue
            n = [int(r["particles"]) for r in sel]
            label = f"{t} thread{'s' if t > 1 else ''}"
            if len(prefetches) > 1:
                label += f", prefetch {d}"
            if len(stores) > 1:
                label += f", {m} outputs"
            if len(pages) > 1:
                label += f", large pages {g}"
            ax.loglog(n, [float(r["ns_per_particle_step"]) for r in sel], "o-", label=label)
            am.semilogx(n, [float(r["bytes_per_sphere"]) for r in sel], "o-", label=label)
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
