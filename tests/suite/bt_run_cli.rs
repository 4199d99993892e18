//! `bt-run` end to end: exit codes, the text and JSON summaries, the trace file, --max-time,
//! --list-nodes, --dot, --help, and the malformed-tree corpus (every file: exit 2, located
//! message, no panic). Data roots, objects and strategies: `tests/suite/bt_run_data.rs`.

use crate::common::{bt_run, root, summary};
use std::path::{Path, PathBuf};
use std::process::Output;

fn last_line(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .last()
        .unwrap_or("")
        .to_string()
}

fn tmp(name: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("bt-run-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_file(&p);
    p
}

#[test]
fn example_tree_succeeds_with_a_json_summary_on_the_last_line() {
    let o = bt_run(&["trees/examples/hello.yaml", "--json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let j: serde_json::Value = serde_json::from_str(&last_line(&o)).expect("summary is JSON");
    assert_eq!(j["status"], "success");
    assert_eq!(j["strategy"], "push");
    assert_eq!(j["fell"], false);
    // wait 0.03 s: running on ticks 1-3, done on tick 4 (t = 0.03 s), where lift's first
    // attempt starts; its scripted step fails on ticks 5 and 6 (the second attempt starts at
    // once on tick 5, since the child was running: no yield), push runs on ticks 6-8 and the
    // root succeeds on tick 8, t = 0.07 s.
    assert_eq!(j["ticks"], 8);
    assert!((j["sim_time_s"].as_f64().expect("number") - 0.07).abs() < 1e-12);
    assert!(j["wall_time_s"].as_f64().is_some());
}

#[test]
fn failing_tree_exits_1_and_says_failure() {
    let o = bt_run(&["trees/examples/failing.yaml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(last_line(&o).starts_with("FAILURE: "), "{}", last_line(&o));
}

/// The text summary: `label: value` lines with something to say (never `null` or empty),
/// then `SUCCESS: WHY` as the last line.
#[test]
fn text_summary_says_what_happened_without_nulls() {
    let o = bt_run(&["trees/examples/hello.yaml"]);
    assert_eq!(o.status.code(), Some(0));
    let out = String::from_utf8_lossy(&o.stdout);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[lines.len() - 3], "strategy: push", "{out}");
    assert!(
        lines[lines.len() - 2].starts_with("time: 0.07 s simulated in 8 ticks, "),
        "{out}"
    );
    assert_eq!(lines[lines.len() - 1], "SUCCESS: the root returned success");
    for l in &lines {
        assert!(!l.contains("null") && !l.trim_end().ends_with(':'), "{l}");
    }
    // A tree that sets no strategy has no strategy line.
    let o = bt_run(&["trees/examples/failing.yaml"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(!out.contains("strategy"), "{out}");
}

/// `--max-time` takes a finite number of seconds > 0; anything else is a clear message and
/// exit 2 (clap's `-1` used to be read as an unknown flag).
#[test]
fn max_time_must_be_a_positive_finite_number() {
    for bad in ["-1", "0", "nan", "inf", "-inf", "soon"] {
        let o = bt_run(&["trees/examples/hello.yaml", "--max-time", bad]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {err}");
        assert!(err.contains("--max-time"), "{bad}: {err}");
        assert!(
            err.contains("finite number of seconds > 0") || err.contains("not a number"),
            "{bad}: {err}"
        );
        assert!(!err.contains("panicked"), "{bad}: {err}");
    }
}

/// `--json` numbers are rounded by unit (src/precision.rs), so none prints 15 digits.
#[test]
fn json_numbers_are_short() {
    let o = bt_run(&["trees/examples/forever.yaml", "--max-time", "0.3", "--json"]);
    let line = last_line(&o);
    let j: serde_json::Value = serde_json::from_str(&line).expect("json");
    assert_eq!(j["sim_time_s"], 0.3, "{line}");
    let wall = j["wall_time_s"].as_f64().expect("wall");
    assert_eq!(wall, (wall * 1e4).round() / 1e4, "{line}");
}

#[test]
fn max_time_halts_the_tree_and_fails() {
    let o = bt_run(&["trees/examples/forever.yaml", "--max-time", "1", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let j: serde_json::Value = serde_json::from_str(&last_line(&o)).expect("json");
    assert_eq!(j["status"], "failure");
    assert!(j["reason"].as_str().expect("reason").contains("--max-time"));
    // Ticks at 0, 0.01, ..., 1.00 s: 101 ticks.
    assert_eq!(j["ticks"], 101);
}

#[test]
fn trace_is_written_as_json_lines_and_never_overwritten_without_force() {
    let p = tmp("trace.jsonl");
    let ps = p.to_str().expect("utf8 path");
    let o = bt_run(&["trees/examples/hello.yaml", "--trace", ps]);
    assert_eq!(o.status.code(), Some(0));
    let text = std::fs::read_to_string(&p).expect("trace written");
    let events: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("each line is JSON"))
        .collect();
    assert!(
        events
            .iter()
            .any(|e| e["event"] == "write" && e["key"] == "strategy" && e["value"] == "push")
    );
    assert!(
        events
            .iter()
            .any(|e| e["event"] == "status" && e["node"] == "Main/mission" && e["to"] == "success")
    );
    // A second run must refuse to touch the file.
    std::fs::write(&p, "keep me\n").expect("write");
    let o = bt_run(&["trees/examples/hello.yaml", "--trace", ps]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&p).expect("read"), "keep me\n");
    let o = bt_run(&["trees/examples/hello.yaml", "--trace", ps, "--force"]);
    assert_eq!(o.status.code(), Some(0));
    assert_ne!(std::fs::read_to_string(&p).expect("read"), "keep me\n");
    let _ = std::fs::remove_file(&p);
}

#[test]
fn list_nodes_prints_every_builtin_with_its_ports() {
    let o = bt_run(&["--list-nodes"]);
    assert_eq!(o.status.code(), Some(0));
    let s = String::from_utf8_lossy(&o.stdout);
    for n in [
        "reactive_sequence",
        "parallel",
        "switch",
        "retry",
        "timeout",
        "scripted",
        "set",
        "check",
        "wait",
        "subtree",
    ] {
        assert!(s.contains(n), "missing {n}");
    }
    assert!(s.contains("success_count"));
}

#[test]
fn dot_prints_graphviz() {
    let o = bt_run(&["trees/examples/hello.yaml", "--dot"]);
    assert_eq!(o.status.code(), Some(0));
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.starts_with("digraph tree {"));
    assert!(s.contains("n0 -> n1;"));
    assert!(
        s.contains("[label=\"subtree DryLift\", shape=folder];"),
        "subtree nodes name their tree: {s}"
    );
}

/// `--dot` draws a robot tree without `--object` (it needs no simulator).
#[test]
fn dot_draws_a_robot_tree_without_an_object() {
    let o = bt_run(&["trees/carry.yaml", "--dot"]);
    let s = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for want in [
        "subtree Probe",
        "subtree Execute",
        "execute_strategy",
        "leaving_floor_spo",
    ] {
        assert!(s.contains(want), "{want} missing: {s}");
    }
}

#[test]
fn help_teaches_examples_and_exit_codes() {
    let o = bt_run(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("Exit codes:") && s.contains("trees/examples/") && s.contains("--max-time"));
    for flag in [
        "bt-run --list-objects",
        "bt-run --list-strategies",
        "--root ",
        "HAUL_ROOT",
        "--strategies ",
        "--object drawer.yaml",
        "--dot |",
        "SUCCESS: WHY",
    ] {
        assert!(s.contains(flag), "--help has no example of `{flag}`");
    }
}

#[test]
fn bad_options_and_missing_files_exit_2() {
    assert_eq!(bt_run::<&str>(&[]).status.code(), Some(2));
    assert_eq!(
        bt_run(&["trees/examples/hello.yaml", "--max-time", "nan"])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(bt_run(&["no/such/tree.yaml"]).status.code(), Some(2));
}

#[test]
fn every_corpus_tree_exits_2_with_a_located_error_and_no_panic() {
    let dir = Path::new("engine/tests/corpus/bad");
    let mut n = 0;
    for e in std::fs::read_dir(root().join(dir)).expect("corpus") {
        let p = dir.join(e.expect("entry").file_name());
        let o = bt_run(&[p.to_str().expect("utf8")]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{}: {err}", p.display());
        assert!(!err.contains("panicked"), "{}: {err}", p.display());
        assert!(
            (err.contains(".yaml:") || err.contains(".xml:")) && err.contains(": error: "),
            "{}: unlocated: {err}",
            p.display()
        );
        n += 1;
    }
    assert!(n >= 30);
}

/// Issue 17: the `--json` summary's `blackboard` holds every main-tree key with a value, typed
/// as JSON; a subtree output remapped to the main tree appears under the main key; the
/// subtree's private key and a key never written are absent.
#[test]
fn json_summary_reports_the_final_main_blackboard() {
    let o = bt_run(&["tests/trees/blackboard_outputs.yaml", "--json"]);
    let j = summary(&o);
    assert_eq!(o.status.code(), Some(0), "{j}");
    let bb = j["blackboard"]
        .as_object()
        .expect("blackboard is an object");
    let expected = serde_json::json!({
        "attempts": 3,
        "home": {"xyz": [0.5, -0.25, 0.0], "rpy": [0.0, 0.0, 1.5]},
        "label": "carried",
        "ratio": 0.25,
        "counted": 7,
        "done": true,
    });
    assert_eq!(serde_json::Value::Object(bb.clone()), expected);
    for absent in ["scratch", "result", "never"] {
        assert!(
            !bb.contains_key(absent),
            "`{absent}` must not appear: {bb:?}"
        );
    }
    assert!(
        bb.keys().all(|k| !k.contains('/')),
        "no scoped subtree key: {bb:?}"
    );
}
