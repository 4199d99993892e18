//! Trace events: every status change and every blackboard write, stamped with the tick number
//! and simulation time. The JSON-lines form is described in `docs/trace-format.md`.

use crate::blackboard::SlotId;
use crate::status::Status;
use crate::value::Value;

/// Why a node's status changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cause {
    /// The node was ticked and returned a new status.
    Tick,
    /// The node was running and was halted (its `on_halted` ran, for leaves).
    Halt,
    /// A completed node was reset to idle by its parent (BehaviorTree.CPP `resetStatus`).
    Reset,
}

impl Cause {
    /// `tick`, `halt` or `reset`.
    pub fn name(self) -> &'static str {
        match self {
            Cause::Tick => "tick",
            Cause::Halt => "halt",
            Cause::Reset => "reset",
        }
    }
}

/// One trace event.
#[derive(Clone, Debug, PartialEq)]
pub enum TraceEvent {
    /// A node's status changed.
    Status {
        /// Tree tick number (the first tick is 1).
        tick: u64,
        /// Simulation time of the tick, s.
        time_s: f64,
        /// Node index (pre-order); [`crate::Tree::node_path`] names it.
        node: u32,
        /// Status before.
        from: Status,
        /// Status after.
        to: Status,
        /// Why.
        cause: Cause,
    },
    /// A blackboard slot was written.
    Write {
        /// Tree tick number.
        tick: u64,
        /// Simulation time of the tick, s.
        time_s: f64,
        /// The slot; [`crate::Blackboard::name`] names it.
        slot: SlotId,
        /// The value written.
        value: Value,
    },
}

/// Where events go while a tree ticks. Disabled, it records nothing and costs one branch.
#[derive(Debug, Default)]
pub struct TraceBuffer {
    pub(crate) enabled: bool,
    pub(crate) events: Vec<TraceEvent>,
}

impl TraceBuffer {
    pub(crate) fn push(&mut self, e: TraceEvent) {
        if self.enabled {
            self.events.push(e);
        }
    }
}
