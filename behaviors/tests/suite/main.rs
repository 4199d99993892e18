//! The package's integration tests, one module per file, in one test binary: the test harness
//! then spreads every test over the cores (one binary per file ran the files one after another),
//! and the binary is linked once. Run one file's tests with `--test suite NAME::`.

mod common;
mod control_feet_on_estimate;
mod control_force_estimator;
mod control_force_limit;
mod control_impedance;
mod control_motion_error;
mod control_preview;
mod control_tilt_slide;
mod control_zmp_feedback;
mod control_zmp_modification;
mod error_display;
mod ik_whole_body;
mod leaves_context;
mod leaves_key_motion_spo;
mod model_hrp2;
mod model_kinematics;
mod model_urdf_errors;
mod spo_leaving_floor;
mod spo_matcher;
mod spo_tilt_slide;
mod strategy_catalog;
mod strategy_motion;
mod strategy_object_model;
mod strategy_yaml;
