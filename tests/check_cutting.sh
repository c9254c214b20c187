#!/bin/sh
# A coupled cutting run end to end on the reduced scenario (a thin stem, fast feed): it
# completes, cuts (bonds break), writes its tables, separates the free end and leaves no sphere
# inside the cutter.
set -eu
exe="$1"; out="$2"
rm -rf "$out" && mkdir -p "$out"
"$exe" run scenarios/tests/reduced/cutting.toml --out "$out" --threads 1 > "$out/run.log_stdout"
fail() { echo "$1"; cat "$out/run.log_stdout"; exit 1; }
grep -q '^status,complete' "$out/summary.csv" || fail "summary.csv: status is not complete"
awk -F, '/^broken_bonds/ { exit !($2 > 0) }' "$out/summary.csv" || fail "summary.csv: no bond broke"
[ "$(wc -l < "$out/curve.csv")" -gt 10 ] || fail "curve.csv: fewer than 10 rows"
grep -q 'full separation at' "$out/run.log_stdout" || fail "the free end did not separate"
grep -q 'inside the cutter at the end: 0' "$out/run.log_stdout" || fail "spheres left inside the cutter"
