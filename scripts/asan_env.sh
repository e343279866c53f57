# Sourced by scripts/fuzz.sh and scripts/sanitize.sh: the one sanitizer build (clang-14,
# AddressSanitizer + UndefinedBehaviorSanitizer, libFuzzer coverage instrumentation) in
# build-asan/, and the sanitizers' run-time options. Its scene assets are a copy of the main
# build's (copy_assets, scripts/common.sh).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ASAN_BUILD="$ROOT/build-asan"
asan_configure() {
  local san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  sanitizer_configure "$ASAN_BUILD" "$san -fsanitize=fuzzer-no-link" "$san" -DBENDRT_FUZZ=ON
}
# intercept_tls_get_addr=0: clang-14's __tls_get_addr interceptor takes a dynamic TLS block that
# happens to sit 16 bytes past a page boundary for a pre-2.25 glibc header and reads the two words
# before it as an address and a length; LeakSanitizer's stop-the-world tracer then dies with
# "Tracer caught signal 11" on the way out of a process that leaked nothing (a CI failure of
# MaskCli.WritesTheMaskAndEveryStageImage). Fixed upstream after LLVM 16.
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1:abort_on_error=0:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$ROOT/fuzz/lsan.supp"
