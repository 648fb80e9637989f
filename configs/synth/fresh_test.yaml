# A fresh evaluation set: every garment type with a seed the training set never
# used (configs/synth/dataset.yaml has 2026), 10 test samples of each seen type
# and 10 of each unseen type. `neuraltailor eval` on it measures what a user
# would get on garments the model has never seen.
#
#   neuraltailor synth configs/synth/fresh_test.yaml --output data/fresh_test --threads 2
dataset:
  seed: 9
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
