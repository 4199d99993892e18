//! `bt-run --replay` on the command line: the file rule (never replaced without --force, checked
//! before the run), --object required, and the same run giving the same bytes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bt_run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .expect("bt-run runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("replay-cli-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn an_existing_replay_is_refused_before_the_run_and_force_replaces_it() {
    let d = scratch("exists");
    let f = d.join("r.html");
    std::fs::write(&f, "keep me").unwrap();
    let o = bt_run(&["trees/decide.yaml", "--object", "drawer", "--replay", s(&f)]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("exists; pass --force"), "{err}");
    assert_eq!(std::fs::read_to_string(&f).unwrap(), "keep me");
    // No sim time was spent: the summary line never came.
    assert!(o.stdout.is_empty());

    let o = bt_run(&[
        "trees/examples/hello.yaml",
        "--replay",
        s(&d.join("x.html")),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--replay needs the simulator"));
    let o = bt_run(&[
        "trees/decide.yaml",
        "--object",
        "drawer",
        "--replay",
        s(&d.join("no/such/dir/r.html")),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("does not exist"));

    // A short (halted) run still writes its replay, over the old file with --force.
    let o = bt_run(&[
        "trees/decide.yaml",
        "--object",
        "drawer",
        "--max-time",
        "1",
        "--force",
        "--replay",
        s(&f),
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains(&format!("replay: {}", f.display())), "{out}");
    let page = std::fs::read_to_string(&f).unwrap();
    assert!(page.starts_with("<!DOCTYPE html>"));
    assert!(page.contains("haul replay: trees/decide.yaml with drawer, seed 0"));
}

#[test]
fn the_same_run_gives_the_same_replay_bytes() {
    let d = scratch("same");
    let (a, b) = (d.join("a.html"), d.join("b.html"));
    for f in [&a, &b] {
        let o = bt_run(&[
            "trees/decide.yaml",
            "--object",
            "drawer",
            "--seed",
            "3",
            "--noise",
            "--max-time",
            "1.5",
            "--json",
            "--replay",
            s(f),
        ]);
        assert_eq!(o.status.code(), Some(1));
        // With --json stdout is the summary alone.
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object");
        assert_eq!(v["seed"], 3);
    }
    let (x, y) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert!(x == y, "two runs of the same seed gave different replays");
    let text = String::from_utf8(x).unwrap();
    assert!(text.contains(r#""seed":3"#) && text.contains(r#""noise":true"#));
}

/// The replay's data, read back out of the page.
fn page_data(page: &str) -> serde_json::Value {
    let start = page
        .find(r#"id="haul-replay-data">"#)
        .expect("the data element")
        + 22;
    let end = start + page[start..].find("</script>").expect("its end");
    serde_json::from_str(&page[start..end]).expect("the data is JSON")
}

#[test]
fn a_walk_in_the_empty_world_has_its_footsteps_with_landing_times() {
    let d = scratch("walk");
    let f = d.join("walk.html");
    let o = bt_run(&[
        "trees/examples/walk.yaml",
        "--max-time",
        "3",
        "--replay",
        s(&f),
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let data = page_data(&std::fs::read_to_string(&f).unwrap());
    assert!(data["object"].is_null() && data["scene"]["object"].is_null());
    let steps = data["footsteps"].as_array().expect("footsteps");
    assert!(steps.len() >= 4, "{steps:?}");
    let landed: Vec<f64> = steps.iter().filter_map(|s| s["t_s"].as_f64()).collect();
    assert!(
        !landed.is_empty() && landed.iter().all(|t| *t > 0.0 && *t <= 3.0),
        "{landed:?}"
    );
    assert!(landed.windows(2).all(|w| w[0] <= w[1]));
    // Steps alternate feet and go forward.
    assert_ne!(steps[0]["side"], steps[1]["side"]);
    assert!(steps[1]["xyz_mm"][0].as_i64() > steps[0]["xyz_mm"][0].as_i64());
}
