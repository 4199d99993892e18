//! Decorator nodes (BehaviorTree.CPP v4 `decorators/`), timers in simulation time.

use crate::status::Status;
use crate::tree::{Kind, Tree};

/// Slack for sim-time comparisons, s. The runner computes time as `tick_index * dt`, so a
/// timer of `k * dt` seconds can miss its tick only by rounding: at most a few ulps of the
/// current time, i.e. below 1e-12 s for any run shorter than 1e3 s. 1e-9 s covers that with
/// margin and is six orders of magnitude below the shortest control period (1 ms).
pub(crate) const TIME_EPS_S: f64 = 1e-9;

impl<C> Tree<C> {
    fn only_child(&self, id: usize) -> usize {
        self.child(id, 0)
    }

    /// `Inverter`.
    pub(super) fn tick_inverter(&mut self, id: usize, user: &mut C) -> Status {
        let c = self.only_child(id);
        match self.tick_node(c, user) {
            Status::Success => {
                self.halt_node(c, user);
                Status::Failure
            }
            Status::Failure => {
                self.halt_node(c, user);
                Status::Success
            }
            s => s,
        }
    }

    /// `ForceSuccess` / `ForceFailure`.
    pub(super) fn tick_force(&mut self, id: usize, user: &mut C, out: Status) -> Status {
        let c = self.only_child(id);
        match self.tick_node(c, user) {
            s @ (Status::Running | Status::Skipped) => s,
            Status::Idle => self.idle_child(id),
            _ => {
                self.halt_node(c, user);
                out
            }
        }
    }

    /// `RetryUntilSuccessful`: one attempt per tick when the child fails synchronously.
    pub(super) fn tick_retry(&mut self, id: usize, user: &mut C) -> Status {
        let Kind::Retry { attempts } = &self.nodes[id].kind else {
            return Status::Failure;
        };
        let Some(max) = self.read_int(attempts) else {
            self.warn_node(id, "attempts is unset or not an int");
            return Status::Failure;
        };
        let c = self.only_child(id);
        let mut do_loop = self.nodes[id].n < max || max == -1;
        while do_loop {
            let prev = self.nodes[c].status;
            match self.tick_node(c, user) {
                Status::Success => {
                    self.nodes[id].n = 0;
                    self.halt_node(c, user);
                    return Status::Success;
                }
                Status::Failure => {
                    self.nodes[id].n += 1;
                    do_loop = self.nodes[id].n < max || max == -1;
                    self.halt_node(c, user);
                    if prev == Status::Idle && do_loop {
                        return Status::Running;
                    }
                }
                Status::Running => return Status::Running,
                Status::Skipped => {
                    self.halt_node(c, user);
                    return Status::Skipped;
                }
                Status::Idle => return self.idle_child(id),
            }
        }
        self.nodes[id].n = 0;
        Status::Failure
    }

    /// `RepeatNode`: one cycle per tick when the child succeeds synchronously.
    pub(super) fn tick_repeat(&mut self, id: usize, user: &mut C) -> Status {
        let Kind::Repeat { cycles } = &self.nodes[id].kind else {
            return Status::Failure;
        };
        let Some(max) = self.read_int(cycles) else {
            self.warn_node(id, "cycles is unset or not an int");
            return Status::Failure;
        };
        let c = self.only_child(id);
        let mut do_loop = self.nodes[id].n < max || max == -1;
        while do_loop {
            let prev = self.nodes[c].status;
            match self.tick_node(c, user) {
                Status::Success => {
                    self.nodes[id].n += 1;
                    do_loop = self.nodes[id].n < max || max == -1;
                    self.halt_node(c, user);
                    if prev == Status::Idle && do_loop {
                        return Status::Running;
                    }
                }
                Status::Failure => {
                    self.nodes[id].n = 0;
                    self.halt_node(c, user);
                    return Status::Failure;
                }
                Status::Running => return Status::Running,
                Status::Skipped => {
                    self.halt_node(c, user);
                    return Status::Skipped;
                }
                Status::Idle => return self.idle_child(id),
            }
        }
        self.nodes[id].n = 0;
        Status::Success
    }

    fn timer_seconds(&self, id: usize) -> Option<f64> {
        let b = match &self.nodes[id].kind {
            Kind::Timeout { seconds } | Kind::Delay { seconds } | Kind::Wait { seconds } => seconds,
            _ => return None,
        };
        self.read_num(b).filter(|s| s.is_finite() && *s >= 0.0)
    }

    /// `TimeoutNode`: the first tick starts the clock; once `seconds` have elapsed the child is
    /// halted and the node fails.
    pub(super) fn tick_timeout(&mut self, id: usize, user: &mut C) -> Status {
        let Some(limit) = self.timer_seconds(id) else {
            self.warn_node(id, "seconds is unset, negative or not finite");
            return Status::Failure;
        };
        if !self.nodes[id].flag {
            self.nodes[id].flag = true;
            self.nodes[id].t0_s = self.now_s;
        }
        let c = self.only_child(id);
        if limit > 0.0 && self.now_s - self.nodes[id].t0_s >= limit - TIME_EPS_S {
            self.halt_node(c, user);
            self.nodes[id].flag = false;
            return Status::Failure;
        }
        let s = self.tick_node(c, user);
        if s.is_completed() {
            self.nodes[id].flag = false;
            self.halt_node(c, user);
        }
        s
    }

    /// `DelayNode`: running until `seconds` have elapsed since the first tick, then the child.
    pub(super) fn tick_delay(&mut self, id: usize, user: &mut C) -> Status {
        let Some(delay) = self.timer_seconds(id) else {
            self.warn_node(id, "seconds is unset, negative or not finite");
            return Status::Failure;
        };
        if !self.nodes[id].flag {
            self.nodes[id].flag = true;
            self.nodes[id].t0_s = self.now_s;
        }
        if self.now_s - self.nodes[id].t0_s < delay - TIME_EPS_S {
            return Status::Running;
        }
        let c = self.only_child(id);
        let s = self.tick_node(c, user);
        if s.is_completed() {
            self.nodes[id].flag = false;
            self.halt_node(c, user);
        }
        s
    }

    /// `RunOnceNode`: after the child's first completion, returns skipped (or its result).
    pub(super) fn tick_run_once(&mut self, id: usize, user: &mut C, then_skip: bool) -> Status {
        if self.nodes[id].flag {
            return if then_skip {
                Status::Skipped
            } else {
                self.nodes[id].memo
            };
        }
        let c = self.only_child(id);
        let s = self.tick_node(c, user);
        if s.is_completed() {
            self.nodes[id].flag = true;
            self.nodes[id].memo = s;
            self.halt_node(c, user);
        }
        s
    }

    /// `KeepRunningUntilFailure`.
    pub(super) fn tick_keep_running(&mut self, id: usize, user: &mut C) -> Status {
        let c = self.only_child(id);
        match self.tick_node(c, user) {
            Status::Failure => {
                self.halt_node(c, user);
                Status::Failure
            }
            Status::Success => {
                self.halt_node(c, user);
                Status::Running
            }
            s => s,
        }
    }
}
