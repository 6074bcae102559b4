#!/usr/bin/env bash
# The real-GPU check: run as it is on a machine with a GPU and its Vulkan driver. Builds (or
# reuses) build/, prints the device and driver, the lavapipe workarounds and whether this device
# needs them, runs the Vulkan test suites, the compute construction of a pose, and
# `quintess-bench --quick --json` on that device, and prints every figure. Under 8 minutes.
#   tools/gpu-check.sh [DEVICE]      DEVICE: index or name substring (QUINTESS_DEVICE); default:
#                                    the first non-CPU device, else whatever the runtime picks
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
if [ -n "${1:-}" ]; then
  export QUINTESS_DEVICE=$1
elif [ -z "${QUINTESS_DEVICE:-}" ]; then
  # the first device that is not a CPU implementation (lavapipe, SwiftShader)
  for i in 0 1 2 3; do
    name=$(QUINTESS_DEVICE=$i "$build_dir/bin/quintess" info 2>/dev/null | sed -n 's/^device: *//p' | head -1)
    [ -z "$name" ] && break
    case "$name" in *llvmpipe*|*lavapipe*|*SwiftShader*) ;; *) export QUINTESS_DEVICE=$i; break ;; esac
  done
fi
echo "QUINTESS_DEVICE=${QUINTESS_DEVICE:-<runtime default>}"
"$build_dir/bin/quintess" info

step "Vulkan test suites"
timeout 240 ctest --test-dir "$build_dir" -R "^(vk|Vulkan|Gpu|Tess|Render|Golden|Pose|GpuPose|PublicDraw)|vk_" --output-on-failure \
  -j "$(nproc)" 2>&1 | tail -40
tests_rc=${PIPESTATUS[0]}

step "driver workarounds on this device (needed here / applied; what each does where it is not needed)"
# driverWorkarounds (vk_context.h): needed by driver id or limits; those applied everywhere say
# what they cost elsewhere, and the steps below measure the one that could change the picture.
"$build_dir/bin/quintess" info | sed -n '/^workarounds/,$p'

step "lavapipe workaround: batched tessellated draws (the picture, and whether this driver needs them)"
# The batched public draw against the library renderer, and how far one unbatched draw of the
# same 1,848 patches is off here (lavapipe: ~22k pixels at level 7; a driver without the bug: 0).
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
timeout 180 "$build_dir/bin/quintess-bench" --quick --json --json-file "$build_dir/gpu-check-bench.json" 2>&1 | tail -60
bench_rc=${PIPESTATUS[0]}
[ -f "$build_dir/gpu-check-bench.json" ] && cat "$build_dir/gpu-check-bench.json"

step "done: tests rc=$tests_rc, bench rc=$bench_rc"
[ "$tests_rc" -eq 0 ] && [ "$bench_rc" -eq 0 ]
