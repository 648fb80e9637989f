# The same evaluation on scan-imitation inputs (the meshes with the faces a
# scanner would not see removed), without and with a little noise.
#   neuraltailor sweep configs/scan_imitation.yaml --input data/fresh_test --output out/scan_imitation
sweep:
  model: ../models/neuraltailor
  # The networks alone, as configs/robustness_sweep.yaml. noise.gaussian goes in
  # after pcl.resample.
  pipeline: neuraltailor_fast.yaml
  mesh: scan_imitation
  noise_sigma_cm: [0, 0.3]
  seed: 0
