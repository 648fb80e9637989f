# The LSTM baseline at the paper's sizes on the project's synthetic garments.
#   neuraltailor train configs/train/neuraltailor.yaml --output models/lstm_baseline
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  input: sim
  points: 2000
  architecture: lstm_baseline
  sizes: paper
  epochs: 350
  batch: 30
  max_lr: 0.002
  patience: 50
  max_hours: 0
  seed: 1
  threads: 2
  stitch_epochs: 60
  stitch_patience: 15
