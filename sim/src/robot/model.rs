//! The robot description as the sim needs it: links with mass and collision primitives, the
//! revolute joints in URDF document order, and the massless fixed frames (sensors, grasp points).
//!
//! Parsed with `urdf-rs` from `robots/hrp2/hrp2.urdf`; frames and joint order follow the
//! conventions of `behaviors/src/robot_io.rs` (module doc).

use std::path::Path;

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

use crate::error::SimError;

/// A collision primitive attached to a link, in the link frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Primitive {
    /// Box with these full sizes, m.
    Box {
        /// Full sizes along x, y, z, m.
        size_m: Vector3<f64>,
    },
    /// Cylinder along the local z axis.
    Cylinder {
        /// Radius, m.
        radius_m: f64,
        /// Length, m.
        length_m: f64,
    },
}

/// One collision shape: a primitive at a pose in the link frame.
#[derive(Clone, Debug, PartialEq)]
pub struct CollisionShape {
    /// Pose of the primitive in the link frame.
    pub origin: Isometry3<f64>,
    /// The primitive.
    pub primitive: Primitive,
}

/// A rigid link with mass.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkSpec {
    /// URDF link name.
    pub name: String,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass in the link frame, m.
    pub com_m: Vector3<f64>,
    /// Inertia tensor about the centre of mass, in the link frame axes, kg*m^2.
    pub inertia_kgm2: Matrix3<f64>,
    /// Collision shapes.
    pub collisions: Vec<CollisionShape>,
    /// Index of the joint whose child this link is (`None` for the root `BODY`).
    pub parent_joint: Option<usize>,
}

/// A revolute joint.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// URDF joint name.
    pub name: String,
    /// Index of the parent link.
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// Joint frame in the parent link frame (URDF `origin`).
    pub origin: Isometry3<f64>,
    /// Unit rotation axis in the joint frame.
    pub axis: Vector3<f64>,
    /// Lower position limit, rad.
    pub lower_rad: f64,
    /// Upper position limit, rad.
    pub upper_rad: f64,
    /// Velocity limit, rad/s.
    pub velocity_rad_s: f64,
    /// Torque limit, N*m.
    pub effort_nm: f64,
}

/// A massless fixed frame (sensor, IMU, grasp frame).
#[derive(Clone, Debug, PartialEq)]
pub struct FrameSpec {
    /// URDF link name of the frame.
    pub name: String,
    /// Index of the link it is fixed to.
    pub link: usize,
    /// Pose of the frame in that link's frame.
    pub origin: Isometry3<f64>,
}

/// The whole robot description.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotModel {
    /// Links with mass; index 0 is the root.
    pub links: Vec<LinkSpec>,
    /// Revolute joints in URDF document order (the joint index everywhere).
    pub joints: Vec<JointSpec>,
    /// Fixed massless frames.
    pub frames: Vec<FrameSpec>,
}

fn iso(pose: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = pose.xyz.0;
    let [r, p, yaw] = pose.rpy.0;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, p, yaw),
    )
}

impl RobotModel {
    /// Reads and checks a URDF file.
    pub fn from_urdf_file(path: &Path) -> Result<RobotModel, SimError> {
        let robot = urdf_rs::read_file(path).map_err(|e| SimError::Urdf {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        Self::from_urdf(&robot).map_err(|message| SimError::Urdf {
            path: path.to_path_buf(),
            message,
        })
    }

    /// Builds the model from a parsed URDF. Fixed joints to massless leaf links become frames;
    /// revolute joints keep their document order.
    pub fn from_urdf(robot: &urdf_rs::Robot) -> Result<RobotModel, String> {
        let children: Vec<&str> = robot.joints.iter().map(|j| j.child.link.as_str()).collect();
        let roots: Vec<&urdf_rs::Link> = robot
            .links
            .iter()
            .filter(|l| !children.contains(&l.name.as_str()))
            .collect();
        if roots.len() != 1 {
            return Err(format!(
                "expected exactly one root link, found {}",
                roots.len()
            ));
        }
        let mut links = Vec::new();
        let mut name_to_link = std::collections::BTreeMap::new();
        let mut push_link =
            |l: &urdf_rs::Link, parent_joint: Option<usize>| -> Result<usize, String> {
                let mut collisions = Vec::new();
                for c in &l.collision {
                    let primitive = match &c.geometry {
                        urdf_rs::Geometry::Box { size } => Primitive::Box {
                            size_m: Vector3::new(size.0[0], size.0[1], size.0[2]),
                        },
                        urdf_rs::Geometry::Cylinder { radius, length } => Primitive::Cylinder {
                            radius_m: *radius,
                            length_m: *length,
                        },
                        other => {
                            return Err(format!(
                                "link {}: collision geometry {other:?} is not a box or cylinder",
                                l.name
                            ));
                        }
                    };
                    collisions.push(CollisionShape {
                        origin: iso(&c.origin),
                        primitive,
                    });
                }
                let i = &l.inertial.inertia;
                let frame = iso(&l.inertial.origin);
                let local = Matrix3::new(
                    i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
                );
                let r = frame.rotation.to_rotation_matrix();
                let inertia = r.matrix() * local * r.matrix().transpose();
                let mass = l.inertial.mass.value;
                if !(mass.is_finite() && mass > 0.0) {
                    return Err(format!("link {} has non-positive mass {mass}", l.name));
                }
                links.push(LinkSpec {
                    name: l.name.clone(),
                    mass_kg: mass,
                    com_m: frame.translation.vector,
                    inertia_kgm2: inertia,
                    collisions,
                    parent_joint,
                });
                Ok(links.len() - 1)
            };
        let root = roots[0];
        name_to_link.insert(root.name.clone(), push_link(root, None)?);
        let link_by_name = |name: &str| robot.links.iter().find(|l| l.name == name);

        let mut joints: Vec<JointSpec> = Vec::new();
        let mut frames = Vec::new();
        let mut pending: Vec<&urdf_rs::Joint> = robot.joints.iter().collect();
        // Resolve in document order; a joint whose parent is not known yet waits for a later pass.
        while !pending.is_empty() {
            let before = pending.len();
            let mut rest = Vec::new();
            for j in pending {
                let Some(&parent) = name_to_link.get(&j.parent.link) else {
                    rest.push(j);
                    continue;
                };
                let child = link_by_name(&j.child.link).ok_or_else(|| {
                    format!("joint {}: child link {} missing", j.name, j.child.link)
                })?;
                match j.joint_type {
                    urdf_rs::JointType::Revolute => {
                        let a = j.axis.xyz.0;
                        let axis = Vector3::new(a[0], a[1], a[2]);
                        if axis.norm() < 1e-9 {
                            return Err(format!("joint {} has a zero axis", j.name));
                        }
                        let idx = joints.len();
                        let child_idx = push_link(child, Some(idx))?;
                        name_to_link.insert(child.name.clone(), child_idx);
                        if j.limit.lower > j.limit.upper || j.limit.effort <= 0.0 {
                            return Err(format!("joint {}: bad limits", j.name));
                        }
                        joints.push(JointSpec {
                            name: j.name.clone(),
                            parent,
                            child: child_idx,
                            origin: iso(&j.origin),
                            axis: axis.normalize(),
                            lower_rad: j.limit.lower,
                            upper_rad: j.limit.upper,
                            velocity_rad_s: j.limit.velocity,
                            effort_nm: j.limit.effort,
                        });
                    }
                    urdf_rs::JointType::Fixed => {
                        if child.inertial.mass.value > 1e-6 || !child.collision.is_empty() {
                            return Err(format!(
                                "fixed joint {} to link {} with mass or collision is not supported",
                                j.name, child.name
                            ));
                        }
                        frames.push(FrameSpec {
                            name: child.name.clone(),
                            link: parent,
                            origin: iso(&j.origin),
                        });
                    }
                    ref other => {
                        return Err(format!("joint {}: type {other:?} is not supported", j.name));
                    }
                }
            }
            if rest.len() == before {
                return Err(format!(
                    "joint {} has an unknown parent link {}",
                    rest[0].name, rest[0].parent.link
                ));
            }
            pending = rest;
        }
        Ok(RobotModel {
            links,
            joints,
            frames,
        })
    }

    /// Joint names in URDF order.
    pub fn joint_names(&self) -> Vec<String> {
        self.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// Index of the link with this name.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Index of the joint with this name.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// The frame with this name.
    pub fn frame(&self, name: &str) -> Option<&FrameSpec> {
        self.frames.iter().find(|f| f.name == name)
    }

    /// Total mass, kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.links.iter().map(|l| l.mass_kg).sum()
    }

    /// World pose of every link for joint angles `q_rad` (URDF order) and root pose `base`.
    pub fn forward_kinematics(&self, base: &Isometry3<f64>, q_rad: &[f64]) -> Vec<Isometry3<f64>> {
        let mut poses = vec![*base; self.links.len()];
        // Parents are always pushed before children, so one pass in link order suffices.
        for (i, link) in self.links.iter().enumerate() {
            if let Some(j) = link.parent_joint {
                let js = &self.joints[j];
                let angle = q_rad.get(j).copied().unwrap_or(0.0);
                let rot = UnitQuaternion::from_scaled_axis(js.axis * angle);
                poses[i] = poses[js.parent] * js.origin * rot;
            }
        }
        poses
    }

    /// Whole-body centre of mass in the world for joint angles `q_rad` and root pose `base`.
    pub fn com(&self, base: &Isometry3<f64>, q_rad: &[f64]) -> Vector3<f64> {
        let poses = self.forward_kinematics(base, q_rad);
        let mut c = Vector3::zeros();
        for (l, p) in self.links.iter().zip(&poses) {
            c += l.mass_kg * (p * nalgebra::Point3::from(l.com_m)).coords;
        }
        c / self.total_mass_kg()
    }
}
