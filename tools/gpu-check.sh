#!/usr/bin/env bash
# The real-GPU check: run as it is on a machine with a GPU and its Vulkan driver. Builds (or
# reuses) build/, prints the device and driver, the lavapipe workarounds and whether this device
# needs them, runs the Vulkan test suites, the compute construction of a pose, and
# `quintess-bench --quick --json` on that device, and prints every figure. Under 8 minutes on a
# GPU; on lavapipe (2 cores) about 14.
#   tools/gpu-check.sh [DEVICE]      DEVICE: index or name substring (QUINTESS_DEVICE); default:
#                                    the library's choice, which prefers a GPU to a CPU device
# Works with or without lavapipe installed; nothing here needs network access when build/ exists.
set -uo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
build_dir=${QUINTESS_BUILD_DIR:-build}
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
step() { echo; echo "== $* ($(( $(date +%s) - start )) s)"; }

step "build"
if [ ! -x "$build_dir/bin/quintess" ]; then
  command -v cmake > /dev/null || tools/setup.sh
  QUINTESS_BUILD_DIR=$build_dir timeout 300 tools/build.sh > "$build_dir.gpu-check-build.log" 2>&1 ||
    { echo "build failed: $build_dir.gpu-check-build.log"; tail -20 "$build_dir.gpu-check-build.log"; exit 1; }
else
  cmake --build "$build_dir" -j "$(nproc)" > /dev/null 2>&1 || echo "(incremental rebuild failed; using the existing binaries)"
fi

step "devices"
command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
# The library prefers a discrete GPU, then an integrated or virtual one, then a CPU
# implementation (lavapipe, SwiftShader); DEVICE or QUINTESS_DEVICE overrides that.
[ -n "${1:-}" ] && export QUINTESS_DEVICE=$1
echo "QUINTESS_DEVICE=${QUINTESS_DEVICE:-<unset: the library chooses>}"
"$build_dir/bin/quintess" info --all
device_line=$("$build_dir/bin/quintess" info | sed -n 's/^device [0-9]*: //p' | head -1)
case "$device_line" in
  *"(CPU)") cpu_device=1 ;;
  *) cpu_device=0 ;;
esac
case "$device_line" in
  *llvmpipe*) lavapipe=1 ;;
  *) lavapipe=0 ;;
esac

step "Vulkan test suites (ctest -L vulkan)"
# A CPU device runs them in ~11 minutes on 2 cores; a GPU in a few. Golden images are
# lavapipe's bit-exact pictures: elsewhere they are left out here, and the renders are compared
# with each other and with the CPU by the other tests.
suite_limit=300
[ "$cpu_device" -eq 1 ] && suite_limit=2400
exclude=()
[ "$lavapipe" -eq 0 ] && exclude=(-E '^Golden\.')
[ "$lavapipe" -eq 0 ] && echo "(not lavapipe: the Golden.* tests, which compare with lavapipe's pictures, are left out)"
timeout "$suite_limit" ctest --test-dir "$build_dir" -L vulkan "${exclude[@]}" --output-on-failure \
  -j "$(nproc)" 2>&1 | tail -40
tests_rc=${PIPESTATUS[0]}
[ "$tests_rc" -eq 124 ] && echo "(the Vulkan test suites ran past ${suite_limit} s)"

step "driver workarounds on this device (needed here / applied; what each does where it is not needed)"
# driverWorkarounds (vk_context.h): needed by driver id or limits; those applied everywhere say
# what they cost elsewhere, and the steps below measure the one that could change the picture.
"$build_dir/bin/quintess" info | sed -n '/^workarounds/,$p'

step "lavapipe workaround: batched tessellated draws (the picture, and whether this driver needs them)"
# The batched public draw against the library renderer, and how far one unbatched draw of the
# same 1,848 patches is off here (lavapipe: ~22k pixels at level 7; a driver without the bug: 0).
# What batching costs in time is the bench's cull_batching_time_ratio, printed at the end.
timeout 120 "$build_dir/bin/test_render" --gtest_filter='PublicDraw.LargeMesh*' 2>&1 | grep -E 'figures|OK|FAILED'

step "compute construction of a pose (animate --device vulkan: GPU time per pose)"
pose_dir=$(mktemp -d)
for mesh in cgal_sphere966.obj cgal_cow.off; do
  # the rest mesh as its own pose, 8 times: the passes cost the same for any pose
  timeout 60 "$build_dir/bin/quintess" animate "tests/data/meshes/$mesh" \
    $(for _ in 1 2 3 4 5 6 7 8; do printf 'tests/data/meshes/%s ' "$mesh"; done) \
    -o "$pose_dir/${mesh%.*}%02d.qtp" --device vulkan 2>&1 | grep -v 'warning: pose'
done
rm -rf "$pose_dir"

step "bench --quick --json"
timeout 180 "$build_dir/bin/quintess-bench" --quick --json --json-file "$build_dir/gpu-check-bench.json" \
  > "$build_dir/gpu-check-bench.log" 2>&1
bench_rc=$?
[ "$bench_rc" -ne 0 ] && tail -20 "$build_dir/gpu-check-bench.log"
[ -f "$build_dir/gpu-check-bench.json" ] && cat "$build_dir/gpu-check-bench.json"

step "the workarounds' costs on this device (from the bench)"
# Batched against one unbatched vkCmdDraw of the same framed mesh (1 = free; lavapipe needs it),
# and whether the library batches on this device (CPU devices only).
[ -f "$build_dir/gpu-check-bench.json" ] &&
  grep -oE '"cull_(mesh|patches|level|batched_draws|unbatched_draw_ms|none_draw_ms|batching_time_ratio|unbatched_vertex_ratio|library_batches)": *[^,}]*' \
    "$build_dir/gpu-check-bench.json"

step "done: tests rc=$tests_rc, bench rc=$bench_rc"
[ "$tests_rc" -eq 0 ] && [ "$bench_rc" -eq 0 ]
