//! One control period of every controller service together (issue 3's ≤ 20 µs row): base
//! estimation, sensor wrenches, estimator, impedance, eq. (28), preview control over a 1.6 s
//! window at 1 ms (1600 samples), one whole-body IK step, motion-error detection.
//!
//! The sensor frame is a real one from the simulated robot; its time is advanced each
//! iteration so that every time-driven service runs as it would in the loop.
//! Run: `cargo bench --bench control_period`.

use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use haul::sim_robot::SimRobot;
use haul_behaviors::control::controller::{Controller, ControllerConfig};
use haul_behaviors::model::RobotModel;
use haul_behaviors::robot_io::{Robot, Side, Wrench};
use haul_sim::{World, WorldConfig};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

fn settled(hands_active: bool) -> (Controller, haul_behaviors::robot_io::SensorFrame) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut robot = SimRobot::new(World::new(WorldConfig::for_workspace(root)).expect("world"));
    let model =
        Arc::new(RobotModel::from_urdf_file(root.join("robots/hrp2/hrp2.urdf")).expect("urdf"));
    let mut ctl = Controller::new(model, ControllerConfig::default()).expect("controller");
    let step = |ctl: &mut Controller, robot: &mut SimRobot| {
        let f = robot.read();
        let cmd = ctl.update(&f).expect("period");
        robot.command_and_step(&cmd).expect("step");
    };
    step(&mut ctl, &mut robot);
    if hands_active {
        let r = UnitQuaternion::from_euler_angles(0.0, -std::f64::consts::FRAC_PI_2, 0.0);
        let at = |y: f64| Some(Isometry3::from_parts(Translation3::new(0.35, y, 0.9), r));
        ctl.move_hands([at(0.25), at(-0.25)], 0.5)
            .expect("reachable");
        for side in Side::BOTH {
            ctl.set_impedance(side, true).expect("impedance");
            let w = Wrench {
                force: Vector3::new(0.0, 0.0, -10.0),
                torque: Vector3::zeros(),
            };
            ctl.set_target_force(side, w, 0.0).expect("force");
            ctl.set_estimator(side, Some(Vector3::z()))
                .expect("estimator");
        }
    }
    for _ in 0..1000 {
        step(&mut ctl, &mut robot);
    }
    (ctl, robot.read())
}

fn control_period(c: &mut Criterion) {
    for (name, hands) in [
        ("control_period/standing", false),
        ("control_period/both_hands_impedance_estimator", true),
    ] {
        let (mut ctl, mut frame) = settled(hands);
        let dt = ctl.config().dt_s;
        c.bench_function(name, |b| {
            b.iter(|| {
                frame.time_s += dt;
                ctl.update(&frame).expect("period")
            })
        });
    }
}

criterion_group!(benches, control_period);
criterion_main!(benches);
