# Issue 12 probe test object (tests/suite/probe_statics_sim.rs), sweep --seed 1 box 78: 3.7 kg, CoM low and behind: lifts at 18.1 N per hand, near the 20 N cap
name: lift_at_ramp_end
description: "3.7 kg, CoM low and behind: lifts at 18.1 N per hand, near the 20 N cap"
expected_strategy: lift
kinematic:
  pose: { xyz: [0.5967, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.6335, 0.3695, 1.7478], center: [0, 0, 0.8739] }
  grasp_points:
    - { name: g, left: [-0.2567, 0.1848, 0.7037], right: [-0.2567, -0.1848, 0.7037] }
physical:
  mass_kg: 3.6900
  com_offset_m: [-0.1034, 0.0301, -0.2819]
  floor_friction: 0.6694
  casters: false
