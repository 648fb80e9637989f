# wb_pants_straight: Pants with a waistband at the natural waist.
# Design overlap: Against pants_straight_sides: a 4-9 cm waistband reaching above the waist.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: wb_pants_straight
split: seen
components:
  - component: waistband
    options: {bottom_seam: quarters}
    params:
      width_cm: [4, 9]
      ease_cm: [2, 6]
      top_shift_cm: [0, 2]
  - component: pants
    params:
      length_cm: [75, 95]
      waist_ease_cm: [2, 6]
      hip_ease_cm: [4, 10]
      leg_width_cm: [15, 20]
      side_taper_cm: [3, 7]
      crotch_drop_cm: [1, 4]
      front_ext_cm: [3, 5]
      back_ext_cm: [6, 9]
      crotch_curve: [0.2, 0.5]
connect:
  - [waistband.bottom, pants.waist]
