//! One control period: servo targets and grip commands in, grasp springs and disturbances as
//! forces, one physics step, slip and fall checks, sensors out.

use nalgebra::{Point3, Vector3};
use rapier3d_f64::prelude::*;

use crate::convert::{from_na, pose_to_na, to_na};
use crate::disturbance::Disturbance;
use crate::error::SimError;
use crate::grasp::{FrameState, Hold, spring_wrench};
use crate::groups;
use crate::io::{GripCommand, JointTargets};
use crate::robot::servo::set_targets;
use crate::world::World;

impl World {
    pub(crate) fn update_object_groups(&mut self) {
        let held = self.held();
        if let Some(o) = &self.object {
            for c in &o.colliders {
                if let Some(col) = self.phys.colliders.get_mut(*c) {
                    col.set_collision_groups(groups::object(held));
                }
            }
        }
    }

    /// Which hands hold the object, `[left, right]`.
    pub fn held(&self) -> [bool; 2] {
        match &self.robot {
            Some(r) => [r.holds[0].is_some(), r.holds[1].is_some()],
            None => [false; 2],
        }
    }

    fn apply_grip(&mut self, side: usize, cmd: GripCommand) {
        let (Some(r), Some(o)) = (self.robot.as_ref(), self.object.as_ref()) else {
            return;
        };
        match cmd {
            GripCommand::Keep => {}
            GripCommand::Release => {
                if let Some(r) = self.robot.as_mut() {
                    r.holds[side] = None;
                }
                self.update_object_groups();
            }
            GripCommand::Grasp => {
                if r.holds[side].is_some() {
                    return;
                }
                let Some(hand) = self.frame_state(&r.grasp_frame[side]) else {
                    return;
                };
                let obj_pose = pose_to_na(self.phys.bodies[o.body].position());
                let mut best: Option<(f64, String)> = None;
                for g in &o.spec.kinematic.grasp_points {
                    let p = obj_pose * Point3::from(g.point(side));
                    let d = (p.coords - hand.pose.translation.vector).norm();
                    if d <= self.cfg.grasp.capture_radius_m && best.as_ref().is_none_or(|b| d < b.0)
                    {
                        best = Some((d, g.name.clone()));
                    }
                }
                if let Some((_, point)) = best {
                    let rest_in_object = obj_pose.inverse() * hand.pose;
                    if let Some(r) = self.robot.as_mut() {
                        r.holds[side] = Some(Hold {
                            rest_in_object,
                            point,
                        });
                    }
                    self.update_object_groups();
                }
            }
        }
    }

    /// Applies grasp springs and disturbances as forces for the coming step.
    /// Scripted pushes on robot links (`Disturbance::RobotForce`): the pushed links' forces are
    /// reset every period and the pushes active now added.
    fn apply_robot_pushes(&mut self) {
        let Some(r) = self.robot.as_ref() else {
            return;
        };
        let t = self.time_s;
        for (d, _) in &self.disturbances {
            if let Disturbance::RobotForce { link, .. } = d
                && let Some(l) = r.model.link_index(link)
            {
                self.phys.bodies[r.body.link_body[l]].reset_forces(true);
            }
        }
        for (d, _) in &self.disturbances {
            if let Disturbance::RobotForce {
                start_s,
                duration_s,
                force_n,
                link,
            } = d
                && t >= *start_s
                && t < *start_s + *duration_s
                && let Some(l) = r.model.link_index(link)
            {
                self.phys.bodies[r.body.link_body[l]].add_force(from_na(force_n), true);
            }
        }
    }

    fn apply_forces(&mut self) {
        let Some(o) = self.object.as_ref() else {
            return;
        };
        let ob = o.body;
        // Forces and torques both persist in rapier until reset, and are reset separately.
        self.phys.bodies[ob].reset_forces(true);
        self.phys.bodies[ob].reset_torques(true);
        if let Some(r) = self.robot.as_ref() {
            for side in 0..2 {
                let hand = &mut self.phys.bodies[r.body.link_body[r.grasp_frame[side].link]];
                hand.reset_forces(true);
                hand.reset_torques(true);
            }
        }
        let obj = self.phys.bodies[ob].clone();
        let obj_pose = pose_to_na(obj.position());
        let mut springs = [(Vector3::zeros(), Vector3::zeros(), Vector3::zeros()); 2];
        if let Some(r) = self.robot.as_ref() {
            // The object's share of each spring's stability bound (`GraspConfig::effective`):
            // its mass as felt at the grasp point (a light, large box turns under a hand's
            // force, so it responds with less than its mass), shared by the hands that hold it.
            let holding = r.holds.iter().filter(|h| h.is_some()).count().max(1) as f64;
            let object_min_inertia = o.spec.inertia_kgm2().diagonal().min();
            let com = to_na(obj.center_of_mass());
            for (side, spring) in springs.iter_mut().enumerate() {
                let Some(hold) = &r.holds[side] else { continue };
                let Some(hand) = self.frame_state(&r.grasp_frame[side]) else {
                    continue;
                };
                let anchor_pose = obj_pose * hold.rest_in_object;
                let anchor = FrameState {
                    linvel: to_na(obj.velocity_at_point(from_na(&anchor_pose.translation.vector))),
                    angvel: to_na(obj.angvel()),
                    pose: anchor_pose,
                };
                let hand_link = &r.model.links[r.grasp_frame[side].link];
                let min_diag = |m: &nalgebra::Matrix3<f64>| m.diagonal().min();
                let lever_sq = (anchor_pose.translation.vector - com).norm_squared();
                let mass_at_grasp = 1.0 / (1.0 / obj.mass() + lever_sq / object_min_inertia);
                let gains = self.cfg.grasp.effective(
                    self.cfg.control_period_s / self.cfg.substeps as f64,
                    hand_link.mass_kg,
                    min_diag(&hand_link.inertia_kgm2),
                    mass_at_grasp / holding,
                    object_min_inertia / holding,
                );
                let (f, t) = spring_wrench(&gains, &hand, &anchor);
                *spring = (f, t, hand.pose.translation.vector);
            }
            for (side, (f, t, p)) in springs.iter().enumerate() {
                if r.holds[side].is_none() {
                    continue;
                }
                let hb = r.body.link_body[r.grasp_frame[side].link];
                let hand = &mut self.phys.bodies[hb];
                hand.add_force_at_point(from_na(f), from_na(p), true);
                hand.add_torque(from_na(t), true);
                let ob_mut = &mut self.phys.bodies[ob];
                ob_mut.add_force_at_point(from_na(&-f), from_na(p), true);
                ob_mut.add_torque(from_na(&-t), true);
            }
        }
        if let Some(r) = self.robot.as_mut() {
            r.spring = springs;
        }
        let t = self.time_s;
        let mut added = Vec::new();
        let mut new_mass = false;
        for (d, applied) in self.disturbances.iter_mut() {
            match d {
                Disturbance::ObjectForce {
                    start_s,
                    duration_s,
                    force_n,
                    point_object_m,
                } => {
                    if t >= *start_s && t < *start_s + *duration_s {
                        let p = obj_pose * Point3::from(*point_object_m);
                        self.phys.bodies[ob].add_force_at_point(
                            from_na(force_n),
                            from_na(&p.coords),
                            true,
                        );
                    }
                }
                Disturbance::AddMass {
                    at_s,
                    mass_kg,
                    point_object_m,
                } => {
                    if t >= *at_s {
                        if !*applied {
                            *applied = true;
                            new_mass = true;
                        }
                        added.push((*mass_kg, *point_object_m));
                    }
                }
                Disturbance::RobotForce { .. } => {}
            }
        }
        if new_mass {
            let props = Self::object_mass_props(&o.spec, &added);
            self.phys.bodies[ob].set_additional_mass_properties(props, true);
        }
    }

    /// Advances one control period: servo targets and grip commands in, physics, sensors out.
    /// In a world without a robot the targets are ignored.
    pub fn step(&mut self, targets: &JointTargets) -> Result<(), SimError> {
        let dt = self.cfg.control_period_s;
        if let Some(r) = self.robot.as_mut() {
            let n = r.model.joints.len();
            if targets.q_rad.len() != n {
                return Err(SimError::Input {
                    message: format!("expected {n} joint targets, got {}", targets.q_rad.len()),
                });
            }
            if let Some(i) = targets.q_rad.iter().position(|q| !q.is_finite()) {
                return Err(SimError::Input {
                    message: format!(
                        "joint target {} ({}) is not finite",
                        i, r.model.joints[i].name
                    ),
                });
            }
            let dq: Vec<f64> = match &r.prev_target {
                Some(prev) => targets
                    .q_rad
                    .iter()
                    .zip(prev)
                    .map(|(a, b)| (a - b) / dt)
                    .collect(),
                None => vec![0.0; n],
            };
            set_targets(
                &mut self.phys.multibody_joints,
                &r.body.joint_handle,
                &r.model.joints,
                &self.cfg.servo,
                &targets.q_rad,
                &dq,
            );
            r.prev_target = Some(targets.q_rad.clone());
        }
        for side in 0..2 {
            self.apply_grip(side, targets.grip[side]);
        }
        self.apply_robot_pushes();
        self.apply_forces();
        self.phys.step();
        self.steps += 1;
        self.time_s = self.steps as f64 * dt;
        // Slip: a spring force above the grip limit opens the hand.
        let limit = self.cfg.grasp.grip_force_limit_n;
        let mut slipped = false;
        if let Some(r) = self.robot.as_mut() {
            for side in 0..2 {
                if r.holds[side].is_some() && r.spring[side].0.norm() > limit {
                    r.holds[side] = None;
                    slipped = true;
                }
            }
        }
        if slipped {
            self.update_object_groups();
        }
        self.sensors = self.measure();
        // Fall rule (a physical one, not a posture limit): the waist tips more than 30°, or
        // the floor touches any robot link but a foot (a knee, a hand, the seat). A robot that
        // collapses ends on its knees or seat, so no height limit is needed; a deep squat to
        // reach a low grasp point is allowed.
        let floor_contact = self.robot.as_ref().is_some_and(|r| {
            r.body.link_colliders.iter().enumerate().any(|(l, cols)| {
                let foot = r.ankle_distal.iter().any(|d| d.contains(&l));
                !foot
                    && cols.iter().any(|c| {
                        self.phys
                            .narrow_phase
                            .contact_pair(*c, self.floor)
                            .is_some_and(|p| p.has_any_active_contact())
                    })
            })
        });
        if let Some(r) = self.robot.as_mut() {
            let waist = self.phys.bodies[r.body.link_body[0]].position();
            let up = waist.rotation * Vector::Z;
            if up.z < 30f64.to_radians().cos() || floor_contact {
                r.fell = true;
            }
        }
        Ok(())
    }
}
