#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the libFuzzer targets (fuzz/: the scan readers, specification.json,
# pipeline YAML, model.json) with clang, AddressSanitizer and UBSan into build-fuzz/, and
# runs each for SECONDS (default 30) from a seed corpus of the repository's
# own files. Inputs that once crashed a reader (fuzz/regressions/<target>/)
# are run first. A crash leaves its input in build-fuzz/artifacts/ and fails.
#
#   bash scripts/fuzz.sh          # 30 s each
#   bash scripts/fuzz.sh 600      # 10 minutes each
#   FUZZ_RUNS=50000 bash scripts/fuzz.sh   # a fixed count of inputs from seed 1,
#                                          # the same every time (what CI runs)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build=${FUZZ_BUILD_DIR:-build-fuzz}
bash scripts/setup.sh --tests
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNEURALTAILOR_FUZZ=ON \
  -DNEURALTAILOR_WITH_TORCH=ON -DNEURALTAILOR_WITH_SYNTH=ON -DNEURALTAILOR_BUILD_TESTS=ON > /dev/null
targets=(fuzz_scan fuzz_specification fuzz_config fuzz_model)
cmake --build "$build" -j "${JOBS:-2}" --target "${targets[@]}"

corpus=$build/corpus
artifacts=$build/artifacts
rm -rf "$corpus" "$artifacts" && mkdir -p "$artifacts"
# Seeds: every file of the kind the target reads. fuzz_scan's first byte picks
# the format (ply obj stl pcd xyz txt), so its seeds carry it.
python3 - "$corpus" <<'PY'
import glob, os, sys
root = sys.argv[1]
def put(target, name, data):
    os.makedirs(os.path.join(root, target), exist_ok=True)
    open(os.path.join(root, target, name), "wb").write(data)
formats = [".ply", ".obj", ".stl", ".pcd", ".xyz", ".txt"]
scans = glob.glob("tests/data/scans/**/*.*", recursive=True) + glob.glob("tests/data/stl/*.*") + glob.glob("tests/data/bad/*.*")
for i, f in enumerate(sorted(scans)):
    ext = os.path.splitext(f)[1].lower()
    if ext in formats and os.path.getsize(f) < 200000:
        put("fuzz_scan", "%03d%s" % (i, ext), bytes([formats.index(ext)]) + open(f, "rb").read())
for i, f in enumerate(sorted(glob.glob("tests/data/specs/*.json") + glob.glob("examples/*/specification.json"))):
    put("fuzz_specification", "%03d.json" % i, open(f, "rb").read())
for i, f in enumerate(sorted(glob.glob("configs/**/*.yaml", recursive=True) + glob.glob("tests/data/configs/*.yaml"))):
    put("fuzz_config", "%03d.yaml" % i, open(f, "rb").read())
for i, f in enumerate(sorted(glob.glob("models/*/*/model.json"))):
    put("fuzz_model", "%03d.json" % i, open(f, "rb").read())
PY

# -timeout=60: a pipeline with synth.drape loads the body once per process,
# about 40 s under the sanitizers; a hang still fails.
status=0
for t in "${targets[@]}"; do
  regressions=fuzz/regressions/$t
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    "$build/fuzz/$t" "$regressions"/* > "$build/$t.regressions.log" 2>&1 \
      || { echo "fuzz: $t crashes again on a kept input (log: $build/$t.regressions.log)"; status=1; }
  fi
  if [ -n "${FUZZ_RUNS:-}" ]; then
    limit=(-runs="$FUZZ_RUNS" -seed=1)
    echo "fuzz: $t, $FUZZ_RUNS inputs from seed 1"
  else
    limit=(-max_total_time="$seconds")
    echo "fuzz: $t for $seconds s"
  fi
  if ! "$build/fuzz/$t" "$corpus/$t" "${limit[@]}" -timeout=60 -rss_limit_mb=2048 -max_len=65536 \
        -artifact_prefix="$artifacts/$t-" -print_final_stats=1 > "$build/$t.log" 2>&1; then
    echo "fuzz: $t found a crash (log: $build/$t.log; input: $(ls "$artifacts"/$t-* 2>/dev/null | head -1))"
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/$t.log" | sed "s/^/  /" || true
done
exit $status
