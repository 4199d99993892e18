//! The URDF loads in urdf-rs (an independent parser) and matches the FACTS budget: 30 revolute
//! joints in the fixed order, 58 kg, CoM about 0.81 m high at half-sitting, the sensor frames.

use crate::common;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

fn iso(p: &urdf_rs::Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p.xyz.0[0], p.xyz.0[1], p.xyz.0[2]),
        UnitQuaternion::from_euler_angles(p.rpy.0[0], p.rpy.0[1], p.rpy.0[2]),
    )
}

fn expected_names() -> Vec<String> {
    let mut v = Vec::new();
    for leg in ["RLEG", "LLEG"] {
        for i in 0..6 {
            v.push(format!("{leg}_JOINT{i}"));
        }
    }
    for n in ["CHEST_JOINT0", "CHEST_JOINT1", "HEAD_JOINT0", "HEAD_JOINT1"] {
        v.push(n.to_string());
    }
    for arm in ["RARM", "LARM"] {
        for i in 0..7 {
            v.push(format!("{arm}_JOINT{i}"));
        }
    }
    v
}

/// World pose of every link, computed here from the urdf-rs structures alone.
fn link_poses(robot: &urdf_rs::Robot, q: &dyn Fn(&str) -> f64) -> Vec<(String, Isometry3<f64>)> {
    let mut out = vec![(
        "BODY".to_string(),
        Isometry3::translation(0.0, 0.0, 0.648702),
    )];
    loop {
        let mut added = false;
        for j in &robot.joints {
            if out.iter().any(|(n, _)| *n == j.child.link) {
                continue;
            }
            if let Some((_, parent)) = out.iter().find(|(n, _)| *n == j.parent.link).cloned() {
                let a = j.axis.xyz.0;
                let rot =
                    UnitQuaternion::from_scaled_axis(Vector3::new(a[0], a[1], a[2]) * q(&j.name));
                out.push((j.child.link.clone(), parent * iso(&j.origin) * rot));
                added = true;
            }
        }
        if !added {
            return out;
        }
    }
}

#[test]
// FACTS' printed 4-digit angles (0.5236 is 30 degrees as published).
#[allow(clippy::approx_constant)]
fn urdf_has_the_facts_layout_mass_and_com() {
    let path = common::root().join("robots/hrp2/hrp2.urdf");
    let robot = urdf_rs::read_file(&path).expect("urdf-rs parses the file");
    let revolute: Vec<&urdf_rs::Joint> = robot
        .joints
        .iter()
        .filter(|j| matches!(j.joint_type, urdf_rs::JointType::Revolute))
        .collect();
    let names: Vec<String> = revolute.iter().map(|j| j.name.clone()).collect();
    assert_eq!(
        names,
        expected_names(),
        "30 revolute joints in the fixed document order"
    );

    // Exact budget: 14.6 + 12.3 + 1.3 + 2 * 6.3 + 2 * 8.6 = 58 kg (decimal sums: 1e-9 is rounding).
    let mass: f64 = robot.links.iter().map(|l| l.inertial.mass.value).sum();
    assert!((mass - 58.0).abs() < 1e-9, "total mass {mass}");

    // Every massive link has a positive-definite inertia obeying the triangle inequality, as the
    // solid primitive it was computed from must.
    for l in &robot.links {
        if l.inertial.mass.value > 0.0 {
            let i = &l.inertial.inertia;
            assert!(i.ixx > 0.0 && i.iyy > 0.0 && i.izz > 0.0, "{}", l.name);
            assert!(
                i.ixx + i.iyy >= i.izz && i.iyy + i.izz >= i.ixx && i.ixx + i.izz >= i.iyy,
                "{}",
                l.name
            );
        }
    }

    // Half-sitting (FACTS): legs (0, 0, -0.4538, 0.8727, -0.4189, 0), arms (0.2618, -+0.1745, 0,
    // -0.5236, 0, 0, 0.1).
    let q = |n: &str| -> f64 {
        if !n.contains("_JOINT") {
            return 0.0;
        }
        let idx = n.chars().last().and_then(|c| c.to_digit(10)).unwrap_or(9) as usize;
        let leg = [0.0, 0.0, -0.4538, 0.8727, -0.4189, 0.0];
        if n.contains("LEG") {
            return leg[idx];
        }
        let arm = [0.2618, -0.1745, 0.0, -0.5236, 0.0, 0.0, 0.1];
        if n.starts_with("RARM") {
            return arm[idx];
        }
        if n.starts_with("LARM") {
            return if idx == 1 { -arm[1] } else { arm[idx] };
        }
        0.0
    };
    let poses = link_poses(&robot, &q);
    let mut c = Vector3::zeros();
    for l in &robot.links {
        let p = poses
            .iter()
            .find(|(n, _)| *n == l.name)
            .expect("every link is reached")
            .1;
        c += l.inertial.mass.value * (p * iso(&l.inertial.origin)).translation.vector;
    }
    c /= mass;
    // FACTS: CoM about 0.81 m at half-sitting (preview control uses z_c = 0.814 m); +-1 cm.
    assert!((c.z - 0.81).abs() < 0.01, "CoM height {}", c.z);
    // The soles (FT frames) are on the floor plane z = 0 at waist height 0.648702 m: FACTS' check
    // 0.3 cos 26 deg + 0.3 cos 24 deg + 0.105 = 0.648702 with the printed 4-digit angles is exact
    // to 1e-5 m.
    let ft = |name: &str| {
        poses
            .iter()
            .find(|(n, _)| n == name)
            .expect(name)
            .1
            .translation
            .vector
    };
    for name in ["RLEG_FT", "LLEG_FT"] {
        assert!(ft(name).z.abs() < 1e-5, "{name} height {}", ft(name).z);
    }
    assert!((ft("RLEG_FT").y + 0.095).abs() < 1e-9 && (ft("LLEG_FT").y - 0.095).abs() < 1e-9);
    // The CoM projects inside the conservative support polygon, x in [-0.08, 0.11] from the ankle.
    let dx = c.x - ft("RLEG_FT").x;
    assert!((-0.08..0.11).contains(&dx), "CoM x from ankle {dx}");

    // Left limits mirror the right ones: pitch equal, roll and yaw swapped and negated.
    for rj in revolute.iter().filter(|j| j.name.starts_with('R')) {
        let lname = format!("L{}", &rj.name[1..]);
        let lj = revolute
            .iter()
            .find(|j| j.name == lname)
            .expect("mirror joint");
        let axis = rj.axis.xyz.0;
        let (lo, hi) = if axis[1] != 0.0 || rj.name.ends_with("JOINT6") {
            (rj.limit.lower, rj.limit.upper)
        } else {
            (-rj.limit.upper, -rj.limit.lower)
        };
        assert_eq!((lj.limit.lower, lj.limit.upper), (lo, hi), "{lname}");
        assert_eq!(lj.limit.effort, rj.limit.effort);
        assert_eq!(lj.origin.xyz.0[1], -rj.origin.xyz.0[1]);
    }

    // Fixed frames at their FACTS places.
    let fixed = |name: &str| {
        robot
            .joints
            .iter()
            .find(|j| j.child.link == name)
            .unwrap_or_else(|| panic!("frame {name}"))
    };
    assert_eq!(fixed("RLEG_FT").origin.xyz.0, [0.0, 0.0, -0.105]);
    assert_eq!(fixed("RARM_FT").origin.xyz.0, [0.005, 0.0, -0.05925]);
    assert!((fixed("RARM_FT").origin.rpy.0[2] + std::f64::consts::FRAC_PI_2).abs() < 1e-6);
    assert_eq!(fixed("IMU").origin.xyz.0, [-0.13, 0.0, 0.118]);
    assert_eq!(fixed("IMU").parent.link, "CHEST_LINK1");
    for g in ["RARM_GRASP", "LARM_GRASP"] {
        let z = fixed(g).origin.xyz.0[2];
        assert!((-0.21..=-0.14).contains(&z), "{g} at {z}");
    }
}

#[test]
fn sim_model_agrees_with_urdf_rs() {
    let model = haul_sim::RobotModel::from_urdf_file(&common::root().join("robots/hrp2/hrp2.urdf"))
        .expect("model");
    assert_eq!(model.joint_names(), expected_names());
    assert!((model.total_mass_kg() - 58.0).abs() < 1e-9);
    let q = haul_sim::robot::half_sitting(&model);
    let base = haul_sim::robot::start_base_pose(&model, &q);
    // The start base puts the waist at the FACTS half-sitting height (rounded angles: 1e-5 m).
    assert!(
        (base.translation.z - 0.648702).abs() < 1e-5,
        "{}",
        base.translation.z
    );
    let com = model.com(&base, &q);
    assert!((com.z - 0.81).abs() < 0.01, "{}", com.z);
}
