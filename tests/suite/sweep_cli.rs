//! `sweep` end to end (issue 12, "a short sweep runs in CI as a test of the tool"): a few random
//! boxes decided in the simulator, the CSV and the maps written, the summary printed; the
//! slices of `--shard` concatenate to the whole sweep, row for row; bad flags exit 2.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::common::root;

fn sweep(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sweep"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("sweep starts")
}

fn out_dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The CSV rows without the wall-time column (the only one that may differ between runs).
fn rows(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("sweep.csv")).expect("sweep.csv written");
    text.lines()
        .map(|l| l.rsplit_once(',').map_or(l, |(a, _)| a).to_string())
        .collect()
}

#[test]
fn a_short_sweep_writes_rows_maps_and_a_summary_and_its_shards_concatenate() {
    let whole = out_dir("whole");
    let o = sweep(&[
        "--count",
        "4",
        "--seed",
        "3",
        "--jobs",
        "2",
        "--out",
        whole.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let all = rows(&whole);
    assert_eq!(all.len(), 5, "header and 4 rows: {all:?}");
    assert!(all[0].starts_with("index,mass_kg,friction,"), "{}", all[0]);
    let header: Vec<&str> = all[0].split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    for r in &all[1..] {
        let f: Vec<&str> = r.split(',').collect();
        assert_eq!(f.len(), header.len(), "{r}");
        assert!(
            ["lift", "push", "pivot", "still"].contains(&f[col("expected")]),
            "{r}"
        );
        assert!(["true", "false"].contains(&f[col("agree")]), "{r}");
        assert_eq!(f[col("fell")], "false", "no fall: {r}");
        assert!(!f[col("status")].starts_with("error"), "{r}");
    }
    for m in ["map_mass_friction.png", "map_mass_com.png"] {
        let bytes = std::fs::read(whole.join(m)).expect("map written");
        assert!(bytes.starts_with(b"\x89PNG"), "{m} is a PNG");
    }
    assert!(
        stdout
            .lines()
            .any(|l| l.starts_with("agreement ") && l.ends_with(" outside the margin band")),
        "{stdout}"
    );
    // Every object file is there to re-run with bt-run.
    assert!(whole.join("objects/obj_00003.yaml").is_file());
    // The two halves, joined, are the whole sweep (same draws, same decisions).
    let a = out_dir("shard1");
    let b = out_dir("shard2");
    for (k, d) in [("1/2", &a), ("2/2", &b)] {
        let o = sweep(&[
            "--count",
            "4",
            "--seed",
            "3",
            "--jobs",
            "2",
            "--shard",
            k,
            "--out",
            d.to_str().unwrap(),
        ]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let joined: Vec<String> = rows(&a).into_iter().chain(rows(&b)).collect();
    assert_eq!(joined, all);
    // An existing CSV is not replaced without --force.
    let o = sweep(&["--count", "1", "--out", whole.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--force"));
}

#[test]
fn bad_flags_exit_2_with_a_message() {
    let d = out_dir("bad");
    for (args, says) in [
        (vec!["--shard", "3/2"], "--shard 3/2"),
        (vec!["--shard", "x"], "--shard"),
        (vec!["--grid", "0x3"], "--grid"),
        (vec!["--max-time", "0"], "--max-time"),
        (vec!["--goal-ahead", "0.5"], "--goal-ahead needs --execute"),
        (
            vec!["--execute", "--goal-ahead", "-1"],
            "--goal-ahead must be a positive",
        ),
    ] {
        let mut a = args.clone();
        a.extend(["--out", d.to_str().unwrap()]);
        let o = sweep(&a);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn a_carried_sweep_takes_each_object_to_its_goal_and_reports_its_error() {
    // Seed 7's first box (27 kg on casters, pushed) carried 0.6 m beyond its start: the CSV's
    // goal_error_m is the ground truth's distance from the goal, within the 0.05 m for
    // a push (0.10 m for a pivot), with the footsteps counted, and the summary says so.
    let d = out_dir("goal");
    let o = sweep(&[
        "--count",
        "1",
        "--seed",
        "7",
        "--execute",
        "--goal-ahead",
        "0.6",
        "--max-time",
        "300",
        "--out",
        d.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{stdout}");
    let all = rows(&d);
    let header: Vec<&str> = all[0].split(',').collect();
    let f: Vec<&str> = all[1].split(',').collect();
    let col = |name: &str| f[header.iter().position(|h| *h == name).expect(name)];
    assert_eq!(col("status"), "success", "{}", all[1]);
    let tol = if col("decided") == "pivot" {
        0.10
    } else {
        0.05
    };
    let err: f64 = col("goal_error_m").parse().expect("a goal error");
    assert!(err <= tol, "{err} m from the goal: {}", all[1]);
    let dx: f64 = col("dx_m").parse().unwrap();
    assert!((dx - 0.6).abs() <= tol, "carried {dx} m: {}", all[1]);
    assert!(col("steps").parse::<usize>().unwrap() > 0, "{}", all[1]);
    assert!(
        stdout.lines().any(|l| l.starts_with("goals: 1/1 ")),
        "{stdout}"
    );
}
