//! The CoM–ZMP regulator (`control::gait::zmp_feedback`): its sign, its leak and its cap.

use haul_behaviors::control::gait::{ZmpFeedback, ZmpFeedbackParams};
use nalgebra::Vector2;

const DT: f64 = 0.001;

fn on() -> ZmpFeedback {
    ZmpFeedback::new(ZmpFeedbackParams {
        on: true,
        ..ZmpFeedbackParams::default()
    })
}

#[test]
fn a_zmp_ahead_of_its_reference_moves_the_com_command_forward_and_settles() {
    // δ̇ = k_p e − k_x δ with a constant error e: δ → k_p e / k_x with time constant 1 / k_x.
    let mut f = on();
    let p = *f.params();
    let (zmp_ref, e) = (Vector2::new(0.3, 0.1), Vector2::new(0.008, -0.004));
    let mut d = Vector2::zeros();
    for _ in 0..(5.0 / p.k_com_per_s / DT) as usize {
        d = f.update(DT, Some(zmp_ref + e), &zmp_ref);
    }
    let settled = e * (p.k_zmp_per_s / p.k_com_per_s);
    // After five time constants, within e^-5 of the settled value (plus Euler's O(dt) error).
    assert!(
        (d - settled).norm() <= 0.01 * settled.norm(),
        "{d} vs {settled}"
    );
    assert!(d.x > 0.0 && d.y < 0.0, "same sign as the error: {d}");
    // No load on the feet (no measured ZMP): the offset only decays back to the plan.
    for _ in 0..(5.0 / p.k_com_per_s / DT) as usize {
        d = f.update(DT, None, &zmp_ref);
    }
    assert!(d.norm() <= 0.01 * settled.norm(), "{d}");
}

#[test]
fn the_offset_is_capped_and_off_means_the_plan() {
    let mut f = on();
    let cap = f.params().max_offset_m;
    let zmp_ref = Vector2::zeros();
    for _ in 0..5000 {
        f.update(DT, Some(Vector2::new(1.0, -1.0)), &zmp_ref);
    }
    assert_eq!(f.offset_m(), Vector2::new(cap, -cap));
    assert!(ZmpFeedbackParams::default().on, "on by default");
    let mut off = ZmpFeedback::new(ZmpFeedbackParams {
        on: false,
        ..ZmpFeedbackParams::default()
    });
    assert_eq!(
        off.update(DT, Some(Vector2::new(0.05, 0.0)), &zmp_ref),
        Vector2::zeros()
    );
}
