#!/usr/bin/env bash
# Builds aip from scratch-or-incrementally with warnings as errors and AddressSanitizer +
# UndefinedBehaviorSanitizer, then runs every test. This is the README's test command and CI's.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${AIP_TEST_BUILD_DIR:-build-test}
jobs=$(nproc)
# -O1 -g1: the sanitizers' usual optimisation and line tables for their reports, at half the compile
# time of -O2 -g; no NDEBUG, so the libraries' own assertions are checked too.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO='-O1 -g1' -DAIP_WERROR=ON \
  -DAIP_SANITIZE='address;undefined' >/dev/null
cmake --build "$build" -j"$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 600
# The .aip front end under libFuzzer, briefly, from the seeds alone (docs/fuzzing.md).
AIP_FUZZ_FRESH=1 AIP_FUZZ_BUILD_DIR="$build-fuzz" scripts/fuzz.sh "${AIP_FUZZ_SECONDS:-60}"
