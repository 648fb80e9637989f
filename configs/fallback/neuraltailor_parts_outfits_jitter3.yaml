# A fallback pipeline for post.fallback (configs/neuraltailor.yaml): as
# neuraltailor_parts_outfits.yaml, on the cloud with Gaussian noise of 0.3 cm
# (seed 3). The model's panel shapes vary a little from one sample of the
# surface to the next; where its first pattern reads other panel classes than
# the first model but cannot be sewn, these tries give it another chance to
# sew. Not a pipeline to run by itself.
pipeline:
  - stage: noise.gaussian
    with: {sigma: 0.3, seed: 3}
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
