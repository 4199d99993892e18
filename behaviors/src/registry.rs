//! Registers every robot leaf of [`crate::leaves`] with a `haul_engine::Registry<MissionContext>`.

use haul_engine::{Registry, RegistryError};

use crate::leaves::MissionContext;
use crate::leaves::choice;
use crate::leaves::execute_strategy::ExecuteStrategy;
use crate::leaves::hands::{Grip, Reach};
use crate::leaves::key_motion_spo::KeyMotionSpo;
use crate::leaves::leaving_floor_spo::LeavingFloorSpo;
use crate::leaves::tilt_slide_spo::TiltSlideSpo;
use crate::leaves::walking::{Step, WalkTo};

/// Adds `reach`, `grasp`, `release`, `leaving_floor_spo`, `tilt_slide_spo`, `key_motion_spo`,
/// `strategy_for_verdict`, `select_grasp_point`, `execute_strategy`, `walk_to`, `step`,
/// `mission_failure` and `strings_equal`.
pub fn register_robot_leaves(reg: &mut Registry<MissionContext>) -> Result<(), RegistryError> {
    reg.register(Reach::spec(), Reach::make)?;
    reg.register(Grip::spec(true), Grip::make_grasp)?;
    reg.register(Grip::spec(false), |_| Ok(Grip::make(false)))?;
    reg.register(LeavingFloorSpo::spec(), LeavingFloorSpo::make)?;
    reg.register(TiltSlideSpo::spec(), TiltSlideSpo::make)?;
    reg.register(KeyMotionSpo::spec(), KeyMotionSpo::make)?;
    reg.register(ExecuteStrategy::spec(), ExecuteStrategy::make)?;
    reg.register(WalkTo::spec(), WalkTo::make)?;
    reg.register(Step::spec(), Step::make)?;
    reg.register_sync(
        choice::strategy_for_verdict_spec(),
        choice::strategy_for_verdict,
    )?;
    reg.register_sync(
        choice::select_grasp_point_spec(),
        choice::select_grasp_point,
    )?;
    reg.register_sync(choice::mission_failure_spec(), choice::mission_failure)?;
    reg.register_sync(choice::strings_equal_spec(), choice::strings_equal)?;
    Ok(())
}

/// A registry holding every robot leaf.
pub fn robot_registry() -> Result<Registry<MissionContext>, RegistryError> {
    let mut reg = Registry::new();
    register_robot_leaves(&mut reg)?;
    Ok(reg)
}
