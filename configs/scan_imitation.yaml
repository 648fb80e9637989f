# The same evaluation on scan-imitation inputs (the meshes with the faces a
# scanner would not see removed), without and with a little noise.
#   neuraltailor sweep configs/scan_imitation.yaml --input data/medium --output out/scan_imitation
sweep:
  model: ../models/neuraltailor
  mesh: scan_imitation
  noise_sigma_cm: [0, 0.3]
  symmetry: true
  padding_tolerance: 0.3  # as configs/neuraltailor.yaml
  seed: 0
