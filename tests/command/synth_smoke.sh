#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The synthetic dataset end to end, tiny: one garment of every type, generated
# twice with the same seed (the files must be identical), read back by the
# dataset layout rules, and pictured.
set -euo pipefail
nt=$1 work=$2 src=$3
rm -rf "$work" && mkdir -p "$work"
"$nt" synth "$src/configs/synth/dataset.yaml" --output "$work/a" --per-type 1 --threads 2 --quiet
"$nt" synth "$src/configs/synth/dataset.yaml" --output "$work/b" --per-type 1 --threads 2 --quiet

types=$(ls "$src/configs/synth/types" | wc -l)
folders=$(ls -d "$work"/a/*_1 | wc -l)
[ "$folders" -eq "$types" ] || { echo "expected $types type folders, found $folders"; exit 1; }
ok=$(ls -d "$work"/a/*_1/*_00000 2>/dev/null | wc -l)
echo "draped and written: $ok of $types"
[ "$ok" -ge $((types * 3 / 4)) ] || { echo "too many failed samples"; cat "$work"/a/*/dataset_properties.json; exit 1; }
for s in "$work"/a/*_1/*_00000; do
  n=$(basename "$s")
  for f in specification.json "${n}_sim.obj" "${n}_sim_segmentation.txt" "${n}_scan_imitation.obj" \
           "${n}_scan_imitation_segmentation.txt" "${n}_pattern.svg"; do
    [ -s "$s/$f" ] || { echo "missing $s/$f"; exit 1; }
  done
  # One label per vertex of the draped mesh.
  [ "$(grep -c '^v ' "$s/${n}_sim.obj")" -eq "$(wc -l < "$s/${n}_sim_segmentation.txt")" ] || { echo "labels do not match $n"; exit 1; }
  # The scanner sees less than the whole garment, but something.
  sim=$(grep -c '^f ' "$s/${n}_sim.obj"); scan=$(grep -c '^f ' "$s/${n}_scan_imitation.obj")
  [ "$scan" -gt 0 ] && [ "$scan" -le "$sim" ] || { echo "scan imitation of $n has $scan of $sim faces"; exit 1; }
done
# Same seed, same files.
diff -r -x 'dataset_properties.json' -x 'run_report.json' "$work/a" "$work/b" > /dev/null || { echo "two runs with one seed differ"; exit 1; }
grep -q '"train"' "$work/a/split.json"
# A resumed run does nothing again.
"$nt" synth "$src/configs/synth/dataset.yaml" --output "$work/a" --per-type 1 --quiet 2> "$work/resume.log"
grep -q "0 ok, $ok skipped" "$work/resume.log" || { cat "$work/resume.log"; exit 1; }
"$nt" render "$(ls -d "$work"/a/*_1/*_00000 | head -1)" --output "$work/pictures" --size 64 2> /dev/null
[ -s "$work/pictures/contact_sheet.png" ]
echo "synth smoke: ok"
