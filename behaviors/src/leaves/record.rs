//! [`MissionRecord`]: what a mission leaves behind for plots, latency and the run summary.
//!
//! Fig. 10 needs the hands' z-force against time, Fig. 11 x_h and θ_h with their thresholds,
//! Fig. 15 the measured against the target hand force. The context samples the controller state
//! every control period (decimated to [`MissionRecord::SAMPLE_PERIOD_S`]); the probe leaves add
//! their thresholds and verdicts; every leaf adds a note when it fails, saying why.

use crate::control::controller::ControllerState;
use crate::leaves::geometry::hand_pitch_rad;
use crate::strategy::HandConvention;

/// One decimated sample of the controller state. World frame, robot_io signs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SignalSample {
    /// Sim time, s.
    pub time_s: f64,
    /// Measured hand forces, `[left, right]`, N.
    pub hand_force_n: [[f64; 3]; 2],
    /// Target hand forces `f_trg`, `[left, right]`, N.
    pub target_force_n: [[f64; 3]; 2],
    /// Mean x of the two grasp frames, m.
    pub hands_x_m: f64,
    /// The object's pitch as the hands see it, rad: the mean pitch of the two grasp frames about
    /// world y (from the hands' yaw-free pitch, see [`hand_pitch_rad`]) plus the grip's turn
    /// under the measured torque (`MissionContext::grip_turn_rad`), the tilt/slide probe's θ_h.
    pub hands_pitch_rad: f64,
    /// Balance and walking signals (the walking figures).
    pub balance: BalanceSample,
}

/// The controller's balance signals at one sample, world frame, m (the walking figures).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BalanceSample {
    /// Whether a walk was under way.
    pub walking: bool,
    /// The gait's ZMP reference (the support centre when standing).
    pub zmp_ref_m: [f64; 2],
    /// The ZMP measured by the sole sensors, when the feet carry load.
    pub zmp_m: Option<[f64; 2]>,
    /// The CoM estimated from the measured configuration.
    pub com_m: [f64; 2],
    /// The feet's planned soles: x, y (m) and yaw (rad), `[left, right]`.
    pub feet: [[f64; 3]; 2],
    /// Which feet supported the robot, `[left, right]`.
    pub support: [bool; 2],
}

/// A verdict of an SPO leaf.
#[derive(Clone, Debug, PartialEq)]
pub struct VerdictRecord {
    /// Probe name (`leaving_floor`, `tilt_slide`).
    pub probe: String,
    /// Label (`lifted`, `slide`, `tilt`, `still`).
    pub verdict: String,
    /// Sim time of the probe start, s.
    pub start_s: f64,
    /// Sim time of the verdict, s.
    pub time_s: f64,
    /// Probe-specific values, name -> value (SI units in the names).
    pub values: Vec<(String, f64)>,
}

/// Everything recorded during a mission.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MissionRecord {
    /// Decimated controller signals.
    pub samples: Vec<SignalSample>,
    /// SPO verdicts, in order.
    pub verdicts: Vec<VerdictRecord>,
    /// Free-text notes `(sim time s, text)`: failures and their reasons, strategy starts.
    pub notes: Vec<(f64, String)>,
}

impl MissionRecord {
    /// Spacing of recorded samples, s (the 10 ms tree tick: enough for the paper's figures,
    /// whose signals change over tenths of a second).
    pub const SAMPLE_PERIOD_S: f64 = 0.01;

    /// Records `state` if a sample period has passed since the last sample; `grip_pitch_rad` is
    /// the grip's turn about world y, rad.
    pub fn sample(
        &mut self,
        state: &ControllerState,
        convention: &HandConvention,
        grip_pitch_rad: f64,
    ) {
        if let Some(last) = self.samples.last()
            && state.time_s < last.time_s + Self::SAMPLE_PERIOD_S - 1e-9
        {
            return;
        }
        let f = |w: &crate::robot_io::Wrench| [w.force.x, w.force.y, w.force.z];
        let p = &state.hand_pose;
        self.samples.push(SignalSample {
            time_s: state.time_s,
            hand_force_n: [f(&state.hand_wrench[0]), f(&state.hand_wrench[1])],
            target_force_n: [f(&state.target_wrench[0]), f(&state.target_wrench[1])],
            hands_x_m: 0.5 * (p[0].translation.x + p[1].translation.x),
            hands_pitch_rad: 0.5
                * (hand_pitch_rad(&p[0], &convention.hand_in_contact[0])
                    + hand_pitch_rad(&p[1], &convention.hand_in_contact[1]))
                + grip_pitch_rad,
            balance: BalanceSample {
                walking: state.walking,
                zmp_ref_m: [state.zmp_ref_m.x, state.zmp_ref_m.y],
                zmp_m: state.zmp_m.map(|z| [z.x, z.y]),
                com_m: [state.com_m.x, state.com_m.y],
                feet: state.feet_target.map(|f| {
                    let r = f.rotation.to_rotation_matrix();
                    [f.translation.x, f.translation.y, r[(1, 0)].atan2(r[(0, 0)])]
                }),
                support: state.support,
            },
        });
    }

    /// Adds a note at `time_s`.
    pub fn note(&mut self, time_s: f64, text: impl Into<String>) {
        self.notes.push((time_s, text.into()));
    }
}
