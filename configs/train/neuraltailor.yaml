# NeuralTailor at the paper's sizes on the project's synthetic garments.
#   neuraltailor train configs/train/neuraltailor.yaml --output models/neuraltailor
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  input: sim
  points: 2000
  architecture: neuraltailor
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
