//! `--object NAME|PATH`: a catalog name (`drawer`), a catalog file name (`drawer.yaml`, found in
//! `objects/`) or a path to an object file. An unknown name gets the catalog and the closest
//! name; `--list-objects` prints the catalog.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use haul_engine::closest;
use haul_sim::objects::{catalog_names, load_object_file};

/// What `--object` resolved to.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ObjectChoice {
    /// A catalog entry, `objects/NAME.yaml`.
    Catalog(String),
    /// An object file.
    File(PathBuf),
}

impl ObjectChoice {
    /// The form `haul_sim`'s world builder takes: the catalog name, or the file's path.
    pub fn to_arg(&self) -> String {
        match self {
            ObjectChoice::Catalog(n) => n.clone(),
            ObjectChoice::File(p) => p.display().to_string(),
        }
    }
}

fn catalog_hint(objects_dir: &Path, wanted: &str) -> String {
    let names = catalog_names(objects_dir).unwrap_or_default();
    let mut m = String::new();
    if let Some(c) = closest(wanted, names.iter().map(String::as_str)) {
        let _ = write!(m, " (did you mean `{c}`?)");
    }
    if names.is_empty() {
        let _ = write!(m, "; the catalog {} is empty", objects_dir.display());
    } else {
        let _ = write!(
            m,
            "; the catalog ({}) has: {} (`bt-run --list-objects` describes them)",
            objects_dir.display(),
            names.join(", ")
        );
    }
    m
}

/// Resolves `arg` (relative paths against `cwd`, then against the data root `root` and the
/// catalog `objects_dir`). Errors name what was looked for, the closest catalog name and the
/// catalog.
pub fn resolve_object(
    arg: &str,
    cwd: &Path,
    root: &Path,
    objects_dir: &Path,
) -> Result<ObjectChoice, String> {
    let looks_like_path =
        arg.contains('/') || arg.contains('\\') || arg.ends_with(".yaml") || arg.ends_with(".yml");
    if !looks_like_path {
        if objects_dir.join(format!("{arg}.yaml")).is_file() {
            return Ok(ObjectChoice::Catalog(arg.to_string()));
        }
        return Err(format!(
            "no object `{arg}` in the catalog{}",
            catalog_hint(objects_dir, arg)
        ));
    }
    let given = Path::new(arg);
    let candidates = [cwd.join(given), root.join(given), objects_dir.join(given)];
    if let Some(p) = candidates.iter().find(|p| p.is_file()) {
        return Ok(ObjectChoice::File(p.clone()));
    }
    let stem = given
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    Err(format!(
        "no object file `{arg}` (looked in {}, {} and {}){}",
        cwd.display(),
        root.display(),
        objects_dir.display(),
        catalog_hint(objects_dir, &stem)
    ))
}

/// `--list-objects`: every catalog entry with the strategy its statics predict and its
/// description; a file that does not load is listed with its error.
pub fn list_objects(objects_dir: &Path) -> Result<String, String> {
    let names = catalog_names(objects_dir).map_err(|e| e.to_string())?;
    let mut out = String::new();
    let _ = writeln!(out, "{:<20} {:<9} description", "object", "expected");
    for n in &names {
        match load_object_file(&objects_dir.join(format!("{n}.yaml"))) {
            Ok(spec) => {
                let expected = format!("{:?}", spec.expected_strategy).to_lowercase();
                let _ = writeln!(out, "{n:<20} {expected:<9} {}", spec.kinematic.description);
            }
            Err(e) => {
                let _ = writeln!(out, "{n:<20} {:<9} does not load: {e}", "-");
            }
        }
    }
    let _ = writeln!(out, "(from {})", objects_dir.display());
    Ok(out)
}
