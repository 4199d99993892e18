//! The robot leaves of the mission trees (issue 4) and their context.
//!
//! * [`context::MissionContext`]: the tree's user context (controller, object model,
//!   strategies, robot-derived thresholds, record); the runner steps it between ticks.
//! * [`hands`]: `reach`, `grasp`, `release`; [`grasp_approach`]: the grasp's guarded approach.
//! * [`leaving_floor_spo`], [`tilt_slide_spo`]: the two SPOs of Sec. III.
//! * [`key_motion_spo`]: the generic key-motion SPO (eqs. 6-9) for any probe named in the
//!   strategies' YAML.
//! * [`choice`]: `strategy_for_verdict`, `select_grasp_point`, `mission_failure`,
//!   `strings_equal`.
//! * [`execute_strategy`]: eq. (1) motion -> hand poses -> controller, estimator on;
//!   [`strategy_cycle`] plans each cycle, [`cycle_hold`] says how the hands hold over it.
//! * [`walking`]: `walk_to` and `step` (issue 13).
//!
//! [`crate::registry::register_robot_leaves`] registers them all. Every leaf only sends requests
//! to the controller and reads its state; a failing leaf records why in
//! [`record::MissionRecord::notes`].

pub mod choice;
pub mod context;
pub mod cycle_hold;
pub mod execute_strategy;
pub mod force_mean;
pub mod geometry;
pub mod grasp_approach;
pub mod hands;
pub mod key_motion_spo;
pub mod leaving_floor_spo;
pub mod probe_preload;
pub mod record;
pub mod strategy_cycle;
pub mod strategy_goal;
pub mod tilt_slide_spo;
pub mod walking;

pub use context::{MissionConfig, MissionContext, ThresholdError};
pub use record::{BalanceSample, MissionRecord, SignalSample, VerdictRecord};

use haul_engine::{Status, TickCtx};

/// Records `leaf: message` as a note at the tick's sim time, logs it, and returns `Failure`.
pub fn fail(
    ctx: &mut TickCtx<'_, MissionContext>,
    leaf: &str,
    message: impl Into<String>,
) -> Status {
    let now = ctx.now_s();
    let text = format!("{leaf}: {}", message.into());
    tracing::warn!(target: "haul_behaviors::leaves", t = now, "{text}");
    ctx.user().record.note(now, text);
    Status::Failure
}
