//! Fig. 10 of the paper: the hands' z-force during the Object Leaving Floor Detection
//! (Sec. III-C), with f_z,th and the verdict time.
//!
//! Forces are the wrist readings as recorded (robot_io sign: the force the object exerts on
//! the hand, world z up), so a hand carrying weight reads negative and the threshold line sits
//! at −f_z,th. The leaf itself compares changes since its start (the grasp preload removed).

use haul_behaviors::leaves::MissionRecord;

use crate::plot::figure::{Figure, FigureSpec};
use crate::plot::panel::{
    Curve, EVENT, LEFT, Marker, Panel, RIGHT, STROKE_PX, THRESHOLD, TOTAL, WIDE_STROKE_PX,
};
use crate::plot::signals::{last_verdict, samples_between, trace, verdict_value};

/// File name and size of Fig. 10.
pub const FIG10: FigureSpec = FigureSpec {
    file_name: "fig10_hand_force_z.png",
    size_px: (1200, 700),
};

/// Time shown before the probe start, s (the grasp settling before the ramp).
const BEFORE_S: f64 = 1.0;
/// Time shown after the verdict, s (the hold or the 1 s unload ramp of the leaf).
const AFTER_S: f64 = 1.5;

/// Fig. 10 from `record`: the window around the last `leaving_floor` verdict, or the whole
/// run if there is none. `None` if fewer than two samples fall in that window.
pub fn build(record: &MissionRecord) -> Option<Figure> {
    let verdict = last_verdict(record, "leaving_floor");
    let (t0, t1) = verdict.map_or((f64::NEG_INFINITY, f64::INFINITY), |v| {
        (v.start_s - BEFORE_S, v.time_s + AFTER_S)
    });
    let s = samples_between(record, t0, t1);
    if s.len() < 2 {
        return None;
    }
    let curve = |label: &str, color, stroke_px, f: fn(&[[f64; 3]; 2]) -> f64| Curve {
        label: label.into(),
        points: trace(&s, |x| f(&x.hand_force_n)),
        color,
        dashed: false,
        stroke_px,
    };
    let mut panel = Panel {
        caption: "wrist force sensors, z component (object on hand, world z up)".into(),
        x_desc: "sim time t [s]".into(),
        y_desc: "f_z [N]".into(),
        curves: vec![
            curve("left hand f_z", LEFT, WIDE_STROKE_PX, |f| f[0][2]),
            curve("right hand f_z", RIGHT, STROKE_PX, |f| f[1][2]),
            curve("sum of both hands", TOTAL, STROKE_PX, |f| f[0][2] + f[1][2]),
        ],
        ..Panel::default()
    };
    let mut title = "Fig. 10: hand z-force, Object Leaving Floor Detection".to_string();
    if let Some(v) = verdict {
        if let Some(th) = verdict_value(v, "f_z_th_n") {
            panel.hlines.push(Marker {
                label: format!("-f_z,th = {:.2} N per hand (eq. 25, capped)", -th),
                value: -th,
                color: THRESHOLD,
            });
        }
        panel.vlines.push(Marker {
            label: format!("verdict \"{}\" at t = {:.2} s", v.verdict, v.time_s),
            value: v.time_s,
            color: EVENT,
        });
        title.push_str(&format!(" (verdict: {})", v.verdict));
    }
    Some(Figure {
        spec: FIG10,
        title,
        grid: (1, 1),
        panels: vec![panel],
    })
}
