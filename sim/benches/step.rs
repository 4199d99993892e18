//! Cost of one 1 ms step in each benchmark scene of [`haul_sim::scenes`]: standing, a 20 kg box
//! resting in front, holding a 20 kg box with both hands, and sliding a 20 kg box on the floor
//! back and forth with both hands (the contact-rich case). Real-time factor = 1 ms / (time per
//! step). Results and settings: README "Measured performance".
//!
//! Each scene's world is rebuilt (untimed) after 10 simulated seconds, so that however many
//! steps criterion asks for, they are steps of the scene as it is meant to be (the same 10 s
//! `benches/vs_mujoco/run.sh` times); the scene's check runs at every rebuild.

use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use haul_sim::{Scene, SceneRun};

/// Steps of one scene before its world is rebuilt: 10 s at 1 ms.
const STEPS_PER_WORLD: u64 = 10_000;

fn build(scene: Scene) -> SceneRun {
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    scene.build(&root).expect("scene")
}

fn bench(c: &mut Criterion) {
    for scene in Scene::ALL {
        let mut run = build(scene);
        let mut taken = 0u64;
        c.bench_function(&format!("{}_step_1ms", scene.name()), |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    if taken == STEPS_PER_WORLD {
                        run.check().expect("scene check");
                        run = build(scene);
                        taken = 0;
                    }
                    let t = Instant::now();
                    run.step().expect("step");
                    total += t.elapsed();
                    taken += 1;
                    if taken.is_multiple_of(100) {
                        run.sample();
                    }
                }
                total
            })
        });
        run.check().expect("scene check");
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
