#!/usr/bin/env bash
# Installs the Debian packages bendrt builds against, only those that are missing.
# Idempotent: a machine that has everything runs no apt command at all.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config ccache
  libembree-dev libtbb-dev
  libopenimageio-dev openimageio-tools libopenexr-dev
  libtinygltf-dev libstb-dev
  libeigen3-dev libfftw3-dev libsvm-dev
  libopencv-dev libopencv-contrib-dev
  libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-numpy
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
