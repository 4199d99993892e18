//! The seam between the runner and a simulated (or real) world.
//!
//! The runner ticks the tree, then lets the world run physics and control for one tick
//! period. A crate that provides a world implements [`WorldHook`]: it registers its leaves and
//! builds the world for the `--object` and `--seed` given on the command line.

use std::path::{Path, PathBuf};

use haul_engine::{Registry, RegistryError};
use serde_json::{Map, Value};

/// A world the tree acts in, over the tree's user context `C` (e.g. a controller).
pub trait World<C> {
    /// The user context handed to every tick of the tree.
    fn context(&mut self) -> &mut C;
    /// Runs physics and control for `dt_s` seconds of simulation time (between two ticks).
    fn advance(&mut self, dt_s: f64) -> Result<(), String>;
    /// True once the robot has fallen (the run then stops with status failure).
    fn fell(&self) -> bool;
    /// Extra summary fields (e.g. object displacement), merged into the JSON summary.
    fn report(&self) -> Map<String, Value>;
    /// Writes the run's figures (PNG) into `dir`, created if missing, never replacing a file;
    /// returns the files written. A world that records no signals says so.
    fn write_plots(&self, dir: &Path) -> Result<Vec<PathBuf>, String> {
        Err(format!(
            "this world records no signals (run with --object); nothing written to `{}`",
            dir.display()
        ))
    }
    /// Starts recording a replay (`bt-run --replay`, see [`crate::replay`]); call before the
    /// first tick. A world that has nothing to draw says so.
    fn start_replay(&mut self) -> Result<(), String> {
        Err("this world records no replay (run with --object)".into())
    }
    /// The recorded replay's world part (`scene`, `frames`, `support`, `footsteps`,
    /// `world_markers`; see [`crate::replay`]), `None` when not recording.
    fn replay_json(&self) -> Option<Value> {
        None
    }
}

/// What `bt-run` is built with: which leaves exist and how a world is made.
pub trait WorldHook {
    /// The tree's user context.
    type Ctx: 'static;
    /// Registers this world's leaves.
    fn register(&self, registry: &mut Registry<Self::Ctx>) -> Result<(), RegistryError>;
    /// Builds the world for `--object` (a catalog name or a path) and `--seed`.
    fn make_world(
        &self,
        object: Option<&str>,
        seed: u64,
    ) -> Result<Box<dyn World<Self::Ctx>>, String>;
    /// Whether this hook simulates anything (false: sim time only advances).
    fn has_simulator(&self) -> bool {
        true
    }
    /// Tree tick period, s.
    fn tick_period_s(&self) -> f64 {
        0.01
    }
    /// Resolves `--object` to what [`WorldHook::make_world`] takes; errors say what is known
    /// (the catalog, the closest name). By default the argument as given.
    fn resolve_object(&self, object: &str) -> Result<String, String> {
        Ok(object.to_string())
    }
    /// `--list-objects`: the objects this world can build, one per line.
    fn list_objects(&self) -> Result<String, String> {
        Err("this build has no simulator, so no objects".into())
    }
    /// `--list-strategies`: the strategies the robot leaves know, one per line.
    fn list_strategies(&self) -> Result<String, String> {
        Err("this build has no simulator, so no strategies".into())
    }
    /// Fields this hook adds to the JSON summary (where its data came from, say).
    fn summary_fields(&self) -> Map<String, Value> {
        Map::new()
    }
}

/// No world: built-in nodes only; simulation time advances by the tick period per tick.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoWorld;

/// The world of [`NoWorld`]: a clock and nothing else.
#[derive(Debug, Default)]
pub struct ClockOnly {
    ctx: (),
}

impl World<()> for ClockOnly {
    fn context(&mut self) -> &mut () {
        &mut self.ctx
    }
    fn advance(&mut self, _dt_s: f64) -> Result<(), String> {
        Ok(())
    }
    fn fell(&self) -> bool {
        false
    }
    fn report(&self) -> Map<String, Value> {
        Map::new()
    }
}

impl WorldHook for NoWorld {
    type Ctx = ();
    fn register(&self, _registry: &mut Registry<()>) -> Result<(), RegistryError> {
        Ok(())
    }
    fn make_world(&self, _object: Option<&str>, _seed: u64) -> Result<Box<dyn World<()>>, String> {
        Ok(Box::new(ClockOnly::default()))
    }
    fn has_simulator(&self) -> bool {
        false
    }
}
