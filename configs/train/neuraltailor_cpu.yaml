# The recipe of the shipped models/neuraltailor, for this project's 2-core
# machine: small layers (64 wide), 500 points drawn afresh every epoch from
# 4,000 cached per garment, batch 16 as two data-parallel processes of 8. The
# panel LSTM decoder needs many optimizer steps before its output depends on
# the input, so the recipe buys steps rather than width or points.
#   neuraltailor train configs/train/neuraltailor_cpu.yaml --output models/neuraltailor --nproc 2
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  input: sim
  points: 500
  architecture: neuraltailor
  sizes: small
  epochs: 450
  batch: 16
  max_lr: 0.001
  patience: 50
  max_hours: 1.5
  seed: 1
  threads: 1
  stitch_epochs: 40
  stitch_patience: 10
