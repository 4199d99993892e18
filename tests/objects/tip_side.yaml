# Issue 12 probe test object (tests/suite/probe_statics_sim.rs): 4.7 kg, CoM 0.08 m left: the right side rises at 13.8 N per hand, lifts at 23.1 N
name: tip_side
description: "4.7 kg, CoM 0.08 m left: the right side rises at 13.8 N per hand, lifts at 23.1 N"
expected_strategy: pivot
kinematic:
  pose: { xyz: [0.4800, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.4, 0.4, 0.9], center: [0, 0, 0.4500] }
  grasp_points:
    - { name: g, left: [0.0000, 0.2000, 0.75], right: [0.0000, -0.2000, 0.75] }
physical:
  mass_kg: 4.7
  com_offset_m: [0.0, 0.08, 0]
  floor_friction: 0.5
  casters: false
