#!/usr/bin/env bash
# Set-up, build, and run every test through ctest (lavapipe, validation layers on).
#   tools/test.sh                 the test suite in build/
#   tools/test.sh --sanitize      the same suite built with ASan+UBSan in build-asan/ (leak-free)
# Extra arguments go to ctest (e.g. -R g1).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=build
if [ "${1:-}" = "--sanitize" ]; then
  shift
  build_dir=build-asan
  export QUINTESS_CMAKE_ARGS="-DQUINTESS_SANITIZE=ON -DQUINTESS_BUILD_BENCH=OFF ${QUINTESS_CMAKE_ARGS:-}"
  # Leaks inside the Vulkan loader and the lavapipe driver (LLVM) are not ours: suppress them by
  # library, everything in quintess must be leak-free.
  export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
fi
tools/setup.sh
QUINTESS_BUILD_DIR=$build_dir tools/build.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" "$@"
