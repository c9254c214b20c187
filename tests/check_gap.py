#!/usr/bin/python3
"""Reads a `stemcut gap` output folder as a user would, independently of the C++ code: the map
has a row for each (test, feature), every number that is there is consistent with the others
(relative error and z recomputed from measured, sd and simulated), and the PNG exists."""
import csv
import math
import os
import sys

out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "gap_map.csv"))))
features = ["toe", "initial_slope", "linear_slope", "peak", "displacement_at_peak", "drops", "residual",
            "energy_to_peak", "scatter_cv", "diameter_exponent"]
tests = sorted({r["test"] for r in rows})
assert tests == ["axial_tension", "radial_compression", "shear_fracture", "three_point_bending"], tests
assert len(rows) == len(tests) * len(features), len(rows)
checked = 0
for r in rows:
    m, sd, s = (float(r[k]) if r[k] else math.nan for k in ("measured", "measured_sd", "simulated"))
    if not math.isnan(m) and not math.isnan(s):
        assert abs(float(r["rel_error_pct"]) - 100 * (s - m) / abs(m)) < 1e-3 * max(1, abs(float(r["rel_error_pct"]))), r
        if not math.isnan(sd) and sd > 0:
            assert abs(float(r["z"]) - (s - m) / sd) < 1e-3 * max(1, abs(float(r["z"]))), r
            checked += 1
    else:
        assert r["note"], f"a missing value needs its reason: {r}"
peak = {r["test"]: r for r in rows if r["feature"] == "peak"}
assert abs(float(peak["radial_compression"]["measured"]) - 1278.27) < 0.01  # table7's mean
assert int(peak["shear_fracture"]["n"]) == 10
assert checked >= 6, checked  # peaks of three tests, their exponents, tension's displacement
assert os.path.getsize(os.path.join(out, "gap_map.png")) > 10000
print(f"gap map: {len(rows)} rows, {checked} with z recomputed, PNG present")
