#!/usr/bin/env bash
# scripts/setup.sh [demo|test|full|bench] — installs the Debian packages the chosen command needs,
# only those that are missing, and extracts the Debian packages it uses as data. Idempotent: a
# machine that has everything runs no apt command at all.
#   demo   what builds bendrt (and its Python module) and renders the demo (scripts/demo.sh)
#   test   + GoogleTest, pytest and the tests' data (scripts/test.sh)
#   full   + clang-14 (sanitizers, fuzzers), chromium (the report's page test and the studio's
#          browser test, with puppeteer-core from npm), Slurm (the cluster
#          test), Google Benchmark (the benchmarks are built) (scripts/test.sh --full, CI)
#   bench  + Google Benchmark and numpy (the BTF benchmarks' peer)
set -euo pipefail
GROUP="${1:-test}"

BUILD_PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache
  libembree-dev libtbb-dev
  libopenimageio-dev openimageio-tools libopenexr-dev libpng-dev
  libtinygltf-dev libstb-dev
  libeigen3-dev libfftw3-dev libsvm-dev
  libopencv-dev libopencv-contrib-dev
  libcli11-dev nlohmann-json3-dev zlib1g-dev libboost-dev
  pybind11-dev python3-dev python3-numpy
  libcpp-httplib-dev
)
TEST_PACKAGES=(libgtest-dev python3-pytest)
FULL_PACKAGES=(clang-14 libclang-rt-14-dev chromium slurm-wlm munge libbenchmark-dev)
BENCH_PACKAGES=(libbenchmark-dev python3-numpy)
case "$GROUP" in
  demo) PACKAGES=("${BUILD_PACKAGES[@]}") ;;
  test) PACKAGES=("${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}") ;;
  full) PACKAGES=("${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}" "${FULL_PACKAGES[@]}") ;;
  bench) PACKAGES=("${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}" "${BENCH_PACKAGES[@]}") ;;
  *) echo "setup: unknown group \"$GROUP\" (demo, test, full, bench)" >&2; exit 2 ;;
esac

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

# Data and scene assets from Debian packages, extracted (not installed) outside the checkout,
# into $BENDRT_CACHE_DIR (default ${XDG_CACHE_HOME:-~/.cache}/bendrt; CMake's BENDRT_DATA_DIR
# defaults to the same folder):
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
CACHE="$BENDRT_DATA"
mkdir -p "$CACHE"
extract_package() {  # extract_package PACKAGE MARKER_PATH [SUBDIR_TO_KEEP]
  local pkg="$1" marker="$2" keep="${3:-}" dest="$CACHE/$1"
  [ -e "$dest/$marker" ] && return 0
  local tmp
  tmp="$(mktemp -d)"
  if ! (cd "$tmp" && apt-get download "$pkg" >/dev/null 2>&1); then
    [ "$(id -u)" -eq 0 ] && apt-get update -qq && (cd "$tmp" && apt-get download "$pkg" >/dev/null 2>&1) || {
      echo "setup: could not download $pkg (what needs it will fail)" >&2; rm -rf "$tmp"; return 0; }
  fi
  rm -rf "$dest" && mkdir -p "$dest"
  if [ -n "$keep" ]; then
    dpkg-deb -x "$tmp"/"$pkg"_*.deb "$tmp/x"
    mkdir -p "$dest/$(dirname "$keep")" && mv "$tmp/x/$keep" "$dest/$keep"
  else
    dpkg-deb -x "$tmp"/"$pkg"_*.deb "$dest"
  fi
  rm -rf "$tmp"
}
#   blender-data: measured HDR environment maps (studio lights; the scenes' sky), only the world
#   maps kept.
extract_package blender-data usr/share/blender/datafiles/studiolights/world/courtyard.exr \
  usr/share/blender/datafiles/studiolights/world
[ "$GROUP" = demo ] && exit 0
#   assimp-testmodels: real and deliberately malformed glTF files for the loader tests.
extract_package assimp-testmodels usr/share/assimp/models/glTF2
#   python3-skimage: photographs and textures (brick, grass, gravel, camera, …), the training and
#   held-out images of the cortex operators (bendrt cortex learn); only its data folder kept.
extract_package python3-skimage usr/lib/python3/dist-packages/skimage/data/brick.png \
  usr/lib/python3/dist-packages/skimage/data
#   puppeteer-core from the npm registry (the studio's browser test drives Debian's chromium with
#   it), installed from tests/studio's lock file into $BENDRT_DATA/npm-studio, outside the checkout;
#   again only when the lock file changed.
if [ "$GROUP" = full ]; then
  NPM_DIR="$CACHE/npm-studio"
  LOCK="$ROOT/tests/studio/package-lock.json"
  if ! cmp -s "$LOCK" "$NPM_DIR/package-lock.json" || [ ! -d "$NPM_DIR/node_modules/puppeteer-core" ]; then
    if ! command -v npm >/dev/null; then  # Debian's Node.js where the machine has none of its own
      SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
      $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
    fi
    echo "setup: npm ci puppeteer-core into $NPM_DIR" >&2
    rm -rf "$NPM_DIR" && mkdir -p "$NPM_DIR"
    cp "$ROOT/tests/studio/package.json" "$LOCK" "$NPM_DIR/"
    (cd "$NPM_DIR" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  fi
fi
