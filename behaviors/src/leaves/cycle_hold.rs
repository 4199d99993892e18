//! How the hands hold the object over each part of a strategy's cycle (`execute_strategy`).
//!
//! * **The strategy's hold** (its motion): the strategy's impedance gains (`hands:` in its
//!   YAML), the target-force estimator of eq. (29) along the operational direction, and the
//!   grip compensation if the strategy asks for it.
//! * **The stance walk's hold** (`walk: {to: stance}`, [`Part::StanceWalk`]): the object rests
//!   on its base and needs no force, so the hands hold it at the controller's default, soft,
//!   impedance, the estimator is off and the target force is ramped to zero.
//!
//! Why the stance walk must not hold the strategy's way (measured on the cupboard, pivoted to a
//! goal 0.6 m ahead, before this hold existed): during each ~3 s walk eq. (29) kept following
//! the force the walking body put on the stiff (6000 N/m) hands, the target grew from about
//! 0 to +34 N along x per hand, eq. (28) moved the CoM ~0.1 m back to balance that pull (60 N at
//! 1 m over the robot's 569 N), and the hands, holding in the whole-body IK's frame while the
//! feet landed 5-26 mm short of their plan, pulled the cupboard 1.1° onto its back edge. The
//! next cycle, planned before the walk, tipped from there, and after four cycles the motion
//! error stopped it (0.028 m, 0.052 rad off its motion), 0.11 m short of 0.6 m.
//!
//! [`Part::StanceWalk`]: crate::leaves::strategy_cycle::Part::StanceWalk

use nalgebra::Vector3;

use crate::control::controller::{ControlError, Controller};
use crate::control::impedance::ImpedanceParams;
use crate::robot_io::{Side, Wrench};
use crate::strategy::HandsSpec;

/// Duration of the ramp of the target force to zero at the start of a stance walk, s. It
/// starts `force_ramp_lead_s` (1.0 s) after the request, and the walk waits for its end. The
/// pivot cycle ends holding about 15 N per hand, 1 m up: eq. (28) moves the CoM by
/// 2 x 15 N x 1 m / 569 N = 53 mm as it goes to zero, and a minimum-jerk shift D over T
/// accelerates the CoM by at most 5.77 D / T^2 (`Controller::set_target_force`): over 1 s,
/// 0.3 m/s^2, a 25 mm ZMP excursion, in double support. Ramped over the first 0.6 s of the
/// walk instead, the ZMP ran past the stance foot's toe in the first swing (measured: 475 mm
/// with the toe at 456 mm), the stance foot turned 0.05 rad and the object was dragged 17 mm.
pub const STANCE_WALK_FORCE_RAMP_S: f64 = 1.0;

/// The strategy's hold: what [`StrategyHold::apply`] restores after a stance walk.
#[derive(Clone, Copy, Debug)]
pub struct StrategyHold {
    /// Impedance gains of both hands.
    pub gains: ImpedanceParams,
    /// The estimator's operational direction, `None`: the estimator is off.
    pub estimator: Option<Vector3<f64>>,
    /// The grip compensation's stiffness, N·m/rad, if on.
    pub grip_compensation: Option<f64>,
}

impl StrategyHold {
    /// The hold a strategy's `hands:` asks for: its stiffnesses on top of the controller's
    /// `defaults` (each axis critically damped against its mass, ζ = 1: D = 2 √(K M)), the
    /// estimator along `estimator` and the grip compensation at `grip_compensation`.
    pub fn of(
        hands: &HandsSpec,
        defaults: ImpedanceParams,
        estimator: Option<Vector3<f64>>,
        grip_compensation: Option<f64>,
    ) -> StrategyHold {
        let mut gains = defaults;
        let set = |axes: &mut [crate::control::impedance::AxisImpedance], k: Option<f64>| {
            if let Some(k) = k {
                for a in axes {
                    a.stiffness = k;
                    a.damping = 2.0 * (k * a.mass).sqrt();
                }
            }
        };
        set(&mut gains.axes[..3], hands.translation_stiffness_n_m);
        set(&mut gains.axes[3..], hands.rotation_stiffness_nm_rad);
        StrategyHold {
            gains,
            estimator,
            grip_compensation,
        }
    }

    /// Holds both hands the strategy's way. The impedance restarts from a zero offset, so the
    /// hands' next references must start at their commands.
    pub fn apply(&self, c: &mut Controller) -> Result<(), ControlError> {
        for s in Side::BOTH {
            c.set_impedance_gains(s, self.gains)?;
            c.set_estimator(s, self.estimator)?;
            c.set_grip_compensation(s, self.grip_compensation);
        }
        Ok(())
    }
}

/// Holds both hands for a stance walk (module doc). The impedance restarts from a zero offset,
/// so the hands' next references must start at their commands.
pub fn apply_stance_walk_hold(c: &mut Controller) -> Result<(), ControlError> {
    let gains = c.config().impedance;
    for s in Side::BOTH {
        c.set_estimator(s, None)?;
        c.set_grip_compensation(s, None);
        c.set_impedance_gains(s, gains)?;
        c.set_target_force(s, Wrench::default(), STANCE_WALK_FORCE_RAMP_S)?;
    }
    Ok(())
}
