#!/usr/bin/env bash
# scripts/sanitize.sh — the test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (clang-14, build-asan/), then every libFuzzer target for BENDRT_FUZZ_SECONDS (30) seconds, two at
# a time. Part of `scripts/test.sh --full`, so CI runs it; it expects the main build (scripts/build.sh)
# to have made the scene assets. Any sanitizer report or fuzz finding fails it.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/asan_env.sh"
asan_configure
copy_assets "$ASAN_BUILD"
cmake --build "$ASAN_BUILD" -j "${BENDRT_JOBS:-2}" --target bendrt bendrt_all_tests fuzz_targets
cd "$ASAN_BUILD"
# Left out: the slow tests (scripts/common.sh).
ctest --output-on-failure -j "${BENDRT_JOBS:-2}" -E "$SANITIZER_SLOW_TESTS"
printf '%s\n' scene_parser ply dfmf gltf svbrdf_exr strokes measured |
  BENDRT_FUZZ_NO_BUILD=1 xargs -P "${BENDRT_JOBS:-2}" -I{} bash "$ROOT/scripts/fuzz.sh" {} "${BENDRT_FUZZ_SECONDS:-30}"
echo "sanitize: test suite and fuzz targets clean under ASan + UBSan"
