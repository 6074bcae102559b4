#!/usr/bin/env bash
# Configures and builds quintess (RelWithDebInfo) in ${QUINTESS_BUILD_DIR:-build}. Idempotent.
# Extra CMake options for the first configure: QUINTESS_CMAKE_ARGS.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${QUINTESS_BUILD_DIR:-build}
jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  # shellcheck disable=SC2086
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo ${QUINTESS_CMAKE_ARGS:-}
fi
cmake --build "$build_dir" -j "$jobs"
