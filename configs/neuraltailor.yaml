# The default NeuralTailor pipeline: a garment scan in, its sewing pattern out.
#   neuraltailor run configs/neuraltailor.yaml --input SCANS/ --output PATTERNS/
pipeline:
  - stage: io.load_scan
    with: {units: cm}
  - stage: pcl.resample
    with: {points: 2000, method: auto}
  - stage: nn.encode
    with: {model: ../models/neuraltailor}
  - stage: nn.decode_panels
    with: {model: ../models/neuraltailor}
  - stage: nn.classify_stitches
    with: {model: ../models/neuraltailor, threshold: 0.5}
  - stage: io.write_pattern
    with: {formats: [json, svg], source: prediction}
