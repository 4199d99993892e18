//! Fig. 15 of the paper: measured against target hand force (x and z, both hands) for the whole
//! run. Both are in robot_io's sign (the force the object exerts on the hand, world frame);
//! the target is `f_trg` of eqs. (27)-(29), updated by the estimator (eq. 30).

use haul_behaviors::leaves::{MissionRecord, SignalSample};

use crate::plot::figure::{Figure, FigureSpec};
use crate::plot::panel::{Curve, LEFT, Panel, RIGHT, STROKE_PX, TOTAL};
use crate::plot::signals::trace;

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
    // Rows: x then z (world axis index 0, 2); columns: left then right hand.
    let mut panels = Vec::with_capacity(4);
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
                ..Panel::default()
            });
        }
    }
    Some(Figure {
        spec: FIG15,
        title: "Fig. 15: measured vs target hand force (object on hand, world frame)".into(),
        grid: (2, 2),
        panels,
    })
}
