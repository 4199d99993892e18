//! Execution rules: one `tick` and one `halt` per node kind, as BehaviorTree.CPP v4.
//!
//! Every tree built by BehaviorTree.CPP's factory has a wake-up signal, so its `retry` and
//! `repeat` return `Running` between attempts of a child that finished synchronously; this
//! engine does the same (one attempt or cycle per tick).

mod controls;
mod decorators;
mod leaves;
mod state_machine;

pub(crate) use state_machine::{Next, StateRow};

use crate::status::Status;
use crate::tree::{Kind, Tree};

impl<C> Tree<C> {
    /// Dispatches one tick of node `id` (its status is recorded by the caller).
    pub(crate) fn exec(&mut self, id: usize, user: &mut C) -> Status {
        match self.nodes[id].kind {
            Kind::Sequence => self.tick_sequence(id, user, false),
            Kind::SequenceWithMemory => self.tick_sequence(id, user, true),
            Kind::ReactiveSequence => self.tick_reactive(id, user, true),
            Kind::Fallback => self.tick_fallback(id, user),
            Kind::ReactiveFallback => self.tick_reactive(id, user, false),
            Kind::Parallel { success, failure } => self.tick_parallel(id, user, success, failure),
            Kind::IfThenElse => self.tick_if_then_else(id, user),
            Kind::WhileDoElse => self.tick_while_do_else(id, user),
            Kind::Switch { .. } => self.tick_switch(id, user),
            Kind::Inverter => self.tick_inverter(id, user),
            Kind::ForceSuccess => self.tick_force(id, user, Status::Success),
            Kind::ForceFailure => self.tick_force(id, user, Status::Failure),
            Kind::Retry { .. } => self.tick_retry(id, user),
            Kind::Repeat { .. } => self.tick_repeat(id, user),
            Kind::Timeout { .. } => self.tick_timeout(id, user),
            Kind::Delay { .. } => self.tick_delay(id, user),
            Kind::RunOnce { then_skip } => self.tick_run_once(id, user, then_skip),
            Kind::KeepRunningUntilFailure => self.tick_keep_running(id, user),
            Kind::SubTree | Kind::State => {
                let c = self.child(id, 0);
                self.tick_node(c, user)
            }
            Kind::StateMachine { .. } => self.tick_state_machine(id, user),
            Kind::AlwaysSuccess => Status::Success,
            Kind::AlwaysFailure => Status::Failure,
            Kind::Scripted { .. } => self.tick_scripted(id),
            Kind::Set { .. } => self.tick_set(id),
            Kind::Check { .. } => self.tick_check(id),
            Kind::Wait { .. } => self.tick_wait(id),
            Kind::Leaf { index } => self.tick_leaf(id, index as usize, user),
        }
    }

    /// Halts a running node: runs its kind's `halt` (children first), leaving the status to
    /// the caller ([`Tree::halt_node`]).
    pub(crate) fn halt_running(&mut self, id: usize, user: &mut C) {
        let node = &mut self.nodes[id];
        match node.kind {
            // SequenceWithMemory::halt keeps its index in BehaviorTree.CPP v4.
            Kind::SequenceWithMemory | Kind::RunOnce { .. } => {}
            Kind::Sequence | Kind::Fallback | Kind::IfThenElse => node.cursor = 0,
            Kind::ReactiveSequence
            | Kind::ReactiveFallback
            | Kind::Switch { .. }
            | Kind::StateMachine { .. } => node.cursor = -1,
            Kind::Parallel { .. } | Kind::Retry { .. } | Kind::Repeat { .. } => {
                node.n = 0;
                node.m = 0;
            }
            Kind::Timeout { .. } | Kind::Delay { .. } => node.flag = false,
            Kind::Leaf { index } => {
                self.halt_leaf(id, index as usize, user);
                return;
            }
            _ => {}
        }
        self.reset_children(id, user);
    }
}
