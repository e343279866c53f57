#!/usr/bin/env bash
# The main job: set up, build, and show what bendrt is for — a measured material (the baked
# leather BTF) edited in material space and judged as renders: a turntable (the environment
# turning) of the unedited and the edited material, and the material-space vs image-space comparison report
# out/demo/index.html (open it in a browser). Extra arguments go to both commands (e.g. --spp 64).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/scripts/build.sh" demo
cd "$ROOT"
OUT=out/demo
mkdir -p "$OUT"
./build/bendrt turntable scenes/demo-edit.pbrt -o "$OUT/turntable" --frames 12 --spp 16 --rotate environment \
    --video "$OUT/turntable.mp4" "$@"
./build/bendrt compare scenes/demo-edit.pbrt --texture leather \
    --edit 'bend "string band" "roughen" "float gain" 2.5' -o "$OUT" --video "$OUT/turntable.mp4" "$@"
echo "demo: open $ROOT/$OUT/index.html (turntable frames and contact sheet in $OUT/turntable/)"
