#!/usr/bin/env bash
# scripts/tsan.sh — the test suite under ThreadSanitizer (clang-14, build-tsan/; see
# scripts/tsan_env.sh and scripts/tsan.supp for what it can and cannot see). Expects the main build
# (scripts/build.sh) to have made the scene assets. Any report fails it.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/tsan_env.sh"
tsan_configure
copy_assets "$TSAN_BUILD"
cmake --build "$TSAN_BUILD" -j "${BENDRT_JOBS:-2}" --target bendrt bendrt_tests
cd "$TSAN_BUILD"
# Left out: the slow tests of every sanitizer (scripts/common.sh), and three that take over 10
# minutes under TSan: the held-out photograph test of the learned identity (its learning code runs
# in CortexLearning.* at small sizes), and the two that load every shipped scene or compute the
# pushpins mask of a 256² scene material (the loaders and the mask pipeline run in smaller tests).
SLOW="$SANITIZER_SLOW_TESTS|CortexIdentity\.|Parser\.EveryProjectSceneParsesAndLoads|MaskScene\.PushpinsRowEqualsTheCliMask"
ctest --output-on-failure -j "${BENDRT_JOBS:-2}" -E "$SLOW" --timeout 1200
echo "tsan: test suite clean under ThreadSanitizer"
