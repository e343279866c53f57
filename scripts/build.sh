#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh), configures and builds bendrt (Release, -j2).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/scripts/setup.sh"
# ccache keys paths relative to the checkout, so another clone (CI's) reuses this one's objects.
export CCACHE_BASEDIR="$ROOT"
cmake -S "$ROOT" -B "$ROOT/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$ROOT/build" -j "${BENDRT_JOBS:-2}"
