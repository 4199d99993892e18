//! Preview control: Riccati solution, ZMP tracking of a step, steady state.

use haul_behaviors::control::preview_control::{
    PreviewController, PreviewError, PreviewGains, PreviewParams,
};
use nalgebra::{Matrix3, Matrix4, RowVector3, Vector2, Vector3, Vector4};

/// Reference stepping by 0.1 m (x) and 0.05 m (y) at t = 1 s, for `n` samples from sample `k`.
fn reference(k: usize, n: usize, dt: f64) -> Vec<Vector2<f64>> {
    (k..k + n)
        .map(|i| {
            if i as f64 * dt >= 1.0 - 1e-9 {
                Vector2::new(0.1, 0.05)
            } else {
                Vector2::zeros()
            }
        })
        .collect()
}

#[test]
fn riccati_converges_with_small_residual() {
    for dt in [0.001, 0.002, 0.005] {
        let params = PreviewParams {
            dt_s: dt,
            ..PreviewParams::default()
        };
        let g = PreviewGains::compute(&params).unwrap();
        assert!(
            g.riccati_residual <= 1e-12,
            "dt {dt}: residual {:e}",
            g.riccati_residual
        );
        assert_eq!(g.horizon(), (1.6 / dt).round() as usize);
        // Preview gains decay over the window: the last one is a small fraction of the first
        // (the window is long compared with the closed-loop time constant, ~0.3 s).
        let first = g.preview[0].abs();
        let last = g.preview.last().unwrap().abs();
        assert!(last < 1e-2 * first, "dt {dt}: {last} vs {first}");
        // Independent check of the Riccati equation on the augmented system (rebuilt here from
        // the cart-table model): RHS(P) - P relative to max |P|. 1e-11 leaves two decades over
        // the solver's own stopping rule (1e-13) for rounding in this re-computation.
        let (zc, grav) = (params.com_height_m, params.gravity_m_s2);
        let a = Matrix3::new(1.0, dt, dt * dt / 2.0, 0.0, 1.0, dt, 0.0, 0.0, 1.0);
        let b = Vector3::new(dt.powi(3) / 6.0, dt * dt / 2.0, dt);
        let c = RowVector3::new(1.0, 0.0, -zc / grav);
        let mut at = Matrix4::zeros();
        at[(0, 0)] = 1.0;
        at.fixed_view_mut::<1, 3>(0, 1).copy_from(&(c * a));
        at.fixed_view_mut::<3, 3>(1, 1).copy_from(&a);
        let bt = Vector4::new((c * b)[0], b[0], b[1], b[2]);
        let mut qt = Matrix4::zeros();
        qt[(0, 0)] = params.q;
        let p = g.riccati_solution;
        let pb = p * bt;
        let atpb = at.transpose() * pb;
        let rhs = qt + at.transpose() * p * at - atpb * atpb.transpose() / (params.r + bt.dot(&pb));
        let scale = p.abs().max();
        assert!((rhs - p).abs().max() <= 1e-11 * scale, "dt {dt}");
        assert!(
            (p - p.transpose()).abs().max() <= 1e-11 * scale,
            "P not symmetric"
        );
        // The closed loop A~ - B~ K is stable.
        let k = (bt.transpose() * p * at) / (params.r + bt.dot(&pb));
        let ac = at - bt * k;
        let rho = ac
            .complex_eigenvalues()
            .iter()
            .fold(0.0_f64, |m, e| m.max(e.norm()));
        assert!(rho < 1.0, "dt {dt}: closed-loop spectral radius {rho}");
        assert!((k[0] - g.integral).abs() <= 1e-9 * g.integral.abs());
    }
}

#[test]
fn zmp_settles_within_5mm_after_a_step() {
    for dt in [0.005, 0.002] {
        let params = PreviewParams {
            dt_s: dt,
            ..PreviewParams::default()
        };
        let mut ctl = PreviewController::new(params, Vector2::zeros()).unwrap();
        let n = ctl.reference_len();
        let steps = (4.0 / dt).round() as usize;
        let mut worst_after_settle: f64 = 0.0;
        for k in 0..steps {
            let r = reference(k, n, dt);
            let s = ctl.step(&r).unwrap();
            let t = (k + 1) as f64 * dt;
            // Settled within 5 mm from 0.1 s after the step at t = 1 s on (measured: the error
            // falls below 5 mm about 15 ms after the step at dt = 5 ms and 8 ms at 2 ms, and the
            // largest later excursion is 3.5 mm, the dip before the next step, absent here).
            if t >= 1.1 {
                let err = s.zmp_m - reference(k + 1, 1, dt)[0];
                worst_after_settle = worst_after_settle.max(err.abs().max());
            }
        }
        assert!(worst_after_settle < 0.005, "dt {dt}: {worst_after_settle}");
        let s = ctl.state();
        // At rest after 3 s the CoM sits over the ZMP: 1 mm covers the residual motion.
        assert!(
            (s.com_m - Vector2::new(0.1, 0.05)).abs().max() < 1e-3,
            "{:?}",
            s
        );
    }
}

#[test]
fn com_starts_moving_before_the_step() {
    // The preview: the CoM moves before the ZMP reference does (the point of preview control).
    let params = PreviewParams::default();
    let dt = params.dt_s;
    let mut ctl = PreviewController::new(params, Vector2::zeros()).unwrap();
    let n = ctl.reference_len();
    let mut com_at_step = 0.0;
    for k in 0..(1.0 / dt).round() as usize {
        com_at_step = ctl.step(&reference(k, n, dt)).unwrap().com_m.x;
    }
    // The cart-table ZMP dips first (negative), while the CoM already heads towards 0.1 m.
    assert!(com_at_step > 0.005, "com {com_at_step}");
}

#[test]
fn bad_parameters_and_references_are_errors() {
    let p = PreviewParams {
        r: 0.0,
        ..PreviewParams::default()
    };
    assert!(matches!(
        PreviewGains::compute(&p),
        Err(PreviewError::BadParameter { what: "r", .. })
    ));
    let p = PreviewParams {
        riccati_max_iterations: 3,
        ..PreviewParams::default()
    };
    assert!(matches!(
        PreviewGains::compute(&p),
        Err(PreviewError::RiccatiNotConverged { .. })
    ));
    let mut ctl = PreviewController::new(PreviewParams::default(), Vector2::zeros()).unwrap();
    assert_eq!(ctl.step(&[]), Err(PreviewError::EmptyReference));
    let bad = [Vector2::zeros(), Vector2::new(f64::NAN, 0.0)];
    assert_eq!(
        ctl.step(&bad),
        Err(PreviewError::NonFiniteReference { index: 1 })
    );
}

#[test]
fn a_short_reference_holds_its_last_sample() {
    // Giving 10 samples must act exactly like giving the full window with the last one
    // repeated (same arithmetic up to summation order: 1e-12 m).
    let params = PreviewParams::default();
    let mut short = PreviewController::new(params, Vector2::zeros()).unwrap();
    let mut full = short.clone();
    let n = full.reference_len();
    let mut r: Vec<Vector2<f64>> = (0..10)
        .map(|i| Vector2::new(0.01 * i as f64, 0.0))
        .collect();
    for _ in 0..50 {
        let a = short.step(&r).unwrap();
        let mut padded = r.clone();
        padded.resize(n, *r.last().unwrap());
        let b = full.step(&padded).unwrap();
        assert!((a.com_m - b.com_m).norm() < 1e-12 && (a.zmp_m - b.zmp_m).norm() < 1e-12);
        r.rotate_left(1);
    }
}

/// `ControllerConfig::force_ramp_lead_s` starts a planned force ramp 1.0 s after its request,
/// not a whole 1.6 s window: the preview gains beyond 1.0 s carry under 3% of their summed
/// magnitude, so preview control has seen almost all of what matters before the ramp begins.
#[test]
fn preview_gains_beyond_the_force_ramp_lead_are_negligible() {
    let lead_s = haul_behaviors::control::controller::ControllerConfig::default().force_ramp_lead_s;
    for dt in [0.001, 0.005] {
        let params = PreviewParams {
            dt_s: dt,
            ..PreviewParams::default()
        };
        let g = PreviewGains::compute(&params).unwrap();
        let total: f64 = g.preview.iter().map(|f| f.abs()).sum();
        let skip = (lead_s / dt).round() as usize;
        let beyond: f64 = g.preview.iter().skip(skip).map(|f| f.abs()).sum();
        println!(
            "dt {dt} s: {:.2}% of |f_j| beyond {lead_s} s",
            100.0 * beyond / total
        );
        assert!(beyond / total < 0.03, "{:.3}", beyond / total);
    }
}
