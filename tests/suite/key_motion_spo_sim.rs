//! The generic key-motion SPO (`key_motion_spo`, eqs. 6-9) against the simulator, configured
//! only by the strategies' YAML and the tree:
//!
//! * as the tilt/slide probe (tests/trees/key_motion_tilt_slide.yaml) on `speaker_cabinet`.
//!   objects/speaker_cabinet.yaml: grasped high (h = 0.85 m) it tilts at a total push of
//!   c m g / h = 24.2 N and slides only at μ m g = 96.1 N (eqs. 13, 14); the hands push up to
//!   2 × 30 N (the push cap), so it tilts first: verdict `tilt`, strategy `pivot`;
//! * as a leaving-floor probe (tests/trees/key_motion_leaving_floor.yaml): the 1 kg
//!   `garbage_box` (m g = 9.8 N < 2 × 20 N, eq. 21) is `lifted` (strategy `lift`, Table II's
//!   key motion); the 14 kg `speaker_cabinet` (137 N > 40 N) stays `still`.

use std::path::PathBuf;
use std::process::Command;

/// Runs `tree` on `object`; returns the JSON summary and its notes.
fn run(tree: &str, object: &str) -> (serde_json::Value, Vec<String>) {
    let o = Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .args([tree, "--object", object, "--json", "--max-time", "60"])
        .current_dir(PathBuf::from(env!("CARGO_MANIFEST_DIR")))
        .output()
        .expect("bt-run starts");
    let out = String::from_utf8_lossy(&o.stdout);
    let last = out.lines().last().unwrap_or("");
    let s: serde_json::Value =
        serde_json::from_str(last).unwrap_or_else(|e| panic!("summary `{last}` is not JSON: {e}"));
    let notes = s["notes"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|n| n.as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default();
    assert_eq!(s["fell"], false, "{s}");
    assert_eq!(s["status"], "success", "{s}");
    (s, notes)
}

fn has_note(notes: &[String], text: &str) -> bool {
    notes.iter().any(|n| n.contains(text))
}

#[test]
fn as_the_tilt_slide_probe_it_calls_the_speaker_cabinet_a_pivot() {
    let (s, notes) = run("tests/trees/key_motion_tilt_slide.yaml", "speaker_cabinet");
    assert!(
        has_note(&notes, "key_motion_spo tilt_slide: `tilt` (pivot)"),
        "verdict note: {notes:?}"
    );
    assert_eq!(s["strategy"], "pivot", "{s}");
}

#[test]
fn as_a_leaving_floor_probe_it_lifts_the_garbage_box_only() {
    let (s, notes) = run("tests/trees/key_motion_leaving_floor.yaml", "garbage_box");
    assert!(
        has_note(&notes, "key_motion_spo leaving_floor: `lifted` (lift)"),
        "verdict note: {notes:?}"
    );
    assert_eq!(s["strategy"], "lift", "{s}");
    let (s, notes) = run(
        "tests/trees/key_motion_leaving_floor.yaml",
        "speaker_cabinet",
    );
    assert!(
        has_note(&notes, "key_motion_spo leaving_floor: `still`"),
        "verdict note: {notes:?}"
    );
    assert_eq!(s["strategy"], "", "still: no strategy; {s}");
}
