//! Cost of one 1 ms control period: the robot standing, and the robot holding a 20 kg box.
//! Real-time factor = 1 ms / (time per step). Results and settings: sim/README.md.

use criterion::{Criterion, criterion_group, criterion_main};
use haul_sim::{GripCommand, JointTargets, ObjectSource, World, WorldConfig};

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn box20() -> haul_sim::ObjectSpec {
    let text = "name: box20\ndescription: \"20 kg box held at its centre line\"\nexpected_strategy: push\nkinematic:\n  pose: { xyz: [0.45, 0.0, 0.0], rpy: [0, 0, 0] }\n  boxes:\n    - { size: [0.3, 0.3, 0.3], center: [0, 0, 0.15] }\n  grasp_points:\n    - { name: mid, left: [0.0, 0.15, 0.15], right: [0.0, -0.15, 0.15] }\nphysical:\n  mass_kg: 20.0\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.5\n";
    haul_sim::objects::parse_object(text, std::path::Path::new("box20.yaml")).expect("box")
}

fn bench(c: &mut Criterion) {
    let mut world = World::new(WorldConfig::for_workspace(&root())).expect("world");
    let targets = JointTargets {
        q_rad: world.initial_q_rad(),
        grip: [GripCommand::Keep; 2],
    };
    c.bench_function("standing_step_1ms", |b| {
        b.iter(|| world.step(&targets).expect("step"))
    });

    let mut cfg = WorldConfig::for_workspace(&root());
    cfg.object = Some(ObjectSource::Spec(Box::new(box20())));
    cfg.hold_object_at_start = true;
    let mut world = World::new(cfg).expect("world");
    let q = world.initial_q_rad();
    world
        .step(&JointTargets {
            q_rad: q.clone(),
            grip: [GripCommand::Grasp; 2],
        })
        .expect("grasp");
    let targets = JointTargets {
        q_rad: q,
        grip: [GripCommand::Keep; 2],
    };
    c.bench_function("holding_20kg_step_1ms", |b| {
        b.iter(|| world.step(&targets).expect("step"))
    });
    assert_eq!(world.held(), [true, true], "the box stayed in the hands");
}

criterion_group!(benches, bench);
criterion_main!(benches);
