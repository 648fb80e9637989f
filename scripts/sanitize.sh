#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the libraries and the tests that need neither LibTorch nor the
# synthetic generator (garment/, pipeline/, stages/, the command and the
# plugins) with clang, AddressSanitizer and UBSan, into the fuzzers' build
# folder (build-fuzz/, the same flags: one build for both), and runs those
# tests. Any memory error, leak or undefined behaviour fails its test.
#
#   bash scripts/sanitize.sh
#
# The networks and the simulator are not in this build: LibTorch from Debian
# is not built with the sanitizers, and the simulator's tests take too long
# under them for every CI run.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FUZZ_BUILD_DIR:-build-fuzz}
bash scripts/setup.sh
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNEURALTAILOR_FUZZ=ON \
  -DNEURALTAILOR_WITH_TORCH=OFF -DNEURALTAILOR_WITH_SYNTH=OFF -DNEURALTAILOR_BUILD_TESTS=ON > /dev/null
cmake --build "$build" -j "${JOBS:-2}"
# Leaks inside libraries built without the sanitizers are theirs to fix.
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan_suppressions.txt:print_suppressions=0"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
ctest --output-on-failure -j "${JOBS:-2}"
