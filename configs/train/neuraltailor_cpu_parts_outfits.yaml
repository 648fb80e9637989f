# models/neuraltailor_parts_outfits, a fourth step for models/neuraltailor: the shipped (step-3, parts)
# model trained further on the whole of data/synthetic plus parts (30 % as
# many as the training garments, configs/train/neuraltailor_cpu_parts.yaml)
# and outfits (15 %, two training garments worn together,
# configs/train/neuraltailor_cpu_outfits.yaml) at once. Parts teach the model
# components apart (a split front without sleeves, a skirt without a top);
# outfits teach it components together that no single type has (sleeves with
# trousers, a top with a waistband).
#   neuraltailor train configs/train/neuraltailor_cpu_parts_outfits.yaml --output data/models/parts_outfits --nproc 2
# then copy its shape/, stitch/ and training logs to models/neuraltailor_parts_outfits
# (models/neuraltailor_parts_outfits/CARD.md).
# Running the same command again resumes from the last checkpoint.
train:
  data: ../../data/synthetic
  init: ../../models/neuraltailor
  input: sim
  points: 500
  architecture: neuraltailor
  sizes: small
  parts: 0.3
  outfits: 0.15
  epochs: 50
  batch: 16
  max_lr: 0.0002
  patience: 50
  max_hours: 0.8
  seed: 6
  threads: 1
  stitch_epochs: 10
  stitch_patience: 6
