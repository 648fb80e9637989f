# The point-cloud part of the pipeline, as the command tests run it.
pipeline:
  - stage: io.load_scan
  - stage: pcl.resample
    with: {points: 100, method: auto, seed: 7}
  - stage: noise.gaussian
    with: {sigma: 0.2}
  - stage: io.write_cloud
