# Sourced by the other scripts: what they share.
#   ROOT            the checkout
#   BENDRT_DATA     where setup.sh extracts Debian packages as test data ($BENDRT_CACHE_DIR, default
#                   ${XDG_CACHE_HOME:-~/.cache}/bendrt; CMake's BENDRT_DATA_DIR defaults to the same)
#   CCACHE_BASEDIR  the checkout: ccache keys paths relative to it, so another clone (CI's) reuses
#                   this one's objects
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BENDRT_DATA="${BENDRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/bendrt}"
export CCACHE_BASEDIR="$ROOT"

# The tests over 10 s in Release (BTF bakes, learned banks, the mask evaluations, the
# cluster), which repeat at large sizes what the others exercise: run by `test.sh --full` only.
SLOW_TESTS='StrokeMaskBtf\.BakedMaterialAgainstTheMatgenMask|CortexSpotlight\.|StrokeMaskEvaluation\.|PatternSourceEvaluation\.|Slurm\.|BtfGroundTruth\.'
# What the quick run (test.sh) leaves to --full: the slow tests, and those that need what only
# the full set-up installs (chromium for the report page).
FULL_ONLY_TESTS="$SLOW_TESTS|Compare\.SphereDisagreesAtGrazingAnglesAndTheReportLoadsInChromium|Studio\.browser"
# The tests left out under every sanitizer (3-15x slower there): the slow ones, and those over 3 s
# in Release that repeat at large sizes (dense solves, bakes, learned banks) code the others
# exercise. Kept under ASan although it takes 10 s: Parser.EveryProjectSceneParsesAndLoads.
SANITIZER_SLOW_TESTS="$SLOW_TESTS|Studio\.browser|BtfBake\.ReliefShadows|CortexCli\.LearnBank|CortexOperators\.BandpassLearnsBend|CortexOperators\.EdgeKernelIsTheMean|AppProp\.NystromWithEveryTexel"

# cmake_configure BUILD_DIR [CMAKE_ARGS...]: Ninja for a new build tree; an existing one keeps the
# generator it was made with.
cmake_configure() {
  local dir="$1" gen=()
  shift
  [ -f "$dir/CMakeCache.txt" ] || gen=(-G Ninja)
  cmake -S "$ROOT" -B "$dir" "${gen[@]}" "$@" >/dev/null
}

# configure_main_build: the Release build in build/.
configure_main_build() { cmake_configure "$ROOT/build" -DCMAKE_BUILD_TYPE=Release; }

# print_slowest BUILD_DIR: the ten slowest tests of the last ctest run there. The last step reads
# all its input: `head` would close the pipe early, and sort's SIGPIPE (141) fails the pipeline
# under pipefail once the list outgrows one write.
print_slowest() {
  echo "The ten slowest tests:"
  awk '/^[0-9]+\/[0-9]+ Testing: /{sub(/^[0-9]+\/[0-9]+ Testing: /, ""); name=$0}
       /^Test time = /{printf "%8.2f s  %s\n", $4, name}' "$1/Testing/Temporary/LastTest.log" | sort -rn | awk 'NR <= 10'
}

# sanitizer_configure BUILD_DIR COMPILE_FLAGS LINK_FLAGS [CMAKE_ARGS...]: a clang-14 build at -O1
# with line tables, linking executables with LINK_FLAGS, no asset generation (copy_assets), and the
# main build's RGB-to-spectrum tables when it has them (fitting them under a sanitizer takes minutes).
sanitizer_configure() {
  local dir="$1" compile="$2" link="$3"
  shift 3
  cmake_configure "$dir" -DBENDRT_ASSETS=OFF -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$compile" -DCMAKE_EXE_LINKER_FLAGS="$link" -DBENDRT_PYTHON=OFF \
    -DBENDRT_FITTED_SPECTRUM_TABLES="$ROOT/build/generated/rgb_spectrum_tables.bin" "$@"
}

# copy_assets BUILD_DIR: the main build's scene assets into BUILD_DIR/scenes/assets, made by the
# Release binaries (the sanitized ones would take minutes to bake them).
copy_assets() {
  rm -rf "$1/scenes/assets" && mkdir -p "$1/scenes" && cp -r "$ROOT/build/scenes/assets" "$1/scenes/assets"
}
