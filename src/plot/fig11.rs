//! Fig. 11 of the paper: x_h and θ_h during the Object Tilt / Slide Detection (Sec. III-B),
//! with their thresholds x_h,th (eq. 20) and θ_h,th and the verdict time.
//!
//! x_h and θ_h are the changes of the hands' mean x and mean pitch since the probe start, as
//! the detector compares them (`spo::tilt_slide`); the thresholds are the verdict's recorded
//! `x_h_th_m` and `theta_h_th_rad`.

use haul_behaviors::leaves::MissionRecord;

use crate::plot::figure::{Figure, FigureSpec};
use crate::plot::panel::{Curve, EVENT, LEFT, Marker, Panel, RIGHT, STROKE_PX, THRESHOLD};
use crate::plot::signals::{last_verdict, samples_between, trace, verdict_value};

/// File name and size of Fig. 11.
pub const FIG11: FigureSpec = FigureSpec {
    file_name: "fig11_tilt_slide.png",
    size_px: (1200, 900),
};

/// Time shown after the verdict, s (the hands held while the push ramps off).
const AFTER_S: f64 = 1.0;

/// Fig. 11 from the last `tilt_slide` verdict of `record`; `None` without such a verdict or
/// with fewer than two samples from the probe start on.
pub fn build(record: &MissionRecord) -> Option<Figure> {
    let v = last_verdict(record, "tilt_slide")?;
    let s = samples_between(record, v.start_s, v.time_s.max(v.start_s) + AFTER_S);
    if s.len() < 2 {
        return None;
    }
    let (x0, th0) = (s[0].hands_x_m, s[0].hands_pitch_rad);
    let verdict_line = Marker {
        label: format!("verdict \"{}\" at t = {:.2} s", v.verdict, v.time_s),
        value: v.time_s,
        color: EVENT,
    };
    // `label = value unit note`, e.g. `x_h,th = 0.161 m (eq. 20)`.
    let threshold = |name: &str, label: &str, unit: &str, note: &str| {
        verdict_value(v, name).map(|th| Marker {
            label: format!("{label} = {th:.3} {unit}{note}"),
            value: th,
            color: THRESHOLD,
        })
    };
    let x_panel = Panel {
        caption: "x_h: hands' mean x since the probe start".into(),
        x_desc: "sim time t [s]".into(),
        y_desc: "x_h [m]".into(),
        curves: vec![Curve {
            label: "x_h".into(),
            points: trace(&s, |x| x.hands_x_m - x0),
            color: LEFT,
            dashed: false,
            stroke_px: STROKE_PX,
        }],
        hlines: threshold("x_h_th_m", "x_h,th", "m", " (eq. 20)")
            .into_iter()
            .collect(),
        vlines: vec![verdict_line.clone()],
    };
    let th_panel = Panel {
        caption: "θ_h: hands' mean pitch since the probe start".into(),
        x_desc: "sim time t [s]".into(),
        y_desc: "θ_h [rad]".into(),
        curves: vec![Curve {
            label: "θ_h".into(),
            points: trace(&s, |x| x.hands_pitch_rad - th0),
            color: RIGHT,
            dashed: false,
            stroke_px: STROKE_PX,
        }],
        hlines: threshold("theta_h_th_rad", "θ_h,th", "rad", "")
            .into_iter()
            .collect(),
        vlines: vec![verdict_line],
    };
    Some(Figure {
        spec: FIG11,
        title: format!(
            "Fig. 11: x_h and θ_h, Object Tilt / Slide Detection (verdict: {})",
            v.verdict
        ),
        grid: (2, 1),
        panels: vec![x_panel, th_panel],
    })
}
