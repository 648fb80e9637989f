#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The paper-size NeuralTailor of nn/ (bench_nn) against a plain PyTorch eager
# implementation of the same architecture (bench/pytorch_reference.py, on
# Debian's python3-torch), one after the other in one run, one thread each
# (THREADS=N: N torch threads each),
# single-threaded BLAS. Prints a table with the ratios.
#
#   apt-get install python3-torch     # not part of scripts/setup.sh: benchmarks only
#   bash bench/bench_vs_pytorch.sh [BUILD_DIR]
#   THREADS=2 bash bench/bench_vs_pytorch.sh     # both sides on 2 torch threads
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
threads=${THREADS:-1}
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=$threads NT_BENCH_THREADS=$threads OMP_WAIT_POLICY=passive
/usr/bin/python3 -c 'import torch' 2>/dev/null || {
  echo "bench_vs_pytorch: needs Debian's python3-torch (apt-get install python3-torch)" >&2
  exit 2
}
ours=$("$build/bench/bench_nn" --benchmark_filter='^(inference|train_step)' --benchmark_format=json 2>/dev/null)
reference=$(/usr/bin/python3 bench/pytorch_reference.py --threads "$threads")
/usr/bin/python3 - "$ours" "$reference" <<'PY'
import json, sys
ours = {b["name"].split("/min_time")[0]: b for b in json.loads(sys.argv[1])["benchmarks"]}
reference = {}
for line in sys.argv[2].splitlines():
    what, batch, value = line.split()
    reference[(what, int(batch))] = float(value)
print("| measure | neuraltailor (nn/) | PyTorch eager | ratio |")
print("|---|---|---|---|")
# nn/ decodes the panels a garment has (5 of 23 slots, as run and training
# do); the reference decodes all 23, as a plain implementation does. Both rows.
for slots, how in ((5, "5 of 23 slots decoded"), (23, "all 23 slots decoded")):
    for batch in (1, 16):
        a, b = ours[f"inference/{batch}/{slots}"]["ms_per_garment"], reference[("inference_ms_per_garment", batch)]
        print(f"| inference, batch {batch} (ms per garment), {how} | {a:.1f} | {b:.1f} | {b / a:.2f}x |")
    a, b = ours[f"train_step/8/{slots}"]["samples_per_s"], reference[("train_samples_per_s", 8)]
    print(f"| training step, batch 8 (samples/s), {how} | {a:.2f} | {b:.2f} | {a / b:.2f}x |")
PY
