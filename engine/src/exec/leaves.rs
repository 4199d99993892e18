//! Built-in leaves and the stateful-action protocol for registered leaves.

use super::decorators::TIME_EPS_S;
use crate::leaf::TickCtx;
use crate::ports::Binding;
use crate::status::Status;
use crate::trace::TraceEvent;
use crate::tree::{CmpOp, Kind, Tree};

impl<C> Tree<C> {
    /// `scripted`: the next listed status; the last one repeats. A fresh run starts over.
    pub(super) fn tick_scripted(&mut self, id: usize) -> Status {
        let node = &mut self.nodes[id];
        let Kind::Scripted { statuses } = &node.kind else {
            return Status::Failure;
        };
        match node.status {
            Status::Idle => node.n = 0,
            Status::Running => {}
            done => return done,
        }
        let i = (node.n as usize).min(statuses.len().saturating_sub(1));
        node.n += 1;
        statuses.get(i).copied().unwrap_or(Status::Failure)
    }

    /// `set`: copies a literal or another key into `key`, tracing the write.
    pub(super) fn tick_set(&mut self, id: usize) -> Status {
        let Kind::Set { key, value } = &self.nodes[id].kind else {
            return Status::Failure;
        };
        let key = *key;
        let v = match value {
            Binding::Literal(v) => v.clone(),
            Binding::Slot(s) => match self.bb.get(*s) {
                Some(v) => v.clone(),
                None => {
                    self.warn_node(id, "set: the source key is unset");
                    return Status::Failure;
                }
            },
        };
        if self.write_slot(id, key, v) {
            Status::Success
        } else {
            Status::Failure
        }
    }

    /// Writes `v` into `slot` for node `id`, tracing the write; false (and a warning) if the
    /// slot's type refuses it.
    pub(super) fn write_slot(
        &mut self,
        id: usize,
        slot: crate::blackboard::SlotId,
        v: crate::value::Value,
    ) -> bool {
        if self.trace.enabled {
            self.trace.push(TraceEvent::Write {
                tick: self.tick_no,
                time_s: self.now_s,
                slot,
                value: v.clone(),
            });
        }
        tracing::debug!(target: "haul_engine::trace", tick = self.tick_no, t = self.now_s, key = self.bb.name(slot), value = %v, "write");
        match self.bb.store(slot, v) {
            Ok(()) => true,
            Err(e) => {
                self.warn_node(id, &e);
                false
            }
        }
    }

    /// `check`: `key op value`; fails if the key is unset or the values are not comparable.
    pub(super) fn tick_check(&mut self, id: usize) -> Status {
        let Kind::Check { key, op, value } = &self.nodes[id].kind else {
            return Status::Failure;
        };
        let lhs = match key {
            Binding::Literal(v) => Some(v),
            Binding::Slot(s) => self.bb.get(*s),
        };
        let Some(lhs) = lhs else {
            return Status::Failure;
        };
        let holds = match op {
            CmpOp::Eq => lhs.loose_eq(value),
            CmpOp::Ne => !lhs.loose_eq(value),
            ord => match (lhs.as_f64(), value.as_f64()) {
                (Some(a), Some(b)) => match ord {
                    CmpOp::Lt => a < b,
                    CmpOp::Le => a <= b,
                    CmpOp::Gt => a > b,
                    _ => a >= b,
                },
                _ => false,
            },
        };
        if holds {
            Status::Success
        } else {
            Status::Failure
        }
    }

    /// `wait` (BehaviorTree.CPP `Sleep`): running until `seconds` of sim time have passed.
    pub(super) fn tick_wait(&mut self, id: usize) -> Status {
        let Kind::Wait { seconds } = &self.nodes[id].kind else {
            return Status::Failure;
        };
        let Some(d) = self
            .read_num(seconds)
            .filter(|s| s.is_finite() && *s >= 0.0)
        else {
            self.warn_node(id, "wait: seconds is unset, negative or not finite");
            return Status::Failure;
        };
        let node = &mut self.nodes[id];
        match node.status {
            Status::Idle => {
                node.t0_s = self.now_s;
                if d <= 0.0 {
                    Status::Success
                } else {
                    Status::Running
                }
            }
            Status::Running => {
                if self.now_s - node.t0_s >= d - TIME_EPS_S {
                    Status::Success
                } else {
                    Status::Running
                }
            }
            done => done,
        }
    }

    /// A registered leaf: a stateful one as `StatefulActionNode::tick` (a finished status is
    /// returned again until the leaf is reset), a synchronous one as `SyncActionNode` (run on
    /// every tick).
    pub(super) fn tick_leaf(
        &mut self,
        id: usize,
        index: usize,
        sync: bool,
        user: &mut C,
    ) -> Status {
        let prev = self.nodes[id].status;
        if !sync && !matches!(prev, Status::Idle | Status::Running) {
            return prev;
        }
        let mut ctx = TickCtx {
            now_s: self.now_s,
            tick: self.tick_no,
            user,
            bb: &mut self.bb,
            trace: &mut self.trace,
            bindings: &self.leaf_bindings[index],
        };
        let leaf = &mut self.leaves[index];
        let s = if sync || prev == Status::Idle {
            leaf.on_start(&mut ctx)
        } else {
            leaf.on_running(&mut ctx)
        };
        if s == Status::Idle {
            self.warn_node(id, "leaf returned idle; treating it as failure");
            return Status::Failure;
        }
        s
    }

    /// Calls `on_halted` of a running registered leaf.
    pub(crate) fn halt_leaf(&mut self, _id: usize, index: usize, user: &mut C) {
        let mut ctx = TickCtx {
            now_s: self.now_s,
            tick: self.tick_no,
            user,
            bb: &mut self.bb,
            trace: &mut self.trace,
            bindings: &self.leaf_bindings[index],
        };
        self.leaves[index].on_halted(&mut ctx);
    }
}
