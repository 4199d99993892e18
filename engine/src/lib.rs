//! haul-engine: a generic behaviour-tree engine with BehaviorTree.CPP v4 semantics.
//!
//! It knows nothing of robots: trees are YAML data (`docs/tree-authoring.md`; BehaviorTree.CPP v4
//! XML is read and written too, and `state_machine` adds SMACH-style state machines), leaves declare
//! typed ports and are registered in a [`Registry`], and time is the simulation time the runner
//! passes to [`Tree::tick`]. There is no wall clock and there are no threads, so a run is
//! deterministic. Every status change and blackboard write can be traced
//! (`docs/trace-format.md`).
//!
//! ```
//! use haul_engine::{Loader, Registry, Status};
//! let reg: Registry<()> = Registry::new();
//! let yaml = "sequence: [always_success, {wait: {seconds: 0.02}}]";
//! let mut tree = Loader::new(&reg).load_str(yaml, "inline.yaml").unwrap();
//! assert_eq!(tree.tick(0.00, &mut ()), Status::Running);
//! assert_eq!(tree.tick(0.01, &mut ()), Status::Running);
//! assert_eq!(tree.tick(0.02, &mut ()), Status::Success);
//! ```

#![warn(missing_docs)]

mod blackboard;
mod builtins;
mod exec;
mod leaf;
mod load;
mod names;
mod ports;
mod registry;
pub mod script;
mod status;
mod trace;
mod tree;
mod view;

pub use blackboard::{Blackboard, SlotId};
pub use builtins::{BUILTINS, BuiltinSpec, ChildCount};
pub use leaf::{Leaf, PortError, TickCtx};
pub use load::Loader;
pub use load::diag::{Diagnostic, LoadError, Loc};
pub use names::{closest, closest_value, is_snake_case};
pub use ports::{
    Binding, FromValue, In, IntoValue, Out, PortDefault, PortDir, PortIndex, PortSpec,
};
pub use registry::{LeafFactory, LeafKind, LeafSpec, Registry, RegistryError};
pub use status::Status;
pub use trace::{Cause, TraceEvent};
pub use tree::Tree;
pub use value::{PortType, Pose, Value};
pub use view::NodeInfo;

mod value;
