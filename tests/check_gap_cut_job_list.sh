#!/bin/sh
# The cutting bench's runs of a gap diagnosis as a job list and on resume: the first invocation
# writes the validations and the cuts to the list and no map; the list runs as written; the second
# collects them into the map. Then one cut is taken away half-done (its summary.csv gone): the
# third invocation runs that cut again and finds every other run in the cache.
set -eu
exe="$1"; out="$2"
rm -rf "$out" && mkdir -p "$out"
gap() { "$exe" gap scenarios/tests/gap_cutting_reduced.toml --measured scenarios/measured/cao2024 --out "$out" --cache "$out/cache" "$@"; }
gap --job-list "$out/jobs.txt"
[ ! -e "$out/gap_map.csv" ] || { echo "a map was written before the jobs ran"; exit 1; }
n=$(grep -c "'run' '[^']*cutting.toml'" "$out/jobs.txt")
[ "$n" -ge 2 ] || { echo "expected the cuts in the job list, found $n"; exit 1; }
sh "$out/jobs.txt" > /dev/null 2>&1
gap --job-list "$out/jobs.txt"
[ -e "$out/gap_map.csv" ] || { echo "no map after the jobs ran"; exit 1; }
base=$(sed -n 's/.*simulated in \([^ ]*\)\. .*/\1/p' "$out/gap_map.md" | head -1)
rm "$base/cutting/summary.csv"
echo "--- resumed, the base's cut taken away"
gap
