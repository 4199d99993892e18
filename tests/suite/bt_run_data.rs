//! Where `bt-run` finds its data and what it says about it: the data root (the tree's
//! repository, `HAUL_ROOT`, `--root`), `--list-objects` / `--list-strategies`, `--object`
//! names and files (with "did you mean"), `--strategies DIR` (a broken file names its path),
//! and strategy names checked when the tree loads. None of these runs the simulator for long:
//! a load error comes before the world is built.

use crate::common::{bt_run, root};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh scratch folder for one test, outside the repository (the system's temporary
/// folder: CARGO_TARGET_TMPDIR is inside it, where bt-run would find the data).
fn scratch(name: &str) -> PathBuf {
    let p = std::env::temp_dir().join(format!("bt-run-data-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&p);
    std::fs::create_dir_all(&p).expect("scratch dir");
    p
}

/// Runs `bt-run` in `dir` with `envs` set (and `HAUL_ROOT` removed unless given).
fn bt_run_in(dir: &Path, args: &[&str], envs: &[(&str, &Path)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_bt-run"));
    c.args(args).current_dir(dir).env_remove("HAUL_ROOT");
    for (k, v) in envs {
        c.env(k, v);
    }
    c.output().expect("bt-run starts")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn last_json(o: &Output) -> serde_json::Value {
    let out = stdout(o);
    let last = out.lines().last().unwrap_or("");
    serde_json::from_str(last).unwrap_or_else(|e| panic!("`{last}`: {e}; {}", stderr(o)))
}

#[test]
fn list_objects_prints_the_catalog_with_expected_strategies() {
    let o = bt_run(&["--list-objects"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s = stdout(&o);
    let drawer = s
        .lines()
        .find(|l| l.starts_with("drawer "))
        .expect("drawer listed");
    assert!(
        drawer.contains(" push ") && drawer.contains("casters"),
        "{drawer}"
    );
    assert_eq!(s.lines().filter(|l| l.contains(" lift ")).count(), 3, "{s}");
}

#[test]
fn list_strategies_prints_names_priorities_and_probes() {
    let o = bt_run(&["--list-strategies"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s = stdout(&o);
    let push = s.lines().find(|l| l.starts_with("push ")).expect("push");
    assert!(
        push.contains(" 2 ") && push.contains("tilt_slide = slide"),
        "{push}"
    );
    let tumble = s
        .lines()
        .find(|l| l.starts_with("tumble "))
        .expect("tumble");
    assert!(tumble.contains("(chosen by a tree)"), "{tumble}");
}

/// An unknown name gets the closest one and the whole catalog; nothing is simulated.
#[test]
fn an_unknown_object_gets_did_you_mean_and_the_catalog() {
    let o = bt_run(&["trees/carry.yaml", "--object", "drawr"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("no object `drawr` in the catalog"), "{err}");
    assert!(err.contains("did you mean `drawer`?"), "{err}");
    assert!(
        err.contains("bookshelf, cardboard_box, cupboard, drawer"),
        "{err}"
    );
    let o = bt_run(&["trees/carry.yaml", "--object", "no/such/drawer.yaml"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("no object file `no/such/drawer.yaml`"),
        "{err}"
    );
    assert!(err.contains("did you mean `drawer`?"), "{err}");
}

/// `--object drawer.yaml` is `objects/drawer.yaml`; the run's JSON says where the data came
/// from (here: the tree's repository, found from the tree file).
#[test]
fn a_catalog_file_name_finds_the_catalog_file() {
    let o = bt_run(&[
        "trees/examples/hello.yaml",
        "--object",
        "drawer.yaml",
        "--json",
    ]);
    let j = last_json(&o);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(j["status"], "success");
    assert_eq!(j["data_root_from"], "the tree file's repository");
    assert!(
        stderr(&o).contains("bt-run: data from "),
        "says which root: {}",
        stderr(&o)
    );
}

/// Started from another folder, `bt-run` finds its data above the tree file; a tree outside
/// any repository takes `HAUL_ROOT` or `--root`; a bad root is an error.
#[test]
fn bt_run_works_from_any_directory() {
    let elsewhere = scratch("elsewhere");
    let tree = root().join("trees/examples/hello.yaml");
    let tree = tree.to_str().expect("utf8");
    let o = bt_run_in(&elsewhere, &[tree, "--object", "drawer", "--json"], &[]);
    let j = last_json(&o);
    assert_eq!(j["status"], "success", "{}", stderr(&o));
    assert_eq!(j["data_root_from"], "the tree file's repository");
    let carry = root().join("trees/carry.yaml");
    let o = bt_run_in(&elsewhere, &[carry.to_str().expect("utf8"), "--check"], &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));

    // A copy of the tree outside the repository: HAUL_ROOT, then --root.
    std::fs::copy(
        root().join("trees/examples/hello.yaml"),
        elsewhere.join("mine.yaml"),
    )
    .expect("copy");
    std::fs::copy(
        root().join("trees/examples/dry_strategies.yaml"),
        elsewhere.join("dry_strategies.yaml"),
    )
    .expect("copy");
    let o = bt_run_in(&elsewhere, &["mine.yaml", "--object", "drawer"], &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("pass --root DIR"), "{}", stderr(&o));
    // A tree of built-in nodes needs no data to be drawn, checked or run.
    for extra in ["--dot", "--check"] {
        let o = bt_run_in(&elsewhere, &["mine.yaml", extra], &[]);
        assert_eq!(o.status.code(), Some(0), "{extra}: {}", stderr(&o));
    }
    let o = bt_run_in(&elsewhere, &["mine.yaml"], &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let args = ["mine.yaml", "--object", "drawer", "--json"];
    let o = bt_run_in(&elsewhere, &args, &[("HAUL_ROOT", &root())]);
    assert_eq!(
        last_json(&o)["data_root_from"],
        "HAUL_ROOT",
        "{}",
        stderr(&o)
    );
    let r = root();
    let with_root = [
        "mine.yaml",
        "--object",
        "drawer",
        "--json",
        "--root",
        r.to_str().expect("utf8"),
    ];
    let o = bt_run_in(&elsewhere, &with_root, &[("HAUL_ROOT", &elsewhere)]);
    assert_eq!(last_json(&o)["data_root_from"], "--root", "{}", stderr(&o));
    let o = bt_run_in(&elsewhere, &["mine.yaml", "--check", "--root", "/"], &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--root `/` is not a haul data root: it needs robots/ and objects/"),
        "{}",
        stderr(&o)
    );
}

/// A misspelt strategy in a tree is a located load error with a suggestion, exit 2, before
/// any simulated second (it used to surface after 15.8 s of probing).
#[test]
fn a_misspelt_strategy_is_a_located_load_error() {
    let dir = scratch("typo");
    let tree = dir.join("typo.yaml");
    std::fs::write(
        &tree,
        "main_tree: T\ntrees:\n  T:\n    sequence:\n      - select_grasp_point: {strategy: push_farr, grasp: \"{grasp}\"}\n      - reach: {grasp: \"{grasp}\"}\n",
    )
    .expect("write");
    let t = tree.to_str().expect("utf8");
    let r = root();
    let args = [t, "--object", "drawer", "--root", r.to_str().expect("utf8")];
    let start = std::time::Instant::now();
    let o = bt_run_in(&dir, &args, &[]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let want = format!(
        "{t}:5:40: error: port `strategy` of `select_grasp_point`: `push_farr` is not one of lift|pivot|push|tilt7|tumble (did you mean `push`?)"
    );
    assert!(err.contains(&want), "{err}");
    assert!(
        err.contains("1 error found"),
        "one error, no cascade: {err}"
    );
    assert!(
        start.elapsed().as_secs() < 20,
        "no simulation before the error"
    );
    // A strategy set on the blackboard and read by a strategy port is checked too.
    std::fs::write(
        &tree,
        "main_tree: T\nblackboard: {strategy: tumbel}\ntrees:\n  T:\n    execute_strategy: {strategy: \"{strategy}\", grasp: g, failure: \"{f}\"}\n",
    )
    .expect("write");
    let o = bt_run_in(
        &dir,
        &[t, "--check", "--root", r.to_str().expect("utf8")],
        &[],
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!(
            "{t}:2:24: error: `tumbel` is written to `strategy`"
        )),
        "{err}"
    );
    assert!(err.contains("did you mean `tumble`?"), "{err}");
}

/// `--strategies DIR` replaces trees/strategies/; a broken file names its path, line and
/// column; a priority used twice names both files; all problems at once.
#[test]
fn strategies_from_another_folder_and_broken_files_name_their_path() {
    let dir = scratch("strategies");
    let src = root().join("trees/strategies");
    for f in ["lift.yaml", "push.yaml", "pivot.yaml"] {
        std::fs::copy(src.join(f), dir.join(f)).expect("copy");
    }
    let d = dir.to_str().expect("utf8");
    let o = bt_run(&["--list-strategies", "--strategies", d]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s = stdout(&o);
    assert!(s.contains("pivot") && !s.contains("tumble"), "{s}");
    // A tree naming a strategy this folder lacks no longer loads.
    let o = bt_run(&["trees/tumble.yaml", "--check", "--strategies", d]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("`tumble` is written to `strategy`"),
        "{}",
        stderr(&o)
    );

    std::fs::write(dir.join("broken.yaml"), "name: broken\npriority: [1\n").expect("write");
    let mut dup = std::fs::read_to_string(src.join("tumble.yaml")).expect("read");
    dup = dup.replace("priority: 4", "priority: 2");
    std::fs::write(dir.join("tumble.yaml"), dup).expect("write");
    let o = bt_run(&["trees/carry.yaml", "--check", "--strategies", d]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let broken = dir.join("broken.yaml");
    assert!(err.contains(&format!("{}:", broken.display())), "{err}");
    assert!(
        err.contains(&format!(
            "{}: priority 2 of `tumble` is already used by `push` ({})",
            dir.join("tumble.yaml").display(),
            dir.join("push.yaml").display()
        )),
        "{err}"
    );
    let o = bt_run(&["trees/carry.yaml", "--check", "--strategies", "no/such/dir"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--strategies `no/such/dir` is not a folder"),
        "{}",
        stderr(&o)
    );
}

/// A broken object file: every value error at once, each `file:line:column`, exit 2, and a
/// comment that mentions the field is not blamed.
#[test]
fn object_file_errors_are_located_and_reported_at_once() {
    let dir = scratch("object");
    let text = std::fs::read_to_string(root().join("objects/drawer.yaml"))
        .expect("drawer")
        .replace("name: drawer", "# mass_kg: in kilograms\nname: drawer")
        .replace("mass_kg: 26.4", "mass_kg: -26.4")
        .replace(
            "right: [-0.240, -0.1950, 0.72]",
            "right: [-0.240, -0.30, 0.72]",
        );
    let bad = dir.join("bad_drawer.yaml");
    std::fs::write(&bad, &text).expect("write");
    let line_of = |needle: &str| text.lines().position(|l| l.contains(needle)).expect("line") + 1;
    let o = bt_run(&[
        "trees/examples/hello.yaml",
        "--object",
        bad.to_str().expect("utf8"),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let b = bad.display();
    let mass = line_of("mass_kg: -26.4");
    let grasp = line_of("-0.30, 0.72");
    assert!(
        err.contains(&format!(
            "{b}:{mass}:12: mass_kg must be positive, got -26.4"
        )),
        "{err}"
    );
    assert!(
        err.contains(&format!("{b}:{grasp}:")) && err.contains("grasp point `high`: right"),
        "{err}"
    );
}
