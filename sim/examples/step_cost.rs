//! Cost of one 1 ms step, standing and holding a 20 kg box (the scenes of `benches/step.rs`),
//! robust to a loaded machine: the steps run in batches of 100 and the cheapest batch is kept.
//!
//! `cargo run -p haul-sim --release --example step_cost -- [--batches N] [--scene standing|holding]`
//! prints one JSON line: `standing_us` and `holding_20kg_us` (minimum over batches, per step) and
//! the medians; `--scene` runs one scene only (the other is reported as null).

use std::time::Instant;

use haul_sim::{GripCommand, JointTargets, ObjectSource, World, WorldConfig};

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn box20() -> haul_sim::ObjectSpec {
    let text = "name: box20\ndescription: \"20 kg box held at its centre line\"\nexpected_strategy: push\nkinematic:\n  pose: { xyz: [0.45, 0.0, 0.0], rpy: [0, 0, 0] }\n  boxes:\n    - { size: [0.3, 0.3, 0.3], center: [0, 0, 0.15] }\n  grasp_points:\n    - { name: mid, left: [0.0, 0.15, 0.15], right: [0.0, -0.15, 0.15] }\nphysical:\n  mass_kg: 20.0\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.5\n";
    haul_sim::objects::parse_object(text, std::path::Path::new("box20.yaml")).expect("box")
}

/// (min, median) µs per step over `batches` batches of 100 steps.
fn measure(world: &mut World, targets: &JointTargets, batches: usize) -> (f64, f64) {
    let mut per_step: Vec<f64> = (0..batches)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..100 {
                world.step(targets).expect("step");
            }
            t.elapsed().as_secs_f64() * 1.0e6 / 100.0
        })
        .collect();
    per_step.sort_by(f64::total_cmp);
    (per_step[0], per_step[per_step.len() / 2])
}

fn main() {
    let mut batches = 100;
    let mut scene = String::from("both");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--batches" => {
                batches = args
                    .next()
                    .and_then(|v| v.parse().ok())
                    .filter(|&b| b > 0)
                    .expect("--batches needs a positive integer");
            }
            "--scene" => scene = args.next().expect("--scene needs standing or holding"),
            _ => panic!("unknown argument {a}"),
        }
    }
    assert!(
        ["both", "standing", "holding"].contains(&scene.as_str()),
        "--scene must be standing or holding"
    );
    let fmt =
        |r: Option<(f64, f64)>| r.map(|(min, med)| (format!("{min:.1}"), format!("{med:.1}")));
    let none = || ("null".to_string(), "null".to_string());

    let standing = (scene != "holding").then(|| {
        let mut world = World::new(WorldConfig::for_workspace(&root())).expect("world");
        let targets = JointTargets {
            q_rad: world.initial_q_rad(),
            grip: [GripCommand::Keep; 2],
        };
        measure(&mut world, &targets, batches)
    });
    let holding = (scene != "standing").then(|| holding(batches));
    let (s_min, s_med) = fmt(standing).unwrap_or_else(none);
    let (h_min, h_med) = fmt(holding).unwrap_or_else(none);
    println!(
        "{{\"standing_us\": {s_min}, \"standing_median_us\": {s_med}, \"holding_20kg_us\": {h_min}, \"holding_20kg_median_us\": {h_med}}}"
    );
}

/// The holding scene: (min, median) µs per step.
fn holding(batches: usize) -> (f64, f64) {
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
    let result = measure(&mut world, &targets, batches);
    assert_eq!(world.held(), [true, true], "the box stayed in the hands");
    result
}
