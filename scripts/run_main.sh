#!/usr/bin/env bash
# Set up, build, and run the main job: the flat-versus-bevel cutting comparison on the joint
# wood stem (scenarios/compare_edges.toml: the flat face and the bevel toward the stubble, the radial
# angle at 0, 10, 20, 30 and 40 degrees, the bevel angle at 20, 25 and 30 degrees; each run
# stops 0.5 mm after the cut), then the break maps of the flat and the bevel run. Outputs go to
# out/compare/: compare.md and compare.csv (the table and the study's findings tested), the
# force overlays and metric-versus-angle PNGs, each run's folder (run.h5, run.xdmf for
# ParaView, curve.csv, summary.csv) and the break and height maps of the two edge runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/stemcut compare scenarios/compare_edges.toml --out out/compare
for run in 01_flat_to_stubble 02_bevel_to_stubble; do
  build/stemcut breakmap "out/compare/$run/run.h5"
done
echo "table: out/compare/compare.md (and .csv); plots: out/compare/*.png; break maps: out/compare/0[12]_*/breakmap_*.png, heightmap_*.png"
