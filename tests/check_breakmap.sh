#!/bin/sh
# stemcut breakmap on the reduced cut's run.h5 draws every map.
set -eu
exe="$1"; run="$2"
"$exe" breakmap "$run/run.h5" --out "$run/maps"
for p in breakmap_stubble breakmap_free breakmap_axial heightmap_stubble heightmap_free; do
  [ -s "$run/maps/$p.png" ] || { echo "$p.png missing"; exit 1; }
done
