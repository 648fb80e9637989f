# tee: A T-shirt: whole front, short sleeves, a hem above the crotch.
# Design overlap: Against dresses: the hem stays 2-20 cm above the crotch,
# a dress hem is 12 cm or more below it. Against jackets: no front opening, sleeves 15-35 cm
# (jackets 48-62), less ease. Against tee_sleeveless: sleeves of 15 cm or more and shoulders
# at the shoulder point (inset 0-2 cm; sleeveless 3-7 cm).
# Lengths in cm; a parameter is a number or a range [min, max] sampled uniformly.
name: tee
split: seen
components:
  - component: bodice
    options: {front: whole, neck: whole, bottom: hem, waist_seam: front_back}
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
      hem_above_crotch_cm: [2, 20]
      hem_flare_cm: [0, 10]
  - component: sleeves
    params:
      length_cm: [15, 35]
      bicep_width_cm: [28, 38]
      cuff_width_cm: [24, 34]
      cap_chord_ratio: [0.8, 0.92]
connect:
  - [bodice.armholes, sleeves.armholes]
