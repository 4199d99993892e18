# tool_cart: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.225 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.04):
#   grasp low h = 0.60 m: c/h = 0.375 -> slide first (ratio c/h / mu = 9.38); tilt at 66.2 N, slide at 7.1 N
#   grasp high h = 0.80 m: c/h = 0.281 -> slide first (ratio c/h / mu = 7.03); tilt at 49.7 N, slide at 7.1 N
name: tool_cart
description: "Two-shelf service cart on casters"
expected_strategy: push   # m g = 176.6 N > 40 N, not liftable (eq. (21)); slides first at every grasp: c/h >= 7.03 mu
kinematic:
  pose: { xyz: [0.505, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.45, 0.4, 0.85], center: [0, 0, 0.4250] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.165, 0.2000, 0.60], right: [-0.165, -0.2000, 0.60] }
    - { name: high, left: [-0.165, 0.2000, 0.80], right: [-0.165, -0.2000, 0.80] }
physical:
  mass_kg: 18.0
  com_offset_m: [0, 0, 0]
  floor_friction: 0.04   # rolling resistance of the casters
  casters: true
