//! The data root: the directory with `robots/` (the URDF) and `objects/` (the catalog), and by
//! default `trees/strategies/`.
//!
//! In order: `--root DIR`, then `HAUL_ROOT`, then the first directory at or above the tree
//! file that holds both `robots/` and `objects/` (the tree's repository), then the current
//! directory. A `--root` or `HAUL_ROOT` that is not a data root is an error, not skipped.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};

/// Which rule found the data root.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RootSource {
    /// `--root DIR`.
    Flag,
    /// The `HAUL_ROOT` environment variable.
    Env,
    /// Walking up from the tree file.
    TreeRepository,
    /// The current directory.
    CurrentDir,
}

impl RootSource {
    /// How the summary and stderr name it.
    pub fn describe(self) -> &'static str {
        match self {
            RootSource::Flag => "--root",
            RootSource::Env => "HAUL_ROOT",
            RootSource::TreeRepository => "the tree file's repository",
            RootSource::CurrentDir => "the current directory",
        }
    }
}

/// A data root and the rule that found it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DataRoot {
    /// The directory (absolute when it could be made so).
    pub dir: PathBuf,
    /// Which rule found it.
    pub source: RootSource,
}

/// Whether `dir` holds `robots/` and `objects/`.
pub fn is_data_root(dir: &Path) -> bool {
    dir.join("robots").is_dir() && dir.join("objects").is_dir()
}

fn absolute(p: &Path) -> PathBuf {
    std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf())
}

/// Finds the data root (see the module doc). `Ok(None)`: no rule found one (a tree of
/// built-in nodes needs none). `Err`: `--root` or `HAUL_ROOT` names a directory without
/// `robots/` and `objects/`.
pub fn find_data_root(
    flag: Option<&Path>,
    env: Option<&OsStr>,
    tree: Option<&Path>,
    cwd: &Path,
) -> Result<Option<DataRoot>, String> {
    let explicit = [
        (flag.map(Path::to_path_buf), RootSource::Flag),
        (
            env.filter(|v| !v.is_empty()).map(PathBuf::from),
            RootSource::Env,
        ),
    ];
    for (dir, source) in explicit {
        if let Some(dir) = dir {
            if !is_data_root(&dir) {
                return Err(format!(
                    "{} `{}` is not a haul data root: it needs robots/ and objects/",
                    source.describe(),
                    dir.display()
                ));
            }
            return Ok(Some(DataRoot {
                dir: absolute(&dir),
                source,
            }));
        }
    }
    if let Some(tree) = tree {
        let start = absolute(tree);
        if let Some(dir) = start.ancestors().skip(1).find(|d| is_data_root(d)) {
            return Ok(Some(DataRoot {
                dir: dir.to_path_buf(),
                source: RootSource::TreeRepository,
            }));
        }
    }
    Ok(is_data_root(cwd).then(|| DataRoot {
        dir: absolute(cwd),
        source: RootSource::CurrentDir,
    }))
}
