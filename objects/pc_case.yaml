# pc_case: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.210 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.8):
#   grasp top h = 0.38 m: c/h = 0.553 -> tilt first (ratio c/h / mu = 0.69); tilt at 48.8 N, slide at 70.6 N
name: pc_case
description: "Desktop PC tower case on rubber feet"
expected_strategy: pivot  # m g = 88.3 N > 40 N, not liftable (eq. (21)); tilts first at every grasp: c/h <= 0.69 mu
kinematic:
  pose: { xyz: [0.490, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.42, 0.19, 0.43], center: [0, 0, 0.2150] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: top, left: [-0.150, 0.0950, 0.38], right: [-0.150, -0.0950, 0.38] }
physical:
  mass_kg: 9.0
  com_offset_m: [0, 0, 0]
  floor_friction: 0.8
  casters: false
