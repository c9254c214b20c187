#!/bin/sh
# scenarios/single_shear/shear.toml is scenarios/shear.toml but for its header, the fixture's planes
# and the speed single shear is quasi-static at (docs/stem.md, "Shear fracture"): it must not drift
# from the double shear's stem, bonds, contacts or rig. Prints the difference and fails if any.
set -e
strip() { grep -v -e '^#' -e '^shear_planes = ' -e '^speed = ' "$1"; }
a=$(mktemp) b=$(mktemp)
strip scenarios/shear.toml > "$a"
strip scenarios/single_shear/shear.toml > "$b"
grep -q '^shear_planes = 1 ' scenarios/single_shear/shear.toml || { echo "single_shear/shear.toml: no 'shear_planes = 1'"; exit 1; }
if diff -u "$a" "$b"; then echo "single_shear/shear.toml: the double shear's but for planes and speed"; rm -f "$a" "$b"; else rm -f "$a" "$b"; exit 1; fi
