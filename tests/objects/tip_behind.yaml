# Issue 12 probe test object (tests/suite/probe_statics_sim.rs): 4.7 kg, CoM 0.08 m behind the grasp pair
name: tip_behind
description: "4.7 kg, CoM 0.08 m behind the grasp: tips backwards about its near edge at 11.5 N per hand, lifts at 23.1 N"
expected_strategy: pivot
kinematic:
  pose: { xyz: [0.4400, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.32, 0.35, 0.9], center: [0, 0, 0.4500] }
  grasp_points:
    - { name: g, left: [0.0000, 0.1750, 0.75], right: [0.0000, -0.1750, 0.75] }
physical:
  mass_kg: 4.7
  com_offset_m: [-0.08, 0.0, 0.0]
  floor_friction: 0.6
  casters: false
