# Issue 12 probe test object (tests/suite/probe_statics_sim.rs): 4.7 kg, CoM 0.08 m ahead of centre: tips at 9.3 N per hand, lifts at 23.1 N
name: tip_ahead
description: "4.7 kg, CoM 0.08 m ahead of centre: tips at 9.3 N per hand, lifts at 23.1 N"
expected_strategy: pivot
kinematic:
  pose: { xyz: [0.5300, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.5, 0.35, 0.9], center: [0, 0, 0.4500] }
  grasp_points:
    - { name: g, left: [-0.1900, 0.1750, 0.75], right: [-0.1900, -0.1750, 0.75] }
physical:
  mass_kg: 4.7
  com_offset_m: [0.08, 0, 0]
  floor_friction: 0.5
  casters: false
