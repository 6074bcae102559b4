#!/usr/bin/env bash
# Installs the build into a temporary prefix, then configures, builds and runs tests/consumer
# against it with find_package(quintess 0.1). Optional second argument: link flags of the
# consumer (a sanitizer build's -fsanitize flags, which its clients must link with too).
set -euo pipefail
build_dir=$1
link_flags=${2:-}
src_dir=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$src_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_EXE_LINKER_FLAGS="$link_flags" > "$work/configure.log"
cmake --build "$work/build" --parallel "$(nproc)" > "$work/build.log"
LD_LIBRARY_PATH="$work/prefix/lib:${LD_LIBRARY_PATH:-}" "$work/build/consumer"
# The pkg-config file describes the same library, at the prefix it was installed to, and a client
# built through it alone (its Cflags carry the C++ standard) runs.
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
pkg-config --modversion quintess
pc_prefix=$(pkg-config --variable=prefix quintess)
[ "$(cd "$pc_prefix" && pwd)" = "$(cd "$work/prefix" && pwd)" ] ||
  { echo "quintess.pc says prefix $pc_prefix, installed to $work/prefix" >&2; exit 1; }
pkg-config --cflags quintess | grep -q -- "-std=c++20" || { echo "quintess.pc Cflags lack -std=c++20" >&2; exit 1; }
# shellcheck disable=SC2046
c++ "$src_dir/main.cpp" -o "$work/pc_consumer" $(pkg-config --cflags --libs quintess) $link_flags
LD_LIBRARY_PATH="$work/prefix/lib:${LD_LIBRARY_PATH:-}" "$work/pc_consumer"
# The header shared with GLSL lives with the other public headers, not in the include root.
test -f "$work/prefix/include/quintess/quintess_shared.h" || { echo "missing include/quintess/quintess_shared.h" >&2; exit 1; }
test ! -e "$work/prefix/include/quintess_shared.h" || { echo "quintess_shared.h installed into the include root" >&2; exit 1; }
# The GLSL sources are installed for composition (shaders/CMakeLists.txt).
for f in quintess_shared.h quintess_buffers.glsl quintess_eval.glsl quintess_tess.glsl tess.tesc; do
  test -f "$work/prefix/share/quintess/shaders/$f" || { echo "missing share/quintess/shaders/$f" >&2; exit 1; }
done
# The installed CLI reports the project version.
version_out=$(LD_LIBRARY_PATH="$work/prefix/lib:${LD_LIBRARY_PATH:-}" "$work/prefix/bin/quintess" --version)
echo "$version_out"
grep -q "0\.1\.0" <<< "$version_out" || { echo "quintess --version does not print 0.1.0" >&2; exit 1; }
