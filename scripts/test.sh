#!/usr/bin/env bash
# Set up, build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --with-test-tools
# ctest runs tests side by side; each test gets one OpenMP thread so they never oversubscribe
# the cores (tests that need more threads ask for them explicitly).
cd build && OMP_NUM_THREADS=1 ctest --output-on-failure -j"$(nproc)"
