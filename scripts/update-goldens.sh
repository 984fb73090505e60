#!/usr/bin/env bash
# Rewrites the expected output of every golden case of aipc from the current build: the cases of
# tests/cli/aipc, the matrix of tests/cli/matrix (written afresh) and the REPL sessions.
# Usage: scripts/update-goldens.sh [BUILD_DIR]   (default: build). Review `git diff` afterwards.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
aipc="$build/tools/aipc/aipc"
[ -x "$aipc" ] || { echo "update-goldens: no $aipc; build first" >&2; exit 1; }
for args in tests/cli/aipc/*.args; do
  cmake -DPROGRAM="$PWD/$aipc" -DCASE="$PWD/${args%.args}" -DUPDATE=1 -P tests/cli/golden.cmake
done
if [ -x tests/cli/repl/update.sh ]; then tests/cli/repl/update.sh "$build"; fi
# The matrix of the shipped procedures: every example, agent and target (tests/cli/matrix.cmake).
cmake -DPROGRAM="$PWD/$aipc" -DSOURCE="$PWD" -DMODE=update -P tests/cli/matrix.cmake
