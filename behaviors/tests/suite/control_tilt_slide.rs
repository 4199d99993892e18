//! Eqs. (17)-(20) thresholds on the paper's numbers, printed and corrected forms.

use haul_behaviors::control::tilt_slide_threshold::{
    ThresholdForm, TiltSlideError, TiltSlideParams, TiltSlideThresholds, TiltSlideVerdict,
    tilting_hand_displacement_m,
};

fn params(form: ThresholdForm) -> TiltSlideParams {
    TiltSlideParams {
        form,
        ..TiltSlideParams::default()
    }
}

/// Pushes quasi-statically along a trajectory `theta -> (x_h, theta_h)` until a verdict.
fn run(th: &TiltSlideThresholds, traj: impl Fn(f64) -> (f64, f64)) -> TiltSlideVerdict {
    for k in 0..=4000 {
        let (x, theta) = traj(k as f64 * 1e-4);
        let v = th.classify(x, theta).unwrap();
        if v != TiltSlideVerdict::Undecided {
            return v;
        }
    }
    TiltSlideVerdict::Undecided
}

#[test]
fn thresholds_on_the_paper_numbers() {
    // x_mrg = 25 mm, theta_mrg = 0.025, theta_th = 0.175 (Sec. III-D), h = 0.4 m.
    let p = TiltSlideThresholds::new(&params(ThresholdForm::Printed), 0.4).unwrap();
    assert!((p.x_threshold_m - 0.055).abs() < 1e-15, "{p:?}");
    let c = TiltSlideThresholds::new(&params(ThresholdForm::Corrected), 0.4).unwrap();
    assert!((c.x_threshold_m - 0.105).abs() < 1e-15, "{c:?}");
    // The printed threshold sits on the tilt line theta_th h exactly at h = x_mrg/theta_mrg = 1 m.
    let p1 = TiltSlideThresholds::new(&params(ThresholdForm::Printed), 1.0).unwrap();
    assert!((p1.x_threshold_m - 0.175).abs() < 1e-15);
}

#[test]
fn tilting_pc_is_tilt_with_the_corrected_form_and_slide_with_the_printed_one() {
    // A PC-like case tilting about its front edge, grasped at h = 0.3 .. 0.5 m, l = 0.2 m behind
    // the edge: x_h follows eq. (18) exactly, theta_h is the tilt.
    for h in [0.3, 0.4, 0.5] {
        let tilt = |theta: f64| (tilting_hand_displacement_m(0.2, h, theta), theta);
        let corr = TiltSlideThresholds::new(&params(ThresholdForm::Corrected), h).unwrap();
        assert_eq!(run(&corr, tilt), TiltSlideVerdict::Tilt, "corrected, h {h}");
        let printed = TiltSlideThresholds::new(&params(ThresholdForm::Printed), h).unwrap();
        assert_eq!(
            run(&printed, tilt),
            TiltSlideVerdict::Slide,
            "printed, h {h}"
        );
    }
    // Above h = 1 m the printed form classifies a tilting object correctly too.
    let h = 1.2;
    let tilt = |theta: f64| (theta * h, theta);
    let printed = TiltSlideThresholds::new(&params(ThresholdForm::Printed), h).unwrap();
    assert_eq!(run(&printed, tilt), TiltSlideVerdict::Tilt);
}

#[test]
fn sliding_drawer_is_slide_with_both_forms() {
    // A drawer grasped at h = 0.4 m slides: x_h grows, the hands pitch at most 0.01 rad
    // (compliance), far below theta_th.
    for form in [ThresholdForm::Printed, ThresholdForm::Corrected] {
        let th = TiltSlideThresholds::new(&params(form), 0.4).unwrap();
        let slide = |s: f64| (s * 0.5, 0.01 * (s * 10.0).min(1.0));
        assert_eq!(run(&th, slide), TiltSlideVerdict::Slide, "{form:?}");
    }
}

#[test]
fn exact_eq18_matches_small_angle_form_and_errors() {
    // l (1 - cos t) + h sin t vs t h: difference l t^2/2 + O(h t^3) -> at t = 0.175, l = 0.2,
    // h = 0.4: 0.2 * 0.0153 + ... = 2.7 mm, below x_mrg = 25 mm (which is what the margin covers).
    let exact = tilting_hand_displacement_m(0.2, 0.4, 0.175);
    let approx = 0.175 * 0.4;
    assert!(
        (exact - approx) > 0.0 && (exact - approx) < 0.004,
        "{exact} vs {approx}"
    );
    assert!(matches!(
        TiltSlideThresholds::new(&TiltSlideParams::default(), 0.0),
        Err(TiltSlideError::BadHeight { .. })
    ));
    let th = TiltSlideThresholds::new(&TiltSlideParams::default(), 0.4).unwrap();
    assert_eq!(
        th.classify(f64::NAN, 0.0),
        Err(TiltSlideError::NonFiniteMeasurement)
    );
}
