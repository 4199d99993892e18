//! Quantisation and the delta coding of recorded channels: what keeps a replay small.
//!
//! Positions are integer millimetres, quaternion components integers in units of 1e-4,
//! forces integers in units of 0.1 N. A [`Channels`] group stores `stride` integers per frame;
//! frame 0 is stored as is and every later frame as its difference from the previous one, per
//! channel (a standing robot's frames are mostly zeros). Non-finite inputs quantise to 0, so a
//! bad sample never breaks the file.

use nalgebra::UnitQuaternion;
use serde_json::{Value, json};

fn q(x: f64, unit: f64) -> i64 {
    let v = (x / unit).round();
    if v.is_finite() {
        v.clamp(-1e12, 1e12) as i64
    } else {
        0
    }
}

/// Metres to integer millimetres.
pub fn mm(x_m: f64) -> i64 {
    q(x_m, 1e-3)
}

/// Newtons to integer tenths of a newton.
pub fn dn(x_n: f64) -> i64 {
    q(x_n, 0.1)
}

/// A value in units of 1e-4 (quaternion components, radians).
pub fn e4(x: f64) -> i64 {
    q(x, 1e-4)
}

/// A unit quaternion as `[x, y, z, w]` in 1e-4 units, with `w >= 0` (the same rotation).
pub fn quat(r: &UnitQuaternion<f64>) -> [i64; 4] {
    let c = r.coords;
    let s = if c.w < 0.0 { -1.0 } else { 1.0 };
    [e4(s * c.x), e4(s * c.y), e4(s * c.z), e4(s * c.w)]
}

/// A delta-coded group of channels, `stride` integers per frame.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Channels {
    stride: usize,
    last: Vec<i64>,
    data: Vec<i64>,
    frames: usize,
}

impl Channels {
    /// An empty group of `stride` channels.
    pub fn new(stride: usize) -> Self {
        Channels {
            stride,
            last: vec![0; stride],
            data: Vec::new(),
            frames: 0,
        }
    }

    /// Appends one frame; `values` shorter than the stride are padded with 0, longer ones cut.
    pub fn push(&mut self, values: &[i64]) {
        for c in 0..self.stride {
            let v = values.get(c).copied().unwrap_or(0);
            self.data.push(v - self.last[c]);
            self.last[c] = v;
        }
        self.frames += 1;
    }

    /// Frames stored.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// The group as JSON: `{stride, delta}` (`delta` has `frames * stride` integers).
    pub fn to_json(&self) -> Value {
        json!({"stride": self.stride, "delta": self.data})
    }

    /// Decodes back to absolute values, frame-major (tests, and readers in Rust).
    pub fn decode(&self) -> Vec<i64> {
        let mut acc = vec![0; self.stride];
        let mut out = Vec::with_capacity(self.data.len());
        for (i, d) in self.data.iter().enumerate() {
            let c = i % self.stride;
            acc[c] += d;
            out.push(acc[c]);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delta_coding_round_trips_and_bad_numbers_become_zero() {
        let mut c = Channels::new(2);
        c.push(&[5, -3]);
        c.push(&[7]);
        c.push(&[7, 1, 99]);
        assert_eq!(c.decode(), vec![5, -3, 7, 0, 7, 1]);
        assert_eq!(c.frames(), 3);
        assert_eq!(mm(f64::NAN), 0);
        assert_eq!(mm(0.0015), 2);
        assert_eq!(dn(-24.53), -245);
        let r = UnitQuaternion::from_euler_angles(0.0, 0.0, 3.0);
        let q = quat(&r);
        assert!(q[3] >= 0);
    }
}
