#!/usr/bin/env bash
# Installs the Debian 12 packages stemcut needs, then configures and builds it (Release) in build/.
# Safe to run again: apt is skipped when every package is already installed.
# --with-paraview also installs ParaView's Python (pvpython) and Xvfb for the headless rendering
# test (scripts/paraview_view.py): some 165 packages, 150 MB of archives; if that install fails
# the build goes on and the test reports itself skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
WITH_PARAVIEW=0
[ "${1:-}" = "--with-paraview" ] && WITH_PARAVIEW=1
PKGS=(cmake g++ make pkg-config
      libbullet-dev libeigen3-dev libboost-dev libnlopt-dev libassimp-dev libfcl-dev libhdf5-dev hdf5-tools catch2
      libtomlplusplus-dev libcli11-dev python3-h5py python3-numpy python3-matplotlib)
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
if [ "$WITH_PARAVIEW" = 1 ] && { ! command -v pvpython > /dev/null || ! command -v xvfb-run > /dev/null; }; then
  echo "[setup] installing ParaView's Python and Xvfb (for the rendering test)"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
      python3-paraview xvfb xauth; } || echo "[setup] ParaView could not be installed: its test will be skipped"
fi
JOBS=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.configure.log 2>&1 || { cat build.configure.log; exit 1; }
cmake --build build -j"$JOBS"
