# models/neuraltailor_outfits: the step-2 NeuralTailor (configs/train/neuraltailor_cpu_tune.yaml; the
# shipped models/neuraltailor has a third step since, with parts) trained
# further on the whole of data/synthetic plus outfits, two training garments
# worn together (a top over trousers or a skirt; nn/training_data.hpp), 30 %
# as many as the training garments. Single garment types never put sleeves
# with trousers, a top with a waistband, and the model had learned that they
# never go together; scans of people in more than one garment have them.
# The stitch model still learns from single garments. init names the shipped
# model; to remake models/neuraltailor_outfits, point it at step 2:
#   --set train.init=data/models/step2
#   neuraltailor train configs/train/neuraltailor_cpu_outfits.yaml --output data/models/neuraltailor_outfits --nproc 2
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  init: ../../models/neuraltailor
  input: sim
  points: 500
  architecture: neuraltailor
  sizes: small
  outfits: 0.3
  epochs: 60
  batch: 16
  max_lr: 0.0003
  patience: 50
  max_hours: 1.2
  seed: 4
  threads: 1
  stitch_epochs: 10
  stitch_patience: 6
