# Issue 12 probe test object (tests/suite/probe_statics_sim.rs): 3.0 kg, CoM 0.12 m ahead: free to turn it would tip at 7.2 N per hand; lifts at 14.7 N
name: lift_ahead
description: "3.0 kg, CoM 0.12 m ahead: free to turn it would tip at 7.2 N per hand; lifts at 14.7 N"
expected_strategy: lift
kinematic:
  pose: { xyz: [0.5800, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.6, 0.35, 0.9], center: [0, 0, 0.4500] }
  grasp_points:
    - { name: g, left: [-0.2400, 0.1750, 0.75], right: [-0.2400, -0.1750, 0.75] }
physical:
  mass_kg: 3.0
  com_offset_m: [0.12, 0, 0]
  floor_friction: 0.5
  casters: false
