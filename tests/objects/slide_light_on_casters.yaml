# Issue 12 probe test object (tests/suite/probe_statics_sim.rs), drawn by `sweep --count 500 --seed 1`
# (index 226) and run there with `--noise`: 6.06 kg on casters, mu 0.037: the push slides it at
# 1.1 N per hand (m g mu = 2.19 N), about what one wrist sensor's offset reads (up to 1 N per
# axis). Too heavy for f_z,th (2 x 20 N < 59.4 N): still, then slide (push).
name: slide_light_on_casters
description: "6.06 kg on casters, mu 0.037: slides at 1.1 N per hand, about a wrist sensor's offset"
expected_strategy: push
kinematic:
  pose: { xyz: [0.4532, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.3465, 0.3971, 1.1655], center: [0, 0, 0.5828] }
  grasp_points:
    - { name: g, left: [-0.1132, 0.1985, 0.7742], right: [-0.1132, -0.1985, 0.7742] }
physical:
  mass_kg: 6.0574
  com_offset_m: [0.0474, -0.0340, 0.0149]
  floor_friction: 0.0368
  casters: true
