# storage_bin: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.200 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.3):
#   grasp rim h = 0.26 m: c/h = 0.769 -> slide first (ratio c/h / mu = 2.56); tilt at 113.2 N, slide at 44.1 N
name: storage_bin
description: "Plastic storage bin full of books, on a smooth floor"
expected_strategy: push   # m g = 147.2 N > 40 N, not liftable (eq. (21)); slides first at every grasp: c/h >= 2.56 mu
kinematic:
  pose: { xyz: [0.480, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.4, 0.35, 0.3], center: [0, 0, 0.1500] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: rim, left: [-0.140, 0.1750, 0.26], right: [-0.140, -0.1750, 0.26] }
physical:
  mass_kg: 15.0
  com_offset_m: [0, 0, 0]
  floor_friction: 0.3
  casters: false
