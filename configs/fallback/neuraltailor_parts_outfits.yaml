# A fallback pipeline for post.fallback (configs/neuraltailor.yaml): the
# prediction of models/neuraltailor_parts_outfits from the aligned, resampled
# cloud, made symmetric and fit-checked. Not a pipeline to run by itself.
pipeline:
  - stage: nn.encode
    with: {model: ../../models/neuraltailor_parts_outfits}
  - stage: nn.decode_panels
    with: {model: ../../models/neuraltailor_parts_outfits}
  - stage: nn.place_by_points
    with: {model: ../../models/neuraltailor_parts_outfits, weight: 0.6}
  - stage: nn.classify_stitches
    with: {model: ../../models/neuraltailor_parts_outfits}
  - stage: post.symmetry
    with: {pairs: true, self: true, stitch_lengths: true}
  - stage: post.refit
    with: {edge_cm: 1.75, cache: ../../cache/body}
