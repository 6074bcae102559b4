#!/usr/bin/env bash
# Set-up, build, then the main job: report the Vulkan device and build + check a shipped sample.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
q=build/bin/quintess
out=build/demo
mkdir -p "$out"
echo "== Vulkan device"
$q info
