//! Standing at half-sitting for 10 s: no fall, waist drift < 1 mm, tracking < 2e-3 rad (issue 5),
//! foot sensors sum to m g within 1 %, ZMP from the foot sensors on the CoM projection within
//! 5 mm, IMU reads gravity.

use crate::common;
use haul_sim::{GripCommand, World};
use nalgebra::{Point3, Vector3};

#[test]
fn stands_ten_seconds_with_consistent_sensors() {
    let mut world = World::new(common::config()).expect("world");
    let q = world.half_sitting();
    let waist0 = world.ground_truth().waist.translation.vector;
    let err = common::hold(&mut world, &q, 10.0, 0.0, [GripCommand::Keep; 2]);
    let gt = world.ground_truth();
    assert!(!gt.fell);
    // Issue 5 targets.
    assert!(err < 2e-3, "max tracking error {err} rad");
    let drift = (gt.waist.translation.vector - waist0).norm();
    assert!(drift < 1e-3, "waist drift {drift} m");

    let weight = 58.0 * haul_sim::world::GRAVITY_M_S2;
    // Standing still, the floor carries the whole weight: 1 % (issue 5), for the mean over
    // 0.1 s, as a force sensor's 10 Hz filter would report it. The single-step reading jitters
    // by up to 2 % around that mean: the sim refreshes contact points every 2 mm of relative
    // motion (`World::new`), and each refresh re-splits the feet's normal impulses (measured
    // over 1 s: mean 568.98 N = m g, range 560.5-578.5 N).
    let mut fz_samples = Vec::new();
    let mut zmp_mean = Vector3::zeros();
    for _ in 0..100 {
        common::hold(&mut world, &q, 0.001, 0.0, [GripCommand::Keep; 2]);
        let s = world.sensors();
        fz_samples.push(s.ankle.iter().map(|w| w.force_n.z).sum::<f64>());
        zmp_mean += sensor_zmp(&world, &s) / 100.0;
    }
    let fz = fz_samples.iter().sum::<f64>() / fz_samples.len() as f64;
    assert!(
        (fz - weight).abs() < 0.01 * weight,
        "foot Fz sum, 0.1 s mean, {fz} vs m g {weight}"
    );
    for f in &fz_samples {
        assert!(
            (f - weight).abs() < 0.02 * weight,
            "foot Fz sum {f} vs m g {weight}"
        );
    }
    let s = world.sensors();
    let gt = world.ground_truth();
    assert!(
        s.ankle.iter().all(|w| w.force_n.z > 0.2 * weight),
        "both feet loaded: {:?}",
        s.ankle
    );

    // Statics: standing still, the ZMP is the CoM's ground projection; 5 mm (issue 5), for the
    // 0.1 s mean (the single-step jitter above moves it by about 1 mm).
    let d = ((zmp_mean - gt.com_m).xy()).norm();
    assert!(
        d < 5e-3,
        "sensor ZMP {zmp_mean:?} vs CoM {:?}: {d} m",
        gt.com_m
    );
    eprintln!(
        "standing: tracking {err:.3e} rad, drift {drift:.3e} m, Fz sum {fz:.2} N vs m g {weight:.2} N, sensor ZMP - CoM {d:.2e} m"
    );
    let zmp = sensor_zmp(&world, &s);
    let gz = gt.zmp_m.expect("ground-truth ZMP");
    // Same contact forces, but the sole frames sit a contact penetration (~0.2 mm) below the
    // contact points, so the sensor formula is off by penetration * f_t / f_z: micrometres while
    // standing; 0.1 mm bounds it.
    assert!(
        ((gz - zmp).xy()).norm() < 1e-4,
        "ground-truth ZMP {gz:?} vs sensor ZMP {zmp:?}"
    );

    // IMU: still, the specific force is +g expressed in the (slightly pitched) IMU frame;
    // 0.05 m/s^2 covers the residual servo sway.
    // The reading is a finite difference of 1 ms velocities, so servo jitter of 1e-4 m/s shows
    // as 0.1 m/s^2 at one instant; its mean over 0.1 s is the statics.
    let g_imu = s.imu.orientation.inverse() * Vector3::new(0.0, 0.0, 9.81);
    let mut mean = Vector3::zeros();
    let mut fz_mean = 0.0;
    for _ in 0..100 {
        common::hold(&mut world, &q, 0.001, 0.0, [GripCommand::Keep; 2]);
        let s = world.sensors();
        mean += s.imu.accel_m_s2 / 100.0;
        fz_mean += s.ankle.iter().map(|w| w.force_n.z).sum::<f64>() / 100.0;
    }
    assert!((mean - g_imu).norm() < 0.05, "{mean:?} vs {g_imu:?}");
    // Averaged over the same 0.1 s, the jitter cancels and the foot forces carry m g: 0.1 %.
    eprintln!("standing: mean Fz sum over 0.1 s {fz_mean:.3} N vs m g {weight:.3} N");
    assert!(
        (fz_mean - weight).abs() < 1e-3 * weight,
        "{fz_mean} vs {weight}"
    );
    assert!(s.imu.gyro_rad_s.norm() < 1e-2);
    assert!(s.imu.orientation.angle() < 0.02);
    // The free hands read (almost) zero: the wrist sensors are compensated for the hand's mass.
    for w in &s.wrist {
        assert!(w.force_n.norm() < 1e-9, "free wrist reads {:?}", w.force_n);
    }
}

/// ZMP from the two ankle sensors: in each sole frame p = (-tau_y / f_z, tau_x / f_z, 0), then
/// the force-weighted mean in the world.
fn sensor_zmp(world: &World, s: &haul_sim::Sensors) -> Vector3<f64> {
    let mut num = Vector3::zeros();
    let mut fz = 0.0;
    for (w, name) in s.ankle.iter().zip(["LLEG_FT", "RLEG_FT"]) {
        let pose = world.frame_pose(name).expect("frame");
        let local = Point3::new(
            -w.torque_nm.y / w.force_n.z,
            w.torque_nm.x / w.force_n.z,
            0.0,
        );
        num += (pose * local).coords * w.force_n.z;
        fz += w.force_n.z;
    }
    num / fz
}
