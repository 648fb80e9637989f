# The recipe of the shipped models/lstm_baseline: what two CPU cores can train in about
# 35 minutes per model. Small layers (64 wide), 500 points, batch 8: the panel
# LSTM decoder needs many optimizer steps before its output depends on the
# input, so this recipe buys steps (about 21,000) rather than width or points.
#   neuraltailor train configs/train/lstm_baseline_cpu.yaml --output models/lstm_baseline
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/medium
  input: sim
  points: 500
  architecture: lstm_baseline
  sizes: small
  epochs: 500
  batch: 8
  max_lr: 0.002
  patience: 100
  max_hours: 0
  seed: 1
  threads: 1
  stitch_epochs: 40
  stitch_patience: 10
