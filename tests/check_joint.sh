#!/bin/sh
# stemcut joint end to end on the reduced scenarios: the design, the surrogates, the joint and
# leave-one-test-out optima each simulated, twice (the second iteration refitted to the first's
# checks too), the bending-only route beside them; a second
# invocation resumes (redoes no validation); a failed design run is reported and excluded;
# --job-list writes one command per validation instead of running.
set -eu
exe="$1"; out="$2"
rm -rf "$out" "$out.jobs"
"$exe" joint scenarios/tests/reduced/joint.toml --out "$out" > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
for f in report.md errors.csv runs.csv routes/iteration2/joint/optima.csv surrogates/bending_peak_coefficients.csv; do
  [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
for r in joint without_bending without_compression without_tension without_shear; do
  for d in "$out/routes/$r" "$out/routes/iteration2/$r"; do
    [ -f "$d/validation.csv" ] || { echo "$d was not simulated"; exit 1; }
  done
done
[ -f "$out/routes/bending_only/validation.csv" ] || { echo "the bending-only route was not simulated"; exit 1; }
grep -q "^| 2 | 10 |" "$out/report.md" || { echo "no second iteration fitted to 10 sets"; exit 1; }
# errors.csv: the five targeted responses, each with the bending-only, joint and left-out errors
[ "$(grep -c '^[a-z]* [a-z]*,[0-9.]*,[0-9.]*,-\?[0-9.]*,-\?[0-9.]*,-\?[0-9.]*$' "$out/errors.csv")" -eq 5 ] ||
  { echo "errors.csv: expected 5 complete rows"; cat "$out/errors.csv"; exit 1; }
# the joint route's bending error is the one its own validation printed
joint_b=$(grep '^three_point_bending' "$out/routes/iteration2/joint/validation.csv" | cut -d, -f5)
rep_b=$(grep '^bending peak' "$out/errors.csv" | cut -d, -f5)
awk -v a="$joint_b" -v b="$rep_b" 'BEGIN { exit !((a - b) < 1e-3 && (b - a) < 1e-3) }' ||
  { echo "errors.csv bending $rep_b differs from the joint validation's $joint_b"; exit 1; }
# resume: nothing is run again (5 design + 6 + 5 route validations)
"$exe" joint scenarios/tests/reduced/joint.toml --out "$out" > "$out.log2" 2>&1
n=$(grep -c "already done (resumed)" "$out.log2")
[ "$n" -eq 16 ] || { echo "expected 16 resumed validations, got $n"; cat "$out.log2"; exit 1; }
# a design run that fails (a folder where one of its run.h5 files must go) is reported and excluded
rm "$out/design/003/validation.csv" "$out/design/003/tiny_shear/nominal/run.h5"
mkdir "$out/design/003/tiny_shear/nominal/run.h5"
"$exe" joint scenarios/tests/reduced/joint.toml --out "$out" > "$out.log3" 2>&1 || true
grep -q "design/003 FAILED" "$out.log3" || { echo "the failed run was not reported"; cat "$out.log3"; exit 1; }
grep -q "design/003: the validation failed (excluded)" "$out/report.md" || { echo "not excluded in the report"; exit 1; }
grep -q "| bending peak | 9 |" "$out/report.md" || { echo "the fit still counts the failed run"; exit 1; }
rmdir "$out/design/003/tiny_shear/nominal/run.h5"
# job list: one shell command per design validation, nothing run
"$exe" joint scenarios/tests/reduced/joint.toml --out "$out.jobs" --job-list "$out.jobs.txt" > "$out.log4" 2>&1
[ "$(grep -c "'validate' '--parameters'" "$out.jobs.txt")" -eq 5 ] || { echo "job list: expected 5 commands"; exit 1; }
[ ! -e "$out.jobs/design/001/validation.csv" ] || { echo "--job-list must not run"; exit 1; }
echo "joint: design, surrogates, 2 x 5 optima + bending-only route simulated, resume (16), failed-run exclusion, job list OK"
