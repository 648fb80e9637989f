# skirt_8_panels: A full skirt of eight gores.
# Design overlap: Hem 2.5-3.5 times the waist, above the 4-panel range (1.6-2.3).
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: skirt_8_panels
split: seen
components:
  - component: skirt
    options: {panels: "8"}
    params:
      length_cm: [35, 75]
      waist_ease_cm: [2, 6]
      hip_ease_cm: [4, 10]
      hem_ratio: [2.5, 3.5]
