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
//! Either way the verdict is the leaf's output; the tree branches on it. The leaf fails only
//! when it cannot run (no threshold, a refused request), and says why.

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, Out, PortIndex, PortSpec, PortType, Status, TickCtx, Value,
};
use nalgebra::Vector3;

use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::leaves::record::VerdictRecord;
use crate::robot_io::{Side, Wrench};
use crate::spo::{LeavingFloorDetector, LeavingFloorOutcome};

/// Ramp used to unload the hands after a `still` verdict, s (about a second keeps the CoM
/// target of eq. (28) from jumping, see `Controller::set_target_force`).
const UNLOAD_RAMP_S: f64 = 1.0;

/// The leaf.
pub struct LeavingFloorSpo {
    rate: In<f64>,
    verdict_out: Out<Rc<str>>,
    saturation_out: Out<f64>,
    run: Option<Run>,
}

struct Run {
    det: LeavingFloorDetector,
    start_s: f64,
    unloading: bool,
    /// Wrist z-forces at the start (the grasp's own preload), N; the probe works on changes.
    tare_n: [f64; 2],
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
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(LeavingFloorSpo {
            rate: p.input("rate_n_s")?,
            verdict_out: p.output("verdict")?,
            saturation_out: p.output("saturation_n")?,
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
        let w = m.controller.state().hand_wrench;
        let tare_n = [w[0].force.z, w[1].force.z];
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
            c.set_target_force(s, target, f_th / rate)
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
        let meas = [
            tare[0] - st.hand_wrench[0].force.z,
            tare[1] - st.hand_wrench[1].force.z,
        ];
        let Some(v) = run
            .det
            .update(now, cmd, meas)
            .map_err(|e| e.to_string())?
            .cloned()
        else {
            return Ok(Status::Running);
        };
        let sat = 0.5 * (v.measured_n[0] + v.measured_n[1]);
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
