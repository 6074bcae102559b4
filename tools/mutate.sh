#!/usr/bin/env bash
# Mutation testing of the core: applies each mutant of tools/mutants.txt alone to a copy of the
# tree, rebuilds its targets and runs its tests (docs/TESTING.md). Not part of CI: it is slow.
#   tools/mutate.sh --check                 every snippet still matches its file
#   tools/mutate.sh                         all mutants (the copy is <worktree>-mutants)
#   tools/mutate.sh --only g1 glsl.quotient_duv --resume
set -euo pipefail
exec python3 "$(dirname "$0")/mutate.py" "$@"
