#!/usr/bin/env bash
# Runs every `$ ...` example line of docs/CLI.md, in order, in a scratch directory whose tests/
# is the repository's tests folder, with the built quintess first on PATH. Any failing example
# fails the test, so the reference cannot rot.
set -euo pipefail
repo=$1
bin_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$repo/tests" "$work/tests"
export PATH="$bin_dir:$PATH"
cd "$work"
count=0
while IFS= read -r line; do
  cmd=${line#\$ }
  echo "+ $cmd"
  if ! bash -c "$cmd" > out.txt 2>&1; then
    echo "example failed: $cmd" >&2
    cat out.txt >&2
    exit 1
  fi
  count=$((count + 1))
done < <(grep '^\$ ' "$repo/docs/CLI.md")
[ "$count" -ge 10 ] || { echo "only $count examples found in docs/CLI.md" >&2; exit 1; }
echo "$count examples ran"
