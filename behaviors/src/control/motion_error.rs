//! Motion-error detector: compares the object motion estimated from the hands with the
//! strategy's target motion `r_i(t)`, and watches each wrist force for the hand leaving the
//! object. Both are reported as [`MotionEvent`]s.
//!
//! # Object motion from the hands
//! The hands are assumed not to slip (Sec. IV of the paper), so each hand pose moves with the
//! object: `H_i(t) = D(t) H_i(t₀)` with `D(t)` the object's rigid displacement in the world
//! frame since the start `t₀`. The detector builds a grasp frame `G` from the hands in contact:
//! both hands give the midpoint of their positions and the half-way slerp of their orientations;
//! both operations commute with a rigid motion applied on the left, so `G(t) = D(t) G(t₀)`
//! exactly and `D̂(t) = G(t) G(t₀)⁻¹`. With one hand in contact its pose is `G`. When the set of
//! hands in contact changes, `G(t₀)` is re-based on the current estimate so `D̂` stays
//! continuous. With no hand in contact there is no estimate and no motion check.
//!
//! The target motion is the displacement `D_trg(t)` the strategy planned since the same start
//! (world frame). The error is the distance and the rotation angle between the grasp frame
//! where it is, `D̂ G(t₀)`, and where the plan puts it, `D_trg G(t₀)`; an error above its
//! threshold for `error_debounce_s` of sim time raises [`MotionEvent::MotionError`], and falling
//! back below (also debounced) raises [`MotionEvent::MotionRecovered`].
//!
//! # Hand separation
//! Hysteresis on the wrist force magnitude: a hand in contact whose `|f|` stays below
//! `release_force_n` for `separation_debounce_s` is declared separated; a separated hand whose
//! `|f|` stays above `contact_force_n` for the same time is declared back in contact. The check is
//! meaningful while the strategy commands a force larger than `contact_force_n` (a hand resting
//! on an object with zero target force reads zero as well). A hand whose gripper holds
//! ([`MotionErrorDetector::set_holding`]) is in contact whatever its force.

use std::fmt;

use nalgebra::{Isometry3, Vector3};

use crate::robot_io::Side;

/// Thresholds of the detector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionErrorParams {
    /// Translation error threshold, m. Default 0.03.
    pub position_threshold_m: f64,
    /// Rotation error threshold, rad. Default 0.05.
    pub angle_threshold_rad: f64,
    /// Time an error must persist (or stay cleared) before it is reported, s. Default 0.05.
    pub error_debounce_s: f64,
    /// A hand in contact whose force magnitude drops below this is leaving, N. Default 5.
    pub release_force_n: f64,
    /// A separated hand whose force magnitude rises above this is back, N. Default 10.
    pub contact_force_n: f64,
    /// Time a force condition must persist before it is reported, s. Default 0.05.
    pub separation_debounce_s: f64,
}

impl Default for MotionErrorParams {
    fn default() -> Self {
        MotionErrorParams {
            position_threshold_m: 0.03,
            angle_threshold_rad: 0.05,
            error_debounce_s: 0.05,
            release_force_n: 5.0,
            contact_force_n: 10.0,
            separation_debounce_s: 0.05,
        }
    }
}

/// What the detector reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionEvent {
    /// The estimated object motion left the target motion.
    MotionError {
        /// Sim time of the report, s.
        time_s: f64,
        /// Translation error, m.
        position_error_m: f64,
        /// Rotation error, rad.
        angle_error_rad: f64,
    },
    /// The estimated object motion is back within the thresholds.
    MotionRecovered {
        /// Sim time of the report, s.
        time_s: f64,
    },
    /// A hand left the object.
    HandSeparated {
        /// Sim time of the report, s.
        time_s: f64,
        /// Which hand.
        side: Side,
        /// Wrist force magnitude at the report, N.
        force_n: f64,
    },
    /// A separated hand is pressing on something again.
    HandContact {
        /// Sim time of the report, s.
        time_s: f64,
        /// Which hand.
        side: Side,
        /// Wrist force magnitude at the report, N.
        force_n: f64,
    },
}

/// Why the detector refused an input.
#[derive(Clone, Debug, PartialEq)]
pub enum MotionErrorError {
    /// A parameter is negative, not finite, or `contact_force_n < release_force_n`.
    BadParameter {
        /// Its name.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// An input is not finite.
    NonFiniteInput {
        /// Which input.
        what: &'static str,
    },
    /// Time went backwards.
    TimeWentBackwards {
        /// Previous time, s.
        previous_s: f64,
        /// This call's time, s.
        now_s: f64,
    },
}

impl fmt::Display for MotionErrorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MotionErrorError::BadParameter { what, value } => {
                write!(
                    f,
                    "motion-error detector: parameter {what} = {value} is out of range"
                )
            }
            MotionErrorError::NonFiniteInput { what } => {
                write!(f, "motion-error detector: input {what} is not finite")
            }
            MotionErrorError::TimeWentBackwards { previous_s, now_s } => write!(
                f,
                "motion-error detector: time went backwards from {previous_s} s to {now_s} s"
            ),
        }
    }
}

impl std::error::Error for MotionErrorError {}

/// A boolean condition that changes state only after holding for a debounce time.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Debounced {
    state: bool,
    pending_since_s: Option<f64>,
}

impl Debounced {
    /// Feeds the raw condition; returns `true` when the debounced state flips.
    fn feed(&mut self, raw: bool, time_s: f64, debounce_s: f64) -> bool {
        if raw == self.state {
            self.pending_since_s = None;
            return false;
        }
        let since = *self.pending_since_s.get_or_insert(time_s);
        if time_s - since >= debounce_s {
            self.state = raw;
            self.pending_since_s = None;
            return true;
        }
        false
    }
}

/// The detector for one manipulation, started when the hands hold the object.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionErrorDetector {
    params: MotionErrorParams,
    contact: [Debounced; 2],
    error: Debounced,
    /// Grasp frame at the start, re-based when the hands in contact change.
    base: Option<Isometry3<f64>>,
    base_hands: [bool; 2],
    estimate: Option<Isometry3<f64>>,
    last_time_s: f64,
    last_error: (f64, f64),
    /// Hands whose grippers hold the object ([`MotionErrorDetector::set_holding`]): they move
    /// with it whatever their force, so the estimate uses them.
    holding: [bool; 2],
}

fn finite_iso(p: &Isometry3<f64>) -> bool {
    p.translation.vector.iter().all(|v| v.is_finite())
        && p.rotation.coords.iter().all(|v| v.is_finite())
}

/// The grasp frame of the hands flagged in `use_hand`, or `None` if none is.
fn grasp_frame(hands: &[Isometry3<f64>; 2], use_hand: [bool; 2]) -> Option<Isometry3<f64>> {
    match use_hand {
        [true, true] => {
            let p = (hands[0].translation.vector + hands[1].translation.vector) * 0.5;
            // Half-way rotation; `try_slerp` fails only for opposite orientations.
            let r = hands[0]
                .rotation
                .try_slerp(&hands[1].rotation, 0.5, 1e-9)
                .unwrap_or(hands[0].rotation);
            Some(Isometry3::from_parts(p.into(), r))
        }
        [true, false] => Some(hands[0]),
        [false, true] => Some(hands[1]),
        [false, false] => None,
    }
}

impl MotionErrorDetector {
    /// Starts the detector at `time_s` with the hand poses (world frame, `[left, right]`) and
    /// whether each hand is in contact with the object now.
    pub fn new(
        params: MotionErrorParams,
        time_s: f64,
        hand_poses: &[Isometry3<f64>; 2],
        in_contact: [bool; 2],
    ) -> Result<Self, MotionErrorError> {
        let checks = [
            ("position_threshold_m", params.position_threshold_m),
            ("angle_threshold_rad", params.angle_threshold_rad),
            ("error_debounce_s", params.error_debounce_s),
            ("release_force_n", params.release_force_n),
            ("contact_force_n", params.contact_force_n),
            ("separation_debounce_s", params.separation_debounce_s),
        ];
        for (what, value) in checks {
            if !(value.is_finite() && value >= 0.0) {
                return Err(MotionErrorError::BadParameter { what, value });
            }
        }
        if params.contact_force_n < params.release_force_n {
            return Err(MotionErrorError::BadParameter {
                what: "contact_force_n (must be >= release_force_n)",
                value: params.contact_force_n,
            });
        }
        if !time_s.is_finite() {
            return Err(MotionErrorError::NonFiniteInput { what: "time" });
        }
        if !hand_poses.iter().all(finite_iso) {
            return Err(MotionErrorError::NonFiniteInput { what: "hand pose" });
        }
        let d = |state| Debounced {
            state,
            pending_since_s: None,
        };
        Ok(MotionErrorDetector {
            params,
            contact: [d(in_contact[0]), d(in_contact[1])],
            error: d(false),
            base: grasp_frame(hand_poses, in_contact),
            base_hands: in_contact,
            estimate: grasp_frame(hand_poses, in_contact).map(|_| Isometry3::identity()),
            last_time_s: time_s,
            last_error: (0.0, 0.0),
            holding: [false; 2],
        })
    }

    /// Tells the detector which grippers hold the object now. A holding hand moves with the
    /// object even when it carries little force (its partner carrying the load), so the object's
    /// estimate keeps using it, and it is in contact: only a hand whose gripper does not hold
    /// (a graspless push, or a grip that slipped open) is tested by force for separation.
    /// Without it, a held hand whose force dipped under the release threshold dropped out of
    /// the estimate: the two-hand frame was swapped for one hand's, and on the cupboard tilted
    /// to 7° the estimate jumped 0.06 m off the plan (measured); and a held hand carrying 3.6 N
    /// mid-pivot was reported separated (the bookshelf, measured).
    pub fn set_holding(&mut self, holding: [bool; 2]) {
        self.holding = holding;
    }

    /// The hands the object's estimate uses: in contact by force, or holding.
    fn estimate_hands(&self) -> [bool; 2] {
        let c = self.in_contact();
        [c[0] || self.holding[0], c[1] || self.holding[1]]
    }

    /// Whether each hand is (debounced) in contact, `[left, right]`.
    pub fn in_contact(&self) -> [bool; 2] {
        [self.contact[0].state, self.contact[1].state]
    }

    /// Whether a motion error is currently reported.
    pub fn motion_error_active(&self) -> bool {
        self.error.state
    }

    /// The latest estimated object displacement since the start, world frame, if any hand is
    /// in contact.
    pub fn estimated_motion(&self) -> Option<Isometry3<f64>> {
        self.estimate
    }

    /// The latest `(translation error m, rotation error rad)`.
    pub fn last_error(&self) -> (f64, f64) {
        self.last_error
    }

    /// One control period: hand poses (world frame), wrist force vectors (N, any frame: only
    /// the magnitude is used) and the target displacement since the start. Appends the events
    /// of this period to `events` and returns how many it appended.
    pub fn update(
        &mut self,
        time_s: f64,
        hand_poses: &[Isometry3<f64>; 2],
        wrist_force_n: &[Vector3<f64>; 2],
        target_motion: &Isometry3<f64>,
        events: &mut Vec<MotionEvent>,
    ) -> Result<usize, MotionErrorError> {
        if !time_s.is_finite() {
            return Err(MotionErrorError::NonFiniteInput { what: "time" });
        }
        if time_s < self.last_time_s {
            return Err(MotionErrorError::TimeWentBackwards {
                previous_s: self.last_time_s,
                now_s: time_s,
            });
        }
        if !hand_poses.iter().all(finite_iso) {
            return Err(MotionErrorError::NonFiniteInput { what: "hand pose" });
        }
        if !finite_iso(target_motion) {
            return Err(MotionErrorError::NonFiniteInput {
                what: "target motion",
            });
        }
        if !wrist_force_n
            .iter()
            .all(|f| f.iter().all(|v| v.is_finite()))
        {
            return Err(MotionErrorError::NonFiniteInput {
                what: "wrist force",
            });
        }
        self.last_time_s = time_s;
        let before = events.len();
        let p = self.params;

        for side in Side::BOTH {
            let i = side.index();
            let force_n = wrist_force_n[i].norm();
            let c = &mut self.contact[i];
            // Hysteresis: the raw condition depends on the debounced state. A hand whose gripper
            // holds is in contact whatever its force: it cannot have left the object (a slip
            // opens the grip, and the force test then decides).
            let raw = self.holding[i]
                || if c.state {
                    force_n >= p.release_force_n
                } else {
                    force_n > p.contact_force_n
                };
            if c.feed(raw, time_s, p.separation_debounce_s) {
                events.push(if c.state {
                    MotionEvent::HandContact {
                        time_s,
                        side,
                        force_n,
                    }
                } else {
                    MotionEvent::HandSeparated {
                        time_s,
                        side,
                        force_n,
                    }
                });
            }
        }

        let hands = self.estimate_hands();
        if hands != self.base_hands {
            // Re-base so that the estimate is continuous: G_new(t₀') = D̂ ⁻¹ G_new(t).
            self.base = match (self.estimate, grasp_frame(hand_poses, hands)) {
                (Some(d), Some(g)) => Some(d.inverse() * g),
                (None, Some(g)) => Some(g),
                _ => None,
            };
            self.base_hands = hands;
        }
        self.estimate = match (self.base, grasp_frame(hand_poses, hands)) {
            (Some(g0), Some(g)) => Some(g * g0.inverse()),
            _ => None,
        };

        if let (Some(d), Some(g0)) = (self.estimate, self.base) {
            // Compare where the grasp frame is, D̂ G₀, with where the plan puts it, D_trg G₀:
            // the translation error is then a distance at the hands, independent of the
            // world origin.
            let actual = d * g0;
            let planned = target_motion * g0;
            let pos = (actual.translation.vector - planned.translation.vector).norm();
            let ang = actual.rotation.angle_to(&planned.rotation);
            self.last_error = (pos, ang);
            let raw = pos > p.position_threshold_m || ang > p.angle_threshold_rad;
            if self.error.feed(raw, time_s, p.error_debounce_s) {
                events.push(if self.error.state {
                    MotionEvent::MotionError {
                        time_s,
                        position_error_m: pos,
                        angle_error_rad: ang,
                    }
                } else {
                    MotionEvent::MotionRecovered { time_s }
                });
            }
        }
        Ok(events.len() - before)
    }
}
