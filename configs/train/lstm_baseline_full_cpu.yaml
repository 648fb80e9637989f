# The CPU recipe of configs/train/lstm_baseline_cpu.yaml on the full synthetic set
# (data/synthetic: 400 training garments per seen type): 120 epochs of about
# 600 steps, about 2 hours per model on one core.
# Peak learning rate 0.001: at 0.002 the baseline's validation loss became
# unstable on data/medium.
#   neuraltailor train configs/train/lstm_baseline_full_cpu.yaml --output data/models/lstm_baseline_full
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  input: sim
  points: 500
  architecture: lstm_baseline
  sizes: small
  epochs: 120
  batch: 8
  max_lr: 0.001
  patience: 30
  max_hours: 0
  seed: 1
  threads: 1
  stitch_epochs: 40
  stitch_patience: 10
