//! BehaviorTree.CPP XML and state machines against the robot's registry: every tree in
//! `trees/` that has a main tree loads, converts to XML and loads back to the same structure
//! (`Tree::structure`), and the `--to-xml` / `--check` flags of `bt-run` behave (no file is
//! overwritten without --force; bad input exits 2). No simulation is run.

use std::path::{Path, PathBuf};

use crate::common::{bt_run, root};
use haul::sim_world::SimHook;
use haul::world::WorldHook;
use haul_engine::{Loader, Registry};

fn yaml_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("dir") {
        let p = e.expect("entry").path();
        if p.is_dir() {
            yaml_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "yaml") {
            out.push(p);
        }
    }
}

#[test]
fn every_tree_round_trips_through_bt_cpp_xml_with_the_robot_leaves() {
    let hook = SimHook::new(root());
    let mut registry = Registry::new();
    hook.register(&mut registry).expect("robot leaves register");
    let loader = Loader::new(&registry);
    let mut files = Vec::new();
    yaml_files(&root().join("trees"), &mut files);
    files.sort();
    let mut done = Vec::new();
    for p in &files {
        let Ok(a) = loader.load_file(p) else {
            // Strategy and probe libraries have no main tree of their own.
            continue;
        };
        let xml = loader.file_to_xml(p).expect("converts");
        let b = loader
            .load_str(&xml, "roundtrip.xml")
            .unwrap_or_else(|e| panic!("{}: XML does not load back:\n{e}", p.display()));
        assert_eq!(a.structure(), b.structure(), "{}", p.display());
        done.push(p.strip_prefix(root()).unwrap().display().to_string());
    }
    for must in [
        "trees/carry.yaml",
        "trees/decide.yaml",
        "trees/examples/carry_fsm.yaml",
    ] {
        assert!(
            done.iter().any(|d| d == must),
            "{must} not round-tripped: {done:?}"
        );
    }
}

#[test]
fn to_xml_writes_a_file_once_and_check_validates_without_running() {
    let dir = std::env::temp_dir().join(format!("haul-xml-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("carry_fsm.xml");
    let _ = std::fs::remove_file(&out);
    let o = out.to_str().unwrap();
    let first = bt_run(&["trees/examples/carry_fsm.yaml", "--to-xml", o]);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("<StateMachine name=\"carry\" initial=\"grasp_for_probe\">"));
    assert!(text.contains("<Action ID=\"ExecuteStrategy\">"));
    let again = bt_run(&["trees/examples/carry_fsm.yaml", "--to-xml", o]);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    let forced = bt_run(&["trees/examples/carry_fsm.yaml", "--to-xml", o, "--force"]);
    assert!(forced.status.success());
    let check = bt_run(&[o, "--check"]);
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    assert!(String::from_utf8_lossy(&check.stdout).contains("ok"));
    let bad = bt_run(&["engine/tests/corpus/bad/320_xml_format_3.xml", "--check"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("320_xml_format_3.xml:1:7"));
    std::fs::remove_dir_all(&dir).unwrap();
}
