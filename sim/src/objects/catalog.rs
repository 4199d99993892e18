//! Reads object files (`objects/NAME.yaml`). A bad file gets an error naming the file, line and
//! column; nothing here panics.

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;

use crate::error::SimError;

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

/// 1-based line and column of the first `key:` in `text`, to locate semantic errors.
fn locate(text: &str, key: &str) -> (Option<usize>, Option<usize>) {
    let pat = format!("{key}:");
    for (i, line) in text.lines().enumerate() {
        if let Some(c) = line.find(&pat) {
            return (Some(i + 1), Some(c + 1));
        }
    }
    (None, None)
}

/// Parses one object file's text; `path` only names the file in errors.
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
    let bad = |key: &str, message: String| {
        let (line, column) = locate(text, key);
        SimError::ObjectFile {
            path: path.to_path_buf(),
            line,
            column,
            message,
        }
    };
    let finite = |a: &[f64]| a.iter().all(|v| v.is_finite());
    let p = &file.physical;
    let mut disturbances = Vec::new();
    for (i, d) in p.disturbances.iter().enumerate() {
        disturbances.push(match (&d.push, &d.add_mass) {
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
                return Err(bad(
                    "disturbances",
                    format!("disturbances[{i}] needs exactly one of `push` or `add_mass`"),
                ));
            }
        });
    }
    if let Some(e) = disturbances.iter().find_map(|d| d.validate().err()) {
        return Err(bad("disturbances", e.to_string()));
    }
    if !(p.mass_kg.is_finite() && p.mass_kg > 0.0) {
        return Err(bad(
            "mass_kg",
            format!("mass_kg must be positive, got {}", p.mass_kg),
        ));
    }
    if !(p.floor_friction.is_finite() && p.floor_friction >= 0.0) {
        return Err(bad(
            "floor_friction",
            format!("floor_friction must be >= 0, got {}", p.floor_friction),
        ));
    }
    if !finite(&p.com_offset_m) {
        return Err(bad("com_offset_m", "com_offset_m must be finite".into()));
    }
    if let Some(i) = p.inertia_kgm2
        && !(finite(&i) && i.iter().all(|v| *v > 0.0))
    {
        return Err(bad("inertia_kgm2", "inertia_kgm2 must be positive".into()));
    }
    let k = &file.kinematic;
    if k.boxes.is_empty() {
        return Err(bad("boxes", "at least one box is needed".into()));
    }
    for b in &k.boxes {
        if !(finite(&b.size) && finite(&b.center) && b.size.iter().all(|s| *s > 0.0)) {
            return Err(bad("boxes", "box sizes must be positive and finite".into()));
        }
    }
    if !(finite(&k.pose.xyz) && finite(&k.pose.rpy)) {
        return Err(bad("pose", "pose must be finite".into()));
    }
    for g in &k.grasp_points {
        if !(finite(&g.left) && finite(&g.right)) {
            return Err(bad(
                "grasp_points",
                format!("grasp point {} is not finite", g.name),
            ));
        }
    }
    let start_pose = Isometry3::from_parts(
        Translation3::new(k.pose.xyz[0], k.pose.xyz[1], k.pose.xyz[2]),
        UnitQuaternion::from_euler_angles(k.pose.rpy[0], k.pose.rpy[1], k.pose.rpy[2]),
    );
    Ok(ObjectSpec {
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
    })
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
