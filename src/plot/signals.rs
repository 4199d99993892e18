//! Reading the figures' data out of a [`MissionRecord`]: verdicts, their values, time windows.

use haul_behaviors::leaves::{MissionRecord, SignalSample, VerdictRecord};

/// The last verdict of `probe` (`leaving_floor`, `tilt_slide`): the one the tree acted on when
/// a probe was repeated.
pub fn last_verdict<'a>(record: &'a MissionRecord, probe: &str) -> Option<&'a VerdictRecord> {
    record.verdicts.iter().rev().find(|v| v.probe == probe)
}

/// The value `name` of a verdict (e.g. `f_z_th_n`), if recorded and finite.
pub fn verdict_value(verdict: &VerdictRecord, name: &str) -> Option<f64> {
    verdict
        .values
        .iter()
        .find(|(n, _)| n == name)
        .map(|(_, v)| *v)
        .filter(|v| v.is_finite())
}

/// The samples with `t0_s <= time_s <= t1_s`, in recorded order.
pub fn samples_between(record: &MissionRecord, t0_s: f64, t1_s: f64) -> Vec<&SignalSample> {
    record
        .samples
        .iter()
        .filter(|s| s.time_s >= t0_s && s.time_s <= t1_s)
        .collect()
}

/// `(time_s, f(sample))` for every sample.
pub fn trace(samples: &[&SignalSample], f: impl Fn(&SignalSample) -> f64) -> Vec<(f64, f64)> {
    samples.iter().map(|s| (s.time_s, f(s))).collect()
}
