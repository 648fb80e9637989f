#!/usr/bin/env bash
# Installs, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build=${BUILD_DIR:-build}
cd "$build"
ctest --output-on-failure -j "${JOBS:-2}"
