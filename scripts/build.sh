#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh), configures and builds bendrt (Release, -j2).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bash "$ROOT/scripts/setup.sh"
cmake -S "$ROOT" -B "$ROOT/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$ROOT/build" -j "${BENDRT_JOBS:-2}"
