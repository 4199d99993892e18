//! Wrist force/torque offset calibration ("tare"), the first thing a real robot does with its
//! wrist sensors (hrpsys-base's `RemoveForceSensorLinkOffset` and mc_rtc's force-sensor
//! calibration do the same): while a hand is free, its sensor, compensated for the hand's own
//! mass, should read zero, so what it reads is the sensor's offset, and that offset is
//! subtracted from every later reading.
//!
//! Why it matters: an offset that the impedance control (eq. (27)) takes for a push moves the
//! hand to cancel it. Measured on a 6.1 kg box on casters (μ 0.037, so 2.2 N of friction) with
//! HRP-2-class noise (offsets up to ±1 N per axis): before the tilt/slide probe pushed, the
//! hands had dragged the box 9 mm (5 mm back, 8 mm sideways) at about 1 mm/s, and the slide
//! verdict came 1.14 s after the box had begun to move.
//!
//! The calibration window is the first [`TARE_WINDOW_S`] of the run: every mission starts with
//! the hands at the robot's sides, far from any object. A hand that holds (its gripper says so)
//! or reads more than [`TARE_CONTACT_FORCE_N`] or [`TARE_CONTACT_TORQUE_NM`] during the window
//! is not free: it is not calibrated (offset zero). Offsets are in each sensor's own frame,
//! where they are constant; an exact sensor reads exactly zero there, so its offset is exactly
//! zero and nothing changes.

use nalgebra::Vector3;

use crate::robot_io::Wrench;

/// Length of the calibration window from the first reading, s (200 readings at 1 ms: the mean
/// of HRP-2-class wrist noise, σ 0.3 N, is then known to 0.02 N).
pub const TARE_WINDOW_S: f64 = 0.2;

/// A hand whose sensor reads more force than this during the window touches something, N (the
/// offset bound of `../shared/hrp2/FACTS.md`, 1 N per axis, is 1.7 N in norm; noise adds 1.5 N
/// at 5σ).
pub const TARE_CONTACT_FORCE_N: f64 = 4.0;

/// ... or more torque than this, N·m (offsets up to 0.05 N·m per axis, noise σ 0.01 N·m).
pub const TARE_CONTACT_TORQUE_NM: f64 = 0.2;

/// A running sum of one hand's readings: force, N; torque, N·m; how many.
type ReadingSum = (Vector3<f64>, Vector3<f64>, usize);

/// The calibration of both wrist sensors, `[left, right]`.
#[derive(Clone, Debug)]
pub struct WristTare {
    /// Time of the first reading, s.
    start_s: Option<f64>,
    /// Sum of each free hand's readings so far, and their count; `None` once a hand was found
    /// not free.
    sums: [Option<ReadingSum>; 2],
    /// The offsets, once the window is over.
    offsets: Option<[Wrench; 2]>,
}

impl Default for WristTare {
    /// [`WristTare::new`]: both hands still to be calibrated.
    fn default() -> Self {
        Self::new()
    }
}

impl WristTare {
    /// A calibration that has not seen a reading yet.
    pub fn new() -> Self {
        WristTare {
            start_s: None,
            sums: [Some((Vector3::zeros(), Vector3::zeros(), 0)); 2],
            offsets: None,
        }
    }

    /// The offsets found, sensor frames (`None` during the window).
    pub fn offsets(&self) -> Option<&[Wrench; 2]> {
        self.offsets.as_ref()
    }

    /// Takes one reading of both sensors (`raw`, sensor frames) at `time_s` with the grippers'
    /// `holding` flags, and returns the readings with the offsets removed (unchanged during
    /// the window).
    pub fn update(&mut self, time_s: f64, raw: &[Wrench; 2], holding: [bool; 2]) -> [Wrench; 2] {
        if let Some(off) = &self.offsets {
            return [0, 1].map(|i| Wrench {
                force: raw[i].force - off[i].force,
                torque: raw[i].torque - off[i].torque,
            });
        }
        let start = *self.start_s.get_or_insert(time_s);
        for (i, sum) in self.sums.iter_mut().enumerate() {
            let free = !holding[i]
                && raw[i].force.norm() <= TARE_CONTACT_FORCE_N
                && raw[i].torque.norm() <= TARE_CONTACT_TORQUE_NM;
            match sum {
                Some((f, t, n)) if free => {
                    *f += raw[i].force;
                    *t += raw[i].torque;
                    *n += 1;
                }
                _ => *sum = None,
            }
        }
        if time_s - start >= TARE_WINDOW_S {
            let off = self.sums.map(|s| match s {
                Some((f, t, n)) if n > 0 => Wrench {
                    force: f / n as f64,
                    torque: t / n as f64,
                },
                _ => Wrench::default(),
            });
            tracing::debug!(
                target: "haul_behaviors::control",
                t = time_s,
                left_n = ?off[0].force.as_slice(),
                right_n = ?off[1].force.as_slice(),
                "wrist sensors calibrated: offsets (sensor frames)"
            );
            self.offsets = Some(off);
        }
        *raw
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(f: [f64; 3], t: [f64; 3]) -> Wrench {
        Wrench {
            force: Vector3::from(f),
            torque: Vector3::from(t),
        }
    }

    /// A deterministic zero-mean "noise": alternating signs, so a window's mean is exact.
    fn wiggle(k: usize) -> f64 {
        if k.is_multiple_of(2) { 0.3 } else { -0.3 }
    }

    #[test]
    fn a_free_hand_is_calibrated_and_its_offset_removed() {
        let mut tare = WristTare::new();
        let bias = w([0.8, -0.6, 0.4], [0.03, 0.0, -0.02]);
        let mut k = 0;
        let mut t = 0.0;
        while tare.offsets().is_none() {
            let n = wiggle(k);
            let raw = [
                w(
                    [bias.force.x + n, bias.force.y, bias.force.z - n],
                    bias.torque.into(),
                ),
                w([n, 0.0, 0.0], [0.0; 3]),
            ];
            let out = tare.update(t, &raw, [false, false]);
            assert_eq!(out, raw, "readings pass unchanged during the window");
            k += 1;
            t += 0.001;
        }
        // The window's readings came in pairs of opposite noise (its count is odd: the last one
        // is off by 0.3 / n), so the offset is the bias within 0.3 / 201.
        let off = tare.offsets().unwrap();
        assert!((off[0].force - bias.force).norm() < 0.3 / 200.0 * 2.0);
        assert!((off[0].torque - bias.torque).norm() < 1e-12);
        // A push of 10 N on the calibrated hand reads 10 N.
        let pushed = [
            w(
                [bias.force.x + 10.0, bias.force.y, bias.force.z],
                bias.torque.into(),
            ),
            w([0.0; 3], [0.0; 3]),
        ];
        let out = tare.update(t, &pushed, [false, false]);
        assert!((out[0].force - Vector3::new(10.0, 0.0, 0.0)).norm() < 0.01);
        assert!(out[0].torque.norm() < 1e-12);
    }

    #[test]
    fn an_exact_sensor_reads_exactly_as_before() {
        let mut tare = WristTare::new();
        let zero = [Wrench::default(); 2];
        for k in 0..=200 {
            tare.update(k as f64 * 0.001, &zero, [false, false]);
        }
        let off = tare.offsets().expect("the window is over");
        assert_eq!(off, &zero);
        let f = [w([1.25, -3.5, 7.0], [0.1, 0.2, 0.3]); 2];
        assert_eq!(tare.update(0.3, &f, [false, false]), f);
    }

    #[test]
    fn a_holding_or_touching_hand_is_not_calibrated() {
        let mut tare = WristTare::new();
        for k in 0..=200 {
            let raw = [
                w([0.5, 0.0, 0.0], [0.0; 3]),
                w([0.5, 0.0, if k == 100 { 6.0 } else { 0.0 }], [0.0; 3]),
            ];
            tare.update(k as f64 * 0.001, &raw, [true, false]);
        }
        let off = tare.offsets().expect("the window is over");
        assert_eq!(off[0], Wrench::default(), "the left hand held");
        assert_eq!(off[1], Wrench::default(), "the right hand touched (6 N)");
    }
}
