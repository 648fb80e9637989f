# configs/neuraltailor_fast.yaml (the networks alone) with models/neuraltailor_parts_outfits, the default
# model trained one step further with parts and outfits together: the panel
# set of unseen garment types is right more often (73 % of data/fresh_test's
# unseen-type garments, the default model: 46 %) and all but one of its
# seen-type patterns drape again, but fewer unseen-type patterns can be sewn
# (jumpsuits), and fewer of all (87 % against 92 %); for two-garment scans,
# configs/neuraltailor_outfits.yaml (models/neuraltailor_parts_outfits/CARD.md).
#   neuraltailor run configs/neuraltailor_parts_outfits.yaml --input SCANS/ --output PATTERNS/
# For each input the same files as configs/neuraltailor_fast.yaml writes. The
# default pipeline asks this model first where its patterns cannot be sewn.
pipeline:
  - stage: io.load_scan
    with: {units: cm}
  # Into the networks' frame: cm (a metre- or millimetre-sized input is
  # detected), Y up, facing +Z, the surface's centroid at the origin, so that
  # where the scanner put its origin does not matter. Set up/front for scans
  # from a Z-up scanner. The pattern is written back in the input's frame.
  - stage: pcl.align
    with: {units: auto, up: +y, front: +z, center: xyz}
  # As many points as the model was trained with (models/neuraltailor_parts_outfits/CARD.md).
  - stage: pcl.resample
    with: {points: 500, method: auto}
  - stage: nn.encode
    with: {model: ../models/neuraltailor_parts_outfits}
  # Panels where the presence logits of their group say so; edges up to the
  # first padding row.
  - stage: nn.decode_panels
    with: {model: ../models/neuraltailor_parts_outfits}
  - stage: nn.place_by_points
    with: {model: ../models/neuraltailor_parts_outfits, weight: 0.6}
  # The stitch threshold is the model's own, tuned on validation patterns.
  - stage: nn.classify_stitches
    with: {model: ../models/neuraltailor_parts_outfits}
  # Left-right symmetry after the stitches are classified (models/neuraltailor/CARD.md
  # gives the tables with and without it).
  - stage: post.symmetry
    with: {pairs: true, self: true, stitch_lengths: true}
  - stage: io.write_pattern
    with: {formats: [json, svg, dxf, obj, attention, summary], source: prediction}
