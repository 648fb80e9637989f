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
# The trained model in the pipeline: a draped sample in, a valid pattern out.
sample=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['train'][0])" "$data/split.json")
cat > "$work/run.yaml" <<YAML
pipeline:
  - stage: io.load_scan
  - stage: pcl.resample
    with: {points: 256}
  - stage: nn.encode
    with: {model: $work/model}
  - stage: nn.decode_panels
    with: {model: $work/model}
  - stage: nn.classify_stitches
    with: {model: $work/model}
  - stage: io.write_pattern
    with: {source: prediction}
YAML
"$nt" run "$work/run.yaml" --input "$data/$sample" --output "$work/run" --quiet
spec=$(find "$work/run" -name specification.json | head -1)
[ -s "$spec" ] && [ -s "$(dirname "$spec")/pattern.svg" ] || { echo "the pipeline wrote no pattern"; exit 1; }
# A model folder that is not one is refused before any input is read.
sed "s|model: $work/model|model: $work|" "$work/run.yaml" > "$work/bad_run.yaml"
if "$nt" validate "$work/bad_run.yaml" 2> "$work/bad_run.log"; then echo "validate accepted a bad model folder"; exit 1; fi
grep -q "not a model folder" "$work/bad_run.log" || { cat "$work/bad_run.log"; exit 1; }
# A bad model folder is a clear error.
if "$nt" eval "$work" --input "$data" 2> "$work/bad.log"; then echo "eval of a non-model folder succeeded"; exit 1; fi
grep -q "model.json" "$work/bad.log" || { cat "$work/bad.log"; exit 1; }
echo "train smoke: ok"
