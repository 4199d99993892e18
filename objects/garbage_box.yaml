# garbage_box: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.100 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.4):
#   grasp low h = 0.30 m: c/h = 0.333 -> tilt first (ratio c/h / mu = 0.83); tilt at 12.1 N, slide at 14.5 N
#   grasp high h = 0.48 m: c/h = 0.208 -> tilt first (ratio c/h / mu = 0.52); tilt at 7.6 N, slide at 14.5 N
name: garbage_box
description: "Garbage box (paper Fig. 16 (1)-(3): lifted)"
expected_strategy: lift   # m g = 36.3 N < 2 f_z,th = 40 N (eq. (21), f_z,th = 20 N per hand): margin 3.7 N
kinematic:
  pose: { xyz: [0.380, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.2, 0.31, 0.54], center: [0, 0, 0.2700] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.040, 0.1550, 0.30], right: [-0.040, -0.1550, 0.30] }
    - { name: high, left: [-0.040, 0.1550, 0.48], right: [-0.040, -0.1550, 0.48] }
physical:
  mass_kg: 3.7
  com_offset_m: [0, 0, 0]
  floor_friction: 0.4
  casters: false
