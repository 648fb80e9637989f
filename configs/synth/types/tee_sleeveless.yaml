# tee_sleeveless: A sleeveless top: whole front, narrowed shoulders, deep armholes.
# Design overlap: Against tee: no sleeves and shoulders cut in by 3-7 cm with armholes 3-8 cm deeper than the
# armpit, so a wide sleeveless top does not read as a short sleeve. Against dress_sleeveless: the hem
# stays above the crotch. Against jacket_sleeveless: no front opening.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: tee_sleeveless
split: seen
components:
  - component: bodice
    options: {front: whole, neck: whole, bottom: hem, waist_seam: front_back}
    params:
      bust_ease_cm: [4, 12]
      shoulder_inset_cm: [3, 7]
      neck_width_cm: [14, 20]
      neck_depth_front_cm: [5, 14]
      neck_depth_back_cm: [1.5, 5]
      neck_curve: [0.4, 0.8]
      armhole_drop_cm: [3, 8]
      armhole_scoop_front: [0.08, 0.22]
      armhole_scoop_back: [0.05, 0.15]
      hem_above_crotch_cm: [2, 20]
      hem_flare_cm: [0, 10]
