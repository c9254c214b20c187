#!/bin/sh
# The reduced cut with the main job's stem (the tough-fibre joint wood set, since 2026-12-22; the
# joint wood set before) and a refined band at the blade (issue 14): the stem is
# severed at the blade, not at the jaws. At least 90 % of the broken bonds lie within 1 mm of the
# blade's faces (scripts/cut_breaks.py), none nearer the jaws than 1 mm above them (the jaws end at
# x = -15 mm), and the free end separates. What it does not show: that 90 % would hold unbounded.
# This band's unbreakable join zone ends 0.9 mm below the blade's stubble face and stops the
# damage there (100 % at the blade, either set); a band reaching to 0.2 mm above the jaws gives 87 %, its
# breaks down to x = -13.97 mm (the joint wood set; docs/machine.md, "The refined band at the blade"). With the
# blade's face 3 mm above the jaws no band here can leave the damage unbounded.
set -eu
exe="$1"; out="$2"
rm -rf "$out" && mkdir -p "$out"
"$exe" run scenarios/tests/reduced/cutting.toml --out "$out" --threads 1 \
  --parameters scenarios/parameters/joint_wood_tough.toml --set 'stem.band_width="5 mm"' --set stem.band_rings=5 \
  > "$out/run.log_stdout"
fail() { echo "$1"; cat "$out/run.log_stdout"; exit 1; }
grep -q 'full separation at' "$out/run.log_stdout" || fail "the free end did not separate"
row=$(/usr/bin/python3 scripts/cut_breaks.py "band=$out" | tail -1)
echo "$row"
pct=$(echo "$row" | awk -F'|' '{ split($6, a, "("); sub(/ %\)/, "", a[2]); print a[2] + 0 }')
nearest=$(echo "$row" | awk -F'|' '{ print $7 + 0 }')
echo "at the blade: $pct %, the break nearest the jaws at x = $nearest mm"
awk -v p="$pct" 'BEGIN { exit !(p >= 90) }' || fail "only $pct % of the breaks within 1 mm of the blade (90 % asked)"
awk -v x="$nearest" 'BEGIN { exit !(x > -14) }' || fail "a break at x = $nearest mm, within 1 mm of the jaws (x = -15 mm)"
