//! Script nodes (BehaviorTree.CPP v4 `actions/script_node.h`, `actions/script_condition.h`,
//! `decorators/script_precondition.h`) and the evaluation of compiled scripts on the tree's
//! blackboard, with every write traced.

use crate::blackboard::{Blackboard, SlotId};
use crate::script::EvalError;
use crate::status::Status;
use crate::trace::{TraceBuffer, TraceEvent};
use crate::tree::{Kind, Tree};
use crate::value::Value;

fn traced(
    trace: &mut TraceBuffer,
    tick: u64,
    now_s: f64,
) -> impl FnMut(SlotId, &Value, &Blackboard) + '_ {
    move |slot, v, bb| {
        if trace.enabled {
            trace.push(TraceEvent::Write {
                tick,
                time_s: now_s,
                slot,
                value: v.clone(),
            });
        }
        tracing::debug!(target: "haul_engine::trace", tick, t = now_s, key = bb.name(slot), value = %v, "write");
    }
}

impl<C> Tree<C> {
    fn script_failed(&self, id: usize, prog: u32, e: &EvalError) {
        let src = self.scripts.get(prog as usize).map_or("?", |p| p.source());
        self.warn_node(
            id,
            &format!("script `{src}` failed: {}", e.message(&self.bb)),
        );
    }

    /// Runs program `prog` for node `id`; `false` (with a warning) if it failed.
    #[inline(never)]
    pub(crate) fn run_script(&mut self, id: usize, prog: u32) -> bool {
        let Tree {
            scripts,
            bb,
            trace,
            tick_no,
            now_s,
            ..
        } = self;
        let Some(p) = scripts.get(prog as usize) else {
            return false;
        };
        let r = p.run_with(bb, &mut traced(trace, *tick_no, *now_s));
        match r {
            Ok(_) => true,
            Err(e) => {
                self.script_failed(id, prog, &e);
                false
            }
        }
    }

    /// Evaluates program `prog` as a condition for node `id`; `None` (with a warning) if it
    /// failed.
    #[inline(never)]
    pub(crate) fn test_script(&mut self, id: usize, prog: u32) -> Option<bool> {
        let Tree {
            scripts,
            bb,
            trace,
            tick_no,
            now_s,
            ..
        } = self;
        let p = scripts.get(prog as usize)?;
        let r = p.test_with(bb, &mut traced(trace, *tick_no, *now_s));
        match r {
            Ok(b) => Some(b),
            Err(e) => {
                self.script_failed(id, prog, &e);
                None
            }
        }
    }

    /// `ScriptNode`: success, or failure if the script failed (BehaviorTree.CPP throws).
    #[inline(never)]
    pub(super) fn tick_script(&mut self, id: usize, prog: u32) -> Status {
        if self.run_script(id, prog) {
            Status::Success
        } else {
            Status::Failure
        }
    }

    /// `ScriptCondition`: success if the script is true.
    #[inline(never)]
    pub(super) fn tick_script_condition(&mut self, id: usize, prog: u32) -> Status {
        match self.test_script(id, prog) {
            Some(true) => Status::Success,
            _ => Status::Failure,
        }
    }

    /// `PreconditionNode`: the `if` script is evaluated until the child starts
    /// (`_children_running`, kept in `flag`); while false the node returns `else`. Like
    /// BehaviorTree.CPP, a halt does not clear `_children_running`.
    #[inline(never)]
    pub(super) fn tick_precondition(&mut self, id: usize, user: &mut C) -> Status {
        let Kind::Precondition { prog, otherwise } = self.nodes[id].kind else {
            return Status::Failure;
        };
        if !self.nodes[id].flag {
            match self.test_script(id, prog) {
                Some(true) => self.nodes[id].flag = true,
                Some(false) => return otherwise,
                None => return Status::Failure,
            }
        }
        let c = self.child(id, 0);
        let s = self.tick_node(c, user);
        if s.is_completed() {
            self.halt_node(c, user);
            self.nodes[id].flag = false;
        }
        s
    }
}
