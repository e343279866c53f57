#!/usr/bin/env bash
# scripts/fuzz.sh TARGET SECONDS — builds the libFuzzer target fuzz/fuzz_TARGET.cpp with clang-14
# under AddressSanitizer + UndefinedBehaviorSanitizer (the sanitizer build, build-asan/; see
# scripts/asan_env.sh) and runs it for SECONDS, seeded from the project's own inputs (scenes,
# meshes, generated assets: run the main build first). Findings land in
# build-asan/findings/TARGET/ (emptied at the start of each run: copy them out to keep them);
# the exit status is non-zero when there are any.
# BENDRT_FUZZ_NO_BUILD=1 skips the build (scripts/sanitize.sh has built every target).
# Targets: scene_parser ply dfmf gltf svbrdf_exr strokes measured (or "all", each for SECONDS).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TARGET="${1:?usage: scripts/fuzz.sh TARGET SECONDS}"
SECONDS_EACH="${2:?usage: scripts/fuzz.sh TARGET SECONDS}"
source "$ROOT/scripts/asan_env.sh"
B="$ASAN_BUILD"
if [ "$TARGET" = all ]; then
  for t in scene_parser ply dfmf gltf svbrdf_exr strokes measured; do "$0" "$t" "$SECONDS_EACH"; done
  exit 0
fi
if [ -z "${BENDRT_FUZZ_NO_BUILD:-}" ]; then
  bash "$ROOT/scripts/setup.sh" full
  asan_configure
  cmake --build "$B" -j "${BENDRT_JOBS:-2}" --target "fuzz_$TARGET"
fi
CORPUS="$B/corpus/$TARGET"
FINDINGS="$B/findings/$TARGET"
# Each run reports only its own findings (an earlier run's, in a reused build, would fail it).
rm -rf "$FINDINGS"
mkdir -p "$CORPUS" "$FINDINGS"
seed() { for f in "$@"; do [ -f "$f" ] && cp -n "$f" "$CORPUS/" || true; done; }
case "$TARGET" in
  scene_parser) seed "$ROOT"/fuzz/seeds/scene_parser/*.pbrt "$ROOT"/scenes/*.pbrt "$ROOT"/scenes/tests/*.pbrt "$ROOT"/scenes/cortex/*.pbrt ;;
  ply) seed "$ROOT"/fuzz/seeds/ply/*.ply "$ROOT"/scenes/meshes/*.ply ;;
  dfmf) seed "$ROOT"/fuzz/seeds/dfmf/*.btf "$ROOT"/build/scenes/assets/*.btf ;;
  # Debian's assimp-testmodels (scripts/setup.sh extracts them): self-contained .glb and .gltf
  # files (embedded buffers); the others fail early but still exercise the JSON and schema.
  gltf) seed $(find "$BENDRT_DATA/assimp-testmodels/usr/share/assimp/models/glTF2" \( -name '*.glb' -size -300k \) \
                 -o \( -name '*.gltf' -size -100k \) 2>/dev/null) ;;
  svbrdf_exr) seed "$ROOT"/fuzz/seeds/svbrdf_exr/*.exr "$ROOT"/build/scenes/assets/mesh.exr ;;
  strokes) seed "$ROOT"/build/scenes/assets/*.strokes.png ;;
  measured) seed "$ROOT"/tests/golden/*.bsdf ;;
esac
mkdir -p "$B/logs"
LOG="$B/logs/$TARGET.log"
"$B/fuzz_$TARGET" "$CORPUS" -max_total_time="$SECONDS_EACH" -rss_limit_mb=4096 -timeout=30 \
  -artifact_prefix="$FINDINGS/" -print_final_stats=1 >"$LOG" 2>&1 || true
grep -E "^(==|SUMMARY|    #[0-9] )" "$LOG" | head -n 40 || true
grep -E "^stat::|^Done " "$LOG" || true
echo "fuzz: full log in $LOG"
# Crashes, leaks, timeouts (> 30 s) and out-of-memory inputs are findings; libFuzzer's slow-unit-*
# files (inputs over 10 s, e.g. on a loaded machine) are listed but do not fail the run.
ls "$FINDINGS" | grep -q "^slow-unit-" && echo "fuzz: slow inputs (not findings): $(ls "$FINDINGS" | grep -c "^slow-unit-") in $FINDINGS"
ls "$FINDINGS" | grep -v "^slow-unit-" | grep -q . && { echo "fuzz: findings in $FINDINGS" >&2; exit 1; }
echo "fuzz: $TARGET ran ${SECONDS_EACH} s without findings"
