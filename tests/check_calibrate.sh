#!/bin/sh
# stemcut calibrate end to end on the reduced scenarios: the whole sequence runs and reports;
# a second invocation resumes (redoes no run, but one whose stamp is stale); --job-list writes one command per run instead of
# running, and a run whose result is broken is reported and excluded.
set -eu
exe="$1"; out="$2"
rm -rf "$out" "$out.jobs"
"$exe" calibrate scenarios/tests/reduced/calibrate.toml --out "$out" > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
grep -q "## Optimum" "$out/report.md" || { echo "no optimum in the report"; exit 1; }
[ -f "$out/validate/validation.md" ] || { echo "the optimum was not validated"; exit 1; }
[ -s "$out/pareto_and_surfaces.png" ] && [ -s "$out/predicted_vs_simulated.png" ] || { echo "plots missing"; exit 1; }
[ "$(grep -c ',' "$out/screening/runs.csv")" -eq 16 ] || { echo "screening/runs.csv: expected 15 runs"; exit 1; }
# resume: nothing is run again
"$exe" calibrate scenarios/tests/reduced/calibrate.toml --out "$out" > "$out.log2" 2>&1
n=$(grep -c "already done (resumed)" "$out.log2")
[ "$n" -eq 41 ] || { echo "expected 41 resumed runs, got $n"; cat "$out.log2"; exit 1; }
# a run whose stamp is not of the scenario written there now (as after a change to the file's
# ranges) is run again, the others resumed
sed -i 's/^inputs,[0-9a-f]*,/inputs,0000000000000000,/' "$out/screening/002/summary.csv"
"$exe" calibrate scenarios/tests/reduced/calibrate.toml --out "$out" > "$out.log2b" 2>&1
grep -q "screening/002: run again: its inputs (scenario, parameters, --set, meshes) changed since its run" "$out.log2b" ||
  { echo "the stale run was not redone"; cat "$out.log2b"; exit 1; }
n=$(grep -c "already done (resumed)" "$out.log2b")
[ "$n" -eq 40 ] || { echo "expected 40 resumed runs, got $n"; cat "$out.log2b"; exit 1; }
# a run that fails (its result deleted, a folder where its run.h5 must go) is reported and excluded
rm "$out/central_composite/003/summary.csv" "$out/central_composite/003/run.h5"
mkdir "$out/central_composite/003/run.h5"
"$exe" calibrate scenarios/tests/reduced/calibrate.toml --out "$out" > "$out.log3" 2>&1
grep -q "central_composite/003 FAILED" "$out.log3" || { echo "the failed run was not reported"; cat "$out.log3"; exit 1; }
grep -q "1 run(s) failed and are excluded" "$out.log3" || { echo "the failed run was not excluded"; exit 1; }
grep -q "11 runs (10 complete)" "$out/report.md" || { echo "report does not count the excluded run"; exit 1; }
rmdir "$out/central_composite/003/run.h5"
# job list: one shell command per run, nothing run
"$exe" calibrate scenarios/tests/reduced/calibrate.toml --out "$out.jobs" --job-list "$out.jobs.txt" > "$out.log4" 2>&1
[ "$(grep -c "^mkdir -p .*'run' .*scenario.toml" "$out.jobs.txt")" -eq 15 ] || { echo "job list: expected 15 commands"; exit 1; }
[ ! -e "$out.jobs/screening/001/summary.csv" ] || { echo "--job-list must not run"; exit 1; }
sh -c "$(head -1 "$out.jobs.txt")"  # a line runs as it stands
[ -f "$out.jobs/screening/001/summary.csv" ] || { echo "the job list's command did not produce its result"; exit 1; }
echo "calibrate: sequence, resume (41 runs), failed-run exclusion and job list OK"
