//! The floor-contact readout of the ground truth against statics: a box pushed sideways by a
//! known force. Below μ m g the floor's friction on the box must cancel the push exactly (the box
//! is at rest); above it the friction is μ N against the motion (Coulomb). Both the sign (friction
//! acts on the object, against the push) and the magnitude (one friction force per contact point,
//! not per point and per manifold) are checked.

use crate::common;
use haul_sim::{Disturbance, GripCommand, ObjectSource, World, WorldConfig};
use nalgebra::Vector3;

/// The drawer alone on the floor, pushed along +x with `force_n` at its CoM height.
fn pushed_drawer(force_n: f64) -> (World, f64, f64) {
    let spec = haul_sim::objects::load_catalog_object(&common::root().join("objects"), "drawer")
        .expect("drawer");
    let m = spec.physical.mass_kg;
    let mu = spec.physical.floor_friction;
    let mut cfg = WorldConfig::objects_only();
    cfg.object = Some(ObjectSource::Spec(Box::new(spec)));
    let mut world = World::new(cfg).expect("world");
    world
        .add_disturbance(Disturbance::ObjectForce {
            start_s: 0.0,
            duration_s: 10.0,
            force_n: Vector3::new(force_n, 0.0, 0.0),
            point_object_m: Vector3::new(0.0, 0.0, 0.1),
        })
        .expect("disturbance");
    (world, m, mu)
}

#[test]
fn static_friction_cancels_a_push_below_mu_m_g() {
    let (mut world, m, mu) = pushed_drawer(0.0);
    let weight = m * 9.81;
    // Half the breakaway force: the box must stay put, so friction = -push to solver accuracy.
    let push = 0.5 * mu * weight;
    let (mut world2, _, _) = pushed_drawer(push);
    common::hold(&mut world, &[], 1.0, 0.0, [GripCommand::Keep; 2]);
    common::hold(&mut world2, &[], 1.0, 0.0, [GripCommand::Keep; 2]);
    let rest = world.ground_truth().object.expect("object").floor;
    assert!(
        (rest.normal_force_n - weight).abs() < 0.01 * weight,
        "{rest:?}"
    );
    assert!(rest.friction_force_n.norm() < 0.01 * weight, "{rest:?}");
    let o = world2.ground_truth().object.expect("object");
    assert!(
        o.linvel_m_s.norm() < 1e-3,
        "a push below mu m g moved the box: {o:?}"
    );
    let f = o.floor.friction_force_n;
    // 2 % of the push: the solver's residual after 4 PGS iterations.
    assert!(
        (f.x + push).abs() < 0.02 * push,
        "friction {f:?} against push {push} N"
    );
    assert!(f.y.abs() < 0.02 * push, "friction {f:?}");
}

#[test]
fn sliding_friction_is_mu_n_against_the_motion() {
    let (m, mu) = {
        let (_, m, mu) = pushed_drawer(0.0);
        (m, mu)
    };
    let weight = m * 9.81;
    let push = 2.0 * mu * weight;
    let (mut world, _, _) = pushed_drawer(push);
    common::hold(&mut world, &[], 0.5, 0.0, [GripCommand::Keep; 2]);
    let o = world.ground_truth().object.expect("object");
    assert!(o.linvel_m_s.x > 0.1, "{o:?}");
    let f = o.floor.friction_force_n;
    let n = o.floor.normal_force_n;
    // Coulomb: |f| = mu N, pointing against the velocity (-x). 5 %: projected Gauss-Seidel clamps
    // each friction impulse to mu times the normal impulse of the iteration it is solved in,
    // which is still growing over the 4 iterations (measured 3 % low).
    assert!(f.x < 0.0, "friction must oppose the motion: {f:?}");
    assert!(f.y.abs() < 0.01 * f.norm(), "friction {f:?}");
    assert!(
        (f.norm() - mu * n).abs() < 0.05 * mu * n,
        "friction {f:?}, mu N = {}",
        mu * n
    );
}
