//! A loaded, runnable tree: nodes in pre-order, the blackboard, user leaves and the trace.
//!
//! The execution rules live in `exec/` (controls, decorators, leaves); this file holds the data,
//! the public API and the status bookkeeping shared by all nodes.

use std::rc::Rc;

use crate::blackboard::{Blackboard, SlotId};
use crate::leaf::Leaf;
use crate::load::diag::Loc;
use crate::ports::Binding;
use crate::script::Program;
use crate::status::Status;
use crate::trace::{Cause, TraceBuffer, TraceEvent};
use crate::value::{PortType, Value};

/// Comparison of the `check` leaf.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum CmpOp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

/// What a node is, with its load-time parameters.
#[derive(Debug)]
pub(crate) enum Kind {
    Sequence,
    AsyncSequence,
    SequenceWithMemory,
    ReactiveSequence,
    Fallback,
    AsyncFallback,
    ReactiveFallback,
    Parallel {
        success: i64,
        failure: i64,
    },
    ParallelAll {
        /// Failure threshold as given (negative = counted from all children).
        max_failures: i64,
    },
    TryCatch {
        catch_on_halt: bool,
    },
    IfThenElse,
    WhileDoElse,
    Switch {
        var: Binding,
        cases: Box<[Value]>,
    },
    Inverter,
    ForceSuccess,
    ForceFailure,
    Retry {
        attempts: Binding,
    },
    Repeat {
        cycles: Binding,
    },
    Timeout {
        seconds: Binding,
    },
    Delay {
        seconds: Binding,
    },
    RunOnce {
        then_skip: bool,
    },
    KeepRunningUntilFailure,
    Loop {
        /// A literal queue (already a list of `elem`) or a slot holding a list or a string.
        queue: Binding,
        /// Where each value is written.
        value: SlotId,
        /// Element type.
        elem: PortType,
        /// Returned when the queue is empty.
        if_empty: Status,
        /// The queue of the current run (`n` is the position of its next value).
        current: Option<Rc<[Value]>>,
    },
    EntryUpdated {
        entry: SlotId,
        /// `Skipped` (skip_unless_updated) or `Running` (wait_value_update).
        if_not_updated: Status,
    },
    SubTree,
    /// `state_machine`: children are `State` nodes; `cursor` is the active state.
    StateMachine {
        rows: Box<[crate::exec::StateRow]>,
        initial: u32,
    },
    /// One state of a machine: runs its only child (`n` is the tick it was last entered in).
    State,
    AlwaysSuccess,
    AlwaysFailure,
    Scripted {
        statuses: Box<[Status]>,
    },
    Set {
        key: SlotId,
        value: Binding,
    },
    Check {
        key: Binding,
        op: CmpOp,
        value: Value,
    },
    Wait {
        seconds: Binding,
    },
    Unset {
        key: SlotId,
    },
    WasEntryUpdated {
        entry: SlotId,
    },
    /// `script`: runs program `prog` of [`Tree::scripts`].
    Script {
        prog: u32,
    },
    /// `script_condition`.
    ScriptCondition {
        prog: u32,
    },
    /// `precondition` (`flag` is BehaviorTree.CPP's `_children_running`).
    Precondition {
        prog: u32,
        otherwise: Status,
    },
    Leaf {
        index: u32,
        /// Synchronous (`register_sync`): run on every tick, as BehaviorTree.CPP's
        /// `SyncActionNode` / `ConditionNode`.
        sync: bool,
    },
}

/// One node's runtime record.
#[derive(Debug)]
pub(crate) struct Node {
    pub(crate) kind: Kind,
    pub(crate) status: Status,
    /// Children are `child_ids[first..first + count]`.
    pub(crate) first: u32,
    pub(crate) count: u32,
    /// Cursor / running child index (-1 = none), per node kind.
    pub(crate) cursor: i64,
    /// Counter (retry attempts, repeat cycles, parallel successes, scripted position).
    pub(crate) n: i64,
    /// Second counter (parallel failures).
    pub(crate) m: i64,
    /// Start time of a timer (timeout, delay, wait), s.
    pub(crate) t0_s: f64,
    /// Flag (timer started, run_once done).
    pub(crate) flag: bool,
    /// Status remembered by run_once.
    pub(crate) memo: Status,
    /// Index in [`Tree::conds`] of the node's pre/post-condition attributes, or [`NO_CONDS`].
    pub(crate) conds: u32,
}

/// [`Node::conds`] of a node without attributes.
pub(crate) const NO_CONDS: u32 = u32::MAX;

/// A node's attributes: program indices in [`Tree::scripts`] (or [`NO_CONDS`]), in the order
/// of `load::scripts::ATTRIBUTES`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Conds(pub(crate) [u32; 8]);

impl Node {
    pub(crate) fn new(kind: Kind) -> Self {
        Node {
            kind,
            status: Status::Idle,
            first: 0,
            count: 0,
            cursor: 0,
            n: 0,
            m: 0,
            t0_s: 0.0,
            flag: false,
            memo: Status::Idle,
            conds: NO_CONDS,
        }
    }
}

/// Static description of a node, for traces, views and errors.
#[derive(Clone, Debug)]
pub(crate) struct NodeMeta {
    pub(crate) type_name: Rc<str>,
    pub(crate) name: Option<Rc<str>>,
    pub(crate) path: Rc<str>,
    pub(crate) depth: u32,
    pub(crate) loc: Loc,
    /// For a `subtree` node, the name of the tree it expands (shown by `to_dot`).
    pub(crate) tree_name: Option<Rc<str>>,
}

/// A runnable behaviour tree over user context `C`. Build one with [`crate::Loader`].
pub struct Tree<C> {
    pub(crate) nodes: Vec<Node>,
    pub(crate) child_ids: Vec<u32>,
    pub(crate) meta: Vec<NodeMeta>,
    pub(crate) leaves: Vec<Box<dyn Leaf<C>>>,
    pub(crate) leaf_bindings: Vec<Box<[Binding]>>,
    /// Compiled scripts (script nodes and attributes).
    pub(crate) scripts: Vec<Program>,
    /// Attributes of the nodes that have some.
    pub(crate) conds: Vec<Conds>,
    pub(crate) bb: Blackboard,
    pub(crate) trace: TraceBuffer,
    /// Tick number of the last visit of each node, and of its last halt.
    pub(crate) visited: Vec<u64>,
    pub(crate) halted: Vec<u64>,
    /// What each node returned the last time it was ticked.
    pub(crate) returned: Vec<Status>,
    pub(crate) tick_no: u64,
    pub(crate) now_s: f64,
}

impl<C> std::fmt::Debug for Tree<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Tree")
            .field("nodes", &self.nodes.len())
            .field("tick", &self.tick_no)
            .finish()
    }
}

impl<C> Tree<C> {
    /// Ticks the root once at simulation time `now_s` (s) and returns its status. As
    /// BehaviorTree.CPP's `tickRoot`, a root that returns success or failure is then reset to
    /// idle (traced as a `reset`), so ticking again starts a new run.
    pub fn tick(&mut self, now_s: f64, user: &mut C) -> Status {
        self.tick_no += 1;
        self.now_s = now_s;
        let _span =
            tracing::debug_span!(target: "haul_engine::trace", "tick", n = self.tick_no, t = now_s)
                .entered();
        if self.nodes.is_empty() {
            return Status::Failure;
        }
        let s = self.tick_node(0, user);
        // BehaviorTree.CPP `Tree::tickRoot`: a root that completed is reset to idle, so the
        // next tick starts a fresh run of it (a root leaf is started again, not replayed).
        if s.is_completed() {
            self.set_status(0, Status::Idle, Cause::Reset);
        }
        s
    }

    /// Halts every running node (each running leaf's `on_halted` runs once) and resets the tree
    /// to idle, as BehaviorTree.CPP's `haltTree`.
    pub fn halt(&mut self, user: &mut C) {
        if !self.nodes.is_empty() {
            self.halt_node(0, user);
        }
    }

    /// What the root returned on the last tick (`Idle` before the first tick). A root that
    /// completed is itself idle again (see [`Tree::tick`]); this is its result.
    pub fn root_status(&self) -> Status {
        self.returned.first().copied().unwrap_or(Status::Idle)
    }

    /// Number of nodes (subtree instances expanded).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Ticks so far.
    pub fn tick_count(&self) -> u64 {
        self.tick_no
    }

    /// The blackboard.
    pub fn blackboard(&self) -> &Blackboard {
        &self.bb
    }

    /// Sets the main-tree key `name` before the first tick (a runner's command-line value over
    /// the file's `blackboard:` initial value). The key must exist in the loaded tree (declared
    /// under `blackboard:` or used by a port) and `value` must fit its type.
    pub fn set_initial(&mut self, name: &str, value: Value) -> Result<(), String> {
        if self.tick_no > 0 {
            return Err(format!(
                "blackboard key `{name}` may be set only before the first tick"
            ));
        }
        let slot = self
            .bb
            .slot_by_name(name)
            .ok_or_else(|| format!("the tree has no blackboard key `{name}`"))?;
        self.bb.store(slot, value)
    }

    /// Path of node `index` (`Main/root/lift[2]`): tree name, then each node's name or type.
    pub fn node_path(&self, index: u32) -> &str {
        self.meta.get(index as usize).map_or("?", |m| &m.path)
    }

    /// Status of every node, in pre-order (index = node index in trace events).
    pub fn statuses(&self) -> Vec<Status> {
        self.nodes.iter().map(|n| n.status).collect()
    }

    /// Turns event recording on or off (off by default; ticking costs nothing extra when off).
    pub fn set_tracing(&mut self, on: bool) {
        self.trace.enabled = on;
    }

    /// Takes the events recorded since the last call.
    pub fn take_events(&mut self) -> Vec<TraceEvent> {
        std::mem::take(&mut self.trace.events)
    }

    /// One event as a JSON object (the JSON-lines trace format, `docs/trace-format.md`).
    pub fn event_json(&self, e: &TraceEvent) -> serde_json::Value {
        use serde_json::json;
        match e {
            TraceEvent::Status {
                tick,
                time_s,
                node,
                from,
                to,
                cause,
            } => json!({
                "tick": tick, "t": time_s, "event": "status", "node": self.node_path(*node),
                "type": &*self.meta[*node as usize].type_name,
                "from": from.name(), "to": to.name(), "cause": cause.name(),
            }),
            TraceEvent::Write {
                tick,
                time_s,
                slot,
                value,
            } => json!({
                "tick": tick, "t": time_s, "event": "write", "key": self.bb.name(*slot), "value": value.to_json(),
            }),
        }
    }

    // ---- bookkeeping shared by exec/ ----

    #[inline]
    pub(crate) fn child(&self, id: usize, i: usize) -> usize {
        self.child_ids[self.nodes[id].first as usize + i] as usize
    }

    #[inline]
    pub(crate) fn set_status(&mut self, id: usize, to: Status, cause: Cause) {
        let from = self.nodes[id].status;
        if from != to {
            self.nodes[id].status = to;
            if self.trace.enabled {
                self.trace.push(TraceEvent::Status {
                    tick: self.tick_no,
                    time_s: self.now_s,
                    node: id as u32,
                    from,
                    to,
                    cause,
                });
            }
            tracing::trace!(target: "haul_engine::trace", tick = self.tick_no, t = self.now_s, node = &*self.meta[id].path, from = from.name(), to = to.name(), cause = cause.name());
        }
    }

    /// Ticks one node and records its new status (BehaviorTree.CPP `executeTick`).
    pub(crate) fn tick_node(&mut self, id: usize, user: &mut C) -> Status {
        self.visited[id] = self.tick_no;
        // Attributes cost one compare on nodes without them; `exec` keeps a single call site.
        let with_conds = self.nodes[id].conds != NO_CONDS;
        let pre = if with_conds {
            self.check_pre_conditions(id, user)
        } else {
            None
        };
        let s = match pre {
            Some(s) => s,
            None => self.exec(id, user),
        };
        if with_conds {
            self.check_post_conditions(id, s);
        }
        self.returned[id] = s;
        // "Preserve the IDLE state if skipped, but communicate SKIPPED to parent"
        // (BehaviorTree.CPP `TreeNode::executeTick`): a skipped node keeps its status.
        if s != Status::Skipped {
            self.set_status(id, s, Cause::Tick);
        }
        s
    }

    /// BehaviorTree.CPP `haltChild`: a running node is halted (recursively), then any node is
    /// reset to idle.
    pub(crate) fn halt_node(&mut self, id: usize, user: &mut C) {
        if self.nodes[id].status == Status::Running {
            self.halted[id] = self.tick_no;
            self.halt_running(id, user);
            self.set_status(id, Status::Idle, Cause::Halt);
            if self.nodes[id].conds != NO_CONDS {
                self.run_on_halted(id);
            }
        } else {
            self.set_status(id, Status::Idle, Cause::Reset);
        }
    }

    /// BehaviorTree.CPP `resetChildren`.
    pub(crate) fn reset_children(&mut self, id: usize, user: &mut C) {
        for i in 0..self.nodes[id].count as usize {
            let c = self.child(id, i);
            self.halt_node(c, user);
        }
    }

    /// Reads a numeric binding (literal or slot); `None` if unset or not a number.
    pub(crate) fn read_num(&self, b: &Binding) -> Option<f64> {
        match b {
            Binding::Literal(v) => v.as_f64(),
            Binding::Slot(s) => self.bb.get(*s).and_then(Value::as_f64),
        }
    }

    pub(crate) fn read_int(&self, b: &Binding) -> Option<i64> {
        match b {
            Binding::Literal(Value::Int(i)) => Some(*i),
            Binding::Slot(s) => match self.bb.get(*s) {
                Some(Value::Int(i)) => Some(*i),
                _ => None,
            },
            _ => None,
        }
    }

    pub(crate) fn warn_node(&self, id: usize, what: &str) {
        tracing::warn!(target: "haul_engine", node = &*self.meta[id].path, tick = self.tick_no, "{what}");
    }
}
