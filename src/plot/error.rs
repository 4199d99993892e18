//! [`PlotError`]: why a figure could not be written, naming the file.

use std::fmt;
use std::path::PathBuf;

/// A figure (or its folder) could not be written. Every variant names the path concerned.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PlotError {
    /// The output folder could not be created.
    CreateDir {
        /// The folder.
        dir: PathBuf,
        /// The operating system's reason.
        cause: String,
    },
    /// A file of the figure's name exists already; it is left untouched.
    Exists {
        /// The existing file.
        path: PathBuf,
    },
    /// The figure file could not be created or written.
    Io {
        /// The figure file.
        path: PathBuf,
        /// The operating system's (or the PNG encoder's) reason.
        cause: String,
    },
    /// Drawing the figure failed (the plotting library's reason).
    Draw {
        /// The figure file (removed again: no half-drawn figure is left behind).
        path: PathBuf,
        /// The plotting library's reason.
        cause: String,
    },
    /// The embedded font could not be loaded.
    Font {
        /// Why.
        cause: String,
    },
}

impl PlotError {
    /// The file or folder the error concerns (`None` for the embedded font).
    pub fn path(&self) -> Option<&PathBuf> {
        match self {
            PlotError::CreateDir { dir, .. } => Some(dir),
            PlotError::Exists { path }
            | PlotError::Io { path, .. }
            | PlotError::Draw { path, .. } => Some(path),
            PlotError::Font { .. } => None,
        }
    }
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::CreateDir { dir, cause } => {
                write!(
                    f,
                    "cannot create the plot folder `{}`: {cause}",
                    dir.display()
                )
            }
            PlotError::Exists { path } => write!(
                f,
                "figure file `{}` exists; pass --force to overwrite it",
                path.display()
            ),
            PlotError::Io { path, cause } => {
                write!(f, "cannot write figure `{}`: {cause}", path.display())
            }
            PlotError::Draw { path, cause } => {
                write!(f, "cannot draw figure `{}`: {cause}", path.display())
            }
            PlotError::Font { cause } => write!(
                f,
                "cannot load the embedded font assets/fonts/DejaVuSans.ttf: {cause}"
            ),
        }
    }
}

impl std::error::Error for PlotError {}
