# The networks alone: a garment scan in, its sewing pattern out, with no fit
# check. About 50 scans/s on two threads over the examples, against 1.2 for
# the default (configs/neuraltailor.yaml), but 8 % of its patterns cannot be sewn
# (models/neuraltailor/CARD.md). For sweeps over noise and for throughput.
#   neuraltailor run configs/neuraltailor_fast.yaml --input SCANS/ --output PATTERNS/
# For each input: specification.json, pattern.svg (with seam allowance, notches,
# grain lines) and pattern.dxf (DXF-AAMA) for the pattern, panels.obj (the panels
# placed in 3D, in the input's frame), attention.ply (the points coloured by the
# panel each was pooled into) and summary.json.
pipeline:
  - stage: io.load_scan
    with: {units: cm}
  # Into the networks' frame: cm (a metre- or millimetre-sized input is
  # detected), Y up, facing +Z, the surface's centroid at the origin, so that
  # where the scanner put its origin does not matter. Set up/front for scans
  # from a Z-up scanner. The pattern is written back in the input's frame.
  - stage: pcl.align
    with: {units: auto, up: +y, front: +z, center: xyz}
  # As many points as the model was trained with (models/neuraltailor/CARD.md).
  - stage: pcl.resample
    with: {points: 500, method: auto}
  - stage: nn.encode
    with: {model: ../models/neuraltailor}
  # Panels where the presence logits of their group say so; edges up to the
  # first padding row.
  - stage: nn.decode_panels
    with: {model: ../models/neuraltailor}
  # Each panel moves 0.6 of the way from the network's translation to where
  # the points of its class put it (the model's point segmenter; the weight
  # was chosen on data/fresh_tuning: models/neuraltailor/CARD.md).
  - stage: nn.place_by_points
    with: {model: ../models/neuraltailor, weight: 0.6}
  # The stitch threshold is the model's own, tuned on validation patterns.
  - stage: nn.classify_stitches
    with: {model: ../models/neuraltailor}
  # Left-right symmetry after the stitches are classified (models/neuraltailor/CARD.md
  # gives the tables with and without it).
  - stage: post.symmetry
    with: {pairs: true, self: true, stitch_lengths: true}
  - stage: io.write_pattern
    with: {formats: [json, svg, dxf, obj, attention, summary], source: prediction}
