#!/bin/sh
# ParaView, checked for real: scripts/paraview_view.py opens the reduced cut's run.xdmf in
# pvpython under Xvfb, checks that the reader sees every array docs/output.md lists, and writes
# one PNG per snapshot. Exits 77 (ctest: skipped) where pvpython or xvfb-run is missing.
set -eu
run="$1"
for tool in pvpython xvfb-run; do
  command -v "$tool" > /dev/null || { echo "SKIPPED: $tool is not installed (bash scripts/setup.sh --with-test-tools installs it)"; exit 77; }
done
rm -rf "$run/paraview"
xvfb-run -a pvpython scripts/paraview_view.py "$run" --check > "$run/paraview.log" 2>&1 || { cat "$run/paraview.log"; exit 1; }
cat "$run/paraview.log" | grep -v WARN
snapshots=$(grep -c '<Time ' "$run/run.xdmf" | head -1)
pngs=$(ls "$run/paraview"/snapshot_*.png | wc -l)
# every collection repeats the snapshots' times: the particles' share is times / collections
collections=$(grep -c 'CollectionType="Temporal"' "$run/run.xdmf")
[ "$pngs" -eq $((snapshots / collections)) ] || { echo "expected $((snapshots / collections)) PNGs, got $pngs"; exit 1; }
for p in "$run/paraview"/snapshot_*.png; do [ -s "$p" ] || { echo "$p is empty"; exit 1; }; done
