# lift_light_tall: random box 8 of `sweep --count 120 --seed 7` (issue 12's draw), at the
# probing stance: 2.9 kg, 1.1 m tall, slippery floor. Carried 0.6 m, the robot's feet turn
# on the floor as they support (README, Known gaps), and with the IK's feet on the walk plan
# the box turned with them, 2.6 degrees off its plan at the put-down, which the motion error
# stopped; with lift.yaml's `feet: estimate` it keeps its heading.
name: lift_light_tall
description: "2.9 kg, 1.1 m tall box on a slippery floor: lifted and carried"
expected_strategy: lift
kinematic:
  pose: { xyz: [0.5314, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.5028, 0.2855, 1.0965], center: [0, 0, 0.5482] }
  grasp_points:
    - { name: g, left: [-0.1914, 0.1428, 0.8373], right: [-0.1914, -0.1428, 0.8373] }
physical:
  mass_kg: 2.8611
  com_offset_m: [-0.0158, -0.0069, -0.1508]
  floor_friction: 0.0933
  casters: false
