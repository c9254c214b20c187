#!/bin/sh
# stemcut compare with three repeats of each case (their own draws of the strength scatter): 12
# runs, distinct seeds, the table as mean +- sd (3), and every finding given a verdict.
set -eu
exe=$1; out=$2
rm -rf "$out"
"$exe" compare scenarios/tests/reduced/compare_repeats.toml --out "$out" > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
test "$(awk -F, 'NR > 1 && $4 == "complete"' "$out/compare.csv" | wc -l)" -eq 12 || { cat "$out/compare.csv"; exit 1; }
test "$(awk -F, 'NR > 1 {print $NF}' "$out/compare.csv" | sort -u | tr '\n' ' ')" = "1 2 3 " || { cat "$out/compare.csv"; exit 1; }
grep -q "repeats of each case (bond.scatter_seed 1 to 3)" "$out/compare.md"
grep -q -- "--parameters .*joint_wood_scatter.toml" "$out/01_flat_to_stubble/case.txt"
grep -q "| peak cutting force, sensor (N) | [0-9.e+-]* +- [0-9.e+-]* (3) |" "$out/compare.md"
# the seeds give different stems: the three flat runs' peaks are not all equal
test "$(awk -F, 'NR > 1 && $2 == "edge" && $1 ~ /flat/ {print $5}' "$out/compare.csv" | sort -u | wc -l)" -gt 1 || { cat "$out/compare.csv"; exit 1; }
for f in "The flat side leaves a smoother stubble" "A smaller radial angle gives less damage" "Two sharp drops"; do
  grep "$f" "$out/compare.md" | grep -E -q '\*\*(confirmed|refuted|inconclusive|not testable here)\*\*' || { grep "$f" "$out/compare.md"; exit 1; }
done
echo "compare with repeats ok: 12 runs, 3 seeds, mean +- sd, verdicts"
