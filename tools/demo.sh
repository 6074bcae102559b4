#!/usr/bin/env bash
# The main job: set-up, build, then on lavapipe (no display needed) build the G1 surface of a
# shipped mesh, print its continuity report, and render it lit and with zebra stripes (plus the
# PN-triangle C0 baseline for comparison). Output: build/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
q=build/bin/quintess
out=build/demo
mesh=${1:-tests/data/meshes/loop_toroidal_tet.obj}
mkdir -p "$out"

echo "== Vulkan device"
$q info

echo
echo "== G1 quintic patches of $mesh"
$q g1 "$mesh" -o "$out/surface.qtp"
echo
echo "== Continuity report"
$q check "$out/surface.qtp"
$q check "$out/surface.qtp" --json > "$out/report.json"

echo
echo "== Headless renders (lavapipe)"
for shading in lit zebra; do
  $q render "$mesh" --patches g1 --shading "$shading" -o "$out/g1_$shading.png"
  $q render "$mesh" --patches pn --shading "$shading" -o "$out/pn_$shading.png"
done
$q render "$mesh" --patches flat --shading lit --mesh-edges -o "$out/flat_lit.png"
$q render "$mesh" --patches g1 --shading g1-error -o "$out/g1_g1-error.png"
$q render "$mesh" --patches pn --shading g1-error -o "$out/pn_g1-error.png"
echo "wrote: $(cd "$out" && ls *.png | tr '\n' ' ')"
echo "report: $out/report.json"
