#!/usr/bin/python3
"""Reads a `stemcut gap` diagnosis folder as a user would, independently of the C++ code:
the gap map carries the simulator's own spread of each peak;
effects.csv has the documented columns, its first row is the answer, every effect of the file's
library is ranked once by falling evidence, no fit is worse than the base it starts from, the
answer names an effect that explains the gap (or none / unexplained / a tie of effects), and the
report, the curves and the plots are there."""
import csv
import math
import os
import sys

out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "effects.csv"))))
assert list(rows[0].keys()) == ["rank", "effect", "parameters", "interval", "misfit_before", "misfit_after",
                                "heldout_before", "heldout_after", "evidence", "verdict"], rows[0].keys()
answer, ranked = rows[0], [r for r in rows[1:] if r["rank"] not in ("pair",)]
assert answer["rank"] == "answer", answer
library = ["anisotropy", "phloem", "strength_scatter", "softening", "diameter", "fixture_compliance", "seating_toe", "sensor_lowpass", "rate"]
assert sorted(r["effect"] for r in ranked) == sorted(library), [r["effect"] for r in ranked]
assert [int(r["rank"]) for r in ranked] == list(range(1, len(library) + 1))
ev = [float(r["evidence"]) for r in ranked]
assert ev == sorted(ev, reverse=True), ev
for r in ranked:
    assert float(r["misfit_after"]) <= float(r["misfit_before"]) * (1 + 1e-9), r
    assert r["parameters"] and r["verdict"], r
names = answer["effect"].split("+")
assert answer["effect"] in ("none", "unexplained") or all(n in library for n in names), answer
if answer["effect"] not in ("none", "unexplained"):
    assert ranked[0]["effect"] in names and "explains the gap" in ranked[0]["verdict"], (answer, ranked[0])
md = open(os.path.join(out, "diagnosis.md")).read()
for section in ("## 1. Where the gap lies", "## 2. Which unmodelled effect", "## 3. How far it shrinks"):
    assert section in md, section
curves = list(csv.DictReader(open(os.path.join(out, "effect_curves.csv"))))
assert {r["test"] for r in curves if r["curve"] == "base"} == {"three_point_bending", "radial_compression", "axial_tension",
                                                                "shear_fracture"}
for png in ("gap_map.png", "effect_curves.png", "effects.png"):
    assert os.path.getsize(os.path.join(out, png)) > 10000, png
# the simulator's own spread (scenarios/tests/gap_reduced.toml: [spread] runs = 4): every test's
# peak has one, measured over runs that differ only in their strength scatter's seed
gap = list(csv.DictReader(open(os.path.join(out, "gap_map.csv"))))
peaks_sd = {r["test"]: float(r["simulated_sd"]) for r in gap if r["feature"] == "peak" and r["simulated_sd"]}
assert set(peaks_sd) == {"three_point_bending", "radial_compression", "axial_tension", "shear_fracture"}, peaks_sd
assert all(0 < sd for sd in peaks_sd.values()), peaks_sd
# effects_by_test.csv: each fit's misfit test by test adds up to its misfit in effects.csv
by_test = list(csv.DictReader(open(os.path.join(out, "effects_by_test.csv"))))
total = {r["effect"]: float(r["misfit_after"]) for r in ranked}
for effect, j in total.items():
    parts = [float(r["misfit_after"]) for r in by_test if r["effect"] == effect and r["rank"] != "pair"]
    assert len(parts) == 4, (effect, parts)
    assert abs(sum(parts) - j) <= 2e-3 * max(1.0, j), (effect, sum(parts), j)
print(f"diagnosis read back: answer {answer['effect']}, {len(ranked)} effects ranked, best {ranked[0]['effect']} "
      f"(evidence {ranked[0]['evidence']})")
