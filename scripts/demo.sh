#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs, builds, and runs the default job on the shipped examples into out/examples.
# Builds only the neuraltailor command and the libraries it loads (no tests).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh neuraltailor
build=${BUILD_DIR:-build}
"$build/apps/neuraltailor" run configs/neuraltailor.yaml --input examples --output out/examples "$@"
echo "results: out/examples (one folder per input: specification.json, pattern.svg, pattern.dxf, panels.obj, attention.ply, summary.json; run_report.json lists them)"
