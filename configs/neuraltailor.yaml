# The default NeuralTailor pipeline: a garment scan in, a sewing pattern out
# that sews. Every predicted pattern is sewn and draped on the body
# (post.refit, the fit check). The parts-and-outfits model reads every scan
# too: where it reads other panel classes (whether the front is one panel or
# two halves aside), its pattern is kept if it sews
# (post.fallback, choose: disagreement), or else the first of its three
# readings of the cloud with a little noise that does. Where the pattern
# cannot be sewn, the two other shipped models (and the three noisy readings)
# predict it again in turn, and the first of their patterns that sews is
# written instead. A scan in a frame of its own (a
# scanner's origin) is draped where its surface fits the body best. Every
# input costs two predictions (one pass of each model's networks) and the fit
# check; where the models disagree, or the pattern cannot be sewn, more fit
# checks and predictions (0.25 to 17 s per input on data/fresh_test, median
# 0.61 s; the eight examples in 3.5 s on two threads).
# configs/neuraltailor_fast.yaml is the networks alone (about 50 scans/s;
# 8 % of its patterns cannot be sewn). models/neuraltailor/CARD.md gives the
# tables of both.
#   neuraltailor run configs/neuraltailor.yaml --input SCANS/ --output PATTERNS/
# For each input: specification.json, pattern.svg (with seam allowance, notches,
# grain lines) and pattern.dxf (DXF-AAMA) for the pattern, panels.obj (the panels
# placed in 3D, in the input's frame), attention.ply (the points coloured by the
# panel each was pooled into) and summary.json, whose metadata says whether the
# pattern was sewn ("refit.sewn"), where it was draped ("refit.placed"), and
# which model's pattern was kept ("fallback"); run_report.json has the metrics
# refit.sewn (1 or 0) and refit.chamfer_cm (the draped pattern's symmetric
# Chamfer distance to the input, cm).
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
  # The fit check, on the pattern as it will be written.
  - stage: post.refit
    with: {edge_cm: 1.75, cache: ../cache/body}
  # A second opinion: the parts-and-outfits model (trained on garments with a
  # component taken away and on two garments worn together) reads every input
  # too. Where it reads other panel classes than the first model, the garment is
  # likely unlike the first model's training types, and its pattern is kept if
  # it sews. Where it reads other classes but its pattern cannot be sewn, it
  # reads the cloud again with 0.3 cm of noise (its panel shapes vary a little
  # from one sample of the surface to the next), up to three times, and the
  # first of those patterns that reads other classes than the first model and
  # sews is kept (second_opinions: 4). Where the fit check failed: the
  # parts-and-outfits model, the outfit model, then the three noisy readings
  # (post.fallback asks the other second opinions last). Each fallback
  # pipeline ends with its own post.refit
  # (configs/fallback/), which `--set post.refit.OPTION=...` does not reach: set
  # it there too.
  - stage: post.fallback
    with:
      choose: disagreement
      second_opinions: 4
      # Whether the front is one panel or two halves is settled by the
      # read-out from the front's width (nn.decode_panels front_split_ratio),
      # in both models: a reading that differs only there is no disagreement
      # about the garment, and the first model's stands where it sews. With
      # front_split_ratio 0 (in this file and in configs/fallback/), leave
      # this out: the presence logits then decide the halves.
      settled_classes: [top_front_left]
      pipelines:
        - fallback/neuraltailor_parts_outfits.yaml
        - fallback/neuraltailor_parts_outfits_jitter1.yaml
        - fallback/neuraltailor_parts_outfits_jitter2.yaml
        - fallback/neuraltailor_parts_outfits_jitter3.yaml
        - fallback/neuraltailor_outfits.yaml
  - stage: io.write_pattern
    with: {formats: [json, svg, dxf, obj, attention, summary], source: prediction}
