# still_heavy: the drawer made 120 kg on a grippy floor (no casters): too heavy to lift, and
# it neither tilts nor slides within the push cap, so trees/carry.yaml fails "still everywhere".
name: still_heavy
description: "120 kg drawer unit without casters on a grippy floor: still everywhere"
expected_strategy: still
kinematic:
  pose: { xyz: [0.580, 0.0, 0.0], rpy: [0, 0, 0] }   # near face 0.28 m ahead of the ankles
  boxes:
    - { size: [0.6, 0.39, 0.75], center: [0, 0, 0.3750] }
  grasp_points:                 # on the side faces, 0.06 m behind the near face
    - { name: low, left: [-0.240, 0.1950, 0.65], right: [-0.240, -0.1950, 0.65] }
    - { name: high, left: [-0.240, 0.1950, 0.72], right: [-0.240, -0.1950, 0.72] }
physical:
  mass_kg: 120.0
  com_offset_m: [0, 0, 0]
  floor_friction: 0.9
  casters: false
