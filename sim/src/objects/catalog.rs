//! Reads object files (`objects/NAME.yaml`). A bad file gets an error naming the file, line and
//! column; nothing here panics.

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;

use crate::error::SimError;

use super::locate;
use super::spec::{GraspPair, ObjectBox, ObjectKinematics, ObjectPhysics, ObjectSpec, Strategy};
use crate::disturbance::Disturbance;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FilePose {
    xyz: [f64; 3],
    rpy: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileBox {
    size: [f64; 3],
    center: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileGrasp {
    name: String,
    left: [f64; 3],
    right: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileKinematic {
    pose: FilePose,
    boxes: Vec<FileBox>,
    grasp_points: Vec<FileGrasp>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FilePhysical {
    mass_kg: f64,
    com_offset_m: [f64; 3],
    #[serde(default)]
    inertia_kgm2: Option<[f64; 3]>,
    floor_friction: f64,
    #[serde(default)]
    casters: bool,
    /// Scripted disturbances (a person pushing, a weight put on): part of the physical world.
    #[serde(default)]
    disturbances: Vec<FileDisturbance>,
}

/// One scripted disturbance in an object file (`physical.disturbances`): exactly one of
/// `push: { start_s, duration_s, force_n: [x, y, z], point_m: [x, y, z] }` (world force,
/// object-frame point) or `add_mass: { at_s, mass_kg, point_m: [x, y, z] }` (object-frame point).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileDisturbance {
    #[serde(default)]
    push: Option<FilePush>,
    #[serde(default)]
    add_mass: Option<FileAddMass>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FilePush {
    start_s: f64,
    duration_s: f64,
    force_n: [f64; 3],
    point_m: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileAddMass {
    at_s: f64,
    mass_kg: f64,
    point_m: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ObjectFile {
    name: String,
    description: String,
    expected_strategy: Strategy,
    kinematic: FileKinematic,
    physical: FilePhysical,
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// One problem found by validation: the dotted path of the value it is about
/// (`physical.mass_kg`, `kinematic.grasp_points.1.left`) and what is wrong.
type Issue = (String, String);

/// Parses one object file's text; `path` only names the file in errors. A YAML or shape error
/// (a missing or unknown field, a wrong type) is reported alone, where serde found it; every
/// value error is reported at once, each at the value or list entry it is about.
pub fn parse_object(text: &str, path: &Path) -> Result<ObjectSpec, SimError> {
    let file: ObjectFile = serde_yaml::from_str(text).map_err(|e| {
        let loc = e.location();
        SimError::ObjectFile {
            path: path.to_path_buf(),
            line: loc.as_ref().map(|l| l.line()),
            column: loc.as_ref().map(|l| l.column()),
            message: e.to_string(),
        }
    })?;
    let mut issues: Vec<Issue> = Vec::new();
    let spec = validate(file, &mut issues);
    if issues.is_empty() {
        return Ok(spec);
    }
    let tree = locate::parse(text);
    let mut errors: Vec<SimError> = issues
        .into_iter()
        .map(|(at, message)| {
            let node = tree.as_ref().map(|t| t.find(&at));
            SimError::ObjectFile {
                path: path.to_path_buf(),
                line: node.map(|n| n.line),
                column: node.map(|n| n.column),
                message,
            }
        })
        .collect();
    if errors.len() == 1 {
        return Err(errors.remove(0));
    }
    Err(SimError::Several(errors))
}

fn validate(file: ObjectFile, issues: &mut Vec<Issue>) -> ObjectSpec {
    let mut bad = |at: String, message: String| issues.push((at, message));
    let finite = |a: &[f64]| a.iter().all(|v| v.is_finite());
    let p = &file.physical;
    let mut disturbances = Vec::new();
    for (i, d) in p.disturbances.iter().enumerate() {
        let at = format!("physical.disturbances.{i}");
        let d = match (&d.push, &d.add_mass) {
            (Some(f), None) => Disturbance::ObjectForce {
                start_s: f.start_s,
                duration_s: f.duration_s,
                force_n: v3(f.force_n),
                point_object_m: v3(f.point_m),
            },
            (None, Some(a)) => Disturbance::AddMass {
                at_s: a.at_s,
                mass_kg: a.mass_kg,
                point_object_m: v3(a.point_m),
            },
            _ => {
                bad(
                    at,
                    format!("disturbances[{i}] needs exactly one of `push` or `add_mass`"),
                );
                continue;
            }
        };
        if let Err(e) = d.validate() {
            bad(at, format!("disturbances[{i}]: {e}"));
        }
        disturbances.push(d);
    }
    if !(p.mass_kg.is_finite() && p.mass_kg > 0.0) {
        bad(
            "physical.mass_kg".into(),
            format!("mass_kg must be positive, got {}", p.mass_kg),
        );
    }
    if !(p.floor_friction.is_finite() && p.floor_friction >= 0.0) {
        bad(
            "physical.floor_friction".into(),
            format!("floor_friction must be >= 0, got {}", p.floor_friction),
        );
    }
    if !finite(&p.com_offset_m) {
        bad(
            "physical.com_offset_m".into(),
            "com_offset_m must be finite".into(),
        );
    }
    if let Some(i) = p.inertia_kgm2
        && !(finite(&i) && i.iter().all(|v| *v > 0.0))
    {
        bad(
            "physical.inertia_kgm2".into(),
            "inertia_kgm2 must be positive".into(),
        );
    }
    let k = &file.kinematic;
    if k.boxes.is_empty() {
        bad(
            "kinematic.boxes".into(),
            "at least one box is needed".into(),
        );
    }
    let mut good_boxes = Vec::new();
    for (i, b) in k.boxes.iter().enumerate() {
        if !(finite(&b.size) && finite(&b.center) && b.size.iter().all(|s| *s > 0.0)) {
            bad(
                format!("kinematic.boxes.{i}"),
                format!("box {i}: sizes must be positive and finite, centre finite"),
            );
        } else {
            good_boxes.push(b);
        }
    }
    if !(finite(&k.pose.xyz) && finite(&k.pose.rpy)) {
        bad("kinematic.pose".into(), "pose must be finite".into());
    }
    for (i, g) in k.grasp_points.iter().enumerate() {
        for (side, point) in [("left", g.left), ("right", g.right)] {
            let at = format!("kinematic.grasp_points.{i}.{side}");
            if !finite(&point) {
                bad(
                    at,
                    format!("grasp point `{}`: {side} is not finite", g.name),
                );
            } else if !good_boxes.is_empty() && !good_boxes.iter().any(|b| on_box_face(b, point)) {
                bad(
                    at,
                    format!(
                        "grasp point `{}`: {side} [{:.3}, {:.3}, {:.3}] m is not on a face of the object's boxes (within {} mm); a hand grasps a face",
                        g.name,
                        point[0],
                        point[1],
                        point[2],
                        ON_FACE_TOLERANCE_M * 1000.0
                    ),
                );
            }
        }
    }
    let start_pose = Isometry3::from_parts(
        Translation3::new(k.pose.xyz[0], k.pose.xyz[1], k.pose.xyz[2]),
        UnitQuaternion::from_euler_angles(k.pose.rpy[0], k.pose.rpy[1], k.pose.rpy[2]),
    );
    ObjectSpec {
        kinematic: ObjectKinematics {
            name: file.name,
            description: file.description,
            start_pose,
            boxes: k
                .boxes
                .iter()
                .map(|b| ObjectBox {
                    size_m: v3(b.size),
                    center_m: v3(b.center),
                })
                .collect(),
            grasp_points: k
                .grasp_points
                .iter()
                .map(|g| GraspPair {
                    name: g.name.clone(),
                    left_m: v3(g.left),
                    right_m: v3(g.right),
                })
                .collect(),
        },
        physical: ObjectPhysics {
            mass_kg: p.mass_kg,
            com_offset_m: v3(p.com_offset_m),
            inertia_kgm2: p.inertia_kgm2.map(v3),
            floor_friction: p.floor_friction,
            casters: p.casters,
            disturbances,
        },
        expected_strategy: file.expected_strategy,
    }
}

/// How far a grasp point may lie from a box face, m (the catalog writes points to 0.1 mm).
pub const ON_FACE_TOLERANCE_M: f64 = 0.001;

/// Whether `p` (object frame) lies on a face of box `b`: within the box, grown by the
/// tolerance, and within the tolerance of one of its six face planes.
fn on_box_face(b: &FileBox, p: [f64; 3]) -> bool {
    let tol = ON_FACE_TOLERANCE_M;
    let d: Vec<f64> = (0..3)
        .map(|i| (p[i] - b.center[i]).abs() - b.size[i] / 2.0)
        .collect();
    d.iter().all(|x| *x <= tol) && d.iter().any(|x| x.abs() <= tol)
}

/// Reads one object file.
pub fn load_object_file(path: &Path) -> Result<ObjectSpec, SimError> {
    let text = std::fs::read_to_string(path).map_err(|e| SimError::ObjectFile {
        path: path.to_path_buf(),
        line: None,
        column: None,
        message: format!("cannot read: {e}"),
    })?;
    parse_object(&text, path)
}

/// Path of catalog entry `name` in `dir` (`dir/NAME.yaml`); the name must be a plain file stem.
pub fn catalog_path(dir: &Path, name: &str) -> Result<PathBuf, SimError> {
    let plain = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    let path = dir.join(format!("{name}.yaml"));
    if !plain || !path.is_file() {
        return Err(SimError::UnknownObject {
            name: name.to_string(),
            dir: dir.to_path_buf(),
        });
    }
    Ok(path)
}

/// Reads catalog entry `name` from `dir`.
pub fn load_catalog_object(dir: &Path, name: &str) -> Result<ObjectSpec, SimError> {
    load_object_file(&catalog_path(dir, name)?)
}

/// Names of every `*.yaml` entry in `dir`, sorted.
pub fn catalog_names(dir: &Path) -> Result<Vec<String>, SimError> {
    let entries = std::fs::read_dir(dir).map_err(|e| SimError::Config {
        message: format!("cannot list object catalog {}: {e}", dir.display()),
    })?;
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    Ok(names)
}
