#!/usr/bin/env bash
# Set up, build, and run the main job: the three-point bending test of the CKS stem.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/stemcut run scenarios/bending.toml "$@"
