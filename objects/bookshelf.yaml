# bookshelf: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.150 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.5):
#   grasp low h = 0.90 m: c/h = 0.167 -> tilt first (ratio c/h / mu = 0.33); tilt at 29.4 N, slide at 88.3 N
#   grasp high h = 1.10 m: c/h = 0.136 -> tilt first (ratio c/h / mu = 0.27); tilt at 24.1 N, slide at 88.3 N
name: bookshelf
description: "Narrow bookshelf, empty, on felt-less feet"
expected_strategy: pivot  # m g = 176.6 N > 40 N, not liftable (eq. (21)); tilts first at every grasp: c/h <= 0.33 mu
kinematic:
  pose: { xyz: [0.430, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.3, 0.4, 1.2], center: [0, 0, 0.6000] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.090, 0.2000, 0.90], right: [-0.090, -0.2000, 0.90] }
    - { name: high, left: [-0.090, 0.2000, 1.10], right: [-0.090, -0.2000, 1.10] }
physical:
  mass_kg: 18.0
  com_offset_m: [0, 0, 0]
  floor_friction: 0.5
  casters: false
