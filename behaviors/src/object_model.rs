//! What the robot knows of an object: its kinematic parameters only (paper Fig. 3, Θ_OK).
//!
//! An [`ObjectModel`] holds the object's initial pose in the world, its shape as one or more
//! boxes and its grasp-point candidates. It has no field for mass, centre of mass or friction
//! (Θ_OP): those the robot must never know, and the type makes that impossible.
//!
//! # The object frame
//! Origin on the floor under the centre of the footprint, x pointing away from the robot (the
//! "front" of the object is its +x side, the "back" faces the robot), y to the robot's left,
//! z up. Boxes and grasp points are given in this frame. World frame, units and signs follow
//! [`crate::robot_io`].
//!
//! # YAML
//! The catalog files `objects/*.yaml` carry a `kinematic:` mapping with exactly the fields of
//! [`KinematicSpec`]; [`ObjectModel::from_catalog_yaml`] reads that part and ignores the rest
//! (the `physical:` part is for the simulator only and is never deserialised here).

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;
use std::fmt;

/// Tolerance, m, for deciding which box bottoms lie on the contact plane. Catalog geometry is
/// given to the millimetre, so faces closer than 1e-6 m are the same face.
const PLANE_TOL_M: f64 = 1e-6;

/// An error in an object description, with where it was found.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectModelError {
    /// Where: a file name, or a description of the source.
    pub origin: String,
    /// 1-based line and column in the YAML source, when known.
    pub line_column: Option<(usize, usize)>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ObjectModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line_column {
            Some((l, c)) => write!(f, "{}:{}:{}: {}", self.origin, l, c, self.message),
            None => write!(f, "{}: {}", self.origin, self.message),
        }
    }
}

impl std::error::Error for ObjectModelError {}

/// The object pose as written in YAML: position (m) and roll/pitch/yaw (rad).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseSpec {
    /// Position of the object frame origin in the world, m.
    pub xyz: [f64; 3],
    /// Roll, pitch, yaw, rad; rotation `Rz(yaw) * Ry(pitch) * Rx(roll)`.
    pub rpy: [f64; 3],
}

/// One box of the object's shape, object frame.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeBox {
    /// Size `[x depth, y width, z height]`, m; each positive.
    pub size: [f64; 3],
    /// Centre of the box in the object frame, m. Box edges are parallel to the frame axes.
    pub center: [f64; 3],
}

impl ShapeBox {
    /// Volume, m^3.
    pub fn volume_m3(&self) -> f64 {
        self.size[0] * self.size[1] * self.size[2]
    }

    /// Height of the bottom face in the object frame, m.
    pub fn bottom_z_m(&self) -> f64 {
        self.center[2] - 0.5 * self.size[2]
    }

    /// Height of the top face in the object frame, m.
    pub fn top_z_m(&self) -> f64 {
        self.center[2] + 0.5 * self.size[2]
    }
}

/// A named pair of grasp points, one per hand, on the object's side faces (object frame, m).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspPair {
    /// Name of the candidate, e.g. `low` or `high`.
    pub name: String,
    /// Left hand point (on the +y side face), object frame, m.
    pub left: [f64; 3],
    /// Right hand point (on the -y side face), object frame, m.
    pub right: [f64; 3],
}

impl GraspPair {
    /// Midpoint of the two hand points, object frame, m.
    pub fn midpoint_m(&self) -> Vector3<f64> {
        0.5 * (Vector3::from(self.left) + Vector3::from(self.right))
    }

    /// Mean height of the two hand points above the object frame origin, m.
    pub fn height_m(&self) -> f64 {
        0.5 * (self.left[2] + self.right[2])
    }
}

/// The `kinematic:` part of an object file, as written.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KinematicSpec {
    /// Initial pose of the object frame in the world.
    pub pose: PoseSpec,
    /// Shape: one or more boxes, object frame.
    pub boxes: Vec<ShapeBox>,
    /// Grasp-point candidates.
    pub grasp_points: Vec<GraspPair>,
}

/// A whole catalog file, of which only `name` and `kinematic` are read.
#[derive(Deserialize)]
struct CatalogView {
    name: String,
    kinematic: KinematicSpec,
}

/// A bottom edge of the contact hull: a segment in the object frame on the floor plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BottomEdge {
    /// First end, object frame, m (the right end for front/back edges, the back end for
    /// left/right edges).
    pub start_m: Point3<f64>,
    /// Second end, object frame, m.
    pub end_m: Point3<f64>,
    /// Unit direction of the edge used as a rotation axis: +y of the object frame for the front
    /// and back edges, +x for the left and right edges (fixed even if the edge degenerates to a
    /// point, as for a footprint whose extreme is a single vertex).
    pub axis: Vector3<f64>,
}

impl BottomEdge {
    /// Midpoint of the edge, object frame, m.
    pub fn midpoint_m(&self) -> Point3<f64> {
        nalgebra::center(&self.start_m, &self.end_m)
    }
}

/// What the robot may know of an object: kinematic parameters only (paper Fig. 3).
///
/// Built only through [`ObjectModel::from_spec`] or [`ObjectModel::from_catalog_yaml`], which
/// validate it, so every model has at least one positive box and one grasp candidate and the
/// hull helpers below never see an empty shape.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectModel {
    name: String,
    pose: Isometry3<f64>,
    boxes: Vec<ShapeBox>,
    grasp_points: Vec<GraspPair>,
}

fn err(origin: &str, message: String) -> ObjectModelError {
    ObjectModelError {
        origin: origin.to_string(),
        line_column: None,
        message,
    }
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl ObjectModel {
    /// Builds and validates a model from its `kinematic:` part. `origin` names the source in
    /// error messages. Fails on: no box, a non-positive or non-finite size, a non-finite number,
    /// no grasp candidate, an empty or duplicate candidate name, or a candidate whose left point
    /// is not to the left (+y) of its right point.
    pub fn from_spec(
        name: &str,
        spec: &KinematicSpec,
        origin: &str,
    ) -> Result<ObjectModel, ObjectModelError> {
        if !finite(&spec.pose.xyz) || !finite(&spec.pose.rpy) {
            return Err(err(origin, "pose has a non-finite number".into()));
        }
        if spec.boxes.is_empty() {
            return Err(err(origin, "shape needs at least one box".into()));
        }
        for (i, b) in spec.boxes.iter().enumerate() {
            if !finite(&b.size) || !finite(&b.center) {
                return Err(err(origin, format!("box {i} has a non-finite number")));
            }
            if b.size.iter().any(|s| *s <= 0.0) {
                return Err(err(
                    origin,
                    format!("box {i} size {:?} must be positive", b.size),
                ));
            }
        }
        if spec.grasp_points.is_empty() {
            return Err(err(
                origin,
                "needs at least one grasp-point candidate".into(),
            ));
        }
        for (i, g) in spec.grasp_points.iter().enumerate() {
            if g.name.trim().is_empty() {
                return Err(err(
                    origin,
                    format!("grasp candidate {i} has an empty name"),
                ));
            }
            if spec.grasp_points[..i].iter().any(|o| o.name == g.name) {
                return Err(err(
                    origin,
                    format!("grasp candidate name `{}` repeats", g.name),
                ));
            }
            if !finite(&g.left) || !finite(&g.right) {
                return Err(err(
                    origin,
                    format!("grasp candidate `{}` has a non-finite number", g.name),
                ));
            }
            if g.left[1] <= g.right[1] {
                return Err(err(
                    origin,
                    format!(
                        "grasp candidate `{}`: left point y {} must exceed right point y {}",
                        g.name, g.left[1], g.right[1]
                    ),
                ));
            }
        }
        let [r, p, y] = spec.pose.rpy;
        Ok(ObjectModel {
            name: name.to_string(),
            pose: Isometry3::from_parts(
                Translation3::from(Vector3::from(spec.pose.xyz)),
                UnitQuaternion::from_euler_angles(r, p, y),
            ),
            boxes: spec.boxes.clone(),
            grasp_points: spec.grasp_points.clone(),
        })
    }

    /// No object at all (a robot mission in an empty world, e.g. walking alone): no boxes, no
    /// grasp candidates, at the world origin. Leaves that need an object fail on it with "no
    /// grasp pair".
    pub fn none() -> ObjectModel {
        ObjectModel {
            name: "none".into(),
            pose: Isometry3::identity(),
            boxes: Vec::new(),
            grasp_points: Vec::new(),
        }
    }

    /// Reads the `name` and `kinematic:` parts of a catalog file (`objects/NAME.yaml`), ignoring
    /// every other part. Errors carry `origin:line:column` when YAML locates them.
    pub fn from_catalog_yaml(src: &str, origin: &str) -> Result<ObjectModel, ObjectModelError> {
        let view: CatalogView = serde_yaml::from_str(src).map_err(|e| ObjectModelError {
            origin: origin.to_string(),
            line_column: e.location().map(|l| (l.line(), l.column())),
            message: e.to_string(),
        })?;
        ObjectModel::from_spec(&view.name, &view.kinematic, origin)
    }

    /// Object name (catalog name).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Initial pose of the object frame in the world.
    pub fn pose(&self) -> &Isometry3<f64> {
        &self.pose
    }

    /// The same object placed at another initial pose (e.g. where a previous strategy left it).
    pub fn with_pose(&self, pose: Isometry3<f64>) -> ObjectModel {
        ObjectModel {
            pose,
            ..self.clone()
        }
    }

    /// Shape boxes, object frame.
    pub fn boxes(&self) -> &[ShapeBox] {
        &self.boxes
    }

    /// Grasp-point candidates.
    pub fn grasp_points(&self) -> &[GraspPair] {
        &self.grasp_points
    }

    /// Centre of the shape, object frame, m: the volume-weighted centroid of the boxes (boxes
    /// are assumed not to overlap). Stands in for the unknown centre of mass (Sec. III-D 2).
    pub fn shape_centre_m(&self) -> Point3<f64> {
        let total: f64 = self.boxes.iter().map(ShapeBox::volume_m3).sum();
        let sum = self.boxes.iter().fold(Vector3::zeros(), |acc, b| {
            acc + Vector3::from(b.center) * b.volume_m3()
        });
        Point3::from(sum / total)
    }

    /// Height of the contact plane (the lowest box bottom) in the object frame, m; zero for a
    /// catalog object, whose frame origin is on the floor.
    pub fn bottom_z_m(&self) -> f64 {
        self.boxes
            .iter()
            .map(ShapeBox::bottom_z_m)
            .fold(f64::INFINITY, f64::min)
    }

    /// Height of the highest box top in the object frame, m.
    pub fn top_z_m(&self) -> f64 {
        self.boxes
            .iter()
            .map(ShapeBox::top_z_m)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Convex hull of the bottom contact face, object frame, counter-clockwise seen from above,
    /// on the contact plane. Built from the bottom rectangles of the boxes whose bottom lies on
    /// the contact plane (paper Sec. III-E 2: contact approximated by the convex hull).
    pub fn contact_hull_m(&self) -> Vec<Point3<f64>> {
        let z0 = self.bottom_z_m();
        let mut pts: Vec<(f64, f64)> = Vec::new();
        for b in self
            .boxes
            .iter()
            .filter(|b| (b.bottom_z_m() - z0).abs() <= PLANE_TOL_M)
        {
            let (hx, hy) = (0.5 * b.size[0], 0.5 * b.size[1]);
            for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                pts.push((b.center[0] + sx * hx, b.center[1] + sy * hy));
            }
        }
        convex_hull_ccw(pts)
            .into_iter()
            .map(|(x, y)| Point3::new(x, y, z0))
            .collect()
    }

    /// Hull vertices within [`PLANE_TOL_M`] of the extreme of `key` (maximum), sorted by `sort`.
    fn extreme_points(
        &self,
        key: impl Fn(&Point3<f64>) -> f64,
        sort: impl Fn(&Point3<f64>) -> f64,
    ) -> Vec<Point3<f64>> {
        let hull = self.contact_hull_m();
        let best = hull.iter().map(&key).fold(f64::NEG_INFINITY, f64::max);
        let mut v: Vec<Point3<f64>> = hull
            .into_iter()
            .filter(|p| key(p) >= best - PLANE_TOL_M)
            .collect();
        v.sort_by(|a, b| sort(a).total_cmp(&sort(b)));
        v
    }

    fn edge(&self, key: impl Fn(&Point3<f64>) -> f64, along_y: bool) -> BottomEdge {
        let sort = move |p: &Point3<f64>| if along_y { p.y } else { p.x };
        let pts = self.extreme_points(key, sort);
        // The hull of at least one box has four vertices, so `pts` is never empty.
        let start = pts[0];
        let end = pts[pts.len() - 1];
        BottomEdge {
            start_m: start,
            end_m: end,
            axis: if along_y { Vector3::y() } else { Vector3::x() },
        }
    }

    /// The front bottom edge (largest x, away from the robot), object frame.
    pub fn front_bottom_edge(&self) -> BottomEdge {
        self.edge(|p| p.x, true)
    }

    /// The back bottom edge (smallest x, facing the robot), object frame.
    pub fn back_bottom_edge(&self) -> BottomEdge {
        self.edge(|p| -p.x, true)
    }

    /// The left bottom edge (largest y), object frame.
    pub fn left_bottom_edge(&self) -> BottomEdge {
        self.edge(|p| p.y, false)
    }

    /// The right bottom edge (smallest y), object frame.
    pub fn right_bottom_edge(&self) -> BottomEdge {
        self.edge(|p| -p.y, false)
    }

    /// A bottom corner: the hull vertex extreme in the direction `(sx, sy)` with `sx` = +1 for
    /// front, -1 for back and `sy` = +1 for left, -1 for right, object frame.
    pub fn bottom_corner(&self, front: bool, left: bool) -> Point3<f64> {
        let sx = if front { 1.0 } else { -1.0 };
        let sy = if left { 1.0 } else { -1.0 };
        let hull = self.contact_hull_m();
        let mut best = hull[0];
        for p in hull {
            if sx * p.x + sy * p.y > sx * best.x + sy * best.y + PLANE_TOL_M {
                best = p;
            }
        }
        best
    }

    /// The four named bottom corners `[left_front, right_front, left_back, right_back]`.
    pub fn bottom_corners(&self) -> [Point3<f64>; 4] {
        [
            self.bottom_corner(true, true),
            self.bottom_corner(true, false),
            self.bottom_corner(false, true),
            self.bottom_corner(false, false),
        ]
    }

    /// The grasp candidate with this name, if any.
    pub fn grasp_pair(&self, name: &str) -> Option<&GraspPair> {
        self.grasp_points.iter().find(|g| g.name == name)
    }
}

/// 2-D convex hull (Andrew's monotone chain), counter-clockwise, collinear points dropped.
fn convex_hull_ccw(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup_by(|a, b| (a.0 - b.0).abs() <= PLANE_TOL_M && (a.1 - b.1).abs() <= PLANE_TOL_M);
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 1e-12
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}
