#!/usr/bin/env bash
# Builds aip from scratch-or-incrementally with clang, warnings as errors and AddressSanitizer +
# UndefinedBehaviorSanitizer, runs every test, then fuzzes the front end for a minute. This is
# the README's test command and CI's.
set -euo pipefail
cd "$(dirname "$0")/.."
# clang builds the tests (with libFuzzer's runtime, so that one build serves the fuzzer too) and
# clang-tidy checks the sources; g++ builds the README's first command.
scripts/install-deps.sh clang-14 libclang-rt-14-dev clang-tidy-14
cxx=$(command -v clang++-14 || command -v clang++)
build=${AIP_TEST_BUILD_DIR:-build-test}
jobs=$(nproc)
# -O1 -g1: the sanitizers' usual optimisation and line tables for their reports, at a fraction of
# the compile time of -O2 -g; no NDEBUG, so the libraries' own assertions are checked too. The
# fuzzer's coverage instrumentation goes on the library (AIP_BUILD_FUZZERS).
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO='-O1 -g1' \
  -DAIP_WERROR=ON -DAIP_SANITIZE='address;undefined' -DAIP_BUILD_FUZZERS=ON -DAIP_BUILD_PYTHON=ON >/dev/null
cmake --build "$build" -j"$jobs"
# The curated clang-tidy checks (.clang-tidy) over the engine, grammar and tools, on this build's
# compile commands; a finding fails the test command.
scripts/tidy.sh "$build"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 600
# The .aip front end under libFuzzer, briefly, from the seeds alone (docs/fuzzing.md), in the
# same build.
AIP_FUZZ_FRESH=1 AIP_FUZZ_BUILD_DIR="$build" scripts/fuzz.sh "${AIP_FUZZ_SECONDS:-60}"
