//! The controller loop closed on the simulated robot (issue 3, "In the simulation").
//!
//! The robot stands, then pushes a fixed wall with both hands, 30 N each, 1.1 m above the
//! floor. Statics: the wall pushes the hands back with 60 N, a moment of 60 N x 1.1 m = 66 N*m
//! about the floor; over the robot's weight (58 kg x 9.81 = 569 N) that moves the ZMP back by
//! 66 / 569 = 0.116 m unless the CoM moves forward by as much (eq. (28)). The sole's heel is
//! 0.100 m behind the ankle, so without ZMP modification the ZMP must reach the heel and the
//! robot tips back; with it the CoM goes 0.116 m forward and the ZMP stays at the centre.

use std::sync::Arc;

use haul::sim_robot::SimRobot;
use haul_behaviors::control::controller::{Controller, ControllerConfig};
use haul_behaviors::model::RobotModel;
use haul_behaviors::robot_io::{Robot, Side, Wrench};
use haul_sim::{Obstacle, World, WorldConfig};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// The conservative support polygon of FACTS.md (S6) along x, per foot, relative to the ankle:
/// both feet stand side by side at x = 0, so it bounds the ZMP of the pair too.
const POLYGON_X_M: (f64, f64) = (-0.08, 0.11);
/// Face of the wall, m ahead of the ankles.
const WALL_X_M: f64 = 0.50;
/// The hand's collision box ends 0.02 m ahead of the grasp frame when the arm points forward
/// (robots/hrp2/hrp2.urdf: LINK5 box to z = -0.19, grasp frame at -0.17), so this reference
/// puts the hand on the wall with zero impedance offset, where f_msr = f_trg (eq. (27) at rest).
const HAND_X_M: f64 = WALL_X_M - 0.02;
const HAND_Y_M: f64 = 0.25;
const HAND_Z_M: f64 = 1.10;
const PUSH_PER_HAND_N: f64 = 30.0;
const RAMP_S: f64 = 2.0;
/// The CoM must move 0.116 m (module doc); a minimum-jerk profile over 2 s peaks at
/// 5.77 x 0.116 / 2^2 = 0.17 m/s^2, which moves the cart-table ZMP by z_c a / g = 0.814 x 0.17 /
/// 9.81 = 1.4 cm; 2 cm leaves room for the servo and contact dynamics.
const PUSH_ZMP_EXCURSION_M: f64 = 0.02;

struct Run {
    robot: SimRobot,
    ctl: Controller,
}

fn workspace() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn start(wall: bool, zmp_modification: bool) -> Run {
    let root = workspace();
    let world = World::new(WorldConfig::for_workspace(&root)).expect("world");
    let mut robot = SimRobot::new(world);
    if wall {
        robot
            .world_mut()
            .add_obstacle(&Obstacle {
                pose: Isometry3::translation(WALL_X_M + 0.1, 0.0, 1.0),
                size_m: Vector3::new(0.2, 1.2, 2.0),
                friction: 0.3,
            })
            .expect("wall");
    }
    let model =
        Arc::new(RobotModel::from_urdf_file(root.join("robots/hrp2/hrp2.urdf")).expect("urdf"));
    let config = ControllerConfig {
        dt_s: robot.control_period_s(),
        zmp_modification,
        ..ControllerConfig::default()
    };
    let ctl = Controller::new(model, config).expect("controller");
    Run { robot, ctl }
}

impl Run {
    /// Runs `seconds` of control; calls `each` after every period.
    fn run(&mut self, seconds: f64, mut each: impl FnMut(&Self)) {
        let n = (seconds / self.robot.control_period_s()).round() as usize;
        for _ in 0..n {
            let frame = self.robot.read();
            let cmd = self.ctl.update(&frame).expect("control period");
            self.robot.command_and_step(&cmd).expect("sim step");
            each(self);
        }
    }

    fn time(&self) -> f64 {
        self.ctl.state().time_s
    }

    /// Both hands to the wall (2 s), then impedance on and a 2 s minimum-jerk ramp to 30 N each,
    /// which the controller starts `force_ramp_lead_s` (1.0 s) after the request: the force is
    /// reached 5.5 s into the run.
    fn push_wall(&mut self) {
        self.run(0.5, |_| {});
        let r = UnitQuaternion::from_euler_angles(0.0, -std::f64::consts::FRAC_PI_2, 0.0);
        let at = |y: f64| {
            Some(Isometry3::from_parts(
                Translation3::new(HAND_X_M, y, HAND_Z_M),
                r,
            ))
        };
        self.ctl
            .move_hands([at(HAND_Y_M), at(-HAND_Y_M)], 2.0)
            .expect("wall in reach");
        self.run(2.0, |_| {});
        for side in Side::BOTH {
            self.ctl.set_impedance(side, true).unwrap();
            let push = Wrench {
                // The wall pushes the hand back: the reading's sign (robot_io).
                force: Vector3::new(-PUSH_PER_HAND_N, 0.0, 0.0),
                torque: Vector3::zeros(),
            };
            self.ctl.set_target_force(side, push, RAMP_S).unwrap();
        }
    }
}

#[test]
fn the_robot_stands_with_the_loop_closed() {
    let mut run = start(false, true);
    let mut zmp_gaps = Vec::new();
    let mut prev_truth: Option<nalgebra::Vector2<f64>> = None;
    let mut waist_at_1s = None;
    let mut waist_drift: f64 = 0.0;
    run.run(5.0, |r| {
        let gt = r.robot.world().ground_truth();
        assert!(!gt.fell, "fell at {} s", r.time());
        let waist = gt.waist.translation.vector;
        // Preview control first brings the CoM over the sole midpoint (7.6 mm, URDF comment);
        // from 1 s on the waist must be still.
        if r.time() >= 1.0 {
            let w0 = *waist_at_1s.get_or_insert(waist);
            waist_drift = waist_drift.max((waist - w0).norm());
        }
        // The controller's ZMP of this period comes from the sensors read before this step,
        // i.e. the state the previous period's ground truth describes.
        if let (Some(m), Some(g)) = (r.ctl.state().zmp_m, prev_truth) {
            zmp_gaps.push((m - g).norm());
        }
        prev_truth = gt.zmp_m.map(|z| z.xy());
    });
    // Issue 5's standing target: < 1 mm.
    assert!(waist_drift < 1e-3, "waist drift {waist_drift} m");
    // The sole sensors read the same contact forces the ground truth sums, at the same instant,
    // so the only gap left is the error of the sole frames the controller estimates (IMU +
    // encoders + feet assumed flat where they started). Feet that stay flat (the standing
    // test's 1 mm drift) leave it well under the 5 mm sensor-ZMP tolerance.
    let worst = zmp_gaps.iter().cloned().fold(0.0, f64::max);
    assert!(
        worst < 0.005,
        "measured and true ZMP differ by up to {worst} m"
    );
}

#[test]
fn pushing_a_wall_with_zmp_modification_keeps_the_zmp_inside_the_support_polygon() {
    let mut run = start(true, true);
    run.push_wall();
    let (mut zmp_min, mut zmp_max) = (f64::MAX, f64::MIN);
    let mut force_sum = [0.0; 2];
    let mut samples = 0.0;
    run.run(6.0, |r| {
        let gt = r.robot.world().ground_truth();
        assert!(!gt.fell, "fell at {} s", r.time());
        let z = gt.zmp_m.expect("feet on the floor");
        zmp_min = zmp_min.min(z.x);
        zmp_max = zmp_max.max(z.x);
        if r.time() > 6.6 {
            for (i, s) in force_sum.iter_mut().enumerate() {
                *s += r.ctl.state().hand_wrench[i].force.x;
            }
            samples += 1.0;
        }
    });
    assert!(
        zmp_min > POLYGON_X_M.0 && zmp_max < POLYGON_X_M.1,
        "ZMP x in [{zmp_min}, {zmp_max}]"
    );
    // The support centre is the reference (x = 0): the ZMP never strays further than the
    // ramp's planned CoM acceleration allows.
    assert!(
        zmp_min > -PUSH_ZMP_EXCURSION_M && zmp_max < PUSH_ZMP_EXCURSION_M,
        "ZMP x in [{zmp_min}, {zmp_max}]"
    );
    // The push is really there: each hand's mean force within 10% of 30 N (eq. (27) at rest
    // gives f_msr = f_trg + K e with e ~ mm from the hand not quite at the wall: 400 N/m x 5 mm).
    for s in force_sum {
        let mean = s / samples;
        assert!(
            (mean + PUSH_PER_HAND_N).abs() < 3.0,
            "mean hand force {mean} N"
        );
    }
    // Eq. (28): the CoM went forward by 60 N x 1.1 m / (M g) = 0.116 m (5 mm for the hands' own
    // reach changing the CoM and the force error).
    let com = run.ctl.state().com_m;
    assert!((com.x - 0.116).abs() < 0.01, "CoM x {}", com.x);
}

#[test]
fn pushing_a_wall_without_zmp_modification_drives_the_zmp_to_the_heels() {
    let mut run = start(true, false);
    let waist0 = run.robot.world().ground_truth().waist.translation.vector;
    run.push_wall();
    let mut zmp_min = f64::MAX;
    let mut fell = false;
    run.run(6.0, |r| {
        let gt = r.robot.world().ground_truth();
        fell |= gt.fell;
        if let Some(z) = gt.zmp_m {
            zmp_min = zmp_min.min(z.x);
        }
    });
    let waist = run.robot.world().ground_truth().waist.translation.vector;
    // Statics say the ZMP would have to be 0.116 m back, beyond the heel (0.100 m): it leaves
    // the conservative polygon and sits on the heel edge while the robot rocks back.
    assert!(fell || zmp_min < POLYGON_X_M.0, "ZMP min x {zmp_min}");
    assert!(
        fell || waist.x - waist0.x < -0.03,
        "waist moved {} m",
        waist.x - waist0.x
    );
}

#[test]
fn a_force_beyond_the_eq_25_limit_is_refused_not_clipped() {
    let mut run = start(false, true);
    run.run(0.2, |_| {});
    // Arms hang at half-sitting. A force along x on the hand loads the wrist pitch first: its
    // 16 N*m limit (FACTS.md) over the 0.17 m from its axis to the grasp frame allows
    // 16 / 0.17 = 94 N; the hand's own weight (tau0) shifts that by a few newtons. The
    // shoulder pitch (160 N*m over ~0.67 m, 240 N) and elbow bind later.
    let x = Vector3::x();
    let limit = run.ctl.hand_force_limit_n(Side::Right, &x).expect("limit");
    assert!((limit - 16.0 / 0.17).abs() < 10.0, "limit {limit} N");
    let over = Wrench {
        force: x * (limit + 1.0),
        torque: Vector3::zeros(),
    };
    let err = run
        .ctl
        .set_target_force(Side::Right, over, 1.0)
        .expect_err("over the limit");
    assert!(err.to_string().contains("eq. (25)"), "{err}");
    let under = Wrench {
        force: x * (limit - 1.0),
        torque: Vector3::zeros(),
    };
    run.ctl
        .set_target_force(Side::Right, under, 1.0)
        .expect("within the limit");
}

#[test]
fn a_force_ramp_lead_longer_than_the_preview_window_is_refused() {
    let root = workspace();
    let model =
        Arc::new(RobotModel::from_urdf_file(root.join("robots/hrp2/hrp2.urdf")).expect("urdf"));
    let config = ControllerConfig {
        force_ramp_lead_s: 2.0,
        ..ControllerConfig::default()
    };
    let err = Controller::new(model, config).err().expect("refused");
    assert!(
        err.to_string()
            .contains("force_ramp_lead_s 2 s: expected 0 <= lead <= the preview window (1.6 s)"),
        "{err}"
    );
}

#[test]
fn a_ramp_to_the_target_already_held_is_no_ramp_but_a_change_waits_the_lead() {
    let mut run = start(false, true);
    run.run(0.2, |_| {});
    // At rest the target is zero: asking for zero again is settled at once.
    run.ctl
        .set_target_force(Side::Left, Wrench::default(), 1.0)
        .expect("zero target");
    assert!(run.ctl.force_settled(Side::Left));
    // A real change starts force_ramp_lead_s (1.0 s) later and takes its 1.0 s ramp.
    let small = Wrench {
        force: Vector3::new(0.0, 0.0, -2.0),
        torque: Vector3::zeros(),
    };
    run.ctl
        .set_target_force(Side::Left, small, 1.0)
        .expect("small target");
    assert!(!run.ctl.force_settled(Side::Left));
    run.run(0.9, |_| {});
    assert_eq!(
        run.ctl.state().target_wrench[0].force.z,
        0.0,
        "before the lead"
    );
    run.run(1.2, |_| {});
    assert!(run.ctl.force_settled(Side::Left), "after lead + ramp");
    assert!((run.ctl.state().target_wrench[0].force.z + 2.0).abs() < 1e-9);
}
