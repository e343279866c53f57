#!/usr/bin/env bash
# scripts/build.sh [demo|test|full|bench] — installs what that command needs (scripts/setup.sh),
# configures and builds bendrt (Release, Ninja, -j2, ccache when present). demo builds the
# renderer, its on-demand library, the Python module and the scene assets only; the others build
# every target.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
GROUP="${1:-test}"
bash "$ROOT/scripts/setup.sh" "$GROUP"
configure_main_build
if [ "$GROUP" = demo ]; then
  cmake --build "$ROOT/build" -j "${BENDRT_JOBS:-2}" --target bendrt bendrt_heavy bendrt_python scene_assets
else
  cmake --build "$ROOT/build" -j "${BENDRT_JOBS:-2}"
fi
