//! `parallel_all` and `try_catch` (BehaviorTree.CPP v4 `ParallelAllNode`, `TryCatchNode`).

use crate::status::Status;
use crate::tree::Tree;

impl<C> Tree<C> {
    /// `ParallelAllNode`: ticks every unfinished child each tick; once all finished (skipped
    /// ones aside) it halts them and fails if at least `max_failures` failed, else succeeds.
    pub(super) fn tick_parallel_all(
        &mut self,
        id: usize,
        user: &mut C,
        max_failures: i64,
    ) -> Status {
        let count = self.nodes[id].count as i64;
        let threshold = if max_failures < 0 {
            (count + max_failures + 1).max(0)
        } else {
            max_failures
        };
        let mut skipped = 0;
        let mut completed = 0;
        for i in 0..count as usize {
            let c = self.child(id, i);
            // completed_list_: a finished child keeps its status until the node ends.
            if self.nodes[c].status.is_completed() {
                completed += 1;
                continue;
            }
            match self.tick_node(c, user) {
                Status::Success => completed += 1,
                Status::Failure => {
                    completed += 1;
                    self.nodes[id].m += 1;
                }
                Status::Running => {}
                Status::Skipped => skipped += 1,
                Status::Idle => return self.idle_child(id),
            }
        }
        if skipped == count {
            return Status::Skipped;
        }
        if skipped + completed >= count {
            let failed = self.nodes[id].m >= threshold;
            self.nodes[id].m = 0;
            self.reset_children(id, user);
            return if failed {
                Status::Failure
            } else {
                Status::Success
            };
        }
        Status::Running
    }

    /// `TryCatchNode`: the children but the last are ticked as a sequence (no wake-up); when
    /// one fails they are reset and the last (catch) child runs in the same tick; when the
    /// catch child finishes, whatever it returned, the node fails. State: `cursor` = try child,
    /// `n` = skipped count, `flag` = in the catch child.
    pub(super) fn tick_try_catch(&mut self, id: usize, user: &mut C) -> Status {
        let count = self.nodes[id].count as usize;
        if count < 2 {
            // The loader refuses this; never index past the children.
            self.warn_node(id, "try_catch needs 2 or more children");
            return Status::Failure;
        }
        let try_count = count - 1;
        if self.nodes[id].status == Status::Idle {
            self.nodes[id].n = 0;
            self.nodes[id].flag = false;
        }
        if !self.nodes[id].flag {
            while (self.nodes[id].cursor as usize) < try_count {
                let c = self.child(id, self.nodes[id].cursor as usize);
                match self.tick_node(c, user) {
                    Status::Running => return Status::Running,
                    Status::Failure => {
                        self.reset_children(id, user);
                        self.nodes[id].cursor = 0;
                        self.nodes[id].flag = true;
                        break;
                    }
                    Status::Success => self.nodes[id].cursor += 1,
                    Status::Skipped => {
                        self.nodes[id].cursor += 1;
                        self.nodes[id].n += 1;
                    }
                    Status::Idle => return self.idle_child(id),
                }
            }
            if !self.nodes[id].flag {
                let all_skipped = self.nodes[id].n == try_count as i64;
                self.reset_children(id, user);
                self.nodes[id].cursor = 0;
                self.nodes[id].n = 0;
                return if all_skipped {
                    Status::Skipped
                } else {
                    Status::Success
                };
            }
        }
        let c = self.child(id, count - 1);
        if self.tick_node(c, user) == Status::Running {
            return Status::Running;
        }
        self.reset_children(id, user);
        self.nodes[id].cursor = 0;
        self.nodes[id].flag = false;
        Status::Failure
    }

    /// `TryCatchNode::halt`: with `catch_on_halt`, a node halted while in its try children
    /// halts them and ticks the catch child once (halting it if it is still running); then
    /// everything is reset.
    pub(super) fn halt_try_catch(&mut self, id: usize, user: &mut C, catch_on_halt: bool) {
        let count = self.nodes[id].count as usize;
        if catch_on_halt && !self.nodes[id].flag && count >= 2 {
            for i in 0..count - 1 {
                let c = self.child(id, i);
                self.halt_node(c, user);
            }
            let c = self.child(id, count - 1);
            if self.tick_node(c, user) == Status::Running {
                self.halt_node(c, user);
            }
        }
        let node = &mut self.nodes[id];
        node.cursor = 0;
        node.n = 0;
        node.flag = false;
        self.reset_children(id, user);
    }
}
