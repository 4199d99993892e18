# cupboard: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.293 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.6):
#   grasp low h = 0.90 m: c/h = 0.326 -> tilt first (ratio c/h / mu = 0.54); tilt at 64.5 N, slide at 118.9 N
#   grasp high h = 1.10 m: c/h = 0.266 -> tilt first (ratio c/h / mu = 0.44); tilt at 52.8 N, slide at 118.9 N
name: cupboard
description: "Cupboard, high friction (paper Fig. 16 (7)-(12): pivoted)"
expected_strategy: pivot  # m g = 198.2 N > 40 N, not liftable (eq. (21)); tilts first at every grasp: c/h <= 0.54 mu
kinematic:
  pose: { xyz: [0.573, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.586, 0.353, 1.816], center: [0, 0, 0.9080] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.233, 0.1765, 0.90], right: [-0.233, -0.1765, 0.90] }
    - { name: high, left: [-0.233, 0.1765, 1.10], right: [-0.233, -0.1765, 1.10] }
physical:
  mass_kg: 20.2
  com_offset_m: [0, 0, 0]
  floor_friction: 0.6
  casters: false
