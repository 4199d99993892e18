//! The hands' measured forces averaged over the last few control periods, for leaves that
//! read a force once per tree tick.
//!
//! A tree ticks every 10 control periods of 1 ms. A leaf that reads the wrist force at its tick
//! sees one reading, with the sensor's whole white noise (0.3 N per reading for HRP-2-class
//! wrist sensors, `../shared/hrp2/FACTS.md`); the mean of the last [`FORCE_MEAN_PERIODS`]
//! readings has √10 ≈ 3.2 times less, and lags the signal by half the window (5 ms), a
//! twentieth of the leaving-floor probe's 0.15 s slope window.

use nalgebra::Vector3;

/// Control periods the mean spans (one tree tick of 10 ms at the 1 ms period).
pub const FORCE_MEAN_PERIODS: usize = 10;

/// A running mean of both hands' measured forces (world, N, robot_io sign).
#[derive(Clone, Debug, Default)]
pub struct HandForceMean {
    ring: [[Vector3<f64>; 2]; FORCE_MEAN_PERIODS],
    len: usize,
    next: usize,
}

impl HandForceMean {
    /// Adds one control period's readings `[left, right]`.
    pub fn push(&mut self, forces: [Vector3<f64>; 2]) {
        self.ring[self.next] = forces;
        self.next = (self.next + 1) % FORCE_MEAN_PERIODS;
        self.len = (self.len + 1).min(FORCE_MEAN_PERIODS);
    }

    /// The mean over the readings held (at most [`FORCE_MEAN_PERIODS`]), `[left, right]`; zero
    /// before the first reading.
    pub fn mean(&self) -> [Vector3<f64>; 2] {
        let mut sum = [Vector3::zeros(); 2];
        for f in &self.ring[..self.len] {
            sum[0] += f[0];
            sum[1] += f[1];
        }
        let n = self.len.max(1) as f64;
        [sum[0] / n, sum[1] / n]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mean_spans_the_last_ten_readings() {
        let mut m = HandForceMean::default();
        assert_eq!(m.mean(), [Vector3::zeros(); 2]);
        for k in 0..25 {
            let v = Vector3::new(k as f64, 0.0, -(k as f64));
            m.push([v, 2.0 * v]);
        }
        // Readings 15..=24: mean 19.5.
        let [l, r] = m.mean();
        assert!((l.x - 19.5).abs() < 1e-12 && (l.z + 19.5).abs() < 1e-12);
        assert!((r.x - 39.0).abs() < 1e-12);
    }
}
