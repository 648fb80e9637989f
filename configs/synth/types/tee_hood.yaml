# tee_hood: A hooded T-shirt: tee with a hood (the neckline split for it).
# Design overlap: Components: bodice (as in tee), sleeves (tee), hood (jacket_hood). Against jacket_hood: whole front,
# short sleeves.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: tee_hood
split: unseen
components:
  - component: bodice
    options: {front: whole, neck: split, bottom: hem, waist_seam: front_back}
    params:
      bust_ease_cm: [6, 16]
      shoulder_inset_cm: [0, 2]
      neck_width_cm: [13, 18]
      # a front neckline at least 9 cm deep: with a shallower one the hood sits
      # behind the head and falls back (16 of 40 samples failed at [4, 10])
      neck_depth_front_cm: [9, 15]
      neck_depth_back_cm: [1.5, 3.5]
      neck_curve: [0.4, 0.8]
      armhole_drop_cm: [1, 4]
      armhole_scoop_front: [0.06, 0.18]
      armhole_scoop_back: [0.03, 0.12]
      hem_above_crotch_cm: [2, 20]
      hem_flare_cm: [0, 10]
  - component: sleeves
    params:
      length_cm: [15, 35]
      bicep_width_cm: [28, 38]
      cuff_width_cm: [24, 34]
      cap_chord_ratio: [0.8, 0.92]
  - component: hood
    params:
      height_cm: [30, 38]
      depth_cm: [26, 34]
      back_bulge: [0.75, 0.95]
      opening_bulge_cm: [0, 3]
connect:
  - [bodice.armholes, sleeves.armholes]
  - [bodice.neck, hood.neck]
