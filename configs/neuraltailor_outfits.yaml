# configs/neuraltailor_fast.yaml (the networks alone) with models/neuraltailor_outfits: for scans of
# people in two garments (a top over trousers or a skirt) as well as single
# garments. It gets the class set of 16 of 20 two-garment scans right, where
# models/neuraltailor gets 2, and is a little less accurate on single garments
# (models/neuraltailor_outfits/CARD.md).
#   neuraltailor run configs/neuraltailor_outfits.yaml --input SCANS/ --output PATTERNS/
# For each input the same files as configs/neuraltailor_fast.yaml writes. The
# default pipeline asks this model second where its patterns cannot be sewn.
pipeline:
  - stage: io.load_scan
    with: {units: cm}
  # Into the networks' frame: cm (a metre- or millimetre-sized input is
  # detected), Y up, facing +Z, the surface's centroid at the origin, so that
  # where the scanner put its origin does not matter. Set up/front for scans
  # from a Z-up scanner. The pattern is written back in the input's frame.
  - stage: pcl.align
    with: {units: auto, up: +y, front: +z, center: xyz}
  # As many points as the model was trained with (models/neuraltailor_outfits/CARD.md).
  - stage: pcl.resample
    with: {points: 500, method: auto}
  - stage: nn.encode
    with: {model: ../models/neuraltailor_outfits}
  # Panels where the presence logits of their group say so; edges up to the
  # first padding row.
  - stage: nn.decode_panels
    with: {model: ../models/neuraltailor_outfits}
  - stage: nn.place_by_points
    with: {model: ../models/neuraltailor_outfits, weight: 0.6}
  # The stitch threshold is the model's own, tuned on validation patterns.
  - stage: nn.classify_stitches
    with: {model: ../models/neuraltailor_outfits}
  # Left-right symmetry after the stitches are classified (models/neuraltailor/CARD.md
  # gives the tables with and without it).
  - stage: post.symmetry
    with: {pairs: true, self: true, stitch_lengths: true}
  - stage: io.write_pattern
    with: {formats: [json, svg, dxf, obj, attention, summary], source: prediction}
