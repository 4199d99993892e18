# push_heavy_near_cap: random box 56 of `sweep --count 120 --seed 7` (issue 12's draw), at the
# probing stance: 32.9 kg on a floor of friction 0.164, so 53 N of friction against the
# tilt/slide probe's push cap of 2 x 30 N. Before push.yaml's `preload` the push started with
# no target force, lagged 31 mm behind its plan 1.6 s into the first cycle, and the motion
# error stopped it (behaviors/src/leaves/probe_preload.rs has the statics).
name: push_heavy_near_cap
description: "32.9 kg tall box, floor friction 0.164: slides at 90 % of the push cap"
expected_strategy: push
kinematic:
  pose: { xyz: [0.4258, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.2915, 0.3442, 1.2515], center: [0, 0, 0.6257] }
  grasp_points:
    - { name: g, left: [-0.0858, 0.1721, 0.8050], right: [-0.0858, -0.1721, 0.8050] }
physical:
  mass_kg: 32.8641
  com_offset_m: [-0.0114, -0.0106, 0.1975]
  floor_friction: 0.1642
  casters: false
