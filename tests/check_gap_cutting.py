#!/usr/bin/python3
"""Reads a `stemcut gap` output folder whose gap file names a cutting scenario
(scenarios/tests/gap_cutting_reduced.toml), independently of the C++ code: the cut is a fifth
test of the map, its simulated peak is the base cut's own sensor peak (the cut's summary.csv in
the cache), set against the study's 271.64 N; its curve starts at first contact; the diagnosis
answered."""
import csv
import math
import os
import re
import sys

out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "gap_map.csv"))))
tests = sorted({r["test"] for r in rows})
assert tests == ["axial_tension", "cutting", "radial_compression", "shear_fracture", "three_point_bending"], tests
peak = {r["test"]: r for r in rows if r["feature"] == "peak"}["cutting"]
assert abs(float(peak["measured"]) - 271.64) < 1e-9, peak
md = open(os.path.join(out, "gap_map.md")).read()
base_dir = re.search(r"simulated in (\S+)\.", md).group(1)
summary = dict(r[:2] for r in csv.reader(open(os.path.join(base_dir, "cutting", "summary.csv"))) if len(r) >= 2)
assert summary["status"] == "complete", summary["status"]
sim_peak = float(summary["peak_force"])
assert abs(float(peak["simulated"]) - sim_peak) < 1e-6 * sim_peak, (peak["simulated"], sim_peak)
rel = 100 * (sim_peak - 271.64) / 271.64
assert abs(float(peak["rel_error_pct"]) - rel) < 1e-3 * abs(rel), (peak["rel_error_pct"], rel)
assert "left out: cutting" not in md
curve = [r for r in csv.DictReader(open(os.path.join(out, "effect_curves.csv"))) if r["test"] == "cutting" and r["curve"] == "base"]
assert len(curve) >= 3 and float(curve[0]["displacement_mm"]) == 0.0, curve[:2]
xs = [float(r["displacement_mm"]) for r in curve]
assert all(b >= a for a, b in zip(xs, xs[1:])), "the cut's travel goes back"
assert abs(max(float(r["force_N"]) for r in curve) - sim_peak) < 1e-3 * sim_peak  # the sensor's curve, whole
effects = list(csv.DictReader(open(os.path.join(out, "effects.csv"))))
assert effects[0]["rank"] == "answer" and effects[0]["effect"], effects[0]
print(f"gap with the cut: 5 tests; cutting peak {sim_peak:.2f} N against 271.64 N ({rel:+.1f} %); answer {effects[0]['effect']}")
