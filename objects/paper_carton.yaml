# paper_carton: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.215 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.35):
#   grasp low h = 0.12 m: c/h = 1.792 -> slide first (ratio c/h / mu = 5.12); tilt at 219.7 N, slide at 42.9 N
#   grasp high h = 0.18 m: c/h = 1.194 -> slide first (ratio c/h / mu = 3.41); tilt at 146.5 N, slide at 42.9 N
name: paper_carton
description: "Carton of five reams of A4 copier paper"
expected_strategy: push   # m g = 122.6 N > 40 N, not liftable (eq. (21)); slides first at every grasp: c/h >= 3.41 mu
kinematic:
  pose: { xyz: [0.495, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.43, 0.29, 0.22], center: [0, 0, 0.1100] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.155, 0.1450, 0.12], right: [-0.155, -0.1450, 0.12] }
    - { name: high, left: [-0.155, 0.1450, 0.18], right: [-0.155, -0.1450, 0.18] }
physical:
  mass_kg: 12.5
  com_offset_m: [0, 0, 0]
  floor_friction: 0.35
  casters: false
