#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the libraries and every test with clang, AddressSanitizer and UBSan
# into the fuzzers' build folder (build-fuzz/, the same flags: one build for
# both), and runs the tests. Any memory error, leak or undefined behaviour
# fails its test.
#
#   bash scripts/sanitize.sh
#
# Debian's LibTorch, PCL and the other libraries are not built with the
# sanitizers: what they do inside is not checked, what our code does with
# them is. Left out, for time: the tests that drape for minutes under the
# sanitizers (about 25 times slower there): the training and dataset smoke
# tests and the re-draping fit check, its stage tests and its command test
# (Command.TheFitCheck..., 70 s there; about 11 of the 14 minutes the whole
# suite takes here), and of post.fallback's, which drape too, the command
# test and the stage tests of a pattern kept, of `closest` and of the
# second opinions (some 27 drapes; the stage test of a pattern replaced and
# that of a later second opinion stay: they run the replacement), the
# command test of a tee over trousers through the default pipeline
# (Command.TheOutfitModelReadsATeeOverTrousers: 590 s there, 14 s here, its
# fallbacks drape several times), and the examples
# through the default pipeline, which fit-checks them (the same examples
# through the networks alone, examples_e2e_fast, stay).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FUZZ_BUILD_DIR:-build-fuzz}
bash scripts/setup.sh --tests
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNEURALTAILOR_FUZZ=ON \
  -DNEURALTAILOR_WITH_TORCH=ON -DNEURALTAILOR_WITH_SYNTH=ON -DNEURALTAILOR_BUILD_TESTS=ON > /dev/null
cmake --build "$build" -j "${JOBS:-2}"
# Leaks inside libraries built without the sanitizers are theirs to fix.
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan_suppressions.txt:print_suppressions=0"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
ctest --output-on-failure -j "${JOBS:-2}" -E '^(synth_smoke|train_smoke|examples_e2e$|Refit\.APattern(DrapesClose|ThatCannotBeSewn)|Refit\.AGarmentFromAScannersFrame.*|Fallback\.(APatternThatSewsIsKept|Closest|MoreSecondOpinions).*|Command\.TheFitCheck.*|Command\.TheOutfitModelReadsATeeOverTrousers|Command\.APatternThatCannotBeSewn.*)' 
