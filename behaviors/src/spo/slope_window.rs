//! A sliding window over sim time with a least-squares slope, for the SPO detectors.
//!
//! # Latency of a slope test (used by both detectors to argue their bounds)
//! Let a signal be flat and then ramp at rate `s` from time t_e (or ramp and then go flat). The
//! least-squares slope over a window of length W, of which a fraction u lies after the kink, is
//! `s · (3u² − 2u³)` for flat-then-ramp (and `s · (1 − 3u² + 2u³)` for ramp-then-flat): from
//! the normal equations, slope = 12/W³ ∫ (t − W/2) g(t) dt with g the hinge. So a test
//! "slope > q·s" fires once 3u² − 2u³ > q, i.e. u·W after the kink, and at the latest one
//! window length W after it (plus one sample period), whatever q < 1.

use std::collections::VecDeque;

/// Samples `(t_s, value)` no older than `length_s` before the newest.
#[derive(Clone, Debug, PartialEq)]
pub struct SlopeWindow {
    length_s: f64,
    samples: VecDeque<(f64, f64)>,
}

impl SlopeWindow {
    /// A window of `length_s` seconds of sim time (must be positive; checked by the caller).
    pub fn new(length_s: f64) -> SlopeWindow {
        SlopeWindow {
            length_s,
            samples: VecDeque::new(),
        }
    }

    /// Adds a sample and drops those older than the window. The caller guarantees that times
    /// increase and values are finite.
    pub fn push(&mut self, t_s: f64, value: f64) {
        self.samples.push_back((t_s, value));
        // A relative 1e-9 slack keeps the sample exactly one window old despite rounding.
        let oldest = t_s - self.length_s * (1.0 + 1e-9);
        while self.samples.front().is_some_and(|&(t, _)| t < oldest) {
            self.samples.pop_front();
        }
    }

    /// Time span covered by the samples, s.
    pub fn span_s(&self) -> f64 {
        match (self.samples.front(), self.samples.back()) {
            (Some(a), Some(b)) => b.0 - a.0,
            _ => 0.0,
        }
    }

    /// Whether the window covers at least half its length with at least 3 samples (so a slope
    /// is defined and not dominated by a single sample's noise).
    pub fn ready(&self) -> bool {
        self.samples.len() >= 3 && self.span_s() >= 0.5 * self.length_s
    }

    /// Whether the samples span the whole window length (up to rounding of the sample times).
    pub fn full(&self) -> bool {
        self.span_s() >= self.length_s * (1.0 - 1e-6)
    }

    /// Least-squares slope, value units per second; `None` until [`SlopeWindow::ready`].
    pub fn slope(&self) -> Option<f64> {
        if !self.ready() {
            return None;
        }
        let n = self.samples.len() as f64;
        let (st, sv) = self
            .samples
            .iter()
            .fold((0.0, 0.0), |(a, b), &(t, v)| (a + t, b + v));
        let (mt, mv) = (st / n, sv / n);
        let (mut num, mut den) = (0.0, 0.0);
        for &(t, v) in &self.samples {
            num += (t - mt) * (v - mv);
            den += (t - mt) * (t - mt);
        }
        (den > 0.0).then(|| num / den)
    }

    /// Mean of the values in the window; `None` when empty.
    pub fn mean(&self) -> Option<f64> {
        if self.samples.is_empty() {
            return None;
        }
        Some(self.samples.iter().map(|s| s.1).sum::<f64>() / self.samples.len() as f64)
    }

    /// Forgets every sample.
    pub fn clear(&mut self) {
        self.samples.clear();
    }
}
