//! haul: the runner that wires a behaviour tree, the behaviour registry and the simulation.
//!
//! - [`world`]: the [`World`] / [`WorldHook`] seam a simulator plugs into (none yet:
//!   [`NoWorld`] runs built-in-only trees with sim time advancing by the tick period).
//! - [`runner`]: the tick / trace / advance loop and the run summary.
//! - [`cli`]: the `bt-run` command line.
//! - [`sim_robot`]: the adapter that puts the simulator behind the robot interface the
//!   controllers use (the only place that sees both `haul-sim` and `haul-behaviors`).
//! - [`sim_world`]: that simulated robot, its controller and the robot leaves as a world for
//!   the runner (`bt-run --object`).
//! - [`data`]: where `bt-run` finds its data (the data root, strategies, the object catalog).
//! - [`precision`]: the JSON summary's rounding, by unit.
//! - [`sweep`]: the `sweep` tool, decisions on random objects judged by statics.
//! - [`replay`]: `bt-run --replay`, the self-contained HTML replay of a run.

#![warn(missing_docs)]

pub mod cli;
pub mod data;
pub mod physical_event;
pub mod plot;
pub mod precision;
pub mod replay;
pub mod runner;
pub mod sim_robot;
pub mod sim_world;
pub mod sweep;
pub mod walk_meter;
pub mod walk_trial;
pub mod world;

pub use runner::{Outcome, RunOptions, run};
pub use world::{ClockOnly, NoWorld, World, WorldHook};
