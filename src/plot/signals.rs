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

/// A phase of the mission: its name and time interval, s.
pub type Phase = (String, f64, f64);

/// The mission's phases from its record: each probe (start to verdict), the re-grasp between
/// the last probe and an execution, each `execute_strategy` run (its start note to its last
/// note), and the release after the last execution (to the end of the record).
pub fn phases(record: &MissionRecord) -> Vec<Phase> {
    let mut out: Vec<Phase> = record
        .verdicts
        .iter()
        .map(|v| (format!("probe: {}", v.probe), v.start_s, v.time_s))
        .collect();
    let exec: Vec<&(f64, String)> = record
        .notes
        .iter()
        .filter(|(_, n)| n.starts_with("execute_strategy: "))
        .collect();
    let end_s = record.samples.last().map_or(0.0, |s| s.time_s);
    let starts: Vec<usize> = (0..exec.len())
        .filter(|&i| exec[i].1.contains(" with grasp `"))
        .collect();
    let mut last_end = None;
    for (k, &i) in starts.iter().enumerate() {
        let t0 = exec[i].0;
        let next = starts.get(k + 1).map_or(exec.len(), |&j| j);
        let t1 = if next > i + 1 {
            exec[next - 1].0
        } else {
            starts.get(k + 1).map_or(end_s, |&j| exec[j].0)
        };
        let probe_end = record
            .verdicts
            .iter()
            .map(|v| v.time_s)
            .filter(|t| *t <= t0)
            .fold(f64::NEG_INFINITY, f64::max);
        let from = probe_end.max(last_end.unwrap_or(f64::NEG_INFINITY));
        if from.is_finite() && t0 - from > 0.05 {
            out.push(("re-grasp".into(), from, t0));
        }
        out.push(("execute".into(), t0, t1));
        last_end = Some(t1);
    }
    if let Some(t) = last_end
        && end_s - t > 0.05
    {
        out.push(("release".into(), t, end_s));
    }
    out
}
