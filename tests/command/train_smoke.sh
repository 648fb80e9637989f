#!/usr/bin/env bash
# Training end to end, tiny: the shape model and the stitch model on the synth
# smoke dataset, resumed once, then the paper's tables on it.
set -euo pipefail
nt=$1 work=$2 src=$3 data=$4
rm -rf "$work" && mkdir -p "$work"
"$nt" train "$src/configs/train/tiny.yaml" --output "$work/model" --set train.data="$data" --set train.epochs=2 2> "$work/train1.log"
grep -q "epoch 2/2" "$work/train1.log" || { cat "$work/train1.log"; exit 1; }
# Asking for more epochs resumes from the checkpoint instead of starting again.
"$nt" train "$src/configs/train/tiny.yaml" --output "$work/model" --set train.data="$data" --set train.epochs=3 2> "$work/train2.log"
grep -q "epoch 3/3" "$work/train2.log" && ! grep -q "epoch 1/3" "$work/train2.log" || { cat "$work/train2.log"; exit 1; }
for f in shape/model.json shape/weights.pt stitch/model.json training/shape/log.csv training/shape/loss.svg training/summary.json; do
  [ -s "$work/model/$f" ] || { echo "missing $f"; exit 1; }
done
[ "$(wc -l < "$work/model/training/shape/log.csv")" -eq 4 ] || { echo "log.csv should hold 3 epochs"; exit 1; }
"$nt" eval "$work/model" --input "$data" --output "$work/eval" > "$work/eval.md"
grep -q "Table 1" "$work/eval.md" && grep -q "Table 2" "$work/eval.md" && grep -q '| \*\*unseen\*\*' "$work/eval.md" \
  || { cat "$work/eval.md"; exit 1; }
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['sets']['unseen']['overall']['patterns'] > 0" "$work/eval/evaluation.json"
# A bad model folder is a clear error.
if "$nt" eval "$work" --input "$data" 2> "$work/bad.log"; then echo "eval of a non-model folder succeeded"; exit 1; fi
grep -q "model.json" "$work/bad.log" || { cat "$work/bad.log"; exit 1; }
echo "train smoke: ok"
