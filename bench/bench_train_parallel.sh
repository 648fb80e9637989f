#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Data-parallel training throughput: the same training epochs with 1 and with 2
# processes (one torch thread each), in one run, as a table of samples/s.
#
#   bash bench/bench_train_parallel.sh build/apps/neuraltailor configs/train/neuraltailor_cpu.yaml data/synthetic [EPOCHS [--set train.O=V ...]]
#
# The time is the training epochs' own (log.csv, validation included), not the
# reading of the data. PER_TYPE=N trains on the first N training and N / 4
# validation garments of each type only (a split.json of its own over the
# same sample folders), for the paper's sizes, whose epochs are long:
#
#   PER_TYPE=20 bash bench/bench_train_parallel.sh build/apps/neuraltailor configs/train/neuraltailor_cpu.yaml data/synthetic 1 \
#     --set train.sizes=paper --set train.points=2000 --set train.batch=16
set -euo pipefail
nt=$1 config=$2 data=$3 epochs=${4:-2}
shift $(( $# < 4 ? $# : 4 ))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [[ -n "${PER_TYPE:-}" ]]; then
  mkdir "$work/data"
  python3 - "$(realpath "$data")" "$work/data" "$PER_TYPE" <<'PY'
import collections, json, os, sys
source, target, per_type = sys.argv[1], sys.argv[2], int(sys.argv[3])
split = json.load(open(os.path.join(source, "split.json")))
subset = {}
for part, keep in (("train", per_type), ("validation", max(1, per_type // 4)), ("test", 0), ("unseen", 0)):
    taken = collections.Counter()
    subset[part] = []
    for name in split.get(part, []):
        kind = name.split("/")[0]
        if taken[kind] < keep:
            subset[part].append(name)
            taken[kind] += 1
for entry in os.listdir(source):
    if os.path.isdir(os.path.join(source, entry)):
        os.symlink(os.path.join(source, entry), os.path.join(target, entry))
json.dump(subset, open(os.path.join(target, "split.json"), "w"))
PY
  data="$work/data"
fi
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
