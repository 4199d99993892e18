//! Shared by the integration tests that run the `bt-run` binary; each module of the `suite`
//! test binary uses part of it.
#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::PathBuf;
use std::process::{Command, Output};

use serde_json::Value;

/// The workspace root (the root package's manifest directory).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs `bt-run` with `args` from the workspace root.
pub fn bt_run<S: AsRef<OsStr>>(args: &[S]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("bt-run starts")
}

/// The summary of a run: the last line of stdout, as JSON; panics with stderr if it is not.
pub fn summary(o: &Output) -> Value {
    let out = String::from_utf8_lossy(&o.stdout);
    let last = out.lines().last().unwrap_or("");
    serde_json::from_str(last).unwrap_or_else(|e| {
        panic!(
            "summary `{last}` is not JSON ({e}); stderr: {}",
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

/// Runs `bt-run` with `args` (add `--json`) and returns its summary.
pub fn bt_run_summary<S: AsRef<OsStr>>(args: &[S]) -> Value {
    summary(&bt_run(args))
}

/// An object file's starting x, m (its kinematic pose), `path` relative to the workspace root.
pub fn start_x_m(path: &str) -> f64 {
    let text = std::fs::read_to_string(root().join(path)).expect("object file");
    let doc: serde_yaml::Value = serde_yaml::from_str(&text).expect("yaml");
    doc["kinematic"]["pose"]["xyz"][0].as_f64().expect("pose x")
}

/// Runs `trees/carry.yaml` on the object file `path` with a goal `ahead_m` beyond its start
/// (rounded to the millimetre), and checks what every carry to a goal must show: the
/// `strategy` decided, success, no fall, the goal reported, and steps taken. Returns the
/// summary.
pub fn carried_to_goal(path: &str, ahead_m: f64, strategy: &str) -> Value {
    let goal_x = ((start_x_m(path) + ahead_m) * 1000.0).round() / 1000.0;
    let goal = format!("{goal_x:.3},0");
    let s = bt_run_summary(&[
        "trees/carry.yaml",
        "--object",
        path,
        "--goal",
        &goal,
        "--json",
    ]);
    assert_eq!(s["strategy"], strategy, "{path}: {s}");
    assert_eq!(s["status"], "success", "{path}: {s}");
    assert_eq!(s["fell"], false, "{path}: {s}");
    assert_eq!(s["goal_m"][0].as_f64(), Some(goal_x), "{s}");
    assert!(s["steps"].as_u64().unwrap() > 0, "{path}: no step: {s}");
    s
}
