#!/usr/bin/env bash
# Builds the libFuzzer targets with Debian's clang in build-fuzz/ and runs each for a few seconds
# (default 10; `tools/fuzz.sh 600` for a longer run) on its seed corpus in tests/fuzz/corpus/.
# Crashes are written to build-fuzz/crashes/; turn each into a regression test.
# `tools/fuzz.sh --ci` runs a fixed number of inputs from a fixed seed instead: deterministic, so
# CI fails only on a real regression, never on the luck of the draw.
set -euo pipefail
cd "$(dirname "$0")/.."
mode_args=()
if [ "${1:-}" = "--ci" ]; then
  mode_args=(-seed=1 -runs=30000)
  seconds=0
else
  seconds=${1:-10}
  mode_args=(-max_total_time="$seconds")
fi
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (apt-get install clang)" >&2
  exit 2
fi
if [ ! -f build-fuzz/CMakeCache.txt ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DQUINTESS_FUZZ=ON -DQUINTESS_BUILD_TESTS=OFF -DQUINTESS_BUILD_SAMPLES=OFF -DQUINTESS_BUILD_BENCH=OFF \
    "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" >/dev/null
else
  cmake build-fuzz >/dev/null # pick up new targets
fi
targets=$(cd tests/fuzz && ls fuzz_*.cpp | sed 's/\.cpp$//')
cmake --build build-fuzz -j "$(nproc)" --target $targets
mkdir -p build-fuzz/crashes
status=0
for t in $targets; do
  corpus=tests/fuzz/corpus/${t#fuzz_}
  work=build-fuzz/corpus/${t#fuzz_}
  if [ "$seconds" = 0 ]; then work=$(mktemp -d); fi # --ci: the seed corpus only
  mkdir -p "$work"
  echo "fuzz: $t ${mode_args[*]}"
  if ! build-fuzz/bin/$t "${mode_args[@]}" -max_len=65536 -rss_limit_mb=2048 \
       -artifact_prefix=build-fuzz/crashes/$t- "$work" "$corpus" > build-fuzz/$t.log 2>&1; then
    echo "fuzz: $t FAILED (see build-fuzz/$t.log and build-fuzz/crashes/)" >&2
    tail -30 build-fuzz/$t.log >&2
    status=1
  else
    tail -1 build-fuzz/$t.log
  fi
done
exit $status
