//! Pre- and post-condition attributes on any node, as BehaviorTree.CPP v4's
//! `TreeNode::executeTick`, `checkPreConditions`, `checkPostConditions` and `haltNode`
//! (`src/tree_node.cpp`).
//!
//! Pre-conditions are evaluated in the order `_failureIf`, `_successIf`, `_skipIf`, `_while`,
//! and only while the node is idle (or was skipped): the first true one of the first three
//! returns failure, success or skipped without ticking the node; a false `_while` returns
//! skipped. While the node is running only `_while` is evaluated, and a false one halts the
//! node and returns skipped. When the node's status is success or failure (ticked or from a
//! pre-condition), `_onSuccess` or `_onFailure` runs, then `_post`. `_onHalted` runs after the
//! node is halted while running. A script that fails to evaluate (BehaviorTree.CPP throws)
//! logs a warning; a failed pre-condition makes the node fail without being ticked.

use crate::status::Status;
use crate::tree::{NO_CONDS, Tree};

const FAILURE_IF: usize = 0;
const SUCCESS_IF: usize = 1;
const SKIP_IF: usize = 2;
const WHILE: usize = 3;
const ON_HALTED: usize = 4;
const ON_FAILURE: usize = 5;
const ON_SUCCESS: usize = 6;
const POST: usize = 7;

impl<C> Tree<C> {
    fn cond(&self, id: usize, which: usize) -> u32 {
        self.conds[self.nodes[id].conds as usize].0[which]
    }

    /// `checkPreConditions` of a node with attributes: `Some(status)` overrides the tick
    /// (failure if a script failed).
    #[cold]
    #[inline(never)]
    pub(crate) fn check_pre_conditions(&mut self, id: usize, user: &mut C) -> Option<Status> {
        let status = self.nodes[id].status;
        for which in [FAILURE_IF, SUCCESS_IF, SKIP_IF, WHILE] {
            let prog = self.cond(id, which);
            if prog == NO_CONDS {
                continue;
            }
            if matches!(status, Status::Idle | Status::Skipped) {
                let Some(holds) = self.test_script(id, prog) else {
                    return Some(Status::Failure);
                };
                match (which, holds) {
                    (FAILURE_IF, true) => return Some(Status::Failure),
                    (SUCCESS_IF, true) => return Some(Status::Success),
                    (SKIP_IF, true) => return Some(Status::Skipped),
                    (WHILE, false) => return Some(Status::Skipped),
                    _ => {}
                }
            } else if status == Status::Running && which == WHILE {
                match self.test_script(id, prog) {
                    Some(true) => {}
                    Some(false) => {
                        self.halt_node(id, user);
                        return Some(Status::Skipped);
                    }
                    None => return Some(Status::Failure),
                }
            }
        }
        None
    }

    /// `checkPostConditions`: after a node with attributes returned `s`.
    #[cold]
    #[inline(never)]
    pub(crate) fn check_post_conditions(&mut self, id: usize, s: Status) {
        if !s.is_completed() {
            return;
        }
        let which = if s == Status::Success {
            ON_SUCCESS
        } else {
            ON_FAILURE
        };
        for w in [which, POST] {
            let prog = self.cond(id, w);
            if prog != NO_CONDS {
                self.run_script(id, prog);
            }
        }
    }

    /// `haltNode`'s `_onHalted` script, after the node was halted.
    #[cold]
    #[inline(never)]
    pub(crate) fn run_on_halted(&mut self, id: usize) {
        let prog = self.cond(id, ON_HALTED);
        if prog != NO_CONDS {
            self.run_script(id, prog);
        }
    }
}
