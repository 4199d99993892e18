//! Fig. 11 of the paper: x_h and θ_h during the Object Tilt / Slide Detection (Sec. III-B),
//! with their thresholds x_h,th (eq. 20) and θ_h,th and the verdict time.
//!
//! x_h and θ_h are the changes of the hands' mean x and mean pitch since the probe start, as
//! the detector compares them (`spo::tilt_slide`); the thresholds are the verdict's recorded
//! `x_h_th_m` and `theta_h_th_rad`. Below them, the rate test that decides most verdicts
//! (Table I's `ẋ`, `β̇` patterns; issue 12: the verdicts come at x_h of 2-3 mm, far under the
//! eq. (20) lines): ẋ_h and θ̇_h as the detector's least-squares slopes over its window, with
//! the recorded thresholds ẋ_th and β̇_th and the slopes the verdict saw.

use haul_behaviors::leaves::MissionRecord;

use crate::plot::figure::{Figure, FigureSpec};
use crate::plot::panel::{Curve, EVENT, LEFT, Marker, Panel, RIGHT, STROKE_PX, THRESHOLD};
use crate::plot::signals::{last_verdict, samples_between, trace, verdict_value};
use haul_behaviors::spo::SlopeWindow;

/// The least-squares slope of `f` over the trailing `window_s`, at every sample where the
/// window is full (as the detector computes it).
fn slope_trace(
    s: &[&haul_behaviors::leaves::SignalSample],
    window_s: f64,
    f: impl Fn(&haul_behaviors::leaves::SignalSample) -> f64,
) -> Vec<(f64, f64)> {
    let mut w = SlopeWindow::new(window_s);
    let mut out = Vec::new();
    for x in s {
        w.push(x.time_s, f(x));
        if w.full()
            && let Some(k) = w.slope()
        {
            out.push((x.time_s, k));
        }
    }
    out
}

/// File name and size of Fig. 11.
pub const FIG11: FigureSpec = FigureSpec {
    file_name: "fig11_tilt_slide.png",
    size_px: (1600, 1000),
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
        ..Panel::default()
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
        vlines: vec![verdict_line.clone()],
        ..Panel::default()
    };
    let window_s = verdict_value(v, "rate_window_s").unwrap_or(0.1);
    let rate_line = |name: &str, label: &str, unit: &str| {
        verdict_value(v, name).map(|th| Marker {
            label: format!("{label} = {th:.4} {unit} (rate test over {window_s:.2} s, Table I)"),
            value: th,
            color: THRESHOLD,
        })
    };
    let seen = |name: &str, label: &str, unit: &str| {
        verdict_value(v, name).map(|k| Curve {
            label: format!("{label} at the verdict: {k:.4} {unit}"),
            points: vec![(v.time_s, k)],
            color: EVENT,
            dashed: false,
            stroke_px: 8,
        })
    };
    // The slide is tested at floor level (push.yaml, `at: floor`): ẋ_h − h θ̇_h against ẋ_mrg;
    // the grasp-level line ẋ_th = h β̇_th + ẋ_mrg is drawn for comparison.
    let h_m = verdict_value(v, "grasp_height_m");
    let floor_curve = h_m.map(|h| Curve {
        label: format!("ẋ_h − h θ̇_h, at floor level (h = {h:.3} m)"),
        points: slope_trace(&s, window_s, |x| x.hands_x_m - h * x.hands_pitch_rad),
        color: RIGHT,
        dashed: true,
        stroke_px: STROKE_PX,
    });
    let xdot_panel = Panel {
        caption: format!("ẋ_h and the floor-level ẋ_h − h θ̇_h: slopes over {window_s:.2} s"),
        x_desc: "sim time t [s]".into(),
        y_desc: "rate [m/s]".into(),
        curves: std::iter::once(Curve {
            label: "ẋ_h".into(),
            points: slope_trace(&s, window_s, |x| x.hands_x_m),
            color: LEFT,
            dashed: false,
            stroke_px: STROKE_PX,
        })
        .chain(floor_curve)
        .chain(seen("xdot_m_s", "ẋ_h", "m/s"))
        .chain(seen("xdot_floor_m_s", "ẋ_h − h θ̇_h", "m/s"))
        .collect(),
        hlines: rate_line("xdot_th_m_s", "ẋ_th", "m/s")
            .into_iter()
            .chain(rate_line(
                "xdot_mrg_m_s",
                "ẋ_mrg (floor level, push.yaml)",
                "m/s",
            ))
            .collect(),
        vlines: vec![verdict_line.clone()],
        ..Panel::default()
    };
    let thdot_panel = Panel {
        caption: format!("θ̇_h: slope of θ_h over {window_s:.2} s"),
        x_desc: "sim time t [s]".into(),
        y_desc: "θ̇_h [rad/s]".into(),
        curves: std::iter::once(Curve {
            label: "θ̇_h".into(),
            points: slope_trace(&s, window_s, |x| x.hands_pitch_rad),
            color: RIGHT,
            dashed: false,
            stroke_px: STROKE_PX,
        })
        .chain(seen("thetadot_rad_s", "θ̇_h", "rad/s"))
        .collect(),
        hlines: rate_line("betadot_th_rad_s", "β̇_th", "rad/s")
            .into_iter()
            .collect(),
        vlines: vec![verdict_line],
        ..Panel::default()
    };
    let decided_by = if verdict_value(v, "by_rate") == Some(1.0) {
        "decided by the rate test"
    } else {
        "decided by displacement"
    };
    Some(Figure {
        spec: FIG11,
        title: format!(
            "Fig. 11: x_h and θ_h, Object Tilt / Slide Detection (verdict: {}, {decided_by})",
            v.verdict
        ),
        grid: (2, 2),
        panels: vec![x_panel, th_panel, xdot_panel, thdot_panel],
    })
}
