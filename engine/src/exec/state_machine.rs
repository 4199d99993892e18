//! `state_machine`: haul's own node (BehaviorTree.CPP has none), modelled on SMACH / YASMIN
//! state machines. Children are `state` nodes, one per state, each with one child.
//!
//! A tick runs the active state's child. When it completes, its outcome (the status name, or
//! the string in the state's `outcome` key if `on` has a transition for it) picks the next
//! state, which is entered **in the same tick**, as a sequence moves to its next child. A state
//! is entered at most once per tick: a transition back to a state already run in this tick
//! returns `Running` and enters it on the next tick (as BehaviorTree.CPP's `Repeat` and
//! `RetryUntilSuccessful` yield between synchronous cycles), so a cycle of instant states
//! cannot spin forever inside one tick. `success` / `failure` end the machine with that status.

use crate::ports::Binding;
use crate::status::Status;
use crate::tree::{Kind, Tree};

/// Where a transition leads, at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Next {
    /// Enter state `i` (child index of the machine).
    State(u32),
    /// End with success.
    Success,
    /// End with failure.
    Failure,
}

/// The transitions of one state.
#[derive(Debug)]
pub(crate) struct StateRow {
    pub(crate) on_success: Next,
    pub(crate) on_failure: Next,
    /// The key read for a named outcome when the child completes.
    pub(crate) outcome: Option<Binding>,
    /// Named outcomes (besides success and failure) and their targets.
    pub(crate) named: Box<[(std::rc::Rc<str>, Next)]>,
}

impl<C> Tree<C> {
    fn transition(&self, id: usize, state: usize, s: Status) -> Next {
        let Kind::StateMachine { rows, .. } = &self.nodes[id].kind else {
            return Next::Failure;
        };
        let row = &rows[state];
        if let Some(Binding::Slot(k)) = &row.outcome
            && let Some(crate::value::Value::Str(v)) = self.bb.get(*k)
            && let Some((_, t)) = row.named.iter().find(|(n, _)| **n == **v)
        {
            return *t;
        }
        match s {
            Status::Failure => row.on_failure,
            _ => row.on_success,
        }
    }

    /// Ticks the active state, following transitions (see the module doc).
    pub(super) fn tick_state_machine(&mut self, id: usize, user: &mut C) -> Status {
        if self.nodes[id].status == Status::Idle || self.nodes[id].cursor < 0 {
            let Kind::StateMachine { initial, .. } = self.nodes[id].kind else {
                return Status::Failure;
            };
            self.nodes[id].cursor = i64::from(initial);
        }
        loop {
            let state = self.nodes[id].cursor as usize;
            let sn = self.child(id, state);
            // `n` of a state node: the tick it was last entered in.
            if self.nodes[sn].status == Status::Idle {
                if self.nodes[sn].n == self.tick_no as i64 {
                    return Status::Running;
                }
                self.nodes[sn].n = self.tick_no as i64;
            }
            let s = self.tick_node(sn, user);
            match s {
                Status::Running => return Status::Running,
                Status::Idle => return self.idle_child(id),
                // A skipped child did nothing wrong: it takes the `success` transition.
                Status::Success | Status::Failure | Status::Skipped => {}
            }
            let next = self.transition(id, state, s);
            // As a decorator's resetChild: the finished state and its child are idle again.
            self.reset_children(sn, user);
            self.halt_node(sn, user);
            match next {
                Next::State(j) => self.nodes[id].cursor = i64::from(j),
                Next::Success | Next::Failure => {
                    self.nodes[id].cursor = -1;
                    return if next == Next::Success {
                        Status::Success
                    } else {
                        Status::Failure
                    };
                }
            }
        }
    }
}
