#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Data-parallel training throughput: the same training epochs with 1 and with 2
# processes (one torch thread each), in one run, as a table of samples/s.
#
#   bash bench/bench_train_parallel.sh build/apps/neuraltailor configs/train/neuraltailor_cpu.yaml data/synthetic [EPOCHS [--set train.O=V ...]]
#
# The time is the training epochs' own (log.csv, validation included), not the
# reading of the data.
set -euo pipefail
nt=$1 config=$2 data=$3 epochs=${4:-2}
shift $(( $# < 4 ? $# : 4 ))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -A rate
for n in 1 2; do
  "$nt" train "$config" --output "$work/p$n" --nproc "$n" --set train.data="$(realpath "$data")" \
    --set train.epochs="$epochs" --set train.threads=1 --set train.stitch_epochs=1 "$@" > "$work/p$n.log" 2>&1 \
    || { cat "$work/p$n.log"; exit 1; }
  rate[$n]=$(python3 - "$work/p$n/training/shape/log.csv" "$work/p$n/training/summary.json" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
train = json.load(open(sys.argv[2]))["recipe"]["train_samples"]
seconds = sum(float(r["seconds"]) for r in rows)
print(f"{len(rows) * train / seconds:.1f}")
PY
)
done
echo "| processes | samples/s | speed-up |"
echo "|---|---|---|"
echo "| 1 | ${rate[1]} | 1.00x |"
echo "| 2 | ${rate[2]} | $(python3 -c "print(f'{${rate[2]} / ${rate[1]}:.2f}x')") |"
