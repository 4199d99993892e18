# Issue 12 probe test object (tests/suite/probe_statics_sim.rs), sweep box 1 of seed 1: 2.9 kg,
# 1.75 m tall and 0.64 m deep, centre of mass 0.16 m low and 0.03 m towards the robot, grasp at
# 0.83 m. m g = 28.4 N < 2 f_z,th = 40 N: lift. The pull tips it onto its far bottom edge first
# (10 mrad), and the floor lets go of that edge only at the weight, 14.2 N per hand.
name: lift_tipping_onto_far_edge
description: "2.9 kg, tall and deep: the pull tips it onto its far edge, then lifts it"
expected_strategy: lift
kinematic:
  pose: { xyz: [0.6019, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.6439, 0.3288, 1.7496], center: [0, 0, 0.8748] }
  grasp_points:
    - { name: g, left: [-0.2619, 0.1644, 0.8256], right: [-0.2619, -0.1644, 0.8256] }
physical:
  mass_kg: 2.8940
  com_offset_m: [-0.0327, -0.0278, -0.1573]
  floor_friction: 0.7866
  casters: false
