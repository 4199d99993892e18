# A strategy with a key motion of its own (docs/tree-authoring.md, "A new probe in YAML"):
# proved by a new probe, `forward_slide`, which pushes forward and reports `slid` when the
# object moves forward faster than ẋ_th, or 1 cm, without tipping; executed as one 5 cm stroke.
# Used by trees/examples/key_motion_shove.yaml (run it with --strategies on this folder).
name: shove
priority: 20
description: "Slide the object 5 cm forward in one stroke (key-motion example)."
key_motion:
  probe: forward_slide          # a new probe name: key_motion_spo runs it
  verdict: slid                 # the label the probe reports when a pattern matches
  # Moving forward faster than xdot_th (= h betadot_th + xdot_mrg), not tipping faster than
  # betadot_th; the probe observes x and beta only (eq. 16), the rest are skipped (eq. 9).
  rate: { v: [">$xdot_th", "*", "*", "*", "<$betadot_th", "*"] }
  # ... or 1 cm forward with less tilt than theta_h_th (eq. 20).
  displacement: { v: [">0.01", "*", "*", "*", "<$theta_h_th", "*"] }
grasp: lowest                   # pushing is more stable low (Fig. 6)
motion:
  cycles: 1
  steps:
    - translate: { by_m: [0.05, 0, 0], duration_s: 2.5 }
    - hold: { duration_s: 0.5 }
