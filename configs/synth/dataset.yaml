# The synthetic training set: every garment type of types/, sampled, draped on
# the body and written in the dataset layout.
#
#   neuraltailor synth configs/synth/dataset.yaml --output data/synthetic --threads 2
#   neuraltailor synth configs/synth/dataset.yaml --output data/tiny --per-type 1
#
# Seen types get train + validation + test samples (split.json says which is
# which: by sample index, decided before generation, so a failed sample leaves a
# gap rather than moving another into its place); unseen types get unseen_count.
dataset:
  seed: 2026
  types: types
  seen_split: {train: 400, validation: 100, test: 100}
  unseen_count: 150

pipeline:
  - stage: synth.sample_design
    with: {types: types, cache: ../../cache/body}
  - stage: synth.drape
    with: {edge_cm: 1.75, cache: ../../cache/body}
  - stage: synth.write_sample
    with: {scan_imitation: true, svg: true, cache: ../../cache/body}
