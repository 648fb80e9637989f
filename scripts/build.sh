#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the dependencies (scripts/setup.sh) and builds into build/ (or $BUILD_DIR).
#
#   bash scripts/build.sh                    # everything but the tests (what `cmake --install` installs)
#   bash scripts/build.sh --tests            # everything, the tests too
#   bash scripts/build.sh [--tests] TARGET…  # only those targets (scripts/demo.sh: neuraltailor)
set -euo pipefail
cd "$(dirname "$0")/.."
tests=OFF
if [ "${1:-}" = "--tests" ]; then
  tests=ON
  shift
fi
targets=("$@")
if [ $tests = ON ]; then
  bash scripts/setup.sh --tests
else
  bash scripts/setup.sh
fi
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DNEURALTAILOR_BUILD_TESTS=$tests
if [ ${#targets[@]} -gt 0 ]; then
  cmake --build "$build" -j "${JOBS:-2}" --target "${targets[@]}"
else
  cmake --build "$build" -j "${JOBS:-2}"
fi
