//! Walking: footsteps, the walking pattern they make, and the stabilizer (issue 13).
//!
//! The gait is Kajita's (ICRA 2003, the paper's ref. \[15\]): a footstep sequence becomes a ZMP
//! reference through the support polygons ([`walk_plan::WalkPlan::zmp_m`]), preview control
//! ([`crate::control::preview_control`]) plans the CoM on it, and the whole-body IK places the
//! swing foot on its trajectory ([`walk_plan::WalkPlan::foot_pose`]) while the stance foot
//! stays where it landed. Hand forces enter as in standing: eq. (28) keeps the *full* ZMP on
//! the gait's reference, so in single support it is the stance foot's point rather than the
//! midpoint of both soles (the generalisation of eq. (28) that lets the robot push while it
//! steps, as in Harada's pushing while walking).
//!
//! Frames: world, right-handed, z up; a foot's pose is its sole frame (`LLEG_FT`, `RLEG_FT`:
//! on the sole, under the ankle), flat on the floor. Times are sim time, s.
//!
//! * [`feet_on_estimate`]: the IK's feet where the base estimate puts them;
//! * [`footstep`]: one footstep and the gait's timing and stride limits;
//! * [`footstep_planner`]: footsteps from where the feet stand to a goal pose;
//! * [`walk_plan`]: the walking pattern over time (ZMP reference, swing feet, support phase);
//! * [`stabilizer`]: foot damping control of the measured ZMP towards the reference;
//! * [`zmp_feedback`]: the CoM–ZMP regulator, ZMP feedback on the CoM command.

pub mod feet_on_estimate;
pub mod footstep;
pub mod footstep_planner;
pub mod stabilizer;
pub mod walk_plan;
pub mod zmp_feedback;

pub use feet_on_estimate::FeetOnEstimate;
pub use footstep::{Footstep, GaitParams};
pub use footstep_planner::{PlanError, plan_footsteps};
pub use stabilizer::{Stabilizer, StabilizerParams};
pub use walk_plan::{SupportPhase, WalkPlan};
pub use zmp_feedback::{ZmpFeedback, ZmpFeedbackParams};
