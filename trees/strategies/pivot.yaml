# Pivoting (paper Sec. III-B, Table I; Yoshida et al., paper ref. [3]): tip the object onto one
# front bottom corner, turn it about the vertical through that corner, put it back on its front
# edge; alternate corners so that it "walks" forward. Proved by the Object Tilt / Slide
# Detection when the object tilts.
#
# Onto one corner, not one edge: tipped forward only, the object stands on both front corners,
# and a turn about one of them drags the other over the floor against mu N / 2 (about 60 N for
# the cupboard), which the hands cannot give; the turn stalled (measured: 0.05 of 0.08 rad). So
# a cycle tips forward 0.03 rad over the front edge (the back edge rises depth x 0.03: 9 mm
# on the 0.30 m deep bookshelf, 13.5 mm on the 0.45 m cupboard), rolls 0.03 rad over the left
# corner (the right corner rises by width x 0.03, 1 cm on the cupboard), turns 0.08 rad about it, rolls
# back, does the mirror image about the right corner, and sets the object down. Held on one
# corner, the hands carry the gravity moment about it: m g times the CoM's horizontal distance
# from the corner over the grasp height, about 35 N forward and 35 N sideways for the cupboard.
# Lifting one side onto the other corner, the lifting hand also carries a vertical force that
# the target force of eq. (29) (one direction for the whole strategy) does not plan. The
# hands' impedance is stiffened to 6000 N/m for both (`hands:` below): at the default 400 N/m
# the sideways force took the 3 cm roll back out of the motion (the corner rose 2 mm instead
# of 10); at 2000 N/m the left hand's 10 N of unplanned load still took 5 mm of the 10.6 mm
# roll onto the right corner, and that corner was dragged instead of pivoted (measured on the
# cupboard: 0.074 m after six cycles, against 0.151 m at 6000 N/m).
#
# Per corner turn of gamma the footprint centre advances by about (width / 2) gamma, so a cycle
# of two turns advances width x gamma: 0.020 m for the PC case and the speaker cabinet (0.25 m
# wide) at 0.08 rad, 0.028 m for the cupboard. Seven cycles plan 0.14-0.22 m.
#
# The tip is the cycle's largest reach: a hand at height h swings forward by h x tip angle
# (4.3 cm on the speaker cabinet at 0.85 m with the 0.05 rad used before; 2.6 cm now), and the
# first cycle beyond the hands' reach is refused.
#
# Speed: 0.15 rad/s for the tip and the rolls, 0.27 rad/s for the turns, a 1.8 s cycle, chosen
# for the mission's wall time, which is mostly simulated time (README, Performance). Measured
# (session 15, the five pivot objects to goals 0.6 m ahead, with the stance walks below): every
# goal reached, 10-18 % less simulated time than the 2.7 s cycle (0.1 and 0.18 rad/s) that
# came before. Session 15 took it back when 3 of 78 random pivots at arm's reach lost a hand
# (`sweep --count 300 --seed 7 --execute`; none at 2.7 s): where a hand's arm reached a joint
# stop, the whole-body IK turned the hip and chest yaws at their rated 3.5 rad/s and yanked the
# grasps. Since the IK caps those at 1 rad/s (session 16, `IkConfig::speed_limits`), the same
# sweep pivots all 80 of its pivots with this cycle, and 120 random boxes carried to goals
# 0.6 m ahead (`sweep --count 120 --seed 7 --execute --goal-ahead 0.6 --max-time 300`) reach
# 29 of 30 pivot goals in a median 89 s, against 25 of 30 in 132 s at 2.7 s.
# At arm's reach, earlier sessions measured for the speaker cabinet, cupboard, bookshelf and
# PC case 0.112, 0.164, 0.135, 0.130 m at the 2.7 s cycle, 0.121, 0.194, 0.160, 0.129 m at 4/3
# of it and 0.119, 0.198, 0.079, 0.131 m at 8/3 of it: slower is mostly a little further, but
# not always, and the outcomes move by centimetres with small changes.
#
# Each cycle is planned from where the hands say the object is (execute_strategy), and
# `keep_heading` lets the last turn of a cycle take back the heading lost so far. The robot
# does not step, so every hand stays within arm's reach only for a while: `until_out_of_reach`
# ends the strategy (successfully, with a note) when the next cycle is out of reach, where a
# robot that steps would step. A turn of gamma about a far corner swings a hand at distance r
# from it by r gamma (0.04 m for the cupboard's far hand).
name: pivot
priority: 3
description: "Alternate rotations about the front bottom corners, object tipped onto one corner."
key_motion:
  probe: tilt_slide
  verdict: tilt
  # Table I: (x_dot_th, *, 0, 0, beta_dot_th, *) with x_dot_th, beta_dot_th > eps.
  # Over the probe's 0.1 s window, and over 0.2 s with the threshold the same noise budget
  # allows there (spo::tilt_slide, "Two windows"): a heavy object tips at a few mrad/s at first
  # (at 3-8 mrad/s for 0.2 s, 12-24 kg boxes of issue 12's sweep), and one whose tipping force
  # is just under the push cap keeps that pace. Over the long window x is "*": at such a pace
  # the hands' x lags the object's turn (x_dot_h stayed under 0.1 mm/s for 0.25 s while theta_h
  # rose at 4-8 mrad/s, sweep box 417), so ">0" held the verdict back 80 ms; the turn alone is
  # the key motion there, and a slide is tested first (push, priority 2).
  rate:
    - { v: [">0", "*", 0, 0, ">$betadot_th", "*"], epsilon: "$betadot_th" }
    - { v: ["*", "*", 0, 0, ">$betadot_th_long", "*"], epsilon: "$betadot_th_long", window_s: "$long_window_s" }
  # Sec. III-B 3: theta_h > theta_h,th.
  displacement: { v: ["*", "*", "*", "*", ">$theta_h_th", "*"] }
grasp: highest               # Sec. III-D 2 / Fig. 6: tilting needs less force high
motion:
  cycles: 7
  keep_heading: true
  until_out_of_reach: true
  # with a goal: cycles until the object is within 0.10 m of it (a cycle moves it 0.02-0.03 m),
  # and on while one more cycle is expected to end nearer (the distance left is more than half
  # of the last cycle's advance). 0.10 m is what a pivot to a goal is asked (issue 13). The
  # stop is at the nearest cycle; the tolerance matters only for an object that cannot come
  # nearer: the PC case drifts 0.08-0.09 m sideways as it pivots, and at 0.08 it cycled on past
  # its goal until the time ran out (measured).
  until_goal: { tolerance_m: 0.10, max_cycles: 40 }
  steps:
    # with a goal: first step back to the starting stance relative to where the object is
    # believed to be, so that the arms never run out of reach; none is needed before the first
    # cycle, and without a goal the step is left out. The walk runs as a part of its own: the
    # hands hold the object softly (the controller's default impedance) while the target force
    # ramps to zero before the first step, the estimator of eq. (29) off, and the rest of the
    # cycle is planned from where the hands say the object rests after it
    # (behaviors/src/leaves/cycle_hold.rs says why: held the strategy's way, eq. (29) followed
    # the walking body's pull to +34 N, eq. (28) leaned the robot 0.1 m back, and the cupboard
    # was tipped onto its back edge and stopped after four cycles). The stance walked to is the
    # probing stance moved towards the object by the hands' farthest forward swing in a cycle
    # (the tip: grasp height x 0.03 rad), so that a cycle's farthest reach is where the probes
    # had the hands.
    # The walk is left out while the stance is within 0.045 m and 0.05 rad of the feet (a cycle
    # moves the object 0.02-0.03 m, so the robot walks every second or third cycle), unless the
    # cycle is out of the arms' reach from where the feet stand: each walk costs ~4.9 s of
    # simulated time (the 2 s ramp of the held force, then the steps) against a 1.8 s cycle.
    # Measured (session 12, the five pivot objects to goals 0.6 m ahead): 22-28 footsteps and
    # 132-171 s of simulated time instead of 44-70 and 174-276 s, the same success and goal
    # errors (0.018-0.044 m); at 0.06 m and 0.06 rad (every fourth cycle on the 0.25 m wide
    # speaker cabinet) the robot fell in the first step of a walk after four cycles.
    # `lead_m`: each walk ends 0.045 m beyond the stance towards the object, so the feet start
    # at the near end of the band they may lag in and the cycles use all of it (0.09 m, three
    # or four cycles) before the next walk, instead of half of it. Measured (session 15, the
    # five pivot objects to goals 0.6 m ahead, with the 1.8 s cycle): 18-20 footsteps instead
    # of 26-28 and 90-123 s of simulated time instead of 112-142, every goal reached
    # (0.02-0.07 m); 0.02 and 0.03 m reached them too, with 20-22 footsteps.
    - walk: { to: stance, duration_s: 6.0, skip_within_m: 0.045, skip_within_rad: 0.05, lead_m: 0.045 }
    # tip forward onto the front edge
    - rotate: { about: front_bottom_edge, angle_rad: 0.03, duration_s: 0.2 }
    # left front corner: roll onto it (negative about +x lifts the right corner), turn, roll back
    - rotate: { about: left_front_corner, axis: [1, 0, 0], angle_rad: -0.03, duration_s: 0.2 }
    - rotate: { about: left_front_corner, axis: vertical, angle_rad: 0.08, duration_s: 0.3 }
    - rotate: { about: left_front_corner, axis: [1, 0, 0], angle_rad: 0.03, duration_s: 0.2 }
    # right front corner: the mirror image, turning back to the original heading
    - rotate: { about: right_front_corner, axis: [1, 0, 0], angle_rad: 0.03, duration_s: 0.2 }
    - rotate: { about: right_front_corner, axis: vertical, angle_rad: -0.08, duration_s: 0.3 }
    - rotate: { about: right_front_corner, axis: [1, 0, 0], angle_rad: -0.03, duration_s: 0.2 }
    # set it down on its base
    - rotate: { about: front_bottom_edge, angle_rad: -0.03, duration_s: 0.2 }
# Stiff hands for the forces of the roll onto one corner (see the top).
hands: { translation_stiffness_n_m: 6000.0 }
# The IK stands on the walk plan's feet: between stance walks the feet turn 2-5 degrees through
# three or four cycles, and on the measured feet each walk took that back in its first swing
# and six of seed 7's 30 random pivots missed their goals (README, Walking, "The feet on the
# estimate").
feet: plan
