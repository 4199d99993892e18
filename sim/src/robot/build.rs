//! Turns the [`RobotModel`] into rapier bodies: five multibodies (trunk with head and free base,
//! each leg, each arm), each limb rooted on a 1 kg mount welded to the trunk by a fixed impulse
//! joint, with the mount's mass taken exactly out of the trunk link (issue 5: 0.17 ms instead of
//! 0.41 ms per step for one multibody, same tracking). Colliders are the URDF primitives.

use nalgebra::{Isometry3, Matrix3, Vector3};
use rapier3d_f64::prelude::*;

use crate::convert::{from_na, pose_from_na};
use crate::error::SimError;
use crate::groups;

use super::model::{Primitive, RobotModel};
use super::servo::ServoGains;

/// Mass of each limb mount, kg. 0.3 kg let the weld sag 19 mrad (issue 5); 1 kg held it within
/// 3.6 mrad.
pub const MOUNT_MASS_KG: f64 = 1.0;
/// Radius of the solid sphere whose inertia each mount carries, m.
const MOUNT_RADIUS_M: f64 = 0.05;
/// Friction coefficient of every robot collider (the feet's mu = 1 of issue 5); combined by
/// product with the floor's 1.
pub const ROBOT_FRICTION: f64 = 1.0;

/// Handles of the robot's rapier parts.
#[derive(Clone, Debug)]
pub(crate) struct RobotBody {
    /// One body per model link.
    pub link_body: Vec<RigidBodyHandle>,
    /// Colliders of each link.
    pub link_colliders: Vec<Vec<ColliderHandle>>,
    /// One multibody joint per model joint.
    pub joint_handle: Vec<MultibodyJointHandle>,
    /// Limb mounts with the parent link each is welded to.
    pub mounts: Vec<(RigidBodyHandle, usize)>,
}

/// Joints that start a limb: their child subtree is a serial chain of at least 3 joints and their
/// parent link branches. For HRP-2 these are the hip yaws and the shoulder pitches.
pub(crate) fn limb_roots(model: &RobotModel) -> Vec<bool> {
    let children = |link: usize| -> Vec<usize> {
        (0..model.joints.len())
            .filter(|&j| model.joints[j].parent == link)
            .collect()
    };
    (0..model.joints.len())
        .map(|j| {
            if children(model.joints[j].parent).len() < 2 {
                return false;
            }
            let mut len = 1;
            let mut link = model.joints[j].child;
            loop {
                let c = children(link);
                match c.len() {
                    0 => break,
                    1 => {
                        len += 1;
                        link = model.joints[c[0]].child;
                    }
                    _ => return false,
                }
            }
            len >= 3
        })
        .collect()
}

fn mass_props(mass: f64, com: &Vector3<f64>, inertia: &Matrix3<f64>) -> MassProperties {
    let m = inertia;
    let mat = Matrix::from_cols(
        Vector::new(m[(0, 0)], m[(1, 0)], m[(2, 0)]),
        Vector::new(m[(0, 1)], m[(1, 1)], m[(2, 1)]),
        Vector::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]),
    );
    MassProperties::with_inertia_matrix(from_na(com), mass, mat)
}

/// Inertia shift of a point mass `m` at offset `d` (parallel-axis term).
fn parallel_axis(m: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    m * (Matrix3::identity() * d.norm_squared() - d * d.transpose())
}

/// Builds the robot in `world` at joint angles `q0_rad` with its root at `base`. The colliders of
/// `hand_links[side]` join that side's hand group (they stop touching an object the hand holds).
pub(crate) fn build(
    world: &mut PhysicsWorld,
    model: &RobotModel,
    base: &Isometry3<f64>,
    q0_rad: &[f64],
    gains: &ServoGains,
    hand_links: [Vec<usize>; 2],
) -> Result<RobotBody, SimError> {
    let poses = model.forward_kinematics(base, q0_rad);
    let roots = limb_roots(model);
    let mount_inertia = Matrix3::identity() * (0.4 * MOUNT_MASS_KG * MOUNT_RADIUS_M.powi(2));

    // Mass properties per link, with each mount's mass taken out of its parent link exactly:
    // same total mass, same CoM, same inertia about the CoM.
    let mut mprops: Vec<(f64, Vector3<f64>, Matrix3<f64>)> = model
        .links
        .iter()
        .map(|l| (l.mass_kg, l.com_m, l.inertia_kgm2))
        .collect();
    for (j, js) in model.joints.iter().enumerate() {
        if !roots[j] {
            continue;
        }
        let (m, c, i) = mprops[js.parent];
        let p = js.origin.translation.vector;
        let m_new = m - MOUNT_MASS_KG;
        let c_new = (m * c - MOUNT_MASS_KG * p) / m_new;
        // Inertia about c_new of the whole, minus the mount's about c_new.
        let whole = i + parallel_axis(m, &(c - c_new));
        let i_new = whole - (mount_inertia + parallel_axis(MOUNT_MASS_KG, &(p - c_new)));
        mprops[js.parent] = (m_new, c_new, i_new);
    }

    let mut link_body = Vec::new();
    let mut link_colliders = Vec::new();
    for (i, link) in model.links.iter().enumerate() {
        let (m, c, inertia) = &mprops[i];
        let rb = RigidBodyBuilder::dynamic()
            .pose(pose_from_na(&poses[i]))
            .additional_mass_properties(mass_props(*m, c, inertia))
            .can_sleep(false)
            .build();
        let h = world.bodies.insert(rb);
        let side = hand_links.iter().position(|ls| ls.contains(&i));
        let mut cols = Vec::new();
        for shape in &link.collisions {
            let builder = match shape.primitive {
                Primitive::Box { size_m } => {
                    ColliderBuilder::cuboid(size_m.x / 2.0, size_m.y / 2.0, size_m.z / 2.0)
                        .position(pose_from_na(&shape.origin))
                }
                Primitive::Cylinder { radius_m, length_m } => {
                    // rapier cylinders run along local y; URDF ones along z.
                    let to_z = Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2);
                    ColliderBuilder::cylinder(length_m / 2.0, radius_m)
                        .position(pose_from_na(&(shape.origin * to_z)))
                }
            };
            let col = builder
                .density(0.0)
                .friction(ROBOT_FRICTION)
                .friction_combine_rule(CoefficientCombineRule::Multiply)
                .collision_groups(match side {
                    Some(s) => groups::hand(s),
                    None => groups::robot(),
                })
                .build();
            cols.push(
                world
                    .colliders
                    .insert_with_parent(col, h, &mut world.bodies),
            );
        }
        link_body.push(h);
        link_colliders.push(cols);
    }

    let mut joint_handle = Vec::new();
    let mut mounts = Vec::new();
    for (j, js) in model.joints.iter().enumerate() {
        let axis_frame = Pose::from_rotation(GenericJoint::complete_ang_frame(from_na(&js.axis)));
        let (k, d) = gains.kd(js);
        let mut parent_body = link_body[js.parent];
        let mut frame1 = pose_from_na(&js.origin) * axis_frame;
        if roots[j] {
            let mount_pose = poses[js.parent] * js.origin;
            let rb = RigidBodyBuilder::dynamic()
                .pose(pose_from_na(&mount_pose))
                .additional_mass_properties(mass_props(
                    MOUNT_MASS_KG,
                    &Vector3::zeros(),
                    &mount_inertia,
                ))
                .can_sleep(false)
                .build();
            let mount = world.bodies.insert(rb);
            let weld = FixedJointBuilder::new()
                .local_frame1(pose_from_na(&js.origin))
                .local_frame2(Pose::IDENTITY)
                .contacts_enabled(false)
                .build();
            world
                .impulse_joints
                .insert(link_body[js.parent], mount, weld, true);
            mounts.push((mount, js.parent));
            parent_body = mount;
            frame1 = axis_frame;
        }
        let joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(frame1)
            .local_frame2(axis_frame)
            .limits(JointAxis::AngX, [js.lower_rad, js.upper_rad])
            .motor_model(JointAxis::AngX, MotorModel::ForceBased)
            .set_motor(JointAxis::AngX, q0_rad[j], 0.0, k, d)
            .motor_max_force(JointAxis::AngX, js.effort_nm)
            .contacts_enabled(false)
            .build();
        let h = world
            .multibody_joints
            .insert(parent_body, link_body[js.child], joint, true)
            .ok_or_else(|| SimError::Model {
                message: format!("joint {} would close a kinematic loop", js.name),
            })?;
        joint_handle.push(h);
    }

    // Put every multibody at q0: displace the joint coordinates, then forward kinematics from the
    // root body's pose.
    let mut roots_bodies = vec![link_body[0]];
    roots_bodies.extend(mounts.iter().map(|(m, _)| *m));
    for root in roots_bodies {
        let Some(id) = world.multibody_joints.rigid_body_link(root).copied() else {
            continue;
        };
        let Some(mb) = world.multibody_joints.get_multibody_mut(id.multibody) else {
            continue;
        };
        mb.set_self_contacts_enabled(false);
        let mut disp = vec![0.0; mb.ndofs()];
        let mut armature = vec![0.0; mb.ndofs()];
        for link in mb.links() {
            if link.is_root() {
                continue;
            }
            if let Some(li) = link_body
                .iter()
                .position(|&b| b == link.rigid_body_handle())
                && let Some(j) = model.links[li].parent_joint
            {
                disp[link.assembly_id()] = q0_rad[j];
                armature[link.assembly_id()] =
                    gains.armature_per_effort * model.joints[j].effort_nm;
            }
        }
        mb.apply_displacements(&disp);
        for (a, v) in mb.armature_mut().iter_mut().zip(&armature) {
            *a = *v;
        }
        mb.forward_kinematics(&world.bodies, true);
        mb.update_rigid_bodies(&mut world.bodies, true);
    }
    Ok(RobotBody {
        link_body,
        link_colliders,
        joint_handle,
        mounts,
    })
}
