//! Walking alone, closed on the simulator (issue 13, "Walking alone" and "Disturbance while
//! walking"); every number is the simulator's ground truth (`haul::walk_trial`).
//!
//! Tolerances: the 0.05 m and 0.05 rad at the goal, 0.2 m/s average forward speed, 5 mm
//! of foot slide in support, and the ZMP 10 mm inside FACTS.md's conservative sole polygon in
//! single support. The default walk has ZMP feedback on the CoM command and hands each walk to
//! preview control 0.1 s ahead; `plain` is the walk without either, for comparison.

use crate::common;
use haul::walk_trial::{WalkTrial, run_walk};

const FORWARD_M: f64 = 2.0;

fn trial(turn_deg: f64, stabilizer: bool, push_n: f64) -> WalkTrial {
    WalkTrial {
        forward_m: FORWARD_M,
        turn_rad: turn_deg.to_radians(),
        stabilizer,
        push_n,
        plan_ahead_s: None,
        walking_waist_weight: None,
        zmp_feedback: None,
    }
}

/// [`trial`] without ZMP feedback and handed to preview control as it starts (the walk before
/// the regulator, README, Walking).
fn plain(turn_deg: f64, stabilizer: bool, push_n: f64) -> WalkTrial {
    WalkTrial {
        plan_ahead_s: Some(0.0),
        zmp_feedback: Some(haul::cli::parse_zmp_feedback("off").expect("off parses")),
        ..trial(turn_deg, stabilizer, push_n)
    }
}

#[test]
fn the_robot_walks_two_metres_then_turns_ninety_degrees_left() {
    let r = run_walk(&common::root(), &trial(90.0, false, 0.0)).expect("walk runs");
    assert_eq!(r.error, None);
    assert!(!r.meter.fell, "fell");
    let (x, y, yaw) = r.end;
    assert!((x - FORWARD_M).abs() <= 0.05, "x {x}");
    assert!(y.abs() <= 0.05, "y {y}");
    assert!(
        (yaw - std::f64::consts::FRAC_PI_2).abs() <= 0.05,
        "yaw {yaw}"
    );
    let speed = FORWARD_M / r.forward_s;
    assert!(
        speed >= 0.2,
        "average forward speed {speed} m/s over {} s",
        r.forward_s
    );
    assert!(
        r.meter.max_slide_m <= 0.005,
        "a supporting foot slid {} m",
        r.meter.max_slide_m
    );
    eprintln!(
        "walk: {} steps, ZMP margin {:.4} m (conservative polygon), {:.4} m (whole sole)",
        r.steps, r.meter.min_margin_conservative_m, r.meter.min_margin_sole_m
    );
}

#[test]
fn a_walk_handed_to_preview_control_ahead_starts_without_rocking_onto_a_sole_edge() {
    // Started at once, the whole first shift and step enter the preview window in one period;
    // the planned CoM jumps sideways and the robot rocks onto one sole's outer edge, then the
    // other's (the whole-sole margin reaches 0: the sole tips). Handed over
    // `plan_ahead_s` = 1.0 s ahead (where the preview gains have fallen to 2.8 %), the ZMP
    // stays inside every supporting sole with margin, and the conservative margin improves.
    // Without ZMP feedback, which takes up most of the rocking itself.
    let at_once = run_walk(&common::root(), &plain(0.0, false, 0.0)).expect("walk runs");
    let ahead = WalkTrial {
        plan_ahead_s: Some(1.0),
        ..plain(0.0, false, 0.0)
    };
    let ahead = run_walk(&common::root(), &ahead).expect("walk runs");
    assert!(!ahead.meter.fell && !at_once.meter.fell);
    let (a, o) = (&ahead.meter, &at_once.meter);
    println!(
        "margins, conservative / whole sole: at once {:.4} / {:.4} m, 1.0 s ahead {:.4} / {:.4} m",
        o.min_margin_conservative_m,
        o.min_margin_sole_m,
        a.min_margin_conservative_m,
        a.min_margin_sole_m
    );
    assert!(o.min_margin_sole_m < 0.002, "at once: {o:?}");
    assert!(a.min_margin_sole_m >= 0.005, "ahead: {a:?}");
    assert!(
        a.min_margin_conservative_m >= o.min_margin_conservative_m + 0.003,
        "ahead {a:?} against at once {o:?}"
    );
}

#[test]
fn with_zmp_feedback_the_zmp_keeps_ten_millimetres_inside_the_stance_sole() {
    // The margin: 10 mm inside FACTS.md's conservative polygon in single support. The
    // plain walk's ZMP runs onto the toe before each landing and rocks onto the side edges as
    // it starts (−11 mm); fed back into the CoM command (the default), the error stays near
    // the middle.
    let r = run_walk(&common::root(), &trial(90.0, false, 0.0)).expect("walk runs");
    assert_eq!(r.error, None);
    assert!(!r.meter.fell, "fell");
    let (x, y, yaw) = r.end;
    assert!(
        (x - FORWARD_M).abs() <= 0.05 && y.abs() <= 0.05,
        "ended at ({x}, {y})"
    );
    assert!(
        (yaw - std::f64::consts::FRAC_PI_2).abs() <= 0.05,
        "yaw {yaw}"
    );
    assert!(FORWARD_M / r.forward_s >= 0.2, "{} s", r.forward_s);
    assert!(r.meter.max_slide_m <= 0.005, "slid {}", r.meter.max_slide_m);
    assert!(
        r.meter.min_margin_conservative_m >= 0.010,
        "margin {:.4} m at {:?}",
        r.meter.min_margin_conservative_m,
        r.meter.worst
    );
}

#[test]
fn with_zmp_feedback_a_120_newton_sideways_push_mid_walk_is_survived() {
    // 120 N for 0.2 s on the waist: the plain walk falls (measured; it survives 100 N), the
    // default (regulated) one survives up to 130 N and falls at 150 N (README).
    let r = run_walk(&common::root(), &trial(90.0, false, 120.0)).expect("walk runs");
    assert_eq!(r.error, None);
    assert!(!r.meter.fell, "fell");
    let (x, y, _) = r.end;
    assert!(
        (x - FORWARD_M).abs() <= 0.05 && y.abs() <= 0.05,
        "ended at ({x}, {y})"
    );
    let plain = run_walk(&common::root(), &plain(90.0, false, 120.0)).expect("walk runs");
    println!("120 N without ZMP feedback: fell {}", plain.meter.fell);
}

#[test]
fn a_forty_newton_sideways_push_mid_walk_is_survived_with_the_stabilizer_on_and_off() {
    for stabilizer in [true, false] {
        let r = run_walk(&common::root(), &trial(0.0, stabilizer, 40.0)).expect("walk runs");
        assert_eq!(r.error, None);
        assert!(
            !r.meter.fell,
            "fell with the stabilizer {}",
            if stabilizer { "on" } else { "off" }
        );
        let (x, y, _) = r.end;
        assert!(
            (x - FORWARD_M).abs() <= 0.05 && y.abs() <= 0.05,
            "ended at ({x}, {y})"
        );
    }
}

#[test]
fn walk_yaml_runs_in_an_empty_world_and_reports_where_the_robot_got_to() {
    let s = common::bt_run_summary(&["trees/examples/walk.yaml", "--json"]);
    assert_eq!(s["status"], "success", "{s}");
    assert_eq!(s["fell"], false);
    let d = &s["robot_displacement_m"];
    // The waist (the base), not the feet: it stands within a few centimetres of the soles'
    // middle frame in half-sitting.
    let dx = d[0].as_f64().unwrap();
    assert!((dx - FORWARD_M).abs() <= 0.05, "waist moved {dx} m");
    let yaw = s["robot_yaw_rad"].as_f64().unwrap();
    assert!(
        (yaw - std::f64::consts::FRAC_PI_2).abs() <= 0.05,
        "yaw {yaw}"
    );
    assert_eq!(s["steps"], 18);
}

#[test]
fn bt_run_walks_a_mission_tree_without_zmp_feedback_and_rejects_bad_gains() {
    // The default is on (walk_yaml_runs_in_an_empty_world...); `off` and `--plan-ahead 0` walk
    // the plain walk.
    let s = common::bt_run_summary(&[
        "trees/examples/walk.yaml",
        "--zmp-feedback",
        "off",
        "--plan-ahead",
        "0",
        "--json",
    ]);
    assert_eq!(s["status"], "success", "{s}");
    assert_eq!(s["fell"], false);
    let dx = s["robot_displacement_m"][0].as_f64().unwrap();
    assert!((dx - FORWARD_M).abs() <= 0.05, "waist moved {dx} m");
    for (flag, value, says) in [
        ("--zmp-feedback", "1.0", "two gains > 0"),
        ("--zmp-feedback", "1.0,-4", "two gains > 0"),
        ("--zmp-feedback", "on", "`off` or two gains"),
        ("--plan-ahead", "3", "from 0 to 1.6"),
        ("--feet-on-estimate", "yes", "`on` or `off`"),
    ] {
        let o = common::bt_run(&["trees/examples/walk.yaml", flag, value]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(
            err.contains(flag) && err.contains(says),
            "{flag} {value}: {err}"
        );
    }
}
