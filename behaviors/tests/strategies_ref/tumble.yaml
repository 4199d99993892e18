# Reference copy of a 90-degree tumble as first written: strategy_motion.rs checks the rotate
# primitive on it, independent of the catalog tumble strategy (trees/strategies/tumble.yaml).
# Tumbling (paper Sec. II-A 2, ref. [7]): rotate the object 90 degrees over its front bottom
# edge, so that it lies on its former front face. Added as data only: no Rust change. It has no
# key motion: a tree chooses it explicitly (priority only orders it after the probed ones).
name: tumble
priority: 4
description: "Tip the object forward by 90 degrees over its front bottom edge."
grasp: highest               # the farther from the edge, the smaller the force for the moment
motion:
  cycles: 1
  steps:
    - rotate: { about: front_bottom_edge, angle_rad: 1.5707963267948966, duration_s: 6.0 }
    - hold: { duration_s: 0.5 }
