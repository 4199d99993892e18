//! Object Leaving Floor Detection on synthetic signals shaped like Fig. 10.

use haul_behaviors::spo::{LeavingFloorConfig, LeavingFloorDetector, LeavingFloorOutcome};

use crate::common::{Noise, shipped_strategies as set};

const DT: f64 = 0.01; // the tree tick, s
const RAMP: f64 = 6.0; // commanded force rate per hand, N/s (the leaf's default; 20 N in 3.3 s)
const TAU: f64 = 0.05; // lag of the force-controlled reaction, s
const NOISE: f64 = 0.05; // per-hand force noise amplitude, N
/// The leaving-floor probe's translational damping per hand, N·s/m (`lift_probe_impedance`).
const D: f64 = 400.0;

/// Rise of a lifted object's lowest corner `dt` after the floor let go, m: the hands move at
/// gap / D and the gap grows at the ramp rate, so the rise is RAMP dt² / (2 D).
fn rise_after(dt: f64) -> f64 {
    if dt > 0.0 {
        RAMP * dt * dt / (2.0 * D)
    } else {
        0.0
    }
}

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
        if let Some(v) = d
            .update(t, [cmd, cmd], meas, rise_after(t - t_event))
            .unwrap()
        {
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
    // commanded rate. The floor's letting go (0.15 mm of rise) takes 0.141 s and is confirmed
    // two ticks later, 0.161 s, inside that.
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
        let cmd = (RAMP * t).min(20.0);
        // 26.4 kg: 129 N per hand to lift, never reached; the reaction keeps following.
        let meas = [lagged(t) + noise.next(NOISE), lagged(t) + noise.next(NOISE)];
        if let Some(v) = d.update(t, [cmd, cmd], meas, 0.0).unwrap() {
            verdict = Some(v.clone());
            break;
        }
    }
    let v = verdict.expect("a verdict");
    assert_eq!(v.outcome, LeavingFloorOutcome::Still);
    assert_eq!(v.verdict, "still");
    assert!(v.strategy.is_none());
    // The command reaches 20 N at t = 20 / RAMP and is held there for HOLD_AT_CAP_S (one tick
    // of rounding allowed).
    let t_still = 20.0 / RAMP + haul_behaviors::spo::leaving_floor::HOLD_AT_CAP_S;
    assert!((v.time_s - t_still).abs() <= DT + 1e-9, "{}", v.time_s);
    assert!(v.command_n[0] >= 20.0);
    assert!(d.armed());
}

#[test]
fn start_up_lag_is_not_taken_for_saturation() {
    // The hands reach the handles only at 0.4 s: the reaction stays at zero while the command
    // rises, which by itself looks like saturation; the object stays on the floor.
    let mut d = LeavingFloorDetector::new(&set(), LeavingFloorConfig::default(), 20.0).unwrap();
    let mut verdict = None;
    for i in 0..2000 {
        let t = i as f64 * DT;
        let cmd = RAMP * t;
        let meas = if t < 0.4 { 0.0 } else { (cmd - 0.8).min(12.0) };
        let rise = rise_after(t - 12.8 / RAMP);
        if let Some(v) = d.update(t, [cmd, cmd], [meas, meas], rise).unwrap() {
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
    d.update(1.0, [1.0, 1.0], [1.0, 1.0], 0.0).unwrap();
    let e = d
        .update(1.0, [1.0, 1.0], [1.0, 1.0], 0.0)
        .expect_err("time must increase");
    assert!(e.to_string().contains("does not follow"), "{e}");
    let e = d
        .update(2.0, [1.0, f64::NAN], [1.0, 1.0], 0.0)
        .expect_err("NaN");
    assert!(e.message.contains("right command"), "{e}");
    let e = d
        .update(3.0, [1.0, 1.0], [1.0, 1.0], f64::NAN)
        .expect_err("NaN rise");
    assert!(e.message.contains("lowest rise"), "{e}");
    assert!(LeavingFloorDetector::new(&set(), LeavingFloorConfig::default(), -1.0).is_err());
    let bad = LeavingFloorConfig {
        saturation_ratio: 0.8,
        ..Default::default()
    };
    assert!(LeavingFloorDetector::new(&set(), bad, 20.0).is_err());
}

/// Runs a detector on `signal(t) -> (per-hand reaction, lowest-corner rise)` under the
/// 6 N/s ramp to 20 N; returns the verdict.
fn run(signal: impl FnMut(f64) -> (f64, f64)) -> haul_behaviors::spo::LeavingFloorVerdict {
    run_with(LeavingFloorConfig::default(), signal)
}

/// As [`run`], with `config`.
fn run_with(
    config: LeavingFloorConfig,
    mut signal: impl FnMut(f64) -> (f64, f64),
) -> haul_behaviors::spo::LeavingFloorVerdict {
    let mut d = LeavingFloorDetector::new(&set(), config, 20.0).unwrap();
    for i in 0..2000 {
        let t = i as f64 * DT;
        let cmd = (RAMP * t).min(20.0);
        let (meas, rise) = signal(t);
        if let Some(v) = d.update(t, [cmd, cmd], [meas, meas], rise).unwrap() {
            return v.clone();
        }
    }
    panic!("no verdict in 20 s");
}

#[test]
fn an_object_tipping_under_the_pull_is_not_lifted() {
    // Issue 12: a 10.6 kg box grasped 0.58 m behind its far bottom edge tips at 19 N per
    // hand. Held stiffly, it then turns about that edge: the reaction rises only as the hands
    // do (about 1.2e3 N/m per hand), so behind the D = 400 N·s/m hands it lags the command
    // with a time constant D / k = 0.34 s and looks saturated for a while. Its far edge stays
    // on the floor: the lowest corner does not rise.
    let (f_tip, tau_tip) = (12.0, 0.34);
    let t_tip = f_tip / RAMP;
    let v = run(|t| {
        let cmd = RAMP * t;
        let meas = if t < t_tip {
            cmd
        } else {
            // First-order lag of the post-kink reaction behind the ramp.
            let u = t - t_tip;
            f_tip + RAMP * (u - tau_tip * (1.0 - (-u / tau_tip).exp()))
        };
        (meas.min(20.0), 0.0)
    });
    assert_eq!(v.outcome, LeavingFloorOutcome::Still, "{v:?}");
}

#[test]
fn the_same_lag_with_the_floor_let_go_is_a_lift() {
    // The control case of the test above: the same force signal, but the lowest corner rises
    // as after a lift: the force test's saturation stands.
    let t_kink = 12.0 / RAMP;
    let v = run(|t| ((RAMP * t).min(12.0), rise_after(t - t_kink)));
    assert_eq!(v.outcome, LeavingFloorOutcome::Lifted, "{v:?}");
}

#[test]
fn an_object_the_grasp_already_carries_is_lifted() {
    // A 1 kg box on casters that the grasp itself raised: its weight is in the tare, so the
    // reaction never follows the command (the test is never armed), and the hands rise freely
    // from the start of the ramp.
    let v = run(|t| (0.0, rise_after(t)));
    assert_eq!(v.outcome, LeavingFloorOutcome::Lifted, "{v:?}");
    assert!(v.time_s < 0.5, "{v:?}");
}

#[test]
fn a_lift_at_the_end_of_the_ramp_is_a_lift() {
    // 18.1 N per hand lifts it, reached as the command nears its 20 N cap (measured on a
    // 3.7 kg box): the slope test has no time; at the cap the corner has risen and the
    // reaction stays 1.9 N per hand below the command.
    let t_lift = 18.1 / RAMP;
    let v = run(|t| ((RAMP * t).min(18.1), rise_after(t - t_lift)));
    assert_eq!(v.outcome, LeavingFloorOutcome::Lifted, "{v:?}");
    // A reaction that also stops short but with the floor still under the object is still.
    let v = run(|t| ((RAMP * t).min(18.1), 0.0));
    assert_eq!(v.outcome, LeavingFloorOutcome::Still, "{v:?}");
}

/// The reaction of a box that tips at 12 N per hand (as in
/// `an_object_tipping_under_the_pull_is_not_lifted`), N per hand.
fn tipping_reaction(t: f64) -> f64 {
    let (f_tip, tau_tip) = (12.0, 0.34);
    let t_tip = f_tip / RAMP;
    let meas = if t < t_tip {
        RAMP * t
    } else {
        let u = t - t_tip;
        f_tip + RAMP * (u - tau_tip * (1.0 - (-u / tau_tip).exp()))
    };
    meas.min(20.0)
}

/// The lowest-corner rise estimate of a box the pull tips, as the hands see it with --noise
/// (measured on the four boxes too heavy to lift that read `lifted` in the 500-box noisy
/// sweep): a drift that grows to 0.08 mm once the object tips, the per-sample scatter of the
/// grip's turn (uniform, σ 1.5e-5 m), and now and then one sample 0.075 mm further out.
fn tipped_rise(noise: &mut Noise, i: usize, t: f64) -> f64 {
    let drift = 8e-5 * ((t - 2.0) / 1.0).clamp(0.0, 1.0);
    let spike = if i % 13 == 12 { 7.5e-5 } else { 0.0 };
    drift + noise.next(2.6e-5) + spike
}

#[test]
fn a_noisy_rise_estimate_on_a_tipped_object_is_not_a_lift() {
    // Issue 12 with --noise: the reaction saturates as the object tips (its far edge stays on
    // the floor), and the corner-rise estimate crosses the threshold in single samples only.
    let signal = || {
        let (mut noise, mut i) = (Noise(23), 0usize);
        move |t: f64| {
            let rise = tipped_rise(&mut noise, i, t);
            i += 1;
            (tipping_reaction(t), rise)
        }
    };
    let v = run(signal());
    assert_eq!(v.outcome, LeavingFloorOutcome::Still, "{v:?}");
    // The control: the same signals read `lifted` when one sample of 0.1 mm was enough (the
    // detector before issue 12's noisy sweep).
    let one_sample = LeavingFloorConfig {
        lift_rise_m: 1e-4,
        rise_confirm_samples: 1,
        ..Default::default()
    };
    let v = run_with(one_sample, signal());
    assert_eq!(v.outcome, LeavingFloorOutcome::Lifted, "{v:?}");
}

#[test]
fn a_lift_seen_through_the_same_noise_is_a_lift() {
    // The control case: the floor lets go at 12 N per hand, and the same scatter (spikes
    // included) rides on the lifted object's rise; the verdict comes within the garbage-box
    // test's bound plus the rise's own: 0.15 mm after 0.141 s, confirmed two ticks later.
    let t_kink = 12.0 / RAMP;
    let (mut noise, mut i) = (Noise(29), 0usize);
    let v = run(|t| {
        let rise = rise_after(t - t_kink) + tipped_rise(&mut noise, i, 0.0);
        i += 1;
        ((RAMP * t).min(12.0), rise)
    });
    assert_eq!(v.outcome, LeavingFloorOutcome::Lifted, "{v:?}");
    let latency = v.time_s - t_kink;
    assert!(
        latency > 0.0 && latency <= 0.15 + 3.0 * DT + 1e-9,
        "latency {latency}"
    );
}
