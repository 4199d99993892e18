//! One control period of [`Controller`]: sensors in, joint targets out (order in the parent
//! module's doc).

use nalgebra::{Isometry3, Vector2, Vector6};

use super::{ControlError, Controller, Running};
use crate::control::preview_control::PreviewController;
use crate::control::sensor_wrench::{wrench_to_world, zmp_from_soles};
use crate::control::whole_body_ik::{HandTarget, IkTargets, WholeBodyIk};
use crate::control::zmp_modification::HandWrench;
use crate::model::BaseEstimator;
use crate::robot_io::{GripRequest, IMU_FRAME, JointCommand, SensorFrame, Wrench};

/// Below this total sole load, N, the measured ZMP is undefined (the robot is in the air).
const MIN_SOLE_LOAD_N: f64 = 20.0;

/// A foot the walk puts down supports the robot (for the base estimate) once its sole
/// carries more than this, N (5 % of the robot's weight; the sole sensor's bias is up to 5 N).
const MIN_FOOT_LOAD_N: f64 = 30.0;

fn service<E: std::fmt::Display>(what: &'static str) -> impl Fn(E) -> ControlError {
    move |e| ControlError::Service(format!("{what}: {e}"))
}

impl Controller {
    /// The cart-table ZMP reference of eq. (28) that keeps the full ZMP at the support centre
    /// under `wrenches` at `points` (hands in `active` only), or the centre itself when ZMP
    /// modification is off.
    fn modified_reference(
        &self,
        base_m: &Vector2<f64>,
        points: &[nalgebra::Vector3<f64>; 2],
        active: [bool; 2],
        wrenches: &[Wrench; 2],
    ) -> Result<Vector2<f64>, ControlError> {
        if !self.config.zmp_modification {
            return Ok(*base_m);
        }
        let mut hands = [HandWrench::default(); 2];
        let mut n = 0;
        for i in 0..2 {
            if active[i] && wrenches[i] != Wrench::default() {
                hands[n] = HandWrench {
                    point_m: points[i],
                    wrench: wrenches[i],
                };
                n += 1;
            }
        }
        self.zmp
            .modified_zmp_reference(base_m, &hands[..n])
            .map_err(service("ZMP modification"))
    }

    /// Runs every service for one period on `frame` and returns the joint command.
    pub fn update(&mut self, frame: &SensorFrame) -> Result<JointCommand, ControlError> {
        if frame.q.len() != self.model.dof() {
            return Err(ControlError::BadRequest(format!(
                "sensor frame has {} joint angles, the model has {} joints",
                frame.q.len(),
                self.model.dof()
            )));
        }
        if self.running.is_none() {
            self.start(frame)?;
        }
        let Some(mut run) = self.running.take() else {
            return Err(ControlError::NotStarted);
        };
        let result = self.period(&mut run, frame);
        self.running = Some(run);
        result
    }

    /// First frame: anchor the feet, start the IK and preview control where the robot stands.
    fn start(&mut self, frame: &SensorFrame) -> Result<(), ControlError> {
        let sole_names = [
            self.model
                .frame_name(self.frames.sole_ft[0])
                .unwrap_or("LLEG_FT")
                .to_string(),
            self.model
                .frame_name(self.frames.sole_ft[1])
                .unwrap_or("RLEG_FT")
                .to_string(),
        ];
        let mut base_estimator = BaseEstimator::new(
            self.model.clone(),
            IMU_FRAME,
            [&sole_names[0], &sole_names[1]],
        )
        .map_err(ControlError::Model)?;
        base_estimator.set_follow_yaw(self.feet_on_estimate.on);
        let base = base_estimator
            .start(&frame.q, &frame.imu.orientation)
            .map_err(ControlError::Model)?;
        let anchors = base_estimator.anchors();
        let (Some(left), Some(right)) = (anchors[0], anchors[1]) else {
            return Err(ControlError::Service(
                "base estimator anchored no foot".into(),
            ));
        };
        let mut ik = WholeBodyIk::new(self.model.clone(), self.config.ik.clone())
            .map_err(service("whole-body IK"))?;
        ik.reset(&base, &frame.q)
            .map_err(service("whole-body IK"))?;
        let rel = base_estimator.relative();
        let com = base.transform_point(&rel.com().into()).coords;
        let feet = [left, right];
        let mid = (left.translation.vector + right.translation.vector) * 0.5;
        let zmp_ref_m = Vector2::new(mid.x, mid.y) + self.config.zmp_offset_m;
        let preview = PreviewController::new(self.config.preview, Vector2::new(com.x, com.y))
            .map_err(service("preview control"))?;
        self.zmp_window = vec![zmp_ref_m; preview.reference_len()];
        for i in 0..2 {
            let pose = base
                * rel
                    .frame_pose(self.frames.grasp[i])
                    .unwrap_or_else(Isometry3::identity);
            self.state.hand_pose[i] = pose;
            self.state.hand_command[i] = pose;
        }
        self.state.com_target_m = Vector2::new(com.x, com.y);
        self.state.zmp_ref_m = zmp_ref_m;
        self.state.feet_target = feet;
        self.state.support = [true, true];
        self.state.time_s = frame.time_s;
        self.running = Some(Running {
            base_estimator,
            q_rad: frame.q.clone(),
            ik,
            preview,
            feet,
            zmp_ref_m,
        });
        Ok(())
    }

    fn period(
        &mut self,
        run: &mut Running,
        frame: &SensorFrame,
    ) -> Result<JointCommand, ControlError> {
        let t = frame.time_s;
        self.state.time_s = t;
        self.state.holding = frame.holding;

        // 0. The walk's plan now: feet, support, the gait's ZMP reference (standing: the feet
        // where they stand and the support centre).
        let plan = self.walk.as_ref();
        let mut planned_feet = plan.map_or(run.feet, |p| p.feet(t));
        if self.feet_on_estimate.active() {
            planned_feet = self.feet_on_estimate.apply(
                &planned_feet,
                &run.base_estimator.anchors(),
                plan.and_then(|p| p.swing_at(t)),
                self.config.dt_s,
            );
        }
        let plan_support = plan.map_or([true, true], |p| p.phase(t).supporting());
        let gait_zmp_m = plan.map_or(run.zmp_ref_m, |p| p.zmp_m(t));
        // A foot supports when the plan puts it down and its sole carries load (a late
        // landing is anchored only once it touches).
        // Standing, both feet are anchored as before walking existed (a probe that unloads one
        // foot must not move the estimate).
        let mut support =
            [0, 1].map(|i| plan_support[i] && frame.ankle[i].force.z > MIN_FOOT_LOAD_N);
        if plan.is_none() || (!support[0] && !support[1]) {
            support = plan_support;
        }
        self.state.support = support;

        // 1. Where the robot is, and what it feels.
        let base = run
            .base_estimator
            .update(&frame.q, &frame.imu.orientation, support)
            .map_err(ControlError::Model)?;
        run.q_rad.clone_from(&frame.q);
        self.state.base = base;
        // World frames: the estimate composed with the estimator's base-relative kinematics.
        let rel = run.base_estimator.relative();
        self.state.com_m = base.transform_point(&rel.com().into()).coords;
        let pose = |id| base * rel.frame_pose(id).unwrap_or_else(Isometry3::identity);
        let wrist = self.wrist_tare.update(t, &frame.wrist, frame.holding);
        for (i, reading) in wrist.iter().enumerate() {
            let hand = pose(self.frames.grasp[i]);
            self.state.hand_pose[i] = hand;
            self.state.hand_wrench[i] = wrench_to_world(
                reading,
                &pose(self.frames.wrist_ft[i]),
                &hand.translation.vector,
            );
        }
        let soles = [pose(self.frames.sole_ft[0]), pose(self.frames.sole_ft[1])];
        self.state.zmp_m = zmp_from_soles(&frame.ankle, &soles, MIN_SOLE_LOAD_N);

        // 2. Requested force ramps, then eq. (29): the target follows the measured force along r.
        for i in 0..2 {
            if let Some(ramp) = self.force_ramp[i] {
                let (w, done) = ramp.at(t);
                self.state.target_wrench[i] = w;
                if let Some((est, _)) = &mut self.estimator[i] {
                    est.set_target_n(w.force)
                        .map_err(service("force estimator"))?;
                }
                if done {
                    self.force_ramp[i] = None;
                }
            }
        }
        for i in 0..2 {
            if let Some((est, r)) = &mut self.estimator[i] {
                est.update(t, &self.state.hand_wrench[i].force, r)
                    .map_err(service("force estimator"))?;
                self.state.target_wrench[i].force = est.target_n();
            }
        }

        // 3. References, and eq. (27) on the force error.
        let mut targets = [None, None];
        for (i, target) in targets.iter_mut().enumerate() {
            let Some(reference) = self.reference_at(i, t) else {
                if let Some(imp) = self.impedance[i].as_mut() {
                    imp.reset();
                }
                let carried = run.ik.kinematics().frame_pose(self.frames.grasp[i]);
                self.state.hand_command[i] = carried.unwrap_or(self.state.hand_pose[i]);
                continue;
            };
            let command = match &mut self.impedance[i] {
                Some(imp) => {
                    imp.step(
                        &self.state.hand_wrench[i],
                        &self.state.target_wrench[i],
                        &Vector6::zeros(),
                    )
                    .map_err(service("impedance"))?;
                    imp.apply_offset(&reference)
                }
                None => reference,
            };
            let command = match &mut self.grip_compensation[i] {
                Some((k, tau)) if self.state.holding[i] => {
                    let dt = self.config.dt_s;
                    let a = dt / (super::GRIP_COMPENSATION_TAU_S + dt);
                    *tau += a * (self.state.hand_wrench[i].torque - *tau);
                    let mut turn = -*tau / *k;
                    let n = turn.norm();
                    if n > super::GRIP_COMPENSATION_MAX_RAD {
                        turn *= super::GRIP_COMPENSATION_MAX_RAD / n;
                    }
                    Isometry3::from_parts(
                        command.translation,
                        nalgebra::UnitQuaternion::from_scaled_axis(turn) * command.rotation,
                    )
                }
                _ => command,
            };
            self.state.hand_command[i] = command;
            *target = Some(HandTarget::new(command));
        }

        // 4.-5. Eq. (28) and preview control. The modified reference is affine in the target
        // wrenches for fixed hand points, so over a planned force ramp each future sample is an
        // interpolation between the references at the ramp's two ends (hand points held).
        let points = [
            self.state.hand_command[0].translation.vector,
            self.state.hand_command[1].translation.vector,
        ];
        let active = [targets[0].is_some(), targets[1].is_some()];
        let now =
            self.modified_reference(&gait_zmp_m, &points, active, &self.state.target_wrench)?;
        // Without a planned ramp or walk the future is held at today's sample, which preview
        // control applies through its gains' suffix sum in one product: one sample is enough.
        let walking = self.walk.is_some();
        let planned = walking || self.force_ramp.iter().any(Option::is_some);
        if let Some(plan) = &self.walk {
            // Eq. (28) is affine in the reference with slope 1 − F_z / (M g) per axis (hand
            // points held): each future gait sample moves the modified one by that much.
            let unit = Vector2::new(1.0, 1.0);
            let slope = self.modified_reference(
                &(gait_zmp_m + unit),
                &points,
                active,
                &self.state.target_wrench,
            )? - now;
            plan.fill_zmp(t, self.config.dt_s, &mut self.zmp_window);
            for slot in self.zmp_window.iter_mut() {
                *slot = now + (*slot - gait_zmp_m).component_mul(&slope);
            }
        } else if planned {
            self.zmp_window.fill(now);
        } else {
            self.zmp_window[0] = now;
        }
        for i in 0..2 {
            let Some(ramp) = self.force_ramp[i] else {
                continue;
            };
            let mut from = self.state.target_wrench;
            let mut to = self.state.target_wrench;
            from[i] = ramp.from;
            to[i] = ramp.to;
            let p0 = self.modified_reference(&gait_zmp_m, &points, active, &from)?;
            let p1 = self.modified_reference(&gait_zmp_m, &points, active, &to)?;
            let a_now = ramp.fraction(t);
            for (j, slot) in self.zmp_window.iter_mut().enumerate() {
                let a = ramp.fraction(t + j as f64 * self.config.dt_s);
                *slot += (p1 - p0) * (a - a_now);
            }
        }
        self.state.zmp_ref_m = gait_zmp_m;
        let window = if planned {
            &self.zmp_window[..]
        } else {
            &self.zmp_window[..1]
        };
        let cart = run
            .preview
            .step(window)
            .map_err(service("preview control"))?;
        self.state.com_target_m = cart.com_m;

        // 6. One whole-body IK step; while walking the stabilizer turns the supporting feet.
        let feet = if walking {
            self.stabilizer.update(
                self.config.dt_s,
                &frame.ankle,
                &soles,
                support,
                &planned_feet,
                &gait_zmp_m,
            )
        } else {
            planned_feet
        };
        self.state.feet_target = feet;
        // ZMP feedback on the CoM command while walking (`gait::zmp_feedback`); standing, its
        // offset decays to zero.
        let zmp_error_m = if walking { self.state.zmp_m } else { None };
        let com_offset_m = self
            .zmp_feedback
            .update(self.config.dt_s, zmp_error_m, &gait_zmp_m);
        let ik_targets = IkTargets {
            hands: targets,
            feet,
            com_xy_m: cart.com_m + com_offset_m,
        };
        let report = run
            .ik
            .step(&ik_targets, self.config.dt_s)
            .map_err(service("whole-body IK"))?;
        self.state.ik_hand_error = report
            .hands
            .iter()
            .flatten()
            .fold((0.0, 0.0), |(a, b), &(l, r)| {
                (f64::max(a, l), f64::max(b, r))
            });

        // Motion-error and separation detection on the measured hands.
        if let Some((det, target)) = &mut self.detector {
            det.set_holding(self.state.holding);
            let displacement = target.at(t).unwrap_or_else(Isometry3::identity);
            // A carried walk moves the object with the hands (`walking.rs`).
            let displacement = match (&self.carry_from, &self.walk) {
                (Some(from), Some(plan)) => plan.carried_frame(t) * from.inverse() * displacement,
                _ => displacement,
            };
            let forces = [
                self.state.hand_wrench[0].force,
                self.state.hand_wrench[1].force,
            ];
            det.update(
                t,
                &self.state.hand_pose,
                &forces,
                &displacement,
                &mut self.state.events,
            )
            .map_err(service("motion-error detector"))?;
        }

        if let Some(plan) = &self.walk {
            self.state.steps = self.steps_before_walk + plan.steps_done(t);
        }
        self.finish_walk(run, t);

        let (_, q) = run.ik.theta_all();
        Ok(JointCommand {
            q_target: q.to_vec(),
            grip: std::mem::replace(&mut self.grip, [GripRequest::Keep; 2]),
        })
    }
}
