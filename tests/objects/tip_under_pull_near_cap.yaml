# Issue 12 probe test object (tests/suite/probe_statics_sim.rs), sweep --seed 1 box 349: 10.6 kg, 1.84 m tall, CoM 0.10 m ahead: the pull tips it at 19.6 N per hand, lifts at 51.9 N
name: tip_under_pull_near_cap
description: "10.6 kg, 1.84 m tall, CoM 0.10 m ahead: the pull tips it at 19.6 N per hand, lifts at 51.9 N"
expected_strategy: pivot
kinematic:
  pose: { xyz: [0.6017, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.6434, 0.2981, 1.8370], center: [0, 0, 0.9185] }
  grasp_points:
    - { name: g, left: [-0.2617, 0.1491, 0.8298], right: [-0.2617, -0.1491, 0.8298] }
physical:
  mass_kg: 10.5751
  com_offset_m: [0.1019, -0.0166, 0.0469]
  floor_friction: 0.4795
  casters: false
