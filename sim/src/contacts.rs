//! Contact forces read back from the solver, exact to the solver's own impulses.
//!
//! Each solver contact stores the normal impulse and the world friction impulse of the last
//! substep (`warmstart_impulse`, `warmstart_tangent_world`); divided by the substep length they
//! are the force that acted at the end of the step. With one substep this equals the step total
//! the issue measured (foot Fz summed to m*g exactly).
//!
//! The world uses rapier's per-point Coulomb friction model (`FrictionModel::Coulomb`, set in
//! `World::new`). Under the default `Simplified` model every point of a manifold stores the
//! manifold's one friction impulse, so summing points counted it once per point.

use nalgebra::Vector3;
use rapier3d_f64::prelude::*;

use crate::convert::to_na;

/// One contact force on a chosen body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactForce {
    /// World contact point, m.
    pub point_m: Vector3<f64>,
    /// Force exerted on the chosen collider, world frame, N.
    pub force_n: Vector3<f64>,
    /// The other collider.
    pub other: ColliderHandle,
}

/// Every contact force exerted on collider `c` by the others, for substep length `h_s`.
pub(crate) fn forces_on(
    world: &PhysicsWorld,
    c: ColliderHandle,
    h_s: f64,
    out: &mut Vec<ContactForce>,
) {
    for pair in world.narrow_phase.contact_pairs_with(c) {
        let first = pair.collider1 == c;
        let other = if first {
            pair.collider2
        } else {
            pair.collider1
        };
        for m in pair.solver_manifolds() {
            let n = m.data.normal;
            for sc in &m.data.solver_contacts {
                let Some(pt) = m.points.get(sc.contact_indices()[0] as usize) else {
                    continue;
                };
                // The solver's normal impulse acts on collider 2 along +normal (the normal points
                // from 1 to 2); its world friction impulse is the one collider 1 receives, so
                // collider 2 receives its negative (checked against statics in
                // `tests/suite/floor_friction_readout.rs`: with the opposite sign the floor's friction
                // pushed a pushed box further along).
                let imp = n * pt.data.warmstart_impulse - pt.data.warmstart_tangent_world;
                // Collider 1 receives the negative of what collider 2 receives.
                let f = to_na(imp) / h_s;
                let force = if first { -f } else { f };
                let (p1, p2) = m.data.solver_contact_world_points(sc, &world.bodies);
                out.push(ContactForce {
                    point_m: to_na((p1 + p2) * 0.5),
                    force_n: force,
                    other,
                });
            }
        }
    }
}
