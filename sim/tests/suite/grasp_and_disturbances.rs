//! Grasp rules (1 cm capture radius, slip above the grip-force limit) and the scripted
//! disturbances (mass added mid-run, a push, an obstacle).

use crate::common;
use haul_sim::{Disturbance, GripCommand, ObjectSource, Obstacle, World, WorldConfig};
use nalgebra::{Isometry3, Vector3};

fn holding_world(mass_kg: f64, grip_limit_n: f64) -> World {
    let mut cfg = common::config();
    cfg.object = Some(ObjectSource::Spec(Box::new(common::test_box(mass_kg))));
    cfg.hold_object_at_start = true;
    cfg.grasp.grip_force_limit_n = grip_limit_n;
    World::new(cfg).expect("world")
}

fn wrist_world_z(world: &World) -> f64 {
    let s = world.sensors();
    s.wrist
        .iter()
        .zip(["LARM_FT", "RARM_FT"])
        .map(|(w, n)| (world.frame_pose(n).expect("frame").rotation * w.force_n).z)
        .sum()
}

#[test]
fn a_grasp_needs_the_hand_within_one_centimetre() {
    // Standing at half-sitting, the hands hang 0.2 m or more from any grasp point of the drawer.
    let mut world = World::new(common::config().with_catalog_object("drawer")).expect("world");
    let q = world.initial_q_rad();
    common::hold(&mut world, &q, 0.01, 0.0, [GripCommand::Grasp; 2]);
    assert_eq!(world.sensors().holding, [false, false]);
    assert_eq!(
        world.ground_truth().object.expect("object").held,
        [false, false]
    );
}

#[test]
fn added_mass_shows_in_the_wrists_and_overload_slips() {
    let mut world = holding_world(3.0, 150.0);
    let q = world.initial_q_rad();
    common::hold(&mut world, &q, 1.0, 0.0, [GripCommand::Grasp; 2]);
    let before = wrist_world_z(&world);
    // 3 kg: -29.4 N; dynamic sway 5 % at most at one instant.
    assert!((before + 3.0 * 9.81).abs() < 0.05 * 3.0 * 9.81, "{before}");
    // Fig. 16 (15): a 2 kg weight put on top, over the centre.
    world
        .add_disturbance(Disturbance::AddMass {
            at_s: world.time_s(),
            mass_kg: 2.0,
            point_object_m: Vector3::new(0.0, 0.0, 0.3),
        })
        .expect("disturbance");
    common::hold(&mut world, &q, 1.0, 0.0, [GripCommand::Keep; 2]);
    let after = wrist_world_z(&world);
    assert!((after + 5.0 * 9.81).abs() < 0.05 * 5.0 * 9.81, "{after}");
    assert_eq!(world.held(), [true, true]);

    // An overload: 30 kg more pulls each hand with ~170 N > 150 N: both hands slip off.
    world
        .add_disturbance(Disturbance::AddMass {
            at_s: world.time_s(),
            mass_kg: 30.0,
            point_object_m: Vector3::new(0.0, 0.0, 0.3),
        })
        .expect("disturbance");
    common::hold(&mut world, &q, 0.5, 0.0, [GripCommand::Keep; 2]);
    assert_eq!(world.sensors().holding, [false, false]);
}

#[test]
fn a_push_moves_the_object_and_an_obstacle_stops_it() {
    let spec = haul_sim::objects::load_catalog_object(&common::root().join("objects"), "drawer")
        .expect("drawer");
    let x0 = spec.kinematic.start_pose.translation.x;
    let mut cfg = WorldConfig::objects_only();
    cfg.object = Some(ObjectSource::Spec(Box::new(spec)));
    let mut world = World::new(cfg).expect("world");
    // A wall 0.1 m beyond the drawer's far face (x0 + 0.30).
    world
        .add_obstacle(&Obstacle {
            pose: Isometry3::translation(x0 + 0.30 + 0.1 + 0.05, 0.0, 0.5),
            size_m: Vector3::new(0.1, 2.0, 1.0),
            friction: 0.5,
        })
        .expect("obstacle");
    // 30 N for 3 s at 0.3 m: more than mu m g = 12.9 N, so it slides, then meets the wall.
    world
        .add_disturbance(Disturbance::ObjectForce {
            start_s: 0.0,
            duration_s: 3.0,
            force_n: Vector3::new(30.0, 0.0, 0.0),
            point_object_m: Vector3::new(-0.3, 0.0, 0.3),
        })
        .expect("disturbance");
    let mut w = world;
    common::hold(&mut w, &[], 3.0, 0.0, [GripCommand::Keep; 2]);
    let o = w.ground_truth().object.expect("object");
    let travel = o.pose.translation.x - x0;
    // Stopped by the wall at 0.1 m (contact margin: a few mm).
    assert!((0.09..0.105).contains(&travel), "travel {travel}");
    assert!(o.tilt_rad < 0.02);
    // Bad inputs are refused, not panicked on.
    assert!(
        w.add_disturbance(Disturbance::AddMass {
            at_s: 0.0,
            mass_kg: -1.0,
            point_object_m: Vector3::zeros(),
        })
        .is_err()
    );
    assert!(
        w.add_obstacle(&Obstacle {
            pose: Isometry3::identity(),
            size_m: Vector3::new(0.0, 1.0, 1.0),
            friction: 0.5,
        })
        .is_err()
    );
    assert!(
        w.step(&haul_sim::JointTargets {
            q_rad: vec![f64::NAN],
            grip: [GripCommand::Keep; 2]
        })
        .is_ok(),
        "an objects-only world ignores joint targets"
    );
}

#[test]
fn malformed_targets_are_errors() {
    let mut world = World::new(common::config()).expect("world");
    let mut q = world.initial_q_rad();
    assert!(
        world
            .step(&haul_sim::JointTargets {
                q_rad: q[..10].to_vec(),
                grip: [GripCommand::Keep; 2]
            })
            .is_err()
    );
    q[3] = f64::INFINITY;
    let e = world
        .step(&haul_sim::JointTargets {
            q_rad: q,
            grip: [GripCommand::Keep; 2],
        })
        .expect_err("non-finite target");
    assert!(e.to_string().contains("RLEG_JOINT3"), "{e}");
}

#[test]
fn light_and_medium_catalog_objects_stay_in_the_hands() {
    // The 1.2 kg box diverged with stiffer grasp damping (measured); 9 kg is the heaviest catalog
    // object whose grasp points the wrists can carry.
    for name in ["small_cardboard_box", "garbage_box", "pc_case"] {
        let mut cfg = common::config().with_catalog_object(name);
        cfg.hold_object_at_start = true;
        let mut world = World::new(cfg).expect("world");
        let q = world.initial_q_rad();
        common::hold(&mut world, &q, 1.0, 0.0, [GripCommand::Grasp; 2]);
        assert_eq!(world.held(), [true, true], "{name}");
        assert!(!world.ground_truth().fell, "{name}");
    }
}
