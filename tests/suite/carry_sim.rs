//! Issue 4, result 1 (execution): `bt-run trees/carry.yaml --object NAME` decides each of the
//! ten catalog objects as the paper does and then carries it. Asserted from the `--json`
//! summary (simulator ground truth):
//!
//! * every run: the paper's strategy, status success, the robot never falls;
//! * lift: the object raised at least 0.05 m and carried at least 0.10 m forward;
//! * push: moved at least 0.15 m forward;
//! * pivot: moved at least 0.10 m (horizontal distance of the footprint's centre).

use crate::common;
use serde_json::Value;

/// One carry run's JSON summary.
fn carry(object: &str) -> Value {
    common::bt_run_summary(&["trees/carry.yaml", "--object", object, "--json"])
}

/// Runs the carry and checks what every run must: the strategy, success, no fall. Returns the
/// summary and the displacement (x, horizontal distance), m.
fn carried(object: &str, strategy: &str) -> (Value, f64, f64) {
    let s = carry(object);
    assert_eq!(s["strategy"], strategy, "{object}: {s}");
    assert_eq!(s["status"], "success", "{object}: {s}");
    assert_eq!(s["fell"], false, "{object}: {s}");
    let d: Vec<f64> = s["object_displacement_m"]
        .as_array()
        .expect("object_displacement_m")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect();
    let dx = d[0];
    let moved = d[0].hypot(d[1]);
    eprintln!("{object}: {strategy}, dx {dx:.3} m, moved {moved:.3} m");
    (s, dx, moved)
}

fn lifted(object: &str) {
    let (s, dx, _) = carried(object, "lift");
    let lift = s["object_max_lift_m"].as_f64().expect("object_max_lift_m");
    assert!(lift >= 0.05, "{object}: raised {lift} m: {s}");
    assert!(dx >= 0.10, "{object}: carried {dx} m: {s}");
}

fn pushed(object: &str) {
    let (s, dx, _) = carried(object, "push");
    assert!(dx >= 0.15, "{object}: pushed {dx} m: {s}");
}

fn pivoted_at_least_0_10_m(object: &str) {
    let (s, _, moved) = carried(object, "pivot");
    assert!(moved >= 0.10, "{object}: pivoted {moved} m: {s}");
}

#[test]
fn garbage_box_is_lifted_and_carried() {
    lifted("garbage_box");
}

#[test]
fn small_cardboard_box_is_lifted_and_carried() {
    lifted("small_cardboard_box");
}

#[test]
fn drawer_is_pushed() {
    pushed("drawer");
}

#[test]
fn tool_cart_is_pushed() {
    pushed("tool_cart");
}

#[test]
fn paper_carton_is_pushed() {
    pushed("paper_carton");
}

#[test]
fn storage_bin_is_pushed() {
    pushed("storage_bin");
}

#[test]
fn bookshelf_is_pivoted_at_least_0_10_m() {
    pivoted_at_least_0_10_m("bookshelf");
}

#[test]
fn cupboard_is_pivoted_at_least_0_10_m() {
    pivoted_at_least_0_10_m("cupboard");
}

#[test]
fn pc_case_is_pivoted_at_least_0_10_m() {
    pivoted_at_least_0_10_m("pc_case");
}

#[test]
fn speaker_cabinet_is_pivoted_at_least_0_10_m() {
    pivoted_at_least_0_10_m("speaker_cabinet");
}
