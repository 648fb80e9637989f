# skirt_waistband: A two-panel skirt with a waistband.
# Design overlap: Components: waistband (wb_pants_straight, wb_dress_sleeveless), skirt of 2 panels (skirt_2_panels).
# Against skirt_2_panels: the waistband.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: skirt_waistband
split: unseen
components:
  - component: waistband
    options: {bottom_seam: front_back}
    params:
      width_cm: [4, 9]
      ease_cm: [2, 6]
      top_shift_cm: [0, 2]
  - component: skirt
    options: {panels: "2"}
    params:
      length_cm: [35, 75]
      waist_ease_cm: [2, 6]
      hip_ease_cm: [4, 10]
      hem_ratio: [1.0, 1.4]
connect:
  - [waistband.bottom, skirt.waist]
