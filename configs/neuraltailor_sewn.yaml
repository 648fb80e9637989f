# The default NeuralTailor pipeline, fit-checked, with a second opinion: every
# predicted pattern is sewn and draped on the body (post.refit, as
# configs/neuraltailor_refit.yaml does), and where it cannot be sewn the other
# shipped models predict it again, in turn (post.fallback); the first of their
# patterns that sews is written instead. A pattern that sews costs the fit
# check only (0.2 to 4 s per input on data/fresh_test); one that does not, up to two more
# predictions and fit checks. For garments in the body's frame (the synthetic
# ones, or scans placed on the same body). models/neuraltailor/CARD.md gives
# its tables.
#   neuraltailor run configs/neuraltailor_sewn.yaml --input SCANS/ --output PATTERNS/
# Per input, besides configs/neuraltailor_refit.yaml's files and figures:
# summary.json's metadata "fallback" (the fallback pipeline whose pattern was
# kept, "not needed", or why none sews).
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
  # Where the fit check failed: the parts-and-outfits model, then the outfit model.
  - stage: post.fallback
    with:
      pipelines: [fallback/neuraltailor_parts_outfits.yaml, fallback/neuraltailor_outfits.yaml]
  - stage: io.write_pattern
    with: {formats: [json, svg, dxf, obj, attention, summary], source: prediction}
