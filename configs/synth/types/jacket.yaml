# jacket: A jacket: open front (right front top_front, left front top_front_left), long sleeves.
# Design overlap: Against tee: the front is open (1-5 cm gap, deeper neck opening 8-16 cm), sleeves are long
# (48-62 cm), ease is larger (12-24 cm).
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: jacket
split: seen
components:
  - component: bodice
    options: {front: open, neck: whole, bottom: hem, waist_seam: front_back}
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
connect:
  - [bodice.armholes, sleeves.armholes]
