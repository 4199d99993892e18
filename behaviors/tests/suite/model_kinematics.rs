//! Kinematics of `model::KinematicState` against closed forms and finite differences.
//!
//! Finite-difference tolerance: central differences with step h have truncation error
//! h^2/6 |f'''|. Every test chain is under 2 m long with unit-scale derivatives, so with
//! h = 1e-6 the truncation is ~1e-13; the round-off of (f(x+h) - f(x-h)) / 2h is about
//! eps |f| / h = 2.2e-16 * 2 / 1e-6 ~ 4e-10. A tolerance of 1e-8 is 25x above that bound and
//! still 1e6 times below any real Jacobian error (a wrong column is off by O(0.1)).

use std::sync::Arc;

use haul_behaviors::model::{
    FrameId, GRAVITY_M_S2, KinematicState, ModelError, RobotModel, gravity_torques, integrate_base,
};
use nalgebra::{DVector, Isometry3, Matrix6xX, Translation3, UnitQuaternion, Vector3};

const H: f64 = 1e-6;
const FD_TOL: f64 = 1e-8;

/// A tree with every supported joint type, rotated origins, oblique and negative axes, offset
/// inertials, a branch, and links listed before their parents.
const TREE: &str = r#"
<robot name="tree">
  <link name="l3"><inertial><origin xyz="0.05 0 0.02"/><mass value="0.7"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="torso"><inertial><origin xyz="0.01 -0.02 0.1" rpy="0.1 0.2 0.3"/><mass value="3"/>
    <inertia ixx="0.1" ixy="0.01" ixz="0" iyy="0.2" iyz="0" izz="0.3"/></inertial></link>
  <link name="l1"><inertial><origin xyz="0 0 0.2"/><mass value="1.5"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.1 0.03 0"/><mass value="1.0"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tool"/>
  <link name="l4"><inertial><origin xyz="0 0 -0.15"/><mass value="2.0"/>
    <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.01"/></inertial></link>
  <link name="l5"><inertial><origin xyz="0.02 0 0"/><mass value="0.4"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="torso"/><child link="l1"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.1 -0.2 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="3"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.4" rpy="0.3 0 0"/><axis xyz="1 1 0"/>
    <limit lower="-2" upper="2" effort="40" velocity="3"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.3" effort="100" velocity="0.5"/></joint>
  <joint name="tool_fixed" type="fixed"><parent link="l3"/><child link="tool"/>
    <origin xyz="0.05 0.02 -0.1" rpy="0 0.5 0"/></joint>
  <joint name="j4" type="continuous"><parent link="torso"/><child link="l4"/>
    <origin xyz="-0.1 0 0" rpy="0 0 1.0"/><axis xyz="0 -1 0"/></joint>
  <joint name="l5_fixed" type="fixed"><parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 -0.3"/></joint>
</robot>"#;

/// Planar two-link arm about y: link lengths 0.5 m and 0.4 m along x, masses at mid-links.
const TWO_LINK: &str = r#"
<robot name="two_link">
  <link name="base"><inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0.25 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="fore"><inertial><origin xyz="0.2 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="2"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="60" velocity="2"/></joint>
  <joint name="tip_fixed" type="fixed"><parent link="fore"/><child link="tip"/>
    <origin xyz="0.4 0 0"/></joint>
</robot>"#;

fn tree() -> Arc<RobotModel> {
    Arc::new(RobotModel::from_urdf_str(TREE).expect("test tree parses"))
}

fn base_pose() -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(0.3, -0.2, 0.8),
        UnitQuaternion::from_euler_angles(0.2, -0.3, 0.5),
    )
}

/// Applies `delta` (a generalised velocity times 1 s) to a configuration.
fn perturb(base: &Isometry3<f64>, q: &[f64], delta: &DVector<f64>) -> (Isometry3<f64>, Vec<f64>) {
    let v = Vector3::new(delta[0], delta[1], delta[2]);
    let w = Vector3::new(delta[3], delta[4], delta[5]);
    let b = integrate_base(base, &v, &w, 1.0);
    let q: Vec<f64> = q
        .iter()
        .enumerate()
        .map(|(i, x)| x + delta[6 + i])
        .collect();
    (b, q)
}

/// Central-difference Jacobian of a frame (6 rows) and of the CoM (3 rows).
fn fd_jacobians(
    model: &Arc<RobotModel>,
    frame: FrameId,
    base: &Isometry3<f64>,
    q: &[f64],
) -> (Matrix6xX<f64>, nalgebra::Matrix3xX<f64>) {
    let nv = model.nv();
    let mut jf = Matrix6xX::zeros(nv);
    let mut jc = nalgebra::Matrix3xX::zeros(nv);
    let mut s = KinematicState::new(model.clone());
    for k in 0..nv {
        let mut d = DVector::zeros(nv);
        d[k] = H;
        let (bp, qp) = perturb(base, q, &d);
        s.update(&bp, &qp).unwrap();
        let (pp, cp) = (s.frame_pose(frame).unwrap(), s.com());
        let (bm, qm) = perturb(base, q, &(-d));
        s.update(&bm, &qm).unwrap();
        let (pm, cm) = (s.frame_pose(frame).unwrap(), s.com());
        let lin = (pp.translation.vector - pm.translation.vector) / (2.0 * H);
        let ang = (pp.rotation * pm.rotation.inverse()).scaled_axis() / (2.0 * H);
        jf.fixed_view_mut::<3, 1>(0, k).copy_from(&lin);
        jf.fixed_view_mut::<3, 1>(3, k).copy_from(&ang);
        jc.fixed_view_mut::<3, 1>(0, k)
            .copy_from(&((cp - cm) / (2.0 * H)));
    }
    (jf, jc)
}

#[test]
fn parses_tree_in_document_joint_order() {
    let m = tree();
    assert_eq!(m.joint_names(), ["j1", "j2", "j3", "j4"]);
    assert_eq!(m.dof(), 4);
    assert_eq!(m.nv(), 10);
    assert_eq!(m.frame_name(m.root()), Some("torso"));
    assert_eq!(m.frame_count(), 7);
    let j3 = &m.joints()[m.joint_index("j3").unwrap()];
    assert_eq!(
        (j3.lower, j3.upper, j3.velocity, j3.effort),
        (-0.1, 0.3, 0.5, 100.0)
    );
    let j4 = &m.joints()[3];
    assert!(j4.lower.is_infinite() && j4.upper.is_infinite());
    assert!((m.total_mass_kg() - 8.6).abs() < 1e-12);
    assert_eq!(
        m.parent(m.frame_id("tool").unwrap()),
        Some(m.frame_id("l3").unwrap())
    );
    assert!(matches!(
        m.frame_id("nope"),
        Err(ModelError::UnknownFrame { .. })
    ));
    assert_eq!(m.chain_dofs(m.frame_id("tool").unwrap()), vec![2, 1, 0]);
}

#[test]
fn two_link_forward_kinematics_matches_closed_form() {
    let m = Arc::new(RobotModel::from_urdf_str(TWO_LINK).unwrap());
    let mut s = KinematicState::new(m.clone());
    let tip = m.frame_id("tip").unwrap();
    for &(q1, q2) in &[(0.0, 0.0), (0.3, 0.5), (-1.2, 2.0), (2.5, -0.7)] {
        s.update(&Isometry3::identity(), &[q1, q2]).unwrap();
        let p = s.frame_position(tip).unwrap();
        // Rotation by q about +y maps +x to (cos q, 0, -sin q).
        let x = 0.5 * f64::cos(q1) + 0.4 * f64::cos(q1 + q2);
        let z = -(0.5 * f64::sin(q1) + 0.4 * f64::sin(q1 + q2));
        // Closed form vs one chain of 3 products: round-off ~1e-16 per operation.
        assert!(
            (p - Vector3::new(x, 0.0, z)).norm() < 1e-12,
            "{p} at q=({q1},{q2})"
        );
        let cx = (2.0 * 0.25 * f64::cos(q1) + 1.0 * x - 1.0 * 0.2 * f64::cos(q1 + q2)) / 8.0;
        assert!((s.com().x - cx).abs() < 1e-12);
    }
}

#[test]
fn frame_and_com_jacobians_match_finite_differences() {
    let m = tree();
    let mut s = KinematicState::new(m.clone());
    let base = base_pose();
    let q = [0.4, -0.7, 0.12, 1.1];
    s.update(&base, &q).unwrap();
    let mut j = Matrix6xX::zeros(m.nv());
    for name in ["torso", "l1", "l2", "l3", "tool", "l4", "l5"] {
        let f = m.frame_id(name).unwrap();
        s.frame_jacobian_into(f, &mut j).unwrap();
        let (jf, jc) = fd_jacobians(&m, f, &base, &q);
        let err = (&j - &jf).abs().max();
        assert!(
            err < FD_TOL,
            "frame {name}: max |J - J_fd| = {err:e}\n{j}\n{jf}"
        );
        let errc = (s.com_jacobian() - &jc).abs().max();
        assert!(errc < FD_TOL, "CoM Jacobian: max error {errc:e}");
    }
}

#[test]
fn gravity_torques_with_root_fixed_are_the_com_jacobian_transpose() {
    // With the root held, the potential is V(q) = M g c_z(q), and the holding torque is
    // dV/dq = M g (row z of J_com)[joints]: an independent route through the CoM Jacobian.
    let m = tree();
    let mut s = KinematicState::new(m.clone());
    s.update(&base_pose(), &[0.4, -0.7, 0.12, 1.1]).unwrap();
    let tau = gravity_torques(&s, &[m.root()]).unwrap();
    let mg = m.total_mass_kg() * GRAVITY_M_S2;
    for i in 0..m.dof() {
        let expect = mg * s.com_jacobian()[(2, 6 + i)];
        // Two sums of ~10 terms of magnitude <= 100 N*m: round-off below 1e-12.
        assert!(
            (tau[i] - expect).abs() < 1e-10,
            "joint {i}: {} vs {expect}",
            tau[i]
        );
    }
}

#[test]
fn gravity_torques_on_two_link_arm_match_hand_computation() {
    let m = Arc::new(RobotModel::from_urdf_str(TWO_LINK).unwrap());
    let mut s = KinematicState::new(m.clone());
    let (q1, q2) = (0.3_f64, 0.5_f64);
    s.update(&Isometry3::identity(), &[q1, q2]).unwrap();
    let tau = gravity_torques(&s, &[m.root()]).unwrap();
    // Gravity torque about +y of a mass at horizontal offset x from the axis is +m g x; the
    // motor holds it with -m g x.
    let g = GRAVITY_M_S2;
    let x_fore_from_elbow = 0.2 * (q1 + q2).cos();
    let x_upper = 0.25 * q1.cos();
    let x_fore = 0.5 * q1.cos() + x_fore_from_elbow;
    let tau2 = -g * x_fore_from_elbow;
    let tau1 = -g * (2.0 * x_upper + 1.0 * x_fore);
    assert!(
        (tau[0] - tau1).abs() < 1e-12 && (tau[1] - tau2).abs() < 1e-12,
        "{tau}"
    );
}

#[test]
fn gravity_torques_with_a_leaf_fixed_match_the_potential_gradient() {
    // Hold frame l5 still (a "foot" on the branch): the base moves with q so that l5 stays put.
    // Holding torques are dV/dq with V = M g c_z; central differences, h = 1e-6, on V ~ 100 J
    // give round-off eps V / h ~ 2e-8 and truncation ~1e-11, hence the 1e-6 tolerance.
    let m = tree();
    let leaf = m.frame_id("l5").unwrap();
    let q = [0.4, -0.7, 0.12, 1.1];
    let fixed = base_pose();
    let mut s = KinematicState::new(m.clone());
    let place = |q: &[f64], s: &mut KinematicState| {
        s.update(&Isometry3::identity(), q).unwrap();
        let leaf_in_base = s.frame_pose(leaf).unwrap();
        s.update(&(fixed * leaf_in_base.inverse()), q).unwrap();
    };
    place(&q, &mut s);
    let tau = gravity_torques(&s, &[leaf]).unwrap();
    let mg = m.total_mass_kg() * GRAVITY_M_S2;
    for i in 0..m.dof() {
        let mut qp = q;
        qp[i] += H;
        place(&qp, &mut s);
        let vp = mg * s.com().z;
        let mut qm = q;
        qm[i] -= H;
        place(&qm, &mut s);
        let vm = mg * s.com().z;
        let fd = (vp - vm) / (2.0 * H);
        assert!((tau[i] - fd).abs() < 1e-6, "joint {i}: {} vs {fd}", tau[i]);
    }
    // Supports on both sides of j1 (l3 below it, l5 on the other branch): indeterminate.
    place(&q, &mut s);
    let err = gravity_torques(&s, &[leaf, m.frame_id("l3").unwrap()]).unwrap_err();
    assert_eq!(err, ModelError::IndeterminateSupport { joint: "j1".into() });
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let m = tree();
    let mut s = KinematicState::new(m.clone());
    assert_eq!(
        s.update(&Isometry3::identity(), &[0.0; 3]),
        Err(ModelError::WrongLength {
            what: "q",
            expected: 4,
            got: 3
        })
    );
    assert_eq!(
        s.update(&Isometry3::identity(), &[0.0, f64::NAN, 0.0, 0.0]),
        Err(ModelError::NonFinite { what: "q" })
    );
    let mut short = Matrix6xX::zeros(5);
    assert!(s.frame_jacobian_into(FrameId(0), &mut short).is_err());
    assert!(s.frame_jacobian(FrameId(99)).is_err());
}
