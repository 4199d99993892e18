//! The walking figures (issue 13): the ZMP reference, the measured ZMP and the CoM against
//! time (x and y), and a top view of the footsteps, the CoM's and the object's paths.
//!
//! Both are drawn only for a run that walked. The object's path is the simulator's ground truth
//! (the root package may draw it; the robot never sees it); the rest is the controller's record.

use haul_behaviors::leaves::{MissionRecord, SignalSample};

use crate::plot::figure::{Figure, FigureSpec};
use crate::plot::panel::{Curve, LEFT, Panel, RIGHT, STROKE_PX, THRESHOLD, TOTAL};
use crate::plot::signals::trace;

/// File name and size of the ZMP/CoM figure.
pub const FIG_WALK_ZMP: FigureSpec = FigureSpec {
    file_name: "fig_walk_zmp_com.png",
    size_px: (1400, 1000),
};

/// File name and size of the top view.
pub const FIG_WALK_TOP: FigureSpec = FigureSpec {
    file_name: "fig_walk_top_view.png",
    size_px: (1400, 800),
};

/// The sole's outline in its own frame, m (FACTS.md: 0.130 ahead of the ankle, 0.100 behind,
/// 0.131 wide; drawn centred on the ankle's line).
const SOLE: [(f64, f64); 5] = [
    (0.130, 0.0655),
    (-0.100, 0.0655),
    (-0.100, -0.0655),
    (0.130, -0.0655),
    (0.130, 0.0655),
];

fn walked(record: &MissionRecord) -> bool {
    record.samples.iter().any(|s| s.balance.walking)
}

/// ZMP reference, measured ZMP and CoM against time, x above y; `None` if the run did not walk.
pub fn zmp_figure(record: &MissionRecord) -> Option<Figure> {
    if !walked(record) {
        return None;
    }
    let s: Vec<&SignalSample> = record.samples.iter().collect();
    let panels = [(0usize, "x"), (1, "y")]
        .into_iter()
        .map(|(a, name)| Panel {
            caption: format!("{name}: ZMP reference, measured ZMP (sole sensors) and CoM"),
            x_desc: "sim time t [s]".into(),
            y_desc: format!("{name} [m]"),
            curves: vec![
                Curve {
                    label: "ZMP reference (gait)".into(),
                    points: trace(&s, |x| x.balance.zmp_ref_m[a]),
                    color: TOTAL,
                    dashed: true,
                    stroke_px: STROKE_PX,
                },
                Curve {
                    label: "measured ZMP".into(),
                    points: trace(&s, |x| x.balance.zmp_m.map_or(f64::NAN, |z| z[a])),
                    color: LEFT,
                    dashed: false,
                    stroke_px: STROKE_PX,
                },
                Curve {
                    label: "CoM".into(),
                    points: trace(&s, |x| x.balance.com_m[a]),
                    color: RIGHT,
                    dashed: false,
                    stroke_px: STROKE_PX,
                },
            ],
            ..Panel::default()
        })
        .collect();
    Some(Figure {
        spec: FIG_WALK_ZMP,
        title: "Walking: ZMP reference, measured ZMP and CoM (world frame)".into(),
        grid: (2, 1),
        panels,
    })
}

/// Top view: each foot's sole at every place it supported the robot, the CoM's path and the
/// object's (`object_xy_m`, ground truth, may be empty); `None` if the run did not walk.
pub fn top_view(record: &MissionRecord, object_xy_m: &[(f64, f64)]) -> Option<Figure> {
    if !walked(record) {
        return None;
    }
    let mut curves = Vec::new();
    for (i, (side, color)) in [("left", LEFT), ("right", RIGHT)].into_iter().enumerate() {
        let mut last: Option<[f64; 3]> = None;
        let mut first = true;
        for s in &record.samples {
            let f = s.balance.feet[i];
            if !s.balance.support[i] {
                continue;
            }
            let moved = last.is_none_or(|l| (l[0] - f[0]).hypot(l[1] - f[1]) > 0.01);
            if !moved {
                continue;
            }
            last = Some(f);
            let (c, sn) = (f[2].cos(), f[2].sin());
            let points = SOLE
                .iter()
                .map(|&(x, y)| (f[0] + c * x - sn * y, f[1] + sn * x + c * y))
                .collect();
            curves.push(Curve {
                label: if first {
                    format!("{side} sole, each placement")
                } else {
                    String::new()
                },
                points,
                color,
                dashed: false,
                stroke_px: STROKE_PX,
            });
            first = false;
        }
    }
    curves.push(Curve {
        label: "CoM".into(),
        points: record
            .samples
            .iter()
            .map(|s| (s.balance.com_m[0], s.balance.com_m[1]))
            .collect(),
        color: TOTAL,
        dashed: true,
        stroke_px: STROKE_PX,
    });
    if !object_xy_m.is_empty() {
        curves.push(Curve {
            label: "object frame origin (ground truth)".into(),
            points: object_xy_m.to_vec(),
            color: THRESHOLD,
            dashed: false,
            stroke_px: STROKE_PX + 1,
        });
    }
    Some(Figure {
        spec: FIG_WALK_TOP,
        title: "Walking: footsteps, CoM and object from above (world frame)".into(),
        grid: (1, 1),
        panels: vec![Panel {
            caption: "top view (axes not to the same scale)".into(),
            x_desc: "x [m]".into(),
            y_desc: "y [m]".into(),
            curves,
            ..Panel::default()
        }],
    })
}
