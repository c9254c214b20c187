#!/bin/sh
# stemcut compare on the reduced scenarios: the runs, the table, the findings and the plots;
# the radial sweep's 0 degrees shares the flat case's run (3 runs for 4 cases); rerun: nothing
# redone, but for a run whose stamp says another simulator made it; a job list: the commands
# written, nothing run.
set -eu
exe=$1; out=$2
rm -rf "$out" "$out.jobs"
"$exe" compare scenarios/tests/reduced/compare.toml --out "$out" > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
test "$(awk -F, 'NR > 1 && $4 == "complete"' "$out/compare.csv" | wc -l)" -eq 4 || { cat "$out/compare.csv"; exit 1; }
grep -q "Do the study's findings hold here" "$out/compare.md"
grep -q "The flat side leaves a smoother stubble than the bevel" "$out/compare.md"
# both edge runs were severed at the blade (85 % and 90 % of their breaks within 1 mm of its faces),
# so the finding is tested (one run a side: inconclusive), though the bevel's stubble face is 82 %
# torn: testability goes by where the stem broke, not by the face's roughness
grep -q "smoother stubble than the bevel: \*\*inconclusive\*\*" "$out/compare.md" || { grep "smoother" "$out/compare.md"; exit 1; }
grep -q "A smaller radial angle gives less damage" "$out/compare.md"
# the radial sweep's 0 degrees is the flat case's scenario: one run, shared, named as such
grep -q "The same scenario, run once: 03_radial_0deg is 01_flat_to_stubble" "$out/compare.md" || { cat "$out/compare.md"; exit 1; }
test "$(awk -F, 'NR > 1 && $1 == "03_radial_0deg" {print $(NF-1)}' "$out/compare.csv")" = "01_flat_to_stubble" || { cat "$out/compare.csv"; exit 1; }
test ! -e "$out/03_radial_0deg"
for p in force_overlay_edge.png force_overlay_radial.png metrics_vs_angle.png; do test -s "$out/$p" || { echo "no $p"; exit 1; }; done
"$exe" compare scenarios/tests/reduced/compare.toml --out "$out" > "$out.log2" 2>&1
test "$(grep -c 'already done (resumed)' "$out.log2")" -eq 3 || { cat "$out.log2"; exit 1; }
# a run made by another simulator (its summary's stamp says so) is run again, the others resumed
sed -i 's/^simulator,[0-9a-f]*,/simulator,0000000000000000,/' "$out/02_bevel_to_stubble/summary.csv"
"$exe" compare scenarios/tests/reduced/compare.toml --out "$out" > "$out.log2b" 2>&1 || { cat "$out.log2b"; exit 1; }
grep -q "02_bevel_to_stubble: run again: the simulator changed since its run" "$out.log2b" || { cat "$out.log2b"; exit 1; }
test "$(grep -c 'already done (resumed)' "$out.log2b")" -eq 2 || { cat "$out.log2b"; exit 1; }
grep -q "^simulator,$(awk -F, '$1 == "simulator" {print $2}' "$out/01_flat_to_stubble/summary.csv")," "$out/02_bevel_to_stubble/summary.csv"
mkdir -p "$out.jobs"
# --jobs on the command line overrides the file's compare.jobs (which must still be read, not refused as unknown)
"$exe" compare scenarios/tests/reduced/compare.toml --out "$out.jobs" --jobs 1 --job-list "$out.jobs/jobs.txt" > "$out.log3" 2>&1 || { cat "$out.log3"; exit 1; }
test "$(wc -l < "$out.jobs/jobs.txt")" -eq 3 || { cat "$out.log3"; cat "$out.jobs/jobs.txt"; exit 1; }
grep -q "cutting.radial_angle" "$out.jobs/jobs.txt"
test ! -e "$out.jobs/01_flat_to_stubble/summary.csv"
# a run whose free end did not come off was not severed at the blade, however many of its breaks
# lie there: the bevel's summary edited to say so (its stamp unchanged: resumed, not rerun)
sed -i 's/^travel_at_separation,[^,]*,/travel_at_separation,-1,/' "$out/02_bevel_to_stubble/summary.csv"
"$exe" compare scenarios/tests/reduced/compare.toml --out "$out" > "$out.log4" 2>&1 || { cat "$out.log4"; exit 1; }
grep -q "smoother stubble than the bevel: \*\*not testable here\*\*. The stem did not break at the blade in 02_bevel_to_stubble ([0-9]* % of the breaks at the blade; the free end not separated)" "$out/compare.md" \
  || { grep "smoother" "$out/compare.md"; exit 1; }
echo "compare ok: 4 cases in 3 runs, table, findings, plots; resumed; a stale run redone; job list of 3; a run not separated is not at the blade"
