//! Physics-free controller services, one per file, each named for what it computes.

pub mod controller;
pub mod force_estimator;
pub mod force_limit;
pub mod gait;
pub mod ik_settings;
pub mod impedance;
pub mod motion_error;
pub mod pose_reference;
pub mod preview_control;
pub mod sensor_wrench;
pub mod tilt_slide_threshold;
pub mod whole_body_ik;
pub mod wrist_tare;
pub mod zmp_modification;
