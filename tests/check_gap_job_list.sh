#!/bin/sh
# stemcut gap --job-list: the first invocation writes the job list and no map; the list runs as
# written; the second invocation collects the runs into the map.
set -eu
exe="$1"; out="$2"
rm -rf "$out" && mkdir -p "$out"
gap() { "$exe" gap scenarios/tests/gap_map_reduced.toml --measured scenarios/measured/cao2024 --out "$out" --cache "$out/cache" --job-list "$out/jobs.txt"; }
gap
[ ! -e "$out/gap_map.csv" ] || { echo "a map was written before the jobs ran"; exit 1; }
sh "$out/jobs.txt" > /dev/null 2>&1
gap
