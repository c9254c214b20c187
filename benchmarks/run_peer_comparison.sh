#!/usr/bin/env bash
# stemcut bench beside the YADE peer (../shared/peers/yade_stem_bending.py, Debian's yade),
# interleaved, 3 repeats each, on this machine; prints every line and the minimum of each.
# Usage: bash benchmarks/run_peer_comparison.sh [PEER_SCRIPT]
set -euo pipefail
cd "$(dirname "$0")/.."
peer=${1:-../shared/peers/yade_stem_bending.py}
command -v yade > /dev/null || { echo "yade is not installed: apt-get install -y yade"; exit 1; }
[ -x build/stemcut ] || bash scripts/setup.sh
log=$(mktemp)
for rep in 1 2 3; do
  build/stemcut bench --steps 20000 | tee -a "$log"
  timeout 600 yade -n -x "$peer" --steps 20000 2>/dev/null | grep '^RESULT' | sed 's/^/yade threads=1 /' | tee -a "$log"
  timeout 600 yade -j2 -n -x "$peer" --steps 20000 2>/dev/null | grep '^RESULT' | sed 's/^/yade threads=2 /' | tee -a "$log"
done
echo "--- minimum ns per particle-step ---"
for t in 1 2; do
  s=$(grep "^bending threads=$t " "$log" | sed -E 's/.*ns_per_particle_step=([0-9.]+).*/\1/' | sort -n | head -1)
  y=$(grep "^yade threads=$t " "$log" | sed -E 's/.*"ns_per_particle_step": ([0-9.]+).*/\1/' | sort -n | head -1)
  echo "threads=$t stemcut=$s yade=$y ratio_yade_over_stemcut=$(awk -v a="$y" -v b="$s" 'BEGIN{printf "%.2f", a/b}')"
done
