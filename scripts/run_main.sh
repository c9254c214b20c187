#!/usr/bin/env bash
# Set up, build, and run the main job: the study's three findings tested on the bench, with the
# tough-fibre joint wood stem (Weibull strength scatter; parameters/joint_wood_tough.toml)
# resolved at the cut by a refined band
# (scenarios/compare_edges_band.toml: the flat face and the bevel toward the stubble, the radial
# angle at 0, 10, 20, 30 and 40 degrees, three repeats of each with their own draws of the scatter,
# 18 cuts; each run stops 0.5 mm after the cut; 15 minutes on 2 cores, 2026-12-24, since the band's
# join spheres carry the scaled mass and the neighbour search keeps pace with the debris; 35-41 before;
# 29.6 minutes on 2026-12-25's contended machine, the cuts coasting through their approach), then the break maps
# of the flat and the bevel run. (The coarse stem's quicker comparison, with the bevel-angle sweep
# but no band and no repeats: `build/stemcut compare scenarios/compare_edges.toml`.) Outputs go to
# out/compare/: compare.md and compare.csv (the table and the study's findings tested), the
# force overlays and metric-versus-angle PNGs, each run's folder (run.h5, run.xdmf for
# ParaView, curve.csv, summary.csv) and the break and height maps of the two edge runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/stemcut compare scenarios/compare_edges_band.toml --out out/compare
for run in 01_flat_to_stubble 02_bevel_to_stubble; do
  build/stemcut breakmap "out/compare/$run/run.h5"
done
echo "table: out/compare/compare.md (and .csv); plots: out/compare/*.png; break maps: out/compare/0[12]_*/breakmap_*.png, heightmap_*.png"
