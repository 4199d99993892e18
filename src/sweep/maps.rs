//! The sweep's maps (the paper's Fig. 6 left, measured by running the robot): every object a
//! point, coloured by the strategy the robot decided, a cross where it disagrees with the
//! statics (outside the margin band), a hollow ring where it lies inside the band; the statics
//! boundaries drawn.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use crate::plot::error::PlotError;
use crate::plot::font::{FONT_FAMILY, ensure_font};
use crate::plot::output::render_png;
use crate::sweep::run::Row;
use crate::sweep::statics::{G_M_S2, Limits};

/// The map files, in `DIR`.
pub const MAP_FILES: [&str; 2] = ["map_mass_friction.png", "map_mass_com.png"];

fn colour(decided: Option<&str>) -> RGBColor {
    match decided {
        Some("lift") => RGBColor(31, 119, 180),
        Some("push") => RGBColor(44, 160, 44),
        Some("pivot") => RGBColor(255, 127, 14),
        Some(_) => RGBColor(148, 103, 189),
        None => RGBColor(127, 127, 127),
    }
}

/// One map's axes: `y` from `y_of` over `y_range`, and whether the slide-cap curve
/// `y = 2 cap / (m g)` is drawn (for a friction axis).
struct MapSpec<'a> {
    title: &'a str,
    y_desc: &'a str,
    y_range: (f64, f64),
    y_of: fn(&Row) -> f64,
    slide_cap_curve: bool,
}

/// Draws one map: `x` mass (kg, log scale), `y` as `spec` says, with the lift boundary.
fn map(
    path: &Path,
    rows: &[Row],
    spec: &MapSpec<'_>,
    limits: &Limits,
) -> Result<PathBuf, PlotError> {
    let MapSpec {
        title,
        y_desc,
        y_range,
        y_of,
        slide_cap_curve,
    } = *spec;
    ensure_font()?;
    render_png(path, (1000, 760), |root| {
        let e = |e: DrawingAreaErrorKind<_>| e.to_string();
        let mut chart = ChartBuilder::on(root)
            .caption(title, (FONT_FAMILY, 22))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d((1.0f64..40.0).log_scale(), y_range.0..y_range.1)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("mass, kg (log)")
            .x_labels(12)
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc(y_desc)
            .label_style((FONT_FAMILY, 15))
            .draw()
            .map_err(e)?;
        let m_lift = 2.0 * limits.f_z_th_n / G_M_S2;
        chart
            .draw_series(LineSeries::new(
                [(m_lift, y_range.0), (m_lift, y_range.1)],
                BLACK.stroke_width(2),
            ))
            .map_err(e)?
            .label(format!("lift boundary m g = 2 f_z,th ({m_lift:.2} kg)"))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.stroke_width(2)));
        if slide_cap_curve {
            let pts: Vec<(f64, f64)> = (0..=200)
                .map(|k| 1.0 + 39.0 * k as f64 / 200.0)
                .map(|m| (m, 2.0 * limits.push_cap_n / (m * G_M_S2)))
                .filter(|(_, y)| *y <= y_range.1)
                .collect();
            chart
                .draw_series(LineSeries::new(pts, BLACK.mix(0.6).stroke_width(1)))
                .map_err(e)?
                .label("slide within the push cap: mu m g = 2 f_push")
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.mix(0.6)));
        }
        for name in ["lift", "push", "pivot"] {
            let c = colour(Some(name));
            chart
                .draw_series(
                    rows.iter()
                        .filter(|r| r.decided.as_deref() == Some(name))
                        .map(|r| Circle::new((r.object.mass_kg, y_of(r)), 4, c.filled())),
                )
                .map_err(e)?
                .label(format!("decided {name}"))
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
        }
        let grey = colour(None);
        chart
            .draw_series(
                rows.iter()
                    .filter(|r| r.decided.is_none())
                    .map(|r| Circle::new((r.object.mass_kg, y_of(r)), 4, grey.filled())),
            )
            .map_err(e)?
            .label("no strategy (still everywhere)")
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, grey.filled()));
        chart
            .draw_series(
                rows.iter()
                    .filter(|r| r.expected.in_margin_band)
                    .map(|r| Circle::new((r.object.mass_kg, y_of(r)), 7, BLACK.mix(0.5))),
            )
            .map_err(e)?
            .label("inside the ±10 % margin band")
            .legend(|(x, y)| Circle::new((x + 10, y), 7, BLACK.mix(0.5)));
        chart
            .draw_series(
                rows.iter()
                    .filter(|r| !r.expected.in_margin_band && !r.agree())
                    .map(|r| Cross::new((r.object.mass_kg, y_of(r)), 8, RED.stroke_width(3))),
            )
            .map_err(e)?
            .label("disagrees with statics")
            .legend(|(x, y)| Cross::new((x + 10, y), 6, RED.stroke_width(3)));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT_FAMILY, 14))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(e)?;
        Ok(())
    })?;
    Ok(path.to_path_buf())
}

/// Writes both maps into `dir` (never replacing a file); returns their paths.
pub fn write_maps(dir: &Path, rows: &[Row], limits: &Limits) -> Result<Vec<PathBuf>, PlotError> {
    let a = map(
        &dir.join(MAP_FILES[0]),
        rows,
        &MapSpec {
            title: "Decided strategy over mass and floor friction (statics: eqs. (13), (14), (21))",
            y_desc: "floor friction mu",
            y_range: (0.0, 0.95),
            y_of: |r| r.object.friction,
            slide_cap_curve: true,
        },
        limits,
    )?;
    let b = map(
        &dir.join(MAP_FILES[1]),
        rows,
        &MapSpec {
            title: "Decided strategy over mass and centre-of-mass offset",
            y_desc: "CoM offset ahead of the box centre / depth",
            y_range: (-0.22, 0.22),
            y_of: |r| r.object.com_offset_m[0] / r.object.depth_m,
            slide_cap_curve: false,
        },
        limits,
    )?;
    Ok(vec![a, b])
}
