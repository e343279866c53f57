#!/usr/bin/env bash
# scripts/tsan.sh — the test suite under ThreadSanitizer (clang-14, build-tsan/; see
# scripts/tsan_env.sh and scripts/tsan.supp for what it can and cannot see). Expects the main build
# (scripts/build.sh) to have made the scene assets. Any report fails it.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/tsan_env.sh"
tsan_configure
tsan_copy_assets
cmake --build "$TSAN_BUILD" -j "${BENDRT_JOBS:-2}" --target bendrt bendrt_tests
cd "$TSAN_BUILD"
# Left out as under ASan (5-15x slower here): the tests over 9 s in Release, which repeat at large
# sizes code the others exercise; and the held-out photograph test of the learned identity, which
# takes over 10 minutes under TSan (its learning code runs in CortexLearning.* at small sizes), and
# the two that load every shipped scene or compute the pushpins mask of a 256² scene material
# (10 minutes each; the loaders and the mask pipeline run in the smaller tests).
HEAVY='CortexIdentity\.|Parser\.EveryProjectSceneParsesAndLoads|MaskScene\.PushpinsRowEqualsTheCliMask|StrokeMaskBtf\.BakedMaterialAgainstTheMatgenMask|CortexSpotlight\.|StrokeMaskEvaluation\.|Slurm\.|BtfGroundTruth\.|BtfBake\.ReliefShadows|CortexCli\.LearnBank|CortexOperators\.BandpassLearnsBend|CortexOperators\.EdgeKernelIsTheMean|AppProp\.NystromWithEveryTexel'
ctest --output-on-failure -j "${BENDRT_JOBS:-2}" -E "$HEAVY" --timeout 1200
echo "tsan: test suite clean under ThreadSanitizer"
