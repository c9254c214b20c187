#!/bin/sh
# ParaView, checked for real: scripts/paraview_view.py opens the reduced cut's run.xdmf in
# pvpython on a private Xvfb display, checks that the reader sees every array docs/output.md
# lists, and writes one PNG per snapshot. Exits 77 (ctest: skipped) where pvpython or Xvfb is
# missing.
set -eu
run="$1"
for tool in pvpython Xvfb; do
  command -v "$tool" > /dev/null || { echo "SKIPPED: $tool is not installed (bash scripts/setup.sh --with-test-tools installs it)"; exit 77; }
done
# our own X server, started and waited for here (xvfb-run -a lost its server under load once)
display=""
for n in $(seq 90 130); do
  [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ] && continue
  Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp > "$run/xvfb.log" 2>&1 &
  xpid=$!
  # ready = the server is alive and answers a client (the socket alone appears before it
  # accepts connections: "bad X server connection" once under load); xdpyinfo where installed
  ready() { kill -0 "$xpid" 2> /dev/null && [ -e "/tmp/.X11-unix/X$n" ] &&
            { ! command -v xdpyinfo > /dev/null || xdpyinfo -display ":$n" > /dev/null 2>&1; }; }
  for i in $(seq 200); do ready && break; sleep 0.1; done
  if ready; then display=":$n"; break; fi
  kill "$xpid" 2> /dev/null || true
done
[ -n "$display" ] || { echo "no Xvfb display could be started"; cat "$run/xvfb.log"; exit 1; }
trap 'kill "$xpid" 2> /dev/null || true' EXIT
rm -rf "$run/paraview"
DISPLAY="$display" pvpython scripts/paraview_view.py "$run" --check > "$run/paraview.log" 2>&1 || { cat "$run/paraview.log"; exit 1; }
grep -v WARN "$run/paraview.log"
snapshots=$(grep -c '<Time ' "$run/run.xdmf")
collections=$(grep -c 'CollectionType="Temporal"' "$run/run.xdmf")
pngs=$(ls "$run/paraview"/snapshot_*.png | wc -l)
# every collection repeats the snapshots' times: the particles' share is times / collections
[ "$pngs" -eq $((snapshots / collections)) ] || { echo "expected $((snapshots / collections)) PNGs, got $pngs"; exit 1; }
for p in "$run/paraview"/snapshot_*.png; do [ -s "$p" ] || { echo "$p is empty"; exit 1; }; done
