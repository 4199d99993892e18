//! The leaf interface: BehaviorTree.CPP's `StatefulActionNode`, generic over a user context.

use std::fmt;
use std::rc::Rc;

use crate::blackboard::Blackboard;
use crate::ports::{Binding, FromValue, In, IntoValue, Out};
use crate::status::Status;
use crate::trace::{TraceBuffer, TraceEvent};

/// A leaf node. The engine calls, as BehaviorTree.CPP v4's `StatefulActionNode::tick` does:
/// `on_start` when the leaf is ticked while idle, `on_running` when ticked while running, and
/// `on_halted` exactly once when its running leaf is halted. Neither `on_start` nor `on_running`
/// may return [`Status::Idle`] (it is turned into `Failure` and logged).
///
/// `C` is the user context passed to [`crate::Tree::tick`] (a controller, say); reach it with
/// [`TickCtx::user`].
pub trait Leaf<C> {
    /// First tick of a run.
    fn on_start(&mut self, ctx: &mut TickCtx<'_, C>) -> Status;
    /// Later ticks while the leaf returns `Running`.
    fn on_running(&mut self, ctx: &mut TickCtx<'_, C>) -> Status;
    /// The running leaf was halted by an ancestor. Default: nothing to undo.
    fn on_halted(&mut self, ctx: &mut TickCtx<'_, C>) {
        let _ = ctx;
    }
    /// True for a synchronous leaf (BehaviorTree.CPP's `SyncActionNode` / `ConditionNode`):
    /// the engine then calls `on_start` on every tick it is ticked, whatever it returned
    /// before, instead of replaying a finished status. Leaves registered with
    /// [`crate::Registry::register_sync`] are synchronous. Default: false (stateful).
    fn is_sync(&self) -> bool {
        false
    }
}

/// A port read or write that failed at tick time.
#[derive(Clone, Debug, PartialEq)]
pub enum PortError {
    /// The key has not been written yet.
    Unset {
        /// Scoped key name.
        key: Rc<str>,
    },
    /// The stored value has another type than the port.
    WrongType {
        /// Scoped key name.
        key: Rc<str>,
        /// Human-readable detail.
        detail: String,
    },
    /// An output port was bound to a literal (cannot happen with a validated tree).
    NotAKey,
}

impl fmt::Display for PortError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PortError::Unset { key } => write!(f, "blackboard key `{key}` has not been written"),
            PortError::WrongType { key, detail } => write!(f, "blackboard key `{key}`: {detail}"),
            PortError::NotAKey => f.write_str("output port is not bound to a blackboard key"),
        }
    }
}

impl std::error::Error for PortError {}

/// What a leaf sees during one tick: sim time, the user context, its ports and the trace.
pub struct TickCtx<'a, C> {
    pub(crate) now_s: f64,
    pub(crate) tick: u64,
    pub(crate) user: &'a mut C,
    pub(crate) bb: &'a mut Blackboard,
    pub(crate) trace: &'a mut TraceBuffer,
    pub(crate) bindings: &'a [Binding],
}

impl<C> TickCtx<'_, C> {
    /// Simulation time of this tick, s.
    pub fn now_s(&self) -> f64 {
        self.now_s
    }

    /// Tree tick number (the first tick is 1).
    pub fn tick(&self) -> u64 {
        self.tick
    }

    /// The user context passed to [`crate::Tree::tick`].
    pub fn user(&mut self) -> &mut C {
        self.user
    }

    /// Reads an input port (literal or blackboard). Never allocates.
    pub fn read<T: FromValue>(&self, port: &In<T>) -> Result<T, PortError> {
        match &self.bindings[port.index] {
            Binding::Literal(v) => T::from_value(v).ok_or_else(|| PortError::WrongType {
                key: Rc::from("<literal>"),
                detail: format!("literal {v} is not a {}", T::TYPE.name()),
            }),
            Binding::Slot(s) => match self.bb.get(*s) {
                None => Err(PortError::Unset {
                    key: self.bb.name_rc(*s),
                }),
                Some(v) => T::from_value(v).ok_or_else(|| PortError::WrongType {
                    key: self.bb.name_rc(*s),
                    detail: format!(
                        "holds a {}, read as {}",
                        v.port_type().name(),
                        T::TYPE.name()
                    ),
                }),
            },
        }
    }

    /// Writes an output port; the write is type-checked and traced.
    pub fn write<T: IntoValue>(&mut self, port: &Out<T>, value: T) -> Result<(), PortError> {
        let Binding::Slot(slot) = self.bindings[port.index] else {
            return Err(PortError::NotAKey);
        };
        let v = value.into_value();
        if self.trace.enabled {
            self.trace.push(TraceEvent::Write {
                tick: self.tick,
                time_s: self.now_s,
                slot,
                value: v.clone(),
            });
        }
        tracing::debug!(target: "haul_engine::trace", tick = self.tick, t = self.now_s, key = self.bb.name(slot), value = %v, "write");
        self.bb
            .store(slot, v)
            .map_err(|detail| PortError::WrongType {
                key: self.bb.name_rc(slot),
                detail,
            })
    }
}
