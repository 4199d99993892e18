//! Strategies as data: the strategy model deserialised from `trees/strategies/*.yaml`, the
//! object-motion generator r_i(t) (eq. 1), grasp-point selection (Sec. III-D 2) and the
//! geometric calculator of Fig. 12 (i).
//!
//! A new strategy is a new YAML file: its key motion (eqs. 6-9) in [`key_motion`], its motion
//! composed from the primitives of [`primitive`] (translate, rotate about a bottom edge or
//! corner of the contact hull, raise, hold), its grasp rule and its priority.

pub mod error;
pub mod geometric_calculator;
pub mod grasp_select;
pub mod key_motion;
pub mod primitive;
pub mod spec;
pub mod trajectory;

pub use error::StrategyError;
pub use geometric_calculator::{HandConvention, hand_poses};
pub use grasp_select::select_grasp;
pub use key_motion::{
    Entry, GRASP_HEIGHT_PARAM, KeyMotion, Level, Measured, Params, Pattern, ResolvedPattern, Value,
};
pub use primitive::{AxisSpec, HullFeature, MotionSpec, Step, TranslateFrame, Walk, WalkTarget};
pub use spec::{FeetMode, GraspRule, HandsSpec, Strategy, StrategySet};
pub use trajectory::{MotionPlan, PoseSample, min_jerk, min_jerk_rate, pose_vector};
