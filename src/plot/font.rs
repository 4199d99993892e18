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

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::prelude::{BitMapBackend, IntoDrawingArea, WHITE};
    use plotters::style::{BLACK, Color, IntoFont};

    /// The first column with ink of `text` drawn at x = 100 in a 100 px font.
    fn ink_start(text: &str) -> usize {
        ensure_font().expect("font");
        let (w, h) = (800usize, 200usize);
        let mut buf = vec![0u8; w * h * 3];
        {
            let root =
                BitMapBackend::with_buffer(&mut buf, (w as u32, h as u32)).into_drawing_area();
            root.fill(&WHITE).expect("fill");
            let style = (FONT_FAMILY, 100).into_font().color(&BLACK.to_rgba());
            root.draw_text(text, &style, (100, 40)).expect("text");
        }
        (0..w)
            .find(|&x| (0..h).any(|y| buf[(y * w + x) * 3] < 128))
            .expect("some ink")
    }

    /// Glyphs are drawn at their left side bearing (vendor/plotters/PATCHES.md): DejaVu Sans's
    /// `l` starts 0.094 em right of the pen and `T` about 0.003 em left of it, so in a 100 px
    /// font `l` inks from x = 109 and `T` from x = 100; unpatched both started at 100.
    #[test]
    fn letters_start_at_their_side_bearing() {
        let l = ink_start("l");
        let t = ink_start("T");
        assert!((107..=111).contains(&l), "l inks from {l}");
        assert!((98..=101).contains(&t), "T inks from {t}");
    }
}
