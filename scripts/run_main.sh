#!/usr/bin/env bash
# Set up, build, and run the main job: the three-point bending test of the CKS stem.
# Outputs go to out/bending/ (run.h5, run.xdmf, curve.csv, summary.csv, run.log, curve.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/stemcut run scenarios/bending.toml --out out/bending
/usr/bin/python3 scripts/plot_curve.py out/bending --peak 115.67
