//! The static scene of a replay: the robot's links as drawn shapes (from the URDF's `visual`
//! geometry, or its `collision` geometry for a link without visuals) and the object's boxes.
//!
//! Lengths are integer millimetres, orientations unit quaternions `[x, y, z, w]` rounded to
//! 1e-4 (see [`super::quant`]), all in the frame named by each item.

use std::path::Path;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use serde_json::{Value, json};

use super::quant::{mm, quat};

/// The soles: the links whose collision box is a foot's contact rectangle (HRP-2's ankle roll
/// links), `[left, right]` as everywhere in `robot_io`.
pub const SOLE_LINKS: [&str; 2] = ["LLEG_LINK5", "RLEG_LINK5"];

/// One drawn primitive in its link's frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Full sizes along x, y, z, m.
    Box(Vector3<f64>),
    /// Radius and length along the local z axis, m.
    Cylinder(f64, f64),
    /// Radius, m.
    Sphere(f64),
}

/// A primitive at a pose in its link's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkShape {
    /// Pose of the primitive in the link frame.
    pub origin: Isometry3<f64>,
    /// The primitive.
    pub shape: Shape,
}

/// A link that has something to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawnLink {
    /// URDF link name (its world pose is recorded under this name every frame).
    pub name: String,
    /// Its primitives.
    pub shapes: Vec<LinkShape>,
}

/// The robot's drawable links, in URDF order.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotScene {
    /// Links with at least one primitive (massless sensor frames have none).
    pub links: Vec<DrawnLink>,
    /// The soles' contact rectangles `[left, right]`: the box in the sole link's frame, if the
    /// URDF has one (the support polygon is drawn from them).
    pub soles: [Option<LinkShape>; 2],
}

fn iso(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, yaw] = p.rpy.0;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, pi, yaw),
    )
}

fn shape(g: &urdf_rs::Geometry) -> Option<Shape> {
    let ok = |x: f64| x.is_finite() && x > 0.0;
    match g {
        urdf_rs::Geometry::Box { size } if size.0.iter().all(|s| ok(*s)) => {
            Some(Shape::Box(Vector3::from(size.0)))
        }
        urdf_rs::Geometry::Cylinder { radius, length }
        | urdf_rs::Geometry::Capsule { radius, length }
            if ok(*radius) && ok(*length) =>
        {
            Some(Shape::Cylinder(*radius, *length))
        }
        urdf_rs::Geometry::Sphere { radius } if ok(*radius) => Some(Shape::Sphere(*radius)),
        _ => None,
    }
}

impl RobotScene {
    /// Reads the drawable links of the URDF at `path`.
    pub fn from_urdf_file(path: &Path) -> Result<RobotScene, String> {
        let robot = urdf_rs::read_file(path)
            .map_err(|e| format!("cannot read the robot `{}`: {e}", path.display()))?;
        Ok(Self::from_urdf(&robot))
    }

    /// The drawable links of a parsed URDF.
    pub fn from_urdf(robot: &urdf_rs::Robot) -> RobotScene {
        let mut links = Vec::new();
        let mut soles = [None, None];
        for l in &robot.links {
            let visual: Vec<LinkShape> = l
                .visual
                .iter()
                .filter_map(|v| {
                    Some(LinkShape {
                        origin: iso(&v.origin),
                        shape: shape(&v.geometry)?,
                    })
                })
                .collect();
            let collision: Vec<LinkShape> = l
                .collision
                .iter()
                .filter_map(|c| {
                    Some(LinkShape {
                        origin: iso(&c.origin),
                        shape: shape(&c.geometry)?,
                    })
                })
                .collect();
            if let Some(side) = SOLE_LINKS.iter().position(|s| *s == l.name) {
                soles[side] = collision
                    .iter()
                    .chain(&visual)
                    .find(|s| matches!(s.shape, Shape::Box(_)))
                    .cloned();
            }
            let shapes = if visual.is_empty() { collision } else { visual };
            if !shapes.is_empty() {
                links.push(DrawnLink {
                    name: l.name.clone(),
                    shapes,
                });
            }
        }
        RobotScene { links, soles }
    }

    /// The scene's `links` JSON: `[{name, shapes: [{type, xyz_mm, quat, size_mm | radius_mm,
    /// length_mm}]}]`.
    pub fn links_json(&self) -> Value {
        Value::Array(
            self.links
                .iter()
                .map(|l| {
                    json!({
                        "name": l.name,
                        "shapes": l.shapes.iter().map(shape_json).collect::<Vec<_>>(),
                    })
                })
                .collect(),
        )
    }
}

/// One primitive as JSON (see [`RobotScene::links_json`]).
pub fn shape_json(s: &LinkShape) -> Value {
    let t = s.origin.translation.vector;
    let mut v = json!({
        "xyz_mm": [mm(t.x), mm(t.y), mm(t.z)],
        "quat": quat(&s.origin.rotation),
    });
    let m = v.as_object_mut().expect("a json object");
    match &s.shape {
        Shape::Box(size) => {
            m.insert("type".into(), json!("box"));
            m.insert(
                "size_mm".into(),
                json!([mm(size.x), mm(size.y), mm(size.z)]),
            );
        }
        Shape::Cylinder(r, l) => {
            m.insert("type".into(), json!("cylinder"));
            m.insert("radius_mm".into(), json!(mm(*r)));
            m.insert("length_mm".into(), json!(mm(*l)));
        }
        Shape::Sphere(r) => {
            m.insert("type".into(), json!("sphere"));
            m.insert("radius_mm".into(), json!(mm(*r)));
        }
    }
    v
}

/// The object's boxes as JSON: `{name, boxes: [{size_mm, center_mm}]}` in the object frame.
pub fn object_json(k: &haul_sim::ObjectKinematics) -> Value {
    let v = |x: &Vector3<f64>| json!([mm(x.x), mm(x.y), mm(x.z)]);
    json!({
        "name": k.name,
        "boxes": k.boxes.iter().map(|b| json!({
            "size_mm": v(&b.size_m),
            "center_mm": v(&b.center_m),
        })).collect::<Vec<_>>(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hrp2_urdf_gives_every_visual_link_and_both_soles() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let s = RobotScene::from_urdf_file(&root.join("robots/hrp2/hrp2.urdf")).unwrap();
        assert_eq!(s.links.len(), 31);
        assert!(s.soles.iter().all(Option::is_some));
        assert!(RobotScene::from_urdf_file(&root.join("no/such.urdf")).is_err());
    }
}
