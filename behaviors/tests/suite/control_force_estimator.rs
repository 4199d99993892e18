//! Eq. (29) estimator: geometric convergence with the expected time constant.

use haul_behaviors::control::force_estimator::{
    ForceEstimator, ForceEstimatorError, ForceEstimatorParams,
};
use nalgebra::Vector3;

#[test]
fn converges_with_the_closed_form_geometric_series() {
    let params = ForceEstimatorParams::default(); // K_u = 0.02 every 0.02 s
    // tau = -T / ln(1 - K) = 0.02 / 0.020203 = 0.98997 s (FACTS.md: "about 1 s").
    let tau = params.time_constant_s();
    assert!((tau - 0.98997).abs() < 1e-5, "tau {tau}");

    let measured = Vector3::new(-40.0, 5.0, -30.0);
    let r = Vector3::new(-1.0, 0.0, 0.0);
    let start = Vector3::new(-10.0, 0.0, -12.0);
    let mut est = ForceEstimator::new(params, start).unwrap();
    let dt = 0.001;
    let mut at_tau = None;
    for k in 0..=3000 {
        let t = k as f64 * dt;
        est.update(t, &measured, &r).unwrap();
        let j = est.updates() as i32;
        // Closed form after j updates: e_j = (1 - K)^j e_0 along r, nothing across r.
        // f_x(j) = -40 + (start_x - (-40)) (1 - K)^j = -40 + 30 (1 - K)^j.
        let want_x = -40.0 + 30.0 * (1.0 - params.gain).powi(j);
        let got = est.target_n();
        // A few dozen multiply-adds on O(10) numbers: 1e-12 N.
        assert!(
            (got.x - want_x).abs() < 1e-12,
            "t {t}: {} vs {want_x}",
            got.x
        );
        assert_eq!(got.y, 0.0);
        assert_eq!(got.z, -12.0);
        if at_tau.is_none() && t >= tau {
            at_tau = Some((t, got.x));
        }
    }
    // Updates at 0, 0.02, ..., 3.0 s: 151 of them.
    assert_eq!(est.updates(), 151);
    // After one time constant the error along r has fallen to e^-1 of its start, within the
    // quantisation of one update period (the error drops by K = 2 % per update).
    let (_, x) = at_tau.unwrap();
    let frac = (x - -40.0).abs() / 30.0;
    assert!(
        (frac - (-1.0_f64).exp()).abs() < 0.02 * (-1.0_f64).exp() + 1e-9,
        "frac {frac}"
    );
}

#[test]
fn updates_only_on_the_period_grid() {
    let params = ForceEstimatorParams {
        gain: 0.5,
        period_s: 0.02,
    };
    let mut est = ForceEstimator::new(params, Vector3::zeros()).unwrap();
    let f = Vector3::new(0.0, 0.0, 8.0);
    let z = Vector3::z();
    assert!(est.update(1.0, &f, &z).unwrap());
    assert!(!est.update(1.01, &f, &z).unwrap());
    assert!(est.update(1.02, &f, &z).unwrap());
    // A long gap updates once, then the grid resumes after it.
    assert!(est.update(1.5, &f, &z).unwrap());
    assert!(!est.update(1.51, &f, &z).unwrap());
    assert!(est.update(1.52, &f, &z).unwrap());
    assert_eq!(est.updates(), 4);
    // 8 * (1 - 0.5^4) = 7.5
    assert!((est.target_n().z - 7.5).abs() < 1e-12);
}

#[test]
fn bad_inputs_are_errors() {
    assert!(matches!(
        ForceEstimator::new(
            ForceEstimatorParams {
                gain: 1.5,
                period_s: 0.02
            },
            Vector3::zeros()
        ),
        Err(ForceEstimatorError::BadParameter { what: "gain", .. })
    ));
    let mut est = ForceEstimator::new(ForceEstimatorParams::default(), Vector3::zeros()).unwrap();
    assert_eq!(
        est.update(0.0, &Vector3::x(), &Vector3::zeros()),
        Err(ForceEstimatorError::ZeroDirection)
    );
    est.update(1.0, &Vector3::x(), &Vector3::x()).unwrap();
    assert!(matches!(
        est.update(0.5, &Vector3::x(), &Vector3::x()),
        Err(ForceEstimatorError::TimeWentBackwards { .. })
    ));
}
