//! `sweep.csv` and the summary: one row per object, every drawn parameter, the statics, what
//! was decided and how it went.

use std::fmt::Write as _;

use crate::sweep::run::Row;

/// The CSV header (the column order of [`csv_line`]).
pub const CSV_HEADER: &str = "index,mass_kg,friction,casters,depth_m,width_m,height_m,\
com_x_m,com_y_m,com_z_m,grasp_height_m,expected,decided,agree,in_margin_band,status,fell,\
lf_verdict,lf_latency_s,ts_verdict,ts_latency_s,tip,lift_ratio,tilt_slide_ratio,\
push_cap_ratio,dx_m,dy_m,max_lift_m,goal_error_m,steps,sim_time_s,wall_time_s";

fn opt<T: std::fmt::Display>(v: &Option<T>) -> String {
    v.as_ref().map_or(String::new(), |x| x.to_string())
}

fn opt_f(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x:.3}"))
}

/// One CSV line (no newline). Strings never hold commas: status errors have theirs replaced.
pub fn csv_line(r: &Row) -> String {
    let o = &r.object;
    let e = &r.expected;
    let mut s = String::new();
    let _ = write!(
        s,
        "{},{:.4},{:.4},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{},{},{},{},{},{},{},{},{},{},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{},{},{:.2},{:.2}",
        o.index,
        o.mass_kg,
        o.friction,
        o.casters,
        o.depth_m,
        o.width_m,
        o.height_m,
        o.com_offset_m[0],
        o.com_offset_m[1],
        o.com_offset_m[2],
        o.grasp_height_m,
        e.strategy,
        r.decided.as_deref().unwrap_or("none"),
        r.agree(),
        e.in_margin_band,
        r.status.replace([',', '\n'], ";"),
        r.fell,
        opt(&r.lf.0),
        opt_f(r.lf.1),
        opt(&r.ts.0),
        opt_f(r.ts.1),
        opt(&r.tip),
        e.lift_ratio,
        e.tilt_slide_ratio,
        e.push_cap_ratio,
        r.displacement_m[0],
        r.displacement_m[1],
        r.max_lift_m,
        r.goal_error_m.map_or(String::new(), |g| format!("{g:.4}")),
        r.steps,
        r.sim_time_s,
        r.wall_time_s,
    );
    s
}

/// Agreement outside the margin band, falls, and latency percentiles, as the lines the sweep
/// prints (the first is `agreement K/N outside the margin band`).
pub fn summary(rows: &[Row]) -> Vec<String> {
    let outside: Vec<&Row> = rows.iter().filter(|r| !r.expected.in_margin_band).collect();
    let agree = outside.iter().filter(|r| r.agree()).count();
    let falls = rows.iter().filter(|r| r.fell).count();
    let mut lines = vec![format!(
        "agreement {agree}/{} outside the margin band",
        outside.len()
    )];
    let band = rows.len() - outside.len();
    let band_agree = rows
        .iter()
        .filter(|r| r.expected.in_margin_band && r.agree())
        .count();
    lines.push(format!(
        "inside the band: {band_agree}/{band} agree; falls: {falls}; errors: {}",
        rows.iter()
            .filter(|r| r.status.starts_with("error"))
            .count()
    ));
    let unseen = rows
        .iter()
        .filter(|r| r.lf.0.as_deref() == Some("lifted") && r.lf.1.is_none())
        .count();
    lines.push(format!(
        "\"lifted\" verdicts whose floor had not let go (no physical event): {unseen}"
    ));
    let mut lat: Vec<f64> = rows
        .iter()
        .flat_map(|r| [r.lf.1, r.ts.1])
        .flatten()
        .collect();
    lat.sort_by(f64::total_cmp);
    if !lat.is_empty() {
        let pct = |p: f64| lat[((lat.len() - 1) as f64 * p).round() as usize];
        lines.push(format!(
            "verdict latency after the physical event: p50 {:.3} s, p95 {:.3} s, max {:.3} s ({} verdicts)",
            pct(0.5),
            pct(0.95),
            lat[lat.len() - 1],
            lat.len()
        ));
    }
    let carried: Vec<&Row> = rows.iter().filter(|r| r.goal_error_m.is_some()).collect();
    if !carried.is_empty() {
        // The bounds (issue 13): lift and push within 0.05 m, pivot within 0.10 m.
        let within = |r: &&&Row| {
            let tol = if r.decided.as_deref() == Some("pivot") {
                0.10
            } else {
                0.05
            };
            r.status == "success" && r.goal_error_m.is_some_and(|e| e <= tol)
        };
        let decided = carried.iter().filter(|r| r.decided.is_some()).count();
        lines.push(format!(
            "goals: {}/{decided} decided objects carried to their goal (lift, push within 0.05 m, pivot within 0.10 m)",
            carried.iter().filter(within).count()
        ));
    }
    for r in outside.iter().filter(|r| !r.agree()) {
        lines.push(format!(
            "miss: {} expected {} decided {} ({}; m {:.1} kg, mu {:.2}, lift ratio {:.2}, tilt/slide {:.2}, cap {:.2})",
            r.object.name(),
            r.expected.strategy,
            r.decided.as_deref().unwrap_or("none"),
            r.status,
            r.object.mass_kg,
            r.object.friction,
            r.expected.lift_ratio,
            r.expected.tilt_slide_ratio,
            r.expected.push_cap_ratio
        ));
    }
    lines
}
