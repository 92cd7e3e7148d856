#!/usr/bin/env bash
# Installs the Debian 12 packages rotavg needs, only those that are missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfast-float-dev libmatio-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev libexpat1-dev libpng-dev
  libvtk9-dev libosmesa6-dev libgl1-mesa-dri
  qt6-base-dev libqt6opengl6-dev fonts-dejavu-core
  xvfb xauth
  clang libclang-rt-14-dev ccache
  python3-numpy python3-scipy python3-dev pybind11-dev python3-pybind11 python3-pytest
  dpkg-dev file man-db desktop-file-utils  # cpack -G DEB and tools/check-install.sh
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "rotavg: installing missing packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
