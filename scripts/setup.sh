#!/usr/bin/env bash
# Installs the Debian 12 packages stemcut needs, then configures and builds it (Release) in build/.
# Safe to run again: apt is skipped when every package is already installed.
# --with-test-tools (what scripts/test.sh passes) also installs what three tests use beyond the
# build: ParaView's Python (pvpython) and Xvfb for the headless rendering test
# (scripts/paraview_view.py; some 165 packages, 150 MB of archives), and Slurm and GNU parallel
# for the job-array test (9 packages, 6 MB). If that install fails the build goes on and those
# tests report themselves skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
WITH_TEST_TOOLS=0
[ "${1:-}" = "--with-test-tools" ] && WITH_TEST_TOOLS=1
PKGS=(cmake g++ make pkg-config
      libbullet-dev libeigen3-dev libboost-dev libnlopt-dev libassimp-dev libfcl-dev libhdf5-dev hdf5-tools catch2
      libtomlplusplus-dev libcli11-dev libcsv-dev python3-h5py python3-numpy python3-matplotlib)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[setup] installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if [ "$WITH_TEST_TOOLS" = 1 ]; then
  tools_missing=0
  for t in pvpython Xvfb slurmctld slurmd sbatch parallel; do command -v "$t" > /dev/null || tools_missing=1; done
  if [ "$tools_missing" = 1 ]; then
    echo "[setup] installing the test tools: ParaView's Python, Xvfb, Slurm, GNU parallel"
    SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
        python3-paraview xvfb xauth x11-utils slurm-wlm parallel; } || echo "[setup] the test tools could not be installed: their tests will be skipped"
  fi
fi
JOBS=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.configure.log 2>&1 || { cat build.configure.log; exit 1; }
cmake --build build -j"$JOBS"
