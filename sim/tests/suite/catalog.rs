//! The object catalog: every file loads, records the strategy its statics predict (eqs. (13),
//! (14), (21)), and in the sim (no robot) each object slides, tilts or lifts as predicted.

use crate::common;
use haul_sim::objects::{catalog_names, load_catalog_object};
use haul_sim::{
    Disturbance, GripCommand, JointTargets, ObjectSource, ObjectSpec, Strategy, World, WorldConfig,
};
use nalgebra::Vector3;

const G: f64 = haul_sim::world::GRAVITY_M_S2;
/// The paper's hand force threshold f_z,th, N per hand (Sec. III-D).
const FZ_TH_N: f64 = 20.0;

fn all() -> Vec<ObjectSpec> {
    let dir = common::root().join("objects");
    catalog_names(&dir)
        .expect("catalog")
        .iter()
        .map(|n| load_catalog_object(&dir, n).unwrap_or_else(|e| panic!("{e}")))
        .collect()
}

/// Near-face depth of an object: its boxes' extent along -x.
fn depth(spec: &ObjectSpec) -> f64 {
    let b = &spec.kinematic.boxes[0];
    b.size_m.x
}

/// Eqs. (13), (14) with f_hz = 0, pushed at height h on the near face: tilts first iff
/// (depth / 2 - com_x) / h < mu.
fn tilts_first(spec: &ObjectSpec, h: f64) -> bool {
    let c = depth(spec) / 2.0 - spec.com_m().x;
    c / h < spec.physical.floor_friction
}

#[test]
fn catalog_has_the_papers_objects_with_consistent_predictions() {
    let specs = all();
    let names: Vec<&str> = specs.iter().map(|s| s.kinematic.name.as_str()).collect();
    for required in [
        "small_cardboard_box",
        "garbage_box",
        "drawer",
        "cupboard",
        "pc_case",
        "cardboard_box",
    ] {
        assert!(
            names.contains(&required),
            "{required} missing from {names:?}"
        );
    }
    let count = |s: Strategy| specs.iter().filter(|o| o.expected_strategy == s).count();
    // Two liftable objects plus the Table III cardboard box; four sliders; four tilters plus
    // the panel that trees/tumble.yaml tumbles (it tilts first too, eq. (13)).
    assert_eq!(
        (
            count(Strategy::Lift),
            count(Strategy::Push),
            count(Strategy::Pivot)
        ),
        (3, 4, 5)
    );
    let garbage = specs
        .iter()
        .find(|s| s.kinematic.name == "garbage_box")
        .expect("garbage box");
    // 1.0 kg: 5 N per hand at saturation, the paper's Fig. 10 value (objects/generate_catalog.py).
    assert_eq!(garbage.physical.mass_kg, 1.0);
    for spec in &specs {
        let name = &spec.kinematic.name;
        let file_stem = name.as_str();
        assert!(names.contains(&file_stem));
        // Eq. (21): liftable iff m g < 2 f_z,th.
        let liftable = spec.physical.mass_kg * G < 2.0 * FZ_TH_N;
        let predicted = if liftable {
            Strategy::Lift
        } else {
            let tilt: Vec<bool> = spec
                .kinematic
                .grasp_points
                .iter()
                .map(|g| tilts_first(spec, g.left_m.z))
                .collect();
            assert!(
                tilt.iter().all(|t| *t == tilt[0]),
                "{name}: the prediction depends on the grasp height"
            );
            if tilt[0] {
                Strategy::Pivot
            } else {
                Strategy::Push
            }
        };
        assert_eq!(spec.expected_strategy, predicted, "{name}");
        // Grasp points lie on the side faces, within reach: y width at most 0.45 m.
        for g in &spec.kinematic.grasp_points {
            let b = &spec.kinematic.boxes[0];
            assert!(
                (g.left_m.y - (b.center_m.y + b.size_m.y / 2.0)).abs() < 1e-9,
                "{name} left point on the +y face"
            );
            assert!(
                (g.right_m.y - (b.center_m.y - b.size_m.y / 2.0)).abs() < 1e-9,
                "{name} right point on the -y face"
            );
            assert!(b.size_m.y <= 0.45, "{name} too wide for the arms");
        }
        // Near face 1.28 m ahead of the ankles: 1.0 m beyond the probing stance (0.28 m), where
        // every mission walks first (objects/generate_catalog.py, issue 13).
        let near = spec.kinematic.start_pose.translation.x - depth(spec) / 2.0;
        assert!((near - 1.28).abs() < 1e-9, "{name} near face at {near}");
    }
}

fn objects_world(spec: &ObjectSpec) -> World {
    let mut cfg = WorldConfig::objects_only();
    cfg.object = Some(ObjectSource::Spec(Box::new(spec.clone())));
    World::new(cfg).expect("world")
}

fn run(world: &mut World, seconds: f64) {
    let steps = (seconds / world.control_period_s()).round() as usize;
    for _ in 0..steps {
        world
            .step(&JointTargets {
                q_rad: vec![],
                grip: [GripCommand::Keep; 2],
            })
            .expect("step");
    }
}

#[derive(Debug, PartialEq)]
enum Motion {
    Tilt,
    Slide,
    Still,
}

/// Pushes along +x at the near face, height h, with a force ramping in 10 ms pieces from 0 to
/// 1.6 times the first statics threshold over 2 s; reports what happens first.
fn push(spec: &ObjectSpec, h: f64) -> Motion {
    let mut world = objects_world(spec);
    run(&mut world, 0.2);
    let w = spec.physical.mass_kg * G;
    let c = depth(spec) / 2.0 - spec.com_m().x;
    let threshold = (c * w / h).min(spec.physical.floor_friction * w);
    let t0 = world.time_s();
    let pieces = 200;
    for k in 0..pieces {
        world
            .add_disturbance(Disturbance::ObjectForce {
                start_s: t0 + k as f64 * 0.01,
                duration_s: 0.01,
                force_n: Vector3::new(1.6 * threshold * (k + 1) as f64 / pieces as f64, 0.0, 0.0),
                point_object_m: Vector3::new(-depth(spec) / 2.0, 0.0, h),
            })
            .expect("disturbance");
    }
    let x0 = world
        .ground_truth()
        .object
        .expect("object")
        .pose
        .translation
        .x;
    for _ in 0..2000 {
        run(&mut world, 0.001);
        let o = world.ground_truth().object.expect("object");
        // 0.02 rad of tilt is 4-10 mm of lift at the near edge, far above contact compliance.
        if o.tilt_rad > 0.02 {
            return Motion::Tilt;
        }
        // 5 mm of travel without tilt is a slide.
        if o.pose.translation.x - x0 > 0.005 {
            return Motion::Slide;
        }
    }
    Motion::Still
}

#[test]
fn pushed_objects_slide_or_tilt_as_eqs_13_14_predict() {
    for spec in all() {
        for g in &spec.kinematic.grasp_points {
            let h = g.left_m.z;
            let expected = if tilts_first(&spec, h) {
                Motion::Tilt
            } else {
                Motion::Slide
            };
            let got = push(&spec, h);
            assert_eq!(
                got, expected,
                "{} pushed at {} ({h} m)",
                spec.kinematic.name, g.name
            );
        }
    }
}

#[test]
fn objects_leave_the_floor_only_if_liftable_by_two_hands_at_f_z_th() {
    for spec in all() {
        let mut world = objects_world(&spec);
        run(&mut world, 0.2);
        let g = spec
            .kinematic
            .grasp_points
            .last()
            .expect("grasp point")
            .clone();
        for p in [g.left_m, g.right_m] {
            world
                .add_disturbance(Disturbance::ObjectForce {
                    start_s: world.time_s(),
                    duration_s: 1.0,
                    force_n: Vector3::new(0.0, 0.0, FZ_TH_N),
                    point_object_m: p,
                })
                .expect("disturbance");
        }
        run(&mut world, 1.0);
        let o = world.ground_truth().object.expect("object");
        let lifted = o.lowest_corner_z_m > 0.005;
        // The cardboard box has the smallest margin: (40 - 36.3) N / 3.7 kg = 1 m/s^2 -> 0.5 m
        // in 1 s.
        assert_eq!(
            lifted,
            spec.expected_strategy == Strategy::Lift,
            "{}: lowest corner {} m",
            spec.kinematic.name,
            o.lowest_corner_z_m
        );
        if !lifted {
            assert!(
                o.floor.points > 0,
                "{} keeps touching the floor",
                spec.kinematic.name
            );
        }
    }
}
