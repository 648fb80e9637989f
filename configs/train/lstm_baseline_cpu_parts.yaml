# A third training step for models/lstm_baseline, as configs/train/neuraltailor_cpu_parts.yaml is for
# models/neuraltailor: the whole of data/synthetic plus parts (training garments with a component taken
# away, nn/training_data.hpp), 30 % as many as the training garments, for the shape and the stitch model.
#   neuraltailor train configs/train/lstm_baseline_cpu_parts.yaml --output data/models/lstm_baseline_parts --nproc 2
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  init: ../../models/lstm_baseline
  input: sim
  points: 500
  architecture: lstm_baseline
  sizes: small
  parts: 0.3
  epochs: 40
  batch: 16
  max_lr: 0.0003
  patience: 50
  max_hours: 1.0
  seed: 5
  threads: 1
  stitch_epochs: 10
  stitch_patience: 6
