#!/bin/sh
# stemcut sweep on the reduced bending test: every run, the table, the crossing of the target.
set -eu
exe="$1"; out="$2"
rm -rf "$out"
"$exe" sweep scenarios/tests/reduced/sweep.toml --out "$out"
grep -q '^| sigma_max | 5e+07 .. 2e+08 | .* | 1.[0-9][0-9], .* | 1.[0-9]*e+08 |' "$out/report.md" || { echo "report.md: no sigma_max row with its crossing"; exit 1; }
[ -s "$out/sweep.png" ] || { echo "sweep.png missing"; exit 1; }
[ "$(grep -c fractured "$out/sweep.csv")" -eq 6 ] || { echo "sweep.csv: expected 6 fractured runs"; exit 1; }
