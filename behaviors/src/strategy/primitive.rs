//! The primitives an object motion r(t) (eq. 1) is composed of, as written in strategy YAML.
//!
//! ```yaml
//! motion:
//!   cycles: 3                      # the step list is repeated this many times
//!   keep_heading: false            # true: each cycle's last vertical turn corrects the heading
//!   until_out_of_reach: false      # true: cycles is a maximum, stop when the arms reach no more
//!   until_goal: {tolerance_m: 0.05, max_cycles: 40}  # with a goal: repeat until there
//!   steps:
//!     - translate: { by_m: [0.06, 0, 0], frame: heading, duration_s: 3.0 }
//!     - rotate: { about: front_bottom_edge, angle_rad: 1.5708, duration_s: 4.0 }
//!     - rotate: { about: left_front_corner, axis: vertical, angle_rad: 0.2, duration_s: 2.0 }
//!     - raise: { dz_m: 0.07, duration_s: 2.0 }
//!     - hold: { duration_s: 1.0 }
//! ```
//!
//! * `translate`: move by `by_m` (m) expressed in `frame`: `heading` (default: the object's
//!   yaw-only frame at the start of the step, x horizontal along the object's x, z vertical),
//!   `world`, or `object` (the object frame at the start of the step, tilt included).
//! * `rotate`: rotate by `angle_rad` (right-hand rule) about a line through a feature of the
//!   bottom contact hull ([`HullFeature`]): a bottom edge or corner, taken where it is at the
//!   start of the step (it moves with the object). `axis` is `edge` (the edge's own direction,
//!   +y of the object frame for the front/back edges, +x for left/right; the default for edges),
//!   `vertical` (world +z) or a vector in the object frame. With the object frame's x pointing
//!   away from the robot, a positive rotation about the front bottom edge tips the top forward
//!   (positive pitch β).
//! * `raise`: move along world +z by `dz_m` (negative lowers).
//! * `hold`: keep the pose for `duration_s` (e.g. while the robot steps).
//! * `walk`: the robot walks. `by_m: [x, y]` (heading frame) or `to: goal` carries the object
//!   along (held off the floor: a lift); `to: stance` steps without it, back to the stance the
//!   strategy started from relative to where the object is (between push or pivot cycles).
//!   The gait's footsteps must fit in `duration_s`; at most one walk per cycle.
//!
//! Every step lasts `duration_s` > 0 and follows a minimum-jerk time profile (see
//! [`crate::strategy::trajectory`]).

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use std::fmt;

/// A named feature of the bottom contact hull a rotation can pivot about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HullFeature {
    /// The bottom edge farthest from the robot (+x).
    FrontBottomEdge,
    /// The bottom edge facing the robot (-x).
    BackBottomEdge,
    /// The bottom edge on the +y side.
    LeftBottomEdge,
    /// The bottom edge on the -y side.
    RightBottomEdge,
    /// The bottom corner at +x, +y.
    LeftFrontCorner,
    /// The bottom corner at +x, -y.
    RightFrontCorner,
    /// The bottom corner at -x, +y.
    LeftBackCorner,
    /// The bottom corner at -x, -y.
    RightBackCorner,
}

impl HullFeature {
    /// Whether this feature is an edge (and so has a direction of its own).
    pub fn is_edge(self) -> bool {
        matches!(
            self,
            HullFeature::FrontBottomEdge
                | HullFeature::BackBottomEdge
                | HullFeature::LeftBottomEdge
                | HullFeature::RightBottomEdge
        )
    }
}

/// The axis of a rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxisSpec {
    /// The direction of the edge rotated about.
    Edge,
    /// World +z.
    Vertical,
    /// A direction in the object frame (normalised when used; must not be zero).
    Object([f64; 3]),
}

struct AxisVisitor;

impl<'de> Visitor<'de> for AxisVisitor {
    type Value = AxisSpec;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("`edge`, `vertical` or a 3-vector [x, y, z] in the object frame")
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<AxisSpec, E> {
        match v {
            "edge" => Ok(AxisSpec::Edge),
            "vertical" => Ok(AxisSpec::Vertical),
            other => Err(E::custom(format!(
                "unknown axis `{other}`: expected `edge`, `vertical` or [x, y, z]"
            ))),
        }
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<AxisSpec, A::Error> {
        let mut v = [0.0; 3];
        for (i, slot) in v.iter_mut().enumerate() {
            *slot = seq
                .next_element::<f64>()?
                .ok_or_else(|| de::Error::invalid_length(i, &"3 numbers"))?;
        }
        if seq.next_element::<f64>()?.is_some() {
            return Err(de::Error::invalid_length(4, &"3 numbers"));
        }
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if !n.is_finite() || n < 1e-9 {
            return Err(de::Error::custom("axis vector must be finite and non-zero"));
        }
        Ok(AxisSpec::Object(v))
    }
}

impl<'de> Deserialize<'de> for AxisSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<AxisSpec, D::Error> {
        d.deserialize_any(AxisVisitor)
    }
}

/// A strictly positive, finite duration in seconds.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd, Deserialize)]
#[serde(try_from = "f64")]
pub struct Seconds(f64);

impl Seconds {
    /// The duration, s.
    pub fn get(self) -> f64 {
        self.0
    }
}

impl TryFrom<f64> for Seconds {
    type Error = String;
    fn try_from(v: f64) -> Result<Seconds, String> {
        if v.is_finite() && v > 0.0 {
            Ok(Seconds(v))
        } else {
            Err(format!("duration_s {v} must be positive and finite"))
        }
    }
}

/// A finite number (rejects .nan and .inf in YAML).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(try_from = "f64")]
pub struct Finite(f64);

impl Finite {
    /// The number.
    pub fn get(self) -> f64 {
        self.0
    }
}

impl TryFrom<f64> for Finite {
    type Error = String;
    fn try_from(v: f64) -> Result<Finite, String> {
        if v.is_finite() {
            Ok(Finite(v))
        } else {
            Err(format!("{v} is not a finite number"))
        }
    }
}

/// The frame a translation is expressed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TranslateFrame {
    /// Yaw-only frame of the object at the start of the step (default).
    #[default]
    Heading,
    /// The world frame.
    World,
    /// The object frame at the start of the step.
    Object,
}

/// A translation step.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Translate {
    /// Displacement, m, in `frame`.
    pub by_m: [Finite; 3],
    /// Frame of `by_m`.
    #[serde(default)]
    pub frame: TranslateFrame,
    /// Duration, s.
    pub duration_s: Seconds,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRotate {
    about: HullFeature,
    #[serde(default)]
    axis: Option<AxisSpec>,
    angle_rad: Finite,
    duration_s: Seconds,
}

/// A rotation step about a line through a feature of the bottom contact hull.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(try_from = "RawRotate")]
pub struct Rotate {
    /// The hull feature the rotation axis passes through.
    pub about: HullFeature,
    /// The axis direction.
    pub axis: AxisSpec,
    /// Angle, rad, right-hand rule about the axis.
    pub angle_rad: f64,
    /// Duration, s.
    pub duration_s: Seconds,
}

impl TryFrom<RawRotate> for Rotate {
    type Error = String;
    fn try_from(r: RawRotate) -> Result<Rotate, String> {
        let axis = match (r.axis, r.about.is_edge()) {
            (None, true) => AxisSpec::Edge,
            (None, false) | (Some(AxisSpec::Edge), false) => {
                return Err(format!(
                    "a corner ({:?}) has no direction: give `axis: vertical` or [x, y, z]",
                    r.about
                ));
            }
            (Some(a), _) => a,
        };
        Ok(Rotate {
            about: r.about,
            axis,
            angle_rad: r.angle_rad.get(),
            duration_s: r.duration_s,
        })
    }
}

/// A vertical move.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raise {
    /// Height change, m (negative lowers).
    pub dz_m: Finite,
    /// Duration, s.
    pub duration_s: Seconds,
}

/// A pause.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hold {
    /// Duration, s.
    pub duration_s: Seconds,
}

/// Where a `walk` step goes when it names no displacement.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WalkTarget {
    /// Carry the object so that its frame origin ends at the mission's goal (`execute_strategy`'s
    /// `goal` port).
    Goal,
    /// Step, without the object, back to the stance the strategy started from relative to the
    /// object (its pose at the step's start): after a push or pivot cycle has moved it.
    Stance,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWalk {
    #[serde(default)]
    by_m: Option<[Finite; 2]>,
    #[serde(default)]
    to: Option<WalkTarget>,
    duration_s: Seconds,
    #[serde(default)]
    skip_within_m: Option<Finite>,
    #[serde(default)]
    skip_within_rad: Option<Finite>,
    #[serde(default)]
    lead_m: Option<Finite>,
}

/// A walking step: the robot walks (issue 13). With `by_m` or `to: goal` it carries the object
/// along (the hands' references move with the body, the object translates with it); with
/// `to: stance` it steps alone while the hands hold the object where it is.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(try_from = "RawWalk")]
pub struct Walk {
    /// Displacement, m, in the object's heading frame (x along the object's x, horizontal);
    /// zero until resolved for `to: goal` or `to: stance`.
    pub by_m: [f64; 2],
    /// The target, when not a fixed displacement.
    pub to: Option<WalkTarget>,
    /// The time the step may take, s: the gait's plan must fit in it.
    pub duration_s: Seconds,
    /// `to: stance` only: the walk is left out while the stance is within this distance, m,
    /// and [`Self::skip_within_rad`] of the feet, unless the cycle is out of the arms' reach
    /// from where they stand (0: always walk).
    pub skip_within_m: f64,
    /// `to: stance` only: the turn, rad, within which the walk may be left out (see
    /// [`Self::skip_within_m`]).
    pub skip_within_rad: f64,
    /// `to: stance` only: the walk ends this far beyond the stance towards the object, m,
    /// along the object's heading (0: at the stance). Whether a walk may be left out is still
    /// judged from the stance itself, so a lead equal to [`Self::skip_within_m`] lands the
    /// feet at the near end of the band they may lag in, and the cycles that follow use the
    /// whole band before the next walk.
    pub lead_m: f64,
}

impl Walk {
    /// Whether the object goes along (everything but `to: stance`).
    pub fn carries(&self) -> bool {
        self.to != Some(WalkTarget::Stance)
    }
}

impl TryFrom<RawWalk> for Walk {
    type Error = String;
    fn try_from(r: RawWalk) -> Result<Walk, String> {
        let skip_m = r.skip_within_m.map_or(0.0, Finite::get);
        let skip_rad = r.skip_within_rad.map_or(0.0, Finite::get);
        let lead_m = r.lead_m.map_or(0.0, Finite::get);
        if skip_m < 0.0 || skip_rad < 0.0 || lead_m < 0.0 {
            return Err(format!(
                "`skip_within_m`, `skip_within_rad` and `lead_m` must not be negative, got \
                 {skip_m}, {skip_rad} and {lead_m}"
            ));
        }
        if (r.skip_within_m.is_some() || r.skip_within_rad.is_some() || r.lead_m.is_some())
            && r.to != Some(WalkTarget::Stance)
        {
            return Err(
                "`skip_within_m`, `skip_within_rad` and `lead_m` apply to a walk `to: stance` only"
                    .into(),
            );
        }
        match (r.by_m, r.to) {
            (Some(b), None) => Ok(Walk {
                by_m: [b[0].get(), b[1].get()],
                to: None,
                duration_s: r.duration_s,
                skip_within_m: 0.0,
                skip_within_rad: 0.0,
                lead_m: 0.0,
            }),
            (None, Some(t)) => Ok(Walk {
                by_m: [0.0, 0.0],
                to: Some(t),
                duration_s: r.duration_s,
                skip_within_m: skip_m,
                skip_within_rad: skip_rad,
                lead_m,
            }),
            _ => Err(
                "a walk step needs exactly one of `by_m: [x, y]` and `to: goal | stance`".into(),
            ),
        }
    }
}

/// One primitive of an object motion.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Step {
    /// Translate.
    Translate(Translate),
    /// Rotate about a hull edge or corner.
    Rotate(Rotate),
    /// Raise or lower.
    Raise(Raise),
    /// Hold still.
    Hold(Hold),
    /// Walk (issue 13).
    Walk(Walk),
}

impl Step {
    /// Duration of the step, s.
    pub fn duration_s(&self) -> f64 {
        match self {
            Step::Translate(t) => t.duration_s.get(),
            Step::Rotate(r) => r.duration_s.get(),
            Step::Raise(r) => r.duration_s.get(),
            Step::Hold(h) => h.duration_s.get(),
            Step::Walk(w) => w.duration_s.get(),
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMotion {
    cycles: usize,
    #[serde(default)]
    keep_heading: bool,
    #[serde(default)]
    until_out_of_reach: bool,
    #[serde(default)]
    until_goal: Option<UntilGoal>,
    #[serde(default)]
    preload: Option<Finite>,
    #[serde(with = "serde_yaml::with::singleton_map_recursive")]
    steps: Vec<Step>,
}

/// `until_goal:` of a motion.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UntilGoal {
    /// Horizontal distance of the object's frame origin from the goal at which it has arrived, m.
    pub tolerance_m: Finite,
    /// Most cycles with a goal (default: `cycles`).
    #[serde(default)]
    pub max_cycles: Option<usize>,
}

/// The object motion r(t) of a strategy: `steps` repeated `cycles` times.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(try_from = "RawMotion")]
pub struct MotionSpec {
    /// Number of repetitions of `steps`, at least 1.
    pub cycles: usize,
    /// One cycle's steps, in order.
    pub steps: Vec<Step>,
    /// `keep_heading: true`: the executor plans each cycle from the object's believed pose and
    /// corrects the cycle's last turn about the vertical by the heading the object has lost
    /// since the strategy started (by at most half that turn), so that a motion whose turns
    /// cancel (pivoting's alternate corners) walks straight instead of drifting. Default false.
    pub keep_heading: bool,
    /// `until_out_of_reach: true`: `cycles` is a maximum. When a later cycle's plan is out of
    /// the arms' reach (the whole-body IK refuses it), the strategy ends, successfully, after
    /// the cycles done, and says so in the mission notes: the robot does not step, and one that
    /// did would step there. The first cycle must be reachable. Default false (an unreachable
    /// cycle is a refusal).
    pub until_out_of_reach: bool,
    /// `until_goal: {tolerance_m}`: with a goal given to `execute_strategy`, `cycles` is a
    /// maximum: cycles repeat until the object's believed frame origin is within `tolerance_m`
    /// of the goal and one more cycle is not expected to end nearer (`strategy_goal::arrived`
    /// in the leaves), and each cycle's translations are shortened so as not to pass it (the
    /// strategy fails with `goal_not_reached` if the cycles run out first). Without a goal the
    /// cycles run as written. Default: none.
    pub until_goal: Option<f64>,
    /// With a goal and `until_goal`, the most cycles (`until_goal: {max_cycles}`, default
    /// `cycles`).
    pub goal_max_cycles: usize,
    /// `preload: F` (0 < F <= 1): before the first cycle the hands' target force ramps to F
    /// times the force per hand the key motion's probe pushed with at its verdict, along the
    /// operational direction, and the motion starts when the ramp ends
    /// (`leaves::probe_preload`). Default: none (the target force starts at zero and eq. (29)
    /// raises it).
    pub preload: Option<f64>,
}

impl TryFrom<RawMotion> for MotionSpec {
    type Error = String;
    fn try_from(r: RawMotion) -> Result<MotionSpec, String> {
        if r.cycles == 0 {
            return Err("cycles must be at least 1".into());
        }
        if r.steps.is_empty() {
            return Err("motion needs at least one step".into());
        }
        if r.steps
            .iter()
            .filter(|s| matches!(s, Step::Walk(_)))
            .count()
            > 1
        {
            return Err("a cycle may hold at most one walk step".into());
        }
        let goal_max_cycles = r.until_goal.and_then(|u| u.max_cycles).unwrap_or(r.cycles);
        if goal_max_cycles == 0 {
            return Err("until_goal max_cycles must be at least 1".into());
        }
        let until_goal = match r.until_goal {
            Some(u) if u.tolerance_m.get() > 0.0 => Some(u.tolerance_m.get()),
            Some(u) => {
                return Err(format!(
                    "until_goal tolerance_m {} must be positive",
                    u.tolerance_m.get()
                ));
            }
            None => None,
        };
        let preload = match r.preload.map(Finite::get) {
            Some(f) if f > 0.0 && f <= 1.0 => Some(f),
            Some(f) => return Err(format!("preload {f} must be in (0, 1]")),
            None => None,
        };
        Ok(MotionSpec {
            preload,
            cycles: r.cycles,
            steps: r.steps,
            keep_heading: r.keep_heading,
            until_out_of_reach: r.until_out_of_reach,
            until_goal,
            goal_max_cycles,
        })
    }
}

impl MotionSpec {
    /// Total duration of all cycles, s.
    pub fn duration_s(&self) -> f64 {
        self.cycles as f64 * self.steps.iter().map(Step::duration_s).sum::<f64>()
    }
}
