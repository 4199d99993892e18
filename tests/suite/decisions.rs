//! Issue 4, result 1 (the decision) and result 6 (SPO latency): `bt-run trees/decide.yaml`
//! probes each of the ten catalog objects and decides as the paper does (2 lift, 4 push, 4
//! pivot). Each decision is snapshotted as a compact trace (probes in order, verdicts, the key
//! values, the strategy, the latency measured by the simulator from ground truth), reviewed
//! against the object's statics comment in `objects/NAME.yaml`.
//!
//! Each object runs once per test binary (a `OnceLock` cache), shared by its own test and the
//! latency test; cargo runs the tests on parallel threads.

use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;
use std::time::Instant;

use haul::sim_world::{
    LIFT_EVENT_FLOOR_FRACTION, LIFT_EVENT_WINDOW_S, ObjectSample, PhysicalEvent, SLIDE_EVENT_M,
    TILT_EVENT_RAD, TILT_ONSET_RATE_RAD_S, TILT_ONSET_WINDOW_S, TILT_REST_RATE_RAD_S, TILT_REST_S,
    spo_latencies,
};
use haul_behaviors::leaves::VerdictRecord;
use nalgebra::Vector3;
use serde_json::Value;

/// The sim's gravity, m/s² (objects/generate_catalog.py uses the same).
const G_M_S2: f64 = 9.81;

/// Issue 4, result 6: a verdict at most 0.2 s of sim time after the physical event.
const MAX_LATENCY_S: f64 = 0.2;

/// The ten objects and the paper's decision for each (Sec. IV: 2 lift, 4 slide, 4 tilt).
const OBJECTS: [(&str, &str); 10] = [
    ("garbage_box", "lift"),
    ("small_cardboard_box", "lift"),
    ("drawer", "push"),
    ("tool_cart", "push"),
    ("paper_carton", "push"),
    ("storage_bin", "push"),
    ("bookshelf", "pivot"),
    ("cupboard", "pivot"),
    ("speaker_cabinet", "pivot"),
    ("pc_case", "pivot"),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// One decide-only run: the JSON summary and the wall time, s.
struct Run {
    summary: Value,
    wall_s: f64,
}

fn run_decide(object: &str) -> Run {
    let wall = Instant::now();
    let o = Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .args(["trees/decide.yaml", "--object", object, "--json"])
        .current_dir(root())
        .output()
        .expect("bt-run starts");
    let wall_s = wall.elapsed().as_secs_f64();
    let out = String::from_utf8_lossy(&o.stdout);
    let last = out.lines().last().unwrap_or("");
    let summary: Value = serde_json::from_str(last).unwrap_or_else(|e| {
        panic!(
            "{object}: summary `{last}` is not JSON ({e}); stderr: {}",
            String::from_utf8_lossy(&o.stderr)
        )
    });
    Run { summary, wall_s }
}

/// The run of `object`, done once per test binary.
fn decided(object: &str) -> &'static Run {
    static RUNS: [OnceLock<Run>; 10] = [const { OnceLock::new() }; 10];
    let i = OBJECTS
        .iter()
        .position(|(n, _)| *n == object)
        .unwrap_or_else(|| panic!("{object} is not one of the ten"));
    RUNS[i].get_or_init(|| run_decide(object))
}

/// The object's mass from its catalog file (ground truth, read by the test only).
fn mass_kg(object: &str) -> f64 {
    let path = root().join("objects").join(format!("{object}.yaml"));
    let text = std::fs::read_to_string(&path).expect("catalog file");
    let y: serde_yaml::Value = serde_yaml::from_str(&text).expect("catalog YAML");
    y["physical"]["mass_kg"].as_f64().expect("physical.mass_kg")
}

fn expected_in_catalog(object: &str) -> String {
    let path = root().join("objects").join(format!("{object}.yaml"));
    let text = std::fs::read_to_string(&path).expect("catalog file");
    let y: serde_yaml::Value = serde_yaml::from_str(&text).expect("catalog YAML");
    y["expected_strategy"]
        .as_str()
        .expect("expected_strategy")
        .to_string()
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("`{key}` is not a number in {v}"))
}

/// `x` with `d` decimals, without a `-0.000`.
fn fmt(x: f64, d: usize) -> String {
    let s = format!("{x:.d$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// The trace lines of one verdict: what it said, the probe's key values, the latency.
fn probe_lines(spo: &Value) -> Vec<String> {
    let values = &spo["values"];
    let head = format!(
        "{}: {} at {} s (probe from {} s)",
        spo["probe"].as_str().unwrap_or("?"),
        spo["verdict"].as_str().unwrap_or("?"),
        fmt(num(spo, "time_s"), 2),
        fmt(num(spo, "start_s"), 2),
    );
    let mut lines = vec![head];
    match spo["probe"].as_str() {
        Some("leaving_floor") => lines.push(format!(
            "  f_z,th {} N per hand; measured at the verdict {} / {} N (command {} / {} N)",
            fmt(num(values, "f_z_th_n"), 1),
            fmt(num(values, "saturation_left_n"), 1),
            fmt(num(values, "saturation_right_n"), 1),
            fmt(num(values, "command_left_n"), 1),
            fmt(num(values, "command_right_n"), 1),
        )),
        Some("tilt_slide") => lines.push(format!(
            "  h {} m; x_h {} mm (th {} mm); theta_h {} mrad (th {} mrad); by {}",
            fmt(num(values, "grasp_height_m"), 3),
            fmt(1e3 * num(values, "x_h_m"), 1),
            fmt(1e3 * num(values, "x_h_th_m"), 1),
            fmt(1e3 * num(values, "theta_h_rad"), 1),
            fmt(1e3 * num(values, "theta_h_th_rad"), 1),
            if num(values, "by_rate") > 0.5 {
                "rate"
            } else {
                "displacement"
            },
        )),
        _ => {}
    }
    match (spo["event"].as_str(), spo["event_s"].as_f64()) {
        (None, _) => lines.push("  no physical event (still)".into()),
        (Some(e), Some(t)) => lines.push(format!(
            "  physical event {e} at {} s: latency {} s",
            fmt(t, 2),
            fmt(num(spo, "latency_s"), 2)
        )),
        (Some(e), None) => lines.push(format!("  physical event {e} NOT SEEN")),
    }
    lines
}

/// The compact decision trace of a run.
fn decision_trace(object: &str, s: &Value) -> String {
    let mut out = vec![format!("object: {object}")];
    for spo in s["spo"].as_array().expect("spo array") {
        out.extend(probe_lines(spo));
    }
    out.push(format!(
        "strategy: {}",
        s["strategy"].as_str().unwrap_or("null")
    ));
    out.push(format!(
        "status: {}, fell: {}",
        s["status"].as_str().unwrap_or("?"),
        s["fell"]
    ));
    out.join("\n") + "\n"
}

/// Checks one object's decision and snapshots its trace.
fn check_decision(object: &str) {
    let expected = OBJECTS
        .iter()
        .find(|(n, _)| *n == object)
        .map(|(_, e)| *e)
        .expect("listed");
    assert_eq!(
        expected_in_catalog(object),
        expected,
        "{object}: the catalog's expected_strategy differs from the paper's"
    );
    let run = decided(object);
    let s = &run.summary;
    let trace = decision_trace(object, s);
    println!(
        "{trace}sim {:.2} s, wall {:.2} s",
        num(s, "sim_time_s"),
        run.wall_s
    );
    assert_eq!(s["fell"], false, "{object}: the robot fell\n{trace}");
    assert_eq!(s["status"], "success", "{object}: {}\n{trace}", s["reason"]);
    assert_eq!(s["strategy"], expected, "{object}\n{trace}");
    // Priority lift > push > pivot (Sec. III-D 1): the leaving-floor probe first; the tilt/slide
    // probe only if the object stayed.
    let verdicts: Vec<&str> = s["spo"]
        .as_array()
        .expect("spo")
        .iter()
        .map(|v| v["verdict"].as_str().unwrap_or("?"))
        .collect();
    let want: &[&str] = match expected {
        "lift" => &["lifted"],
        "push" => &["still", "slide"],
        _ => &["still", "tilt"],
    };
    assert_eq!(verdicts, want, "{object}\n{trace}");
    for v in s["spo"].as_array().expect("spo") {
        if v["verdict"] == "still" {
            continue;
        }
        // The physics agrees with the verdict, and the verdict did not come before it (a
        // verdict ahead of the physical event would be a guess).
        let latency = v["latency_s"]
            .as_f64()
            .unwrap_or_else(|| panic!("{object}: no physical event for {v}\n{trace}"));
        // Every event is timed from its onset (the tilt's since the probe decides over 0.2 s at
        // about 1 mrad, `haul::physical_event::TILT_REST_RATE_RAD_S`), so no verdict comes first.
        assert!(latency >= 0.0, "{object}: verdict before the event: {v}");
    }
    if expected == "lift" {
        // Saturation (Sec. III-C): the hands carry the weight when the floor lets go. The
        // event is the floor reaction under 0.1 % of m g, and between it and the verdict the
        // object rises a few tenths of a millimetre at a few mm/s (measured), so m a_z is
        // negligible: the two hands' forces sum to m g within the 0.1 % the floor still held,
        // plus 1 % for the lift probe's ramp continuing into the detection (6 N/s per hand
        // for < 0.1 s is at most 1.2 N of command, of which the measured follows only what
        // the object's acceleration takes).
        let lf = &s["spo"][0]["values"];
        let total = num(lf, "saturation_left_n") + num(lf, "saturation_right_n");
        let mg = mass_kg(object) * G_M_S2;
        assert!(
            (total - mg).abs() <= 0.011 * mg,
            "{object}: saturation {total:.2} N vs m g = {mg:.2} N"
        );
    } else {
        // Not liftable (eq. 21): m g > 2 f_z,th, so the command reached f_z,th on both hands.
        let lf = &s["spo"][0]["values"];
        let f_th = num(lf, "f_z_th_n");
        assert!(mass_kg(object) * G_M_S2 > 2.0 * f_th, "{object}: statics");
        for k in ["command_left_n", "command_right_n"] {
            // The ramp ends at f_z,th exactly (1e-9 N: float round-off of the ramp).
            assert!((num(lf, k) - f_th).abs() < 1e-9, "{object}: {k} {lf}");
        }
    }
    insta::assert_snapshot!(object, trace);
}

macro_rules! decision_tests {
    ($($name:ident),*) => {
        $(
            #[test]
            fn $name() {
                check_decision(stringify!($name));
            }
        )*
    };
}

decision_tests!(
    garbage_box,
    small_cardboard_box,
    drawer,
    tool_cart,
    paper_carton,
    storage_bin,
    bookshelf,
    cupboard,
    speaker_cabinet,
    pc_case
);

/// Result 6: every non-still verdict comes at most 0.2 s of sim time after its physical event
/// (floor reaction gone, tilt onset, slide onset; thresholds argued in `haul::sim_world`).
#[test]
fn spo_latency_is_at_most_0_2_s_after_the_physical_event() {
    let mut rows = Vec::new();
    let mut late = Vec::new();
    for (object, _) in OBJECTS {
        let run = decided(object);
        for v in run.summary["spo"].as_array().expect("spo") {
            if v["verdict"] == "still" {
                continue;
            }
            let latency = v["latency_s"].as_f64();
            rows.push(format!(
                "{object:20} {:13} {:7} event {:>7} s verdict {:>6.2} s latency {:>5} s",
                v["probe"].as_str().unwrap_or("?"),
                v["verdict"].as_str().unwrap_or("?"),
                v["event_s"].as_f64().map_or("-".into(), |t| fmt(t, 3)),
                num(v, "time_s"),
                latency.map_or("-".into(), |l| fmt(l, 3)),
            ));
            if latency.is_none_or(|l| l > MAX_LATENCY_S) {
                late.push(object);
            }
        }
    }
    println!("{}", rows.join("\n"));
    assert!(
        late.is_empty(),
        "verdicts later than {MAX_LATENCY_S} s after the physical event (or without one): {late:?}\n{}",
        rows.join("\n")
    );
}

// ---- The latency measurement itself, on synthetic ground truth (no sim) ----

fn sample(t: f64, x: f64, tilt_rad: f64, lowest_z: f64, floor_n: f64) -> ObjectSample {
    ObjectSample {
        time_s: t,
        origin_m: Vector3::new(x, 0.0, 0.0),
        up: Vector3::new(tilt_rad.sin(), 0.0, tilt_rad.cos()),
        lowest_corner_z_m: lowest_z,
        floor_normal_force_n: floor_n,
    }
}

fn verdict(verdict: &str, start_s: f64, time_s: f64) -> VerdictRecord {
    VerdictRecord {
        probe: "p".into(),
        verdict: verdict.into(),
        start_s,
        time_s,
        values: vec![],
    }
}

/// 1 ms samples over `t0..t1` from `f(t)`.
fn track(t0: f64, t1: f64, f: impl Fn(f64) -> ObjectSample) -> Vec<ObjectSample> {
    let n = ((t1 - t0) / 0.001).round() as usize;
    (0..=n).map(|k| f(t0 + k as f64 * 0.001)).collect()
}

#[test]
fn the_latency_is_measured_from_the_first_sample_past_the_threshold() {
    // A slide at 2.5 mm/s from t = 1 s passes 0.5 mm (SLIDE_EVENT_M) at 1.2 s; the motion that
    // got it there began at 1 s, where its speed over the last 10 ms first reached 1 mm/s
    // (SLIDE_ONSET_SPEED_M_S): 4 ms in. A verdict at 1.15 s is 0.146 s late.
    let slide = track(0.0, 2.0, |t| {
        sample(t, 0.0025 * (t - 1.0).max(0.0), 0.0, 0.0, 100.0)
    });
    let l = spo_latencies(&[verdict("slide", 0.5, 1.15)], &slide);
    assert_eq!(l[0].event, Some(PhysicalEvent::Slide));
    let e = l[0].event_s.expect("slide seen");
    assert!(e > 1.004 - 1e-9 && e <= 1.005 + 1e-9, "{e}");
    assert!((l[0].latency_s.unwrap() - (1.15 - e)).abs() < 1e-12);
    // A creep at 0.5 mm/s never reaches 1 mm/s: its event is the first sample past the mark,
    // 1.0 s. A creep of 0.2 mm, a stop, then a slide at 2.5 mm/s from 3 s: the slide's onset.
    let creep = track(0.0, 2.0, |t| sample(t, 0.0005 * t, 0.0, 0.0, 100.0));
    let e = spo_latencies(&[verdict("slide", 0.0, 1.5)], &creep)[0]
        .event_s
        .expect("creep past the mark");
    assert!(e > 1.0 - 1e-9 && e <= 1.001 + 1e-9, "{e}");
    let crept_then_slid = track(0.0, 4.0, |t| {
        let x = 0.0005 * t.min(0.4) + 0.0025 * (t - 3.0).max(0.0);
        sample(t, x, 0.0, 0.0, 100.0)
    });
    let e = spo_latencies(&[verdict("slide", 0.0, 3.5)], &crept_then_slid)[0]
        .event_s
        .expect("slide seen");
    assert!(e > 3.004 - 1e-9 && e <= 3.005 + 1e-9, "{e}");
    // A tilt at 0.01 rad/s from 1 s passes 0.002 rad at 1.2 s, which confirms it; its onset is
    // where its pitch rate over the last 10 ms reached 1 mrad/s (TILT_ONSET_RATE_RAD_S), 1 ms in.
    let tilt = track(0.0, 2.0, |t| {
        sample(t, 0.0, 0.01 * (t - 1.0).max(0.0), 0.0, 100.0)
    });
    let l = spo_latencies(&[verdict("tilt", 0.5, 1.3)], &tilt);
    let e = l[0].event_s.expect("tilt seen");
    assert!(e > 1.001 - 1e-9 && e <= 1.002 + 1e-9, "{e}");
    // Sweep box 224 (issue 12, seed 2), in shape: a creep of 0.04 mrad/s, a tip at 5 mrad/s from
    // 3 s stopped at 1.1 mrad by the verdict's unloading, then a creep at 1 mrad/s on past the
    // 2 mrad mark (4.1 s). The onset is the tip's, not the last creep's.
    let tip = |t: f64| {
        let creep = 4e-5 * t.min(3.0);
        let tipped = (0.005 * (t - 3.0).max(0.0)).min(0.001);
        creep + tipped + 0.001 * (t - 3.2).max(0.0)
    };
    let s = track(0.0, 5.0, |t| sample(t, 0.0, tip(t), 0.0, 100.0));
    let l = spo_latencies(&[verdict("tilt", 0.5, 3.17)], &s);
    let e = l[0].event_s.expect("tilt seen");
    assert!(e > 3.0 - 1e-9 && e <= 3.003 + 1e-9, "{e}");
    assert!((l[0].latency_s.unwrap() - (3.17 - e)).abs() < 1e-12);
    // No tip past the 2 mrad mark, no tilt: a tip of 1.5 mrad that stops.
    let short = track(0.0, 5.0, |t| {
        sample(t, 0.0, (0.005 * (t - 3.0).max(0.0)).min(0.0015), 0.0, 100.0)
    });
    assert_eq!(
        spo_latencies(&[verdict("tilt", 0.5, 3.17)], &short)[0].event_s,
        None
    );
    // A tilt is not a slide, and a slide is not a tilt.
    assert_eq!(
        spo_latencies(&[verdict("slide", 0.5, 1.3)], &tilt)[0].event_s,
        None
    );
    assert_eq!(
        spo_latencies(&[verdict("tilt", 0.5, 1.3)], &slide)[0].event_s,
        None
    );
    // The thresholds are the values the comments above assume.
    assert_eq!((SLIDE_EVENT_M, TILT_EVENT_RAD), (0.0005, 0.002));
    assert_eq!((TILT_ONSET_RATE_RAD_S, TILT_ONSET_WINDOW_S), (0.001, 0.01));
    assert_eq!((TILT_REST_RATE_RAD_S, TILT_REST_S), (0.0003, 0.1));
}

/// Issue 12: an object the leaving-floor pull had tipped forward settles back while the
/// tilt/slide probe starts; that is no tilt. Its tilt counts from where it settled: pushed from
/// 3 s at 0.01 rad/s, it is 2 mrad past its settled pitch at 3.2 s, and began to tip at 3.0 s.
#[test]
fn an_object_settling_back_after_a_probe_tipped_it_is_not_a_tilt() {
    // Tipped 4 mrad at the probe start (0.5 s), upright again by 1.5 s, then pushed over.
    let pitch = |t: f64| {
        if t < 1.5 {
            0.004 * (1.5 - t)
        } else {
            0.01 * (t - 3.0).max(0.0)
        }
    };
    let s = track(0.0, 4.0, |t| sample(t, 0.0, pitch(t), 0.0, 100.0));
    let l = spo_latencies(&[verdict("tilt", 0.5, 3.3)], &s);
    let e = l[0].event_s.expect("tilt seen");
    assert!(e > 3.001 - 1e-9 && e <= 3.002 + 1e-9, "{e}");
    // Settling with an undershoot (sweep box 26 of seed 1): down to -0.5 mrad at 1.5 s, back up
    // at 5.2 mrad/s to rest at +0.02 mrad from 1.6 s, so 0.52 mrad past its least pitch while
    // it rests. The rebound is not the tilt's onset; the push's, at 3.0 s, is.
    let undershoot = |t: f64| {
        if t < 1.5 {
            0.0045 * (1.5 - t) - 0.0005
        } else if t < 1.6 {
            -0.0005 + 0.0052 * (t - 1.5)
        } else {
            0.00002 + 0.01 * (t - 3.0).max(0.0)
        }
    };
    let s = track(0.0, 4.0, |t| sample(t, 0.0, undershoot(t), 0.0, 100.0));
    let e = spo_latencies(&[verdict("tilt", 0.5, 3.3)], &s)[0]
        .event_s
        .expect("tilt seen");
    assert!(e > 3.001 - 1e-9 && e <= 3.002 + 1e-9, "{e}");
    // Settling alone (no push) is neither a tilt nor a slide.
    let settle = track(0.0, 2.0, |t| {
        sample(t, 0.0, 0.004 * (1.5 - t).max(0.0), 0.0, 100.0)
    });
    assert_eq!(
        spo_latencies(&[verdict("tilt", 0.0, 1.9)], &settle)[0].event_s,
        None
    );
    // A backward tilt is not the forward tilt a push makes.
    let back = track(0.0, 2.0, |t| sample(t, 0.0, -0.01 * t, 0.0, 100.0));
    assert_eq!(
        spo_latencies(&[verdict("tilt", 0.0, 1.9)], &back)[0].event_s,
        None
    );
}

#[test]
fn lift_is_the_floor_letting_go_and_still_has_no_event() {
    // The floor reaction falls from 10 N at 1 N/s from t = 1 s: its mean over the 10 ms from a
    // sample on (LIFT_EVENT_WINDOW_S), 11 - t - 0.0045 N, is under 0.1 % (0.01 N) from 10.986 s.
    assert_eq!(
        (LIFT_EVENT_FLOOR_FRACTION, LIFT_EVENT_WINDOW_S),
        (0.001, 0.01)
    );
    let s = track(0.0, 12.0, |t| {
        sample(t, 0.0, 0.0, -3e-5, (10.0 - (t - 1.0).max(0.0)).max(0.0))
    });
    let l = spo_latencies(
        &[verdict("lifted", 0.5, 11.0), verdict("still", 11.0, 11.5)],
        &s,
    );
    let e = l[0].event_s.expect("lift seen");
    assert!(e > 10.9855 - 1e-9 && e <= 10.987 + 1e-9, "{e}");
    // A tipped object resting on its far edge: the reaction swings with a 4 ms period around
    // 2.5 N, dipping to 0 N once a period. Not a lift.
    let rocking = track(0.0, 2.0, |t| {
        let k = (t * 1000.0).round() as i64;
        let f = if t < 0.5 {
            10.0
        } else if k % 4 == 0 {
            0.0
        } else {
            3.3
        };
        sample(t, 0.0, 0.0, -3e-5, f)
    });
    assert_eq!(
        spo_latencies(&[verdict("lifted", 0.0, 1.9)], &rocking)[0].event_s,
        None
    );
    assert_eq!(l[1].event, None);
    assert_eq!(l[1].latency_s, None);
    // A verdict before the event gives a negative latency; an event is looked for only up to
    // the next probe's start.
    let early = spo_latencies(&[verdict("lifted", 0.5, 5.0)], &s);
    assert!(early[0].latency_s.unwrap() < 0.0);
    let cut = spo_latencies(
        &[verdict("lifted", 0.5, 5.0), verdict("still", 6.0, 7.0)],
        &s,
    );
    assert_eq!(cut[0].event_s, None);
}

#[test]
fn a_trace_gets_one_spo_line_per_verdict() {
    let dir = std::env::temp_dir().join(format!("haul-decisions-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let trace = dir.join("garbage_box.jsonl");
    let o = Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .args([
            "trees/decide.yaml",
            "--object",
            "garbage_box",
            "--json",
            "--force",
        ])
        .arg("--trace")
        .arg(&trace)
        .current_dir(root())
        .output()
        .expect("bt-run starts");
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(&trace).expect("trace written");
    let spo: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str::<Value>(l).expect("JSON line"))
        .filter(|v| v["event"] == "spo")
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(spo.len(), 1, "{spo:?}");
    let v = &spo[0];
    assert_eq!(v["probe"], "leaving_floor");
    assert_eq!(v["verdict"], "lifted");
    assert_eq!(v["physical_event"], "lift");
    // tick and t agree (t = (tick - 1) * 0.01 s, docs/trace-format.md).
    let t = num(v, "t");
    let tick = v["tick"].as_u64().expect("tick");
    assert!((t - (tick - 1) as f64 * 0.01).abs() < 1e-9, "{v}");
    assert!(
        (num(v, "latency_s") - (t - num(v, "event_s"))).abs() < 1e-9,
        "{v}"
    );
}
