#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the built tree to a prefix, builds plugin_project against it as an
# outside author would, and runs the installed command with that plugin.
set -euo pipefail
build=$1 work=$2 data=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
plugin="$work/build/libneuraltailor_stage_scale_truth.so"
test -f "$plugin"
cat > "$work/c.yaml" <<YAML
plugins: [$plugin]
pipeline:
  - stage: io.load_scan
  - stage: my.scale_truth
    with: {factor: 2}
  - stage: io.write_pattern
    with: {formats: [json]}
YAML
"$work/prefix/bin/neuraltailor" run "$work/c.yaml" --input "$data/scans/skirt_sample" --output "$work/out" --quiet
# The truth's vertex (25, 0) of panel "front" must come out doubled.
grep -q '50' "$work/out/skirt_sample_sim/specification.json"
python3 - "$work/out/skirt_sample_sim/specification.json" <<'PY'
import json, sys
spec = json.load(open(sys.argv[1]))
v = spec["pattern"]["panels"]["front"]["vertices"]
assert abs(v[1][0] - 50.0) < 1e-9 and abs(v[2][1] - 100.0) < 1e-9, v
PY
# And through NEURALTAILOR_PLUGIN_PATH, listed by the installed command.
NEURALTAILOR_PLUGIN_PATH="$work/build" "$work/prefix/bin/neuraltailor" stages | grep -q '^my.scale_truth'
echo "out-of-tree plugin: ok"
