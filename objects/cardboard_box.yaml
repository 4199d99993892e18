# cardboard_box: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.150 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.5):
#   grasp low h = 0.25 m: c/h = 0.600 -> slide first (ratio c/h / mu = 1.20); tilt at 21.8 N, slide at 18.1 N
#   grasp high h = 0.40 m: c/h = 0.375 -> tilt first (ratio c/h / mu = 0.75); tilt at 13.6 N, slide at 18.1 N
name: cardboard_box
description: "Cardboard box, 3.7 kg (paper Table III: tilted on purpose)"
expected_strategy: lift   # m g = 36.3 N < 2 f_z,th = 40 N (eq. (21), f_z,th = 20 N per hand): margin 3.7 N
kinematic:
  pose: { xyz: [0.430, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.3, 0.35, 0.45], center: [0, 0, 0.2250] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.090, 0.1750, 0.25], right: [-0.090, -0.1750, 0.25] }
    - { name: high, left: [-0.090, 0.1750, 0.40], right: [-0.090, -0.1750, 0.40] }
physical:
  mass_kg: 3.7
  com_offset_m: [0, 0, 0]
  floor_friction: 0.5
  casters: false
