#!/usr/bin/env bash
# Runs every `$ ...` example line of docs/CLI.md, in order, in a scratch directory whose tests/
# is the repository's tests folder, with the built quintess first on PATH. Any failing example
# fails the test, so the reference cannot rot; after the examples below, a check of what they
# printed or wrote runs too (values, not only the exit status), and an example that a check names
# but CLI.md no longer has fails the test as well.
set -euo pipefail
repo=$1
bin_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$repo/tests" "$work/tests"
export PATH="$bin_dir:$PATH"
cd "$work"

# Helpers of the checks: the example's output is out.txt.
has() { grep -Eq -- "$1" out.txt || { echo "expected a line matching '$1'" >&2; return 1; }; }
# The value after KEY in `quintess check` text output is at most MAX.
at_most() { awk -v k="$1" -v m="$2" '$1 == k { found = 1; if ($2 + 0 > m + 0) bad = 1 }
  END { exit !(found && !bad) }' out.txt || { echo "$1 not <= $2" >&2; return 1; }; }
# Columns per line of FILE, and its line count.
shape() { awk -v n="$2" -v c="$3" 'NF != c { bad = 1 } END { exit !(NR == n && !bad) }' "$1" ||
  { echo "$1: expected $2 lines of $3 columns" >&2; return 1; }; }
# Two eval outputs agree to TOL in every column.
close() { paste -d' ' "$1" "$2" | awk -v t="$3" '{ h = NF / 2; for (i = 1; i <= h; ++i)
  { d = $i - $(i + h); if (d < 0) d = -d; if (d > t) bad = 1 } } END { exit bad }' ||
  { echo "$1 and $2 differ by more than $3" >&2; return 1; }; }
# Width and height of a PNG (the IHDR chunk).
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%dx%d", $3 * 256 + $4, $7 * 256 + $8 }'; }
is_png() { [ "$(png_size "$1")" = "$2" ] || { echo "$1 is $(png_size "$1"), expected $2" >&2; return 1; }; }
# A closed mesh of genus G written by tessellate: V - E + F = 2 - 2G with E = 3F / 2.
closed_obj() { awk -v g="$2" '/^v /{ v++ } /^f /{ f++ } END { exit !(f > 0 && v == f / 2 + 2 - 2 * g) }' "$1" ||
  { echo "$1 is not a closed genus-$2 triangle mesh" >&2; return 1; }; }

declare -A check=(
  ["quintess info"]="has '^device 0: ' && has 'tessellationShader +yes / yes'"
  ["quintess g1 tests/data/meshes/loop_toroidal_tet.obj -o tet.qtp"]="has '^wrote 72 patches to tet.qtp: .* 0 X vertices'"
  ["quintess g1 tests/data/wild/repair/near_duplicate_vertices.obj -o welded.qtp --weld 1e-6"]="has '^wrote 18 patches' && has '^repaired: 20 vertices welded'"
  ["! quintess g1 tests/data/wild/assimp/Wuson.off -o strict.qtp --strict"]="has 'non-manifold \\(bowtie\\) vertex 899' && [ ! -e strict.qtp ]"
  ["quintess animate tests/data/meshes/loop_xord_interior.obj tests/data/meshes/loop_xord_interior.obj tests/data/meshes/loop_xord_interior.obj -o xord_f%03d.qtp"]="cmp xord_f000.qtp xord_f001.qtp"
  ["quintess bb tests/data/bb/torus.json -o torus.qtp"]="has '^32 surface patches from a 8 x 4 grid \\(u closed, v closed\\)'"
  ["quintess check tet.qtp"]="has '^G1 quintic triangle patches: 72' && at_most g1_max_angle_rad 1e-12 && at_most c0_max_gap 1e-15 && at_most interp_max_error 0"
  ["quintess check torus.qtp --json"]="has '\"c2_max_jump\": 0.0' && has '\"min_denominator\": 1.0'"
  ["quintess eval tet.qtp --coords coords.txt --derivatives 2"]="shape out.txt 2 18 && has '^1 -1 -1 '"
  ["quintess eval torus.qtp --coords coords.txt --device vulkan"]="cp out.txt gpu.txt && quintess eval torus.qtp --coords coords.txt > cpu.txt && shape gpu.txt 2 3 && close gpu.txt cpu.txt 1e-6"
  ["quintess eval octahedron_uv.qtp --coords coords.txt --attributes"]="shape out.txt 2 9 && has ' 0.5 0 1 1 0 1\$'"
  ["quintess tessellate tet.qtp --level 6 -o tet_tess.obj"]="closed_obj tet_tess.obj 3 && has 'level 6, 2624 vertices, 5256 triangles'"
  ["quintess tessellate torus.qtp --adaptive 12 -o torus_tess.ply"]="grep -q '^element face ' torus_tess.ply && [ \$(awk '/^element vertex/{ print \$3 }' torus_tess.ply) -eq \$(( \$(awk '/^element face/{ print \$3 }' torus_tess.ply) / 2 )) ]"
  ["quintess render tet.qtp --size 320x240 --shading zebra -o tet_zebra.png"]="is_png tet_zebra.png 320x240 && has '72 patches, 320x240, zebra' && { ! grep -q llvmpipe out.txt || { quintess render tet.qtp --size 256x192 --shading zebra -o golden_size.png > /dev/null && quintess diff golden_size.png tests/data/golden/llvmpipe/toroidal_tet_g1_zebra.png --threshold 4; }; }"
  ["quintess render tests/data/bb/torus.json --size 320x240 --shading mean-curvature --wireframe -o torus_h.png"]="is_png torus_h.png 320x240 && has '^curvature map range: -2\\.3[0-9]* \\.\\. 0\\.67'"
  ["quintess render tests/data/wild/gltf/node_transforms.gltf --size 160x120 -o nodes.png"]="is_png nodes.png 160x120 && has '12 patches'"
  ["quintess diff tet_zebra.png tet_zebra.png --threshold 0"]="has '^same: 0 of 76800 pixels'"
)

count=0
checked=0
declare -A seen=()
while IFS= read -r line; do
  cmd=${line#\$ }
  echo "+ $cmd"
  if ! bash -c "$cmd" > out.txt 2>&1; then
    echo "example failed: $cmd" >&2
    cat out.txt >&2
    exit 1
  fi
  if [ -n "${check[$cmd]+x}" ]; then
    if ! (eval "${check[$cmd]}"); then
      echo "example's check failed: $cmd" >&2
      echo "  check: ${check[$cmd]}" >&2
      cat out.txt >&2
      exit 1
    fi
    seen[$cmd]=1
    checked=$((checked + 1))
  fi
  count=$((count + 1))
done < <(grep '^\$ ' "$repo/docs/CLI.md")
[ "$count" -ge 10 ] || { echo "only $count examples found in docs/CLI.md" >&2; exit 1; }
for cmd in "${!check[@]}"; do
  [ -n "${seen[$cmd]+x}" ] || { echo "a check names an example docs/CLI.md no longer has: $cmd" >&2; exit 1; }
done
echo "$count examples ran, $checked of them with a check of their values"
