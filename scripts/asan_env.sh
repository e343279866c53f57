# Sourced by scripts/fuzz.sh and scripts/sanitize.sh: the one sanitizer build (clang-14,
# AddressSanitizer + UndefinedBehaviorSanitizer, libFuzzer coverage instrumentation) in
# build-asan/, and the sanitizers' run-time options. The scene assets are a copy of the main build's
# (asan_copy_assets), made by the Release binaries: the sanitized ones would take minutes to bake them.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export CCACHE_BASEDIR="$ROOT"
ASAN_BUILD="$ROOT/build-asan"
asan_configure() {
  local san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S "$ROOT" -B "$ASAN_BUILD" -DBENDRT_FUZZ=ON -DBENDRT_ASSETS=OFF -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$san -fsanitize=fuzzer-no-link" -DCMAKE_EXE_LINKER_FLAGS="$san" >/dev/null
}
asan_copy_assets() {
  rm -rf "$ASAN_BUILD/scenes/assets" && mkdir -p "$ASAN_BUILD/scenes" &&
    cp -r "$ROOT/build/scenes/assets" "$ASAN_BUILD/scenes/assets"
}
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$ROOT/fuzz/lsan.supp"
