# Issue 12 probe test object (tests/suite/probe_statics_sim.rs), sweep box 15 of seed 1: 18.6 kg on
# casters, mu 0.033, grasp at 0.99 m: slides at 3.0 N per hand, far below the push cap and the
# tipping force. Just past breakaway it accelerates at about 0.04 m/s^2, so its speed reaches
# the grasp-level slide line h beta_dot_th + xdot_mrg = 0.0129 m/s only 0.26 s after it moves.
name: slide_heavy_on_casters
description: "18.6 kg on casters, mu 0.033: a slow slide"
expected_strategy: push
kinematic:
  pose: { xyz: [0.5440, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.5280, 0.3854, 1.1806], center: [0, 0, 0.5903] }
  grasp_points:
    - { name: g, left: [-0.2040, 0.1927, 0.9940], right: [-0.2040, -0.1927, 0.9940] }
physical:
  mass_kg: 18.6459
  com_offset_m: [0.0054, -0.0339, 0.1147]
  floor_friction: 0.0334
  casters: true
