#!/bin/sh
# The cutting clamp's grip on the reduced cut (a run of 0.05 mm of travel each): the default
# holds the whole stubble end rigidly; grip = surface holds the outer ring on compliant springs;
# a top clamp holds the free end's last 10 mm as well.
set -eu
exe="$1"; out="$2"; mode="$3"  # grip | top
short() { name="$1"; shift; "$exe" run scenarios/tests/reduced/cutting.toml --out "$out/$name" --threads 1 --set 'cutting.max_travel="0.05 mm"' "$@"; }
expect() { grep -q "$1" || { echo "expected: $1"; exit 1; }; }
if [ "$mode" = grip ]; then
short grip_all | expect 'the clamp holds 170 spheres (all of the stubble end, rigid)'
short grip_surface --set cutting.clamp_grip=surface --set cutting.clamp_stiffness_N_per_m=1e6 \
  | expect 'the clamp holds 100 spheres (the outer ring only, compliant, 1e+06 N/m per sphere of the stem.s 0.5 mm radius, a smaller one.s by its held volume)'
else
short top_clamp --set 'cutting.top_clamp_length="10 mm"' \
  | expect 'the clamp holds 340 spheres (all of the stubble end and of the free end.s last 10 mm, rigid)'
fi
