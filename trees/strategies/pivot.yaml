# Pivoting (paper Sec. III-B, Table I; Yoshida et al., paper ref. [3]): tip the object onto one
# front bottom corner, turn it about the vertical through that corner, put it down; alternate
# corners so that it "walks" forward. Proved by the Object Tilt / Slide Detection when the
# object tilts. Per corner turn of gamma the footprint centre advances by about w * gamma
# (w = half width): for the narrowest pivoted catalog objects (pc_case and speaker_cabinet,
# w = 0.125 m) 4 cycles x 2 turns of 0.12 rad advance about 0.12 m (issue 4 asks >= 0.10 m).
# The robot does not step, so every hand stays within arm's reach: a turn of gamma about a far
# corner swings a hand at distance r from it by r * gamma (0.06 m for the cupboard's far hand).
name: pivot
priority: 3
description: "Alternate rotations about the front bottom corners, object tipped onto one corner."
key_motion:
  probe: tilt_slide
  verdict: tilt
  # Table I: (x_dot_th, *, 0, 0, beta_dot_th, *) with x_dot_th, beta_dot_th > eps.
  rate: { v: [">0", "*", 0, 0, ">$betadot_th", "*"], epsilon: "$betadot_th" }
  # Sec. III-B 3: theta_h > theta_h,th.
  displacement: { v: ["*", "*", "*", "*", ">$theta_h_th", "*"] }
grasp: highest               # Sec. III-D 2 / Fig. 6: tilting needs less force high
motion:
  cycles: 3
  steps:
    # left front corner: tip forward onto the front edge, turn about the corner, put it down
    - rotate: { about: front_bottom_edge, angle_rad: 0.05, duration_s: 0.8 }
    - rotate: { about: left_front_corner, axis: vertical, angle_rad: 0.08, duration_s: 1.2 }
    - rotate: { about: front_bottom_edge, angle_rad: -0.05, duration_s: 0.8 }
    # right front corner: the mirror image, turning back to the original heading
    - rotate: { about: front_bottom_edge, angle_rad: 0.05, duration_s: 0.8 }
    - rotate: { about: right_front_corner, axis: vertical, angle_rad: -0.08, duration_s: 1.2 }
    - rotate: { about: front_bottom_edge, angle_rad: -0.05, duration_s: 0.8 }
