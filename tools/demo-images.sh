#!/bin/bash
# Renders the README pictures (docs/images/*.png) with `quintess render` on lavapipe or any
# Vulkan device: a real mesh as the flat input, as PN triangles (C0) and as G1 quintic patches,
# each lit and with reflection lines (zebra), plus the G1-error heat map of PN vs G1, and the
# attribute test octahedron textured, with its UV checker (its equator is a UV seam) and
# displaced by a height map of bumps.
#   tools/demo-images.sh [BUILD_DIR]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
q=$build/bin/quintess
mesh=$root/tests/data/meshes/loop_toroidal_tet.obj
out=$root/docs/images
mkdir -p "$out"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
common=(--size 480x360 --msaa 4 --yaw 35 --pitch 25)
for kind in flat pn g1; do
  "$q" render "$mesh" --patches "$kind" -o "$out/toroidal_tet_${kind}_lit.png" "${common[@]}"
  "$q" render "$mesh" --patches "$kind" -o "$out/toroidal_tet_${kind}_zebra.png" "${common[@]}" --shading zebra
done
for kind in pn g1; do
  "$q" render "$mesh" --patches "$kind" -o "$out/toroidal_tet_${kind}_g1_error.png" "${common[@]}" --shading g1-error
done
attr=$root/tests/data/attributes
"$q" render "$attr/octahedron_uv.obj" --texture "$attr/texture_quadrants.png" -o "$out/octahedron_textured.png" \
  --size 360x270 --msaa 4 --yaw 35 --pitch 25
"$q" render "$attr/octahedron_uv.obj" --shading uv -o "$out/octahedron_uv_checker.png" --size 360x270 --msaa 4 \
  --yaw 35 --pitch 25
"$q" render "$attr/octahedron_uv.obj" --displace "$attr/height_bumps.png" --displace-scale 0.12 --level 31 \
  -o "$out/octahedron_displaced.png" --size 360x270 --msaa 4 --yaw 35 --pitch 25
ls -l "$out"
