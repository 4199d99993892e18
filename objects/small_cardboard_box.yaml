# small_cardboard_box: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.150 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.45):
#   grasp mid h = 0.15 m: c/h = 1.000 -> slide first (ratio c/h / mu = 2.22); tilt at 11.8 N, slide at 5.3 N
#   grasp high h = 0.20 m: c/h = 0.750 -> slide first (ratio c/h / mu = 1.67); tilt at 8.8 N, slide at 5.3 N
name: small_cardboard_box
description: "Small cardboard box of light goods (paper Fig. 9: lifted)"
expected_strategy: lift   # m g = 11.8 N < 2 f_z,th = 40 N (eq. (21), f_z,th = 20 N per hand): margin 28.2 N
kinematic:
  pose: { xyz: [0.430, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.3, 0.3, 0.25], center: [0, 0, 0.1250] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: mid, left: [-0.090, 0.1500, 0.15], right: [-0.090, -0.1500, 0.15] }
    - { name: high, left: [-0.090, 0.1500, 0.20], right: [-0.090, -0.1500, 0.20] }
physical:
  mass_kg: 1.2
  com_offset_m: [0, 0, 0]
  floor_friction: 0.45
  casters: false
