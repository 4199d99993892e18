//! A pose reference over sim time: a hand's `ξ_ref(t)` (held, moved to a goal, or following
//! samples), or an object's target displacement `r_i(t)` for the motion-error detector.
//!
//! A pure function of sim time: the controller asks for the reference at `t` every period. Moves
//! use a minimum-jerk profile so that the reference's velocity and acceleration start and end at
//! zero (quasi-static for the impedance of eq. (27)); rotation is interpolated by slerp with the
//! same profile.

use nalgebra::{Isometry3, Translation3};

/// A sampled hand trajectory: `(sim time s, pose in world)` in increasing time.
pub type PoseSamples = Vec<(f64, Isometry3<f64>)>;

/// Where a pose reference comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum PoseReference {
    /// No target: the whole-body IK carries the hand along with the body.
    Free,
    /// Hold a fixed pose in the world.
    Hold(Isometry3<f64>),
    /// A minimum-jerk move from `from` at `start_s` to `to` at `start_s + duration_s`.
    Move {
        /// Pose at the start of the move.
        from: Isometry3<f64>,
        /// Goal pose.
        to: Isometry3<f64>,
        /// Sim time of the start, s.
        start_s: f64,
        /// Duration, s (> 0).
        duration_s: f64,
    },
    /// Piecewise minimum-jerk between samples; holds the last one afterwards and the first before.
    Samples(PoseSamples),
}

/// Minimum-jerk phase `10 s^3 - 15 s^4 + 6 s^5` for `s` clamped to [0, 1].
pub fn min_jerk(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
}

/// Interpolates two poses at phase `a` in [0, 1]: linear translation, slerp rotation.
pub fn interpolate(from: &Isometry3<f64>, to: &Isometry3<f64>, a: f64) -> Isometry3<f64> {
    let p = from.translation.vector.lerp(&to.translation.vector, a);
    let r = from
        .rotation
        .try_slerp(&to.rotation, a, 1e-9)
        .unwrap_or(if a < 0.5 { from.rotation } else { to.rotation });
    Isometry3::from_parts(Translation3::from(p), r)
}

impl PoseReference {
    /// The reference pose at sim time `time_s`; `None` for a free hand.
    pub fn at(&self, time_s: f64) -> Option<Isometry3<f64>> {
        match self {
            PoseReference::Free => None,
            PoseReference::Hold(p) => Some(*p),
            PoseReference::Move {
                from,
                to,
                start_s,
                duration_s,
            } => {
                let a = min_jerk((time_s - start_s) / duration_s);
                Some(interpolate(from, to, a))
            }
            PoseReference::Samples(samples) => {
                let first = samples.first()?;
                if time_s <= first.0 {
                    return Some(first.1);
                }
                let k = samples.partition_point(|(t, _)| *t <= time_s);
                if k >= samples.len() {
                    return samples.last().map(|s| s.1);
                }
                let (t0, p0) = samples[k - 1];
                let (t1, p1) = samples[k];
                Some(interpolate(&p0, &p1, min_jerk((time_s - t0) / (t1 - t0))))
            }
        }
    }

    /// The same reference with every pose left-multiplied by `by` (a reference expressed in a
    /// frame that moved by `by`, put back in the world).
    pub fn transformed(&self, by: &Isometry3<f64>) -> PoseReference {
        match self {
            PoseReference::Free => PoseReference::Free,
            PoseReference::Hold(p) => PoseReference::Hold(by * p),
            PoseReference::Move {
                from,
                to,
                start_s,
                duration_s,
            } => PoseReference::Move {
                from: by * from,
                to: by * to,
                start_s: *start_s,
                duration_s: *duration_s,
            },
            PoseReference::Samples(s) => {
                PoseReference::Samples(s.iter().map(|(t, p)| (*t, by * p)).collect())
            }
        }
    }

    /// Sim time at which the reference stops changing, s (`None` for free or held hands).
    pub fn end_s(&self) -> Option<f64> {
        match self {
            PoseReference::Free | PoseReference::Hold(_) => None,
            PoseReference::Move {
                start_s,
                duration_s,
                ..
            } => Some(start_s + duration_s),
            PoseReference::Samples(s) => s.last().map(|s| s.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{UnitQuaternion, Vector3};

    fn pose(x: f64, yaw: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(x, 0.0, 0.0),
            UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
        )
    }

    #[test]
    fn min_jerk_move_starts_ends_and_passes_midpoint() {
        let r = PoseReference::Move {
            from: pose(0.0, 0.0),
            to: pose(0.2, 0.4),
            start_s: 1.0,
            duration_s: 2.0,
        };
        let at = |t| r.at(t).unwrap();
        assert_eq!(at(0.5).translation.vector, Vector3::zeros());
        assert!((at(3.5).translation.x - 0.2).abs() < 1e-12);
        // Minimum jerk is symmetric: half way in time is half way in space.
        assert!((at(2.0).translation.x - 0.1).abs() < 1e-12);
        assert!((at(2.0).rotation.euler_angles().2 - 0.2).abs() < 1e-12);
        assert_eq!(r.end_s(), Some(3.0));
    }

    #[test]
    fn samples_hold_their_ends_and_hit_each_sample() {
        let r = PoseReference::Samples(vec![(1.0, pose(0.0, 0.0)), (2.0, pose(0.1, 0.0))]);
        assert_eq!(r.at(0.0).unwrap().translation.x, 0.0);
        assert!((r.at(2.0).unwrap().translation.x - 0.1).abs() < 1e-12);
        assert!((r.at(5.0).unwrap().translation.x - 0.1).abs() < 1e-12);
        assert!(PoseReference::Free.at(0.0).is_none());
        assert!(PoseReference::Samples(vec![]).at(0.0).is_none());
    }
}
