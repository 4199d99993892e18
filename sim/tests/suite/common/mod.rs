//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

use haul_sim::{GripCommand, JointTargets, World, WorldConfig};

/// The workspace root (the sim crate's parent directory).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Default world config for the workspace.
pub fn config() -> WorldConfig {
    WorldConfig::for_workspace(&root())
}

/// Holds the current targets for `seconds`, returning the max joint tracking error seen after
/// `settle_s`.
pub fn hold(
    world: &mut World,
    q: &[f64],
    seconds: f64,
    settle_s: f64,
    grip: [GripCommand; 2],
) -> f64 {
    let steps = (seconds / world.control_period_s()).round() as usize;
    let mut max_err: f64 = 0.0;
    for k in 0..steps {
        let g = if k == 0 { grip } else { [GripCommand::Keep; 2] };
        world
            .step(&JointTargets {
                q_rad: q.to_vec(),
                grip: g,
            })
            .expect("valid targets");
        if world.time_s() >= settle_s {
            for (a, b) in world.sensors().q_rad.iter().zip(q) {
                max_err = max_err.max((a - b).abs());
            }
        }
    }
    max_err
}

/// A compact test box held at its centre line: `mass_kg`, 0.3 m cube, grasp pair `mid` through
/// the centre of mass (so the hands carry no torque from the weight).
pub fn test_box(mass_kg: f64) -> haul_sim::ObjectSpec {
    let text = format!(
        "name: test_box\ndescription: \"test box\"\nexpected_strategy: push\nkinematic:\n  pose: {{ xyz: [0.45, 0.0, 0.0], rpy: [0, 0, 0] }}\n  boxes:\n    - {{ size: [0.3, 0.3, 0.3], center: [0, 0, 0.15] }}\n  grasp_points:\n    - {{ name: mid, left: [0.0, 0.15, 0.15], right: [0.0, -0.15, 0.15] }}\nphysical:\n  mass_kg: {mass_kg}\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.5\n"
    );
    haul_sim::objects::parse_object(&text, std::path::Path::new("test_box.yaml")).expect("test box")
}
