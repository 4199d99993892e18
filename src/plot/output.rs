//! Writing one figure file: claim the name (never replacing a file), draw, encode as PNG; on
//! failure remove the claimed file so that no half-drawn figure is left.

use std::fs::OpenOptions;
use std::io::ErrorKind;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::{BitMapBackend, DrawingArea, IntoDrawingArea, WHITE};

use crate::plot::error::PlotError;

/// A drawing area over the whole bitmap of one figure.
pub type Canvas<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// Creates `path` (failing with [`PlotError::Exists`] if anything is there), lets `draw` paint
/// a white `size_px` canvas, and saves it as PNG (the format follows the `.png` extension).
pub fn render_png(
    path: &Path,
    size_px: (u32, u32),
    draw: impl FnOnce(&Canvas<'_>) -> Result<(), String>,
) -> Result<(), PlotError> {
    // create_new claims the name atomically: an existing file is never touched.
    match OpenOptions::new().write(true).create_new(true).open(path) {
        Ok(_) => {}
        Err(e) if e.kind() == ErrorKind::AlreadyExists => {
            return Err(PlotError::Exists {
                path: path.to_path_buf(),
            });
        }
        Err(e) => {
            return Err(PlotError::Io {
                path: path.to_path_buf(),
                cause: e.to_string(),
            });
        }
    }
    let result = paint(path, size_px, draw);
    if result.is_err() {
        // Best effort: the file is ours (created above) and holds nothing useful.
        let _ = std::fs::remove_file(path);
    }
    result
}

fn paint(
    path: &Path,
    size_px: (u32, u32),
    draw: impl FnOnce(&Canvas<'_>) -> Result<(), String>,
) -> Result<(), PlotError> {
    let draw_err = |cause: String| PlotError::Draw {
        path: path.to_path_buf(),
        cause,
    };
    let root = BitMapBackend::new(path, size_px).into_drawing_area();
    root.fill(&WHITE).map_err(|e| draw_err(e.to_string()))?;
    draw(&root).map_err(draw_err)?;
    root.present().map_err(|e| PlotError::Io {
        path: path.to_path_buf(),
        cause: e.to_string(),
    })
}
