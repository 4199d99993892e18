//! Fig. 15 of the paper: measured against target hand force (x and z, both hands) for the whole
//! run. Both are in robot_io's sign (the force the object exerts on the hand, world frame);
//! the target is `f_trg` of eqs. (27)-(29), updated by the estimator (eq. 30). The mission's
//! phases (probes, re-grasp, execution, release) are shaded and named in every panel, and the
//! two hands of a row share one y scale.

use haul_behaviors::leaves::{MissionRecord, SignalSample};

use crate::plot::figure::{Figure, FigureSpec};
use plotters::prelude::RGBColor;

use crate::plot::panel::{Curve, LEFT, Panel, RIGHT, STROKE_PX, Span, TOTAL, padded_range};
use crate::plot::signals::{phases, trace};

/// Phase colours, by the phase name's first word.
fn phase_color(name: &str) -> RGBColor {
    match name.split([':', ' ']).next().unwrap_or("") {
        "probe" => RGBColor(60, 160, 90),
        "re-grasp" => RGBColor(150, 150, 150),
        "execute" => RGBColor(70, 110, 200),
        _ => RGBColor(200, 170, 60),
    }
}

/// File name and size of Fig. 15.
pub const FIG15: FigureSpec = FigureSpec {
    file_name: "fig15_hand_force.png",
    size_px: (1400, 1000),
};

/// Fig. 15 from every sample of `record`; `None` with fewer than two samples.
pub fn build(record: &MissionRecord) -> Option<Figure> {
    let s: Vec<&SignalSample> = record.samples.iter().collect();
    if s.len() < 2 {
        return None;
    }
    let spans: Vec<Span> = phases(record)
        .into_iter()
        .map(|(label, from, to)| Span {
            color: phase_color(&label),
            label,
            from,
            to,
        })
        .collect();
    // Rows: x then z (world axis index 0, 2); columns: left then right hand.
    let mut panels: Vec<Panel> = Vec::with_capacity(4);
    for (axis, name) in [(0usize, "x"), (2, "z")] {
        for (hand, side, color) in [(0usize, "left", LEFT), (1, "right", RIGHT)] {
            panels.push(Panel {
                caption: format!("{side} hand, {name}"),
                x_desc: "sim time t [s]".into(),
                y_desc: format!("f_{name} [N]"),
                curves: vec![
                    Curve {
                        label: format!("measured f_{name}"),
                        points: trace(&s, |x| x.hand_force_n[hand][axis]),
                        color,
                        dashed: false,
                        stroke_px: STROKE_PX,
                    },
                    Curve {
                        label: format!("target f_trg,{name}"),
                        points: trace(&s, |x| x.target_force_n[hand][axis]),
                        color: TOTAL,
                        dashed: true,
                        stroke_px: STROKE_PX,
                    },
                ],
                spans: spans.clone(),
                ..Panel::default()
            });
        }
    }
    // One y scale per row, shared by the two hands.
    for row in panels.chunks_mut(2) {
        let ys = row
            .iter()
            .flat_map(|p| p.curves.iter().flat_map(|c| c.points.iter().map(|q| q.1)));
        let range = padded_range(ys.collect::<Vec<_>>());
        for p in row.iter_mut() {
            p.y_fixed = Some(range.clone());
        }
    }
    Some(Figure {
        spec: FIG15,
        title: "Fig. 15: measured vs target hand force (object on hand, world frame)".into(),
        grid: (2, 2),
        panels,
    })
}
