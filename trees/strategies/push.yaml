# Pushing (paper Sec. III-B, Table I): preferred to pivoting for a heavy object (Sec. III-D 1).
# Proved by the Object Tilt / Slide Detection when the object slides.
name: push
priority: 2
description: "Slide the object forward on the floor, in cycles with a pause to step."
key_motion:
  probe: tilt_slide
  verdict: slide
  # Table I: (x_dot_th, *, 0, 0, 0, *) with x_dot_th > eps. The probe observes x and beta only
  # (eq. 16); the beta residual must stay below beta_dot_th (eq. 9). Taken at floor level
  # (x_dot_h - h beta_dot_h): a tilt about a bottom edge does not move the object there, so the
  # slide line needs only the margin xdot_mrg, not the h beta_dot_th a tilt adds at the grasp
  # (xdot_th); a slow slide (heavy, on casters) is seen as soon as it moves xdot_mrg.
  # Also over the long window with its thresholds (spo::tilt_slide, "Two windows"): a heavy
  # slide on casters accelerates so slowly that it reaches xdot_mrg 0.2-0.25 s after it moves.
  rate:
    - { v: [">$xdot_mrg", "*", 0, 0, 0, "*"], epsilon: "$betadot_th", at: floor }
    - { v: [">$xdot_mrg_long", "*", 0, 0, 0, "*"], epsilon: "$betadot_th_long", at: floor, window_s: "$long_window_s" }
  # Sec. III-B 3: x_h > x_h,th while theta_h < theta_h,th.
  displacement: { v: [">$x_h_th", "*", "*", "*", "<$theta_h_th", "*"] }
grasp: lowest                # Sec. III-D 2 / Fig. 6: pushing is more stable low
motion:
  cycles: 3                  # 3 x 0.06 m = 0.18 m (issue 4 asks >= 0.15 m)
  # With a goal: the first cycle pushes 0.06 m at arm's reach, then walks behind the object
  # pushing it the rest of the way (the hands move with the body, the force held by eq. (29)).
  until_goal: { tolerance_m: 0.05, max_cycles: 3 }
  # Before the first cycle the target force ramps to 0.8 of what each hand pushed with when the
  # probe saw the object slide (behaviors/src/leaves/probe_preload.rs says why): from zero,
  # eq. (29) catches up with a 1 s time constant, and meanwhile the hands' 400 N/m give only
  # 2 x 400 x 0.03 = 24 N before the motion-error detector's 0.03 m, so boxes with 53-58 N of
  # friction stopped in their first cycle (session 17: three of seed 7's 34 random pushes).
  # The hands stay soft, so a person holding the object back is still a motion error
  # (Fig. 16 (13)-(14)).
  preload: 0.8
  steps:
    - translate: { by_m: [0.06, 0, 0], duration_s: 3.0 }
    - hold: { duration_s: 1.0 }
    - walk: { to: goal, duration_s: 30.0 }
# The IK stands on the measured feet while pushing (as lift.yaml; README, Walking).
feet: estimate
