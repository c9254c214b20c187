#!/bin/sh
# A cut stopped before the free end parts (the reduced scenario, 0.3 mm of travel): it has no
# faces, and says so: the log names them not measured and summary.csv holds nan for every face
# metric, not the whole stem's heights read as a stubble face.
set -eu
exe="$1"; out="$2"
rm -rf "$out" && mkdir -p "$out"
"$exe" run scenarios/tests/reduced/cutting.toml --out "$out" --threads 1 --set 'cutting.max_travel="0.3 mm"' > "$out/run.log_stdout"
fail() { echo "$1"; cat "$out/run.log_stdout"; exit 1; }
grep -q '^status,complete' "$out/summary.csv" || fail "summary.csv: status is not complete"
grep -q 'NOT separated' "$out/run.log_stdout" || fail "the free end separated after 0.3 mm: the test needs a shorter travel"
grep -q 'faces: not measured (the free end has not parted from the stubble)' "$out/run.log_stdout" || fail "the log does not say the faces are not measured"
if grep -q 'stubble face:' "$out/run.log_stdout"; then fail "the log prints a stubble face of an unparted stem"; fi
for k in stubble_rq stubble_mean_height free_rq free_damage_mean; do
  awk -F, -v k="$k" '$1 == k { found = 1; if (tolower($2) != "nan" && tolower($2) != "-nan") exit 1 } END { exit !found }' "$out/summary.csv" ||
    fail "summary.csv: $k is not nan"
done
echo "unparted cut: faces not measured, summary.csv nan"
