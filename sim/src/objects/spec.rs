//! The object description: a kinematic part the robot may know, a physical part only the sim
//! reads, and the strategy the statics predict.

use nalgebra::{Isometry3, Matrix3, Vector3};

/// The carrying strategy that eqs. (13), (14) and (21) predict for an object.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Strategy {
    /// Light enough for the hands' force limit: eq. (21) holds below f_z,th.
    Lift,
    /// Slides before it tilts: eq. (14) is met before eq. (13).
    Push,
    /// Tilts before it slides: eq. (13) is met before eq. (14).
    Pivot,
    /// None of the three: too heavy to lift, and neither tilts nor slides within the push
    /// limit (the mission's clean failure, "still everywhere").
    Still,
}

/// A box of the object's shape, in the object frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectBox {
    /// Full sizes `[x depth, y width, z height]`, m.
    pub size_m: Vector3<f64>,
    /// Centre in the object frame, m.
    pub center_m: Vector3<f64>,
}

/// A named pair of hand points on the object's side faces, object frame.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspPair {
    /// Candidate name (`low`, `high`, ...).
    pub name: String,
    /// Point for the left hand, m (on the +y face).
    pub left_m: Vector3<f64>,
    /// Point for the right hand, m (on the -y face).
    pub right_m: Vector3<f64>,
}

impl GraspPair {
    /// The point for side `side` (`0` left, `1` right, as `robot_io::Side::index`).
    pub fn point(&self, side: usize) -> Vector3<f64> {
        if side == 0 { self.left_m } else { self.right_m }
    }
}

/// What the robot may know about an object: its shape, where it stands at the start and where
/// it can be grasped. No mass, centre of mass or friction.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectKinematics {
    /// Catalog name.
    pub name: String,
    /// One-line description.
    pub description: String,
    /// Object frame in the world at the start: origin on the floor under the footprint centre,
    /// x away from the robot.
    pub start_pose: Isometry3<f64>,
    /// The shape as boxes, object frame.
    pub boxes: Vec<ObjectBox>,
    /// Grasp candidates, object frame.
    pub grasp_points: Vec<GraspPair>,
}

/// Physical parameters. Only the sim reads them; they never cross the robot interface
/// (ground truth for tests and metrics only).
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectPhysics {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass offset from the centroid of the boxes' volume, object frame, m.
    pub com_offset_m: Vector3<f64>,
    /// Principal inertia about the CoM along the object axes, kg*m^2, if the file gives it;
    /// otherwise the boxes are taken as a uniform solid of the object's mass.
    pub inertia_kgm2: Option<Vector3<f64>>,
    /// Friction coefficient against the floor (for casters: the rolling-resistance coefficient).
    pub floor_friction: f64,
    /// Whether the object stands on casters (modelled as the low floor friction above).
    pub casters: bool,
    /// Scripted disturbances the world applies (the object file's `physical.disturbances`).
    pub disturbances: Vec<crate::disturbance::Disturbance>,
}

/// One catalog entry.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectSpec {
    /// What the robot may know.
    pub kinematic: ObjectKinematics,
    /// What only the sim knows.
    pub physical: ObjectPhysics,
    /// The statics' prediction (eqs. (13), (14), (21)).
    pub expected_strategy: Strategy,
}

impl ObjectSpec {
    /// Centroid of the boxes' volume, object frame, m.
    pub fn volume_centroid_m(&self) -> Vector3<f64> {
        let mut v = 0.0;
        let mut c = Vector3::zeros();
        for b in &self.kinematic.boxes {
            let vol = b.size_m.x * b.size_m.y * b.size_m.z;
            v += vol;
            c += vol * b.center_m;
        }
        if v > 0.0 { c / v } else { c }
    }

    /// Centre of mass, object frame, m.
    pub fn com_m(&self) -> Vector3<f64> {
        self.volume_centroid_m() + self.physical.com_offset_m
    }

    /// Inertia tensor about the CoM, object axes, kg*m^2.
    pub fn inertia_kgm2(&self) -> Matrix3<f64> {
        if let Some(p) = self.physical.inertia_kgm2 {
            return Matrix3::from_diagonal(&p);
        }
        let total_vol: f64 = self
            .kinematic
            .boxes
            .iter()
            .map(|b| b.size_m.x * b.size_m.y * b.size_m.z)
            .sum();
        let com = self.com_m();
        let mut inertia = Matrix3::zeros();
        for b in &self.kinematic.boxes {
            let s = b.size_m;
            let m = self.physical.mass_kg * s.x * s.y * s.z / total_vol;
            let own = Matrix3::from_diagonal(&Vector3::new(
                m * (s.y * s.y + s.z * s.z) / 12.0,
                m * (s.x * s.x + s.z * s.z) / 12.0,
                m * (s.x * s.x + s.y * s.y) / 12.0,
            ));
            let d = b.center_m - com;
            inertia += own + m * (Matrix3::identity() * d.norm_squared() - d * d.transpose());
        }
        inertia
    }
}
