# jacket_hood: A hooded jacket: open front, long sleeves, a two-panel hood.
# Design overlap: Against jacket: the hood. Against tee_hood (unseen): open front and long sleeves.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: jacket_hood
split: seen
components:
  - component: bodice
    options: {front: open, neck: split, bottom: hem, waist_seam: front_back}
    params:
      bust_ease_cm: [12, 24]
      shoulder_inset_cm: [0, 2]
      neck_width_cm: [13, 18]
      neck_depth_front_cm: [8, 16]
      neck_depth_back_cm: [1.5, 3.5]
      neck_curve: [0.4, 0.8]
      armhole_drop_cm: [1, 4]
      armhole_scoop_front: [0.06, 0.18]
      armhole_scoop_back: [0.03, 0.12]
      front_gap_cm: [1, 5]
      hem_above_crotch_cm: [2, 15]
      hem_flare_cm: [0, 8]
  - component: sleeves
    params:
      length_cm: [48, 62]
      bicep_width_cm: [30, 38]
      cuff_width_cm: [20, 28]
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
