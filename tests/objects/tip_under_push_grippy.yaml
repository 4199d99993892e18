# Issue 12 probe test object (tests/suite/probe_statics_sim.rs), sweep --seed 1 box 290: 20.2 kg on mu 0.88, CoM low: the push tips it at 18.7 N per hand (slides at 87 N), lifts at 99 N
name: tip_under_push_grippy
description: "20.2 kg on mu 0.88, CoM low: the push tips it at 18.7 N per hand (slides at 87 N), lifts at 99 N"
expected_strategy: pivot
kinematic:
  pose: { xyz: [0.5038, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.4477, 0.3538, 1.0947], center: [0, 0, 0.5473] }
  grasp_points:
    - { name: g, left: [-0.1638, 0.1769, 0.9677], right: [-0.1638, -0.1769, 0.9677] }
physical:
  mass_kg: 20.2207
  com_offset_m: [0.0410, 0.0026, -0.1387]
  floor_friction: 0.8758
  casters: false
