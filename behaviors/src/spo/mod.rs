//! Strategy Proving Operations (Sec. III): the decision logic of the probes, as deterministic
//! state machines over sampled signals. Sim time is passed in with every sample; nothing here
//! reads a clock.
//!
//! * [`key_motion_matcher`]: the generic SPO decision of eqs. (6)-(9), configured by the
//!   strategies' YAML key motions.
//! * [`tilt_slide`]: Object Tilt / Slide Detection (Sec. III-B), an instance of the matcher.
//! * [`leaving_floor`]: Object Leaving Floor Detection (Sec. III-C), a force-slope test (its
//!   module doc says why it is not a key-motion pattern), with [`floor_clearance`], the rise of
//!   the object's lowest corner that tells a lift from a tip.
//! * [`slope_window`], [`rate_bank`]: least-squares rates over one window, and over each window
//!   length the patterns name.

pub mod error;
pub mod floor_clearance;
pub mod key_motion_matcher;
pub mod leaving_floor;
pub mod rate_bank;
pub mod slope_window;
pub mod tilt_slide;

pub use error::SpoError;
pub use floor_clearance::FloorClearance;
pub use key_motion_matcher::{Candidate, KeyMotionMatcher, Match};
pub use leaving_floor::{
    LeavingFloorConfig, LeavingFloorDetector, LeavingFloorOutcome, LeavingFloorVerdict,
};
pub use rate_bank::RateBank;
pub use slope_window::SlopeWindow;
pub use tilt_slide::{TiltSlideConfig, TiltSlideDetector, TiltSlideThresholds, TiltSlideVerdict};
