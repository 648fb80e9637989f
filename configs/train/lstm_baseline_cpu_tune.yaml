# The second step of the shipped models/lstm_baseline, as
# neuraltailor_cpu_tune.yaml is for models/neuraltailor: the baseline trained
# by lstm_baseline_cpu.yaml (on shard 0 of 4, 120 epochs) trained further on
# the whole of data/synthetic (4 shards, about 4,750 training garments) at a
# third of its peak learning rate. The weights, sizes and standardization of
# `init` are kept; the new run only moves them.
#   neuraltailor train configs/train/lstm_baseline_cpu_tune.yaml --output data/models/lstm_baseline_tuned --nproc 2
# Running the same command again resumes from the last checkpoint (write
# into a folder other than `init`'s).
train:
  data: ../../data/synthetic
  init: ../../models/lstm_baseline
  input: sim
  points: 500
  architecture: lstm_baseline
  sizes: small
  epochs: 40
  batch: 16
  max_lr: 0.0007
  patience: 50
  max_hours: 1.0
  seed: 3
  threads: 1
  stitch_epochs: 15
  stitch_patience: 8
