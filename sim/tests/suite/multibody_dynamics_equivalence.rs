//! The vendored rapier's optimized multibody body jacobians, mass-matrix assembly (the opt-in
//! `fast-multibody-dynamics` path) and factorizations (`vendor/rapier3d-f64/PATCHES.md`) give the
//! same jacobians, mass matrices, free accelerations and `M⁻¹·b` as the original algorithms of
//! rapier 0.36.1, kept in the vendored crate as `update_mass_matrix_reference` and run through
//! `Multibody::dev_dynamics_snapshot`. The default build's own assembly (the original's operations
//! restricted to the non-zero jacobian columns, `Multibody::dev_dynamics_snapshot_as_built`) must
//! equal the original exactly.
//!
//! Models: the HRP-2 URDF as one multibody (free base, 30 revolute joints: a branching tree), and
//! as the five multibodies the simulator builds (trunk with a free base, each limb on a free
//! 1 kg mount: serial chains), at random joint angles, base poses and velocities, with armature.

use crate::common;
use haul_sim::RobotModel;
use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Quaternion, UnitQuaternion, Vector3};
use rapier3d_f64::dynamics::MassMatrixFactorizationKind;
use rapier3d_f64::math::{Pose, Rotation, Vector};
use rapier3d_f64::prelude::*;

/// Relative tolerance of the issue (14): 1e-9.
const REL_TOL: f64 = 1.0e-9;

fn from_na(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

fn pose_from_na(p: &Isometry3<f64>) -> Pose {
    let q = p.rotation.quaternion();
    Pose::from_parts(
        from_na(&p.translation.vector),
        Rotation::from_xyzw(q.i, q.j, q.k, q.w).normalize(),
    )
}

/// A small deterministic generator (no extra dependency).
struct Lcg(u64);

impl Lcg {
    /// Uniform in [-1, 1).
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

fn mass_props(mass: f64, com: &Vector3<f64>, m: &Matrix3<f64>) -> MassProperties {
    let mat = Matrix::from_cols(
        Vector::new(m[(0, 0)], m[(1, 0)], m[(2, 0)]),
        Vector::new(m[(0, 1)], m[(1, 1)], m[(2, 1)]),
        Vector::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]),
    );
    MassProperties::with_inertia_matrix(from_na(com), mass, mat)
}

/// Builds the robot's multibodies. With `split`, every joint whose parent link branches starts a
/// new multibody rooted on a free 1 kg body (the simulator's layout, without the welds); otherwise
/// one multibody holds the whole tree.
fn build(
    model: &RobotModel,
    split: bool,
) -> (RigidBodySet, MultibodyJointSet, Vec<RigidBodyHandle>) {
    let mut bodies = RigidBodySet::new();
    let mut multibodies = MultibodyJointSet::new();
    let colliders = ColliderSet::new();
    let poses = model.forward_kinematics(&Isometry3::translation(0.0, 0.0, 0.65), &vec![0.0; 30]);
    let link_body: Vec<RigidBodyHandle> = model
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let rb = RigidBodyBuilder::dynamic()
                .pose(pose_from_na(&poses[i]))
                .additional_mass_properties(mass_props(l.mass_kg, &l.com_m, &l.inertia_kgm2))
                .build();
            let h = bodies.insert(rb);
            bodies[h].recompute_mass_properties_from_colliders(&colliders);
            h
        })
        .collect();
    let mut roots = vec![link_body[0]];
    for js in &model.joints {
        let axis_frame = Pose::from_rotation(GenericJoint::complete_ang_frame(from_na(&js.axis)));
        // Limb roots as in the simulator: the parent link branches and the child subtree is a
        // serial chain of at least 3 joints.
        let children = |link: usize| model.joints.iter().filter(move |o| o.parent == link);
        let branches = children(js.parent).count() > 1 && {
            let (mut len, mut link, mut serial) = (1, js.child, true);
            loop {
                let c: Vec<_> = children(link).collect();
                match c.len() {
                    0 => break,
                    1 => {
                        len += 1;
                        link = c[0].child;
                    }
                    _ => {
                        serial = false;
                        break;
                    }
                }
            }
            serial && len >= 3
        };
        let mut parent = link_body[js.parent];
        let mut frame1 = pose_from_na(&js.origin) * axis_frame;
        if split && branches {
            let mount = RigidBodyBuilder::dynamic()
                .pose(pose_from_na(&(poses[js.parent] * js.origin)))
                .additional_mass_properties(mass_props(
                    1.0,
                    &Vector3::zeros(),
                    &(Matrix3::identity() * 1.0e-3),
                ))
                .build();
            parent = bodies.insert(mount);
            bodies[parent].recompute_mass_properties_from_colliders(&colliders);
            roots.push(parent);
            frame1 = axis_frame;
        }
        let joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(frame1)
            .local_frame2(axis_frame)
            .build();
        multibodies
            .insert(parent, link_body[js.child], joint, true)
            .expect("a tree");
    }
    (bodies, multibodies, roots)
}

fn rel_err_mat(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).norm() / b.norm().max(f64::MIN_POSITIVE)
}

fn rel_err_vec(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).norm() / b.norm().max(f64::MIN_POSITIVE)
}

/// Worst relative errors (mass matrix, semi-implicit mass matrix, accelerations, `M⁻¹·b`) over `configs`
/// random states of every multibody, the velocities scaled by `vel_scale` rad/s (m/s).
fn compare(split: bool, configs: usize, vel_scale: f64, seed: u64) -> [f64; 4] {
    let model =
        RobotModel::from_urdf_file(&common::root().join("robots/hrp2/hrp2.urdf")).expect("URDF");
    let (mut bodies, mut multibodies, roots) = build(&model, split);
    let mut rng = Lcg(seed);
    let dt = 1.0e-3;
    let mut worst = [0.0f64; 4];
    let mut worst_jacobian: f64 = 0.0;
    for _ in 0..configs {
        for root in &roots {
            let id = multibodies.rigid_body_link(*root).copied().expect("root");
            // A random base pose and gravity-like forces on every link.
            let rot = UnitQuaternion::from_quaternion(Quaternion::new(
                rng.next(),
                rng.next(),
                rng.next(),
                rng.next(),
            ));
            let base = Isometry3::from_parts(
                Vector3::new(rng.next(), rng.next(), 1.0 + rng.next()).into(),
                rot,
            );
            let link_bodies: Vec<RigidBodyHandle> = {
                let mb = multibodies.get_multibody(id.multibody).expect("mb");
                mb.links().map(|l| l.rigid_body_handle()).collect()
            };
            bodies[*root].set_position(pose_from_na(&base), true);
            for h in &link_bodies {
                let f = Vector::new(rng.next(), rng.next(), rng.next() - 10.0) * 5.0;
                let t = Vector::new(rng.next(), rng.next(), rng.next());
                bodies[*h].reset_forces(false);
                bodies[*h].add_force(f, false);
                bodies[*h].add_torque(t, false);
            }
            let mb = multibodies
                .get_multibody_mut(id.multibody)
                .expect("multibody");
            let n = mb.ndofs();
            mb.forward_kinematics(&bodies, true);
            let q: Vec<f64> = (0..n).map(|_| 0.8 * rng.next()).collect();
            mb.apply_displacements(&q);
            for (i, v) in mb.generalized_velocity_mut().iter_mut().enumerate() {
                *v = vel_scale * rng.next() * if i < 6 { 0.3 } else { 1.0 };
            }
            for (i, a) in mb.armature_mut().iter_mut().enumerate() {
                *a = if i < 6 {
                    0.0
                } else {
                    0.05 * (1.0 + rng.next())
                };
            }
            for (i, d) in mb.damping_mut().iter_mut().enumerate() {
                *d = if i < 6 { 0.0 } else { 0.2 * (1.0 + rng.next()) };
            }

            let guard = dt * mb.generalized_velocity().amax() >= 1.0e-3;
            let reference = mb.dev_dynamics_snapshot(dt, &mut bodies, true);
            let new = mb.dev_dynamics_snapshot(dt, &mut bodies, false);
            // Without `fast-multibody-dynamics`, what this build runs every step (the original's
            // operations on the non-zero columns only, PATCHES.md 6) is the original bit for bit
            // (`==`; run after the fast path, so it must not depend on its workspaces).
            #[cfg(not(feature = "fast-multibody-dynamics"))]
            {
                let built = mb.dev_dynamics_snapshot_as_built(dt, &mut bodies);
                let differ = |a: &[f64], b: &[f64]| a.iter().zip(b).filter(|(x, y)| x != y).count();
                for (what, a, b) in [
                    (
                        "M",
                        built.augmented_mass.as_slice(),
                        reference.augmented_mass.as_slice(),
                    ),
                    (
                        "M_acc",
                        built.acc_augmented_mass.as_slice(),
                        reference.acc_augmented_mass.as_slice(),
                    ),
                    (
                        "accelerations",
                        built.accelerations.as_slice(),
                        reference.accelerations.as_slice(),
                    ),
                ] {
                    assert_eq!(
                        differ(a, b),
                        0,
                        "as built, {what} differs from the original"
                    );
                }
                assert_eq!(built.body_jacobians, reference.body_jacobians);
            }
            // The constraint solver's `M⁻¹·b` (the in-place LU now, nalgebra's LU before), for
            // unit and dense right-hand sides.
            assert_eq!(
                mb.inv_augmented_mass().kind(),
                MassMatrixFactorizationKind::Lu
            );
            let ref_lu = reference.augmented_mass.clone().lu();
            let mut solve_err: f64 = 0.0;
            for k in 0..n {
                let mut b = DVector::zeros(n);
                b[k] = 1.0;
                if k % 3 == 2 {
                    b = DVector::from_fn(n, |_, _| rng.next());
                }
                let expected = ref_lu.solve(&b).expect("invertible");
                let mut x = b.clone();
                mb.inv_augmented_mass().solve_mut(&mut x);
                solve_err = solve_err.max(rel_err_vec(&x, &expected));
            }
            let mut j_err: f64 = 0.0;
            for (jn, jr) in new.body_jacobians.iter().zip(&reference.body_jacobians) {
                j_err = j_err.max((jn - jr).norm() / jr.norm().max(1.0e-12));
            }
            assert!(j_err < REL_TOL, "body jacobians differ: {j_err:e}");
            worst_jacobian = worst_jacobian.max(j_err);
            let m_err = rel_err_mat(&new.augmented_mass, &reference.augmented_mass);
            let acc_m_err = rel_err_mat(&new.acc_augmented_mass, &reference.acc_augmented_mass);
            // Same pipeline, original matrices: covers the energy guard's re-solve too.
            let mut a_err = rel_err_vec(&new.accelerations, &reference.accelerations);
            if !guard {
                // The original solved the semi-implicit system with nalgebra's LU: recover the
                // right-hand side from the new solve (residual ~1e-15) and solve it that way.
                let rhs = &new.acc_augmented_mass * &new.accelerations;
                let acc_ref = reference
                    .acc_augmented_mass
                    .clone()
                    .lu()
                    .solve(&rhs)
                    .expect("invertible");
                a_err = a_err.max(rel_err_vec(&new.accelerations, &acc_ref));
            }
            for e in [m_err, acc_m_err, a_err, solve_err] {
                assert!(e.is_finite(), "non-finite error");
            }
            assert!(
                reference.augmented_mass.norm() > 1.0e-3 && reference.accelerations.norm() > 1.0e-3
            );
            // The new mass matrix is exactly symmetric.
            assert_eq!(new.augmented_mass, new.augmented_mass.transpose());
            worst[0] = worst[0].max(m_err);
            worst[1] = worst[1].max(acc_m_err);
            worst[2] = worst[2].max(a_err);
            worst[3] = worst[3].max(solve_err);
        }
    }
    println!(
        "split={split} vel_scale={vel_scale}: max relative errors body jacobians {:.2e}, M {:.2e}, M_acc {:.2e}, accelerations {:.2e}, M^-1 b {:.2e}",
        worst_jacobian, worst[0], worst[1], worst[2], worst[3]
    );
    worst
}

#[test]
fn whole_robot_tree_mass_matrices_and_accelerations_match_the_original() {
    let worst = compare(false, 8, 0.5, 1);
    assert!(worst.iter().all(|e| *e < REL_TOL), "{worst:?}");
}

#[test]
fn split_limbs_mass_matrices_and_accelerations_match_the_original() {
    let worst = compare(true, 8, 0.5, 2);
    assert!(worst.iter().all(|e| *e < REL_TOL), "{worst:?}");
}

#[test]
fn fast_motion_with_the_energy_guard_matches_the_original() {
    // dt * max|v| >= 1e-3 turns the semi-implicit Coriolis energy guard on.
    for split in [false, true] {
        let worst = compare(split, 4, 4.0, 3);
        assert!(worst.iter().all(|e| *e < REL_TOL), "{worst:?}");
    }
}
