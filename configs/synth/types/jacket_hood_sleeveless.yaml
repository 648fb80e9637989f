# jacket_hood_sleeveless: A sleeveless hooded jacket: open front, hood, no sleeves.
# Design overlap: Components: bodice with open front and split neckline, hood (jacket_hood).
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: jacket_hood_sleeveless
split: unseen
components:
  - component: bodice
    options: {front: open, neck: split, bottom: hem, waist_seam: front_back}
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
  - component: hood
    params:
      height_cm: [30, 38]
      depth_cm: [26, 34]
      back_bulge: [0.75, 0.95]
      opening_bulge_cm: [0, 3]
connect:
  - [bodice.neck, hood.neck]
