# Sourced by scripts/tsan.sh: the ThreadSanitizer build (clang-14, build-tsan/) and its run-time
# options. Its scene assets are a copy of the main build's, like the ASan build's.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export CCACHE_BASEDIR="$ROOT"
TSAN_BUILD="$ROOT/build-tsan"
tsan_configure() {
  local san="-fsanitize=thread -fno-omit-frame-pointer"
  cmake -S "$ROOT" -B "$TSAN_BUILD" -DBENDRT_ASSETS=OFF -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="$san" -DCMAKE_MODULE_LINKER_FLAGS="$san" >/dev/null
}
tsan_copy_assets() {
  rm -rf "$TSAN_BUILD/scenes/assets" && mkdir -p "$TSAN_BUILD/scenes" &&
    cp -r "$ROOT/build/scenes/assets" "$TSAN_BUILD/scenes/assets"
}
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$ROOT/scripts/tsan.supp"
