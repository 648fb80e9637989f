# The networks alone (configs/neuraltailor_fast.yaml) with the fit check,
# without the default pipeline's second opinion: every predicted pattern is
# sewn and draped on the body by the project's simulator, and the draped
# garment is compared with the input (post.refit); a pattern that cannot be
# sewn gets a warning saying which gate failed and where. 0.2 to 4 s more per
# input (median 0.7 s on data/fresh_test). A scan in a frame of its own is
# draped where its surface fits the body best.
#   neuraltailor run configs/neuraltailor_refit.yaml --input SCANS/ --output PATTERNS/
# Per input, besides configs/neuraltailor_fast.yaml's files: summary.json's
# metadata "refit.sewn" and "refit.placed", and run_report.json's metrics
# refit.chamfer_cm (symmetric Chamfer distance, cm) and refit.sewn (1 or 0).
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
  - stage: nn.place_by_points
    with: {model: ../models/neuraltailor, weight: 0.6}
  # The stitch threshold is the model's own, tuned on validation patterns.
  - stage: nn.classify_stitches
    with: {model: ../models/neuraltailor}
  # Left-right symmetry after the stitches are classified (models/neuraltailor/CARD.md
  # gives the tables with and without it).
  - stage: post.symmetry
    with: {pairs: true, self: true, stitch_lengths: true}
  # The fit check, on the pattern as it will be written.
  - stage: post.refit
    with: {edge_cm: 1.75, cache: ../cache/body}
  - stage: io.write_pattern
    with: {formats: [json, svg, dxf, obj, attention, summary], source: prediction}
