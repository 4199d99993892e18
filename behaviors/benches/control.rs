//! Per-period cost of the controller services of issue 3 (services 3-8), alone and chained as
//! one control period would run them for two hands.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use haul_behaviors::control::force_estimator::{ForceEstimator, ForceEstimatorParams};
use haul_behaviors::control::force_limit::hand_force_limit;
use haul_behaviors::control::impedance::{HandImpedance, ImpedanceParams};
use haul_behaviors::control::motion_error::{MotionErrorDetector, MotionErrorParams};
use haul_behaviors::control::preview_control::{PreviewController, PreviewParams};
use haul_behaviors::control::tilt_slide_threshold::{TiltSlideParams, TiltSlideThresholds};
use haul_behaviors::control::zmp_modification::{HandWrench, ZmpModifier};
use haul_behaviors::robot_io::Wrench;
use nalgebra::{
    DMatrix, DVector, Isometry3, Translation3, UnitQuaternion, Vector2, Vector3, Vector6,
};

/// Everything one period needs, built once.
struct Services {
    impedance: [HandImpedance; 2],
    estimator: [ForceEstimator; 2],
    zmp: ZmpModifier,
    preview: PreviewController,
    window: Vec<Vector2<f64>>,
    motion: MotionErrorDetector,
    jacobian: DMatrix<f64>,
    tau0: DVector<f64>,
    tau_max: DVector<f64>,
    r6: DVector<f64>,
    thresholds: TiltSlideThresholds,
    hands: [Isometry3<f64>; 2],
    events: Vec<haul_behaviors::control::motion_error::MotionEvent>,
}

fn services(dt: f64) -> Services {
    let hands = [
        Isometry3::from_parts(
            Translation3::new(0.45, 0.25, 0.8),
            UnitQuaternion::identity(),
        ),
        Isometry3::from_parts(
            Translation3::new(0.45, -0.25, 0.8),
            UnitQuaternion::identity(),
        ),
    ];
    let imp = ImpedanceParams {
        dt_s: dt,
        ..ImpedanceParams::default()
    };
    let est = || ForceEstimator::new(ForceEstimatorParams::default(), Vector3::zeros()).unwrap();
    let preview = PreviewController::new(
        PreviewParams {
            dt_s: dt,
            ..PreviewParams::default()
        },
        Vector2::zeros(),
    )
    .unwrap();
    let n = preview.reference_len();
    // A 6 x 7 arm Jacobian with generic entries (HRP-2 arms have 7 joints with the gripper).
    let jacobian = DMatrix::from_fn(6, 7, |i, j| ((i * 7 + j) as f64 * 0.37).sin() * 0.4);
    let mut r6 = DVector::zeros(6);
    r6[2] = -1.0;
    Services {
        impedance: [
            HandImpedance::new(imp).unwrap(),
            HandImpedance::new(imp).unwrap(),
        ],
        estimator: [est(), est()],
        zmp: ZmpModifier::new(58.0).unwrap(),
        preview,
        window: vec![Vector2::new(0.01, 0.0); n],
        motion: MotionErrorDetector::new(MotionErrorParams::default(), 0.0, &hands, [true, true])
            .unwrap(),
        jacobian,
        tau0: DVector::from_element(7, 2.0),
        tau_max: DVector::from_element(7, 60.0),
        r6,
        thresholds: TiltSlideThresholds::new(&TiltSlideParams::default(), 0.4).unwrap(),
        hands,
        events: Vec::with_capacity(8),
    }
}

/// One control period of services 3-8 for two hands.
fn period(s: &mut Services, k: u64, dt: f64) -> f64 {
    let t = k as f64 * dt;
    let msr = Wrench {
        force: Vector3::new(-18.0, 0.5, -3.0),
        torque: Vector3::new(0.1, -0.2, 0.0),
    };
    let trg = Wrench {
        force: Vector3::new(-20.0, 0.0, 0.0),
        torque: Vector3::zeros(),
    };
    let dir = Vector3::new(-1.0, 0.0, 0.0);
    let mut hw = [HandWrench::default(); 2];
    for (i, hand) in hw.iter_mut().enumerate() {
        s.estimator[i].update(t, &msr.force, &dir).unwrap();
        let f_trg = Wrench {
            force: s.estimator[i].target_n(),
            torque: trg.torque,
        };
        s.impedance[i]
            .step(&msr, &f_trg, &Vector6::zeros())
            .unwrap();
        *hand = HandWrench {
            point_m: s.hands[i].translation.vector,
            wrench: f_trg,
        };
    }
    // Newest preview sample enters the window modified (queue shift, as hrpsys does).
    let newest = s
        .zmp
        .modified_zmp_reference(&Vector2::zeros(), &hw)
        .unwrap();
    s.window.rotate_left(1);
    if let Some(last) = s.window.last_mut() {
        *last = newest;
    }
    let state = s.preview.step(&s.window).unwrap();
    let forces = [msr.force, msr.force];
    s.events.clear();
    s.motion
        .update(t, &s.hands, &forces, &Isometry3::identity(), &mut s.events)
        .unwrap();
    let lim = hand_force_limit(&s.jacobian, &s.tau0, &s.tau_max, &s.r6).unwrap();
    let v = s.thresholds.classify(0.01, 0.02).unwrap();
    state.com_m.x + lim.max_force_n + v as u8 as f64
}

fn bench(c: &mut Criterion) {
    for dt in [0.001, 0.002] {
        let mut s = services(dt);
        let mut k = 0u64;
        c.bench_function(&format!("control period, services 3-8, dt {dt} s"), |b| {
            b.iter(|| {
                k += 1;
                black_box(period(&mut s, k, dt))
            })
        });
    }
    let mut s = services(0.001);
    let z = Vector6::zeros();
    let w = Wrench {
        force: Vector3::new(-18.0, 0.5, -3.0),
        torque: Vector3::zeros(),
    };
    c.bench_function("impedance step (one hand)", |b| {
        b.iter(|| {
            black_box(
                s.impedance[0]
                    .step(black_box(&w), &Wrench::default(), &z)
                    .unwrap(),
            )
        })
    });
    let window = s.window.clone();
    c.bench_function("preview step (dt 1 ms, N = 1600)", |b| {
        b.iter(|| black_box(s.preview.step(black_box(&window)).unwrap()))
    });
    c.bench_function("force limit (6 x 7)", |b| {
        b.iter(|| {
            black_box(hand_force_limit(black_box(&s.jacobian), &s.tau0, &s.tau_max, &s.r6).unwrap())
        })
    });
    c.bench_function("preview gains (dt 5 ms, Riccati)", |b| {
        b.iter(|| {
            black_box(
                haul_behaviors::control::preview_control::PreviewGains::compute(
                    &PreviewParams::default(),
                )
                .unwrap(),
            )
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
