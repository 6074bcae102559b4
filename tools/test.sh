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
  # Lean, because CI builds it from scratch: no benchmarks (QUINTESS_SANITIZE also compiles at
  # -O1 -g1). The ASan/LSan/UBSan options, the LeakSanitizer suppressions (tools/lsan.supp,
  # external libraries only) and the preloaded no-op dlclose are test properties
  # (tests/CMakeLists.txt), so `ctest --test-dir build-asan` alone runs the same way.
  export QUINTESS_CMAKE_ARGS="-DQUINTESS_SANITIZE=ON -DQUINTESS_BUILD_BENCH=OFF ${QUINTESS_CMAKE_ARGS:-}"
fi
tools/setup.sh
QUINTESS_BUILD_DIR=$build_dir tools/build.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" "$@"
