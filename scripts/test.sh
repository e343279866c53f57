#!/usr/bin/env bash
# scripts/test.sh [--full] — sets up, builds and runs the tests (GoogleTest through CTest).
#   (no option)  the Release suite, less the tests FULL_ONLY_TESTS names (scripts/common.sh: those
#                over 10 s, and the one that needs chromium)
#   --full       every test in Release, then the suite under AddressSanitizer + UBSan, then under
#                ThreadSanitizer (the tests of concurrent code), then every fuzz target (CI)
# Both print the ten slowest tests of the Release run.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
case "${1:-}" in
  "") FULL=0 GROUP=test EXCLUDE=(-E "$FULL_ONLY_TESTS") ;;
  --full) FULL=1 GROUP=full EXCLUDE=() ;;
  *) echo "usage: scripts/test.sh [--full]" >&2; exit 2 ;;
esac
bash "$ROOT/scripts/build.sh" "$GROUP"
cd "$ROOT/build"
status=0
ctest --output-on-failure -j "${BENDRT_JOBS:-2}" "${EXCLUDE[@]}" || status=$?
print_slowest "$ROOT/build"
[ "$status" = 0 ] || exit "$status"
if [ "$FULL" = 1 ]; then
  bash "$ROOT/scripts/sanitize.sh"
  bash "$ROOT/scripts/tsan.sh"
fi
