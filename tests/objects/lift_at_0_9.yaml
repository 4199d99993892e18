# Issue 12 probe test object (tests/suite/probe_statics_sim.rs): 3.7 kg on a high-friction floor: lifts at 18.1 N per hand, 0.91 f_z,th
name: lift_at_0_9
description: "3.7 kg on a high-friction floor: lifts at 18.1 N per hand, 0.91 f_z,th"
expected_strategy: lift
kinematic:
  pose: { xyz: [0.4300, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.3, 0.35, 0.9], center: [0, 0, 0.4500] }
  grasp_points:
    - { name: g, left: [-0.0900, 0.1750, 0.75], right: [-0.0900, -0.1750, 0.75] }
physical:
  mass_kg: 3.7
  com_offset_m: [0.02, 0, 0]
  floor_friction: 0.9
  casters: false
