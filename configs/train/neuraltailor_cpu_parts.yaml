# A third training step for models/neuraltailor: the step-2 model trained
# further on the whole of data/synthetic plus parts, training garments with a
# component taken away (a jacket without its sleeves or its hood, a waistband
# dress without its top; nn/training_data.hpp), 30 % as many as the training
# garments. The single garment types always show some components together
# (a split front with sleeves, a waistband with a top or trousers), and the
# model had learned that they come together. Both the shape and the stitch
# model learn from the parts.
#   neuraltailor train configs/train/neuraltailor_cpu_parts.yaml --output data/models/neuraltailor_parts --nproc 2
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  init: ../../models/neuraltailor
  input: sim
  points: 500
  architecture: neuraltailor
  sizes: small
  parts: 0.3
  epochs: 70
  batch: 16
  max_lr: 0.0003
  patience: 50
  max_hours: 1.1
  seed: 5
  threads: 1
  stitch_epochs: 10
  stitch_patience: 6
