# skirt_4_panels: A flared skirt of four gores (front, left, back, right).
# Design overlap: Hem 1.6-2.3 times the waist: between the 2-panel (1.0-1.4) and 8-panel (2.5-3.5) ranges.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: skirt_4_panels
split: seen
components:
  - component: skirt
    options: {panels: "4"}
    params:
      length_cm: [35, 75]
      waist_ease_cm: [2, 6]
      hip_ease_cm: [4, 10]
      hem_ratio: [1.6, 2.3]
