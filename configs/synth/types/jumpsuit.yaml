# jumpsuit: A jumpsuit with sleeves.
# Design overlap: Components: bodice split for pants (jumpsuit_sleeveless), sleeves (tee), pants.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: jumpsuit
split: unseen
components:
  - component: bodice
    options: {front: whole, neck: whole, bottom: waist, waist_seam: quarters}
    params:
      bust_ease_cm: [6, 16]
      shoulder_inset_cm: [0, 2]
      neck_width_cm: [13, 18]
      neck_depth_front_cm: [4, 10]
      neck_depth_back_cm: [1.5, 3.5]
      neck_curve: [0.4, 0.8]
      armhole_drop_cm: [1, 4]
      armhole_scoop_front: [0.06, 0.18]
      armhole_scoop_back: [0.03, 0.12]
      waist_shift_cm: [-2, 2]
      waist_ease_cm: [2, 8]
  - component: sleeves
    params:
      length_cm: [15, 35]
      bicep_width_cm: [28, 38]
      cuff_width_cm: [24, 34]
      cap_chord_ratio: [0.8, 0.92]
  - component: pants
    params:
      length_cm: [75, 100]
      waist_ease_cm: [2, 6]
      hip_ease_cm: [4, 10]
      leg_width_cm: [15, 20]
      side_taper_cm: [3, 7]
      crotch_drop_cm: [1, 4]
      front_ext_cm: [3, 5]
      back_ext_cm: [6, 9]
      crotch_curve: [0.2, 0.5]
connect:
  - [bodice.armholes, sleeves.armholes]
  - [bodice.waist, pants.waist]
