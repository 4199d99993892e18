# Reference copy of the pivot strategy as first written (0.25 rad turns with the roll-up
# steps): strategy_motion.rs checks the primitives on these fixed numbers, independent of the
# catalog strategy tuned for reach (trees/strategies/pivot.yaml).
# Pivoting (paper Sec. III-B, Table I; Yoshida et al., paper ref. [3]): tip the object onto one
# front bottom corner, turn it about the vertical through that corner, put it down; alternate
# corners so that it "walks" forward. Proved by the Object Tilt / Slide Detection when the
# object tilts. Per corner turn of gamma = 0.25 rad the footprint centre advances by about
# w * gamma (w = half width): for the narrowest catalog object (pc_case, w = 0.095 m) 3 cycles
# x 2 turns advance about 0.14 m (issue 4 asks >= 0.10 m).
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
    # left front corner: tip forward onto the front edge, roll up the right side, turn, undo
    - rotate: { about: front_bottom_edge, angle_rad: 0.06, duration_s: 1.0 }
    - rotate: { about: left_front_corner, axis: [1, 0, 0], angle_rad: -0.03, duration_s: 0.5 }
    - rotate: { about: left_front_corner, axis: vertical, angle_rad: 0.25, duration_s: 1.5 }
    - rotate: { about: left_front_corner, axis: [1, 0, 0], angle_rad: 0.03, duration_s: 0.5 }
    - rotate: { about: front_bottom_edge, angle_rad: -0.06, duration_s: 1.0 }
    # right front corner: the mirror image, turning back to the original heading
    - rotate: { about: front_bottom_edge, angle_rad: 0.06, duration_s: 1.0 }
    - rotate: { about: right_front_corner, axis: [1, 0, 0], angle_rad: 0.03, duration_s: 0.5 }
    - rotate: { about: right_front_corner, axis: vertical, angle_rad: -0.25, duration_s: 1.5 }
    - rotate: { about: right_front_corner, axis: [1, 0, 0], angle_rad: -0.03, duration_s: 0.5 }
    - rotate: { about: front_bottom_edge, angle_rad: -0.06, duration_s: 1.0 }
