//! [`Figure`]: a titled grid of [`Panel`]s written as one PNG file.

use std::path::{Path, PathBuf};

use crate::plot::error::PlotError;
use crate::plot::font::FONT_FAMILY;
use crate::plot::output::render_png;
use crate::plot::panel::Panel;

/// A figure's file name and bitmap size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FigureSpec {
    /// File name inside the plot folder.
    pub file_name: &'static str,
    /// Width and height, pixels.
    pub size_px: (u32, u32),
}

/// A figure ready to draw.
#[derive(Clone, Debug)]
pub struct Figure {
    /// Name and size.
    pub spec: FigureSpec,
    /// Title across the top.
    pub title: String,
    /// Panel grid, `(rows, columns)`; panels fill it row by row.
    pub grid: (usize, usize),
    /// The panels (at most rows × columns are drawn).
    pub panels: Vec<Panel>,
}

impl Figure {
    /// Writes the figure as `dir/<file_name>`, never replacing an existing file; returns the
    /// path written.
    pub fn write(&self, dir: &Path) -> Result<PathBuf, PlotError> {
        let path = dir.join(self.spec.file_name);
        render_png(&path, self.spec.size_px, |root| {
            let body = root
                .titled(&self.title, (FONT_FAMILY, 24))
                .map_err(|e| e.to_string())?;
            let cells = body.split_evenly(self.grid);
            for (panel, cell) in self.panels.iter().zip(cells.iter()) {
                panel.draw(cell)?;
            }
            Ok(())
        })?;
        Ok(path)
    }
}
