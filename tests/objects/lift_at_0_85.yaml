# Issue 12 probe test object (tests/suite/probe_statics_sim.rs): 3.4 kg: lifts at 16.7 N per hand, 0.83 f_z,th
name: lift_at_0_85
description: "3.4 kg: lifts at 16.7 N per hand, 0.83 f_z,th"
expected_strategy: lift
kinematic:
  pose: { xyz: [0.4800, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.4, 0.35, 0.9], center: [0, 0, 0.4500] }
  grasp_points:
    - { name: g, left: [-0.1400, 0.1750, 0.75], right: [-0.1400, -0.1750, 0.75] }
physical:
  mass_kg: 3.4
  com_offset_m: [0.0, 0, 0]
  floor_friction: 0.5
  casters: false
