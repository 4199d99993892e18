//! Control nodes (BehaviorTree.CPP v4 `controls/`).

use crate::status::Status;
use crate::tree::{Kind, Tree};

impl<C> Tree<C> {
    /// `Sequence`, `AsyncSequence` and `SequenceWithMemory`. With `wake` (async_sequence and
    /// sequence_with_memory, whose `requiresWakeUp()` is true in every factory-built tree), a
    /// child that succeeded straight from idle ends the tick with `Running` when more children
    /// remain: the next child is ticked on the next tick.
    pub(super) fn tick_sequence(
        &mut self,
        id: usize,
        user: &mut C,
        memory: bool,
        wake: bool,
    ) -> Status {
        let count = self.nodes[id].count as i64;
        if self.nodes[id].status == Status::Idle {
            // skipped_count_ is reset when the node starts (kept in `n`).
            self.nodes[id].n = 0;
        }
        while self.nodes[id].cursor < count {
            let c = self.child(id, self.nodes[id].cursor as usize);
            let prev = self.nodes[c].status;
            match self.tick_node(c, user) {
                Status::Running => return Status::Running,
                Status::Failure => {
                    if memory {
                        // "DO NOT reset current_child_idx_ on failure": halt from it onwards.
                        for i in self.nodes[id].cursor as usize..count as usize {
                            let c = self.child(id, i);
                            self.halt_node(c, user);
                        }
                    } else {
                        self.reset_children(id, user);
                        self.nodes[id].cursor = 0;
                    }
                    return Status::Failure;
                }
                Status::Success => {
                    self.nodes[id].cursor += 1;
                    if wake && prev == Status::Idle && self.nodes[id].cursor < count {
                        return Status::Running;
                    }
                }
                Status::Skipped => {
                    self.nodes[id].cursor += 1;
                    self.nodes[id].n += 1;
                }
                Status::Idle => return self.idle_child(id),
            }
        }
        let all_skipped = self.nodes[id].n == count;
        self.reset_children(id, user);
        self.nodes[id].cursor = 0;
        self.nodes[id].n = 0;
        if all_skipped {
            Status::Skipped
        } else {
            Status::Success
        }
    }

    /// `Fallback` and `AsyncFallback` (`wake`: a child that failed straight from idle ends the
    /// tick with `Running` when more children remain).
    pub(super) fn tick_fallback(&mut self, id: usize, user: &mut C, wake: bool) -> Status {
        let count = self.nodes[id].count as i64;
        if self.nodes[id].status == Status::Idle {
            self.nodes[id].n = 0;
        }
        while self.nodes[id].cursor < count {
            let c = self.child(id, self.nodes[id].cursor as usize);
            let prev = self.nodes[c].status;
            match self.tick_node(c, user) {
                Status::Running => return Status::Running,
                Status::Success => {
                    self.reset_children(id, user);
                    self.nodes[id].cursor = 0;
                    return Status::Success;
                }
                Status::Failure => {
                    self.nodes[id].cursor += 1;
                    if wake && prev == Status::Idle && self.nodes[id].cursor < count {
                        return Status::Running;
                    }
                }
                Status::Skipped => {
                    self.nodes[id].cursor += 1;
                    self.nodes[id].n += 1;
                }
                Status::Idle => return self.idle_child(id),
            }
        }
        let all_skipped = self.nodes[id].n == count;
        self.reset_children(id, user);
        self.nodes[id].cursor = 0;
        self.nodes[id].n = 0;
        if all_skipped {
            Status::Skipped
        } else {
            Status::Failure
        }
    }

    /// `ReactiveSequence` (`seq = true`) and `ReactiveFallback` (`seq = false`): every tick
    /// starts from the first child; a running child halts every other child.
    pub(super) fn tick_reactive(&mut self, id: usize, user: &mut C, seq: bool) -> Status {
        let count = self.nodes[id].count as usize;
        if self.nodes[id].status == Status::Idle {
            self.nodes[id].cursor = -1;
        }
        let (stop, pass) = if seq {
            (Status::Failure, Status::Success)
        } else {
            (Status::Success, Status::Failure)
        };
        let mut all_skipped = true;
        for i in 0..count {
            let c = self.child(id, i);
            let s = self.tick_node(c, user);
            all_skipped &= s == Status::Skipped;
            if s == Status::Running {
                for j in 0..count {
                    if j != i {
                        let o = self.child(id, j);
                        self.halt_node(o, user);
                    }
                }
                self.nodes[id].cursor = i as i64;
                return Status::Running;
            } else if s == stop {
                self.reset_children(id, user);
                return stop;
            } else if s == Status::Skipped {
                self.halt_node(c, user);
            } else if s == Status::Idle {
                return self.idle_child(id);
            }
        }
        self.reset_children(id, user);
        if all_skipped { Status::Skipped } else { pass }
    }

    /// `ParallelNode` with success/failure thresholds (negative = counted from all children).
    pub(super) fn tick_parallel(
        &mut self,
        id: usize,
        user: &mut C,
        success: i64,
        failure: i64,
    ) -> Status {
        let count = self.nodes[id].count as i64;
        let need_success = if success < 0 {
            (count + success + 1).max(0)
        } else {
            success
        };
        let need_failure = if failure < 0 {
            (count + failure + 1).max(0)
        } else {
            failure
        };
        let mut skipped = 0;
        for i in 0..count as usize {
            let c = self.child(id, i);
            // completed_list_: a child that finished keeps its status until the parallel ends.
            if !self.nodes[c].status.is_completed() {
                match self.tick_node(c, user) {
                    Status::Skipped => skipped += 1,
                    Status::Success => self.nodes[id].n += 1,
                    Status::Failure => self.nodes[id].m += 1,
                    Status::Running => {}
                    Status::Idle => return self.idle_child(id),
                }
            }
            let (ns, nf) = (self.nodes[id].n, self.nodes[id].m);
            if ns >= need_success || (success < 0 && ns + skipped >= need_success) {
                self.finish_parallel(id, user);
                return Status::Success;
            }
            if count - nf < need_success || nf == need_failure {
                self.finish_parallel(id, user);
                return Status::Failure;
            }
        }
        if skipped == count {
            Status::Skipped
        } else {
            Status::Running
        }
    }

    fn finish_parallel(&mut self, id: usize, user: &mut C) {
        self.nodes[id].n = 0;
        self.nodes[id].m = 0;
        self.reset_children(id, user);
    }

    /// `IfThenElseNode`: the condition is ticked only while no branch is running. With two
    /// children, a failed condition is returned as is: the children are not reset (the
    /// condition keeps its failure until an ancestor resets it), as in BehaviorTree.CPP.
    pub(super) fn tick_if_then_else(&mut self, id: usize, user: &mut C) -> Status {
        let count = self.nodes[id].count;
        if self.nodes[id].cursor == 0 {
            let c = self.child(id, 0);
            match self.tick_node(c, user) {
                Status::Running => return Status::Running,
                Status::Success => self.nodes[id].cursor = 1,
                Status::Failure if count == 3 => self.nodes[id].cursor = 2,
                Status::Failure => return Status::Failure,
                // BehaviorTree.CPP has no rule for a skipped condition; it is treated as
                // "nothing ran".
                Status::Skipped => {
                    self.reset_children(id, user);
                    return Status::Skipped;
                }
                Status::Idle => return self.idle_child(id),
            }
        }
        let c = self.child(id, self.nodes[id].cursor as usize);
        let s = self.tick_node(c, user);
        if s == Status::Running {
            return Status::Running;
        }
        self.reset_children(id, user);
        self.nodes[id].cursor = 0;
        s
    }

    /// `WhileDoElseNode`: the condition is re-ticked every tick; the branch not chosen is halted.
    pub(super) fn tick_while_do_else(&mut self, id: usize, user: &mut C) -> Status {
        let count = self.nodes[id].count;
        let c0 = self.child(id, 0);
        let s = match self.tick_node(c0, user) {
            Status::Running => return Status::Running,
            Status::Success => {
                if count == 3 {
                    let e = self.child(id, 2);
                    self.halt_node(e, user);
                }
                let d = self.child(id, 1);
                self.tick_node(d, user)
            }
            Status::Failure if count == 3 => {
                let d = self.child(id, 1);
                self.halt_node(d, user);
                let e = self.child(id, 2);
                self.tick_node(e, user)
            }
            Status::Failure => Status::Failure,
            Status::Skipped => Status::Skipped,
            Status::Idle => return self.idle_child(id),
        };
        if s == Status::Running {
            return Status::Running;
        }
        self.reset_children(id, user);
        s
    }

    /// `SwitchNode`: child i when `variable == cases[i]`, else the last child; a change of
    /// branch halts the one that was running.
    pub(super) fn tick_switch(&mut self, id: usize, user: &mut C) -> Status {
        let Kind::Switch { var, cases } = &self.nodes[id].kind else {
            return Status::Failure;
        };
        let current = match var {
            crate::ports::Binding::Literal(v) => Some(v),
            crate::ports::Binding::Slot(s) => self.bb.get(*s),
        };
        let mut pick = cases.len();
        if let Some(i) = current.and_then(|v| cases.iter().position(|c| c.loose_eq(v))) {
            pick = i;
        }
        let running = self.nodes[id].cursor;
        if running >= 0 && running as usize != pick && self.nodes[id].status != Status::Idle {
            let old = self.child(id, running as usize);
            self.halt_node(old, user);
        }
        let c = self.child(id, pick);
        let s = self.tick_node(c, user);
        match s {
            Status::Skipped => self.nodes[id].cursor = -1,
            Status::Running => self.nodes[id].cursor = pick as i64,
            _ => {
                self.reset_children(id, user);
                self.nodes[id].cursor = -1;
            }
        }
        s
    }

    /// A child returned `Idle`: only a broken leaf can do that; the parent fails.
    pub(super) fn idle_child(&self, id: usize) -> Status {
        self.warn_node(id, "a child returned idle; treating it as failure");
        Status::Failure
    }
}
