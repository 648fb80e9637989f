# skirt_2_panels: A skirt of a front and a back panel: straight to A-line.
# Design overlap: Against skirt_4_panels / skirt_8_panels: the hem is 1.0-1.4 times the waist (4 panels 1.6-2.3,
# 8 panels 2.5-3.5), so the flare tells the types apart. Against skirt_waistband: no waistband.
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: skirt_2_panels
split: seen
components:
  - component: skirt
    options: {panels: "2"}
    params:
      length_cm: [35, 75]
      waist_ease_cm: [2, 6]
      hip_ease_cm: [4, 10]
      hem_ratio: [1.0, 1.4]
