//! How to build a world: robot description, object, control period, solver, seed and noise.

use std::path::{Path, PathBuf};

use crate::error::SimError;
use crate::grasp::GraspConfig;
use crate::noise::SensorNoise;
use crate::objects::ObjectSpec;
use crate::robot::ServoGains;

/// Which object to put in front of the robot.
#[derive(Clone, Debug, PartialEq)]
pub enum ObjectSource {
    /// A catalog entry by name (`objects/NAME.yaml`, in [`WorldConfig::objects_dir`]).
    Catalog(String),
    /// An object file by path.
    File(PathBuf),
    /// An already-parsed description.
    Spec(Box<ObjectSpec>),
}

/// Everything [`crate::World::new`] needs.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldConfig {
    /// The robot's URDF; `None` builds a world with the floor and the object only (catalog tests).
    pub urdf_path: Option<PathBuf>,
    /// The object, if any.
    pub object: Option<ObjectSource>,
    /// Directory of the object catalog.
    pub objects_dir: PathBuf,
    /// Control period, s: one [`crate::World::step`] advances time by this much (1 ms default).
    pub control_period_s: f64,
    /// Solver substeps per control period (1: PGS sweeps are cheap next to a mass-matrix
    /// rebuild, issue 5).
    pub substeps: usize,
    /// PGS iterations per substep.
    pub pgs_iterations: usize,
    /// Seed of the sensor noise.
    pub seed: u64,
    /// Sensor noise and bias (off by default).
    pub noise: SensorNoise,
    /// Servo gains.
    pub servo: ServoGains,
    /// Grasp settings.
    pub grasp: GraspConfig,
    /// Start with the object in the hands: the arms reach its first grasp pair placed at
    /// [`HOLD_POINT_M`] and the object floats there until the first step's grasp commands
    /// (for the `stand` example and the holding benchmark).
    pub hold_object_at_start: bool,
}

/// Where the midpoint of the first grasp pair goes when the object starts in the hands, world, m:
/// 0.30 m ahead of the ankles and 0.80 m high, within the arms' reach at half-sitting.
pub const HOLD_POINT_M: [f64; 3] = [0.30, 0.0, 0.80];

impl WorldConfig {
    /// Defaults for the robot in `urdf_path`, no object, the catalog at `objects/` under the
    /// current directory.
    pub fn new(urdf_path: impl Into<PathBuf>) -> Self {
        WorldConfig {
            urdf_path: Some(urdf_path.into()),
            ..Self::objects_only()
        }
    }

    /// Defaults for the workspace at `root`: `root/robots/hrp2/hrp2.urdf`, `root/objects/`.
    pub fn for_workspace(root: &Path) -> Self {
        WorldConfig {
            urdf_path: Some(root.join("robots/hrp2/hrp2.urdf")),
            objects_dir: root.join("objects"),
            ..Self::objects_only()
        }
    }

    /// A world without the robot: floor and object only.
    pub fn objects_only() -> Self {
        WorldConfig {
            urdf_path: None,
            object: None,
            objects_dir: PathBuf::from("objects"),
            control_period_s: 0.001,
            substeps: 1,
            pgs_iterations: 4,
            seed: 0,
            noise: SensorNoise::default(),
            servo: ServoGains::default(),
            grasp: GraspConfig::default(),
            hold_object_at_start: false,
        }
    }

    /// Sets the object to a catalog entry.
    pub fn with_catalog_object(mut self, name: &str) -> Self {
        self.object = Some(ObjectSource::Catalog(name.to_string()));
        self
    }

    /// Checks ranges.
    pub fn validate(&self) -> Result<(), SimError> {
        let dt = self.control_period_s;
        if !(dt.is_finite() && dt > 0.0 && dt <= 0.01) {
            return Err(SimError::Config {
                message: format!("control_period_s must be in (0, 0.01] s, got {dt}"),
            });
        }
        if self.substeps == 0
            || self.substeps > 16
            || self.pgs_iterations == 0
            || self.pgs_iterations > 64
        {
            return Err(SimError::Config {
                message: format!(
                    "substeps must be 1..=16 and pgs_iterations 1..=64, got {} and {}",
                    self.substeps, self.pgs_iterations
                ),
            });
        }
        self.servo.validate()?;
        self.grasp.validate()
    }
}
