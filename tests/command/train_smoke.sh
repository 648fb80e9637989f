#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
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
# Outfits that pair parts too, drawn apart from the parts trained on alone and
# down to a quarter of a garment: a jumpsuit without its trousers (a bodice)
# is worn in outfits only. The log names the kinds of each.
"$nt" train "$src/configs/train/tiny.yaml" --output "$work/outfit_parts" --set train.data="$data" --set train.epochs=1 \
  --set train.stitch_epochs=1 --set train.parts=4 --set train.outfits=4 --set train.outfit_parts=true \
  --set train.outfit_part_min_kept=0.25 2> "$work/outfit_parts.log"
grep -q "^adding [0-9]* parts of training garments (.*jumpsuit_sleeveless-top_front" "$work/outfit_parts.log" &&
  ! grep -q "^adding [0-9]* parts of training garments (.*jumpsuit_sleeveless-pant_front_left" "$work/outfit_parts.log" &&
  grep -q "^outfits may pair [0-9]* parts of training garments (.*jumpsuit_sleeveless-pant_front_left" "$work/outfit_parts.log" &&
  grep -q "^adding [0-9]* outfits of two training garments or parts (.*part:[a-z_]*-[a-z_]*+" "$work/outfit_parts.log" \
  || { cat "$work/outfit_parts.log"; exit 1; }
python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['recipe']; assert r['outfit_parts'] is True and r['outfit_part_min_kept'] == 0.25 and r['part_min_kept'] == 0.5, r" \
  "$work/outfit_parts/training/summary.json"
# The stitch model alone (stitch_only), with the edges' lengths and distance
# among its inputs, on the predictions of a model whose shape model stays as
# it is; one process whatever --nproc says.
"$nt" train "$src/configs/train/tiny.yaml" --output "$work/stitch_only" --set train.data="$data" \
  --set train.init="$work/model" --set train.stitch_only=true --set train.stitch_inputs=20 --set train.stitch_epochs=1 \
  --nproc 2 2> "$work/stitch_only.log"
grep -q "the shape model of .*, kept as it is" "$work/stitch_only.log" && grep -q "(--nproc 2 ignored)" "$work/stitch_only.log" &&
  ! grep -q "training the [a-z_]* shape model (" "$work/stitch_only.log" || { cat "$work/stitch_only.log"; exit 1; }
cmp "$work/model/shape/weights.pt" "$work/stitch_only/shape/weights.pt"
python3 - "$work/stitch_only" <<'PY'
import json, sys
m = json.load(open(sys.argv[1] + "/stitch/model.json"))
assert m["sizes"]["in"] == 20 and len(m["feature_min"]) == 20 and len(m["feature_range"]) == 20, m["sizes"]
assert m["feature_min"][18] == 0 and m["feature_range"][18] == 1, m["feature_min"]  # the relative length difference
s = json.load(open(sys.argv[1] + "/training/summary.json"))
assert s["shape"]["from"].endswith("/model/shape") and "epochs_run" in s["stitch"], s
assert s["recipe"]["stitch_only"] is True and s["recipe"]["stitch_inputs"] == 20, s["recipe"]
PY
for bad in "train.stitch_inputs=18:must be 16 or 20" "train.seed=1:needs init"; do
  if "$nt" train "$src/configs/train/tiny.yaml" --output "$work/bad_stitch" --set train.data="$data" \
    --set train.stitch_only=true --set "${bad%%:*}" 2> "$work/bad_stitch.log"; then
    echo "train accepted ${bad%%:*}"; exit 1
  fi
  grep -q "${bad#*:}" "$work/bad_stitch.log" || { cat "$work/bad_stitch.log"; exit 1; }
done
# The point segmenter needs validation garments, which the tiny set has none of.
if "$nt" segment "$work/model" --input "$data" 2> "$work/segment.log"; then echo "segment ran without validation garments"; exit 1; fi
grep -q "split.json: the point segmenter needs training and validation garments (12 and 0)" "$work/segment.log" \
  || { cat "$work/segment.log"; exit 1; }
[ ! -e "$work/model/segmentation" ] || { echo "segment left a segmentation folder"; exit 1; }
# The networks-only pipeline, read with a low presence threshold: the tiny model is
# too short-trained to be sure of any panel, and the checks below need panels.
python3 - "$src/configs/neuraltailor_fast.yaml" "$work/pipeline.yaml" "$work/model" <<'PY'
import re, sys
t = open(sys.argv[1]).read().replace("points: 500", "points: 256").replace("model: ../models/neuraltailor", "model: " + sys.argv[3])
t = t.replace("stage: nn.decode_panels\n    with: {", "stage: nn.decode_panels\n    with: {presence_threshold: 0.02, ")
# The tiny model has no point segmenter (segment needs validation garments).
t = re.sub(r"  - stage: nn.place_by_points\n    with: \{[^}]*\}\n", "", t)
assert "presence_threshold: 0.02" in t and "../models" not in t and "place_by_points" not in t, t
open(sys.argv[2], "w").write(t)
PY
"$nt" eval "$work/model" --input "$data" --output "$work/eval" --config "$work/pipeline.yaml" > "$work/eval.md"
grep -q "Table 1" "$work/eval.md" && grep -q "Table 2" "$work/eval.md" && grep -q '| \*\*unseen\*\*' "$work/eval.md" \
  || { cat "$work/eval.md"; exit 1; }
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['sets']['unseen']['overall']['patterns'] > 0" "$work/eval/evaluation.json"
# eval measures what `run` gives: one unseen sample run through the same config,
# its specification.json compared with the truth, gives eval's numbers for it
# (the tiny set holds one sample per type, so its type's row is that sample).
unseen=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['unseen'][0])" "$data/split.json")
name=$(basename "$unseen")
"$nt" run "$work/pipeline.yaml" --input "$data/$unseen/${name}_sim.obj" --output "$work/one" --quiet
"$nt" compare "$work/one/${name}_sim/specification.json" "$data/$unseen/specification.json" > "$work/compare.json"
python3 - "$work/compare.json" "$work/eval/evaluation.json" "$unseen" <<'PY'
import json, sys
one = json.load(open(sys.argv[1]))
type_ = sys.argv[3].split("/")[0].rsplit("_", 1)[0]
row = json.load(open(sys.argv[2]))["sets"]["unseen"]["per_type"][type_]
assert row["patterns"] == 1, row
for a, b in (("panel_l2_cm", "panel_l2_cm"), ("rotation_l2", "rotation_l2"), ("translation_l2_cm", "translation_l2_cm"),
             ("edge_count_accuracy", "edge_count_accuracy")):
    assert abs(one[a] - row[b]) < 1e-9, (a, one[a], row[b])
assert row["panel_count_accuracy"] == (1.0 if one["panel_count_correct"] else 0.0), (one, row)
assert one["predicted_panels"] > 0 and one["panel_l2_cm"] > 0, one  # a comparison of something
print(f"eval and run agree on {sys.argv[3]}: Panel L2 {one['panel_l2_cm']:.4f} cm")
PY
# The fit check as an eval column: the same pipeline with post.refit; eval's
# sewn counts are those the run report's metrics give, input by input.
python3 - "$work/pipeline.yaml" "$work/refit.yaml" "$src/cache/body" <<'PY'
import sys
t = open(sys.argv[1]).read()
at = t.index("  - stage: io.write_pattern")
open(sys.argv[2], "w").write(t[:at] + "  - stage: post.refit\n    with: {cache: %s}\n" % sys.argv[3] + t[at:])
PY
"$nt" eval "$work/model" --input "$data" --output "$work/eval_refit" --config "$work/refit.yaml" > "$work/eval_refit.md"
grep -q "### Fit check" "$work/eval_refit.md" || { cat "$work/eval_refit.md"; exit 1; }
python3 - "$work/eval_refit" <<'PY'
import json, sys
j = json.load(open(sys.argv[1] + "/evaluation.json"))
report = json.load(open(sys.argv[1] + "/predictions/run_report.json"))
sewn = {e["output"].split("/predictions/")[1]: e["status"] == "ok" and e.get("metrics", {}).get("refit.sewn") == 1
        for e in report["inputs"]}
# Every input gets its fit check, sewn or not (the tiny model's patterns need not sew).
assert all(e["status"] == "ok" and e["metrics"]["refit.sewn"] in (0, 1) for e in report["inputs"]), report["inputs"]
assert all(e["metrics"]["refit.sewn"] == 1 or any(w.startswith("refit: the pattern cannot be sewn: ") for w in e["warnings"])
           for e in report["inputs"]), report["inputs"]
for name, s in j["sets"].items():
    f = s["refit"]
    assert f["patterns"] == s["overall"]["patterns"], (name, f)
    assert f["sewn"] == len(f["chamfer_cm"]) and all(c > 0 for c in f["chamfer_cm"]), f
total = sum(s["refit"]["sewn"] for s in j["sets"].values())
assert total == sum(sewn.values()), (total, sewn)
print("eval's fit check:", {n: (s["refit"]["sewn"], s["refit"]["patterns"]) for n, s in j["sets"].items()})
PY
# The noise sweep on the tiny set: a CSV row per level and set, and the plot.
cat > "$work/sweep.yaml" <<YAML
sweep:
  model: $work/model
  pipeline: $work/pipeline.yaml
  noise_sigma_cm: [0, 0.5, 1.0]
YAML
"$nt" sweep "$work/sweep.yaml" --input "$data" --output "$work/sweep" > "$work/sweep.md" 2> "$work/sweep.log"
python3 - "$work/sweep" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/sweep.csv")))
sets = sorted({r["set"] for r in rows})
assert sets and set(sets) <= {"seen", "unseen"}, sets  # the tiny set may hold no test samples
assert [r["sigma_cm"] for r in rows] == [s for s in ["0", "0.5", "1"] for _ in sets], [r["sigma_cm"] for r in rows]
for r in rows:
    assert float(r["panel_l2_cm"]) > 0 and 0 <= float(r["panels_pct"]) <= 100 and int(r["patterns"]) > 0, r
svg = open(sys.argv[1] + "/sweep.svg").read()
assert svg.count("<polyline") == 2 * len(sets) and "Panel L2" in svg and "#Panels" in svg
PY
# The trained model in the pipeline: a draped sample in, a valid pattern out.
sample=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['train'][0])" "$data/split.json")
cat > "$work/run.yaml" <<YAML
pipeline:
  - stage: io.load_scan
  - stage: pcl.align
  - stage: pcl.resample
    with: {points: 256}
  - stage: nn.encode
    with: {model: $work/model}
  - stage: nn.decode_panels
    with: {model: $work/model, presence_threshold: 0.02}
  - stage: nn.classify_stitches
    with: {model: $work/model}
  - stage: io.write_pattern
    with: {source: prediction}
YAML
"$nt" run "$work/run.yaml" --input "$data/$sample" --output "$work/run" --quiet
# Read as sure as the default asks, the tiny model finds no panel: a clear error, not an empty pattern.
sed "s|presence_threshold: 0.02|presence_threshold: 0.999|" "$work/run.yaml" > "$work/sure_run.yaml"
if "$nt" run "$work/sure_run.yaml" --input "$data/$sample" --output "$work/sure" --quiet 2> /dev/null; then
  echo "a prediction without panels was written"; exit 1
fi
grep -q "the model is sure of no panel" "$work/sure/run_report.json" || { cat "$work/sure/run_report.json"; exit 1; }
spec=$(find "$work/run" -name specification.json | head -1)
[ -s "$spec" ] && [ -s "$(dirname "$spec")/pattern.svg" ] || { echo "the pipeline wrote no pattern"; exit 1; }
# The 20-input stitch model sews the same panels (its folder keeps the shape model).
sed "s|model: $work/model|model: $work/stitch_only|" "$work/run.yaml" > "$work/stitch_only_run.yaml"
"$nt" run "$work/stitch_only_run.yaml" --input "$data/$sample" --output "$work/run20" --quiet
spec20=$(find "$work/run20" -name specification.json | head -1)
python3 - "$spec" "$spec20" <<'PY'
import json, sys
a, b = (json.load(open(f))["pattern"] for f in sys.argv[1:])
assert sorted(a["panels"]) == sorted(b["panels"]), "the shape model changed"  # (a split edge may differ)
assert len(b["panels"]) < 2 or b["stitches"], "a pattern of several panels without stitches"
PY
# A model folder that is not one is refused before any input is read.
sed "s|model: $work/model|model: $work|" "$work/run.yaml" > "$work/bad_run.yaml"
if "$nt" validate "$work/bad_run.yaml" 2> "$work/bad_run.log"; then echo "validate accepted a bad model folder"; exit 1; fi
grep -q "not a model folder" "$work/bad_run.log" || { cat "$work/bad_run.log"; exit 1; }
# A bad model folder is a clear error.
if "$nt" eval "$work" --input "$data" 2> "$work/bad.log"; then echo "eval of a non-model folder succeeded"; exit 1; fi
grep -q "model.json" "$work/bad.log" || { cat "$work/bad.log"; exit 1; }
# Encoding with one model and decoding with another is refused before
# anything runs, naming both folders.
if [ -d "$src/models/neuraltailor" ]; then
  python3 -c "import sys; t = open(sys.argv[1]).read(); open(sys.argv[2], 'w').write(t.replace('model: ' + sys.argv[3], 'model: ' + sys.argv[4], 1))" \
    "$work/run.yaml" "$work/mixed_run.yaml" "$work/model" "$src/models/neuraltailor"
  status=0
  "$nt" run "$work/mixed_run.yaml" --input "$data/$sample" --output "$work/mixed" --quiet 2> "$work/mixed.log" || status=$?
  [ "$status" = 2 ] || { echo "a pipeline mixing two models: exit $status, expected 2"; cat "$work/mixed.log"; exit 1; }
  grep -q "differs from \"$src/models/neuraltailor\".*the stages of one pipeline must share one 'model'" "$work/mixed.log" \
    || { cat "$work/mixed.log"; exit 1; }
  [ ! -e "$work/mixed/run_report.json" ] || { echo "a refused pipeline wrote a run report"; exit 1; }
fi
# The kinds of seam of the dataset's seen-type garments go into the stitch model.
"$nt" seams "$work/model" --input "$data" 2> "$work/seams.log"
grep -q "kinds of seam of [0-9]* sets of panel classes from" "$work/seams.log" || { cat "$work/seams.log"; exit 1; }
python3 - "$work/model/stitch/model.json" "$data" <<'PY'
import glob, json, sys
model = json.load(open(sys.argv[1]))
seams = model["seams"]
assert seams and all(len(k) == 6 and k[:3] <= k[3:] for k in seams), seams
unseen = set(json.load(open(sys.argv[2] + "/split.json"))["unseen"])
kinds, by_set = set(), {}
for f in glob.glob(sys.argv[2] + "/*/*/specification.json"):
    if "/".join(f.split("/")[-3:-1]) in unseen:
        continue
    p = json.load(open(f))["pattern"]
    classes = tuple(sorted(set(q.get("panel_class", n) for n, q in p["panels"].items())))
    mine = by_set.setdefault(classes, set())
    for s in p["stitches"]:
        a, b = [(p["panels"][e["panel"]].get("panel_class", e["panel"]), e["edge"], len(p["panels"][e["panel"]]["edges"])) for e in s]
        kinds.add(tuple(x for side in sorted([a, b]) for x in side))
        mine.add(tuple(x for side in sorted([a, b]) for x in side))
assert kinds == set(tuple(k) for k in seams), (sorted(kinds), seams)
# Per set of panel classes, the kinds of seam of the garments with that set.
got = {tuple(g["classes"]): set(tuple(k) for k in g["seams"]) for g in model["garment_seams"]}
assert got == by_set, (sorted(got), sorted(by_set))
PY
if "$nt" seams "$work/model" --input "$work" 2> "$work/seams_bad.log"; then echo "seams of a non-dataset succeeded"; exit 1; fi
grep -q "split.json" "$work/seams_bad.log" || { cat "$work/seams_bad.log"; exit 1; }
echo "train smoke: ok"
