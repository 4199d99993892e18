//! [`Panel`]: one line chart (curves against time, horizontal threshold lines, vertical event
//! lines, a legend), the building block of every figure.

use std::ops::Range;

use plotters::prelude::{
    BLACK, ChartBuilder, DashedLineSeries, LineSeries, PathElement, RGBColor, Rectangle,
    SeriesLabelPosition, Text, WHITE,
};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, IntoFont, ShapeStyle};

use crate::plot::font::FONT_FAMILY;
use crate::plot::output::Canvas;

/// Left hand's colour in every figure.
pub const LEFT: RGBColor = RGBColor(31, 119, 180);
/// Right hand's colour in every figure.
pub const RIGHT: RGBColor = RGBColor(214, 39, 40);
/// Sum / total colour.
pub const TOTAL: RGBColor = RGBColor(40, 40, 40);
/// Threshold lines.
pub const THRESHOLD: RGBColor = RGBColor(230, 120, 0);
/// Event (verdict) lines.
pub const EVENT: RGBColor = RGBColor(148, 60, 170);

/// A curve: `(x, y)` points in plot units, drawn solid or dashed.
#[derive(Clone, Debug)]
pub struct Curve {
    /// Legend text.
    pub label: String,
    /// Points; non-finite ones are dropped.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: RGBColor,
    /// Dashed (targets) or solid (measurements).
    pub dashed: bool,
    /// Line width, pixels: a wider line drawn first stays visible under an equal one.
    pub stroke_px: u32,
}

/// A straight line across the panel at one coordinate value, with a legend entry.
#[derive(Clone, Debug)]
pub struct Marker {
    /// Legend text.
    pub label: String,
    /// The y value (horizontal line) or x value (vertical line), plot units.
    pub value: f64,
    /// Colour.
    pub color: RGBColor,
}

/// A shaded time interval with its name written at the bottom (a mission phase).
#[derive(Clone, Debug)]
pub struct Span {
    /// The name written in the band.
    pub label: String,
    /// Start, plot x units.
    pub from: f64,
    /// End, plot x units.
    pub to: f64,
    /// Colour (drawn lightly).
    pub color: RGBColor,
}

/// One chart.
#[derive(Clone, Debug, Default)]
pub struct Panel {
    /// Caption above the chart.
    pub caption: String,
    /// x-axis label, with unit.
    pub x_desc: String,
    /// y-axis label, with unit.
    pub y_desc: String,
    /// The curves.
    pub curves: Vec<Curve>,
    /// Horizontal lines (thresholds).
    pub hlines: Vec<Marker>,
    /// Vertical lines (events such as a verdict).
    pub vlines: Vec<Marker>,
    /// Shaded intervals (phases), drawn under the curves.
    pub spans: Vec<Span>,
    /// The y range to use instead of the data's (to share a scale between panels).
    pub y_fixed: Option<Range<f64>>,
}

/// `lo..hi` enclosing every finite value with a 5 % margin; a single value gets a band of
/// ±5 % of its size (at least ±1e-3 plot units), no value gives `0..1`.
pub fn padded_range(values: impl IntoIterator<Item = f64>) -> Range<f64> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return 0.0..1.0;
    }
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.05 * span
    } else {
        (0.05 * lo.abs()).max(1e-3)
    };
    (lo - pad)..(hi + pad)
}

fn finite(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect()
}

/// Default line width, pixels.
pub const STROKE_PX: u32 = 2;
/// Width of the left hand's curves, pixels: wider than the right hand's, drawn before it, so
/// that both show where the two hands read the same.
pub const WIDE_STROKE_PX: u32 = 5;

fn style(color: RGBColor, width_px: u32) -> ShapeStyle {
    color.stroke_width(width_px)
}

impl Panel {
    /// The x range: every curve point and vertical line.
    pub fn x_range(&self) -> Range<f64> {
        let xs = self
            .curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.0));
        padded_range(xs.chain(self.vlines.iter().map(|m| m.value)))
    }

    /// The y range: [`Panel::y_fixed`] if set, else every curve point and horizontal line.
    pub fn y_range(&self) -> Range<f64> {
        if let Some(r) = &self.y_fixed {
            return r.clone();
        }
        let ys = self
            .curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.1));
        padded_range(ys.chain(self.hlines.iter().map(|m| m.value)))
    }

    /// Draws the panel into `area`; errors are the plotting library's, as text.
    pub fn draw(&self, area: &Canvas<'_>) -> Result<(), String> {
        let (xr, yr) = (self.x_range(), self.y_range());
        let mut chart = ChartBuilder::on(area)
            .caption(&self.caption, (FONT_FAMILY, 20))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(72)
            .build_cartesian_2d(xr.clone(), yr.clone())
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(&self.x_desc)
            .y_desc(&self.y_desc)
            .axis_desc_style((FONT_FAMILY, 16))
            .label_style((FONT_FAMILY, 13))
            .light_line_style(RGBColor(236, 236, 236))
            .draw()
            .map_err(|e| e.to_string())?;
        let label_style = (FONT_FAMILY, 13)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Left, VPos::Bottom));
        let spans = self
            .spans
            .iter()
            .filter(|s| s.from.is_finite() && s.to > s.from);
        // Names alternate between two rows so that those of short neighbouring phases do not
        // overlap.
        for (i, sp) in spans.enumerate() {
            let (x0, x1) = (sp.from.max(xr.start), sp.to.min(xr.end));
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, yr.start), (x1, yr.end)],
                    sp.color.mix(0.16).filled(),
                )))
                .map_err(|e| e.to_string())?;
            let at = (
                x0 + 0.005 * (xr.end - xr.start),
                yr.start + (0.01 + 0.055 * (i % 2) as f64) * (yr.end - yr.start),
            );
            chart
                .draw_series(std::iter::once(Text::new(
                    sp.label.clone(),
                    at,
                    label_style.clone(),
                )))
                .map_err(|e| e.to_string())?;
        }
        for c in &self.curves {
            let pts = finite(&c.points);
            if pts.is_empty() {
                continue;
            }
            let (color, width) = (c.color, c.stroke_px);
            let s = style(color, width);
            let series = if c.dashed {
                chart
                    .draw_series(DashedLineSeries::new(pts, 8, 5, s))
                    .map_err(|e| e.to_string())?
            } else {
                chart
                    .draw_series(LineSeries::new(pts, s))
                    .map_err(|e| e.to_string())?
            };
            // A curve without a label (the second and later footprints) has no legend entry.
            if !c.label.is_empty() {
                series.label(&c.label).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], style(color, width))
                });
            }
        }
        let lines = self
            .hlines
            .iter()
            .filter(|m| m.value.is_finite())
            .map(|m| (m, vec![(xr.start, m.value), (xr.end, m.value)]))
            .chain(
                self.vlines
                    .iter()
                    .filter(|m| m.value.is_finite())
                    .map(|m| (m, vec![(m.value, yr.start), (m.value, yr.end)])),
            );
        for (m, pts) in lines {
            let color = m.color;
            chart
                .draw_series(DashedLineSeries::new(pts, 4, 4, style(color, STROKE_PX)))
                .map_err(|e| e.to_string())?
                .label(&m.label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], style(color, STROKE_PX))
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT_FAMILY, 14))
            .draw()
            .map_err(|e| e.to_string())
    }
}
