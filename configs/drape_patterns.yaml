# Drape sewing patterns (specification.json files: a user's own, or predicted
# ones) on the body with the same simulator and quality gates as the synthetic
# dataset, and write the draped garment as OBJ with per-vertex panel labels.
#
#   neuraltailor run configs/drape_patterns.yaml --input PATTERNS/ --output DRAPED/
inputs: {include: ["specification.json", "*_specification.json"]}
pipeline:
  - stage: io.load_pattern
  # 30 substeps, not the dataset's 15: predicted seams whose two edges differ
  # in length close within the gate more often in smaller steps
  # (synth/drape.hpp, kSewingCheckSubsteps).
  - stage: synth.drape
    with: {edge_cm: 1.75, substeps: 30, cache: ../cache/body}
  - stage: io.write_mesh
    with: {file: draped.obj}
  - stage: io.write_pattern
    with: {formats: [svg]}
