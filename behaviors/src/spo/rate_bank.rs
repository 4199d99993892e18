//! Least-squares rates of a fixed set of signals over several window lengths at once, for a
//! probe whose key-motion patterns name their own rate windows (`strategy::key_motion`, "Rate
//! windows").

use super::slope_window::SlopeWindow;

/// One [`SlopeWindow`] per signal for each window length: the probe's own length first, then
/// every other length a pattern names.
#[derive(Clone, Debug, PartialEq)]
pub struct RateBank<const N: usize> {
    banks: Vec<(f64, [SlopeWindow; N])>,
}

impl<const N: usize> RateBank<N> {
    /// Windows of `default_s` and of each of `extra_s` (s, positive and finite; checked by the
    /// caller). A length equal to one already present shares its windows.
    pub fn new(default_s: f64, extra_s: &[f64]) -> RateBank<N> {
        let mut banks: Vec<(f64, [SlopeWindow; N])> = Vec::new();
        for &w in std::iter::once(&default_s).chain(extra_s) {
            if !banks.iter().any(|(l, _)| *l == w) {
                banks.push((w, std::array::from_fn(|_| SlopeWindow::new(w))));
            }
        }
        RateBank { banks }
    }

    /// Adds one sample of every signal at `t_s` (times increase, values finite: the caller
    /// checks).
    pub fn push(&mut self, t_s: f64, values: &[f64; N]) {
        for (_, ws) in &mut self.banks {
            for (w, &v) in ws.iter_mut().zip(values) {
                w.push(t_s, v);
            }
        }
    }

    /// The windows of length `window_s` (`None`: the probe's own); `None` for a length the
    /// bank was not built with.
    pub fn windows(&self, window_s: Option<f64>) -> Option<&[SlopeWindow; N]> {
        match window_s {
            None => self.banks.first().map(|(_, ws)| ws),
            Some(w) => self.banks.iter().find(|(l, _)| *l == w).map(|(_, ws)| ws),
        }
    }

    /// The probe's own window length, s.
    pub fn default_s(&self) -> f64 {
        self.banks[0].0
    }
}
