# wb_jumpsuit_sleeveless: A sleeveless jumpsuit with a waistband.
# Design overlap: Components: bodice (jumpsuit_sleeveless), waistband split for pants (wb_pants_straight), pants.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: wb_jumpsuit_sleeveless
split: unseen
components:
  - component: bodice
    options: {front: whole, neck: whole, bottom: waist, waist_seam: front_back}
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
      waist_shift_cm: [2, 4]
      waist_ease_cm: [2, 6]
  - component: waistband
    options: {bottom_seam: quarters}
    params:
      width_cm: [4, 9]
      ease_cm: [2, 6]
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
  - [bodice.waist, waistband.top]
  - [waistband.bottom, pants.waist]
