//! The embedded font: DejaVu Sans (assets/fonts/, licence in LICENSE-DejaVu.txt next to it),
//! registered with plotters as `sans-serif` so that no system font (fontconfig) is needed.

use std::sync::OnceLock;

use plotters::style::{FontStyle, register_font};

use crate::plot::error::PlotError;

/// The font file, compiled in.
static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// The family name every figure uses (plotters' default family, so axis labels use it too).
pub const FONT_FAMILY: &str = "sans-serif";

/// Registers the embedded font once per process; later calls return the first result.
pub fn ensure_font() -> Result<(), PlotError> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        register_font(FONT_FAMILY, FontStyle::Normal, DEJAVU_SANS)
            .map_err(|_| "not a valid TrueType/OpenType font".to_string())
    })
    .clone()
    .map_err(|cause| PlotError::Font { cause })
}
