//! The package's integration tests, one module per file, in one test binary: the test harness
//! then spreads every test over the cores (one binary per file ran the files one after another),
//! and the binary is linked once. Run one file's tests with `--test suite NAME::`.

mod bt_run_cli;
mod bt_run_data;
mod bt_run_sim;
mod carry_fsm_sim;
mod carry_sim;
mod carry_to_goal_sim;
mod cli_summary_sim;
mod common;
mod controller_in_sim;
mod decisions;
mod fig16;
mod grasp_approach_sim;
mod key_motion_spo_sim;
mod physics_freedom;
mod pivot_to_goal_sim;
mod plot_cli;
mod probe_statics_sim;
mod replay_browser;
mod replay_cli;
mod sweep_cli;
mod table3;
mod tumble_sim;
mod walking_sim;
mod xml_roundtrip;
