# The point-cloud part of the NeuralTailor pipeline: read each scan, sample
# 2000 points uniformly by area (as the networks expect), drop outliers, and
# write the cloud; where the scan has a ground-truth specification.json beside
# it, write that pattern as JSON and SVG too.
#
#   neuraltailor run configs/pointcloud.yaml --input examples --output out/points
pipeline:
  - stage: io.load_scan
    with: {units: cm}
  - stage: pcl.resample
    with: {points: 2000, method: auto, seed: 0}
  - stage: io.write_cloud
    with: {file: points.ply}
  - stage: io.write_pattern
    with: {formats: [json, svg], source: auto, required: false}
