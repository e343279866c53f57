# Sourced by scripts/tsan.sh: the ThreadSanitizer build (clang-14, build-tsan/) and its run-time
# options. Its scene assets are a copy of the main build's, like the ASan build's.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
TSAN_BUILD="$ROOT/build-tsan"
tsan_configure() {  # tsan_configure [CMAKE_ARGS...]
  local san="-fsanitize=thread -fno-omit-frame-pointer"
  sanitizer_configure "$TSAN_BUILD" "$san" "$san" -DCMAKE_MODULE_LINKER_FLAGS="$san" "$@"
}
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$ROOT/scripts/tsan.supp"
