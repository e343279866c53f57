#!/usr/bin/env bash
# scripts/sanitize.sh — the test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (clang-14, build-asan/), then every libFuzzer target for BENDRT_FUZZ_SECONDS (60) seconds, two at
# a time. Part of scripts/test.sh, so CI runs it; it expects the main build (scripts/build.sh)
# to have made the scene assets. Any sanitizer report or fuzz finding fails it.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/asan_env.sh"
asan_configure
asan_copy_assets
cmake --build "$ASAN_BUILD" -j "${BENDRT_JOBS:-2}" --target bendrt bendrt_tests fuzz_targets
cd "$ASAN_BUILD"
# Left out under the sanitizers (3-6x slower): the tests that take over 9 s in the Release run,
# which repeat at large sizes (bakes, learned banks, dense solves, the cluster) code the others
# exercise. Kept although it takes 10 s: Parser.EveryProjectSceneParsesAndLoads, the one test
# that loads every shipped scene.
HEAVY='StrokeMaskBtf\.BakedMaterialAgainstTheMatgenMask|CortexSpotlight\.|StrokeMaskEvaluation\.|Slurm\.|BtfGroundTruth\.|BtfBake\.ReliefShadows|CortexCli\.LearnBank|CortexOperators\.BandpassLearnsBend|CortexOperators\.EdgeKernelIsTheMean|AppProp\.NystromWithEveryTexel'
ctest --output-on-failure -j "${BENDRT_JOBS:-2}" -E "$HEAVY"
printf '%s\n' scene_parser ply dfmf gltf svbrdf_exr strokes measured |
  BENDRT_FUZZ_NO_BUILD=1 xargs -P "${BENDRT_JOBS:-2}" -I{} bash "$ROOT/scripts/fuzz.sh" {} "${BENDRT_FUZZ_SECONDS:-60}"
echo "sanitize: test suite and fuzz targets clean under ASan + UBSan"
