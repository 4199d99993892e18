//! Base-state estimation from what the robot measures (paper Sec. III-D 3: "the hand pose is
//! calculated by the value of the IMU sensor attached to the root link and the encoder of each
//! joint").
//!
//! * Base orientation: the IMU orientation (world) composed with the IMU frame's orientation in
//!   the base, which the encoders give (the IMU sits in the chest, behind the chest joints):
//!   `R_B = R_IMU * (R_B_IMU)^T`.
//! * Base position: each supporting foot is assumed to stay where it was when it became a
//!   support (its *anchor*), so `p_B = p_anchor - R_B p_B_foot`; with both feet supporting, the
//!   two estimates are averaged.
//! * Anchors: at start, both soles are put on the floor (z = 0) with the world origin midway
//!   between them (the world-frame convention of [`crate::robot_io`]). A foot that becomes a
//!   support later is anchored where the current estimate puts it, made flat (roll and pitch
//!   removed, yaw and height kept).

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use super::error::ModelError;
use super::kinematic_state::KinematicState;
use super::robot_model::{FrameId, RobotModel};

/// Estimates the floating-base pose from IMU orientation, joint encoders and foot contact.
#[derive(Clone, Debug)]
pub struct BaseEstimator {
    /// Kinematics evaluated with the base at the identity (frames relative to the base).
    local: KinematicState,
    imu: FrameId,
    feet: [FrameId; 2],
    anchors: [Option<Isometry3<f64>>; 2],
    estimate: Isometry3<f64>,
    follow_yaw: bool,
}

fn flatten(pose: &Isometry3<f64>) -> Isometry3<f64> {
    let (_, _, yaw) = pose.rotation.euler_angles();
    Isometry3::from_parts(
        pose.translation,
        UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
    )
}

impl BaseEstimator {
    /// An estimator for `model` with the IMU frame `imu_frame` and the sole frames of the feet,
    /// `[left, right]` (for HRP-2: `"IMU"`, `["LLEG_FT", "RLEG_FT"]`).
    pub fn new(
        model: Arc<RobotModel>,
        imu_frame: &str,
        foot_frames: [&str; 2],
    ) -> Result<Self, ModelError> {
        let imu = model.frame_id(imu_frame)?;
        let feet = [
            model.frame_id(foot_frames[0])?,
            model.frame_id(foot_frames[1])?,
        ];
        Ok(BaseEstimator {
            local: KinematicState::new(model),
            imu,
            feet,
            anchors: [None, None],
            estimate: Isometry3::identity(),
            follow_yaw: false,
        })
    }

    /// Base orientation from the IMU and the encoders; also evaluates the base-relative
    /// kinematics for `q`.
    fn base_rotation(
        &mut self,
        q: &[f64],
        imu_orientation: &UnitQuaternion<f64>,
    ) -> Result<UnitQuaternion<f64>, ModelError> {
        if imu_orientation.coords.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::NonFinite {
                what: "IMU orientation",
            });
        }
        self.local.update(&Isometry3::identity(), q)?;
        let b_imu = self
            .local
            .frame_pose(self.imu)
            .ok_or(ModelError::UnknownFrame { name: "IMU".into() })?;
        Ok(imu_orientation * b_imu.rotation.inverse())
    }

    /// Start of a run: both feet on the floor, world origin on the floor midway between the
    /// soles. Anchors both feet and returns the base pose.
    pub fn start(
        &mut self,
        q: &[f64],
        imu_orientation: &UnitQuaternion<f64>,
    ) -> Result<Isometry3<f64>, ModelError> {
        let r_b = self.base_rotation(q, imu_orientation)?;
        let foot = |s: &Self, i: usize| s.local.frame_position(s.feet[i]).unwrap_or_default();
        let mid_b = (foot(self, 0) + foot(self, 1)) * 0.5;
        // Place the base so that the soles' midpoint lands on the world origin.
        let p_b = -(r_b * mid_b);
        self.estimate = Isometry3::from_parts(Translation3::from(p_b), r_b);
        for i in 0..2 {
            let f = self.estimate * self.local.frame_pose(self.feet[i]).unwrap_or_default();
            self.anchors[i] = Some(flatten(&f));
        }
        Ok(self.estimate)
    }

    /// Sets a foot's anchor explicitly (`side_index` 0 = left, 1 = right).
    pub fn set_anchor(
        &mut self,
        side_index: usize,
        pose: Isometry3<f64>,
    ) -> Result<(), ModelError> {
        if side_index > 1 {
            return Err(ModelError::WrongLength {
                what: "foot side index (0 or 1)",
                expected: 2,
                got: side_index,
            });
        }
        self.anchors[side_index] = Some(pose);
        Ok(())
    }

    /// Whether a supporting foot's anchor takes the measured yaw every update (off: the yaw it
    /// had when it came into support). See `control::gait::feet_on_estimate`.
    pub fn set_follow_yaw(&mut self, on: bool) {
        self.follow_yaw = on;
    }

    /// Current anchors of the feet, `[left, right]`; `None` while a foot is in the air.
    pub fn anchors(&self) -> [Option<Isometry3<f64>>; 2] {
        self.anchors
    }

    /// Kinematics of the last `q` given to [`BaseEstimator::start`] or [`BaseEstimator::update`],
    /// with the base at the identity: every frame relative to the base. Compose with
    /// [`BaseEstimator::estimate`] for world frames (no second forward kinematics needed).
    pub fn relative(&self) -> &KinematicState {
        &self.local
    }

    /// The latest estimate.
    pub fn estimate(&self) -> Isometry3<f64> {
        self.estimate
    }

    /// One estimate from the IMU orientation, the encoders `q` and which feet support the robot
    /// (`[left, right]`). At least one foot must support it.
    pub fn update(
        &mut self,
        q: &[f64],
        imu_orientation: &UnitQuaternion<f64>,
        support: [bool; 2],
    ) -> Result<Isometry3<f64>, ModelError> {
        if !support[0] && !support[1] {
            return Err(ModelError::WrongLength {
                what: "supporting feet",
                expected: 1,
                got: 0,
            });
        }
        let r_b = self.base_rotation(q, imu_orientation)?;
        let mut sum = Vector3::zeros();
        let mut count = 0.0;
        for (i, &supporting) in support.iter().enumerate() {
            if !supporting {
                self.anchors[i] = None;
            } else if let Some(anchor) = self.anchors[i] {
                let foot_b = self.local.frame_position(self.feet[i]).unwrap_or_default();
                sum += anchor.translation.vector - r_b * foot_b;
                count += 1.0;
            }
        }
        // Without an anchored support foot the position is held from the previous estimate.
        let p_b = if count > 0.0 {
            sum / count
        } else {
            self.estimate.translation.vector
        };
        self.estimate = Isometry3::from_parts(Translation3::from(p_b), r_b);
        // A foot newly in support is anchored where this estimate puts it, made flat; with
        // `follow_yaw`, a foot already in support keeps its position and takes the yaw the IMU
        // and the encoders measure (a foot that turns on the floor is seen turning).
        for (i, &supporting) in support.iter().enumerate() {
            if !supporting {
                continue;
            }
            if self.anchors[i].is_some() && !self.follow_yaw {
                continue;
            }
            let foot_b = self.local.frame_pose(self.feet[i]).unwrap_or_default();
            let measured = flatten(&(self.estimate * foot_b));
            match &mut self.anchors[i] {
                Some(anchor) => anchor.rotation = measured.rotation,
                None => self.anchors[i] = Some(measured),
            }
        }
        Ok(self.estimate)
    }
}
