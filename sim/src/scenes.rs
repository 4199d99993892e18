//! Benchmark scenes: the fixed situations whose step cost `benches/step.rs`,
//! `examples/step_cost.rs` and `benches/vs_mujoco/run.sh` (at the workspace root) measure.
//!
//! Every scene is the HRP-2 at a 1 ms period with the default solver settings of
//! [`WorldConfig`]; the targets are held (or, in [`Scene::Pushing20kg`], follow a fixed periodic
//! motion), so a scene runs for as long as it is stepped:
//!
//! * [`Scene::Standing`]: half-sitting, nothing else (MuJoCo's `hrp2_stand.xml`).
//! * [`Scene::BoxInFront`]: the same with a 20 kg, 0.3 m cube resting on the floor 0.45 m ahead
//!   (MuJoCo's `hrp2_stand_box20.xml`); the robot does not touch it.
//! * [`Scene::Holding20kg`]: that cube grasped by both hands, 0.80 m high, off the floor.
//! * [`Scene::Pushing20kg`]: both hands grip a 20 kg box standing on the floor (0.4 x 0.3 x
//!   0.9 m, floor friction 0.2, gripped at 0.80 m) and slide it back and forth, ±3 cm at 0.5 Hz:
//!   feet on the floor, a sliding box-floor contact reversing every second, and the grasp
//!   springs carrying the ~40 N push (the contact-rich case of issue 14).

use std::f64::consts::TAU;
use std::path::Path;

use nalgebra::Vector3;

use crate::config::{HOLD_POINT_M, ObjectSource, WorldConfig};
use crate::error::SimError;
use crate::io::{GripCommand, JointTargets};
use crate::objects::ObjectSpec;
use crate::robot::{half_sitting, start_base_pose};
use crate::world::World;

/// The 20 kg cube (0.3 m) of [`Scene::BoxInFront`] and [`Scene::Holding20kg`].
const BOX20: &str = "name: box20\ndescription: \"20 kg box held at its centre line\"\nexpected_strategy: push\nkinematic:\n  pose: { xyz: [0.45, 0.0, 0.0], rpy: [0, 0, 0] }\n  boxes:\n    - { size: [0.3, 0.3, 0.3], center: [0, 0, 0.15] }\n  grasp_points:\n    - { name: mid, left: [0.0, 0.15, 0.15], right: [0.0, -0.15, 0.15] }\nphysical:\n  mass_kg: 20.0\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.5\n";

/// The box of [`Scene::Pushing20kg`]: gripped 0.03 m behind its near face at 0.80 m, the hold
/// height, so that it stands on the floor in the hands; near face 0.27 m ahead of the ankles
/// (clear of the knees). It slides before it tips (friction 0.2: 39 N at 0.8 m is 31 N m
/// against the 39 N m its weight holds it upright with, before the grasp's stiffness).
const PUSH_BOX20: &str = "name: push_box20\ndescription: \"20 kg box standing on the floor, slid back and forth\"\nexpected_strategy: push\nkinematic:\n  pose: { xyz: [0.47, 0.0, 0.0], rpy: [0, 0, 0] }\n  boxes:\n    - { size: [0.4, 0.3, 0.9], center: [0, 0, 0.45] }\n  grasp_points:\n    - { name: mid, left: [-0.17, 0.15, 0.80], right: [-0.17, -0.15, 0.80] }\nphysical:\n  mass_kg: 20.0\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.2\n";

/// Hand motion of [`Scene::Pushing20kg`]: amplitude along x, m, and frequency, Hz.
const PUSH_AMPLITUDE_M: f64 = 0.03;
const PUSH_FREQUENCY_HZ: f64 = 0.5;

/// One benchmark scene (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scene {
    /// Half-sitting, alone.
    Standing,
    /// Half-sitting, a 20 kg cube resting 0.45 m ahead.
    BoxInFront,
    /// A 20 kg cube grasped by both hands, off the floor.
    Holding20kg,
    /// A 20 kg box on the floor, gripped and slid ±3 cm at 0.5 Hz.
    Pushing20kg,
}

impl Scene {
    /// Every scene, in the order the benchmarks report them.
    pub const ALL: [Scene; 4] = [
        Scene::Standing,
        Scene::BoxInFront,
        Scene::Holding20kg,
        Scene::Pushing20kg,
    ];

    /// The scene's name on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Scene::Standing => "standing",
            Scene::BoxInFront => "box_in_front",
            Scene::Holding20kg => "holding_20kg",
            Scene::Pushing20kg => "pushing_20kg",
        }
    }

    /// The scene called `name` ([`Scene::name`]).
    pub fn from_name(name: &str) -> Option<Scene> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Builds the scene's world from the workspace at `root` (`robots/`, `objects/`). For the
    /// scenes with a grasp, the first step (the grasp command) is taken here.
    pub fn build(self, root: &Path) -> Result<SceneRun, SimError> {
        let mut cfg = WorldConfig::for_workspace(root);
        let object = match self {
            Scene::Standing => None,
            Scene::BoxInFront | Scene::Holding20kg => Some(BOX20),
            Scene::Pushing20kg => Some(PUSH_BOX20),
        };
        if let Some(text) = object {
            let spec: ObjectSpec = crate::objects::parse_object(text, Path::new("scene.yaml"))?;
            cfg.object = Some(ObjectSource::Spec(Box::new(spec)));
        }
        let grasp = matches!(self, Scene::Holding20kg | Scene::Pushing20kg);
        cfg.hold_object_at_start = grasp;
        let world = World::new(cfg)?;
        let q0 = world.initial_q_rad();
        let swing = if self == Scene::Pushing20kg {
            Some(push_swing(&world, &q0)?)
        } else {
            None
        };
        let mut run = SceneRun {
            scene: self,
            targets: JointTargets {
                q_rad: q0.clone(),
                grip: [GripCommand::Keep; 2],
            },
            q0,
            swing,
            object_x_range: (f64::INFINITY, f64::NEG_INFINITY),
            world,
        };
        if grasp {
            run.targets.grip = [GripCommand::Grasp; 2];
            run.step()?;
            run.targets.grip = [GripCommand::Keep; 2];
        }
        Ok(run)
    }
}

/// Joint targets with the hands 3 cm forward and 3 cm back of the hold point.
fn push_swing(world: &World, q0: &[f64]) -> Result<[Vec<f64>; 2], SimError> {
    let (Some(r), Some(spec)) = (world.robot.as_ref(), world.object_spec()) else {
        return Err(SimError::Input {
            message: "the pushing scene needs the robot and its box".into(),
        });
    };
    let pair = &spec.kinematic.grasp_points[0];
    let base = start_base_pose(&r.model, &half_sitting(&r.model));
    let at = |dx: f64| {
        let hold = Vector3::from(HOLD_POINT_M) + Vector3::new(dx, 0.0, 0.0);
        crate::robot::reach::reach_pair(&r.model, &base, q0, &r.grasp_frame, pair, &hold)
    };
    Ok([at(PUSH_AMPLITUDE_M)?, at(-PUSH_AMPLITUDE_M)?])
}

/// A scene being run: its world and its targets.
pub struct SceneRun {
    scene: Scene,
    /// The world (for ground truth after a run).
    pub world: World,
    targets: JointTargets,
    q0: Vec<f64>,
    /// Pushing only: the targets at the forward and the backward extreme.
    swing: Option<[Vec<f64>; 2]>,
    /// Lowest and highest x of the object seen by [`SceneRun::check`]'s samples, m.
    object_x_range: (f64, f64),
}

impl SceneRun {
    /// The scene.
    pub fn scene(&self) -> Scene {
        self.scene
    }

    /// One 1 ms step with the scene's targets.
    pub fn step(&mut self) -> Result<(), SimError> {
        if let Some([fwd, back]) = &self.swing {
            let s = (TAU * PUSH_FREQUENCY_HZ * self.world.time_s()).sin();
            let (to, w) = if s >= 0.0 { (fwd, s) } else { (back, -s) };
            for ((q, a), b) in self.targets.q_rad.iter_mut().zip(&self.q0).zip(to) {
                *q = a + w * (b - a);
            }
        }
        self.world.step(&self.targets)
    }

    /// Records the object's x (call now and then while running; [`SceneRun::check`] uses it).
    pub fn sample(&mut self) {
        if let Some(o) = self.world.ground_truth().object {
            let x = o.pose.translation.x;
            self.object_x_range = (self.object_x_range.0.min(x), self.object_x_range.1.max(x));
        }
    }

    /// The span of the object's x over the samples, m (0 before two samples or without an
    /// object).
    pub fn object_x_span_m(&self) -> f64 {
        (self.object_x_range.1 - self.object_x_range.0).max(0.0)
    }

    /// That the scene stayed what it is meant to be: the robot standing, the object held where
    /// it is held, and, pushing, the box slid back and forth (its x spanned at least 4 cm of
    /// the 6 cm the hands swing, over the samples taken, once 1.5 s have run: a forward and a
    /// backward extreme) without tipping (tilt under 0.05 rad).
    pub fn check(&self) -> Result<(), String> {
        let truth = self.world.ground_truth();
        if truth.fell {
            return Err(format!("{}: the robot fell", self.scene.name()));
        }
        let held = self.world.held();
        match self.scene {
            Scene::Standing | Scene::BoxInFront => Ok(()),
            Scene::Holding20kg if held != [true, true] => {
                Err(format!("holding_20kg: held {held:?}"))
            }
            Scene::Holding20kg => Ok(()),
            Scene::Pushing20kg => {
                let span = self.object_x_range.1 - self.object_x_range.0;
                if held != [true, true] {
                    Err(format!("pushing_20kg: held {held:?}"))
                } else if let Some(o) = truth.object.as_ref().filter(|o| o.tilt_rad > 0.05) {
                    Err(format!(
                        "pushing_20kg: the box tilted {:.3} rad",
                        o.tilt_rad
                    ))
                } else if self.world.time_s() >= 1.5 && span.is_finite() && span < 0.04 {
                    Err(format!("pushing_20kg: the box moved {span:.4} m only"))
                } else {
                    Ok(())
                }
            }
        }
    }
}
