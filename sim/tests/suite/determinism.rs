//! Same seed and inputs give bit-identical states (issue 5), noise included; another seed gives
//! other noisy readings but the same physics.

use crate::common;
use haul_sim::{ChannelNoise, Disturbance, GripCommand, JointTargets, ObjectSource, World};
use nalgebra::Vector3;

fn run(seed: u64) -> (Vec<haul_sim::Sensors>, haul_sim::GroundTruth) {
    let mut cfg = common::config();
    cfg.seed = seed;
    cfg.noise.joint_q_rad = ChannelNoise {
        std_dev: 1e-4,
        bias: 0.0,
    };
    cfg.noise.force_n = ChannelNoise {
        std_dev: 0.5,
        bias: 0.1,
    };
    cfg.noise.gyro_rad_s = ChannelNoise {
        std_dev: 1e-3,
        bias: 0.0,
    };
    cfg.object = Some(ObjectSource::Spec(Box::new(common::test_box(3.0))));
    cfg.hold_object_at_start = true;
    let mut world = World::new(cfg).expect("world");
    world
        .add_disturbance(Disturbance::ObjectForce {
            start_s: 0.1,
            duration_s: 0.1,
            force_n: Vector3::new(5.0, 2.0, 0.0),
            point_object_m: Vector3::new(0.15, 0.0, 0.2),
        })
        .expect("disturbance");
    let q0 = world.initial_q_rad();
    let mut out = Vec::new();
    for k in 0..400 {
        let mut q = q0.clone();
        // Sway the chest a little so that every joint and contact moves.
        q[12] = 0.05 * (k as f64 * 0.01).sin();
        let grip = match k {
            0 => [GripCommand::Grasp; 2],
            300 => [GripCommand::Release, GripCommand::Keep],
            _ => [GripCommand::Keep; 2],
        };
        world.step(&JointTargets { q_rad: q, grip }).expect("step");
        out.push(world.sensors());
    }
    (out, world.ground_truth())
}

#[test]
fn same_seed_same_bits() {
    let (a, ga) = run(7);
    let (b, gb) = run(7);
    // PartialEq on f64 is bitwise-exact for non-NaN values: no tolerance.
    assert_eq!(a, b);
    assert_eq!(ga, gb);
    let (c, gc) = run(8);
    assert_ne!(a, c, "another seed draws other noise");
    // Noise is applied to readings only, never fed back: the physics is the same.
    assert_eq!(ga, gc);
}
