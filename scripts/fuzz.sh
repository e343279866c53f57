#!/usr/bin/env bash
# scripts/fuzz.sh TARGET SECONDS — builds the libFuzzer target fuzz/fuzz_TARGET.cpp with clang-14
# under AddressSanitizer + UndefinedBehaviorSanitizer (build-fuzz/) and runs it for SECONDS,
# seeded from the project's own inputs (scenes, meshes, generated assets). Findings land in
# build-fuzz/findings/TARGET/; the exit status is non-zero when there are any.
# Targets: scene_parser ply dfmf gltf svbrdf_exr strokes measured (or "all", each for SECONDS).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TARGET="${1:?usage: scripts/fuzz.sh TARGET SECONDS}"
SECONDS_EACH="${2:?usage: scripts/fuzz.sh TARGET SECONDS}"
B="$ROOT/build-fuzz"
if [ "$TARGET" = all ]; then
  for t in scene_parser ply dfmf gltf svbrdf_exr strokes measured; do "$0" "$t" "$SECONDS_EACH"; done
  exit 0
fi
bash "$ROOT/scripts/setup.sh"
SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$ROOT" -B "$B" -DBENDRT_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$SAN -fsanitize=fuzzer-no-link" -DCMAKE_EXE_LINKER_FLAGS="$SAN" >/dev/null
cmake --build "$B" -j "${BENDRT_JOBS:-2}" --target "fuzz_$TARGET"
CORPUS="$B/corpus/$TARGET"
FINDINGS="$B/findings/$TARGET"
mkdir -p "$CORPUS" "$FINDINGS"
seed() { for f in "$@"; do [ -f "$f" ] && cp -n "$f" "$CORPUS/" || true; done; }
case "$TARGET" in
  scene_parser) seed "$ROOT"/scenes/*.pbrt "$ROOT"/scenes/tests/*.pbrt "$ROOT"/scenes/cortex/*.pbrt ;;
  ply) seed "$ROOT"/scenes/meshes/*.ply ;;
  dfmf) seed "$ROOT"/scenes/assets/*.btf ;;
  gltf) seed "$ROOT"/tests/data/*.gltf "$ROOT"/tests/data/*.glb "$ROOT"/scenes/meshes/*.glb ;;
  svbrdf_exr) seed "$ROOT"/scenes/assets/mesh.exr ;;
  strokes) seed "$ROOT"/scenes/assets/*.strokes.png ;;
  measured) seed "$ROOT"/tests/golden/*.bsdf ;;
esac
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$ROOT/fuzz/lsan.supp"
mkdir -p "$B/logs"
LOG="$B/logs/$TARGET.log"
"$B/fuzz_$TARGET" "$CORPUS" -max_total_time="$SECONDS_EACH" -rss_limit_mb=4096 -timeout=30 \
  -artifact_prefix="$FINDINGS/" -print_final_stats=1 >"$LOG" 2>&1 || true
grep -E "^(==|SUMMARY|    #[0-9] )" "$LOG" | head -n 40 || true
grep -E "^stat::|^Done " "$LOG" || true
echo "fuzz: full log in $LOG"
ls "$FINDINGS" | grep -q . && { echo "fuzz: findings in $FINDINGS" >&2; exit 1; }
echo "fuzz: $TARGET ran ${SECONDS_EACH} s without findings"
