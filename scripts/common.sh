# Sourced by the other scripts: what they share.
#   ROOT            the checkout
#   BENDRT_DATA     where setup.sh extracts Debian packages as test data ($BENDRT_CACHE_DIR, default
#                   ${XDG_CACHE_HOME:-~/.cache}/bendrt; CMake's BENDRT_DATA_DIR defaults to the same)
#   CCACHE_BASEDIR  the checkout: ccache keys paths relative to it, so another clone (CI's) reuses
#                   this one's objects
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BENDRT_DATA="${BENDRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/bendrt}"
export CCACHE_BASEDIR="$ROOT"

# The tests left out under every sanitizer (3-15x slower there): those over 9 s in the Release run,
# which repeat at large sizes (bakes, learned banks, dense solves, the cluster) code the others
# exercise. Kept under ASan although it takes 10 s: Parser.EveryProjectSceneParsesAndLoads.
SANITIZER_SLOW_TESTS='StrokeMaskBtf\.BakedMaterialAgainstTheMatgenMask|CortexSpotlight\.|StrokeMaskEvaluation\.|Slurm\.|BtfGroundTruth\.|BtfBake\.ReliefShadows|CortexCli\.LearnBank|CortexOperators\.BandpassLearnsBend|CortexOperators\.EdgeKernelIsTheMean|AppProp\.NystromWithEveryTexel'

# sanitizer_configure BUILD_DIR COMPILE_FLAGS LINK_FLAGS [CMAKE_ARGS...]: a clang-14 build at -O1
# with line tables, linking executables with LINK_FLAGS, no asset generation (copy_assets).
sanitizer_configure() {
  local dir="$1" compile="$2" link="$3"
  shift 3
  cmake -S "$ROOT" -B "$dir" -DBENDRT_ASSETS=OFF -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$compile" -DCMAKE_EXE_LINKER_FLAGS="$link" "$@" >/dev/null
}

# copy_assets BUILD_DIR: the main build's scene assets into BUILD_DIR/scenes/assets, made by the
# Release binaries (the sanitized ones would take minutes to bake them).
copy_assets() {
  rm -rf "$1/scenes/assets" && mkdir -p "$1/scenes" && cp -r "$ROOT/build/scenes/assets" "$1/scenes/assets"
}
