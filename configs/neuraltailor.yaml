# The default NeuralTailor pipeline: a garment scan in, its sewing pattern out.
#   neuraltailor run configs/neuraltailor.yaml --input SCANS/ --output PATTERNS/
# For each input: specification.json and pattern.svg (the pattern), panels.obj
# (the panels placed in 3D, in the input's frame, to overlay on the scan),
# attention.ply (the points coloured by the panel each was pooled into) and
# summary.json.
pipeline:
  - stage: io.load_scan
    with: {units: cm}
  # Into the training frame: cm (a metre- or millimetre-sized input is detected),
  # Y up, facing +Z, centred. Set up/front for scans from a Z-up scanner.
  - stage: pcl.align
    with: {units: auto, up: +y, front: +z, center: xz}
  # As many points as the model was trained with (models/neuraltailor/CARD.md).
  - stage: pcl.resample
    with: {points: 500, method: auto}
  - stage: nn.encode
    with: {model: ../models/neuraltailor}
  # padding_tolerance 0.3: tuned for this model on the validation set (CARD.md).
  - stage: nn.decode_panels
    with: {model: ../models/neuraltailor, padding_tolerance: 0.3}
  - stage: nn.classify_stitches
    with: {model: ../models/neuraltailor, threshold: 0.5}
  # Left-right symmetry after the stitches are classified (as `neuraltailor
  # eval --symmetry` measures it): Panel L2 7.3 -> 4.6 cm on seen types.
  - stage: post.symmetry
    with: {pairs: true, self: true, stitch_lengths: true}
  - stage: io.write_pattern
    with: {formats: [json, svg, obj, attention, summary], source: prediction}
