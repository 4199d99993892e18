//! The probe's force request (robot_io signs) and the controller requests shared by the push
//! probes (`key_motion_spo`, `tilt_slide_spo`: same requests, same order).

use nalgebra::{Point3, Vector3};

use crate::control::controller::{Controller, RampProfile};
use crate::leaves::context::{MissionContext, ThresholdError};
use crate::robot_io::{Side, Wrench};

/// Whether a push on the object along `push_on_object_n` is a lift test (mainly upward), which
/// takes `MissionConfig::force_cap_n` (Sec. III-C) instead of the push cap.
pub fn is_lift_direction(push_on_object_n: &Vector3<f64>) -> bool {
    push_on_object_n.z > push_on_object_n.xy().norm()
}

/// The controller target `f_trg` (force ON THE HAND, robot_io) for a push `push_on_object_n` on
/// the object: `-push` scaled to at most `limit_n` (`f64::INFINITY`: unscaled). Errors on a zero
/// or non-finite push, or a limit that is not positive.
pub fn hand_target_force(push_on_object_n: &Vector3<f64>, limit_n: f64) -> Result<Wrench, String> {
    let n = push_on_object_n.norm();
    if !(n.is_finite() && n > 0.0) {
        return Err(format!(
            "push_n {:?} N must be a finite non-zero force",
            push_on_object_n.as_slice()
        ));
    }
    if limit_n.is_nan() || limit_n <= 0.0 {
        return Err(format!("force limit {limit_n} N must be positive"));
    }
    Ok(Wrench {
        force: -push_on_object_n / n * n.min(limit_n),
        torque: Vector3::zeros(),
    })
}

/// Height of the hands' mean grasp point above the object's bottom (the floor), m.
pub(crate) fn grasp_height_m(m: &MissionContext) -> f64 {
    let floor = m.object.pose() * Point3::new(0.0, 0.0, m.object.bottom_z_m());
    let p = &m.controller.state().hand_pose;
    0.5 * (p[0].translation.z + p[1].translation.z) - floor.z
}

/// The smaller of the two hands' force limits along `dir` (force on the hand), N.
pub(crate) fn both_hands_limit_n(
    m: &MissionContext,
    dir: Vector3<f64>,
    limit: fn(&MissionContext, Side, Vector3<f64>) -> Result<f64, ThresholdError>,
) -> Result<f64, String> {
    Ok(limit(m, Side::Left, dir)
        .map_err(|e| e.to_string())?
        .min(limit(m, Side::Right, dir).map_err(|e| e.to_string())?))
}

/// Takes any impedance offset into the hands' reference (no jump), restarts impedance from a
/// zero offset, and ramps both hands' target to `target` over `ramp_s` along `profile`.
pub(crate) fn restart_impedance(
    c: &mut Controller,
    target: Wrench,
    ramp_s: f64,
    profile: RampProfile,
) -> Result<(), String> {
    c.hold();
    for s in Side::BOTH {
        c.set_impedance(s, true).map_err(|e| e.to_string())?;
        c.set_target_force_along(s, target, ramp_s, profile)
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// After a verdict: holds the hands where they are commanded now (offset included), restarts
/// impedance from a zero offset there, and takes the push off along a minimum-jerk ramp of
/// `ramp_s`.
pub(crate) fn unload_after_verdict(c: &mut Controller, ramp_s: f64) -> Result<(), String> {
    restart_impedance(c, Wrench::default(), ramp_s, RampProfile::MinJerk)
}

/// As [`restart_impedance`] to a zero target, ignoring refusals (the leaf is being halted).
pub(crate) fn unload_on_halt(c: &mut Controller, ramp_s: f64) {
    c.hold();
    for s in Side::BOTH {
        let _ = c.set_impedance(s, true);
        let _ = c.set_target_force(s, Wrench::default(), ramp_s);
    }
}

/// Whether both hands' force ramps have finished.
pub(crate) fn both_settled(c: &Controller) -> bool {
    c.force_settled(Side::Left) && c.force_settled(Side::Right)
}
