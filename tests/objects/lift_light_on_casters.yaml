# Issue 12 probe test object (tests/suite/probe_statics_sim.rs), sweep --seed 1 box 493: 1.0 kg on casters (mu 0.04), CoM 0.12 m ahead: lifts at 5.1 N per hand
name: lift_light_on_casters
description: "1.0 kg on casters (mu 0.04), CoM 0.12 m ahead: lifts at 5.1 N per hand"
expected_strategy: lift
kinematic:
  pose: { xyz: [0.5907, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.6214, 0.2936, 1.3232], center: [0, 0, 0.6616] }
  grasp_points:
    - { name: g, left: [-0.2507, 0.1468, 0.9299], right: [-0.2507, -0.1468, 0.9299] }
physical:
  mass_kg: 1.0337
  com_offset_m: [0.1239, -0.0126, -0.0533]
  floor_friction: 0.0395
  casters: true
