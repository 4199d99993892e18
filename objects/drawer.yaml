# drawer: strategy from the statics below; sizes [x depth, y width, z height] m.
# Width (y) is the face-to-face span between the hands, chosen <= 0.45 m for HRP-2's arms.
# Pushed at grasp height h on the near face with f_hz = 0, eq. (13) tilts at f_hx >= c m g / h
# with c = 0.300 m (half depth: the CoM above the far bottom edge), eq. (14) slides at f_hx > mu m g.
# Tilt comes first iff c / h < mu (mu = 0.05):
#   grasp low h = 0.30 m: c/h = 1.000 -> slide first (ratio c/h / mu = 20.00); tilt at 259.0 N, slide at 12.9 N
#   grasp high h = 0.55 m: c/h = 0.545 -> slide first (ratio c/h / mu = 10.91); tilt at 141.3 N, slide at 12.9 N
name: drawer
description: "Drawer unit on casters (paper Fig. 16 (4)-(6): pushed)"
expected_strategy: push   # m g = 259.0 N > 40 N, not liftable (eq. (21)); slides first at every grasp: c/h >= 10.91 mu
kinematic:
  pose: { xyz: [0.580, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.6, 0.39, 0.61], center: [0, 0, 0.3050] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.240, 0.1950, 0.30], right: [-0.240, -0.1950, 0.30] }
    - { name: high, left: [-0.240, 0.1950, 0.55], right: [-0.240, -0.1950, 0.55] }
physical:
  mass_kg: 26.4
  com_offset_m: [0, 0, 0]
  floor_friction: 0.05   # rolling resistance of the casters
  casters: true
