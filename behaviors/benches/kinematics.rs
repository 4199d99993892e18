//! Cost of the robot model and the whole-body IK on the project's 30-DoF HRP-2 (issue 3):
//! forward kinematics + CoM + CoM Jacobian + the four frame Jacobians the IK uses (target
//! <= 3 us), one whole-body IK step (one control period), and, for the choice of method, the
//! same step posed as a QP and solved by clarabel (the alternative).

use std::hint::black_box;
use std::sync::Arc;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use criterion::{Criterion, criterion_group, criterion_main};
use haul_behaviors::control::whole_body_ik::{HandTarget, IkConfig, IkTargets, WholeBodyIk};
use haul_behaviors::model::{BaseEstimator, KinematicState, RobotModel};
use nalgebra::{DMatrix, DVector, Isometry3, Matrix6xX, Translation3, UnitQuaternion, Vector2};

fn model() -> Arc<RobotModel> {
    let path = format!("{}/../robots/hrp2/hrp2.urdf", env!("CARGO_MANIFEST_DIR"));
    Arc::new(RobotModel::from_urdf_file(path).expect("hrp2.urdf parses"))
}

/// Half-sitting of /work/shared/hrp2/FACTS.md, slightly perturbed so no joint sits at zero.
fn posture(m: &RobotModel) -> Vec<f64> {
    let mut q = vec![0.0; m.dof()];
    for leg in ["RLEG", "LLEG"] {
        for (i, v) in [0.0, 0.0, -0.4538, 0.8727, -0.4189, 0.0].iter().enumerate() {
            q[m.joint_index(&format!("{leg}_JOINT{i}")).unwrap()] = *v;
        }
    }
    for (i, v) in [0.2618, -0.1745, 0.0, -std::f64::consts::FRAC_PI_6, 0.0, 0.0]
        .iter()
        .enumerate()
    {
        q[m.joint_index(&format!("RARM_JOINT{i}")).unwrap()] = *v;
        q[m.joint_index(&format!("LARM_JOINT{i}")).unwrap()] = if i == 1 { -v } else { *v };
    }
    for (i, v) in q.iter_mut().enumerate() {
        *v += 0.01 * (i as f64).sin();
    }
    q
}

fn bench_kinematics(c: &mut Criterion) {
    let m = model();
    let q = posture(&m);
    let base = Isometry3::from_parts(
        Translation3::new(0.0, 0.0, 0.65),
        UnitQuaternion::from_euler_angles(0.01, 0.02, 0.03),
    );
    let mut s = KinematicState::new(m.clone());
    let frames = ["LARM_GRASP", "RARM_GRASP", "LLEG_FT", "RLEG_FT"].map(|f| m.frame_id(f).unwrap());
    let mut jacs: Vec<Matrix6xX<f64>> = (0..4).map(|_| Matrix6xX::zeros(m.nv())).collect();
    c.bench_function("fk_com_comjac", |b| {
        b.iter(|| {
            s.update(black_box(&base), black_box(&q)).unwrap();
            black_box(s.com());
        })
    });
    c.bench_function("fk_com_comjac_4_frame_jacobians", |b| {
        b.iter(|| {
            s.update(black_box(&base), black_box(&q)).unwrap();
            for (f, j) in frames.iter().zip(jacs.iter_mut()) {
                s.frame_jacobian_into(*f, j).unwrap();
            }
            black_box(s.com_jacobian());
            black_box(&jacs);
        })
    });
}

fn bench_ik(c: &mut Criterion) {
    let m = model();
    let q = posture(&m);
    let mut est = BaseEstimator::new(m.clone(), "IMU", ["LLEG_FT", "RLEG_FT"]).unwrap();
    let base = est.start(&q, &UnitQuaternion::identity()).unwrap();
    let mut ik = WholeBodyIk::new(m.clone(), IkConfig::hrp2()).unwrap();
    ik.reset(&base, &q).unwrap();
    let feet = [
        ik.kinematics().pose_of("LLEG_FT").unwrap(),
        ik.kinematics().pose_of("RLEG_FT").unwrap(),
    ];
    let r = UnitQuaternion::from_euler_angles(0.0, -std::f64::consts::FRAC_PI_2, 0.0);
    let hand = |y: f64| {
        Some(HandTarget::new(Isometry3::from_parts(
            Translation3::new(0.35, y, 0.75),
            r,
        )))
    };
    let targets = IkTargets {
        hands: [hand(0.25), hand(-0.25)],
        feet,
        com_xy_m: Vector2::new(0.015, 0.0),
    };
    // Each iteration restarts from the same state (reset = one FK evaluation, the cost of
    // `fk_com_comjac`) so every measured step does the same work: a step far from the target,
    // velocity-limited, as at the start of a motion.
    c.bench_function("whole_body_ik_reset_and_step", |b| {
        b.iter(|| {
            ik.reset(&base, &q).unwrap();
            black_box(ik.step(black_box(&targets), 0.002).unwrap());
        })
    });
}

/// Dense to compressed-sparse-column, dropping exact zeros (and, if `upper`, the lower triangle).
fn csc(m: &DMatrix<f64>, upper: bool) -> CscMatrix<f64> {
    let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            if m[(i, j)] != 0.0 && (!upper || i <= j) {
                rowval.push(i);
                nzval.push(m[(i, j)]);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(m.nrows(), m.ncols(), colptr, rowval, nzval)
}

/// The IK step of `whole_body_ik_reset_and_step` as a QP: minimise
/// |J2 dx - e2|^2 + l2^2 |dx|^2 subject to J1 dx = e1 (feet, CoM) and the joint box
/// lo <= dq <= hi (position and velocity limits for dt = 2 ms). Built from the public model
/// API with the same tasks and weights as `IkConfig::hrp2()`.
fn bench_qp(c: &mut Criterion) {
    let m = model();
    let q = posture(&m);
    let mut est = BaseEstimator::new(m.clone(), "IMU", ["LLEG_FT", "RLEG_FT"]).unwrap();
    let base = est.start(&q, &UnitQuaternion::identity()).unwrap();
    let mut s = KinematicState::new(m.clone());
    s.update(&base, &q).unwrap();
    let nv = m.nv();
    let (mut j1, mut e1) = (DMatrix::zeros(14, nv), DVector::zeros(14));
    for (k, f) in ["LLEG_FT", "RLEG_FT"].iter().enumerate() {
        j1.rows_mut(6 * k, 6)
            .copy_from(&s.frame_jacobian(m.frame_id(f).unwrap()).unwrap());
    }
    j1.rows_mut(12, 2).copy_from(&s.com_jacobian().rows(0, 2));
    e1[12] = 0.015 - s.com().x;
    e1[13] = -s.com().y;
    let r = UnitQuaternion::from_euler_angles(0.0, -std::f64::consts::FRAC_PI_2, 0.0);
    let (mut j2, mut e2) = (DMatrix::zeros(12, nv), DVector::zeros(12));
    for (k, (f, y)) in [("LARM_GRASP", 0.25), ("RARM_GRASP", -0.25)]
        .iter()
        .enumerate()
    {
        let id = m.frame_id(f).unwrap();
        let jac = s.frame_jacobian(id).unwrap();
        let pose = s.frame_pose(id).unwrap();
        let dp = (Translation3::new(0.35, *y, 0.75).vector - pose.translation.vector)
            .cap_magnitude(0.02);
        let dw = (r * pose.rotation.inverse())
            .scaled_axis()
            .cap_magnitude(0.1);
        for row in 0..6 {
            let w = if row < 3 { 1.0 } else { 0.5 };
            j2.row_mut(6 * k + row).copy_from(&(jac.row(row) * w));
            e2[6 * k + row] = w * if row < 3 { dp[row] } else { dw[row - 3] };
        }
    }
    let l2 = 0.05;
    let p = (j2.transpose() * &j2 + DMatrix::identity(nv, nv) * (l2 * l2)) * 2.0;
    let lin = -(j2.transpose() * &e2) * 2.0;
    let n = m.dof();
    let mut a = DMatrix::zeros(14 + 2 * n, nv);
    let mut b = DVector::zeros(14 + 2 * n);
    a.rows_mut(0, 14).copy_from(&j1);
    b.rows_mut(0, 14).copy_from(&e1);
    for (i, jnt) in m.joints().iter().enumerate() {
        let v = jnt.velocity * 0.002;
        a[(14 + i, 6 + i)] = 1.0;
        b[14 + i] = (jnt.upper - q[i]).min(v);
        a[(14 + n + i, 6 + i)] = -1.0;
        b[14 + n + i] = -((jnt.lower - q[i]).max(-v));
    }
    let cones = [
        SupportedConeT::ZeroConeT(14),
        SupportedConeT::NonnegativeConeT(2 * n),
    ];
    let solve = || {
        let settings = DefaultSettings {
            verbose: false,
            ..DefaultSettings::default()
        };
        let mut solver = DefaultSolver::new(
            &csc(&p, true),
            lin.as_slice(),
            &csc(&a, false),
            b.as_slice(),
            &cones,
            settings,
        )
        .unwrap();
        solver.solve();
        solver
    };
    let check = solve();
    assert!(
        matches!(check.solution.status, SolverStatus::Solved),
        "{:?}",
        check.solution.status
    );
    c.bench_function("clarabel_qp_same_step", |bch| {
        bch.iter(|| black_box(solve().solution.x.len()))
    });
}

criterion_group!(benches, bench_kinematics, bench_ik, bench_qp);
criterion_main!(benches);
