//! Measuring: the robot's own sensors ([`World::measure`], noise included) and the ground truth
//! for tests and metrics ([`World::ground_truth`]).

use nalgebra::{Point3, UnitQuaternion, Vector3};

use crate::contacts::forces_on;
use crate::convert::{from_na, pose_to_na, to_na};
use crate::io::{FloorContact, GroundTruth, ImuReading, ObjectTruth, Sensors, Wrench};
use crate::world::{GRAVITY_M_S2, World};

impl World {
    /// Reads every sensor now, adds the configured noise, and updates the IMU's velocity memory.
    pub(crate) fn measure(&mut self) -> Sensors {
        let n = self.robot.as_ref().map_or(0, |r| r.model.joints.len());
        let mut s = Sensors {
            time_s: self.time_s,
            q_rad: vec![0.0; n],
            dq_rad_s: vec![0.0; n],
            wrist: [Wrench::default(); 2],
            ankle: [Wrench::default(); 2],
            imu: self.sensors.imu,
            holding: self.held(),
        };
        let Some(r) = self.robot.as_ref() else {
            return s;
        };
        for (i, h) in r.body.joint_handle.iter().enumerate() {
            if let Some((mb, id)) = self.phys.multibody_joints.get(*h)
                && let Some(link) = mb.link(id)
            {
                s.q_rad[i] = link.joint.coords()[3];
                s.dq_rad_s[i] = mb.joint_velocity(link)[0];
            }
        }
        let sensor_wrench =
            |frame: &crate::robot::FrameSpec, links: &[usize], spring: Option<usize>| {
                let pose = pose_to_na(self.phys.bodies[r.body.link_body[frame.link]].position())
                    * frame.origin;
                let (f, t) = self.external_wrench(links, &pose.translation.vector, spring);
                let inv = pose.rotation.inverse();
                Wrench {
                    force_n: inv * f,
                    torque_nm: inv * t,
                }
            };
        for side in 0..2 {
            s.wrist[side] = sensor_wrench(&r.wrist_frame[side], &r.wrist_distal[side], Some(side));
            s.ankle[side] = sensor_wrench(&r.ankle_frame[side], &r.ankle_distal[side], None);
        }
        let rb = &self.phys.bodies[r.body.link_body[r.imu_frame.link]];
        let pose = pose_to_na(rb.position()) * r.imu_frame.origin;
        let vel = to_na(rb.velocity_at_point(from_na(&pose.translation.vector)));
        let acc = (vel - r.imu_prev_vel) / self.cfg.control_period_s;
        let inv = pose.rotation.inverse();
        let imu = ImuReading {
            orientation: pose.rotation,
            gyro_rad_s: inv * to_na(rb.angvel()),
            accel_m_s2: inv * (acc + Vector3::new(0.0, 0.0, GRAVITY_M_S2)),
        };
        s.imu = imu;
        if let Some(rm) = self.robot.as_mut() {
            rm.imu_prev_vel = vel;
        }
        // Noise last, so the exact values above do not depend on it.
        let nz = self.cfg.noise;
        let rng = &mut self.rng;
        for q in s.q_rad.iter_mut() {
            *q = rng.apply(*q, &nz.joint_q_rad);
        }
        for dq in s.dq_rad_s.iter_mut() {
            *dq = rng.apply(*dq, &nz.joint_dq_rad_s);
        }
        for w in s.wrist.iter_mut().chain(s.ankle.iter_mut()) {
            w.force_n = rng.apply3(w.force_n, &nz.force_n);
            w.torque_nm = rng.apply3(w.torque_nm, &nz.torque_nm);
        }
        for w in s.wrist.iter_mut() {
            w.force_n = rng.apply3(w.force_n, &nz.wrist_force_n);
            w.torque_nm = rng.apply3(w.torque_nm, &nz.wrist_torque_nm);
        }
        for w in s.ankle.iter_mut() {
            w.force_n = rng.apply3(w.force_n, &nz.ankle_force_n);
            w.torque_nm = rng.apply3(w.torque_nm, &nz.ankle_torque_nm);
        }
        s.imu.gyro_rad_s = rng.apply3(s.imu.gyro_rad_s, &nz.gyro_rad_s);
        s.imu.accel_m_s2 = rng.apply3(s.imu.accel_m_s2, &nz.accel_m_s2);
        if !nz.orientation_rad.is_off() {
            let axis = Vector3::new(rng.gaussian(), rng.gaussian(), rng.gaussian());
            let angle = rng.apply(0.0, &nz.orientation_rad);
            if axis.norm() > 1e-12 {
                s.imu.orientation =
                    UnitQuaternion::from_scaled_axis(axis.normalize() * angle) * s.imu.orientation;
            }
        }
        s
    }

    /// Ground truth: waist, CoM, ZMP from contact forces, foot forces, fall flag, object state.
    /// For tests and metrics only: a controller must not read it.
    pub fn ground_truth(&self) -> GroundTruth {
        let h = self.cfg.control_period_s / self.cfg.substeps as f64;
        let mut gt = GroundTruth {
            time_s: self.time_s,
            waist: nalgebra::Isometry3::identity(),
            com_m: Vector3::zeros(),
            zmp_m: None,
            foot_force_n: [Vector3::zeros(); 2],
            fell: false,
            object: None,
        };
        if let Some(r) = self.robot.as_ref() {
            gt.waist = pose_to_na(self.phys.bodies[r.body.link_body[0]].position());
            gt.fell = r.fell;
            let mut m = 0.0;
            let mut c = Vector3::zeros();
            let bodies = r
                .body
                .link_body
                .iter()
                .chain(r.body.mounts.iter().map(|(b, _)| b));
            for b in bodies {
                let rb = &self.phys.bodies[*b];
                m += rb.mass();
                c += rb.mass() * to_na(rb.center_of_mass());
            }
            gt.com_m = c / m;
            let mut buf = Vec::new();
            for cols in &r.body.link_colliders {
                for col in cols {
                    forces_on(&self.phys, *col, h, &mut buf);
                }
            }
            let (mut fz, mut px, mut py) = (0.0, 0.0, 0.0);
            for cf in buf.iter().filter(|cf| cf.other == self.floor) {
                fz += cf.force_n.z;
                px += cf.point_m.x * cf.force_n.z;
                py += cf.point_m.y * cf.force_n.z;
            }
            if fz > 1e-6 {
                gt.zmp_m = Some(Vector3::new(px / fz, py / fz, 0.0));
            }
            for side in 0..2 {
                let mut b = Vec::new();
                for l in &r.ankle_distal[side] {
                    for col in &r.body.link_colliders[*l] {
                        forces_on(&self.phys, *col, h, &mut b);
                    }
                }
                gt.foot_force_n[side] = b.iter().map(|cf| cf.force_n).sum();
            }
        }
        if let Some(o) = self.object.as_ref() {
            let rb = &self.phys.bodies[o.body];
            let pose = pose_to_na(rb.position());
            let mut buf = Vec::new();
            for col in &o.colliders {
                forces_on(&self.phys, *col, h, &mut buf);
            }
            let mut floor = FloorContact::default();
            for cf in buf.iter().filter(|cf| cf.other == self.floor) {
                floor.points += 1;
                floor.normal_force_n += cf.force_n.z;
                floor.friction_force_n += Vector3::new(cf.force_n.x, cf.force_n.y, 0.0);
            }
            let mut lowest = f64::INFINITY;
            for b in &o.spec.kinematic.boxes {
                for k in 0..8 {
                    let sx = if k & 1 == 0 { -0.5 } else { 0.5 };
                    let sy = if k & 2 == 0 { -0.5 } else { 0.5 };
                    let sz = if k & 4 == 0 { -0.5 } else { 0.5 };
                    let corner = b.center_m + b.size_m.component_mul(&Vector3::new(sx, sy, sz));
                    lowest = lowest.min((pose * Point3::from(corner)).z);
                }
            }
            let up = pose.rotation * Vector3::z();
            gt.object = Some(ObjectTruth {
                pose,
                linvel_m_s: to_na(rb.linvel()),
                angvel_rad_s: to_na(rb.angvel()),
                tilt_rad: up.z.clamp(-1.0, 1.0).acos(),
                lowest_corner_z_m: lowest,
                floor,
                held: self.held(),
            });
        }
        gt
    }
}
