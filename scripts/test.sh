#!/usr/bin/env bash
# Set up, build, and run every test (GoogleTest through CTest).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/scripts/build.sh"
cd "$ROOT/build"
ctest --output-on-failure -j "${BENDRT_JOBS:-2}"
# The same suite under AddressSanitizer + UndefinedBehaviorSanitizer, then the fuzz targets.
bash "$ROOT/scripts/sanitize.sh"
