//! The generic key-motion SPO leaf through its pure parts: the hand-pose motion estimate, the
//! matcher binding, the force target, and a probe added in YAML only.
//!
//! Synthetic hand poses follow a rigidly grasped object (eq. 16's no-slip assumption): shaped
//! like the speaker cabinet of the catalog (grasp 0.85 m high, 0.24 m behind the far bottom
//! edge about which it tips), with seeded encoder/IMU noise.

use haul_behaviors::control::tilt_slide_threshold::{TiltSlideParams, TiltSlideThresholds};
use haul_behaviors::leaves::geometry::{HandPair, reaching_convention};
use haul_behaviors::leaves::key_motion_spo::{
    HandMotionEstimate, KeyMotionProbe, Observed, hand_target_force, hands_displacement,
    is_lift_direction, parse_observed, probe_params,
};
use haul_behaviors::registry::robot_registry;
use haul_behaviors::spo::TiltSlideConfig;
use haul_behaviors::strategy::{Params, StrategySet};
use haul_engine::{Loader, Value};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use std::path::{Path, PathBuf};
use std::rc::Rc;

const STRATEGIES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../trees/strategies");
const DT: f64 = 0.01; // tree tick, s
const H: f64 = 0.85; // grasp height, m (speaker_cabinet `high`)
const L: f64 = 0.24; // grasp point behind the tipping edge, m
const EDGE_X: f64 = 0.58; // far bottom edge, m
const ONSET_S: f64 = 0.5; // the object starts to move, s
/// Encoder + IMU noise amplitude on each hand (m, rad), as in spo_tilt_slide: well under the
/// 0.4 mrad the tilt/slide detector's doc allows for β̇_th = 0.02 rad/s.
const NOISE: f64 = 2e-4;
/// Observation of eq. (16), the leaf's default.
const X_BETA: Observed = [true, false, false, false, true, false];

/// Seeded uniform noise in [-a, a] (xorshift64*).
struct Noise(u64);
impl Noise {
    fn next(&mut self, a: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64;
        a * (2.0 * u - 1.0)
    }
}

/// The hands at the start: on the side faces at the grasp point, in the reaching convention.
fn hands0() -> HandPair {
    let c = reaching_convention(0.4, 0.0).hand_in_contact;
    let gx = EDGE_X - L;
    [
        Isometry3::from_parts(Translation3::new(gx, 0.125, H), c[0]),
        Isometry3::from_parts(Translation3::new(gx, -0.125, H), c[1]),
    ]
}

/// Tips the object forward by `beta` about the far bottom edge (a line along y at x = EDGE_X).
fn tilt(beta: f64) -> Isometry3<f64> {
    let e = Translation3::new(EDGE_X, 0.0, 0.0);
    e * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), beta) * e.inverse()
}

/// Turns the object by `gamma` about the vertical through its front-left bottom corner.
fn yaw(gamma: f64) -> Isometry3<f64> {
    let c = Translation3::new(0.28, 0.125, 0.0);
    c * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), gamma) * c.inverse()
}

fn noisy(hands: HandPair, n: &mut Noise) -> HandPair {
    hands.map(|h| {
        let dt = Translation3::new(n.next(NOISE), n.next(NOISE), n.next(NOISE));
        let dr = UnitQuaternion::from_euler_angles(n.next(NOISE), n.next(NOISE), n.next(NOISE));
        dt * h * dr
    })
}

fn strategies() -> StrategySet {
    StrategySet::load_dir(Path::new(STRATEGIES)).unwrap()
}

/// The parameters the leaf binds for a grasp at `H`, with a 30 N push.
fn params() -> Params {
    let th = TiltSlideThresholds::new(&TiltSlideParams::default(), H).unwrap();
    probe_params(&th, &TiltSlideConfig::default(), H, 30.0)
}

/// Runs `probe` over object motions `motion(t)` (hands follow rigidly) until a verdict or
/// `t_end`; returns the verdict label, strategy and time (`still` at `t_end`).
fn run(
    set: &StrategySet,
    probe: &str,
    observed: Observed,
    t_end: f64,
    motion: impl Fn(f64) -> Isometry3<f64>,
) -> (String, Option<String>, f64) {
    let mut p = KeyMotionProbe::new(set, probe, &params(), observed, 0.1).unwrap();
    let mut n = Noise(7);
    let h0 = hands0();
    let steps = (t_end / DT).round() as usize;
    for i in 0..steps {
        let t = i as f64 * DT;
        let m = motion(t);
        let hands = noisy([m * h0[0], m * h0[1]], &mut n);
        if let Some(v) = p.update(t, &hands, &Vector3::zeros()).unwrap() {
            return (v.verdict.clone(), v.strategy.clone(), v.time_s);
        }
    }
    let v = p.end_of_probe(t_end);
    (v.verdict.clone(), v.strategy.clone(), v.time_s)
}

/// Motion starting at ONSET_S with rate `r` (rad/s or m/s).
fn after_onset(t: f64, r: f64) -> f64 {
    (t - ONSET_S).max(0.0) * r
}

/// Latency bound of a slope test (spo::slope_window doc): one window (0.1 s) plus one sample.
const LATENCY_BOUND_S: f64 = 0.1 + DT;

#[test]
fn displacement_of_a_tilt_is_eq_18_and_the_pitch_is_beta() {
    let h0 = hands0();
    for beta in [0.01, 0.05, 0.2] {
        let m = tilt(beta);
        let d = hands_displacement(&h0, &[m * h0[0], m * h0[1]]);
        // Exact kinematics of a point (−L, H) from the edge (eq. 18 before the small-angle step).
        let dx = L * (1.0 - beta.cos()) + H * beta.sin();
        let dz = L * beta.sin() - H * (1.0 - beta.cos());
        // Rounding only: the values are O(1) sums of a few products.
        let tol = 1e-12;
        assert!((d[0] - dx).abs() < tol, "x {} vs {dx}", d[0]);
        assert!(d[1].abs() < tol, "y {}", d[1]);
        assert!((d[2] - dz).abs() < tol, "z {} vs {dz}", d[2]);
        assert!(d[3].abs() < tol && d[5].abs() < tol, "roll/yaw {d:?}");
        assert!((d[4] - beta).abs() < tol, "pitch {} vs β {beta}", d[4]);
        // Eq. (18): x_h ≈ h θ_h, to first order: the remainder is L β²/2 − H β³/6.
        let rem = L * beta * beta / 2.0 + H * beta.powi(3) / 6.0;
        assert!(
            (d[0] - H * beta).abs() <= rem * 1.01,
            "eq. (18) at β = {beta}"
        );
    }
}

#[test]
fn rates_are_the_least_squares_slopes_of_the_displacement() {
    let mut e = HandMotionEstimate::new(0.1, &[]).unwrap();
    let h0 = hands0();
    let mut last = None;
    for i in 0..30 {
        let t = i as f64 * DT;
        let m = Translation3::new(0.05 * t, 0.0, 0.0) * yaw(0.03 * t);
        last = Some(
            e.update(t, &[m * h0[0], m * h0[1]], &Vector3::zeros())
                .unwrap(),
        );
    }
    let mo = last.unwrap();
    // A translation does not rotate, so the rotation increment is the yaw alone: γ = 0.03 t
    // exactly, a line whose least-squares slope is exact up to rounding.
    let gd = mo.rate[5].unwrap();
    assert!((gd - 0.03).abs() < 1e-9, "γ̇ {gd}");
    assert!(mo.rate[4].unwrap().abs() < 1e-9 && mo.rate[3].unwrap().abs() < 1e-9);
    assert!((mo.displacement[5] - 0.03 * 0.29).abs() < 1e-12);
    // Bad input is an error, not a panic.
    assert!(
        e.update(0.29, &h0, &Vector3::zeros()).is_err(),
        "time must increase"
    );
    let mut bad = h0;
    bad[0].translation.x = f64::NAN;
    let err = e
        .update(1.0, &bad, &Vector3::zeros())
        .unwrap_err()
        .to_string();
    assert!(err.contains("not finite"), "{err}");
    assert!(HandMotionEstimate::new(0.0, &[]).is_err());
}

#[test]
fn a_pure_tilt_is_pivot_within_one_window() {
    let (v, s, t) = run(&strategies(), "tilt_slide", X_BETA, 3.0, |t| {
        tilt(after_onset(t, 0.05))
    });
    assert_eq!((v.as_str(), s.as_deref()), ("tilt", Some("pivot")));
    assert!(t > ONSET_S, "no verdict before the onset: {t}");
    assert!(t - ONSET_S <= LATENCY_BOUND_S, "latency {} s", t - ONSET_S);
}

#[test]
fn a_pure_slide_is_push_within_one_window() {
    let (v, s, t) = run(&strategies(), "tilt_slide", X_BETA, 3.0, |t| {
        Isometry3::translation(after_onset(t, 0.05), 0.0, 0.0)
    });
    assert_eq!((v.as_str(), s.as_deref()), ("slide", Some("push")));
    assert!(
        t > ONSET_S && t - ONSET_S <= LATENCY_BOUND_S,
        "verdict at {t}"
    );
}

#[test]
fn nothing_moving_is_still() {
    let (v, s, t) = run(&strategies(), "tilt_slide", X_BETA, 3.0, |_| {
        Isometry3::identity()
    });
    assert_eq!((v.as_str(), s), ("still", None));
    assert!((t - 3.0).abs() < 1e-12);
}

#[test]
fn the_binding_uses_the_robot_thresholds_and_priority_order() {
    let p = params();
    let th = TiltSlideThresholds::new(&TiltSlideParams::default(), H).unwrap();
    assert_eq!(p["x_h_th"], th.x_threshold_m);
    assert_eq!(p["theta_h_th"], th.theta_threshold_rad);
    let c = TiltSlideConfig::default();
    assert!((p["xdot_th"] - (H * c.betadot_th_rad_s + c.xdot_mrg_m_s)).abs() < 1e-15);
    let probe = KeyMotionProbe::new(&strategies(), "tilt_slide", &p, X_BETA, 0.1).unwrap();
    let names: Vec<&str> = probe
        .matcher()
        .candidates()
        .iter()
        .map(|c| c.strategy.as_str())
        .collect();
    assert_eq!(
        names,
        ["push", "pivot"],
        "priority order, lift not a candidate"
    );
    let err = KeyMotionProbe::new(&strategies(), "no_such_probe", &p, X_BETA, 0.1)
        .unwrap_err()
        .to_string();
    assert!(err.contains("no_such_probe"), "{err}");
    // An unbound `$parameter` is refused, naming it.
    let err = KeyMotionProbe::new(&strategies(), "tilt_slide", &Params::new(), X_BETA, 0.1)
        .unwrap_err()
        .to_string();
    assert!(err.contains('$'), "{err}");
}

#[test]
fn the_target_is_the_negated_push_capped_at_the_limit() {
    let w = hand_target_force(&Vector3::new(30.0, 0.0, 0.0), 24.0).unwrap();
    assert_eq!(w.force, Vector3::new(-24.0, 0.0, 0.0), "force on the hand");
    let w = hand_target_force(&Vector3::new(0.0, 0.0, 10.0), 20.0).unwrap();
    assert_eq!(
        w.force,
        Vector3::new(0.0, 0.0, -10.0),
        "below the limit: as asked"
    );
    assert!(hand_target_force(&Vector3::zeros(), 20.0).is_err());
    assert!(hand_target_force(&Vector3::new(1.0, 0.0, 0.0), f64::NAN).is_err());
    assert!(is_lift_direction(&Vector3::new(0.0, 0.0, 1.0)));
    assert!(!is_lift_direction(&Vector3::new(1.0, 0.0, 0.5)));
}

#[test]
fn observe_lists_parse_and_bad_names_are_named() {
    let l = |v: &[&str]| -> Vec<Value> { v.iter().map(|s| Value::Str(Rc::from(*s))).collect() };
    assert_eq!(parse_observed(&l(&["x", "beta"])).unwrap(), X_BETA);
    let err = parse_observed(&l(&["x", "pitch"])).unwrap_err();
    assert!(err.contains("pitch") && err.contains("beta"), "{err}");
    assert!(parse_observed(&[]).is_err());
    assert!(parse_observed(&[Value::Float(1.0)]).is_err());
}

/// A strategies dir: the project's strategies plus a yaw-probed one written here (YAML only).
fn strategies_with_yaw_probe() -> StrategySet {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("key_motion_spo_strategies");
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(STRATEGIES).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "yaml") {
            std::fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
        }
    }
    std::fs::write(
        dir.join("tumble_probe.yaml"),
        r#"
name: tumble_probe
priority: 5
description: "Proved by a turn about the vertical (a yaw probe), no Rust change."
key_motion:
  probe: yaw_turn
  verdict: turned
  rate: { v: ["*", "*", "*", "*", "*", ">$betadot_th"] }
  displacement: { v: ["*", "*", "*", "*", "*", ">0.05"] }
grasp: highest
motion: { cycles: 1, steps: [ { rotate: { about: left_front_corner, axis: vertical, angle_rad: 0.25, duration_s: 1.5 } } ] }
"#,
    )
    .unwrap();
    StrategySet::load_dir(&dir).unwrap()
}

#[test]
fn a_yaml_only_probe_matches_its_new_pattern() {
    let set = strategies_with_yaw_probe();
    let x_gamma: Observed = [true, false, false, false, false, true];
    let (v, s, t) = run(&set, "yaw_turn", x_gamma, 3.0, |t| {
        yaw(after_onset(t, 0.05))
    });
    assert_eq!((v.as_str(), s.as_deref()), ("turned", Some("tumble_probe")));
    assert!(
        t > ONSET_S && t - ONSET_S <= LATENCY_BOUND_S,
        "verdict at {t}"
    );
    // A tilt does not turn the object about the vertical: still.
    let (v, _, _) = run(&set, "yaw_turn", x_gamma, 3.0, |t| {
        tilt(after_onset(t, 0.05))
    });
    assert_eq!(v, "still");
    // Unobserved, γ is skipped by eq. (9): the eq. (16) default cannot see a yaw.
    let (v, _, _) = run(&set, "yaw_turn", X_BETA, 3.0, |t| yaw(after_onset(t, 0.05)));
    assert_eq!(v, "still");
    // The project's probes are unchanged by the new file.
    let (v, s, _) = run(&set, "tilt_slide", X_BETA, 3.0, |t| {
        tilt(after_onset(t, 0.05))
    });
    assert_eq!((v.as_str(), s.as_deref()), ("tilt", Some("pivot")));
}

#[test]
fn the_leaf_is_registered_and_its_trees_load() {
    let reg = robot_registry().unwrap();
    let spec = reg
        .leaves()
        .find(|s| s.name == "key_motion_spo")
        .expect("registered");
    assert!(spec.ports.iter().all(|p| !p.doc.is_empty()));
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    for tree in [
        "tests/trees/key_motion_tilt_slide.yaml",
        "tests/trees/key_motion_leaving_floor.yaml",
    ] {
        if let Err(e) = Loader::new(&reg).load_file(&root.join(tree)) {
            panic!("{tree} does not load: {e}");
        }
    }
    // A mistyped port is a load error, located.
    let bad = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("key_motion_bad.yaml");
    std::fs::write(
        &bad,
        "sequence: [grasp, {key_motion_spo: {probe: tilt_slide, push_n: 30}}]\n",
    )
    .unwrap();
    let err = Loader::new(&reg).load_file(&bad).unwrap_err().to_string();
    assert!(err.contains("push_n"), "{err}");
}
