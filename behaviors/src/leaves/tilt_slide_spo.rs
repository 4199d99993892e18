//! `tilt_slide_spo`: the Object Tilt / Slide Detection (Sec. III-B, Fig. 11) as a leaf.
//!
//! With the object grasped and impedance on, the forward push (the object's push back on each
//! hand, `f_trg,x < 0` in robot_io's sign) ramps quasi-statically towards the eq. (25) limit
//! for that direction, capped. Each tick feeds [`TiltSlideDetector`] the hands' mean x and pitch
//! (x_h, θ_h, eq. 16) with the eq. (20) thresholds for the measured grasp height. On a verdict
//! (`slide`, `tilt`) or, after the force has stayed at its limit for `hold_s` or the hands have
//! moved `max_push_m`, `still`, the hands are held where they are, the push ramps off, and the
//! leaf succeeds with the verdict, x_h and θ_h. It fails only when it cannot run, saying why.

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, Out, PortIndex, PortSpec, PortType, Status, TickCtx, Value,
};
use nalgebra::Vector3;

use crate::control::controller::RampProfile;
use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::leaves::geometry::hand_pitch_rad;
use crate::leaves::key_motion_spo::{
    both_hands_limit_n, both_settled, grasp_height_m, restart_impedance, unload_after_verdict,
    unload_on_halt,
};
use crate::leaves::record::VerdictRecord;
use crate::robot_io::Wrench;
use crate::spo::{TiltSlideDetector, TiltSlideThresholds};

/// Ramp used to take the push off after the verdict, s (see `Controller::set_target_force`).
const UNLOAD_RAMP_S: f64 = 1.0;

/// The leaf.
pub struct TiltSlideSpo {
    rate: In<f64>,
    hold: In<f64>,
    max_push: In<f64>,
    verdict_out: Out<Rc<str>>,
    x_out: Out<f64>,
    theta_out: Out<f64>,
    run: Option<Run>,
}

struct Run {
    det: TiltSlideDetector,
    start_s: f64,
    x0_m: f64,
    /// Mean of the two grasp frames' positions at the probe start, world, m.
    hands0_m: nalgebra::Vector3<f64>,
    limit_reached_s: Option<f64>,
    unloading: bool,
    thresholds: TiltSlideThresholds,
}

/// Mean of the two grasp frames' measured positions, world, m.
fn mean_hands_m(m: &MissionContext) -> nalgebra::Vector3<f64> {
    let p = &m.controller.state().hand_pose;
    0.5 * (p[0].translation.vector + p[1].translation.vector)
}

/// The probe's signals: the hands' mean x, m, and the object's pitch as the hands see it, rad.
///
/// Eq. (16) takes θ̇_h ≈ β̇, a rigid grip. HRP-2's grip turns under torque
/// (`MissionConfig::grip_rot_stiffness_nm_rad`, a property of the hand), and the hands' own
/// rotational impedance (damping 50 N·m·s/rad, inertia 5) resists a tipping object's turn, so the
/// hands' pitch alone lags the object's: at 0.01 rad/s the damping torque of 0.5 N·m deflects the
/// grip by 1 mrad, and an accelerating tip moved the hands ~1.4 h θ̇_h (measured on a 20 kg box
/// tipping at 0.97 m, issue 12), above the slide-rate line `h β̇_th + ẋ_mrg`, while θ̇_h was still
/// under β̇_th: "slide" for a tipping box. The grip's deflection under the measured torque about
/// the grasp point (world y, the wrist sensors' reading) puts the lag back: β ≈ θ_h + τ_y / k_grip.
fn hands_signal(m: &MissionContext) -> (f64, f64) {
    let st = m.controller.state();
    let p = &st.hand_pose;
    let c = &m.config.hand_convention.hand_in_contact;
    (
        0.5 * (p[0].translation.x + p[1].translation.x),
        0.5 * (hand_pitch_rad(&p[0], &c[0]) + hand_pitch_rad(&p[1], &c[1])) + m.grip_turn_rad().y,
    )
}

impl TiltSlideSpo {
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "tilt_slide_spo",
            doc: "Sec. III-B: pushes forward quasi-statically with impedance on; verdict slide, tilt or still.",
            kind: LeafKind::Action,
            ports: vec![
                // 8 N/s, not 4: a tip that starts as the push crosses the tipping force turns
                // with the force's excess, which grows at this rate, so a slow tip is seen
                // sooner (README, "Decisions on any box": the slowest tilt verdicts).
                PortSpec::input(
                    "rate_n_s",
                    PortType::Float,
                    "forward push ramp per hand, N/s (quasi-static)",
                )
                .with_default(Value::Float(8.0)),
                PortSpec::input(
                    "hold_s",
                    PortType::Float,
                    "time at the force limit without a verdict before `still`, s",
                )
                .with_default(Value::Float(1.0)),
                PortSpec::input(
                    "max_push_m",
                    PortType::Float,
                    "hand travel without a verdict before `still`, m",
                )
                .with_default(Value::Float(0.08)),
                PortSpec::output("verdict", PortType::String, "slide, tilt or still")
                    .with_default_key("ts_verdict"),
                PortSpec::output(
                    "x_h_m",
                    PortType::Float,
                    "hand displacement x_h at the verdict, m",
                )
                .with_default_key("x_h_m"),
                PortSpec::output(
                    "theta_h_rad",
                    PortType::Float,
                    "hand pitch change θ_h at the verdict, rad",
                )
                .with_default_key("theta_h_rad"),
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(TiltSlideSpo {
            rate: p.input("rate_n_s")?,
            hold: p.input("hold_s")?,
            max_push: p.input("max_push_m")?,
            verdict_out: p.output("verdict")?,
            x_out: p.output("x_h_m")?,
            theta_out: p.output("theta_h_rad")?,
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
        let h = grasp_height_m(m);
        let th = m.tilt_slide_thresholds(h).map_err(|e| e.to_string())?;
        let thresholds = TiltSlideThresholds {
            x_h_th_m: th.x_threshold_m,
            theta_h_th_rad: th.theta_threshold_rad,
            grasp_height_m: h,
        };
        let det = TiltSlideDetector::new(&m.strategies, m.config.tilt_slide, thresholds)
            .map_err(|e| e.to_string())?;
        // The object pushes each hand back: r = -x (robot_io sign).
        let back = Vector3::new(-1.0, 0.0, 0.0);
        let f_lim = both_hands_limit_n(m, back, MissionContext::push_force_limit_n)?;
        // Take over any impedance offset left by an earlier leaf into the reference before
        // restarting impedance from a zero offset: no jump of the hands (a jump of a millimetre
        // or two overloads the grasp, measured: the sim's 150 N grip limit).
        // The push only, no preload (see leaving_floor_spo: a preload in f_trg moves the CoM).
        let target = Wrench {
            force: back * f_lim,
            torque: Vector3::zeros(),
        };
        // At a constant rate (issue 12): along a minimum-jerk ramp the commanded push rose at
        // half its mean rate in the first fifth of the ramp, where objects on casters slide,
        // and their hands took 0.2-0.4 s to reach the slide-rate threshold.
        restart_impedance(&mut m.controller, target, f_lim / rate, RampProfile::Linear)?;
        // Compliant while pushing, so that the hands follow a sliding or tipping object
        // (eq. 16; see `leaves::context::probe_impedance`).
        for s in crate::robot_io::Side::BOTH {
            m.controller
                .set_impedance_gains(s, m.config.push_probe_impedance)
                .map_err(|e| e.to_string())?;
        }
        let (x0, _) = hands_signal(m);
        m.record.note(
            now,
            format!(
                "tilt_slide_spo: h = {h:.3} m, x_h,th = {:.3} m, θ_h,th = {:.3} rad, push to {f_lim:.2} N per hand",
                th.x_threshold_m, th.theta_threshold_rad
            ),
        );
        self.run = Some(Run {
            det,
            start_s: now,
            x0_m: x0,
            hands0_m: mean_hands_m(m),
            limit_reached_s: None,
            unloading: false,
            thresholds,
        });
        Ok(())
    }

    fn step(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<Status, String> {
        let now = ctx.now_s();
        let hold_s = ctx.read(&self.hold).map_err(|e| e.to_string())?;
        let max_push = ctx.read(&self.max_push).map_err(|e| e.to_string())?;
        let Some(run) = &mut self.run else {
            return Err("not started".into());
        };
        let m = ctx.user();
        if run.unloading {
            if !both_settled(&m.controller) {
                return Ok(Status::Running);
            }
            // The push is off and the object rests again (a tipped one back on its base):
            // believe it moved as the hands did, horizontally (a slid object stays where it
            // slid; the base of a tipped one can creep). A re-grasp for the strategy then
            // reaches for the grasp points where they are.
            let mut shift = mean_hands_m(m) - run.hands0_m;
            shift.z = 0.0;
            let pose = nalgebra::Translation3::from(shift) * *m.object.pose();
            m.set_object_pose(pose);
            return Ok(Status::Success);
        }
        let (x, th) = hands_signal(m);
        let settled = both_settled(&m.controller);
        if settled && run.limit_reached_s.is_none() {
            run.limit_reached_s = Some(now);
        }
        let mut v = run
            .det
            .update(now, x, th)
            .map_err(|e| e.to_string())?
            .cloned();
        let timed_out = run.limit_reached_s.is_some_and(|t| now - t >= hold_s);
        if v.is_none() && (timed_out || (x - run.x0_m).abs() >= max_push) {
            v = Some(run.det.end_of_probe(now).clone());
        }
        let Some(v) = v else {
            return Ok(Status::Running);
        };
        let (betadot_th, xdot_mrg) = m.config.tilt_slide.rate_thresholds(v.rate_window_s);
        m.record.verdicts.push(VerdictRecord {
            probe: "tilt_slide".into(),
            verdict: v.verdict.clone(),
            start_s: run.start_s,
            time_s: v.time_s,
            values: vec![
                ("x_h_m".into(), v.x_h_m),
                ("theta_h_rad".into(), v.theta_h_rad),
                ("x_h_th_m".into(), run.thresholds.x_h_th_m),
                ("theta_h_th_rad".into(), run.thresholds.theta_h_th_rad),
                ("grasp_height_m".into(), run.thresholds.grasp_height_m),
                ("by_rate".into(), f64::from(u8::from(v.by_rate))),
                // The rate test of Table I, as it decided (Fig. 11 draws it): the slopes at
                // the verdict over the deciding pattern's window and the thresholds of that
                // window, ẋ_th = h β̇_th + ẋ_mrg at the grasp and ẋ_mrg at floor level, where
                // ẋ_h − h θ̇_h is compared (spo::tilt_slide, "Two windows").
                ("xdot_m_s".into(), v.xdot_m_s.unwrap_or(f64::NAN)),
                (
                    "xdot_floor_m_s".into(),
                    match (v.xdot_m_s, v.thetadot_rad_s) {
                        (Some(xd), Some(thd)) => xd - run.thresholds.grasp_height_m * thd,
                        _ => f64::NAN,
                    },
                ),
                ("xdot_mrg_m_s".into(), xdot_mrg),
                (
                    "thetadot_rad_s".into(),
                    v.thetadot_rad_s.unwrap_or(f64::NAN),
                ),
                (
                    "xdot_th_m_s".into(),
                    run.thresholds.grasp_height_m * betadot_th + xdot_mrg,
                ),
                ("betadot_th_rad_s".into(), betadot_th),
                ("rate_window_s".into(), v.rate_window_s),
                // What each hand pushed with at the verdict (the mean over both, N; a strategy's
                // `preload` starts from it).
                ("force_per_hand_n".into(), push_per_hand_n(m)),
            ],
        });
        unload_after_verdict(&mut m.controller, UNLOAD_RAMP_S)?;
        run.unloading = true;
        ctx.write(&self.verdict_out, Rc::from(v.verdict.as_str()))
            .map_err(|e| e.to_string())?;
        ctx.write(&self.x_out, v.x_h_m).map_err(|e| e.to_string())?;
        ctx.write(&self.theta_out, v.theta_h_rad)
            .map_err(|e| e.to_string())?;
        Ok(Status::Running)
    }
}

/// The mean over both hands of the measured force the object pushes each hand back with
/// (along −x, robot_io sign), N.
fn push_per_hand_n(m: &MissionContext) -> f64 {
    let w = &m.controller.state().hand_wrench;
    -0.5 * (w[0].force.x + w[1].force.x)
}

impl Leaf<MissionContext> for TiltSlideSpo {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        self.run = None;
        if let Err(e) = self.start(ctx) {
            return fail(ctx, "tilt_slide_spo", e);
        }
        match self.step(ctx) {
            Ok(s) => s,
            Err(e) => fail(ctx, "tilt_slide_spo", e),
        }
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        match self.step(ctx) {
            Ok(s) => s,
            Err(e) => fail(ctx, "tilt_slide_spo", e),
        }
    }

    fn on_halted(&mut self, ctx: &mut TickCtx<'_, MissionContext>) {
        self.run = None;
        unload_on_halt(&mut ctx.user().controller, UNLOAD_RAMP_S);
    }
}
