#!/usr/bin/env bash
# Runs the curated clang-tidy checks (.clang-tidy) over the engine, grammar and tools sources, two
# translation units at a time, with the build's compile_commands.json; any finding fails the run.
# Usage: scripts/tidy.sh [BUILD_DIR]   (default: build; a tree that has been built, since sources
# include files the build generates). scripts/test.sh runs it after its build.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scripts/install-deps.sh clang-tidy-14
if [ ! -f "$build/compile_commands.json" ]; then
  echo "tidy.sh: no $build/compile_commands.json: configure and build first (cmake -S . -B $build)" >&2
  exit 1
fi
root=$(pwd -P | sed 's/[]\\.*^$()+?{}|[]/\\&/g')  # as a regular expression
start=$(date +%s)
# -quiet drops clang-tidy's counts of suppressed warnings; the findings, each an error through
# .clang-tidy's WarningsAsErrors, are printed with their source line.
status=0
run-clang-tidy-14 -p "$build" -j2 -quiet "^$root/(engine|grammar|tools)/" >"$build/tidy.log" 2>&1 || status=$?
# run-clang-tidy always asks for colours: strip them, and the lines that only say what ran.
sed 's/\x1b\[[0-9;]*m//g' "$build/tidy.log" |
  grep -v '^clang-tidy-14 \|^[0-9]* warnings\? generated\.$\|^Suppressed \|^Use -header-filter\|^$' || true
echo "tidy.sh: $(grep -c '^clang-tidy-14 ' "$build/tidy.log") files in $(( $(date +%s) - start )) s:" \
     "$([ "$status" -eq 0 ] && echo clean || echo "findings (full log: $build/tidy.log)")" >&2
exit "$status"
