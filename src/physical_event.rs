//! Physical events against which SPO verdicts are timed (paper result 6, issue 4: a verdict at
//! most 0.2 s after the event it names). The simulated world records the object's ground truth
//! every control period ([`ObjectSample`], never seen by the leaves); [`spo_latencies`] finds, for
//! each verdict, the first sample that shows its event ([`PhysicalEvent`]) and the latency.

use haul_behaviors::leaves::VerdictRecord;
use haul_sim::ObjectTruth;
use nalgebra::Vector3;
use serde_json::{Map, Value, json};

/// A verdict lies about the physics if the object did not move so: the thresholds below say
/// when it did, from ground truth. Each sits well above what the sim shows of an object at rest
/// and well below what the probes need to decide, so the event time is the onset of the motion,
/// not the noise floor nor the verdict's own threshold. At rest under the grasp (measured on
/// the garbage box and the drawer, the seconds before each probe): the floor reaction jitters
/// by 0.05 % of its value, the pose by under 1 µm and 1e-6 rad (rapier's resting penetration
/// is a steady 30-50 µm).
///
/// Lifted (the paper's "saturation", Sec. III-C): the floor reaction on the object, averaged
/// over [`LIFT_EVENT_WINDOW_S`] from a sample on, fell below this fraction of its value at the
/// probe start (the hands then carry the whole weight), or every corner rose [`LIFT_EVENT_M`]
/// since the probe started. Leaving the floor is the floor's reaction reaching zero: once the
/// last corner is off, the solver reports exactly 0 N. 0.1 % is a residue, not a support (at rest
/// the reaction jitters by 0.05 % of its value). It was 1 % until issue 12's box 217 (3.7 kg,
/// tipped 15 mrad onto its far edge by the pull): the hands' reaction closed the last newton on
/// the weight at only 5 N/s as the tipped object followed them, so the floor still held 0.36 N,
/// 1 %, 75 ms before it let go, and the verdict, 0.13 s after the floor let go, was timed 0.206 s
/// after a lift that had not yet happened. On a lift at ramp speed (the garbage box) 1 % and
/// zero are within 10 ms of each other.
pub const LIFT_EVENT_FLOOR_FRACTION: f64 = 0.001;
/// Window of the floor reaction's average in the lift event, s. An object the pull has tipped
/// onto its far bottom edge rests on that edge's two corners, and the solver's reaction there
/// swings with a 4 ms period: measured on a 2.9 kg sweep box (issue 12), between 0.15 and 3.7 N
/// around a mean of 2.5 N, 0.45 s before the edge let go. One such sample near zero is not the
/// object leaving the floor; a 10 ms mean (the tree tick, and two and a half of those periods)
/// is, within its own length.
pub const LIFT_EVENT_WINDOW_S: f64 = 0.010;
/// Lifted, geometrically: the lowest corner rose more than 1 mm (the lowest corner is the last
/// to leave the floor). A quasi-static lift probe stops at the saturation, so the object has
/// risen only a few tenths of a millimetre at the verdict (measured: 0.18 mm on the garbage box)
/// and the force criterion above comes first; this one covers a lift that jumps.
pub const LIFT_EVENT_M: f64 = 0.001;
/// Tilted (the mark that confirms a tilt; its time is the onset, [`TILT_REST_RATE_RAD_S`]): the
/// object tipped *forward* (its z axis turned towards +x, the push direction of
/// the tilt/slide probe, as β of eq. 16) more than 0.002 rad beyond the least forward pitch it
/// had since the probe start (0.1°: at the catalog's grasp heights of 0.65-1.0 m, 1.3-2 mm of hand
/// motion, a tenth of the eq. (20) threshold θ_h,th). Signed and from the running minimum, so
/// that an object an earlier probe had tipped, settling back while this one starts, is not a
/// tilt, and its tilt by this probe counts from where it had settled
/// (issue 12: the leaving-floor pull had tipped objects, and their settling counted as the
/// tilt, 3-4 s before the push tipped them).
pub const TILT_EVENT_RAD: f64 = 0.002;
/// The tilt's onset, found back from the [`TILT_EVENT_RAD`] mark (which confirms the object
/// tipped): the first sample whose forward pitch rate reached [`TILT_ONSET_RATE_RAD_S`] after the
/// object last rested, its pitch rate under this for [`TILT_REST_S`] (both over
/// [`TILT_ONSET_WINDOW_S`]). Since the tilt/slide probe tests θ̇_h over a 0.2 s window too
/// (`spo::tilt_slide`, "Two windows"), it decides at about 1 mrad of real tilt: the 2 mrad mark
/// was no longer the onset. Measured on issue 12's sweep box 224 (seed 2): the pitch crept
/// 0.04 mrad/s under the ramping push, rose from 13.00 s at 2-6 mrad/s, the verdict came at
/// 13.17 s (0.9 mrad), the unloaded push stopped the tip at 1.1 mrad, and the object crept on at
/// 0.6-1.7 mrad/s to the mark at 14.05 s: timed from the mark, the verdict was "0.88 s early",
/// and timed back from it while the rate stayed over 1 mrad/s, it would stop in that creep.
/// Timing from the least pitch fails too: an object the leaving-floor pull left tipped
/// undershoots as it settles (box 26 of seed 1: to −0.5 mrad, then at rest near +0.02 mrad), so
/// it stands "0.5 mrad past its least pitch" from 2 s before the push tips it. A rest is
/// 0.3 mrad/s: three times the at-rest jitter over 10 ms (1e-6 rad), five times the creep under
/// the ramping push; 0.1 s of it is ten ticks of quasi-static holding.
pub const TILT_REST_RATE_RAD_S: f64 = 0.0003;
/// How long the pitch rate must stay under [`TILT_REST_RATE_RAD_S`] to count as a rest, s.
pub const TILT_REST_S: f64 = 0.1;
/// The forward pitch rate that starts a tilt, rad/s, over [`TILT_ONSET_WINDOW_S`]: ten times the
/// at-rest jitter (1e-6 rad over 10 ms), 25 times the creep under the ramping push.
pub const TILT_ONSET_RATE_RAD_S: f64 = 0.001;
/// Window of the rate in [`TILT_ONSET_RATE_RAD_S`], s.
pub const TILT_ONSET_WINDOW_S: f64 = 0.010;
/// Slide onset: the object frame's origin (the centre of its footprint) moved more than 0.5 mm
/// horizontally while the tilt stayed under [`TILT_EVENT_RAD`]. A pure tilt about a bottom edge
/// moves that origin horizontally by only c (1 - cos θ) (c = the origin's distance from the
/// edge, at most 0.33 m in the sweep: 0.7 µm at 0.002 rad), so 0.5 mm is a slide; it is 500
/// times the at-rest jitter. (With 2 mm, the slide verdicts came 15-34 ms *before* the event:
/// the probe sees the hands speed up while the object has moved about a millimetre.) Since the
/// slide is tested at floor level (`trees/strategies/push.yaml`), a slow slide's verdict comes
/// before this mark, on an object moving at 3-5 mm/s (issue 12), so the event is timed back to
/// the motion's onset ([`SLIDE_ONSET_SPEED_M_S`]). A lower mark does not time the onset
/// better: at 0.1 mm, boxes that crept 0.1 mm under the ramping push and slid only later (three
/// of the 500-box sweep) had "events" 0.5-2.3 s before their slides.
pub const SLIDE_EVENT_M: f64 = 0.0005;
/// The slide's onset, timed back from the [`SLIDE_EVENT_M`] mark: the motion that reached it
/// began where the object's horizontal speed last rose to 1 mm/s (over
/// [`SLIDE_ONSET_WINDOW_S`]). At rest the origin jitters by under 1 µm (0.1 mm/s over 10 ms at
/// worst); a creep under the ramping push (three boxes of the sweep crept 0.1 mm over seconds
/// before they slid) stays far below 1 mm/s. Without this, the floor-level slide test's
/// verdicts all came before the 0.5 mm mark (2-32 ms, 129 slides of the 500-box sweep): the
/// mark was 0.1-0.2 s after a slow slide had begun.
pub const SLIDE_ONSET_SPEED_M_S: f64 = 0.001;
/// Window of the speed in [`SLIDE_ONSET_SPEED_M_S`], s.
pub const SLIDE_ONSET_WINDOW_S: f64 = 0.010;

/// One ground-truth sample of the object (world frame, robot_io axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectSample {
    /// Sim time, s.
    pub time_s: f64,
    /// Object frame origin, m.
    pub origin_m: Vector3<f64>,
    /// The object's z axis in the world.
    pub up: Vector3<f64>,
    /// Lowest z of any box corner, m.
    pub lowest_corner_z_m: f64,
    /// Normal force of the floor on the object, N.
    pub floor_normal_force_n: f64,
}

impl ObjectSample {
    /// The object's pitch towards +x (the robot's forward at the start), rad: positive when its
    /// top leans away from the robot, the sign of β (eq. 16).
    pub fn forward_pitch_rad(&self) -> f64 {
        self.up.x.atan2(self.up.z)
    }

    pub(crate) fn from_truth(time_s: f64, o: &ObjectTruth) -> Self {
        ObjectSample {
            time_s,
            origin_m: o.pose.translation.vector,
            up: o.pose.rotation * Vector3::z(),
            lowest_corner_z_m: o.lowest_corner_z_m,
            floor_normal_force_n: o.floor.normal_force_n,
        }
    }
}

/// The physical event an SPO verdict claims.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PhysicalEvent {
    /// The object left the floor (verdict `lifted`; the reaction force saturates then).
    Lift,
    /// The object started to tilt (verdict `tilt`).
    Tilt,
    /// The object started to slide (verdict `slide`).
    Slide,
}

impl PhysicalEvent {
    /// The event a verdict label names; `None` for `still` (nothing happened) and for labels
    /// of other probes.
    pub fn for_verdict(verdict: &str) -> Option<Self> {
        match verdict {
            "lifted" => Some(PhysicalEvent::Lift),
            "tilt" => Some(PhysicalEvent::Tilt),
            "slide" => Some(PhysicalEvent::Slide),
            _ => None,
        }
    }

    /// Its name in the summary and the trace.
    pub fn name(self) -> &'static str {
        match self {
            PhysicalEvent::Lift => "lift",
            PhysicalEvent::Tilt => "tilt",
            PhysicalEvent::Slide => "slide",
        }
    }

    /// Whether `ahead[0]` shows this event relative to `s0`, the sample at the probe start, given
    /// the least forward pitch since then, `min_pitch_rad` (see [`TILT_EVENT_RAD`]). `ahead` is
    /// the record from that sample on (the lift event averages the floor reaction over
    /// [`LIFT_EVENT_WINDOW_S`] of it).
    fn seen(self, s0: &ObjectSample, ahead: &[ObjectSample], min_pitch_rad: f64) -> bool {
        let s = &ahead[0];
        let tilt_rad = s.forward_pitch_rad() - min_pitch_rad;
        match self {
            PhysicalEvent::Lift => {
                let window = ahead
                    .iter()
                    .take_while(|a| a.time_s < s.time_s + LIFT_EVENT_WINDOW_S - 1e-9);
                let (sum_n, count) = window.fold((0.0, 0usize), |(sum, n), a| {
                    (sum + a.floor_normal_force_n, n + 1)
                });
                let mean_n = sum_n / count.max(1) as f64;
                // Only a whole window counts (the record, cut at the next probe's start, may
                // end inside it).
                let whole = ahead
                    .last()
                    .is_some_and(|a| a.time_s >= s.time_s + LIFT_EVENT_WINDOW_S - 1e-9);
                whole && mean_n < LIFT_EVENT_FLOOR_FRACTION * s0.floor_normal_force_n
                    || s.lowest_corner_z_m - s0.lowest_corner_z_m > LIFT_EVENT_M
            }
            PhysicalEvent::Tilt => tilt_rad > TILT_EVENT_RAD,
            PhysicalEvent::Slide => {
                let d = s.origin_m - s0.origin_m;
                d.x.hypot(d.y) > SLIDE_EVENT_M && tilt_rad <= TILT_EVENT_RAD
            }
        }
    }
}

/// An SPO verdict timed against the ground truth.
#[derive(Clone, Debug, PartialEq)]
pub struct SpoLatency {
    /// The verdict as the leaf recorded it.
    pub verdict: VerdictRecord,
    /// The event the verdict names (`None` for `still`).
    pub event: Option<PhysicalEvent>,
    /// Sim time of the first sample after the probe start that shows the event, s; `None` if
    /// there is no event to look for or the object never moved so before the next probe.
    pub event_s: Option<f64>,
    /// `verdict.time_s - event_s`, s (negative: the verdict came before the physics).
    pub latency_s: Option<f64>,
}

impl SpoLatency {
    /// The summary entry: probe, verdict, start_s, time_s, event, event_s, latency_s, values.
    pub fn to_json(&self) -> Value {
        let v = &self.verdict;
        let values: Map<String, Value> = v
            .values
            .iter()
            .map(|(k, x)| (k.clone(), json!(x)))
            .collect();
        json!({
            "probe": v.probe,
            "verdict": v.verdict,
            "start_s": v.start_s,
            "time_s": v.time_s,
            "event": self.event.map(PhysicalEvent::name),
            "event_s": self.event_s,
            "latency_s": self.latency_s,
            "values": values,
        })
    }
}

/// Times every verdict against `samples` (ascending in time). A verdict's event is looked for
/// from its probe's start up to the next verdict's probe start (or the end of the record).
pub fn spo_latencies(verdicts: &[VerdictRecord], samples: &[ObjectSample]) -> Vec<SpoLatency> {
    verdicts
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let event = PhysicalEvent::for_verdict(&v.verdict);
            let end_s = verdicts.get(i + 1).map_or(f64::INFINITY, |n| n.start_s);
            let event_s = event.and_then(|e| {
                // The sample at the probe start is the reference (1e-9 s: times are sums of the
                // 1 ms period, the start a multiple of the 10 ms tick).
                let from = samples.partition_point(|s| s.time_s < v.start_s - 1e-9);
                let s0 = samples.get(from)?;
                let upto = samples
                    .partition_point(|s| s.time_s < end_s - 1e-9)
                    .max(from);
                let record = &samples[from..upto];
                let mut min_pitch_rad = f64::INFINITY;
                let seen = (0..record.len()).find(|&i| {
                    min_pitch_rad = min_pitch_rad.min(record[i].forward_pitch_rad());
                    e.seen(s0, &record[i..], min_pitch_rad)
                })?;
                let onset = match e {
                    PhysicalEvent::Slide => slide_onset(record, seen),
                    PhysicalEvent::Tilt => tilt_onset(record, seen),
                    PhysicalEvent::Lift => seen,
                };
                Some(record[onset].time_s)
            });
            SpoLatency {
                verdict: v.clone(),
                event,
                event_s,
                latency_s: event_s.map(|t| v.time_s - t),
            }
        })
        .collect()
}

/// The start of the motion that carried the object past [`SLIDE_EVENT_M`] at `record[seen]`:
/// the earliest sample from which on, up to `seen`, the object's horizontal speed over the last
/// [`SLIDE_ONSET_WINDOW_S`] stayed at or above [`SLIDE_ONSET_SPEED_M_S`]; `seen` itself when it
/// was slower there (a creep past the mark).
fn slide_onset(record: &[ObjectSample], seen: usize) -> usize {
    let speed_m_s = |k: usize| {
        let j = window_start(record, k, SLIDE_ONSET_WINDOW_S);
        let dt = record[k].time_s - record[j].time_s;
        let d = record[k].origin_m - record[j].origin_m;
        if dt > 0.0 { d.x.hypot(d.y) / dt } else { 0.0 }
    };
    let mut onset = seen;
    while onset > 0 && speed_m_s(onset) >= SLIDE_ONSET_SPEED_M_S {
        onset -= 1;
    }
    if onset == seen { seen } else { onset + 1 }
}

/// The start of the tilt confirmed at `record[seen]` ([`TILT_REST_RATE_RAD_S`]): the first sample
/// up to `seen` whose forward pitch rate reached [`TILT_ONSET_RATE_RAD_S`] after the last rest
/// (the rate under [`TILT_REST_RATE_RAD_S`] in magnitude for [`TILT_REST_S`]) that ended before
/// it; without a rest, the first such sample of the record; `seen` when none reached it.
fn tilt_onset(record: &[ObjectSample], seen: usize) -> usize {
    let rate_rad_s = |k: usize| {
        let j = window_start(record, k, TILT_ONSET_WINDOW_S);
        let dt = record[k].time_s - record[j].time_s;
        let d = record[k].forward_pitch_rad() - record[j].forward_pitch_rad();
        if dt > 0.0 { d / dt } else { 0.0 }
    };
    let rate: Vec<f64> = (0..=seen).map(rate_rad_s).collect();
    // The end of the last rest before `seen`: walking back, the first sample at which the rate
    // had stayed at rest for TILT_REST_S.
    let mut rest_end = None;
    let mut rest_from = None;
    for k in (0..seen).rev() {
        if rate[k].abs() < TILT_REST_RATE_RAD_S {
            let from = *rest_from.get_or_insert(k);
            if record[from].time_s - record[k].time_s >= TILT_REST_S - 1e-9 {
                rest_end = Some(from);
                break;
            }
        } else {
            rest_from = None;
        }
    }
    let start = rest_end.map_or(0, |r| r + 1);
    (start..=seen)
        .find(|&k| rate[k] >= TILT_ONSET_RATE_RAD_S)
        .unwrap_or(seen)
}

/// The first sample no older than `window_s` before `record[k]` (1e-9 s of slack: sample times
/// are sums of the control period), for the onset rates above.
fn window_start(record: &[ObjectSample], k: usize, window_s: f64) -> usize {
    let t = record[k].time_s - window_s + 1e-9;
    record[..k].partition_point(|s| s.time_s < t)
}
