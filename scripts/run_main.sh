#!/usr/bin/env bash
# Set up, build, and run the main job: the four virtual lab tests of the CKS stem (three-point
# bending, radial compression, axial tension, shear fracture) with one parameter set, against
# the physical specimens. Outputs go to out/validate/: validation.md and .csv (the table), one
# PNG per test, and each test's run folder (run.h5, run.xdmf, curve.csv, summary.csv, run.log).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/stemcut validate --out out/validate
