#!/bin/sh
# Does the cutting force depend on Bullet's step? Runs a cutting scenario at its Bullet step h
# and at h/2 (the DEM sub-steps within each: n = ceil(h / dt_DEM)), side by side, one thread
# each, and compares the peak sensor force (the recorded cutting force). Exits 1 above 2 %.
# Usage: scripts/check_bullet_step.sh SCENARIO [H_MS]   (H_MS: h in ms, default 0.1)
set -eu
scenario=${1:?usage: scripts/check_bullet_step.sh SCENARIO [H_MS]}
h=${2:-0.1}
half=$(/usr/bin/python3 -c "print($h / 2)")
out=out/bullet_step_check
exe=${STEMCUT:-build/stemcut}
mkdir -p "$out"
"$exe" run "$scenario" --threads 1 --out "$out/h" --set "coupling.bullet_step=\"$h ms\"" > "$out/h.log" 2>&1 &
p1=$!
"$exe" run "$scenario" --threads 1 --out "$out/h_half" --set "coupling.bullet_step=\"$half ms\"" > "$out/h_half.log" 2>&1 &
p2=$!
wait $p1 || { echo "run at h failed: $out/h.log"; exit 2; }
wait $p2 || { echo "run at h/2 failed: $out/h_half.log"; exit 2; }
/usr/bin/python3 - "$out" "$h" "$half" <<'PY'
import csv, sys
out, h, half = sys.argv[1], sys.argv[2], sys.argv[3]
def summary(d):
    return {r["quantity"]: r["simulated"] for r in csv.DictReader(open(f"{out}/{d}/summary.csv"))}
a, b = summary("h"), summary("h_half")
rows = [("peak_force", "N", "sensor peak (the recorded cutting force)"), ("peak_clamp_force", "N", "stem-on-clamp peak (Bullet-step average)"),
        ("travel_at_peak", "m", "travel at the sensor peak"), ("separation_time", "s", "full separation"), ("broken_bonds", "", "bonds broken"),
        ("min_cutter_speed", "rpm", "slowest cutter")]
worst = 0.0
print(f"{'quantity':45s} {'h = ' + h + ' ms':>16s} {'h/2 = ' + half + ' ms':>16s} {'change':>9s}")
for k, unit, label in rows:
    x, y = float(a[k]), float(b[k])
    d = 100 * (y - x) / x if x else 0.0
    print(f"{label + (' (' + unit + ')' if unit else ''):45s} {x:16.6g} {y:16.6g} {d:+8.2f} %")
    if k == "peak_force": worst = abs(d)
print(f"peak cutting force changes by {worst:.2f} % when Bullet's step is halved (limit 2 %): {'PASS' if worst <= 2 else 'FAIL'}")
sys.exit(0 if worst <= 2 else 1)
PY
