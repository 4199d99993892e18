//! Foot damping control: each supporting foot's measured centre of pressure is driven towards
//! where the gait wants it by turning the foot's commanded orientation (roll, pitch), as
//! hrpsys-base's Stabilizer does on position-controlled HRP-2 (Kajita et al., IROS 2010,
//! "Biped walking stabilization based on linear inverted pendulum tracking", damping control).
//!
//! Per supporting foot `i`, with `c_i` its measured centre of pressure (world floor, from its
//! sole F/T), `d_i` the desired one and `F_z,i` its load, the torque error about the sole is
//! `τ_err = (F_z e_y, −F_z e_x)`, `e = c_i − d_i`, and the foot's tilt command follows
//!
//! `dθ/dt = τ_err / D − θ / T_r`,
//!
//! so the ankle yields to the torque it should not feel (a CoP too far forward lifts the toes,
//! which moves it back) and returns to flat with time constant `T_r` when there is no error.
//! Rotation about world x is roll, about y pitch; a positive pitch turns the toes down.
//!
//! Desired CoP: in single support the gait's ZMP reference (the whole robot stands on that
//! foot); in double support the reference clamped into each foot's support rectangle (a foot
//! cannot hold a CoP outside itself; the share between the feet is left to the gait).

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector2, Vector3};

use crate::control::sensor_wrench::wrench_to_world;
use crate::robot_io::Wrench;

/// Settings of the stabilizer. `Default`: on, D = 400 N·m·s/rad, T_r = 0.5 s, |θ| ≤ 0.06 rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StabilizerParams {
    /// Whether the stabilizer acts (off: feet are commanded flat, for comparison).
    pub on: bool,
    /// Damping `D`, N·m·s/rad: a 1 cm CoP error under the robot's 570 N turns the foot at
    /// 5.7 / D rad/s.
    pub damping_nms_rad: f64,
    /// Return-to-flat time constant `T_r`, s.
    pub relax_s: f64,
    /// Largest tilt per axis, rad.
    pub max_tilt_rad: f64,
    /// A foot's support rectangle in its sole frame, m: (x min, x max) and (y min, y max) for
    /// the left foot (mirrored for the right). Default: FACTS.md's conservative polygon,
    /// x in [−0.08, 0.11], y in [−0.045, 0.07] (left).
    pub support_x_m: (f64, f64),
    /// See `support_x_m`.
    pub support_y_left_m: (f64, f64),
    /// Below this load, N, a foot is not stabilised (it is about to lift or to land).
    pub min_load_n: f64,
    /// Whether it also acts in double support (each foot towards the reference clamped into
    /// its sole).
    pub double_support: bool,
}

impl Default for StabilizerParams {
    fn default() -> Self {
        StabilizerParams {
            on: false,
            damping_nms_rad: 2000.0,
            relax_s: 0.5,
            max_tilt_rad: 0.06,
            support_x_m: (-0.08, 0.11),
            support_y_left_m: (-0.045, 0.07),
            min_load_n: 50.0,
            double_support: false,
        }
    }
}

/// The stabilizer's state: each foot's tilt command, `[left, right]`, (roll, pitch) rad.
#[derive(Clone, Debug, Default)]
pub struct Stabilizer {
    params: StabilizerParams,
    tilt_rad: [Vector2<f64>; 2],
}

/// A foot's centre of pressure on the floor `z = 0`, world, m, and its load, N; `None` below
/// `min_load_n`.
pub fn foot_cop(
    reading: &Wrench,
    sensor_pose: &Isometry3<f64>,
    min_load_n: f64,
) -> Option<(Vector2<f64>, f64)> {
    let w = wrench_to_world(reading, sensor_pose, &Vector3::zeros());
    (w.force.z > min_load_n).then(|| {
        (
            Vector2::new(-w.torque.y / w.force.z, w.torque.x / w.force.z),
            w.force.z,
        )
    })
}

impl Stabilizer {
    /// A stabilizer with `params`, feet flat.
    pub fn new(params: StabilizerParams) -> Self {
        Stabilizer {
            params,
            tilt_rad: [Vector2::zeros(); 2],
        }
    }

    /// The settings in use.
    pub fn params(&self) -> &StabilizerParams {
        &self.params
    }

    /// Turns it on or off (off resets the tilts to flat).
    pub fn set_on(&mut self, on: bool) {
        self.params.on = on;
        if !on {
            self.tilt_rad = [Vector2::zeros(); 2];
        }
    }

    /// Present tilt commands, `[left, right]`, (roll, pitch) rad.
    pub fn tilt_rad(&self) -> [Vector2<f64>; 2] {
        self.tilt_rad
    }

    /// `zmp_ref_m` clamped into foot `i`'s support rectangle (`feet[i]` its planned sole).
    fn clamp_into(
        &self,
        i: usize,
        foot: &Isometry3<f64>,
        zmp_ref_m: &Vector2<f64>,
    ) -> Vector2<f64> {
        let local = foot.inverse_transform_point(&Point3::new(
            zmp_ref_m.x,
            zmp_ref_m.y,
            foot.translation.z,
        ));
        let (x0, x1) = self.params.support_x_m;
        let (y0, y1) = if i == 0 {
            self.params.support_y_left_m
        } else {
            (
                -self.params.support_y_left_m.1,
                -self.params.support_y_left_m.0,
            )
        };
        let p = foot.transform_point(&Point3::new(
            local.x.clamp(x0, x1),
            local.y.clamp(y0, y1),
            0.0,
        ));
        Vector2::new(p.x, p.y)
    }

    /// One period of `dt_s`: updates the tilts from the sole readings (`readings`, at
    /// `sensor_poses` measured) for the feet in `supporting`, whose planned soles are `feet`,
    /// towards `zmp_ref_m`; returns `feet` turned by the tilts about their sole origins.
    pub fn update(
        &mut self,
        dt_s: f64,
        readings: &[Wrench; 2],
        sensor_poses: &[Isometry3<f64>; 2],
        supporting: [bool; 2],
        feet: &[Isometry3<f64>; 2],
        zmp_ref_m: &Vector2<f64>,
    ) -> [Isometry3<f64>; 2] {
        if !self.params.on {
            return *feet;
        }
        let single = supporting[0] != supporting[1];
        let mut out = *feet;
        for i in 0..2 {
            let decay = self.tilt_rad[i] * (dt_s / self.params.relax_s);
            let cop = (supporting[i] && (single || self.params.double_support))
                .then(|| foot_cop(&readings[i], &sensor_poses[i], self.params.min_load_n))
                .flatten();
            let rate = match cop {
                Some((c, fz)) => {
                    let d = if single {
                        *zmp_ref_m
                    } else {
                        self.clamp_into(i, &feet[i], zmp_ref_m)
                    };
                    let e = c - d;
                    Vector2::new(fz * e.y, -fz * e.x) / self.params.damping_nms_rad
                }
                None => Vector2::zeros(),
            };
            let m = self.params.max_tilt_rad;
            let t = self.tilt_rad[i] + rate * dt_s - decay;
            self.tilt_rad[i] = Vector2::new(t.x.clamp(-m, m), t.y.clamp(-m, m));
            let turn = UnitQuaternion::from_scaled_axis(Vector3::new(
                self.tilt_rad[i].x,
                self.tilt_rad[i].y,
                0.0,
            ));
            out[i] = Isometry3::from_parts(feet[i].translation, turn * feet[i].rotation);
        }
        out
    }
}
