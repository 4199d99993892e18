# Issue 12 probe test object (tests/suite/probe_statics_sim.rs): 12 kg on casters, mu 0.03: slides at 1.8 N per hand
name: slide_low_friction
description: "12 kg on casters, mu 0.03: slides at 1.8 N per hand"
expected_strategy: push
kinematic:
  pose: { xyz: [0.5050, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.45, 0.35, 0.8], center: [0, 0, 0.4000] }
  grasp_points:
    - { name: g, left: [-0.1650, 0.1750, 0.7], right: [-0.1650, -0.1750, 0.7] }
physical:
  mass_kg: 12.0
  com_offset_m: [0, 0, 0]
  floor_friction: 0.03
  casters: true
