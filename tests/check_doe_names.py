#!/usr/bin/env python3
"""stemcut doe fit's anova.csv and coefficients.csv name their rows as Design-Expert's table 5 does."""
import csv
import sys

d = sys.argv[1]
a = [r["source"] for r in csv.DictReader(open(d + "/anova.csv"))]
c = [r["term"] for r in csv.DictReader(open(d + "/coefficients.csv"))]
assert a[:2] == ["model", "kn"] and "kn*ks" in a and "kn^2" in a and a[-3:] == ["lack_of_fit", "pure_error", "total"], a
assert c[0] == "intercept" and "ks*Rb" in c, c
print("anova.csv", a)
