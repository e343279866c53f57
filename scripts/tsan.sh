#!/usr/bin/env bash
# scripts/tsan.sh — the tests of concurrent code under ThreadSanitizer (clang-14, build-tsan/; see
# scripts/tsan_env.sh and scripts/tsan.supp for what it can and cannot see): the caches and
# once-only loads raced from TBB tasks, the render loop at one and two threads, the parallel
# kernels and conversions of the BTF factors, the file caches, the turntable's frames. Part of
# `scripts/test.sh --full`; expects the main build (scripts/build.sh) to have made the scene
# assets. Any report fails it. BENDRT_TSAN_TESTS=all builds and runs every test file instead.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/tsan_env.sh"
FILES="thread_safety_test;file_cache_test;cli_test;factor_matrix_test;dfmf_btf_test;turntable_test;studio_parts_test"
[ "${BENDRT_TSAN_TESTS:-}" = all ] && FILES=""
tsan_configure -DBENDRT_TEST_FILES="$FILES"
copy_assets "$TSAN_BUILD"
cmake --build "$TSAN_BUILD" -j "${BENDRT_JOBS:-2}" --target bendrt bendrt_all_tests
cd "$TSAN_BUILD"
# Left out (when every file is built): the slow tests of every sanitizer (scripts/common.sh), and
# three that take over 10 minutes under TSan: the held-out photograph test of the learned
# identity (its learning code runs in CortexLearning.* at small sizes), and the two that load
# every shipped scene or compute the pushpins mask of a 256² scene material.
SLOW="$SANITIZER_SLOW_TESTS|CortexIdentity\.|Parser\.EveryProjectSceneParsesAndLoads|MaskScene\.PushpinsRowEqualsTheCliMask"
ctest --output-on-failure -j "${BENDRT_JOBS:-2}" -E "$SLOW" --timeout 1200
echo "tsan: tests clean under ThreadSanitizer"
