# The second step of the shipped models/neuraltailor: the model trained by
# neuraltailor_cpu.yaml (on shard 0 of 4, 450 epochs) trained further on the
# whole of data/synthetic (4 shards, about 4,750 training garments) at a
# third of its peak learning rate. The weights, sizes and standardization of
# `init` are kept; the new run only moves them.
#   neuraltailor train configs/train/neuraltailor_cpu_tune.yaml --output data/models/neuraltailor_tuned --nproc 2
# Running the same command again resumes from the last checkpoint (write
# into a folder other than `init`'s).
train:
  data: ../../data/synthetic
  init: ../../models/neuraltailor
  input: sim
  points: 500
  architecture: neuraltailor
  sizes: small
  epochs: 80
  batch: 16
  max_lr: 0.0003
  patience: 50
  max_hours: 2.0
  seed: 3
  threads: 1
  stitch_epochs: 15
  stitch_patience: 8
