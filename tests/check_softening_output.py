#!/usr/bin/python3
"""A run with softening bonds writes each bond's damage per snapshot (docs/output.md): 0 to 1,
1 on the broken bonds, some bonds part-damaged by the end, and the XDMF shows it.
Usage: check_softening_output.py RUN_DIR"""
import sys

import h5py
import numpy as np

out = sys.argv[1]
with h5py.File(f"{out}/run.h5", "r") as f:
    snaps = sorted(f["snapshots"].keys())
    last = f["snapshots"][snaps[-1]]
    d = last["bond_damage"][:]
    broken = last["bond_broken"][:]
    assert d.shape == broken.shape, (d.shape, broken.shape)
    assert np.all((d >= 0) & (d <= 1)), (d.min(), d.max())
    assert np.all(d[broken == 1] == 1), "a broken bond must show damage 1"
    part = int(np.sum((d > 0) & (d < 1)))
    assert part > 0, "no bond is part-damaged at the end"
    first = f["snapshots"][snaps[0]]["bond_damage"][:]
    assert np.all(first == 0), "damage before loading"
xdmf = open(f"{out}/run.xdmf").read()
assert 'Name="damage"' in xdmf, "run.xdmf does not show the damage"
print(f"bond damage read back: {len(snaps)} snapshots, {int(broken.sum())} broken, {part} part-damaged at the end")
