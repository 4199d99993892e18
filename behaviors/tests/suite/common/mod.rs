//! Helpers shared by the behaviors tests: the project's HRP-2 model, its shipped strategies, and
//! seeded noise for synthetic sensor signals.

#![allow(dead_code)] // each test file uses a subset

use std::sync::Arc;

use haul_behaviors::model::RobotModel;

/// Path of the project's URDF.
pub fn urdf_path() -> String {
    format!("{}/../robots/hrp2/hrp2.urdf", env!("CARGO_MANIFEST_DIR"))
}

/// The project's HRP-2 model.
pub fn hrp2() -> Arc<RobotModel> {
    Arc::new(RobotModel::from_urdf_file(urdf_path()).expect("hrp2.urdf parses"))
}

/// Half-sitting (FACTS.md): legs (0, 0, -0.4538, 0.8727, -0.4189, 0), chest and head 0, right
/// arm (0.2618, -0.1745, 0, -0.5236, 0, 0, gripper 0.1), left arm mirrored (roll, yaw negated).
pub fn half_sitting(m: &RobotModel) -> Vec<f64> {
    let mut q = vec![0.0; m.dof()];
    let mut set = |name: &str, v: f64| q[m.joint_index(name).unwrap()] = v;
    for leg in ["RLEG", "LLEG"] {
        for (i, v) in [0.0, 0.0, -0.4538, 0.8727, -0.4189, 0.0].iter().enumerate() {
            set(&format!("{leg}_JOINT{i}"), *v);
        }
    }
    for (i, v) in [
        0.2618,
        -0.1745,
        0.0,
        -std::f64::consts::FRAC_PI_6,
        0.0,
        0.0,
        0.1,
    ]
    .iter()
    .enumerate()
    {
        set(&format!("RARM_JOINT{i}"), *v);
        let mirrored = if i == 1 || i == 2 || i == 4 { -v } else { *v };
        set(&format!("LARM_JOINT{i}"), mirrored);
    }
    q
}

/// The project's shipped strategies (`trees/strategies/`).
pub fn shipped_strategies() -> haul_behaviors::strategy::StrategySet {
    haul_behaviors::strategy::StrategySet::load_dir(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../trees/strategies"
    )))
    .unwrap()
}

/// Seeded uniform noise in [-a, a] (xorshift64*), so runs are reproducible.
pub struct Noise(pub u64);

impl Noise {
    /// The next sample in [-a, a].
    pub fn next(&mut self, a: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64;
        a * (2.0 * u - 1.0)
    }
}
