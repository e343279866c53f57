#!/usr/bin/env bash
# The main job: set up, build, and render the embedded default scene to out/demo.exr + out/demo.png.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/scripts/build.sh"
cd "$ROOT"
./build/bendrt render -o out/demo.exr "$@"
