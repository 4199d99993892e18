//! The generator of the object pose sequence r_i(t) (eq. 1) from a strategy's motion primitives.
//!
//! [`MotionPlan::new`] turns a [`MotionSpec`], the object's kinematic model and its current pose
//! (world) into a list of timed segments; [`MotionPlan::sample`] is then a pure function of sim
//! time t. Nothing reads a clock: the start time is passed in.
//!
//! The pose is the pose of the object frame (origin on the floor under the footprint centre, see
//! [`crate::object_model`]), not of the unknown centre of mass: r(t) of eq. (1) is written for
//! the CoM, but only the shape is known, and a rigid motion is the same motion for every point.
//!
//! # Time profile
//! Each segment advances by the minimum-jerk fraction `s(τ) = 10τ³ − 15τ⁴ + 6τ⁵`, τ = elapsed /
//! duration: velocity and acceleration are zero at both ends, so consecutive segments join
//! with continuous velocity (quasi-static motion, as the controller expects); peak speed is
//! 1.875 × amount / duration at τ = 1/2. Rotations move along the exact arc about their line,
//! so a pivot edge or corner stays where it is throughout.

use super::error::StrategyError;
use super::primitive::{AxisSpec, HullFeature, MotionSpec, Step, TranslateFrame};
use crate::object_model::ObjectModel;
use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

/// Minimum-jerk progress fraction for τ in [0, 1] (clamped outside).
pub fn min_jerk(tau: f64) -> f64 {
    let t = tau.clamp(0.0, 1.0);
    t * t * t * (10.0 + t * (-15.0 + 6.0 * t))
}

/// Derivative of [`min_jerk`] with respect to τ: 30 τ² (1 − τ)², zero outside [0, 1].
pub fn min_jerk_rate(tau: f64) -> f64 {
    if !(0.0..=1.0).contains(&tau) {
        return 0.0;
    }
    30.0 * tau * tau * (1.0 - tau) * (1.0 - tau)
}

#[derive(Clone, Debug, PartialEq)]
enum Kind {
    /// Translation by a world vector, m.
    Translate(Vector3<f64>),
    /// Rotation about the world line through `pivot` along `axis`, by `angle` rad.
    Rotate {
        pivot: Point3<f64>,
        axis: Unit<Vector3<f64>>,
        angle: f64,
    },
    /// No motion.
    Hold,
}

#[derive(Clone, Debug, PartialEq)]
struct Segment {
    t_start_s: f64,
    duration_s: f64,
    start: Isometry3<f64>,
    kind: Kind,
    cycle: usize,
    step: usize,
}

impl Segment {
    fn pose_at(&self, fraction: f64) -> Isometry3<f64> {
        match &self.kind {
            Kind::Translate(d) => Translation3::from(d * fraction) * self.start,
            Kind::Rotate { pivot, axis, angle } => {
                let r = UnitQuaternion::from_axis_angle(axis, angle * fraction);
                Isometry3::rotation_wrt_point(r, *pivot) * self.start
            }
            Kind::Hold => self.start,
        }
    }

    /// Linear velocity of the object frame origin and angular velocity, world, m/s and rad/s,
    /// at progress τ (the pose at τ is `pose`).
    fn twist_at(&self, tau: f64, pose: &Isometry3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let rate = min_jerk_rate(tau) / self.duration_s;
        match &self.kind {
            Kind::Translate(d) => (d * rate, Vector3::zeros()),
            Kind::Rotate { pivot, axis, angle } => {
                let w = axis.into_inner() * (angle * rate);
                (w.cross(&(pose.translation.vector - pivot.coords)), w)
            }
            Kind::Hold => (Vector3::zeros(), Vector3::zeros()),
        }
    }
}

/// One sample of r_i(t).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseSample {
    /// Target pose of the object frame in the world.
    pub pose: Isometry3<f64>,
    /// Cycle index (0-based) of the segment in progress (the last one once done).
    pub cycle: usize,
    /// Step index within the cycle (0-based).
    pub step: usize,
    /// Progress fraction of that step in [0, 1] (minimum-jerk profile applied).
    pub fraction: f64,
    /// Whether t is at or past the end of the motion.
    pub done: bool,
    /// Target linear velocity of the object frame origin, world, m/s (ṙ of eq. 1).
    pub linear_m_s: Vector3<f64>,
    /// Target angular velocity, world, rad/s.
    pub angular_rad_s: Vector3<f64>,
}

/// A timed object motion, ready to sample.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionPlan {
    t0_s: f64,
    start: Isometry3<f64>,
    segments: Vec<Segment>,
    end: Isometry3<f64>,
}

/// The yaw-only frame of a pose: rotation about world z that aligns x with the horizontal
/// projection of the object's x axis (or of its z axis when x is vertical, as after a 90° tumble).
pub fn heading_rotation(pose: &Isometry3<f64>) -> UnitQuaternion<f64> {
    let x = pose.rotation * Vector3::x();
    let z = pose.rotation * Vector3::z();
    let (hx, hy) = if x.x.hypot(x.y) > 1e-6 {
        (x.x, x.y)
    } else {
        (z.x, z.y)
    };
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), hy.atan2(hx))
}

/// A point on a hull feature and its own direction (edges), object frame.
fn feature_in_object(object: &ObjectModel, f: HullFeature) -> (Point3<f64>, Option<Vector3<f64>>) {
    let edge = |e: crate::object_model::BottomEdge| (e.midpoint_m(), Some(e.axis));
    match f {
        HullFeature::FrontBottomEdge => edge(object.front_bottom_edge()),
        HullFeature::BackBottomEdge => edge(object.back_bottom_edge()),
        HullFeature::LeftBottomEdge => edge(object.left_bottom_edge()),
        HullFeature::RightBottomEdge => edge(object.right_bottom_edge()),
        HullFeature::LeftFrontCorner => (object.bottom_corner(true, true), None),
        HullFeature::RightFrontCorner => (object.bottom_corner(true, false), None),
        HullFeature::LeftBackCorner => (object.bottom_corner(false, true), None),
        HullFeature::RightBackCorner => (object.bottom_corner(false, false), None),
    }
}

impl MotionPlan {
    /// Plans `spec` for `object` starting from `start_pose` (world) at sim time `t0_s`.
    /// Hull features are taken from the object's shape in its own frame, so they follow the
    /// object wherever earlier steps have moved it.
    pub fn new(
        spec: &MotionSpec,
        object: &ObjectModel,
        start_pose: &Isometry3<f64>,
        t0_s: f64,
    ) -> Result<MotionPlan, StrategyError> {
        let origin = format!("motion of object `{}`", object.name());
        if !t0_s.is_finite() {
            return Err(StrategyError::new(
                &origin,
                format!("start time {t0_s} is not finite"),
            ));
        }
        let v = start_pose.to_homogeneous();
        if v.iter().any(|x| !x.is_finite()) {
            return Err(StrategyError::new(&origin, "start pose is not finite"));
        }
        let mut segments = Vec::with_capacity(spec.cycles * spec.steps.len());
        let mut pose = *start_pose;
        let mut t = t0_s;
        for cycle in 0..spec.cycles {
            for (step, s) in spec.steps.iter().enumerate() {
                let kind = match s {
                    Step::Translate(tr) => {
                        let d = Vector3::new(tr.by_m[0].get(), tr.by_m[1].get(), tr.by_m[2].get());
                        Kind::Translate(match tr.frame {
                            TranslateFrame::Heading => heading_rotation(&pose) * d,
                            TranslateFrame::World => d,
                            TranslateFrame::Object => pose.rotation * d,
                        })
                    }
                    Step::Raise(r) => Kind::Translate(Vector3::new(0.0, 0.0, r.dz_m.get())),
                    Step::Hold(_) => Kind::Hold,
                    // A carried walk moves the object with the robot; a walk to the stance
                    // leaves it where it is.
                    Step::Walk(w) if w.carries() => Kind::Translate(
                        heading_rotation(&pose) * Vector3::new(w.by_m[0], w.by_m[1], 0.0),
                    ),
                    Step::Walk(_) => Kind::Hold,
                    Step::Rotate(r) => {
                        let (p_obj, edge_dir) = feature_in_object(object, r.about);
                        let axis_world = match (r.axis, edge_dir) {
                            (AxisSpec::Edge, Some(d)) => pose.rotation * d,
                            (AxisSpec::Edge, None) => {
                                return Err(StrategyError::new(
                                    &origin,
                                    format!("cycle {cycle} step {step}: corner has no edge axis"),
                                ));
                            }
                            (AxisSpec::Vertical, _) => Vector3::z(),
                            (AxisSpec::Object(a), _) => pose.rotation * Vector3::from(a),
                        };
                        Kind::Rotate {
                            pivot: pose * p_obj,
                            axis: Unit::new_normalize(axis_world),
                            angle: r.angle_rad,
                        }
                    }
                };
                let seg = Segment {
                    t_start_s: t,
                    duration_s: s.duration_s(),
                    start: pose,
                    kind,
                    cycle,
                    step,
                };
                pose = seg.pose_at(1.0);
                t += seg.duration_s;
                segments.push(seg);
            }
        }
        Ok(MotionPlan {
            t0_s,
            start: *start_pose,
            segments,
            end: pose,
        })
    }

    /// Sim time at which the motion starts, s.
    pub fn start_time_s(&self) -> f64 {
        self.t0_s
    }

    /// Sim time at which the motion ends, s.
    pub fn end_time_s(&self) -> f64 {
        self.segments
            .last()
            .map_or(self.t0_s, |s| s.t_start_s + s.duration_s)
    }

    /// The final target pose.
    pub fn end_pose(&self) -> Isometry3<f64> {
        self.end
    }

    /// The target pose at sim time `t_s`: the start pose before the start, the end pose after
    /// the end. A non-finite `t_s` is treated as "before the start".
    pub fn sample(&self, t_s: f64) -> PoseSample {
        let first = PoseSample {
            pose: self.start,
            cycle: 0,
            step: 0,
            fraction: 0.0,
            done: false,
            linear_m_s: Vector3::zeros(),
            angular_rad_s: Vector3::zeros(),
        };
        if !t_s.is_finite() || t_s <= self.t0_s || self.segments.is_empty() {
            return first;
        }
        // Index of the last segment that has started.
        let i = self.segments.partition_point(|s| s.t_start_s <= t_s) - 1;
        let seg = &self.segments[i];
        let tau = (t_s - seg.t_start_s) / seg.duration_s;
        let done = i + 1 == self.segments.len() && tau >= 1.0;
        let fraction = min_jerk(tau);
        let pose = if done {
            self.end
        } else {
            seg.pose_at(fraction)
        };
        let (linear_m_s, angular_rad_s) = if done {
            (Vector3::zeros(), Vector3::zeros())
        } else {
            seg.twist_at(tau, &pose)
        };
        PoseSample {
            pose,
            cycle: seg.cycle,
            step: seg.step,
            fraction,
            done,
            linear_m_s,
            angular_rad_s,
        }
    }
}

/// A pose as the 6-vector of eq. (1): `(x, y, z, α roll, β pitch, γ yaw)`, m and rad, with
/// `R = Rz(γ) Ry(β) Rx(α)`.
pub fn pose_vector(pose: &Isometry3<f64>) -> [f64; 6] {
    let (a, b, g) = pose.rotation.euler_angles();
    let p = pose.translation.vector;
    [p.x, p.y, p.z, a, b, g]
}
