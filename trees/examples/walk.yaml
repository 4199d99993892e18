# The robot alone (no object: an empty world) walks 2.0 m straight ahead, then turns 90° to
# the left in place (issue 13).
#   cargo run --release --bin bt-run -- trees/examples/walk.yaml --json
# The summary's robot_displacement_m, robot_yaw_rad and steps report where it got to.
main_tree: Walk
trees:
  Walk:
    sequence:
      name: walk_and_turn
      children:
        - walk_to: {name: forward_2m, x_m: 2.0, y_m: 0.0, yaw_rad: 0.0, frame: robot}
        - walk_to: {name: turn_left_90, x_m: 0.0, y_m: 0.0, yaw_rad: 1.5707963, frame: robot}
