#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Remakes examples/: one scan-imitation mesh per listed garment type, with its
# ground truth, from the project's generator. The seed (7) differs from the
# training set's (2026), so no example is a training garment.
#   bash scripts/make_examples.sh [build-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
types=(tee jacket skirt_4_panels pants_straight_sides dress_sleeveless jumpsuit_sleeveless tee_hood skirt_waistband)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/types"
for t in "${types[@]}"; do ln -s "$root/configs/synth/types/$t.yaml" "$work/types/"; done
sed -e "s#seed: 2026#seed: 7#" -e "s#../../cache/body#$root/cache/body#g" -e "s#^  types: types#  types: $work/types#" \
  "$root/configs/synth/dataset.yaml" > "$work/dataset.yaml"
"$build/apps/neuraltailor" synth "$work/dataset.yaml" --output "$work/out" --per-type 1 --threads 2
rm -rf "$root/examples"
mkdir -p "$root/examples"
for t in "${types[@]}"; do
  sample=$(find "$work/out/${t}_1" -mindepth 1 -maxdepth 1 -type d | head -1)
  [ -n "$sample" ] || { echo "no $t sample passed the drape gates" >&2; exit 1; }
  name=$(basename "$sample")
  mkdir -p "$root/examples/$t"
  cp "$sample/${name}_scan_imitation.obj" "$root/examples/$t/${t}_scan.obj"
  cp "$sample/${name}_scan_imitation_segmentation.txt" "$root/examples/$t/${t}_scan_segmentation.txt"
  cp "$sample/specification.json" "$root/examples/$t/"
  cp "$sample/${name}_pattern.svg" "$root/examples/$t/truth_pattern.svg"
done
du -sh "$root/examples"
