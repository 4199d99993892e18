//! How far the object's lowest bottom corner has risen, from what the hands see (issue 12):
//! the Object Leaving Floor Detection's geometric half.
//!
//! The force test of [`crate::spo::LeavingFloorDetector`] sees the reaction stop following the
//! command. A lifted object does that, but so does an object that starts to *tip* under the
//! pull: grasped behind its centre of mass (the usual case, the grasp pair sits near the face
//! the robot faces), the pair lifts the near side first once `2 f (d − x_g) ≥ m g (d − x_c)`
//! (moments about the far bottom edge), well below the weight. Held stiffly, the object then
//! turns about that edge as far as the hands' torque allows, the hands rise `L θ` (L the grasp's
//! horizontal distance from the edge), and while they move the reaction lags the command by the
//! hands' damping times their speed: for a few tenths of a second it looks saturated, then
//! follows again. Measured on a 10.6 kg box (weight 104 N, grasp 0.58 m behind its far edge):
//! the reaction flattened at 37.5 N, its tipping force `m g (0.22 / 0.58)` = 39 N, and the hands
//! rose 1.0 mm/s while the object turned 1.8 mrad/s, `L θ̇` = 1.05 mm/s: a pure turn about the
//! far edge, nothing off the floor.
//!
//! Leaving the floor means the *last* point on it rising. The object is rigid and the robot
//! knows its shape (kinematic parameters, paper Fig. 3), so the rise of every bottom corner
//! follows from the grasp midpoint's rise and the object's small turn:
//!
//! `Δz_c = Δz_g − θ r_x + φ r_y`,
//!
//! with `r` the corner's offset from the grasp midpoint at the probe start (world), θ the
//! forward pitch (positive when the top moves away from the robot, the sign of β, eq. 16) and
//! φ the roll (positive when the left side rises), both small. The lowest corner's rise is the
//! minimum over the corners: about zero while the object stands or pivots on an edge or corner,
//! and the whole object's rise once it hangs from the hands.
//!
//! With sensor noise the estimate scatters from sample to sample (the grip's turn comes from the
//! wrist torques, each lever `r_x` multiplies it) and drifts, measured, by up to 0.085 mm
//! while the pull tips the object; the detector therefore asks for `lift_rise_m` over
//! `rise_confirm_samples` consecutive samples (see [`crate::spo::LeavingFloorConfig`]).

use nalgebra::{Point3, Vector3};

/// The bottom corners of an object relative to the grasp midpoint, for
/// [`FloorClearance::lowest_rise_m`].
#[derive(Clone, Debug, PartialEq)]
pub struct FloorClearance {
    offsets_m: Vec<Vector3<f64>>,
}

impl FloorClearance {
    /// From the object's bottom corners (world, m; the contact hull's vertices) and the grasp
    /// midpoint (world, m), both at the probe start. Returns `None` without corners.
    pub fn new(corners_world_m: &[Point3<f64>], grasp_mid_m: &Point3<f64>) -> Option<Self> {
        if corners_world_m.is_empty() {
            return None;
        }
        Some(FloorClearance {
            offsets_m: corners_world_m.iter().map(|c| c - grasp_mid_m).collect(),
        })
    }

    /// Rise of the lowest corner, m, for the grasp midpoint's rise `dz_grasp_m` (the object's
    /// point there, not the hand's: net of the grip's stretch), the forward pitch `pitch_rad`
    /// and the left-up roll `roll_rad` of the object since the probe start (small angles).
    pub fn lowest_rise_m(&self, dz_grasp_m: f64, pitch_rad: f64, roll_rad: f64) -> f64 {
        self.offsets_m
            .iter()
            .map(|r| dz_grasp_m - pitch_rad * r.x + roll_rad * r.y)
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 0.6 m deep, 0.3 m wide box with its near face at x = 0, grasped 0.06 m behind the near
    /// face at 0.8 m: corners at x = 0 and 0.6, y = ±0.15.
    fn boxed() -> FloorClearance {
        let c: Vec<Point3<f64>> = [(0.0, 0.15), (0.0, -0.15), (0.6, 0.15), (0.6, -0.15)]
            .iter()
            .map(|&(x, y)| Point3::new(x, y, 0.0))
            .collect();
        FloorClearance::new(&c, &Point3::new(0.06, 0.0, 0.8)).unwrap()
    }

    #[test]
    fn a_turn_about_the_far_edge_leaves_the_floor_where_it_was() {
        // Tipped forward by θ about the far edge (x = 0.6): the grasp rises (0.6 − 0.06) θ.
        let th = 0.004;
        let rise = boxed().lowest_rise_m(0.54 * th, th, 0.0);
        assert!(rise.abs() < 1e-12, "{rise}");
    }

    #[test]
    fn a_turn_about_the_near_edge_leaves_the_floor_where_it_was() {
        // Tipped backward (top towards the robot) about the near edge: the grasp, 0.06 m from
        // it, rises 0.06 |θ|.
        let th: f64 = -0.01;
        let rise = boxed().lowest_rise_m(0.06 * th.abs(), th, 0.0);
        assert!(rise.abs() < 1e-12, "{rise}");
    }

    #[test]
    fn a_roll_about_the_right_edge_leaves_the_floor_where_it_was() {
        // Left side up by φ about the right edge (y = −0.15): the grasp midpoint rises 0.15 φ.
        let phi = 0.003;
        let rise = boxed().lowest_rise_m(0.15 * phi, 0.0, phi);
        assert!(rise.abs() < 1e-12, "{rise}");
    }

    #[test]
    fn a_lift_raises_every_corner() {
        // Risen 0.2 mm and turned a little forward as it hangs: the far corners rise least.
        let rise = boxed().lowest_rise_m(2e-4 + 0.54 * 1e-4, 1e-4, 0.0);
        assert!((rise - 2e-4).abs() < 1e-12, "{rise}");
    }

    #[test]
    fn no_corners_no_clearance() {
        assert!(FloorClearance::new(&[], &Point3::origin()).is_none());
    }
}
