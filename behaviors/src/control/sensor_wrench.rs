//! Force/torque readings moved into the world frame: hand wrenches at the grasp frames and the
//! ZMP measured by the sole sensors.
//!
//! Sign convention: [`crate::robot_io`] (the wrench the environment exerts on the robot).

use nalgebra::{Isometry3, Vector2, Vector3};

use crate::robot_io::Wrench;

/// Expresses a sensor reading in the world frame, with the torque moved to `point_m`.
///
/// `sensor_pose` is the sensor frame in the world. With `F_w = R F_s` and `τ_w = R τ_s`, the
/// moment about the new point is `τ_w + (s − point) × F_w`, `s` the sensor origin.
pub fn wrench_to_world(
    reading: &Wrench,
    sensor_pose: &Isometry3<f64>,
    point_m: &Vector3<f64>,
) -> Wrench {
    let force = sensor_pose.rotation * reading.force;
    let torque = sensor_pose.rotation * reading.torque;
    let lever = sensor_pose.translation.vector - point_m;
    Wrench {
        force,
        torque: torque + lever.cross(&force),
    }
}

/// The ZMP on the floor plane `z = 0` from the sole sensors, world frame, m; `None` when the
/// feet carry less than `min_load_n` in total (the ZMP is then undefined).
///
/// Each foot's wrench is taken about the world origin, `M = Σ τ_w + s × F_w`; the ZMP is the
/// point `p` on the floor where the horizontal moment vanishes: `p_x = −M_y / F_z`,
/// `p_y = M_x / F_z`.
pub fn zmp_from_soles(
    readings: &[Wrench; 2],
    sensor_poses: &[Isometry3<f64>; 2],
    min_load_n: f64,
) -> Option<Vector2<f64>> {
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for (w, pose) in readings.iter().zip(sensor_poses) {
        let about_origin = wrench_to_world(w, pose, &Vector3::zeros());
        force += about_origin.force;
        moment += about_origin.torque;
    }
    (force.z > min_load_n).then(|| Vector2::new(-moment.y / force.z, moment.x / force.z))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    #[test]
    fn a_load_hanging_from_a_rotated_sensor_reads_down_in_world() {
        // Sensor rotated -90 deg about z (as the wrist sensors are), 0.1 m above the point.
        let pose = Isometry3::from_parts(
            Translation3::new(0.3, 0.0, 0.8),
            UnitQuaternion::from_euler_angles(0.0, 0.0, -std::f64::consts::FRAC_PI_2),
        );
        // A 1 N push along the sensor's x is world -y.
        let w = Wrench {
            force: Vector3::new(1.0, 0.0, -24.5),
            torque: Vector3::zeros(),
        };
        let at = wrench_to_world(&w, &pose, &Vector3::new(0.3, 0.0, 0.7));
        assert!((at.force - Vector3::new(0.0, -1.0, -24.5)).norm() < 1e-12);
        // Moment about a point 0.1 m below the sensor: (0,0,0.1) x (0,-1,-24.5) = (0.1, 0, 0).
        assert!((at.torque - Vector3::new(0.1, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn zmp_of_two_feet_is_the_load_weighted_centre_of_pressure() {
        let foot = |y: f64| Isometry3::translation(0.02, y, 0.0);
        let press = |fz: f64| Wrench {
            force: Vector3::new(0.0, 0.0, fz),
            torque: Vector3::zeros(),
        };
        // 3:1 load split between left (y = 0.095) and right (y = -0.095).
        let p = zmp_from_soles(
            &[press(300.0), press(100.0)],
            &[foot(0.095), foot(-0.095)],
            10.0,
        )
        .unwrap();
        assert!((p - Vector2::new(0.02, 0.0475)).norm() < 1e-12);
        // A torque τ_y = -F_z * 0.03 under one foot shifts its centre of pressure 3 cm forward.
        let mut w = press(400.0);
        w.torque.y = -400.0 * 0.03;
        let p = zmp_from_soles(&[w, press(0.0)], &[foot(0.0), foot(0.0)], 10.0).unwrap();
        assert!((p.x - 0.05).abs() < 1e-12);
        assert!(zmp_from_soles(&[press(1.0), press(1.0)], &[foot(0.0), foot(0.0)], 10.0).is_none());
    }
}
