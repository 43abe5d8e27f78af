#!/usr/bin/env bash
# Installs the Debian 12 packages perifrac needs to build, test and plot.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libomp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libhdf5-dev libhdf5-openmpi-dev
  libopenmpi-dev openmpi-bin libtrilinos-zoltan-dev
  python3-numpy python3-matplotlib python3-vtk9 python3-scipy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
