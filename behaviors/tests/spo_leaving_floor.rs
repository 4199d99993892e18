//! Object Leaving Floor Detection on synthetic signals shaped like Fig. 10.

use haul_behaviors::spo::{LeavingFloorConfig, LeavingFloorDetector, LeavingFloorOutcome};

mod common;
use common::{Noise, shipped_strategies as set};

const DT: f64 = 0.01; // the tree tick, s
const RAMP: f64 = 6.0; // commanded force rate per hand, N/s (the leaf's default; 20 N in 3.3 s)
const TAU: f64 = 0.05; // lag of the force-controlled reaction, s
const NOISE: f64 = 0.05; // per-hand force noise amplitude, N

/// Reaction of a first-order lag to the ramp k t: k (t - tau (1 - e^(-t/tau))).
fn lagged(t: f64) -> f64 {
    RAMP * (t - TAU * (1.0 - (-t / TAU).exp()))
}

/// Time at which the lagged reaction reaches `f`, by bisection (it is increasing).
fn time_reaching(f: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 100.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if lagged(mid) < f { lo = mid } else { hi = mid }
    }
    hi
}

#[test]
fn garbage_box_saturates_at_5_n_per_hand() {
    let f_sat = 5.18; // paper Sec. III-D 3, garbage box, one hand
    let t_event = time_reaching(f_sat);
    let mut d = LeavingFloorDetector::new(&set(), LeavingFloorConfig::default(), 20.0).unwrap();
    let mut noise = Noise(7);
    let mut verdict = None;
    for i in 0..2000 {
        let t = i as f64 * DT;
        let cmd = RAMP * t;
        let meas = [
            lagged(t).min(f_sat) + noise.next(NOISE),
            lagged(t).min(f_sat) + noise.next(NOISE),
        ];
        if let Some(v) = d.update(t, [cmd, cmd], meas).unwrap() {
            verdict = Some(v.clone());
            break;
        }
    }
    let v = verdict.expect("a verdict before 20 s");
    assert_eq!(v.outcome, LeavingFloorOutcome::Lifted);
    assert_eq!(v.verdict, "lifted");
    assert_eq!(v.strategy.as_deref(), Some("lift"));
    let latency = v.time_s - t_event;
    println!(
        "garbage box: event {t_event:.3} s, verdict {:.3} s, latency {latency:.3} s, force {:?}",
        v.time_s, v.measured_n
    );
    // Never before the event; at most 0.2 s after (issue 4 result 6). The module doc's bound:
    // the slope test fires 0.096 s after the kink without noise, the 1.5 N gap on the sums is
    // reached sooner (0.6 N of lag, 2 RAMP τ, plus 12 N/s after the kink: 0.075 s), and the
    // test must hold for `confirm_samples` = 3 ticks. With noise, at most one window (0.15 s)
    // plus the two further confirming ticks plus one tick, since a window entirely after the
    // kink holds only noise, whose slope (σ 0.33 N/s here) is far below 0.3 x the 12 N/s
    // commanded rate.
    assert!(
        latency > 0.0 && latency <= 0.15 + 3.0 * DT + 1e-9,
        "latency {latency}"
    );
    // After saturation the reading is f_sat plus noise: within the noise amplitude.
    for f in v.measured_n {
        assert!((f - f_sat).abs() <= NOISE + 1e-12, "saturation force {f}");
    }
}

#[test]
fn drawer_does_not_saturate_within_20_n() {
    let mut d = LeavingFloorDetector::new(&set(), LeavingFloorConfig::default(), 20.0).unwrap();
    let mut noise = Noise(11);
    let mut verdict = None;
    for i in 0..2000 {
        let t = i as f64 * DT;
        let cmd = RAMP * t;
        // 26.4 kg: 129 N per hand to lift, never reached; the reaction keeps following.
        let meas = [lagged(t) + noise.next(NOISE), lagged(t) + noise.next(NOISE)];
        if let Some(v) = d.update(t, [cmd, cmd], meas).unwrap() {
            verdict = Some(v.clone());
            break;
        }
    }
    let v = verdict.expect("a verdict");
    assert_eq!(v.outcome, LeavingFloorOutcome::Still);
    assert_eq!(v.verdict, "still");
    assert!(v.strategy.is_none());
    // The command reaches 20 N at t = 20 / RAMP (one tick of rounding allowed).
    assert!((v.time_s - 20.0 / RAMP).abs() <= DT + 1e-9, "{}", v.time_s);
    assert!(v.command_n[0] >= 20.0);
    assert!(d.armed());
}

#[test]
fn start_up_lag_is_not_taken_for_saturation() {
    // The hands reach the handles only at 0.4 s: the reaction stays at zero while the command
    // rises, which by itself looks like saturation. The detector is not armed yet.
    let mut d = LeavingFloorDetector::new(&set(), LeavingFloorConfig::default(), 20.0).unwrap();
    let mut verdict = None;
    for i in 0..2000 {
        let t = i as f64 * DT;
        let cmd = RAMP * t;
        let meas = if t < 0.4 { 0.0 } else { (cmd - 0.8).min(12.0) };
        if let Some(v) = d.update(t, [cmd, cmd], [meas, meas]).unwrap() {
            verdict = Some(v.clone());
            break;
        }
    }
    let v = verdict.unwrap();
    assert_eq!(v.outcome, LeavingFloorOutcome::Lifted);
    // 12 N is reached at (12 + 0.8) / RAMP: the verdict is after that (within the latency
    // bound of the garbage-box test), not in the first 0.4 s.
    let t12 = 12.8 / RAMP;
    assert!(
        v.time_s > t12 && v.time_s <= t12 + 0.15 + 3.0 * DT,
        "{}",
        v.time_s
    );
}

#[test]
fn bad_input_and_config_are_errors() {
    let mut d = LeavingFloorDetector::new(&set(), LeavingFloorConfig::default(), 20.0).unwrap();
    d.update(1.0, [1.0, 1.0], [1.0, 1.0]).unwrap();
    let e = d
        .update(1.0, [1.0, 1.0], [1.0, 1.0])
        .expect_err("time must increase");
    assert!(e.to_string().contains("does not follow"), "{e}");
    let e = d.update(2.0, [1.0, f64::NAN], [1.0, 1.0]).expect_err("NaN");
    assert!(e.message.contains("right command"), "{e}");
    assert!(LeavingFloorDetector::new(&set(), LeavingFloorConfig::default(), -1.0).is_err());
    let bad = LeavingFloorConfig {
        saturation_ratio: 0.8,
        ..Default::default()
    };
    assert!(LeavingFloorDetector::new(&set(), bad, 20.0).is_err());
}
