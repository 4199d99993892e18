//! Issue 12: the leaving-floor probe measures leaving the floor, on objects outside the catalog
//! built for each failure mode seen before (`tests/objects/`, statics in each file's header):
//!
//! - the centre of mass **ahead** of the grasp pair: free to turn, the pull tipped the object
//!   about its far bottom edge at the tipping force and the reaction saturated there ("lifted"
//!   at 15.1 N per hand on a 4.7 kg box that needs 23.1 N); now "still", tipping observed ahead;
//! - **behind** and **sideways**: likewise, tipping observed behind and to the left;
//! - a lift near f_z,th (0.83 and 0.91 of it), once missed because the reaction crept up as the
//!   ramp flattened; and the cardboard box of the catalog (0.91 f_z,th);
//! - a low-friction slide (casters, μ 0.03), whose verdict came 0.20-0.26 s late, and a heavy
//!   slow one (18.6 kg on casters), 0.22 s late before the slide was tested at floor level;
//! - a light, tall box the pull tips onto its far edge before it lifts, whose lift event was
//!   once read from one sample of the edge's swinging floor reaction.
//!
//! Each runs `trees/decide.yaml` and checks the verdicts against statics (eqs. (13), (14),
//! (21)), the simulator's ground truth (a "lifted" object left the floor; a "still" one never
//! rose) and the latency (≤ 0.2 s after the physical event, paper result 6).

use crate::common::{bt_run, root};
use serde_json::Value;

fn decide(object: &str) -> Value {
    decide_with(object, &[])
}

/// [`decide`] with more `bt-run` arguments.
fn decide_with(object: &str, extra: &[&str]) -> Value {
    let mut args = vec!["trees/decide.yaml", "--object", object, "--json"];
    args.extend_from_slice(extra);
    let o = bt_run(&args);
    let out = String::from_utf8_lossy(&o.stdout);
    let last = out.lines().last().unwrap_or("");
    serde_json::from_str(last).unwrap_or_else(|e| {
        panic!(
            "{object}: no JSON summary ({e}); stderr: {}",
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

fn probe<'a>(j: &'a Value, name: &str) -> &'a Value {
    j["spo"]
        .as_array()
        .and_then(|a| a.iter().find(|e| e["probe"] == name))
        .unwrap_or_else(|| panic!("no {name} verdict in {j}"))
}

fn value(p: &Value, key: &str) -> f64 {
    p["values"][key]
        .as_f64()
        .unwrap_or_else(|| panic!("no value {key} in {p}"))
}

/// The tilt/slide latency after its physical event, which must have happened.
fn latency(p: &Value) -> f64 {
    p["latency_s"]
        .as_f64()
        .unwrap_or_else(|| panic!("no physical event for {p}"))
}

/// An object too heavy for f_z,th that the pull tips: still, then tilt/slide decides.
fn check_tipped(file: &str, strategy: &str, tip: &str) {
    let j = decide(&format!("tests/objects/{file}.yaml"));
    let lf = probe(&j, "leaving_floor");
    assert_eq!(lf["verdict"], "still", "{file}: {lf}");
    // The ground truth: it never left the floor (under 1 mm of its lowest corner).
    let lift = j["object_max_lift_m"].as_f64().expect("max lift");
    assert!(lift < 1e-3, "{file}: rose {lift} m");
    let observed = haul_behaviors::leaves::leaving_floor_spo::tip_observation(
        value(lf, "tip_pitch_rad"),
        value(lf, "tip_roll_rad"),
    );
    assert_eq!(observed, tip, "{file}: {lf}");
    assert_eq!(j["strategy"], strategy, "{file}");
    let ts = probe(&j, "tilt_slide");
    let l = latency(ts);
    assert!((0.0..=0.2).contains(&l), "{file}: tilt/slide latency {l} s");
}

/// A liftable object's decision: lifted, with the floor letting go within 0.2 s before the
/// verdict; returns the summary and the verdict's entry.
fn decided_lifted(object: &str) -> (Value, Value) {
    let j = decide(object);
    let lf = probe(&j, "leaving_floor").clone();
    assert_eq!(lf["verdict"], "lifted", "{object}: {lf}");
    assert_eq!(j["strategy"], "lift", "{object}");
    let l = latency(&lf);
    assert!((0.0..=0.2).contains(&l), "{object}: lift latency {l} s");
    (j, lf)
}

/// A liftable object: lifted as [`decided_lifted`], at its weight.
fn check_lifted(object: &str) {
    let (_, lf) = decided_lifted(object);
    let lf = &lf;
    // The saturation is the weight share: the object's weight over both hands.
    let sat = value(lf, "saturation_left_n") + value(lf, "saturation_right_n");
    let mass = mass_kg(object);
    let mg = mass * 9.81;
    assert!(
        (sat - mg).abs() < 0.05 * mg,
        "{object}: saturation {sat} N against m g = {mg} N"
    );
}

fn mass_kg(object: &str) -> f64 {
    let path = if object.ends_with(".yaml") {
        root().join(object)
    } else {
        root().join(format!("objects/{object}.yaml"))
    };
    let text = std::fs::read_to_string(&path).expect("object file");
    let y: serde_yaml::Value = serde_yaml::from_str(&text).expect("yaml");
    y["physical"]["mass_kg"].as_f64().expect("mass_kg")
}

#[test]
fn a_pull_with_the_centre_of_mass_ahead_tips_and_is_not_read_as_a_lift() {
    check_tipped("tip_ahead", "pivot", "ahead");
}

#[test]
fn a_pull_with_the_centre_of_mass_behind_tips_backwards_and_is_still() {
    check_tipped("tip_behind", "pivot", "behind");
}

#[test]
fn a_pull_with_the_centre_of_mass_to_the_left_rolls_and_is_still() {
    check_tipped("tip_side", "pivot", "left");
}

#[test]
fn a_light_box_with_its_centre_of_mass_far_ahead_is_lifted_at_its_weight() {
    check_lifted("tests/objects/lift_ahead.yaml");
}

#[test]
fn a_lift_at_0_83_of_f_z_th_is_detected() {
    check_lifted("tests/objects/lift_at_0_85.yaml");
}

#[test]
fn a_lift_at_0_91_of_f_z_th_on_a_high_friction_floor_is_detected() {
    check_lifted("tests/objects/lift_at_0_9.yaml");
}

#[test]
fn the_catalog_cardboard_box_is_lifted() {
    check_lifted("cardboard_box");
}

/// An object too heavy to lift that slides under the push: still, then `slide` (push), and
/// the verdict within 0.2 s of the slide's onset.
fn check_slides(file: &str) {
    let j = decide(&format!("tests/objects/{file}.yaml"));
    assert_eq!(probe(&j, "leaving_floor")["verdict"], "still", "{file}");
    let ts = probe(&j, "tilt_slide");
    assert_eq!(ts["verdict"], "slide", "{file}: {ts}");
    assert_eq!(j["strategy"], "push", "{file}");
    let l = latency(ts);
    assert!((0.0..=0.2).contains(&l), "{file}: slide latency {l} s");
}

#[test]
fn a_low_friction_slide_is_decided_within_0_2_s() {
    check_slides("slide_low_friction");
}

#[test]
fn a_slow_heavy_slide_on_casters_is_decided_within_0_2_s() {
    // 18.6 kg at a 0.99 m grasp: it reached the grasp-level slide line (h β̇_th + ẋ_mrg) 0.22 s
    // after the 0.5 mm mark, 0.37 s after it began to move at 1 mm/s (the event's onset);
    // tested at floor level (push.yaml, `at: floor`) the verdict needs only ẋ_mrg: 0.10 s.
    check_slides("slide_heavy_on_casters");
}

#[test]
fn a_light_slide_with_noisy_wrist_sensors_is_decided_within_0_2_s() {
    // With `--noise` at this seed (the sweep's per-object seed of index 226) the wrist sensors
    // read offsets of up to 1 N per axis, about the box's whole friction (2.2 N). Without their
    // calibration (`control::wrist_tare`) the impedance control moved the hands to cancel the
    // offsets and dragged the box 9 mm (8 mm sideways) before the push, and the slide verdict
    // came 1.14 s after the box began to move. The push probe pushes along x only: a box
    // that moves sideways by more than 2 mm was moved by the offsets.
    let file = "tests/objects/slide_light_on_casters.yaml";
    let j = decide_with(file, &["--noise", "--seed", "12464122921415182987"]);
    assert_eq!(probe(&j, "leaving_floor")["verdict"], "still", "{file}");
    let ts = probe(&j, "tilt_slide");
    assert_eq!(ts["verdict"], "slide", "{file}: {ts}");
    let l = latency(ts);
    assert!((0.0..=0.2).contains(&l), "{file}: slide latency {l} s");
    let dy = j["object_displacement_m"][1]
        .as_f64()
        .expect("object displacement");
    assert!(dy.abs() < 2e-3, "{file}: the box moved {dy} m sideways");
}

/// An object too heavy to lift, which tips under the push: still, then `tilt` (pivot), and the
/// verdict within 0.2 s of the tilt.
fn check_tilts_under_push(file: &str) {
    let j = decide(&format!("tests/objects/{file}.yaml"));
    let lf = probe(&j, "leaving_floor");
    assert_eq!(lf["verdict"], "still", "{file}: {lf}");
    let lift = j["object_max_lift_m"].as_f64().expect("max lift");
    assert!(lift < 1e-3, "{file}: rose {lift} m");
    let ts = probe(&j, "tilt_slide");
    assert_eq!(ts["verdict"], "tilt", "{file}: {ts}");
    assert_eq!(j["strategy"], "pivot", "{file}");
    let l = latency(ts);
    assert!((0.0..=0.2).contains(&l), "{file}: tilt latency {l} s");
}

#[test]
fn a_heavy_box_tipping_under_the_push_on_a_grippy_floor_is_not_read_as_a_slide() {
    // 20 kg, μ 0.88: the push tips it at 37.5 N, a fifth of μ m g. The hands' pitch alone lagged
    // the object's (the grip turns under the hands' damping torque) and the hands' x rate
    // crossed the slide line first; the grip's deflection is now put back (tilt_slide_spo).
    check_tilts_under_push("tip_under_push_grippy");
}

#[test]
fn a_box_the_pull_tips_just_below_f_z_th_is_still() {
    // 10.6 kg: the pull tips it about its far bottom edge at 19.6 N per hand; the reaction then
    // lags the command as the hands rise, which the force test alone read as "lifted" at
    // 18.8 N. Its lowest corner never rose.
    check_tilts_under_push("tip_under_pull_near_cap");
}

#[test]
fn a_box_the_pull_tips_onto_its_far_edge_before_it_lifts_is_lifted_within_0_2_s_of_leaving() {
    // The tipped box rests on its far edge's two corners, where the floor reaction swung with a
    // 4 ms period between 0.15 and 3.7 N for 0.45 s before the edge let go: one sample under 1 %
    // of the weight had counted as the lift (latency 0.545 s). The event now averages 10 ms.
    check_lifted("tests/objects/lift_tipping_onto_far_edge.yaml");
}

#[test]
fn a_lift_at_the_end_of_the_ramp_is_detected() {
    check_lifted("tests/objects/lift_at_ramp_end.yaml");
}

#[test]
fn a_light_box_on_casters_is_lifted_at_its_weight_within_0_2_s_of_leaving_the_floor() {
    // 1 kg, 1.5 m tall, held 0.12 m behind and below its centre of mass. Until session 12 the
    // simulator's grasp springs let go of it as it left the floor: with the floor no longer
    // holding it, the two explicit springs (gains capped for the whole 1 kg each) diverged,
    // their forces growing from 70 to 168 N in 7 ms, past the 150 N grip limit, the box fell
    // back and there was no lift to time the verdict against (it was checked for the verdict
    // only). The caps now take the object's mass as felt at the grasp point, shared by the two
    // hands (`GraspConfig::effective`): the box stays held, the floor lets go, and the verdict
    // is timed and weighed like every other lift (the saturation is m g over both hands).
    check_lifted("tests/objects/lift_light_on_casters.yaml");
}
