#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# `run` throughput over a folder of scans with 1 and 2 runner threads, at
# --batch 1 and 16, in one run, as a table of scans/s to three significant
# digits (model loading included: it is what a user waits for).
#
#   bash bench/bench_run_threads.sh build/apps/neuraltailor [CONFIG [COPIES]]
#
# The inputs are COPIES (default 15) copies of the 8 example scans (120 scans).
# The default pipeline fit-checks every scan (about 1.6 s each on one core):
# 3 copies make its table in about 2 minutes; the networks alone
# (configs/neuraltailor_fast.yaml) take the 15 in under one.
set -euo pipefail
nt=$1 config=${2:-configs/neuraltailor.yaml} copies=${3:-15}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/in"
for i in $(seq 1 "$copies"); do cp -r examples "$work/in/copy$i"; done
scans=$(find "$work/in" -name '*_scan.obj' | wc -l)
declare -A rate inner
for threads in 1 2; do
  for batch in 1 16; do
    out="$work/out_${threads}_$batch"
    start=$(date +%s.%N)
    "$nt" run "$config" --input "$work/in" --output "$out" --threads "$threads" --batch "$batch" --quiet 2> "$work/log" \
      || { cat "$work/log"; exit 1; }
    end=$(date +%s.%N)
    rate[$threads,$batch]=$(python3 -c "print(f'{$scans / ($end - $start):.3g}')")
    # The runner's own time (run_report.json): the scans, without the
    # process's start (loading libtorch, about 0.85 s here).
    inner[$threads,$batch]=$(python3 - "$out/run_report.json" "$scans" <<'PY'
import json, sys
print(f"{int(sys.argv[2]) / json.load(open(sys.argv[1]))['seconds']:.3g}")
PY
)
  done
done
best() { python3 -c "print(max(${rate[$1,1]}, ${rate[$1,16]}))"; }
best_inner() { python3 -c "print(max(${inner[$1,1]}, ${inner[$1,16]}))"; }
echo "$scans scans through $config"
echo
echo "| threads | --batch 1 scans/s | --batch 16 scans/s | best vs 1 thread | runner only: --batch 1 | --batch 16 | best vs 1 thread |"
echo "|---|---|---|---|---|---|---|"
for threads in 1 2; do
  echo "| $threads | ${rate[$threads,1]} | ${rate[$threads,16]} | $(python3 -c "print(f'{$(best $threads) / $(best 1):.2f}x')") |" \
    "${inner[$threads,1]} | ${inner[$threads,16]} | $(python3 -c "print(f'{$(best_inner $threads) / $(best_inner 1):.2f}x')") |"
done
