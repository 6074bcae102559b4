#!/usr/bin/env bash
# Configures and builds quintess in build/ (Release with debug info). Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo ${QUINTESS_CMAKE_ARGS:-}
fi
cmake --build build -j "$jobs"
