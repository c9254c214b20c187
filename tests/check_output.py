#!/usr/bin/env python3
"""Independent reader of a stemcut run file (h5py), checking the documented layout
(docs/output.md). Usage: check_output.py RUN_DIR"""
import sys, os
import h5py
import numpy as np

d = sys.argv[1]
f = h5py.File(os.path.join(d, "run.h5"), "r")
def attr(obj, k):
    v = obj.attrs[k]
    return v.decode() if isinstance(v, bytes) else str(v)
assert attr(f, "status") == "complete", attr(f, "status")
curve = f["curve"][:]
cols = attr(f["curve"], "columns").split(",")
cutting = attr(f, "test") == "cutting"
if cutting:
    assert cols[:3] == ["time", "travel", "sensor_force"], cols
    assert attr(f["curve"], "units").split(",")[:3] == ["s", "m", "N"]
else:
    assert cols[:3] == ["time", "displacement", "force"], cols
assert curve.shape[1] == len(cols) and curve.shape[0] > 10
assert np.all(np.diff(curve[:, 0]) > 0), "time must increase"
b = f["bond_breaks"][:]
for k in ("step", "time", "bond", "id_i", "id_j", "x", "y", "z", "mode", "sigma", "tau", "dominant",
          "tension_term", "bending_term", "shear_term", "twist_term", "side", "grain_angle"):
    assert k in b.dtype.names, k
# the grain angle of every bond, and the break rows carry their bond's
ga = f["bonds/grain_angle"][:]
assert ga.shape[0] == f["bonds/particle_ids"].shape[0]
assert np.all((ga >= 0) & (ga <= np.pi / 2 + 1e-12))
if len(b):
    assert np.allclose(b["grain_angle"], ga[b["bond"]])
n0 = f["bonds/particle_ids"].shape[0]
intact_end = int(curve[-1, cols.index("intact_bonds")])
snaps = sorted(f["snapshots"].keys())
last = f["snapshots"][snaps[-1]]
assert last["intact_bonds"].shape[0] == n0 - len(b), (last["intact_bonds"].shape, n0, len(b))
assert intact_end == n0 - len(b), (intact_end, n0, len(b))
# each break once, positions inside the stem's bounding box
assert len(set(b["bond"])) == len(b), "a bond broke twice"
x0 = f["particles/initial_position"][:]
lo, hi = x0.min(axis=0) - 1e-3, x0.max(axis=0) + 1e-3
assert np.all((b["x"] >= lo[0]) & (b["x"] <= hi[0])), "break outside the stem"
assert set(np.unique(b["mode"])) <= {1, 2}  # (3, crushing, only with bond.compressive_strength_ratio)
assert set(np.unique(b["dominant"])) <= {1, 2, 3, 4}
# the terms add up to the stresses, and the dominant one is the largest fraction of its strength
assert np.allclose(b["tension_term"] + b["bending_term"], b["sigma"], rtol=1e-9, atol=1e-3)
assert np.allclose(b["shear_term"] + b["twist_term"], b["tau"], rtol=1e-9, atol=1e-3)
# every snapshot's bond states agree with the break table up to its time, break times included
smax, tmax = f["bonds/normal_strength"][:], f["bonds/shear_strength"][:]
for sn in snaps:
    g = f["snapshots"][sn]
    upto = b[b["time"] <= g.attrs["time"] + 1e-15]
    broken = g["bond_broken"][:]
    assert broken.sum() == len(upto), (sn, broken.sum(), len(upto))
    assert np.all(broken[upto["bond"]] == 1)
    bt = g["bond_break_time"][:]
    assert np.allclose(bt[upto["bond"]], upto["time"], rtol=1e-6) and np.all(bt[broken == 0] == -1)
if len(b):
    k = b["bond"]
    frac = np.c_[b["tension_term"] / smax[k], b["shear_term"] / tmax[k], b["bending_term"] / smax[k], b["twist_term"] / tmax[k]]
    assert np.all(np.argmax(frac, axis=1) + 1 == b["dominant"])
assert f["particles/radius"].attrs["unit"] in (b"m", "m")
# The XDMF file: well-formed XML, two temporal collections, and every HDF5 reference points at
# an existing dataset whose shape is the one declared.
import xml.etree.ElementTree as ET
root = ET.parse(os.path.join(d, "run.xdmf")).getroot()
grids = root.find("Domain").findall("Grid")
names = [g.get("Name") for g in grids]
assert names[:3] == ["particles", "bonds", "all_bonds"], names
# then one collection per mesh wall (the part of it near the particles) and per machine part
walls = set(f["snapshots"][snaps[0]]["walls"].keys()) if "walls" in f["snapshots"][snaps[0]] else set()
parts = set(f["parts"].keys()) if "parts" in f else set()
assert set(names[3:]) <= walls | parts, (names, walls, parts)
if cutting:
    assert "cutter" in names, names
    expect_parts = os.environ.get("EXPECT_PARTS")
    if expect_parts:
        assert set(expect_parts.split(",")) <= set(names), (expect_parts, names)
for g in grids:
    steps = g.findall("Grid")
    assert len(steps) == len(snaps) if g.get("Name") in ("particles", "bonds", "all_bonds") else len(steps) <= len(snaps), (len(steps), len(snaps))
    times = [float(s.find("Time").get("Value")) for s in steps]
    assert times == sorted(times)
n_refs = 0
for item in root.iter("DataItem"):
    if item.get("Format") != "HDF":
        continue
    fname, path = item.text.strip().split(":", 1)
    assert fname == "run.h5", fname
    dims = tuple(int(v) for v in item.get("Dimensions").split())
    shape = f[path].shape
    assert shape == dims or (dims[1:] == (1,) and shape == dims[:1]) or (shape == (0,) and dims in ((0,), (0, 2))) or (len(shape) == 2 and shape[0] == 0 and dims[0] == 0), (path, shape, dims)
    n_refs += 1
assert n_refs > 4 * len(snaps)
csv = open(os.path.join(d, "curve.csv")).read().splitlines()
assert csv[0].startswith("# stemcut") and "complete" in csv[0] and len(csv) == curve.shape[0] + 2
if cutting:
    # the stem is cut at the blade: most breaks within a particle diameter (1 mm) of its faces
    near = np.abs(b["x"] - f.attrs["cut_plane_x"]) <= f.attrs["cutter_half_thickness"] + 1e-3
    assert len(b) > 0 and near.mean() >= 0.8, f"only {near.sum()} of {len(b)} breaks at the blade"
    # the run's own count of them (summary.csv) is the one this file's break table gives
    rows = [r.split(",") for r in open(os.path.join(d, "summary.csv")).read().splitlines()]
    summary = {r[0]: r[1] for r in rows[1:]}
    assert int(summary["breaks_at_blade"]) == near.sum(), (summary["breaks_at_blade"], near.sum())
    assert abs(float(summary["breaks_at_blade_fraction"]) - near.mean()) < 1e-5, (summary["breaks_at_blade_fraction"], near.mean())
    h = f.attrs["cutter_half_thickness"]
    # the depth below the edge's tip that holds 90 % of the breaks, from the table and the tip's
    # height along the normal toward the free end (+x, the blade untilted); a single bevel's tip is
    # its land (0.05 mm here) on the flat face: below the mid-plane with the flat face to the
    # stubble, above it with the bevel
    tip = f.attrs["edge_tip_height"]
    face = f.attrs["cutter_face_to_stubble"]
    face = face.decode() if isinstance(face, bytes) else face
    assert abs(tip - (-h if face == "flat" else h)) <= 0.03e-3, (face, tip, h)
    depth = tip - (b["x"] - f.attrs["cut_plane_x"])
    p90 = float(summary["break_depth_below_tip_p90"])
    assert abs(p90 - np.percentile(depth, 90)) <= 1e-5 * abs(p90), (p90, np.percentile(depth, 90))  # summary.csv's 6 digits
    assert 0 < p90 < 0.01, p90
    # the side of the cut plane: stubble (-1) below the blade, free end (+1) above, 0 within it
    rel = b["x"] - f.attrs["cut_plane_x"]
    h = f.attrs["cutter_half_thickness"]
    expect = np.where(rel > h, 1, np.where(rel < -h, -1, 0))
    assert np.all(b["side"] == expect), "side of the cut plane"
    # the cutter's part near the stem is there at the first snapshot, and the moving parts move
    assert f["snapshots"][snaps[0]]["walls/cutter/window_triangles"].shape[0] > 0
    for p in parts:
        if attr(f["parts"][p], "moves") == "yes":
            v0, v1 = f["snapshots"][snaps[0]]["parts"][p]["vertices"][:], f["snapshots"][snaps[-1]]["parts"][p]["vertices"][:]
            assert np.abs(v1 - v0).max() > 1e-4, p + " did not move"
print(f"layout ok: {curve.shape[0]} curve rows, {len(b)} breaks, {n0} bonds, {len(snaps)} snapshots, {n_refs} XDMF references checked")
