//! Paper Fig. 16 (13)-(16): robustness of strategy execution.
//!
//! (13)-(14) A scripted push on the object during execution (the object file's
//! `physical.disturbances`, which only the simulator reads) is detected as a motion error, and
//! `trees/carry.yaml` retries: it releases, re-grasps where it now believes the object is, and
//! resumes at the next cycle, which completes the push. (15)-(16) 8 kg put on the cupboard
//! mid-pivot: the target-force estimator of eq. (29) raises the hands' target force by the
//! statics' ratio and the pivot completes. A lighter case, 0.8 kg on the lifted garbage box,
//! checks the same on a lift.

use std::path::{Path, PathBuf};
use std::process::Command;

use haul::sim_world::SimHook;
use haul::world::WorldHook;
use haul_engine::{Loader, Registry, Status};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A catalog object's file with `disturbances` appended to its `physical:` block (the last
/// block of every catalog file), written to a fresh temp file.
fn disturbed(object: &str, tag: &str, disturbances: &str) -> PathBuf {
    let text = std::fs::read_to_string(root().join("objects").join(format!("{object}.yaml")))
        .expect("catalog object");
    assert!(text.trim_end().ends_with("casters: false") || text.contains("casters: true"));
    let dir = std::env::temp_dir().join(format!("haul-fig16-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{object}-{tag}.yaml"));
    std::fs::write(
        &path,
        format!("{}\n  disturbances:\n{disturbances}", text.trim_end()),
    )
    .unwrap();
    path
}

#[test]
fn a_scripted_push_is_detected_as_a_motion_error_and_the_tree_retries() {
    // The paper carton (1.0 m beyond the probing stance, so the mission walks there first) is
    // pushed from 23.45 s on (its probes end at 21.45 s, and push.yaml's preload of the target
    // force takes 2 s) in 4 s cycles; a person holds it back with 85 N for 1 s from
    // t = 28.5 s, 1 s into the second cycle, against the push's ~25 N (friction
    // 0.2 x 122.6 N).
    let (hold_from_s, hold_s) = (28.5, 1.0);
    let object = disturbed(
        "paper_carton",
        "push",
        &format!(
            "    - push: {{ start_s: {hold_from_s}, duration_s: {hold_s}, force_n: [-85.0, 0.0, 0.0], point_m: [0.215, 0.0, 0.5] }}\n"
        ),
    );
    let trace = object.with_extension("jsonl");
    let _ = std::fs::remove_file(&trace);
    let o = Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .arg("trees/carry.yaml")
        .arg("--object")
        .arg(&object)
        .arg("--json")
        .arg("--trace")
        .arg(&trace)
        .current_dir(root())
        .output()
        .expect("bt-run starts");
    let out = String::from_utf8_lossy(&o.stdout);
    let summary: serde_json::Value =
        serde_json::from_str(out.lines().last().unwrap_or("")).expect("JSON summary");
    assert_eq!(summary["strategy"], "push", "{summary}");
    assert_eq!(summary["fell"], false, "{summary}");
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&trace)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    // The motion error: execute_strategy writes `motion_error` to its failure port.
    let error_t = lines
        .iter()
        .find(|l| l["event"] == "write" && l["value"] == "motion_error")
        .and_then(|l| l["t"].as_f64())
        .expect("a motion error");
    // Detected while the person pushes, reported after the hands have held still for
    // execute_strategy's settle time (0.5 s) so the belief is taken at rest.
    assert!(
        error_t > hold_from_s && error_t <= hold_from_s + hold_s + 0.5 + 0.01,
        "motion error reported at {error_t} s"
    );
    // The retry: the re-grasp branch reaches again after the error.
    let regrasp = lines.iter().any(|l| {
        l["event"] == "status"
            && l["node"]
                .as_str()
                .is_some_and(|n| n.ends_with("regrasp_after_motion_error/reach"))
            && l["to"] == "running"
            && l["t"].as_f64().is_some_and(|t| t > error_t)
    });
    assert!(regrasp, "no re-grasp after the motion error at {error_t} s");
    // The re-grasp caught, and the push resumed at its second cycle and completed.
    let notes = summary["notes"].to_string();
    assert!(
        notes.contains("push with grasp `low`, cycle(s) 2-3"),
        "no resumption at cycle 2: {notes}"
    );
    assert_eq!(summary["status"], "success", "{summary}");
    // Three 0.07 m cycles planned; the person held the object back during the second, and the
    // resumed cycles were planned from where it then was, so at least the 0.15 m.
    let dx = summary["object_displacement_m"][0].as_f64().unwrap();
    assert!(dx >= 0.15, "pushed {dx} m in all");
    println!("motion error reported at {error_t:.2} s; pushed {dx:.3} m in all");
}

/// What [`run_recording`] returns: the final status, the recorded samples' target force along
/// the estimator's direction summed over both hands as (time s, N), and the object's
/// displacement, m (ground truth).
type Recording = (Status, Vec<(f64, f64)>, [f64; 3]);

/// Runs `tree` against `object` through the library (to read the controller's record), until
/// the root finishes or `max_s`.
fn run_recording(tree: &Path, object: &Path, max_s: f64) -> Recording {
    let hook = SimHook::new(root());
    let mut registry = Registry::new();
    hook.register(&mut registry).unwrap();
    let mut tree = Loader::new(&registry).load_file(tree).unwrap();
    let mut world = hook.make_world(Some(object.to_str().unwrap()), 0).unwrap();
    let dt = hook.tick_period_s();
    let mut status = Status::Running;
    let mut k = 0u64;
    while status == Status::Running && (k as f64) * dt < max_s {
        status = tree.tick(k as f64 * dt, world.context());
        world.advance(dt).unwrap();
        assert!(!world.fell(), "the robot fell at {} s", k as f64 * dt);
        k += 1;
    }
    let samples = world
        .context()
        .record
        .samples
        .iter()
        .map(|s| {
            let f = |i: usize| s.target_force_n[i][0].hypot(s.target_force_n[i][2]);
            (s.time_s, f(0) + f(1))
        })
        .collect();
    let report = world.report();
    let d = &report["object_displacement_m"];
    let dx = |i: usize| d[i].as_f64().unwrap_or(f64::NAN);
    (status, samples, [dx(0), dx(1), dx(2)])
}

fn mean_between(samples: &[(f64, f64)], a: f64, b: f64) -> f64 {
    let v: Vec<f64> = samples
        .iter()
        .filter(|(t, _)| *t >= a && *t < b)
        .map(|(_, f)| *f)
        .collect();
    assert!(!v.is_empty(), "no samples in [{a}, {b})");
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn a_weight_added_mid_carry_raises_the_target_force() {
    // trees/carry.yaml walks to the 1.0 kg garbage box and lifts it from 11.95 s: raise 2 s,
    // carry 3 s (from 13.95 s), hold, put down. 0.8 kg appear at 14.9 s on its centre line,
    // halfway up. The hands
    // then carry 0.8 x 9.81 = 7.85 N more. (At once, as the sim adds it: 1.5 kg sagged the hands,
    // still under impedance against the old target, by more than the motion-error detector's
    // 3 cm before the estimator caught up, measured.) The estimator of eq. (29) follows the measured force
    // along its direction (up, the load) with a time constant of about 1 s
    // (control::force_estimator), so 1.5 s later the target has risen by 1 - e^-1.5 = 78% of
    // that; at least half is asserted, for the carry's own accelerations.
    let object = disturbed(
        "garbage_box",
        "mass",
        "    - add_mass: { at_s: 14.9, mass_kg: 0.8, point_m: [0.0, 0.0, 0.375] }\n",
    );
    let (status, samples, _) = run_recording(&root().join("trees/carry.yaml"), &object, 40.0);
    assert_eq!(
        status,
        Status::Success,
        "the carry completes with 0.8 kg added"
    );
    let before = mean_between(&samples, 14.4, 14.9);
    let after = mean_between(&samples, 16.4, 16.9);
    println!("target force (both hands): {before:.1} N before the weight, {after:.1} N after");
    assert!(
        after - before >= 0.5 * 7.85,
        "target force rose by {:.1} N",
        after - before
    );
}

#[test]
fn eight_kg_added_to_the_cupboard_mid_pivot_raises_the_target_force_and_the_pivot_completes() {
    // trees/carry.yaml walks to the 20.2 kg cupboard and pivots it in 1.82 s cycles from
    // `start` (cycle k from start + 1.82 (k - 1) s, seven cycles at arm's reach); 8 kg appear
    // 1.79 s in, as the first cycle sets it down, on its centre line 0.9 m up: next to its own
    // CoM (0.908 m), so the CoM stays put and statics scale every hand force by the total
    // mass, 28.2 / 20.2 = 1.40. The same run without the weight is the control: the pivot's
    // own phases and slips move its target force from cycle to cycle, so the ratio is taken
    // over the same three cycles (4-6) of both runs, which start 3.7 s (more than three
    // estimator time constants) after the weight. Asserted within 0.1 of the statics (measured
    // in the README).
    let (start, period) = (27.17, 1.82);
    let cycle = |k: usize| start + period * (k - 1) as f64;
    let weight_at = start + 1.79;
    let object = disturbed(
        "cupboard",
        "mass8",
        &format!(
            "    - add_mass: {{ at_s: {weight_at}, mass_kg: 8.0, point_m: [0.0, 0.0, 0.9] }}\n"
        ),
    );
    let tree = root().join("trees/carry.yaml");
    let (_, plain, _) = run_recording(&tree, &root().join("objects/cupboard.yaml"), 120.0);
    let (status, loaded, d) = run_recording(&tree, &object, 120.0);
    assert_eq!(
        status,
        Status::Success,
        "the pivot completes with 8 kg added"
    );
    assert!(d[0] >= 0.10, "pivoted {:.3} m", d[0]);
    let before = mean_between(&loaded, start + 0.09, weight_at);
    let ratio =
        mean_between(&loaded, cycle(4), cycle(7)) / mean_between(&plain, cycle(4), cycle(7));
    let per_cycle = |s: &[(f64, f64)]| -> String {
        (2..=6)
            .map(|k| {
                let t0 = cycle(k);
                format!("{:.1}", mean_between(s, t0, t0 + period))
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "target force (both hands): {before:.1} N in cycle 1, then {ratio:.2} times the unloaded run's over cycles 4-6; pivoted {:.3} m; per cycle 2-6, unloaded: {} N, loaded: {} N",
        d[0],
        per_cycle(&plain),
        per_cycle(&loaded)
    );
    assert!(
        (ratio - 28.2 / 20.2).abs() <= 0.1,
        "target force ratio {ratio:.2}, statics 1.40"
    );
}
