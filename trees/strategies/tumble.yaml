# Tumbling (paper Sec. II-A 2, ref. [7]): turn the object 90 degrees over its front (far) bottom
# edge so that it comes to lie on its former front face. Added as data only: no Rust knows about
# tumbling. It has no key motion: no probe proves it, a tree chooses it explicitly (priority 4
# only orders it after the probed strategies).
#
# Why a small rotation is a tumble. The robot does not step, so a hand moves only within arm's
# reach (about 0.1-0.15 m from its grasp), and a 90-degree turn of a floor object by hand is out
# of reach. A tall, thin object needs none of it: tipped over its front bottom edge past its
# balance angle atan((depth / 2) / (height / 2)), its centre of mass lies beyond that edge, and
# once released gravity alone completes the 90 degrees. For objects/panel.yaml (0.08 m deep,
# 1.10 m tall) the balance angle is atan(0.04 / 0.55) = 0.0726 rad (4.2 deg). Tipped to
# 0.15 rad the CoM is 0.55 sin(0.15) - 0.04 cos(0.15) = 0.043 m beyond the edge: the panel
# pulls on the hands with m g 0.043 / 0.95 = 3.5 N, and the hands at 0.95 m travel 0.95 x 0.15
# = 0.14 m forward and 11 mm down (within reach). The tree then releases and waits for it to land.
# Why 0.15 rad and not less: once open, the right hand still touches the panel's side face (the
# sim's gripper does not retract its fingers), and at a 0.12 rad tip its friction held the
# panel at 8.5 deg (measured). At 0.15 rad the panel is held at 8.9 deg and falls when released
# (tests/suite/tumble_sim.rs); a plan of 0.05 rad (below the balance angle) stays standing.
name: tumble
priority: 4
description: "Tip the object over its front bottom edge past its balance angle; released, it falls onto its front face."
grasp: highest               # the farther from the edge, the smaller the force for the moment
motion:
  cycles: 1
  steps:
    # Positive about the front bottom edge tips the top forward (primitive.rs, robot_io.rs).
    - rotate: { about: front_bottom_edge, angle_rad: 0.15, duration_s: 3.0 }
    # Hold briefly so that the object settles at the tip angle before the release.
    - hold: { duration_s: 0.5 }
