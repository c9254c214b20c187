#!/bin/sh
# Coasting in a coupled cut (docs/engine.md, "Coasting"): the reduced cut started 1 mm from the
# stem coasts part of its approach and cuts as the same run stepped throughout does: the peak,
# the broken bonds and the travel at separation within 0.1 %.
set -eu
exe="$1"; out="$2"
rm -rf "$out" && mkdir -p "$out"
for c in true false; do
  "$exe" run scenarios/tests/reduced/cutting.toml --out "$out/coast_$c" --threads 1 \
    --set 'cutting.approach_gap="1 mm"' --set solver.coast=$c > "$out/coast_$c.log"
done
value() { awk -F, -v k="$1" '$1 == k { print $2 }' "$out/coast_$2/summary.csv"; }
fail() { echo "$1"; exit 1; }
coasted=$(value dem_steps_coasted true)
[ "$(value dem_steps_coasted false)" = 0 ] || fail "solver.coast = false coasted"
awk -v c="$coasted" -v n="$(value dem_steps true)" 'BEGIN { exit !(c > 0.1 * n) }' || fail "coasted $coasted steps: expected over a tenth of them"
for k in peak_force broken_bonds travel_at_separation; do
  a=$(value $k true); b=$(value $k false)
  awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-3 * (b < 0 ? -b : b)) }' ||
    fail "$k: $a coasted against $b stepped (more than 0.1 % apart)"
  echo "$k: $a coasted, $b stepped"
done
echo "coasted $coasted of $(value dem_steps true) DEM steps"
