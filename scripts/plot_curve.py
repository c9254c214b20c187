#!/usr/bin/env python3
"""Plot the force-displacement curve of a stemcut run (reads RUN_DIR/run.h5) to RUN_DIR/curve.png,
with the physical peak as a band (mean +- sd) when given.
Usage: python3 scripts/plot_curve.py RUN_DIR [--peak 115.67 --sd 0]"""
import argparse, os
import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("run_dir")
ap.add_argument("--peak", type=float, default=None, help="physical mean peak force, N")
ap.add_argument("--sd", type=float, default=0.0, help="its standard deviation, N")
a = ap.parse_args()
f = h5py.File(os.path.join(a.run_dir, "run.h5"), "r")
txt = lambda v: v.decode() if isinstance(v, bytes) else str(v)
cols = txt(f["curve"].attrs["columns"]).split(",")
c = f["curve"][:]
d_mm, force = c[:, cols.index("displacement")] * 1e3, c[:, cols.index("force")]
reaction = c[:, cols.index("reaction_force")]
breaks = f["bond_breaks"][:]
fig, ax = plt.subplots(figsize=(7, 4.5))
ax.plot(d_mm, force, label="crosshead fixture (load cell)", lw=1.5)
ax.plot(d_mm, reaction, label="other fixtures - weight", lw=0.8, alpha=0.7)
if a.peak is not None:
    ax.axhspan(a.peak - a.sd, a.peak + a.sd, color="tab:red", alpha=0.15, lw=0)
    ax.axhline(a.peak, color="tab:red", lw=1, label=f"physical peak {a.peak:g} N")
if len(breaks):
    t0 = breaks["time"][0]
    ax.axvline(d_mm[min(range(len(c)), key=lambda k: abs(c[k, 0] - t0))], color="gray", ls=":", lw=1,
               label=f"first bond break ({len(breaks)} in all)")
ax.set_xlabel("crosshead displacement (mm)")
ax.set_ylabel("force (N)")
ax.set_title(f"{txt(f.attrs.get('test', 'run'))}: peak {force.max():.1f} N, status {txt(f.attrs['status'])}")
ax.grid(alpha=0.3)
ax.legend(loc="upper left", fontsize=8)
fig.tight_layout()
out = os.path.join(a.run_dir, "curve.png")
fig.savefig(out, dpi=120)
print(out)
