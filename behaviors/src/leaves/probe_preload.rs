//! A strategy's `preload` (`motion: {preload: F}`): before the first cycle, the hands' target
//! force ramps to `F` times what each hand pushed with when the key motion's probe gave its
//! verdict, so that the motion starts with the force it needs already planned.
//!
//! Why: the target force of eq. (29) starts at zero and follows the measured force with a 1 s
//! time constant, so at a cycle's start the hands' own impedance must supply the force the
//! object needs, and it does so only by lagging behind the plan. For a push, the object needs
//! its friction, up to the tilt/slide probe's cap of 2 x 30 N; at the controller's default
//! 400 N/m two hands give 2 x 400 N/m x 0.03 m = 24 N at the motion-error detector's 0.03 m,
//! and three random boxes of 53-58 N of friction stopped at their first cycle (sweep seed 7,
//! boxes 56, 71, 76). Stiffer hands would also push through a person holding the object back,
//! which the detector must see (Fig. 16 (13)-(14)). The probe measured the force the object
//! slid at; starting from a fraction of it (push.yaml: 0.8) leaves the rest, and whatever the
//! object needs beyond it, to the impedance and eq. (29), as before.
//!
//! The force is the tilt/slide probe's `force_per_hand_n` (its verdict record: the mean over
//! both hands of the measured force along −x at the verdict), limited by eq. (25) along the
//! operational direction. The ramp follows `Controller::set_target_force`: it starts the
//! controller's `force_ramp_lead_s` after the request, so that preview control sees eq. (28)'s
//! CoM shift coming, and lasts [`PRELOAD_RAMP_S`].

use nalgebra::Vector3;

use crate::leaves::context::MissionContext;
use crate::robot_io::{Side, Wrench};
use crate::strategy::Strategy;

/// Duration of the preload ramp, s. A minimum-jerk shift D over T accelerates the CoM by at
/// most 5.77 D / T² (`Controller::set_target_force`): 2 x 24 N at 0.66 m (the push grasp) over
/// the robot's 569 N moves the CoM 56 mm, 0.32 m/s² over 1 s, a 25 mm ZMP excursion.
pub const PRELOAD_RAMP_S: f64 = 1.0;

/// The force per hand the key motion's probe measured at its last verdict for this strategy,
/// N, if it recorded one.
pub fn probe_force_per_hand_n(m: &MissionContext, strat: &Strategy) -> Option<f64> {
    let key = strat.key_motion.as_ref()?;
    let record = m
        .record
        .verdicts
        .iter()
        .rev()
        .find(|v| v.probe == key.probe && v.verdict == key.verdict)?;
    record
        .values
        .iter()
        .find(|(name, _)| name == "force_per_hand_n")
        .map(|(_, v)| *v)
        .filter(|v| v.is_finite() && *v > 0.0)
}

/// How long the motion must wait for the preload, s (the ramp's lead and duration), or 0.0
/// without one (no `preload`, or no force measured by the probe).
pub fn preload_wait_s(m: &MissionContext, strat: &Strategy) -> f64 {
    match (strat.motion.preload, probe_force_per_hand_n(m, strat)) {
        (Some(_), Some(_)) => m.controller.config().force_ramp_lead_s + PRELOAD_RAMP_S,
        _ => 0.0,
    }
}

/// Requests the preload along `direction` (the operational direction, world: the object's
/// force on the hand) on both hands; returns the force per hand asked for, N (0.0 without a
/// preload).
pub fn request_preload(
    m: &mut MissionContext,
    strat: &Strategy,
    direction: &Vector3<f64>,
) -> Result<f64, String> {
    let (Some(fraction), Some(measured)) = (strat.motion.preload, probe_force_per_hand_n(m, strat))
    else {
        return Ok(0.0);
    };
    let n = direction.norm();
    if !(n.is_finite() && n > 0.0) {
        return Err(format!("preload: operational direction {direction:?}"));
    }
    let r = direction / n;
    let mut per_hand = fraction * measured;
    for s in Side::BOTH {
        let limit = m
            .controller
            .hand_force_limit_n(s, &r)
            .map_err(|e| e.to_string())?;
        per_hand = per_hand.min(limit);
    }
    for s in Side::BOTH {
        m.controller
            .set_target_force(
                s,
                Wrench {
                    force: r * per_hand,
                    torque: Vector3::zeros(),
                },
                PRELOAD_RAMP_S,
            )
            .map_err(|e| e.to_string())?;
    }
    Ok(per_hand)
}

/// The strategy-start note's words for a preload of `per_hand_n` N per hand (none for 0).
pub fn preload_note(per_hand_n: f64) -> String {
    if per_hand_n > 0.0 {
        format!(", target force preloaded to {per_hand_n:.1} N per hand first")
    } else {
        String::new()
    }
}
