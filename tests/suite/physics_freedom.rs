//! Issue 4, result 5: the decision follows the physics, which only the simulator knows.
//!
//! Each case writes a temporary object file whose `kinematic:` block is byte-identical to a
//! catalog object's (so the robot's object model, built from that block alone, is the same)
//! and whose `physical:` block differs; `bt-run trees/decide.yaml` must then decide what the
//! new statics say. The catalog objects' own decisions are asserted in tests/suite/decisions.rs.
//!
//! Statics (paper eqs. 13, 14, 21, as in objects/generate_catalog.py; totals over both hands):
//! lifted iff m g < 2 f_z,th = 40 N; otherwise, pushed at the probe's grasp height h, the object
//! tilts about its far bottom edge at f = c m g / h and slides at f = mu m g, where c is the
//! CoM's horizontal distance behind that edge (half the depth minus the CoM's forward offset).
//! The probes grasp where lifting would (trees/lib/probe.yaml): the candidate nearest the
//! shape's centre, the lowest one for every object used here.

use crate::common;
use std::path::{Path, PathBuf};

use crate::common::root;
use haul::sim_robot::SimRobot;
use haul_sim::{ObjectSource, World, WorldConfig};
use serde_json::Value;

fn catalog_text(object: &str) -> String {
    let p = root().join("objects").join(format!("{object}.yaml"));
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The `kinematic:` block of an object file: from its line to the `physical:` line.
fn kinematic_block(text: &str) -> &str {
    let a = text.find("\nkinematic:\n").expect("a kinematic block") + 1;
    let b = text.find("\nphysical:\n").expect("a physical block") + 1;
    &text[a..b]
}

/// The catalog file of `object` with its `physical:` block replaced by `physical` (the lines
/// after `physical:`) and its `expected_strategy` line by `expected` (the sim does not read it;
/// it is kept true). Everything else, the kinematic block included, is copied byte for byte.
fn variant_text(object: &str, expected: &str, physical: &str) -> String {
    let text = catalog_text(object);
    let b = text.find("\nphysical:\n").expect("a physical block") + 1;
    let head: String = text[..b]
        .lines()
        .map(|l| {
            if l.starts_with("expected_strategy:") {
                format!("expected_strategy: {expected}   # physics-freedom variant, see tests/suite/physics_freedom.rs")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    format!("{head}\nphysical:\n{physical}")
}

/// Writes the variant to a file unique to this process and case.
fn write_variant(case: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("haul-physics-freedom-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(format!("{case}.yaml"));
    std::fs::write(&p, text).expect("write variant");
    p
}

/// What the robot is told about the object in `source`: `SimRobot::object_model` (the
/// kinematic part only), as the world behind `bt-run --object` builds it.
fn robot_view(source: ObjectSource) -> String {
    let mut config = WorldConfig::for_workspace(&root());
    config.object = Some(source);
    let robot = SimRobot::new(World::new(config).expect("world builds"));
    let model = robot
        .object_model()
        .expect("an object")
        .expect("a valid object model");
    format!("{model:?}")
}

fn decide(path: &Path) -> Value {
    common::bt_run_summary(&[
        "trees/decide.yaml".as_ref(),
        "--object".as_ref(),
        path.as_os_str(),
        "--json".as_ref(),
    ])
}

/// Runs one case: the kinematic block and the robot's object model are those of `object`, the
/// decision is `expected` (and differs from the catalog's `was`).
fn check(case: &str, object: &str, was: &str, expected: &str, physical: &str) {
    assert_ne!(was, expected, "a case must change the decision");
    let original = catalog_text(object);
    assert!(
        original.contains(&format!("expected_strategy: {was}")),
        "{object} is decided {was} in the catalog"
    );
    let text = variant_text(object, expected, physical);
    assert_eq!(
        kinematic_block(&text),
        kinematic_block(&original),
        "{case}: the kinematic block must be byte-identical"
    );
    assert_ne!(text, original, "{case}: the physics must differ");
    let path = write_variant(case, &text);
    // The leaves see the same object in both worlds.
    assert_eq!(
        robot_view(ObjectSource::File(path.clone())),
        robot_view(ObjectSource::Catalog(object.to_string())),
        "{case}: the robot's object model differs"
    );
    let s = decide(&path);
    let _ = std::fs::remove_file(&path);
    let verdicts: Vec<String> = s["spo"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|v| {
                    format!(
                        "{}:{}",
                        v["probe"].as_str().unwrap_or("?"),
                        v["verdict"].as_str().unwrap_or("?")
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    println!(
        "{case}: {object} {was} -> {} ({}) verdicts {verdicts:?}",
        s["strategy"], s["status"]
    );
    assert_eq!(s["fell"], false, "{case}: {s}");
    assert_eq!(s["strategy"], expected, "{case}: {s}");
    assert_eq!(s["status"], "success", "{case}: {s}");
}

#[test]
fn paper_carton_on_a_rough_floor_is_pivoted() {
    // 12.5 kg, m g = 122.6 N > 40 N: not lifted. Grasp low, h = 0.66 m, c = 0.215 m:
    // c/h = 0.326 < mu = 0.6, so it tilts at 0.326 * 122.6 = 39.9 N before sliding at
    // 0.6 * 122.6 = 73.6 N (which is beyond the 2 x 30 N push cap anyway). Catalog mu = 0.2
    // slides first (24.5 N).
    check(
        "paper_carton_mu_0_6",
        "paper_carton",
        "push",
        "pivot",
        "  mass_kg: 12.5\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.6\n  casters: false\n",
    );
}

#[test]
fn a_heavier_garbage_box_is_not_lifted_but_pivoted() {
    // 5 kg: m g = 49.1 N > 2 f_z,th = 40 N, so the leaving-floor probe says still (eq. 21).
    // Grasp low, h = 0.65 m, c = 0.125 m: c/h = 0.192 < mu = 0.4, so it tilts at
    // 0.192 * 49.1 = 9.4 N before sliding at 0.4 * 49.1 = 19.6 N. Catalog 1 kg is lifted.
    check(
        "garbage_box_5kg",
        "garbage_box",
        "lift",
        "pivot",
        "  mass_kg: 5.0\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.4\n  casters: false\n",
    );
}

#[test]
fn a_storage_bin_loaded_at_the_far_side_is_pivoted() {
    // 10 kg, m g = 98.1 N: not lifted. The CoM 0.15 m forward of the centroid (towards the far
    // edge the object tilts about): c = 0.25 - 0.15 = 0.10 m. Grasp h = 0.66 m: c/h = 0.152 <
    // mu = 0.25, so it tilts at 0.152 * 98.1 = 14.9 N before sliding at 24.5 N. Catalog CoM
    // at the centroid: c/h = 0.379 > 0.25, slides first.
    check(
        "storage_bin_com_forward",
        "storage_bin",
        "push",
        "pivot",
        "  mass_kg: 10.0\n  com_offset_m: [0.15, 0, 0]\n  floor_friction: 0.25\n  casters: false\n",
    );
}

#[test]
fn a_pc_case_on_a_smooth_floor_is_pushed() {
    // 9 kg, m g = 88.3 N: not lifted. Grasp h = 0.68 m, c = 0.225 m: c/h = 0.331 > mu = 0.1,
    // so it slides at 0.1 * 88.3 = 8.8 N before tilting at 0.331 * 88.3 = 29.2 N. Catalog
    // mu = 0.8 (carpet) tilts first.
    check(
        "pc_case_mu_0_1",
        "pc_case",
        "pivot",
        "push",
        "  mass_kg: 9.0\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.1\n  casters: false\n",
    );
}

#[test]
fn an_empty_storage_bin_is_lifted() {
    // 2 kg: m g = 19.6 N < 2 f_z,th = 40 N (eq. 21), so the reaction saturates at 9.8 N per
    // hand, below the 20 N cap: lifted. Catalog 10 kg (98.1 N) is not.
    check(
        "storage_bin_2kg",
        "storage_bin",
        "push",
        "lift",
        "  mass_kg: 2.0\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.25\n  casters: false\n",
    );
}
