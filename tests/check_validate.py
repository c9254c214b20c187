#!/usr/bin/python3
"""Reads back what `stemcut validate --per-specimen` wrote, with the documented names
(docs/validation.md): four tests, ten specimens each for three of them, a PNG per test."""
import csv
import os
import sys

out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "validation.csv"))))
tests = [r["test"] for r in rows]
assert tests == ["three_point_bending", "radial_compression", "axial_tension", "shear_fracture"], tests
for r in rows:
    assert float(r["simulated_N"]) > 0, r
    assert os.path.exists(os.path.join(out, r["run_dir"], "run.h5")), r
    png = os.path.join(out, r["run_dir"].split("/")[0] + ".png")
    assert os.path.getsize(png) > 1000, png
sp = list(csv.DictReader(open(os.path.join(out, "specimens.csv"))))
for t in tests[1:]:
    mine = [s for s in sp if s["test"] == t]
    assert len(mine) == 10, (t, len(mine))
    assert len({s["diameter_mm"] for s in mine}) > 5, "each specimen keeps its own diameter"
dist = list(csv.DictReader(open(os.path.join(out, "distribution.csv"))))
assert [d["test"] for d in dist] == tests[1:], dist
# table7's own statistics (sample sd) come through unchanged
shear = [d for d in dist if d["test"] == "shear_fracture"][0]
assert abs(float(shear["physical_mean_N"]) - 322.315) < 1e-6, shear
assert abs(float(shear["r_physical_diameter2"]) - 0.72) < 0.01, shear["r_physical_diameter2"]
md = open(os.path.join(out, "validation.md")).read()
assert "| shear_fracture |" in md and "Specimen by specimen" in md
print("validate outputs OK:", ", ".join(f"{r['test']} {float(r['simulated_N']):.1f} N" for r in rows))
