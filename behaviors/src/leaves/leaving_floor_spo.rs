//! `leaving_floor_spo`: the Object Leaving Floor Detection (Sec. III-C, Fig. 10) as a leaf.
//!
//! With the object grasped and impedance on, the upward force the hands apply (the object's
//! pull on each hand, `f_trg,z < 0` in robot_io's sign) ramps quasi-statically from zero to
//! f_z,th, the eq. (25) limit for a downward pull capped by `MissionConfig::force_cap_n`.
//! Each tick feeds [`LeavingFloorDetector`] the commanded and measured upward forces.
//! * `lifted`: the reaction saturated; the target is set to the measured force (the hands carry
//!   the weight) and the leaf succeeds with the saturation force.
//! * `still`: the command reached f_z,th; the target ramps back to zero, then the leaf succeeds.
//!
//! The measured reaction is taken relative to the wrist reading at the start (the grasp's
//! preload), so the detector sees the reaction the commanded pull produces.
//!
//! # Tipping is an observation
//! The hands hold their orientation stiffly while they pull (`MissionConfig::
//! lift_probe_impedance`: a pull off the centre of mass tips the object instead of lifting it,
//! and a tipping object saturates the reaction below its weight). What tipping remains shows in
//! the hands and their torques. The object's turn is the hands' own turn plus the grip's
//! deflection under their torque (`MissionConfig::grip_rot_stiffness_nm_rad`, a property of the
//! hand): pitch, positive forward (the near side rose about the far bottom edge, so the centre
//! of mass lies *ahead* of the grasp pair; negative: behind), and roll, from the difference of
//! the hands' rises over their separation plus the grip's roll deflection (left side up: the
//! centre of mass lies to the *right*). At the verdict a turn past [`TIP_OBSERVATION_RAD`] is
//! reported on the `tip` port (`ahead`, `behind`, `left`, `right`, or `none`), in the record's
//! values (`tip_pitch_rad`, `tip_roll_rad`) and in a note. It does not change the verdict: the
//! verdict is whether the floor let go.
//!
//! Either way the verdict is the leaf's output; the tree branches on it. The leaf fails only
//! when it cannot run (no threshold, a refused request), and says why.

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, Out, PortIndex, PortSpec, PortType, Status, TickCtx, Value,
};
use nalgebra::Vector3;

use crate::control::controller::RampProfile;
use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::leaves::geometry::hand_pitch_rad;
use crate::leaves::record::VerdictRecord;
use crate::robot_io::{Side, Wrench};
use crate::spo::{FloorClearance, LeavingFloorDetector, LeavingFloorOutcome};

/// Ramp used to unload the hands after a `still` verdict, s (about a second keeps the CoM
/// target of eq. (28) from jumping, see `Controller::set_target_force`).
const UNLOAD_RAMP_S: f64 = 1.0;

/// Object turn past which the pull is reported as tipping the object, rad (1 mrad: five times
/// the 0.2 mrad seen on the 1 kg garbage box, which the pull lifts level; the encoders resolve
/// 1e-5 rad and --noise's 0.01 N·m of wrist torque noise is 2e-5 rad of grip deflection. A
/// property of the robot's sensing, not of any object). Measured on the objects of
/// `tests/objects/`: 9.1 mrad with the CoM 0.08 m ahead of the grasp, −1.6 mrad with it 0.08 m
/// behind, −3.9 mrad of roll with it 0.08 m to the left.
pub const TIP_OBSERVATION_RAD: f64 = 0.001;

/// Where the pull says the centre of mass lies relative to the grasp pair, from the object's
/// turn while pulled (`pitch_rad` forward, `roll_rad` left side up; see the module doc).
pub fn tip_observation(pitch_rad: f64, roll_rad: f64) -> &'static str {
    if pitch_rad.abs() >= TIP_OBSERVATION_RAD && pitch_rad.abs() >= roll_rad.abs() {
        if pitch_rad > 0.0 { "ahead" } else { "behind" }
    } else if roll_rad.abs() >= TIP_OBSERVATION_RAD {
        // The left side rose: the weight sits on the right.
        if roll_rad > 0.0 { "right" } else { "left" }
    } else {
        "none"
    }
}

/// The leaf.
pub struct LeavingFloorSpo {
    rate: In<f64>,
    verdict_out: Out<Rc<str>>,
    saturation_out: Out<f64>,
    tip_out: Out<Rc<str>>,
    run: Option<Run>,
}

struct Run {
    det: LeavingFloorDetector,
    start_s: f64,
    unloading: bool,
    /// Wrist z-forces at the start (the grasp's own preload), N; the probe works on changes.
    tare_n: [f64; 2],
    /// Mean hand pitch at the start, rad, and each hand's height, m (the tip observation).
    pitch0_rad: f64,
    z0_m: [f64; 2],
    /// The grip's turn at the start (`MissionContext::grip_turn_rad`), rad.
    grip0_rad: Vector3<f64>,
    /// The object's bottom corners from the grasp midpoint at the start.
    clearance: Option<FloorClearance>,
    /// The hands' y separation at the start, m (the object's roll from their rises).
    span_y_m: f64,
}

/// Mean measured hand pitch (as [`hand_pitch_rad`]), rad, and each hand's height, m.
fn hands_pitch_and_z(m: &MissionContext) -> (f64, [f64; 2], f64) {
    let p = &m.controller.state().hand_pose;
    let c = &m.config.hand_convention.hand_in_contact;
    let pitch = 0.5 * (hand_pitch_rad(&p[0], &c[0]) + hand_pitch_rad(&p[1], &c[1]));
    let span = (p[0].translation.vector - p[1].translation.vector).norm();
    (pitch, [p[0].translation.z, p[1].translation.z], span)
}

/// Rise of the object's lowest bottom corner since the probe start, m, from the hands
/// ([`FloorClearance`]): each grasp point of the object rose as its hand did less the grip's
/// stretch under the added pull `meas` (N per hand, `MissionConfig::grip_lin_stiffness_n_m`);
/// the object's pitch is the hands' plus the grip's deflection under their torque (as the tip
/// observation), its roll the grasp points' rise difference over their separation. Infinite for
/// an object without a known shape (no corners): the force test alone decides then.
fn lowest_rise_m(m: &MissionContext, run: &Run, meas: [f64; 2]) -> f64 {
    let Some(clearance) = &run.clearance else {
        return f64::INFINITY;
    };
    let (pitch, z, _) = hands_pitch_and_z(m);
    let k_lin = m.config.grip_lin_stiffness_n_m;
    let dz = [
        z[0] - run.z0_m[0] - meas[0] / k_lin,
        z[1] - run.z0_m[1] - meas[1] / k_lin,
    ];
    let obj_pitch = object_pitch_rad(m, run, pitch);
    let roll = (dz[0] - dz[1]) / run.span_y_m.max(1e-3);
    clearance.lowest_rise_m(0.5 * (dz[0] + dz[1]), obj_pitch, roll)
}

/// The object's forward turn since the probe start, rad: the hands' mean pitch `pitch_rad`
/// (as [`hands_pitch_and_z`]) turned on from the start plus the grip's deflection.
fn object_pitch_rad(m: &MissionContext, run: &Run, pitch_rad: f64) -> f64 {
    (pitch_rad - run.pitch0_rad) + (m.grip_turn_rad().y - run.grip0_rad.y)
}

impl LeavingFloorSpo {
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "leaving_floor_spo",
            doc: "Sec. III-C: ramps the upward hand force to f_z,th (eq. 25, capped); verdict lifted or still.",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input(
                    "rate_n_s",
                    PortType::Float,
                    "upward force ramp per hand, N/s (quasi-static)",
                )
                .with_default(Value::Float(6.0)),
                PortSpec::output("verdict", PortType::String, "lifted or still")
                    .with_default_key("lf_verdict"),
                PortSpec::output(
                    "saturation_n",
                    PortType::Float,
                    "measured force per hand (mean) at the verdict, N",
                )
                .with_default_key("saturation_n"),
                PortSpec::output(
                    "tip",
                    PortType::String,
                    "where the pull says the centre of mass lies from the grasp: ahead, behind, left, right or none",
                )
                .with_default_key("lf_tip"),
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(LeavingFloorSpo {
            rate: p.input("rate_n_s")?,
            verdict_out: p.output("verdict")?,
            saturation_out: p.output("saturation_n")?,
            tip_out: p.output("tip")?,
            run: None,
        }))
    }

    fn start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<(), String> {
        let rate = ctx.read(&self.rate).map_err(|e| e.to_string())?;
        if !(rate.is_finite() && rate > 0.0) {
            return Err(format!("rate_n_s {rate} must be positive"));
        }
        let now = ctx.now_s();
        let m = ctx.user();
        // The object pulls each hand down: r = -z (robot_io sign).
        let down = Vector3::new(0.0, 0.0, -1.0);
        let f_th = m
            .hand_force_limit_n(Side::Left, down)
            .map_err(|e| e.to_string())?
            .min(
                m.hand_force_limit_n(Side::Right, down)
                    .map_err(|e| e.to_string())?,
            );
        let det = LeavingFloorDetector::new(&m.strategies, m.config.leaving_floor, f_th)
            .map_err(|e| e.to_string())?;
        // Forces are the mean over the last tick (`leaves::force_mean`): a single wrist reading
        // carries the sensor's whole noise.
        let w = m.hand_force_mean.mean();
        let tare_n = [w[0].z, w[1].z];
        let (pitch0_rad, z0_m, _) = hands_pitch_and_z(m);
        let grip0_rad = m.grip_turn_rad();
        let hands = &m.controller.state().hand_pose;
        let (hl, hr) = (hands[0].translation.vector, hands[1].translation.vector);
        let pose = *m.object.pose();
        let corners: Vec<_> = m.object.contact_hull_m().iter().map(|c| pose * c).collect();
        let clearance = FloorClearance::new(&corners, &(0.5 * (hl + hr)).into());
        let span_y_m = (hl.y - hr.y).abs();
        // No jump when impedance restarts from a zero offset (see tilt_slide_spo).
        m.controller.hold();
        for s in Side::BOTH {
            let c = &mut m.controller;
            // Compliant while probing, so that the hands follow the object up (eq. 16).
            c.set_impedance_gains(s, m.config.lift_probe_impedance)
                .map_err(|e| e.to_string())?;
            // The target is the pull only, no preload: a preload in f_trg moves the CoM through
            // eq. (28) for a force the object does not exert (measured: 0.14 m of waist sway
            // on the cupboard when the grasp's transient was taken into the target).
            let target = Wrench {
                force: down * f_th,
                torque: Vector3::zeros(),
            };
            // At a constant rate (issue 12): along a minimum-jerk ramp the command's slope fell
            // to zero near f_z,th, so a lift there (0.8-0.95 f_z,th) made the reaction part
            // from the command only slowly, and its verdict came 0.2-0.37 s after the floor let
            // go; at a constant rate the gap, and the hands' rise, grow at the ramp rate.
            c.set_target_force_along(s, target, f_th / rate, RampProfile::Linear)
                .map_err(|e| e.to_string())?;
        }
        m.record.note(
            now,
            format!("leaving_floor_spo: ramp to f_z,th = {f_th:.2} N per hand at {rate} N/s"),
        );
        self.run = Some(Run {
            det,
            start_s: now,
            unloading: false,
            tare_n,
            pitch0_rad,
            z0_m,
            grip0_rad,
            clearance,
            span_y_m,
        });
        Ok(())
    }

    fn step(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<Status, String> {
        let now = ctx.now_s();
        let Some(run) = &mut self.run else {
            return Err("not started".into());
        };
        let m = ctx.user();
        if run.unloading {
            let c = &m.controller;
            return Ok(
                if c.force_settled(Side::Left) && c.force_settled(Side::Right) {
                    Status::Success
                } else {
                    Status::Running
                },
            );
        }
        let st = m.controller.state();
        let tare = run.tare_n;
        let cmd = [-st.target_wrench[0].force.z, -st.target_wrench[1].force.z];
        let f = m.hand_force_mean.mean();
        let meas = [tare[0] - f[0].z, tare[1] - f[1].z];
        let rise = lowest_rise_m(m, run, meas);
        let Some(v) = run
            .det
            .update(now, cmd, meas, rise)
            .map_err(|e| e.to_string())?
            .cloned()
        else {
            return Ok(Status::Running);
        };
        let sat = 0.5 * (v.measured_n[0] + v.measured_n[1]);
        let (pitch, z, span) = hands_pitch_and_z(m);
        // The object turns with the hand plus the grip's deflection under the hands' torque.
        let tip_pitch_rad = object_pitch_rad(m, run, pitch);
        let roll_dz_m = (z[0] - run.z0_m[0]) - (z[1] - run.z0_m[1]);
        let roll_rad = roll_dz_m / span.max(1e-3) + (m.grip_turn_rad().x - run.grip0_rad.x);
        let tip = tip_observation(tip_pitch_rad, roll_rad);
        if tip != "none" {
            m.record.note(
                now,
                format!(
                    "leaving_floor_spo: the pull tipped the object ({:.1} mrad forward, {:.1} mrad \
                     left side up): its centre of mass lies {tip} of the grasp",
                    tip_pitch_rad * 1e3,
                    roll_rad * 1e3
                ),
            );
        }
        m.record.verdicts.push(VerdictRecord {
            probe: "leaving_floor".into(),
            verdict: v.verdict.clone(),
            start_s: run.start_s,
            time_s: v.time_s,
            values: vec![
                ("f_z_th_n".into(), run.det.f_z_th_n()),
                ("saturation_left_n".into(), v.measured_n[0]),
                ("saturation_right_n".into(), v.measured_n[1]),
                ("command_left_n".into(), v.command_n[0]),
                ("command_right_n".into(), v.command_n[1]),
                ("tip_pitch_rad".into(), tip_pitch_rad),
                ("tip_roll_dz_m".into(), roll_dz_m),
                ("tip_roll_rad".into(), roll_rad),
                ("lowest_rise_m".into(), v.lowest_rise_m),
            ],
        });
        let verdict: Rc<str> = Rc::from(v.verdict.as_str());
        match v.outcome {
            LeavingFloorOutcome::Lifted => {
                // Hold what each hand carries now: the weight share at saturation.
                for s in Side::BOTH {
                    let w = Wrench {
                        force: Vector3::new(0.0, 0.0, -v.measured_n[s.index()]),
                        torque: Vector3::zeros(),
                    };
                    m.controller
                        .set_target_force(s, w, 0.0)
                        .map_err(|e| e.to_string())?;
                }
            }
            LeavingFloorOutcome::Still => {
                for s in Side::BOTH {
                    m.controller
                        .set_target_force(s, Wrench::default(), UNLOAD_RAMP_S)
                        .map_err(|e| e.to_string())?;
                }
                run.unloading = true;
            }
        }
        ctx.write(&self.verdict_out, verdict)
            .map_err(|e| e.to_string())?;
        ctx.write(&self.saturation_out, sat)
            .map_err(|e| e.to_string())?;
        ctx.write(&self.tip_out, Rc::from(tip))
            .map_err(|e| e.to_string())?;
        Ok(if self.run.as_ref().is_some_and(|r| r.unloading) {
            Status::Running
        } else {
            Status::Success
        })
    }
}

impl Leaf<MissionContext> for LeavingFloorSpo {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        self.run = None;
        if let Err(e) = self.start(ctx) {
            return fail(ctx, "leaving_floor_spo", e);
        }
        match self.step(ctx) {
            Ok(s) => s,
            Err(e) => fail(ctx, "leaving_floor_spo", e),
        }
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        match self.step(ctx) {
            Ok(s) => s,
            Err(e) => fail(ctx, "leaving_floor_spo", e),
        }
    }

    fn on_halted(&mut self, ctx: &mut TickCtx<'_, MissionContext>) {
        self.run = None;
        for s in Side::BOTH {
            let _ = ctx
                .user()
                .controller
                .set_target_force(s, Wrench::default(), UNLOAD_RAMP_S);
        }
    }
}
