# wb_dress_sleeveless: A sleeveless dress with a waistband between bodice and skirt.
# Design overlap: Against dress_sleeveless: a 4-9 cm waistband at the waist.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: wb_dress_sleeveless
split: seen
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
    options: {bottom_seam: front_back}
    params:
      width_cm: [4, 9]
      ease_cm: [2, 6]
  - component: skirt
    options: {panels: "2"}
    params:
      length_cm: [40, 85]
      waist_ease_cm: [2, 6]
      hip_ease_cm: [4, 10]
      hem_ratio: [1.0, 1.5]
connect:
  - [bodice.waist, waistband.top]
  - [waistband.bottom, skirt.waist]
