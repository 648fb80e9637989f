# The recipe of the shipped models/lstm_baseline: the LSTM baseline trained
# the way models/neuraltailor is (configs/train/neuraltailor_cpu.yaml): small
# layers, 500 points drawn afresh every epoch, batch 16 as two data-parallel
# processes of 8, on the same data.
#   neuraltailor train configs/train/lstm_baseline_cpu.yaml --output models/lstm_baseline --nproc 2
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  input: sim
  points: 500
  architecture: lstm_baseline
  sizes: small
  epochs: 120
  batch: 16
  max_lr: 0.002
  patience: 50
  max_hours: 1.0
  seed: 1
  threads: 1
  stitch_epochs: 40
  stitch_patience: 10
