# The CPU recipe of configs/train/neuraltailor_cpu.yaml on the full synthetic set
# (data/synthetic: 400 training garments per seen type): 120 epochs of about
# 600 steps, about 2 hours per model on one core.
#   neuraltailor train configs/train/neuraltailor_full_cpu.yaml --output data/models/neuraltailor_full
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  input: sim
  points: 500
  architecture: neuraltailor
  sizes: small
  epochs: 120
  batch: 8
  max_lr: 0.002
  patience: 30
  max_hours: 0
  seed: 1
  threads: 1
  stitch_epochs: 40
  stitch_patience: 10
