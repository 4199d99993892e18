# speaker_cabinet: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.150 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.7):
#   grasp low h = 0.65 m: c/h = 0.231 -> tilt first (ratio c/h / mu = 0.33); tilt at 31.7 N, slide at 96.1 N
#   grasp high h = 0.85 m: c/h = 0.176 -> tilt first (ratio c/h / mu = 0.25); tilt at 24.2 N, slide at 96.1 N
name: speaker_cabinet
description: "Floor-standing loudspeaker cabinet on rubber feet"
expected_strategy: pivot  # m g = 137.3 N > 40 N, not liftable (eq. (21)); tilts first at every grasp: c/h <= 0.33 mu
kinematic:
  pose: { xyz: [0.430, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.3, 0.25, 0.9], center: [0, 0, 0.4500] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.090, 0.1250, 0.65], right: [-0.090, -0.1250, 0.65] }
    - { name: high, left: [-0.090, 0.1250, 0.85], right: [-0.090, -0.1250, 0.85] }
physical:
  mass_kg: 14.0
  com_offset_m: [0, 0, 0]
  floor_friction: 0.7
  casters: false
