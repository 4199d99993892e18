//! Object Tilt / Slide Detection on synthetic signals shaped like Fig. 11.

use haul_behaviors::spo::{
    TiltSlideConfig, TiltSlideDetector, TiltSlideThresholds, TiltSlideVerdict,
};

use crate::common::{Noise, shipped_strategies as set};

const DT: f64 = 0.01; // tree tick, s
const V_PUSH: f64 = 0.05; // quasi-static hand push speed, m/s
const THETA_TH: f64 = 0.175; // paper Sec. III-D 3
const X_MRG: f64 = 0.025; // paper Sec. III-D 3
/// Noise on the hands' x, amplitude of a uniform draw, m: the sim's HRP-2-class encoder noise
/// (1e-5 rad per joint) moves the hands by about 1e-5 m.
const NOISE_X_M: f64 = 2e-5;
/// Noise on θ_h, amplitude, rad: θ_h carries the grip's turn from one wrist torque reading per
/// hand, σ ≈ 4e-5 rad with `--noise` (measured, `spo::leaving_floor`); ±7e-5 uniform has that σ.
/// The floor-level slide test of push.yaml sees h θ̇_h's noise: at h = 1.2 m this is 6σ below
/// ẋ_mrg (module doc of `spo::tilt_slide`). With the 2e-4 once used here (σ 1.2e-4) it was 2σ:
/// a slide "seen" in a still object within the first second.
const NOISE_THETA_RAD: f64 = 7e-5;

fn thresholds(h: f64) -> TiltSlideThresholds {
    // The corrected eq. (20): the slide threshold sits the margin above the tilt line θ_th h.
    TiltSlideThresholds {
        x_h_th_m: THETA_TH * h + X_MRG,
        theta_h_th_rad: THETA_TH,
        grasp_height_m: h,
    }
}

/// Runs the detector over `t` in [0, t_end) with signals `f(t) -> (x_h, θ_h)` plus noise.
fn run(h_for_thresholds: f64, t_end: f64, f: impl Fn(f64) -> (f64, f64)) -> TiltSlideVerdict {
    let mut d = TiltSlideDetector::new(
        &set(),
        TiltSlideConfig::default(),
        thresholds(h_for_thresholds),
    )
    .unwrap();
    let mut noise = Noise(3);
    let n = (t_end / DT).round() as usize;
    for i in 0..n {
        let t = i as f64 * DT;
        let (x, th) = f(t);
        if let Some(v) = d
            .update(
                t,
                0.30 + x + noise.next(NOISE_X_M),
                th + noise.next(NOISE_THETA_RAD),
            )
            .unwrap()
        {
            return v.clone();
        }
    }
    d.end_of_probe(t_end).clone()
}

/// A tilt about the front edge starting at `t_e`: θ = (v/h)(t - t_e), x_h = h θ (eq. 18).
fn tilting(h: f64, t_e: f64, v: f64) -> impl Fn(f64) -> (f64, f64) {
    move |t| {
        let th = (v / h) * (t - t_e).max(0.0);
        (h * th, th)
    }
}

#[test]
fn pc_case_tilts() {
    let (h, t_e) = (0.4, 1.503);
    let v = run(h, 5.0, tilting(h, t_e, V_PUSH));
    assert_eq!(v.verdict, "tilt");
    assert_eq!(v.strategy.as_deref(), Some("pivot"));
    assert!(v.by_rate);
    assert_eq!(
        v.rate_window_s,
        TiltSlideConfig::default().window_s,
        "a fast tilt: 0.1 s"
    );
    let latency = v.time_s - t_e;
    println!(
        "pc case: onset {t_e} s, verdict {:.3} s, latency {latency:.3} s, theta {:.4} rad",
        v.time_s, v.theta_h_rad
    );
    // Bound: one 0.1 s window plus one tick (module doc); the 0.2 s of issue 4 a fortiori.
    assert!(
        latency > 0.0 && latency <= 0.1 + DT + 1e-9,
        "latency {latency}"
    );
}

#[test]
fn tall_cupboard_grasped_high_tilts_and_the_height_term_matters() {
    // h = 1.2 m: a tilting object's hands move forward at 0.05 m/s while θ̇ is only
    // 0.042 rad/s. With the slide rate threshold scaled by h this is "tilt"...
    let (h, t_e) = (1.2, 0.755);
    let v = run(h, 5.0, tilting(h, t_e, V_PUSH));
    assert_eq!(v.verdict, "tilt");
    assert!(v.time_s - t_e <= 0.2, "latency {}", v.time_s - t_e);
    // ...while a detector told the grasp is at 1 cm calls it "slide" during the window's
    // ramp-up, before θ̇ passes β̇_th: at floor level (push.yaml) it takes only 0.01 θ̇_h of the
    // hands' 0.05 m/s away, and the grasp-level line would be 0.0031 m/s. The height is what
    // tells a tilt's hand motion from a slide's.
    let wrong = run(0.01, 5.0, tilting(h, t_e, V_PUSH));
    assert_eq!(wrong.verdict, "slide");
}

#[test]
fn drawer_slides() {
    let t_e = 0.807;
    let v = run(0.25, 5.0, |t| (V_PUSH * (t - t_e).max(0.0), 0.0));
    assert_eq!(v.verdict, "slide");
    assert_eq!(v.strategy.as_deref(), Some("push"));
    let latency = v.time_s - t_e;
    println!(
        "drawer: onset {t_e} s, verdict {:.3} s, latency {latency:.3} s",
        v.time_s
    );
    assert!(
        latency > 0.0 && latency <= 0.1 + DT + 1e-9,
        "latency {latency}"
    );
}

#[test]
fn an_object_that_does_not_move_is_still() {
    let v = run(0.4, 3.0, |_| (0.0, 0.0));
    assert_eq!(v.verdict, "still");
    assert!(v.strategy.is_none());
    assert!((v.time_s - 3.0).abs() < 1e-12);
}

#[test]
fn slow_creeping_tilt_is_caught_by_the_paper_thresholds() {
    // 0.003 rad/s is below β̇_th = 0.01 rad/s and below the long window's 0.004 rad/s, so the
    // rate patterns never fire; the displacement pattern (Sec. III-B 3) does when θ_h passes
    // θ_th, 58 s after the onset.
    let (h, t_e) = (0.4, 1.0);
    let v = run(h, 70.0, tilting(h, t_e, 0.003 * h));
    assert_eq!(v.verdict, "tilt");
    assert!(v.by_displacement && !v.by_rate);
    let t_cross = t_e + THETA_TH / 0.003;
    // Noise of 7e-5 rad at 0.003 rad/s shifts the crossing by at most 0.023 s, plus one tick.
    assert!(
        (v.time_s - t_cross).abs() <= 0.04 + DT + 1e-9,
        "{} vs {t_cross}",
        v.time_s
    );
}

/// The latest a slope test over `w` fires after a kink to a rate `s` above its threshold `q`:
/// the slope is s (3u² − 2u³) with u the window's fraction past the kink (`spo::slope_window`),
/// solved for u by bisection; plus one tick.
fn slope_latency_bound_s(w: f64, q_over_s: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let u = 0.5 * (lo + hi);
        if 3.0 * u * u - 2.0 * u * u * u > q_over_s {
            hi = u;
        } else {
            lo = u;
        }
    }
    hi * w + DT
}

#[test]
fn a_tilt_under_the_short_threshold_is_seen_over_the_long_window() {
    // An object whose tipping force is just under the push cap tips at a few mrad/s (issue 12,
    // sweep seed 2: 0.005-0.006 rad/s for 0.4 s). 0.006 rad/s never reaches β̇_th = 0.01 over
    // 0.1 s; over 0.2 s it passes 0.004 rad/s (spo::tilt_slide, "Two windows").
    let c = TiltSlideConfig::default();
    for (h, t_e) in [(0.78, 2.003), (0.92, 1.507)] {
        let rate = 0.006;
        let v = run(h, 10.0, tilting(h, t_e, rate * h));
        assert_eq!(v.verdict, "tilt", "h {h}");
        assert!(v.by_rate && !v.by_displacement);
        assert_eq!(v.rate_window_s, c.long_window_s);
        let latency = v.time_s - t_e;
        // Noise: 7e-5 rad uniform is σ 4e-5; the slope over 0.2 s (20 samples) has σ 1.6e-4
        // rad/s, 4 % of the threshold, which shifts u by under 0.02 (0.004 s).
        let bound = slope_latency_bound_s(c.long_window_s, c.betadot_th_long_rad_s / rate);
        println!("h {h}: latency {latency:.3} s, bound {bound:.3} s");
        assert!(
            latency > 0.0 && latency <= bound + 0.005,
            "latency {latency}"
        );
        assert!(latency <= 0.2);
    }
}

#[test]
fn a_slow_slide_is_seen_over_the_long_window_and_a_fast_one_over_the_short() {
    let c = TiltSlideConfig::default();
    // 2 mm/s at floor level: under ẋ_mrg = 3 mm/s, over the long window's 1.5 mm/s.
    let t_e = 1.004;
    let v = run(0.9, 10.0, |t| (0.002 * (t - t_e).max(0.0), 0.0));
    assert_eq!(v.verdict, "slide");
    assert_eq!(v.rate_window_s, c.long_window_s);
    let latency = v.time_s - t_e;
    // Noise on x: 2e-5 uniform, σ 1.2e-5 m; with h θ_h's the floor-level slope over 0.2 s has σ
    // 1.5e-4 m/s, 10 % of the threshold: u moves by under 0.05 (0.01 s).
    let bound = slope_latency_bound_s(c.long_window_s, c.xdot_mrg_long_m_s / 0.002);
    println!("slow slide: latency {latency:.3} s, bound {bound:.3} s");
    assert!(
        latency > 0.0 && latency <= bound + 0.01,
        "latency {latency}"
    );
    // The drawer's 0.05 m/s: the short window answers, as before the long one existed.
    let v = run(0.25, 5.0, |t| (V_PUSH * (t - 0.807).max(0.0), 0.0));
    assert_eq!(v.rate_window_s, c.window_s);
}

#[test]
fn bad_samples_are_errors() {
    let mut d =
        TiltSlideDetector::new(&set(), TiltSlideConfig::default(), thresholds(0.4)).unwrap();
    d.update(0.0, 0.3, 0.0).unwrap();
    assert!(d.update(-0.1, 0.3, 0.0).is_err());
    let e = d.update(0.1, f64::INFINITY, 0.0).expect_err("inf");
    assert!(e.message.contains("x_h"), "{e}");
    let bad = TiltSlideThresholds {
        grasp_height_m: 0.0,
        ..thresholds(0.4)
    };
    assert!(TiltSlideDetector::new(&set(), TiltSlideConfig::default(), bad).is_err());
}
