//! `key_motion_spo`: the generic key-motion SPO (eqs. 6-9) as a leaf, for ANY probe named in
//! the strategies' YAML (`key_motion.probe`). A probe for a new strategy is then YAML only: a
//! strategy file naming the probe, and a tree that runs this leaf with that probe name.
//!
//! # What it does
//! With the object grasped, impedance is restarted from a zero offset with the probes'
//! compliant gains (`MissionConfig::push_probe_impedance`, or `lift_probe_impedance` for a lift
//! test) and each hand applies the force `push_n` on the object (world frame), ramped
//! quasi-statically at `rate_n_s`. Each tick the hands' mean grasp pose, relative to its pose
//! at the probe start, gives the measured object motion ([`HandMotionEstimate`]); the
//! [`KeyMotionMatcher`](crate::spo::KeyMotionMatcher) for the probe gives the first strategy,
//! in priority order, whose key motion it matches (eq. 9). Without a match after the force has
//! stayed at its limit for `hold_s`, or once the hands have travelled `max_travel_m`, the
//! verdict is `still`. On a verdict the hands are held where they are, impedance restarts on
//! that reference, the force ramps off, and the leaf succeeds once it has. It fails only when
//! it cannot run (unknown probe, unbound `$parameter`, refused request), saying why.
//!
//! # Force (robot_io signs)
//! `push_n` is the force each hand applies ON THE OBJECT. The controller's target `f_trg` is
//! the force the object exerts on the hand (robot_io), so the target is `-push_n`, scaled down
//! to the eq. (25) limit for that direction (the object pushing the hand along `-push_n`)
//! capped by `MissionConfig::push_cap_n`, or by `MissionConfig::force_cap_n` (Sec. III-C's
//! 20 N) when the push is mainly upward (a lift test). See [`hand_target_force`].
//!
//! # Measured motion and what is observable
//! The 6-vector `(x, y, z, α, β, γ)` of eq. (3): the mean translation of the two grasp frames
//! (m) and the mean of their rotation increments `R(t) R(0)⁻¹` as fixed-axis roll, pitch, yaw
//! (rad; positive β tips the object forward, the sign of eq. 16), plus least-squares rates over
//! `window_s` ([`SlopeWindow`](crate::spo::SlopeWindow)). With impedance on and no slip the
//! hands follow the object (eq. 16: `ẋ_h ≈ ẋ`, `θ̇_h ≈ β̇`):
//! * α, β, γ: a rigid grasp turns with the object, so the hands' rotation increment is the
//!   object's (exact under the no-slip assumption);
//! * x, y, z: the hands move with the grasp point, which equals the object's translation only
//!   without rotation; a rotation adds its lever arm (eq. 18: `x_h = h θ_h` for a tilt, and the
//!   grasp point rises by `l θ_h`, `l` its distance behind the edge).
//!
//! The `observe` port lists the components the probe compares (the others are `None`, skipped
//! by eq. 9). Its default `[x, beta]` is exactly eq. (16), what the `tilt_slide` probe's
//! strategies are written for (push.yaml: "the probe observes x and beta only"); a new probe
//! adds what it needs, e.g. `[x, gamma]` for a yaw pattern.
//!
//! # Parameters bound for `$name` entries
//! From the robot model and operator settings, never the object's physics: `x_h_th`, `theta_h_th` (eq. 20 at the measured grasp height), `betadot_th` and
//! `xdot_mrg`, `xdot_th = h β̇_th + ẋ_mrg` (`MissionConfig::tilt_slide`, see `spo::tilt_slide`),
//! `grasp_height` (h, m, for `at: floor` patterns), and `f_push_n`, the force per hand the probe
//! ramps to.

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, Out, PortIndex, PortSpec, PortType, Status, TickCtx, Value,
};
use nalgebra::Vector3;

use crate::control::controller::RampProfile;
use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::leaves::record::VerdictRecord;
use crate::robot_io::Side;
use crate::strategy::key_motion::COMPONENT_NAMES;

pub mod hand_motion;
pub mod probe;
pub mod push;

pub use hand_motion::{
    HandMotionEstimate, ObjectMotion, Observed, hands_displacement, parse_observed,
};
pub use probe::{KeyMotionProbe, KeyMotionVerdict, probe_params};
pub(crate) use push::{
    both_hands_limit_n, both_settled, grasp_height_m, restart_impedance, unload_after_verdict,
    unload_on_halt,
};
pub use push::{hand_target_force, is_lift_direction};

/// Detector name in errors.
const DETECTOR: &str = "key_motion";

/// Ramp used to take the force off after the verdict, s (as tilt_slide_spo: about a second keeps
/// the eq. (28) CoM target from jumping, see `Controller::set_target_force`).
const UNLOAD_RAMP_S: f64 = 1.0;

/// The leaf.
pub struct KeyMotionSpo {
    probe: In<Rc<str>>,
    push: In<[f64; 3]>,
    rate: In<f64>,
    hold: In<f64>,
    max_travel: In<f64>,
    window: In<f64>,
    observe: In<Rc<[Value]>>,
    verdict_out: Out<Rc<str>>,
    strategy_out: Out<Rc<str>>,
    motion_out: Out<Rc<[Value]>>,
    run: Option<Run>,
}

struct Run {
    probe_name: String,
    det: KeyMotionProbe,
    start_s: f64,
    limit_reached_s: Option<f64>,
    unloading: bool,
    values: Vec<(String, f64)>,
}

impl KeyMotionSpo {
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "key_motion_spo",
            doc: "Eqs. 6-9: pushes the grasped object with impedance on and matches the hands' motion against the key motions of the strategies naming `probe`; verdict from the YAML, or still.",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input(
                    "probe",
                    PortType::String,
                    "probe name, as in the strategies' key_motion.probe (e.g. tilt_slide)",
                ),
                PortSpec::input(
                    "push_n",
                    PortType::Vec3,
                    "force each hand applies ON THE OBJECT, world frame, N; scaled down to the eq. (25) limit, capped",
                )
                .with_default(Value::Vec3([30.0, 0.0, 0.0])),
                PortSpec::input(
                    "rate_n_s",
                    PortType::Float,
                    "force ramp per hand, N/s (quasi-static)",
                )
                .with_default(Value::Float(4.0)),
                PortSpec::input(
                    "hold_s",
                    PortType::Float,
                    "time at the force limit without a verdict before `still`, s",
                )
                .with_default(Value::Float(1.0)),
                PortSpec::input(
                    "max_travel_m",
                    PortType::Float,
                    "hand travel without a verdict before `still`, m",
                )
                .with_default(Value::Float(0.08)),
                PortSpec::input(
                    "window_s",
                    PortType::Float,
                    "least-squares rate window, s (bounds the latency, spo::slope_window)",
                )
                .with_default(Value::Float(0.1)),
                PortSpec::input(
                    "observe",
                    PortType::List,
                    "components compared: x y z alpha beta gamma (default eq. 16's x, beta)",
                )
                .with_default(Value::List(Rc::from(vec![
                    Value::Str(Rc::from("x")),
                    Value::Str(Rc::from("beta")),
                ]))),
                PortSpec::output("verdict", PortType::String, "label from the YAML, or still")
                    .with_default_key("km_verdict"),
                PortSpec::output(
                    "strategy",
                    PortType::String,
                    "the strategy matched; empty when still",
                )
                .with_default_key("strategy"),
                PortSpec::output(
                    "motion",
                    PortType::List,
                    "displacement at the verdict: x, y, z (m), roll, pitch, yaw (rad)",
                )
                .with_default_key("km_motion"),
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(KeyMotionSpo {
            probe: p.input("probe")?,
            push: p.input("push_n")?,
            rate: p.input("rate_n_s")?,
            hold: p.input("hold_s")?,
            max_travel: p.input("max_travel_m")?,
            window: p.input("window_s")?,
            observe: p.input("observe")?,
            verdict_out: p.output("verdict")?,
            strategy_out: p.output("strategy")?,
            motion_out: p.output("motion")?,
            run: None,
        }))
    }

    fn start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<(), String> {
        let e = |e: haul_engine::PortError| e.to_string();
        let probe = ctx.read(&self.probe).map_err(e)?.to_string();
        let push = Vector3::from(ctx.read(&self.push).map_err(e)?);
        let rate = ctx.read(&self.rate).map_err(e)?;
        let window_s = ctx.read(&self.window).map_err(e)?;
        let observed = parse_observed(&ctx.read(&self.observe).map_err(e)?)?;
        if !(rate.is_finite() && rate > 0.0) {
            return Err(format!("rate_n_s {rate} must be positive"));
        }
        let now = ctx.now_s();
        let m = ctx.user();
        let h = grasp_height_m(m);
        let th = m.tilt_slide_thresholds(h).map_err(|e| e.to_string())?;
        // Checks the push before any limit is asked for its direction.
        hand_target_force(&push, f64::INFINITY)?;
        // The object pushes each hand along -push (robot_io sign); eq. (25) in that direction.
        let back = -push.normalize();
        let lift = is_lift_direction(&push);
        let limit = if lift {
            both_hands_limit_n(m, back, MissionContext::hand_force_limit_n)?
        } else {
            both_hands_limit_n(m, back, MissionContext::push_force_limit_n)?
        };
        let target = hand_target_force(&push, limit)?;
        let f_n = target.force.norm();
        let params = probe_params(&th, &m.config.tilt_slide, h, f_n);
        let det = KeyMotionProbe::new(&m.strategies, &probe, &params, observed, window_s)
            .map_err(|e| e.to_string())?;
        restart_impedance(&mut m.controller, target, f_n / rate, RampProfile::MinJerk)?;
        // Compliant while probing, so that the hands follow the object (eq. 16), with the
        // probes' gains (`leaves::context::probe_impedance`), as tilt_slide_spo and
        // leaving_floor_spo do.
        let gains = if lift {
            m.config.lift_probe_impedance
        } else {
            m.config.push_probe_impedance
        };
        for s in Side::BOTH {
            m.controller
                .set_impedance_gains(s, gains)
                .map_err(|e| e.to_string())?;
        }
        let names: Vec<&str> = (0..6)
            .filter(|&k| observed[k])
            .map(|k| COMPONENT_NAMES[k])
            .collect();
        m.record.note(
            now,
            format!(
                "key_motion_spo {probe}: h = {h:.3} m, x_h,th = {:.3} m, θ_h,th = {:.3} rad, {} N per hand on the object ({} cap), observing {}",
                th.x_threshold_m,
                th.theta_threshold_rad,
                format_vec(&(-target.force)),
                if lift { "lift" } else { "push" },
                names.join(", ")
            ),
        );
        let values = vec![
            ("x_h_th_m".into(), th.x_threshold_m),
            ("theta_h_th_rad".into(), th.theta_threshold_rad),
            ("grasp_height_m".into(), h),
            ("f_push_n".into(), f_n),
        ];
        self.run = Some(Run {
            probe_name: probe,
            det,
            start_s: now,
            limit_reached_s: None,
            unloading: false,
            values,
        });
        Ok(())
    }

    fn step(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<Status, String> {
        let now = ctx.now_s();
        let hold_s = ctx.read(&self.hold).map_err(|e| e.to_string())?;
        let max_travel = ctx.read(&self.max_travel).map_err(|e| e.to_string())?;
        let Some(run) = &mut self.run else {
            return Err("not started".into());
        };
        let m = ctx.user();
        if run.unloading {
            return Ok(if both_settled(&m.controller) {
                Status::Success
            } else {
                Status::Running
            });
        }
        if both_settled(&m.controller) && run.limit_reached_s.is_none() {
            run.limit_reached_s = Some(now);
        }
        let hands = m.controller.state().hand_pose;
        let grip = m.grip_turn_rad();
        let mut v = run
            .det
            .update(now, &hands, &grip)
            .map_err(|e| e.to_string())?
            .cloned();
        let timed_out = run.limit_reached_s.is_some_and(|t| now - t >= hold_s);
        let travelled = run
            .det
            .last_motion()
            .is_some_and(|mo| mo.travel_m() >= max_travel);
        if v.is_none() && (timed_out || travelled) {
            v = Some(run.det.end_of_probe(now).clone());
        }
        let Some(v) = v else {
            return Ok(Status::Running);
        };
        let mut values = run.values.clone();
        for (k, name) in COMPONENT_NAMES.iter().enumerate() {
            let unit = if k < 3 { "m" } else { "rad" };
            values.push((format!("d_{name}_{unit}"), v.motion.displacement[k]));
            if let Some(r) = v.motion.rate[k] {
                values.push((format!("rate_{name}_{unit}_s"), r));
            }
        }
        values.push(("rate_window_s".into(), v.rate_window_s));
        values.push(("by_rate".into(), f64::from(u8::from(v.by_rate))));
        values.push((
            "by_displacement".into(),
            f64::from(u8::from(v.by_displacement)),
        ));
        m.record.verdicts.push(VerdictRecord {
            probe: run.probe_name.clone(),
            verdict: v.verdict.clone(),
            start_s: run.start_s,
            time_s: v.time_s,
            values,
        });
        m.record.note(
            now,
            format!(
                "key_motion_spo {}: `{}` ({}) after {:.2} s, motion {}",
                run.probe_name,
                v.verdict,
                v.strategy.as_deref().unwrap_or("no strategy"),
                v.time_s - run.start_s,
                format_vec(&v.motion.displacement)
            ),
        );
        unload_after_verdict(&mut m.controller, UNLOAD_RAMP_S)?;
        run.unloading = true;
        let motion: Vec<Value> = v.motion.displacement.map(Value::Float).to_vec();
        ctx.write(&self.verdict_out, Rc::from(v.verdict.as_str()))
            .map_err(|e| e.to_string())?;
        ctx.write(
            &self.strategy_out,
            Rc::from(v.strategy.as_deref().unwrap_or("")),
        )
        .map_err(|e| e.to_string())?;
        ctx.write(&self.motion_out, Rc::from(motion))
            .map_err(|e| e.to_string())?;
        Ok(Status::Running)
    }
}

/// `[a, b, c]` with 3 decimals.
fn format_vec<'a>(v: impl IntoIterator<Item = &'a f64>) -> String {
    let s: Vec<String> = v.into_iter().map(|x| format!("{x:.3}")).collect();
    format!("[{}]", s.join(", "))
}

impl Leaf<MissionContext> for KeyMotionSpo {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        self.run = None;
        if let Err(e) = self.start(ctx) {
            return fail(ctx, "key_motion_spo", e);
        }
        match self.step(ctx) {
            Ok(s) => s,
            Err(e) => fail(ctx, "key_motion_spo", e),
        }
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        match self.step(ctx) {
            Ok(s) => s,
            Err(e) => fail(ctx, "key_motion_spo", e),
        }
    }

    fn on_halted(&mut self, ctx: &mut TickCtx<'_, MissionContext>) {
        self.run = None;
        unload_on_halt(&mut ctx.user().controller, UNLOAD_RAMP_S);
    }
}
