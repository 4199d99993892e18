//! Eq. (27) impedance: step response against the closed form, stability at the hrpsys gains.

use haul_behaviors::control::impedance::{
    AxisImpedance, HandImpedance, ImpedanceError, ImpedanceParams,
};
use haul_behaviors::robot_io::Wrench;
use nalgebra::{Isometry3, Vector3, Vector6};

/// Closed-form response of `M ë + D ė + K e = F` from rest, `F` constant.
fn closed_form(g: &AxisImpedance, force: f64, t: f64) -> f64 {
    let (m, d, k) = (g.mass, g.damping, g.stiffness);
    let disc = d * d - 4.0 * m * k;
    let e_inf = force / k;
    if disc > 0.0 {
        let s = disc.sqrt();
        let l1 = (-d + s) / (2.0 * m);
        let l2 = (-d - s) / (2.0 * m);
        e_inf * (1.0 + (l2 * (l1 * t).exp() - l1 * (l2 * t).exp()) / (l1 - l2))
    } else {
        let wn = (k / m).sqrt();
        let zeta = d / (2.0 * (k * m).sqrt());
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        e_inf * (1.0 - (-zeta * wn * t).exp() * ((wd * t).cos() + zeta * wn / wd * (wd * t).sin()))
    }
}

fn params_all(g: AxisImpedance, dt: f64) -> ImpedanceParams {
    ImpedanceParams {
        axes: [g; 6],
        dt_s: dt,
    }
}

/// Runs a force step of `force` on every axis for `duration` s and returns the largest gap to the
/// closed form on axis 0 and on axis 3.
fn max_gap(g: AxisImpedance, dt: f64, force: f64, duration: f64) -> f64 {
    let mut imp = HandImpedance::new(params_all(g, dt)).unwrap();
    let msr = Wrench {
        force: Vector3::repeat(force),
        torque: Vector3::repeat(force),
    };
    let zero = Wrench::default();
    let steps = (duration / dt).round() as usize;
    let mut gap: f64 = 0.0;
    for k in 1..=steps {
        let e = imp.step(&msr, &zero, &Vector6::zeros()).unwrap();
        let want = closed_form(&g, force, k as f64 * dt);
        for axis in [0, 3] {
            gap = gap.max((e[axis] - want).abs());
        }
    }
    gap
}

#[test]
fn step_response_matches_closed_form() {
    // Exact ZOH: for a held input the samples are the continuous solution; what remains is the
    // rounding of exp() (~1e-16 relative per step) accumulated over ≤ 4000 steps, so 1e-9 of
    // the final offset F/K is a wide but principled bound (eight orders above rounding,
    // twelve orders below the 1e-3 a first-order scheme would leave at T = 1 ms).
    for (g, dt) in [
        (AxisImpedance::TRANSLATION_DEFAULT, 0.001),
        (AxisImpedance::TRANSLATION_DEFAULT, 0.002),
        (AxisImpedance::ROTATION_DEFAULT, 0.001),
        (AxisImpedance::ROTATION_DEFAULT, 0.002),
        // Underdamped (zeta = 0.158) to exercise the oscillatory branch.
        (
            AxisImpedance {
                mass: 10.0,
                damping: 20.0,
                stiffness: 400.0,
            },
            0.001,
        ),
    ] {
        let force = 20.0;
        let gap = max_gap(g, dt, force, 4.0);
        assert!(
            gap <= 1e-9 * force / g.stiffness,
            "gains {g:?} dt {dt}: gap {gap:e}"
        );
    }
}

#[test]
fn stable_at_hrpsys_gains_with_the_expected_poles() {
    for g in [
        AxisImpedance::TRANSLATION_DEFAULT,
        AxisImpedance::ROTATION_DEFAULT,
    ] {
        // Slow continuous pole: (-D + sqrt(D^2 - 4MK)) / 2M = -2.254 s^-1 for both sets.
        let slow = (-g.damping + (g.damping * g.damping - 4.0 * g.mass * g.stiffness).sqrt())
            / (2.0 * g.mass);
        assert!((slow + 2.2540333).abs() < 1e-6, "slow pole {slow}");
        for dt in [0.001, 0.002] {
            let imp = HandImpedance::new(params_all(g, dt)).unwrap();
            for rho in imp.spectral_radius() {
                assert!(rho < 1.0, "unstable: {rho}");
                // Discrete poles are exp(λT); the radius is that of the slow pole
                // (rounding of a 2x2 eigenvalue: 1e-12).
                assert!((rho - (slow * dt).exp()).abs() < 1e-12, "rho {rho}");
            }
        }
    }
}

#[test]
fn pushing_target_moves_the_free_hand_into_the_object() {
    // f_trg = -60 N on x (the object would push the hand back); free hand reads 0.
    // Steady state of eq. (27): K e = f_msr - f_trg = +60 N -> e_x = 60/400 = 0.15 m forward.
    let mut imp = HandImpedance::new(ImpedanceParams::default()).unwrap();
    let trg = Wrench {
        force: Vector3::new(-60.0, 0.0, 0.0),
        torque: Vector3::zeros(),
    };
    for _ in 0..10_000 {
        imp.step(&Wrench::default(), &trg, &Vector6::zeros())
            .unwrap();
    }
    // After 10 s the slow mode (2.254 s^-1) has decayed by exp(-22.5) < 1e-9 of 0.15 m.
    let e = imp.offset();
    assert!((e[0] - 0.15).abs() < 1e-9, "offset {e}");
    assert!(e.rows(1, 5).norm() < 1e-12);
    let pose = imp.apply_offset(&Isometry3::translation(0.4, 0.1, 1.0));
    assert!((pose.translation.vector - Vector3::new(0.55, 0.1, 1.0)).norm() < 1e-9);
}

#[test]
fn bad_gains_and_inputs_are_errors() {
    let mut p = ImpedanceParams::default();
    p.axes[4].mass = 0.0;
    assert!(matches!(
        HandImpedance::new(p),
        Err(ImpedanceError::BadGains { axis: 4, .. })
    ));
    let p = ImpedanceParams {
        dt_s: -1.0,
        ..ImpedanceParams::default()
    };
    assert!(matches!(
        HandImpedance::new(p),
        Err(ImpedanceError::BadPeriod { .. })
    ));
    let mut imp = HandImpedance::new(ImpedanceParams::default()).unwrap();
    let nan = Wrench {
        force: Vector3::new(f64::NAN, 0.0, 0.0),
        torque: Vector3::zeros(),
    };
    assert_eq!(
        imp.step(&nan, &Wrench::default(), &Vector6::zeros()),
        Err(ImpedanceError::NonFiniteInput { what: "f_msr" })
    );
    assert_eq!(imp.offset(), Vector6::zeros());
}
