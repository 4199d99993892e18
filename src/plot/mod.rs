//! The paper's figures of a mission as PNG files (`bt-run ... --plot DIR`).
//!
//! | file | paper | shows |
//! |---|---|---|
//! | `fig10_hand_force_z.png` | Fig. 10 | hands' z-force (left, right, sum) around the leaving-floor probe, f_z,th, verdict time |
//! | `fig11_tilt_slide.png` | Fig. 11 | x_h and θ_h since the tilt/slide probe start, x_h,th (eq. 20) and θ_h,th, verdict time |
//! | `fig15_hand_force.png` | Fig. 15 | measured against target hand force, x and z, both hands, whole run |
//!
//! A figure whose data is absent (no samples, no tilt/slide verdict) is skipped. Files are
//! never replaced: an existing file of a figure's name is an error naming it, and nothing is
//! written. Text uses the embedded DejaVu Sans ([`font`]), so no system font is needed.

pub mod error;
pub mod fig10;
pub mod fig11;
pub mod fig15;
pub mod fig_walk;
pub mod figure;
pub mod font;
pub mod output;
pub mod panel;
pub mod signals;

use std::path::{Path, PathBuf};

use haul_behaviors::leaves::MissionRecord;

pub use error::PlotError;
pub use fig_walk::{FIG_WALK_TOP, FIG_WALK_ZMP};
pub use fig10::FIG10;
pub use fig11::FIG11;
pub use fig15::FIG15;
pub use figure::{Figure, FigureSpec};

/// Every figure this module can write, in the order written.
pub const FIGURES: [FigureSpec; 5] = [FIG10, FIG11, FIG15, FIG_WALK_ZMP, FIG_WALK_TOP];

/// The figures `record` has data for (`object_xy_m`: the object's ground-truth path for the
/// walking top view, may be empty).
pub fn mission_figures(record: &MissionRecord, object_xy_m: &[(f64, f64)]) -> Vec<Figure> {
    [
        fig10::build(record),
        fig11::build(record),
        fig15::build(record),
        fig_walk::zmp_figure(record),
        fig_walk::top_view(record, object_xy_m),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// Files in `dir` that carry the name of one of [`FIGURES`] (whatever they hold).
pub fn existing_figure_files(dir: &Path) -> Vec<PathBuf> {
    FIGURES
        .iter()
        .map(|f| dir.join(f.file_name))
        .filter(|p| p.exists())
        .collect()
}

/// Writes the figures `record` has data for into `dir` (created if missing) and returns the
/// files written. Refuses, before writing anything, if a file of a figure's name exists.
pub fn write_mission_plots(
    record: &MissionRecord,
    object_xy_m: &[(f64, f64)],
    dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    font::ensure_font()?;
    std::fs::create_dir_all(dir).map_err(|e| PlotError::CreateDir {
        dir: dir.to_path_buf(),
        cause: e.to_string(),
    })?;
    let figures = mission_figures(record, object_xy_m);
    if let Some(path) = figures
        .iter()
        .map(|f| dir.join(f.spec.file_name))
        .find(|p| p.exists())
    {
        return Err(PlotError::Exists { path });
    }
    figures.iter().map(|f| f.write(dir)).collect()
}
