# Paper Table III: tilt the object by 7 degrees about its front (far) bottom edge and hold it
# there, to compare the achieved angle with and without the target-force estimator (eq. 29).
# No key motion: a tree chooses it explicitly (trees/examples/table3_tilt.yaml).
name: tilt7
priority: 10
description: "Tilt forward by 7 degrees over the front bottom edge and hold (paper Table III)."
grasp: highest               # as pivoting: the least force for the tilting moment (Fig. 6)
motion:
  cycles: 1
  steps:
    - rotate: { about: front_bottom_edge, angle_rad: 0.12217304763960307, duration_s: 4.0 }  # 7 deg
    - hold: { duration_s: 2.0 }
# Held at an angle, the object's moment about the line through the two grasp points turns it
# with the hands: with the default rotational impedance (200 N m/rad) the hands yielded 0.02 rad
# on the cardboard box and it ended at 8.7 degrees. Stiff rotation, and turning the hands back by
# the grip's own deflection, hold the object itself at 7 degrees (measured 7.19 degrees). Lift,
# push, pivot and tumble keep the defaults: with these settings they failed (README, gaps).
hands: { rotation_stiffness_nm_rad: 5000.0, grip_compensation: true }
