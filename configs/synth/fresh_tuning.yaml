# A fresh tuning set: 10 garments of every type with a seed that neither the
# training set (configs/synth/dataset.yaml has 2026) nor fresh_test.yaml (9)
# uses. Read-out settings (the stitch threshold for patterns that sew) are
# chosen on it, so that fresh_test stays a test set.
#
#   neuraltailor synth configs/synth/fresh_tuning.yaml --output data/fresh_tuning --threads 2
dataset:
  seed: 10
  types: types
  seen_split: {train: 0, validation: 0, test: 10}
  unseen_count: 10

pipeline:
  - stage: synth.sample_design
    with: {types: types, cache: ../../cache/body}
  - stage: synth.drape
    with: {edge_cm: 1.75, cache: ../../cache/body}
  - stage: synth.write_sample
    with: {scan_imitation: true, svg: true, cache: ../../cache/body}
