#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
bash scripts/build.sh --tests
build=${BUILD_DIR:-build}
cd "$build"
ctest --output-on-failure -j "${JOBS:-2}"
# The tests that need neither LibTorch nor the simulator again, built with
# AddressSanitizer and UBSan; then, from the same build, the readers'
# fuzzers: a fixed seeded run each, and the inputs that once crashed them.
cd "$root"
bash scripts/sanitize.sh
FUZZ_RUNS=${FUZZ_RUNS:-50000} bash scripts/fuzz.sh
# A real one-node Slurm cluster: job arrays of run and synth against one process.
bash scripts/slurm_test.sh "$build/apps/neuraltailor"
