# A smoke run: tiny layers, a few epochs; for tests, not for use.
train:
  data: ../../data/tiny
  points: 256
  architecture: neuraltailor
  sizes: tiny
  epochs: 3
  batch: 8
  patience: 3
  threads: 2
  stitch_epochs: 2
  stitch_patience: 2
