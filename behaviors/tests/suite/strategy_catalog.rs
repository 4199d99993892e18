//! Every catalog object (`objects/*.yaml`, kinematic part) with every shipped strategy: grasp
//! selection works and the planned motions meet issue 4's distances.

use haul_behaviors::object_model::ObjectModel;
use haul_behaviors::strategy::{HandConvention, MotionPlan, StrategySet, hand_poses, select_grasp};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn catalog() -> Vec<ObjectModel> {
    let mut paths: Vec<_> = std::fs::read_dir(root().join("objects"))
        .expect("objects/ exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| {
            let src = std::fs::read_to_string(p).unwrap();
            ObjectModel::from_catalog_yaml(&src, &p.display().to_string())
                .unwrap_or_else(|e| panic!("{e}"))
        })
        .collect()
}

#[test]
fn planned_motions_meet_issue_4_distances_for_every_object() {
    let set = StrategySet::load_dir(&root().join("trees/strategies")).unwrap();
    let objects = catalog();
    assert!(objects.len() >= 10, "catalog has {} objects", objects.len());
    for obj in &objects {
        for s in set.in_priority_order() {
            let grasp = select_grasp(obj, &s.grasp).unwrap_or_else(|e| panic!("{e}"));
            let plan = MotionPlan::new(&s.motion, obj, obj.pose(), 0.0).unwrap();
            let start = obj.pose().translation.vector;
            let end = plan.end_pose().translation.vector;
            let dx = end.x - start.x;
            // A rigid motion keeps the hands exactly the grasp span apart (to rounding, 1e-9 m).
            let span = (grasp.left[1] - grasp.right[1]).abs();
            for k in 0..50 {
                let t = plan.end_time_s() * k as f64 / 49.0;
                let [l, r] = hand_poses(&plan.sample(t).pose, grasp, &HandConvention::default());
                let d = (l.translation.vector - r.translation.vector).norm();
                assert!(
                    (d - span).abs() < 1e-9,
                    "{} {}: hands {d} apart",
                    obj.name(),
                    s.name
                );
            }
            match s.name.as_str() {
                "push" => assert!(dx >= 0.15, "{}: push moves {dx}", obj.name()),
                // Issue 4: a pivot moves the object at least 0.10 m. Planned: 6 cycles x 2 turns
                // of 0.08 rad advance about 2 x 6 x w x 0.08 (w = half the width, 0.125 m for
                // the narrowest objects: 0.12 m). Executed, the strategy may stop earlier, when
                // the arms reach no further (`until_out_of_reach`, trees/strategies/pivot.yaml).
                "pivot" => {
                    let w = 0.5 * span;
                    assert!(dx >= 0.10, "{}: pivot plans {dx} m", obj.name());
                    assert!(
                        dx >= 0.95 * 12.0 * w * 0.08,
                        "{}: pivot moves {dx}",
                        obj.name()
                    )
                }
                "lift" => {
                    let top = (0..100)
                        .map(|k| {
                            plan.sample(plan.end_time_s() * k as f64 / 99.0)
                                .pose
                                .translation
                                .z
                        })
                        .fold(f64::MIN, f64::max);
                    assert!(top - start.z >= 0.05, "{}: lift raises {top}", obj.name());
                    assert!(dx >= 0.1, "{}: lift carries {dx}", obj.name());
                }
                _ => {}
            }
            println!(
                "{:>20} {:>7}: grasp {:>5}, dx {dx:.3} m, {:.1} s",
                obj.name(),
                s.name,
                grasp.name,
                plan.end_time_s()
            );
        }
    }
}
