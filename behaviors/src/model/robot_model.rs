//! The robot's own model, read once from its URDF: the kinematic tree, joint limits, link masses.
//!
//! Links are stored in *topological order* (every parent before its children, root first); a
//! [`FrameId`] indexes that order. Non-fixed joints keep URDF document order, which is the joint
//! order of the whole project (see [`crate::robot_io`]); a joint's position in that order is its
//! *dof index*.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use super::error::ModelError;

/// Index of a link (a frame) in the model's topological link order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FrameId(pub usize);

/// The kind of a non-fixed joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis, limited to `[lower, upper]` rad.
    Revolute,
    /// Rotation about the axis without position limits.
    Continuous,
    /// Translation along the axis, limited to `[lower, upper]` m.
    Prismatic,
}

/// A non-fixed joint: one degree of freedom.
#[derive(Clone, Debug, PartialEq)]
pub struct JointInfo {
    /// URDF name.
    pub name: String,
    /// Revolute, continuous or prismatic.
    pub kind: JointKind,
    /// Lower position limit, rad (m for prismatic); `-inf` for continuous joints.
    pub lower: f64,
    /// Upper position limit, rad (m for prismatic); `+inf` for continuous joints.
    pub upper: f64,
    /// Velocity limit, rad/s (m/s); `+inf` when the URDF gives none (zero or absent).
    pub velocity: f64,
    /// Effort limit, N*m (N); `+inf` when the URDF gives none (zero or absent).
    pub effort: f64,
    /// The link this joint moves.
    pub child: FrameId,
}

/// How a link moves relative to its parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Motion {
    /// Rigidly attached (a fixed joint) or the root.
    Fixed,
    /// Rotation by `q[dof]` about the unit `axis` of the joint frame.
    Revolute {
        /// Dof index.
        dof: usize,
        /// Unit axis in the joint frame.
        axis: Vector3<f64>,
    },
    /// Translation by `q[dof]` along the unit `axis` of the joint frame.
    Prismatic {
        /// Dof index.
        dof: usize,
        /// Unit axis in the joint frame.
        axis: Vector3<f64>,
    },
}

/// One link with the joint that attaches it to its parent.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LinkInfo {
    pub(crate) name: String,
    /// Parent link, `None` for the root.
    pub(crate) parent: Option<usize>,
    /// Name of the joint to the parent (empty for the root).
    pub(crate) joint_name: String,
    /// Rotation of the joint frame in the parent link frame (URDF `origin rpy`).
    pub(crate) origin_rot: Matrix3<f64>,
    /// Position of the joint frame in the parent link frame, m (URDF `origin xyz`).
    pub(crate) origin_pos: Vector3<f64>,
    pub(crate) motion: Motion,
    /// Link mass, kg.
    pub(crate) mass_kg: f64,
    /// Centre of mass in the link frame, m.
    pub(crate) com_local_m: Vector3<f64>,
    /// Rotational inertia about the centre of mass, expressed in the link frame, kg*m^2.
    pub(crate) inertia_local: Matrix3<f64>,
}

/// The robot's kinematic and mass model, built from a URDF.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotModel {
    name: String,
    pub(crate) links: Vec<LinkInfo>,
    joints: Vec<JointInfo>,
    link_index: HashMap<String, usize>,
    joint_index: HashMap<String, usize>,
    total_mass_kg: f64,
}

fn rpy_matrix(rpy: [f64; 3]) -> Matrix3<f64> {
    // URDF: fixed-axis roll about x, then pitch about y, then yaw about z: R = Rz * Ry * Rx.
    Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]).into_inner()
}

fn finite3(v: [f64; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl RobotModel {
    /// Reads and checks a URDF file.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Self, ModelError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Parse {
            source: source.clone(),
            message: e.to_string(),
        })?;
        Self::build(&text, &source)
    }

    /// Reads and checks a URDF given as text (errors name the source `"<string>"`).
    pub fn from_urdf_str(text: &str) -> Result<Self, ModelError> {
        Self::build(text, "<string>")
    }

    fn build(text: &str, source: &str) -> Result<Self, ModelError> {
        let robot = urdf_rs::read_from_string(text).map_err(|e| ModelError::Parse {
            source: source.to_string(),
            message: e.to_string(),
        })?;
        let invalid = |message: String| ModelError::InvalidUrdf {
            source: source.to_string(),
            message,
        };
        if robot.links.is_empty() {
            return Err(invalid("no <link> element".into()));
        }
        // Document-order link names, and which joint (document index) is each link's parent.
        let mut doc_link: HashMap<&str, usize> = HashMap::new();
        for (i, l) in robot.links.iter().enumerate() {
            if doc_link.insert(l.name.as_str(), i).is_some() {
                return Err(invalid(format!("link `{}` is defined twice", l.name)));
            }
        }
        let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
        let mut joint_names: HashMap<&str, ()> = HashMap::new();
        for (j, joint) in robot.joints.iter().enumerate() {
            if joint_names.insert(joint.name.as_str(), ()).is_some() {
                return Err(invalid(format!("joint `{}` is defined twice", joint.name)));
            }
            let lookup = |name: &str| {
                doc_link.get(name).copied().ok_or_else(|| {
                    invalid(format!(
                        "joint `{}` names unknown link `{}`",
                        joint.name, name
                    ))
                })
            };
            let p = lookup(&joint.parent.link)?;
            let c = lookup(&joint.child.link)?;
            if let Some(other) = parent_joint[c] {
                return Err(invalid(format!(
                    "link `{}` has two parent joints, `{}` and `{}`",
                    joint.child.link, robot.joints[other].name, joint.name
                )));
            }
            parent_joint[c] = Some(j);
            children[p].push(c);
        }
        let roots: Vec<usize> = (0..robot.links.len())
            .filter(|&i| parent_joint[i].is_none())
            .collect();
        if roots.len() != 1 {
            let names: Vec<&str> = roots
                .iter()
                .map(|&i| robot.links[i].name.as_str())
                .collect();
            return Err(invalid(format!(
                "need exactly one root link (a link that is no joint's child), found {names:?}"
            )));
        }
        // Breadth-first from the root, children in joint document order: a topological order.
        let mut order = vec![roots[0]];
        let mut head = 0;
        while head < order.len() {
            let l = order[head];
            head += 1;
            order.extend(children[l].iter().copied());
        }
        if order.len() != robot.links.len() {
            return Err(invalid(
                "the joints form a cycle: some links are not reachable from the root".into(),
            ));
        }
        let mut topo_of_doc = vec![0usize; robot.links.len()];
        for (t, &d) in order.iter().enumerate() {
            topo_of_doc[d] = t;
        }
        // Dof indices: non-fixed joints in document order.
        let mut dof_of_joint: Vec<Option<usize>> = vec![None; robot.joints.len()];
        let mut joints = Vec::new();
        for (j, joint) in robot.joints.iter().enumerate() {
            use urdf_rs::JointType as T;
            let kind = match joint.joint_type {
                T::Fixed => continue,
                T::Revolute => JointKind::Revolute,
                T::Continuous => JointKind::Continuous,
                T::Prismatic => JointKind::Prismatic,
                ref other => {
                    return Err(invalid(format!(
                        "joint `{}` has type {other:?}; only revolute, continuous, prismatic \
                         and fixed joints are supported",
                        joint.name
                    )));
                }
            };
            let lim = &joint.limit;
            let (lower, upper) = match kind {
                JointKind::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
                _ => (lim.lower, lim.upper),
            };
            if lower.is_nan() || upper.is_nan() || lower > upper {
                return Err(invalid(format!(
                    "joint `{}` has limits lower {lower} > upper {upper}",
                    joint.name
                )));
            }
            let positive_or_inf = |v: f64| if v > 0.0 { v } else { f64::INFINITY };
            dof_of_joint[j] = Some(joints.len());
            joints.push(JointInfo {
                name: joint.name.clone(),
                kind,
                lower,
                upper,
                velocity: positive_or_inf(lim.velocity),
                effort: positive_or_inf(lim.effort),
                child: FrameId(topo_of_doc[doc_link[joint.child.link.as_str()]]),
            });
        }
        let mut links = Vec::with_capacity(order.len());
        for &d in &order {
            let l = &robot.links[d];
            let inertial = &l.inertial;
            let i = &inertial.inertia;
            let mass = inertial.mass.value;
            if !(mass.is_finite() && mass >= 0.0) {
                return Err(invalid(format!("link `{}` has mass {mass}", l.name)));
            }
            if !finite3(inertial.origin.xyz.0) || !finite3(inertial.origin.rpy.0) {
                return Err(invalid(format!(
                    "link `{}` has a non-finite inertial origin",
                    l.name
                )));
            }
            let inertia_i = Matrix3::new(
                i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
            );
            let r_i = rpy_matrix(inertial.origin.rpy.0);
            let (parent, joint_name, origin_rot, origin_pos, motion) = match parent_joint[d] {
                None => (
                    None,
                    String::new(),
                    Matrix3::identity(),
                    Vector3::zeros(),
                    Motion::Fixed,
                ),
                Some(j) => {
                    let joint = &robot.joints[j];
                    let o = &joint.origin;
                    if !finite3(o.xyz.0) || !finite3(o.rpy.0) || !finite3(joint.axis.xyz.0) {
                        return Err(invalid(format!(
                            "joint `{}` has a non-finite origin or axis",
                            joint.name
                        )));
                    }
                    let parent = topo_of_doc[doc_link[joint.parent.link.as_str()]];
                    let motion = match dof_of_joint[j] {
                        None => Motion::Fixed,
                        Some(dof) => {
                            let axis = Unit::try_new(Vector3::from(joint.axis.xyz.0), 1e-9)
                                .ok_or_else(|| {
                                    invalid(format!("joint `{}` has a zero axis", joint.name))
                                })?
                                .into_inner();
                            if joints[dof].kind == JointKind::Prismatic {
                                Motion::Prismatic { dof, axis }
                            } else {
                                Motion::Revolute { dof, axis }
                            }
                        }
                    };
                    (
                        Some(parent),
                        joint.name.clone(),
                        rpy_matrix(o.rpy.0),
                        Vector3::from(o.xyz.0),
                        motion,
                    )
                }
            };
            links.push(LinkInfo {
                name: l.name.clone(),
                parent,
                joint_name,
                origin_rot,
                origin_pos,
                motion,
                mass_kg: mass,
                com_local_m: Vector3::from(inertial.origin.xyz.0),
                inertia_local: r_i * inertia_i * r_i.transpose(),
            });
        }
        let total_mass_kg: f64 = links.iter().map(|l| l.mass_kg).sum();
        if total_mass_kg <= 0.0 {
            return Err(invalid("the robot has zero total mass".into()));
        }
        let link_index = links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.clone(), i))
            .collect();
        let joint_index = joints
            .iter()
            .enumerate()
            .map(|(i, j)| (j.name.clone(), i))
            .collect();
        Ok(RobotModel {
            name: robot.name.clone(),
            links,
            joints,
            link_index,
            joint_index,
            total_mass_kg,
        })
    }

    /// The URDF robot name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Number of non-fixed joints `n` (the length of `q`).
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Number of generalised velocities, `6 + n` (base twist, then joints).
    pub fn nv(&self) -> usize {
        6 + self.joints.len()
    }

    /// Number of links (frames), including fixed frames.
    pub fn frame_count(&self) -> usize {
        self.links.len()
    }

    /// The non-fixed joints, in URDF document order (the project's joint order).
    pub fn joints(&self) -> &[JointInfo] {
        &self.joints
    }

    /// Names of the non-fixed joints, in joint order.
    pub fn joint_names(&self) -> Vec<String> {
        self.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// Dof index of a non-fixed joint.
    pub fn joint_index(&self, name: &str) -> Result<usize, ModelError> {
        self.joint_index
            .get(name)
            .copied()
            .ok_or_else(|| ModelError::UnknownJoint { name: name.into() })
    }

    /// The frame of a link (every fixed frame of the URDF is a link).
    pub fn frame_id(&self, name: &str) -> Result<FrameId, ModelError> {
        self.link_index
            .get(name)
            .map(|&i| FrameId(i))
            .ok_or_else(|| ModelError::UnknownFrame { name: name.into() })
    }

    /// Name of a frame; `None` if the id is out of range.
    pub fn frame_name(&self, id: FrameId) -> Option<&str> {
        self.links.get(id.0).map(|l| l.name.as_str())
    }

    /// The root link (the floating base).
    pub fn root(&self) -> FrameId {
        FrameId(0)
    }

    /// Parent frame of a frame; `None` for the root or an out-of-range id.
    pub fn parent(&self, id: FrameId) -> Option<FrameId> {
        self.links.get(id.0).and_then(|l| l.parent).map(FrameId)
    }

    /// Name of the joint attaching a frame to its parent (empty for the root).
    pub fn parent_joint_name(&self, id: FrameId) -> Option<&str> {
        self.links.get(id.0).map(|l| l.joint_name.as_str())
    }

    /// Mass of one link, kg.
    pub fn link_mass_kg(&self, id: FrameId) -> Option<f64> {
        self.links.get(id.0).map(|l| l.mass_kg)
    }

    /// Centre of mass of one link in its own frame, m.
    pub fn link_com_local_m(&self, id: FrameId) -> Option<Vector3<f64>> {
        self.links.get(id.0).map(|l| l.com_local_m)
    }

    /// Rotational inertia of one link about its centre of mass, in the link frame, kg*m^2.
    pub fn link_inertia(&self, id: FrameId) -> Option<Matrix3<f64>> {
        self.links.get(id.0).map(|l| l.inertia_local)
    }

    /// Total mass of the robot, kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.total_mass_kg
    }

    /// Whether `descendant` lies in the subtree rooted at `ancestor` (a frame is its own
    /// descendant).
    pub fn is_in_subtree(&self, descendant: FrameId, ancestor: FrameId) -> bool {
        let mut cur = Some(descendant.0);
        while let Some(c) = cur {
            if c == ancestor.0 {
                return true;
            }
            if c >= self.links.len() {
                return false;
            }
            cur = self.links[c].parent;
        }
        false
    }

    /// Dof indices of the joints between the root and `frame`, nearest the frame first.
    pub fn chain_dofs(&self, frame: FrameId) -> Vec<usize> {
        let mut out = Vec::new();
        let mut cur = Some(frame.0);
        while let Some(c) = cur.filter(|&c| c < self.links.len()) {
            match self.links[c].motion {
                Motion::Revolute { dof, .. } | Motion::Prismatic { dof, .. } => out.push(dof),
                Motion::Fixed => {}
            }
            cur = self.links[c].parent;
        }
        out
    }

    /// Lower and upper position limits of every joint, in joint order.
    pub fn position_limits(&self) -> (Vec<f64>, Vec<f64>) {
        (
            self.joints.iter().map(|j| j.lower).collect(),
            self.joints.iter().map(|j| j.upper).collect(),
        )
    }
}
