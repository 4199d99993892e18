//! What a newcomer reads after a simulated mission: the text summary (strategy and the probes
//! that decided it, what was executed, how far the object moved, the reason of a failure), the
//! JSON's rounded numbers and its notes (the last cycle's "done" note included), and the
//! key-motion example of docs/tree-authoring.md, which must succeed.

use crate::common;
use crate::common::bt_run;
use std::process::Output;

fn text(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn line<'a>(out: &'a str, label: &str) -> &'a str {
    out.lines()
        .find(|l| l.starts_with(&format!("{label}: ")))
        .unwrap_or_else(|| panic!("no `{label}:` line in {out}"))
}

/// The drawer is pushed: the text says so, with the probes, the cycles and the distance.
#[test]
fn carrying_the_drawer_reads_as_a_story() {
    let o = bt_run(&["trees/carry.yaml", "--object", "drawer"]);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}");
    let strategy = line(&out, "strategy");
    assert!(
        strategy.starts_with("strategy: push (probes: leaving_floor = still at ")
            && strategy.contains("tilt_slide = slide at ")
            && strategy.contains("s after the slide began)"),
        "{strategy}"
    );
    assert_eq!(
        line(&out, "executed"),
        "executed: push: cycle 3 of 3 done, the strategy is complete"
    );
    let object = line(&out, "object");
    assert!(object.starts_with("object: moved 0.1"), "{object}");
    assert!(object.contains("raised at most 0.0 mm"), "{object}");
    assert_eq!(
        out.lines().last(),
        Some("SUCCESS: the root returned success")
    );
    assert!(!out.contains("null"), "{out}");

    let o = bt_run(&["trees/carry.yaml", "--object", "drawer", "--json"]);
    let j = common::summary(&o);
    let notes: Vec<&str> = j["notes"]
        .as_array()
        .expect("notes")
        .iter()
        .filter_map(|n| n.as_str())
        .collect();
    assert!(
        notes
            .iter()
            .any(|n| n
                .contains("execute_strategy: push: cycle 3 of 3 done, the strategy is complete")),
        "the last cycle's note: {notes:?}"
    );
    // Rounded by unit: metres to 0.1 mm, seconds to 0.1 ms, newtons to 1 mN.
    let dx = j["object_displacement_m"][0].as_f64().expect("dx");
    assert_eq!(dx, (dx * 1e4).round() / 1e4, "{j}");
    let latency = j["spo"][1]["latency_s"].as_f64().expect("latency");
    assert_eq!(latency, (latency * 1e4).round() / 1e4, "{j}");
    let f = j["spo"][0]["values"]["saturation_left_n"]
        .as_f64()
        .expect("f");
    assert_eq!(f, (f * 1e3).round() / 1e3, "{j}");
    assert!(!j.to_string().contains("99999"), "{j}");
}

/// An object too heavy to move fails with the mission's reason on the last line, not only in
/// the JSON notes.
#[test]
fn a_still_object_fails_with_its_reason_on_the_last_line() {
    let o = bt_run(&[
        "trees/carry.yaml",
        "--object",
        "tests/objects/still_heavy.yaml",
    ]);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(1), "{out}");
    assert!(
        line(&out, "strategy").starts_with("strategy: none proved (probes: leaving_floor = still"),
        "{out}"
    );
    let last = out.lines().last().expect("last line");
    assert!(
        last.starts_with("FAILURE: still everywhere: the object neither left the floor")
            && last.ends_with("; the root returned failure"),
        "{last}"
    );
    assert!(!out.contains("executed:"), "nothing was executed: {out}");
}

/// docs/tree-authoring.md's key-motion example: a probe and a strategy of one's own, from
/// `--strategies`, proved on the drawer and executed.
#[test]
fn the_key_motion_example_proves_and_executes_its_strategy() {
    let o = bt_run(&[
        "trees/examples/key_motion_shove.yaml",
        "--object",
        "drawer",
        "--strategies",
        "trees/examples/key_motion/strategies",
        "--json",
    ]);
    let j = common::summary(&o);
    assert_eq!(j["status"], "success", "{j}");
    assert_eq!(j["strategy"], "shove", "{j}");
    assert_eq!(j["spo"][0]["probe"], "forward_slide", "{j}");
    assert_eq!(j["spo"][0]["verdict"], "slid", "{j}");
    let dx = j["object_displacement_m"][0].as_f64().expect("dx");
    assert!(
        (0.04..0.07).contains(&dx),
        "planned 0.05 m, moved {dx} m: {j}"
    );
    assert_eq!(j["fell"], false);
}
