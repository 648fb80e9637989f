# pants_straight_sides: Pants without a waistband, sitting low (2-6 cm under the waist), straight sides.
# Design overlap: Against wb_pants_straight: no waistband, and the top sits 2-6 cm below the waist where
# waistband pants reach 0-2 cm above it. Against skirts: legs.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: pants_straight_sides
split: seen
components:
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
      top_shift_cm: [-6, -2]
