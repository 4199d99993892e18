//! Execution rules: one `tick` and one `halt` per node kind, as BehaviorTree.CPP v4.
//!
//! Every tree built by BehaviorTree.CPP's factory has a wake-up signal, so its `retry`,
//! `repeat`, `sequence_with_memory`, `async_sequence` and `async_fallback` return `Running`
//! after a child that finished straight from idle (when there is more to do); this engine
//! does the same (one attempt, cycle or child per tick). `sequence` and `fallback` go on in
//! the same tick.

mod conditions;
mod controls;
mod decorators;
mod leaves;
mod loops;
mod more_controls;
mod scripts;
mod state_machine;
mod updated;

pub(crate) use loops::queue_of;
pub(crate) use state_machine::{Next, StateRow};

use crate::status::Status;
use crate::tree::{Kind, Tree};

impl<C> Tree<C> {
    /// Dispatches one tick of node `id` (its status is recorded by the caller).
    #[inline(always)]
    pub(crate) fn exec(&mut self, id: usize, user: &mut C) -> Status {
        match self.nodes[id].kind {
            Kind::Sequence => self.tick_sequence(id, user, false, false),
            Kind::AsyncSequence => self.tick_sequence(id, user, false, true),
            Kind::SequenceWithMemory => self.tick_sequence(id, user, true, true),
            Kind::ReactiveSequence => self.tick_reactive(id, user, true),
            Kind::Fallback => self.tick_fallback(id, user, false),
            Kind::AsyncFallback => self.tick_fallback(id, user, true),
            Kind::ReactiveFallback => self.tick_reactive(id, user, false),
            Kind::Parallel { success, failure } => self.tick_parallel(id, user, success, failure),
            Kind::ParallelAll { max_failures } => self.tick_parallel_all(id, user, max_failures),
            Kind::TryCatch { .. } => self.tick_try_catch(id, user),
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
            Kind::Loop { .. } => self.tick_loop(id, user),
            Kind::EntryUpdated { .. } => self.tick_entry_updated(id, user),
            Kind::SubTree => {
                // SubTreeNode::tick: a completed child is reset.
                let c = self.child(id, 0);
                let s = self.tick_node(c, user);
                if s.is_completed() {
                    self.halt_node(c, user);
                }
                s
            }
            // The machine resets a finished state and its child (`tick_state_machine`), after
            // reading the outcome key.
            Kind::State => {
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
            Kind::Script { prog } => self.tick_script(id, prog),
            Kind::ScriptCondition { prog } => self.tick_script_condition(id, prog),
            Kind::Precondition { .. } => self.tick_precondition(id, user),
            Kind::Unset { key } => {
                self.bb.unset(key);
                Status::Success
            }
            Kind::WasEntryUpdated { .. } => self.tick_was_entry_updated(id),
            Kind::Leaf { index, sync } => self.tick_leaf(id, index as usize, sync, user),
        }
    }

    /// Halts a running node: runs its kind's `halt` (children first), leaving the status to
    /// the caller ([`Tree::halt_node`]).
    pub(crate) fn halt_running(&mut self, id: usize, user: &mut C) {
        let node = &mut self.nodes[id];
        match node.kind {
            // SequenceWithMemory::halt keeps its index in BehaviorTree.CPP v4.
            Kind::SequenceWithMemory | Kind::RunOnce { .. } => {}
            Kind::Sequence
            | Kind::AsyncSequence
            | Kind::Fallback
            | Kind::AsyncFallback
            | Kind::IfThenElse => node.cursor = 0,
            Kind::ReactiveSequence
            | Kind::ReactiveFallback
            | Kind::Switch { .. }
            | Kind::StateMachine { .. } => node.cursor = -1,
            Kind::Parallel { .. }
            | Kind::ParallelAll { .. }
            | Kind::Retry { .. }
            | Kind::Repeat { .. } => {
                node.n = 0;
                node.m = 0;
            }
            Kind::TryCatch { catch_on_halt } => {
                self.halt_try_catch(id, user, catch_on_halt);
                return;
            }
            Kind::EntryUpdated { .. } => node.flag = false,
            Kind::Timeout { .. } | Kind::Delay { .. } => node.flag = false,
            Kind::Leaf { index, .. } => {
                self.halt_leaf(id, index as usize, user);
                return;
            }
            _ => {}
        }
        self.reset_children(id, user);
    }
}
