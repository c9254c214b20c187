#!/usr/bin/env python3
"""Bond-break maps and face height maps of a cutting run (docs/section_quality.md).
Usage: plot_breakmap.py RUN.h5 [OUT_DIR]   (OUT_DIR: default, the file's folder)
Writes breakmap_stubble.png and breakmap_free.png (broken bonds of each face projected on the
cut plane, coloured by break time), breakmap_axial.png (all breaks along the stem's axis, marked
fibre break / oblique / split by the bond's angle to the grain), and
heightmap_stubble.png, heightmap_free.png (each face's height from the cut plane).
Positions are the reference (initial) ones, as for the section metrics."""
import os, sys
import h5py
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

path = sys.argv[1]
out = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(path))
os.makedirs(out, exist_ok=True)
f = h5py.File(path, "r")
def attr(k):
    v = f.attrs[k]
    return v.decode() if isinstance(v, bytes) else v
if attr("test") != "cutting":
    sys.exit(f"{path}: not a cutting run (test = {attr('test')})")
x0 = f["particles/initial_position"][:]
pairs = f["bonds/particle_index"][:]
b = f["bond_breaks"][:]
cut, half = float(f.attrs["cut_plane_x"]), float(f.attrs["cutter_half_thickness"])
mid = 0.5 * (x0[pairs[b["bond"], 0]] + x0[pairs[b["bond"], 1]]) if len(b) else np.zeros((0, 3))
t_ms = b["time"] * 1e3
vmin, vmax = (t_ms.min(), t_ms.max()) if len(b) else (0, 1)
r_stem = np.hypot(x0[:, 1], x0[:, 2]).max() + f["particles/radius"][:].max()
ring = np.linspace(0, 2 * np.pi, 200)
names = {-1: "stubble", 1: "free"}
modes = {1: "tension", 2: "shear", 3: "bending", 4: "twist", 5: "axial push (crushed)"}
markers = {1: "o", 2: "s", 3: "^", 4: "D", 5: "v"}
written = []
for side, name in names.items():
    fig, ax = plt.subplots(figsize=(6, 5.4))
    ax.plot(r_stem * 1e3 * np.cos(ring), r_stem * 1e3 * np.sin(ring), "k-", lw=0.8)
    sel = (b["side"] == side) | (b["side"] == 0)
    sc = None
    for m, lab in modes.items():
        k = sel & (b["dominant"] == m)
        if k.any():
            sc = ax.scatter(mid[k, 1] * 1e3, mid[k, 2] * 1e3, c=t_ms[k], vmin=vmin, vmax=vmax, cmap="viridis",
                            marker=markers[m], s=40, edgecolors="k", linewidths=0.3, label=f"{lab} ({k.sum()})")
    if sc is not None:
        fig.colorbar(sc, ax=ax, label="break time (ms)")
        ax.legend(loc="upper right", fontsize=8, title="dominant term")
    ax.set_aspect("equal")
    ax.set_xlabel("y, along the feed (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title(f"{name} face: {sel.sum()} broken bonds on the cut plane\n(within the blade's thickness counted on both faces)")
    p = os.path.join(out, f"breakmap_{name}.png")
    fig.tight_layout()
    fig.savefig(p, dpi=110)
    plt.close(fig)
    written.append(p)
fig, ax = plt.subplots(figsize=(9, 4))
ax.axvspan((cut - half) * 1e3, (cut + half) * 1e3, color="0.85", label="the blade")
# The bond's family by its angle to the grain (stem/grain.cpp, grain_family): a bond along the
# grain that breaks is a fibre broken; one across it joins two fibres side by side, so its break
# is a split along the grain.
families = [("fibre break (along the grain, < 15 deg)", "o", lambda d: d < 15),
            ("oblique (15 to 75 deg)", "^", lambda d: (d >= 15) & (d <= 75)),
            ("split (across the grain, > 75 deg)", "s", lambda d: d > 75)]
if len(b):
    deg = np.degrees(b["grain_angle"]) if "grain_angle" in b.dtype.names else None
    sc = None
    for lab, mk, pick in families if deg is not None else [("broken bond", "o", None)]:
        k = pick(deg) if pick is not None else np.ones(len(b), bool)
        if k.any():
            sc = ax.scatter(mid[k, 0] * 1e3, mid[k, 1] * 1e3, c=t_ms[k], vmin=vmin, vmax=vmax, cmap="viridis", marker=mk,
                            s=30, edgecolors="k", linewidths=0.3, label=f"{lab}: {k.sum()}")
    fig.colorbar(sc, ax=ax, label="break time (ms)")
ax.set_xlabel("x, along the stem (mm): stubble to the left")
ax.set_ylabel("y (mm)")
ax.set_xlim(x0[:, 0].min() * 1e3, x0[:, 0].max() * 1e3)
ax.set_title(f"{len(b)} broken bonds along the stem's axis")
ax.legend(loc="upper right", fontsize=8)
p = os.path.join(out, "breakmap_axial.png")
fig.tight_layout()
fig.savefig(p, dpi=110)
plt.close(fig)
written.append(p)
if "section" in f:
    for side, name in names.items():
        g = f["section"][name]
        fig, ax = plt.subplots(figsize=(6, 5.4))
        u, v, h = g["u"][:], g["v"][:], g["height"][:]
        if len(h):
            sc = ax.scatter(u * 1e3, v * 1e3, c=h * 1e3, cmap="coolwarm", marker="s", s=120)
            fig.colorbar(sc, ax=ax, label="height from the cut plane (mm)")
        ax.set_aspect("equal")
        ax.set_xlabel("u (mm)")
        ax.set_ylabel("v (mm)")
        ax.set_title(f"{name} face: Rq {g.attrs['rq'] * 1e3:.3f} mm, peak-to-valley {g.attrs['peak_to_valley'] * 1e3:.3f} mm,\n"
                     f"torn {100 * g.attrs['torn_fraction']:.0f} %, damage depth mean {g.attrs['damage_mean'] * 1e3:.2f} mm")
        p = os.path.join(out, f"heightmap_{name}.png")
        fig.tight_layout()
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)
print("wrote " + ", ".join(written))
