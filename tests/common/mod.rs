//! Shared by the integration tests that run the `bt-run` binary. Each test binary compiles
//! this module and uses part of it.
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
