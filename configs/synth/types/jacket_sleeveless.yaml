# jacket_sleeveless: A sleeveless jacket (vest): open front, no sleeves.
# Design overlap: Components: bodice with open front (jacket). Against tee_sleeveless: the front opening.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: jacket_sleeveless
split: unseen
components:
  - component: bodice
    options: {front: open, neck: whole, bottom: hem, waist_seam: front_back}
    params:
      bust_ease_cm: [10, 20]
      shoulder_inset_cm: [3, 7]
      neck_width_cm: [14, 20]
      neck_depth_front_cm: [8, 18]
      neck_depth_back_cm: [1.5, 5]
      neck_curve: [0.4, 0.8]
      armhole_drop_cm: [3, 8]
      armhole_scoop_front: [0.08, 0.22]
      armhole_scoop_back: [0.05, 0.15]
      front_gap_cm: [1, 5]
      hem_above_crotch_cm: [2, 15]
      hem_flare_cm: [0, 8]
