//! Issue 13: pivoting to a goal while walking. A catalog pivot object is pivoted to a goal
//! 0.6 m beyond its start (`bt-run trees/carry.yaml --object NAME --goal X,0`), the robot
//! stepping back to its stance between cycles with the object held softly
//! (`behaviors/src/leaves/cycle_hold.rs`).
//!
//! Tolerances are the issue's: a pivot carries at least 0.5 m and ends within 0.10 m of its
//! goal (ground truth), no fall. The pivot strategy stops at the cycle nearest the goal as the
//! robot believes it (`until_goal` in `trees/strategies/pivot.yaml`, within its tolerance); a
//! pivot cycle moves the object 0.02-0.03 m and cannot be shortened, and the robot's belief,
//! made of its walking odometry and its hands, is off by 3-16 mm on these objects (measured).

use crate::common;
use serde_json::Value;

/// How far beyond its start the goal lies, m (the issue asks at least 0.5 m).
const AHEAD_M: f64 = 0.6;

/// The goal tolerance for a pivot, m (ground truth).
const GOAL_TOLERANCE_M: f64 = 0.10;

/// The least distance pivoted, m.
const MIN_PIVOTED_M: f64 = 0.5;

fn pivoted_to_goal(object: &str) -> Value {
    let s = common::carried_to_goal(&format!("objects/{object}.yaml"), AHEAD_M, "pivot");
    let err = s["goal_error_m"].as_f64().expect("goal_error_m");
    assert!(
        err <= GOAL_TOLERANCE_M,
        "{object}: {err} m from the goal (issue: {GOAL_TOLERANCE_M} m): {s}"
    );
    let dx = s["object_displacement_m"][0].as_f64().unwrap();
    assert!(dx >= MIN_PIVOTED_M, "{object}: pivoted {dx} m: {s}");
    s
}

/// How many notes of the summary `s` contain `text`.
fn notes_with(s: &Value, text: &str) -> usize {
    let notes = s["notes"].as_array().expect("notes");
    notes
        .iter()
        .filter(|n| n.as_str().is_some_and(|n| n.contains(text)))
        .count()
}

#[test]
fn the_cupboard_is_pivoted_to_a_goal_0_6_m_ahead_stepping_between_cycles() {
    let s = pivoted_to_goal("cupboard");
    // pivot.yaml leaves a stance walk out while the stance is within 0.045 m and 0.05 rad of
    // the feet, and each walk ends 0.045 m beyond the stance (`lead_m`), so the feet use the
    // whole 0.09 m band: the cupboard's cycles move it 0.028 m, and the robot walks before
    // about every third or fourth cycle (measured: 6 walks for 21 cycles; 10 for 19 without
    // lead_m), not more often than every second and not less often than every fourth (each
    // cycle but the last is noted "done"; each walk "walked to its stance"); until session 12
    // it walked before every cycle but the first.
    let walks = notes_with(&s, "walked to its stance");
    let cycles = notes_with(&s, " done, ");
    assert!(
        2 * walks <= cycles && cycles <= 4 * walks + 4,
        "{walks} walks for {cycles} cycles: {s}"
    );
}

/// The cupboard carried to a goal 0.3 m beyond its start (the summary), with the shipped
/// strategies copied to a fresh temporary folder named after `tag` and each `(from, to)` of
/// `edits` applied in turn to `pivot.yaml` (which must contain each `from`).
fn cupboard_0_3_m_with(tag: &str, edits: &[(&str, &str)]) -> Value {
    let dir = std::env::temp_dir().join(format!("{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let shipped = common::root().join("trees/strategies");
    for e in std::fs::read_dir(&shipped).expect("strategies") {
        let p = e.expect("entry").path();
        let mut text = std::fs::read_to_string(&p).expect("strategy file");
        if p.file_name().is_some_and(|n| n == "pivot.yaml") {
            for (from, to) in edits {
                assert!(
                    text.contains(from),
                    "test set-up: pivot.yaml has no `{from}`"
                );
                text = text.replace(from, to);
            }
        }
        std::fs::write(dir.join(p.file_name().expect("name")), text).expect("copy");
    }
    let object = "objects/cupboard.yaml";
    let goal_x = common::start_x_m(object) + 0.3;
    let out = common::bt_run(&[
        "trees/carry.yaml",
        "--object",
        object,
        "--goal",
        &format!("{goal_x:.3},0"),
        "--strategies",
        dir.to_str().expect("utf-8 path"),
        "--json",
    ]);
    let _ = std::fs::remove_dir_all(&dir);
    common::summary(&out)
}

#[test]
fn a_cycle_out_of_reach_walks_to_its_stance_instead_of_ending_the_strategy() {
    // The shipped strategies with the pivot's walk left out within 1 m and 1 rad: the robot
    // then walks only when a cycle is out of the arms' reach from where its feet stand
    // (execute_strategy's fallback), where it used to end the strategy out of reach short of
    // the goal. Measured with the 2.7 s cycle (pivot.yaml's until session 16, set here): the
    // cupboard pivots nine cycles (0.25 m) from the stance, the tenth is out of reach, the
    // robot walks to its stance from the arms' reach limit and pivots on to the goal (0.025 m
    // off). Until the IK capped the hip and chest yaw speeds (`IkConfig::speed_limits`), the
    // left hand separated in that walk's first second, or the robot fell. With the shipped
    // 1.8 s cycle the same set-up still falls in that walk (README, Known gaps): a walk from
    // the reach limit is a last resort, and pivot.yaml walks while the stance is 0.045 m away,
    // long before the limit (the lesson: step before the arms reach their limits).
    let s = cupboard_0_3_m_with(
        "haul_skip_walk",
        &[
            (
                "skip_within_m: 0.045, skip_within_rad: 0.05",
                "skip_within_m: 1.0, skip_within_rad: 1.0",
            ),
            (", lead_m: 0.045", ""),
            ("duration_s: 0.3 }", "duration_s: 0.45 }"),
            ("duration_s: 0.2 }", "duration_s: 0.3 }"),
        ],
    );
    assert_eq!(s["fell"], false, "{s}");
    assert_eq!(s["status"], "success", "{s}");
    let walked_for_reach = notes_with(&s, "out of the arms' reach from where the feet stand");
    assert_eq!(walked_for_reach, 1, "{s}");
    // The one walk is the fallback's: its arrival is the only "walked to its stance" note.
    assert_eq!(notes_with(&s, "walked to its stance"), 1, "{s}");
    assert_eq!(notes_with(&s, "short of the goal"), 0, "{s}");
    let dx = s["object_displacement_m"][0]
        .as_f64()
        .expect("displacement");
    assert!(dx > 0.2, "pivoted {dx} m before the walk: {s}");
}

#[test]
fn the_speaker_cabinet_is_pivoted_to_a_goal_0_6_m_ahead() {
    pivoted_to_goal("speaker_cabinet");
}

#[test]
fn the_pc_case_drifting_sideways_stops_at_the_cycle_nearest_its_goal() {
    // The PC case's course runs about 0.1 rad left of its heading: it arrives 0.08-0.09 m to
    // the side of its goal. With the strategy's tolerance at 0.08 m it cycled on past the goal
    // until the time ran out (0.13 m off); within 0.10 m it stops at the nearest cycle.
    let s = pivoted_to_goal("pc_case");
    let notes = s["notes"].to_string();
    assert!(notes.contains("believed within"), "{notes}");
}

#[test]
fn the_bookshelf_is_pivoted_to_a_goal_0_6_m_ahead_on_bent_knees() {
    // The bookshelf is held at its 1.0 m grasp pair, where the IK stands the robot up on
    // straight knees. Before the walking knee bound (`IkConfig::walking_lower_bounds`), the
    // 20th stance walk straightened the stance knee to its stop as the swing foot rose, the
    // waist lurched 58 mm back and the right grasp slipped off at 126.5 s, 0.03 m from the
    // goal (measured).
    pivoted_to_goal("bookshelf");
}

#[test]
fn a_stance_walk_that_leads_the_stance_walks_less_often() {
    // `lead_m` (pivot.yaml: 0.045 m): each stance walk ends 0.045 m beyond the stance, so the
    // feet start at the near end of the 0.045 m band they may lag in and use twice the travel
    // before the next walk. The cupboard to a goal 0.3 m ahead, with the shipped pivot.yaml and
    // with its lead_m taken out: fewer stance walks with it, both at the goal.
    let with = cupboard_0_3_m_with("haul_lead_walk", &[]);
    let without = cupboard_0_3_m_with("haul_no_lead_walk", &[(", lead_m: 0.045", "")]);
    for s in [&with, &without] {
        assert_eq!(s["status"], "success", "{s}");
        assert_eq!(s["fell"], false, "{s}");
        let err = s["goal_error_m"].as_f64().expect("goal_error_m");
        assert!(err <= GOAL_TOLERANCE_M, "{err} m from the goal: {s}");
    }
    let walks = |s: &Value| notes_with(s, "walked to its stance");
    println!(
        "stance walks: {} with lead_m, {} without",
        walks(&with),
        walks(&without)
    );
    assert!(
        walks(&with) >= 1 && walks(&with) < walks(&without),
        "{} walks with lead_m, {} without",
        walks(&with),
        walks(&without)
    );
}
