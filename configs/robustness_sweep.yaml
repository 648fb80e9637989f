# Robustness to noise, as the paper's noise figure: Table 1 and 2 on the test
# samples of the seen types and on the unseen types, with Gaussian noise of
# sigma 0 to 1 cm added to every point.
#   neuraltailor sweep configs/robustness_sweep.yaml --input data/fresh_test --output out/sweep
# writes sweep.csv, sweep.md and sweep.svg (Panel L2 and #Panels against sigma).
sweep:
  model: ../models/neuraltailor
  # The networks alone (configs/neuraltailor_fast.yaml): the default pipeline
  # adds a fit check of about 1 s per garment and level. noise.gaussian goes in
  # after pcl.resample.
  pipeline: neuraltailor_fast.yaml
  mesh: sim
  noise_sigma_cm: [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  seed: 0
