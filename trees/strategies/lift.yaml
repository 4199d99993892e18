# Lifting (paper Sec. III-C, Table II): tried first (Sec. III-D 1: a light object is easiest
# to carry off the floor). Proved by the Object Leaving Floor Detection.
name: lift
priority: 1
description: "Raise the object off the floor, carry it forward, put it down."
key_motion:
  probe: leaving_floor
  verdict: lifted
  # Table II: (*, *, z_dot_th, 0, 0, 0) with z_dot_th > eps. The leaving_floor probe measures
  # forces, not this motion (see spo::leaving_floor); the pattern is kept for any probe that
  # observes the object's velocity directly.
  rate: { v: ["*", "*", ">0.01", 0, 0, 0], epsilon: 0.05 }
grasp: nearest_centre        # Sec. III-D 2: the shape centre stands in for the unknown CoM
motion:
  cycles: 1
  steps:
    - raise: { dz_m: 0.07, duration_s: 2.0 }                  # >= 5 cm off the floor
    - translate: { by_m: [0.12, 0, 0], duration_s: 3.0 }       # carry >= 0.1 m
    - walk: { to: goal, duration_s: 30.0 }    # with a goal: walk the rest of the way with it
    - hold: { duration_s: 0.5 }
    - raise: { dz_m: -0.07, duration_s: 2.0 }                 # put it down
# The IK stands on the measured feet while lifting and carrying (README, Walking, "The feet on
# the estimate"): the feet turn on the floor as they support (a simulator creep), and with the
# IK on the walk plan a light box turned with them, 2.6 degrees at its put-down, and the motion
# error stopped it (session 17: 3 of seed 7's 44 random lifts, 7 of seed 9's 37).
feet: estimate
