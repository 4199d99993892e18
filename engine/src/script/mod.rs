//! The script language of BehaviorTree.CPP v4 (`include/behaviortree_cpp/scripting/`):
//! assignments, arithmetic, comparisons, logic, `?:` and enums, on blackboard keys.
//!
//! Trees use scripts through the `script`, `script_condition` and `precondition` nodes and the
//! `_skipIf` ... `_onHalted` attributes; the loader parses, types and compiles every script
//! when the tree is loaded (`docs/tree-authoring.md`). This module's public functions run a
//! script on a free-standing [`Blackboard`], for tests, tools and benchmarks:
//!
//! ```
//! use haul_engine::{Blackboard, PortType, Value, script};
//! let mut bb = Blackboard::default();
//! bb.define("a", PortType::Int, Some(Value::Int(5)));
//! let p = script::compile("b := a * 2; b > 3", &mut bb, &[]).unwrap();
//! assert_eq!(p.eval(&mut bb), Ok(Value::Bool(true)));
//! assert_eq!(bb.get_by_name("b"), Some(&Value::Int(10)));
//! ```

mod ast;
mod eval;
mod lower;
mod parse;
mod scalar;
mod types;

use std::rc::Rc;

pub use ast::{AssignOp, BinOp, CmpOp, Expr, Lit, Script, Span, UnOp};
pub use eval::{EvalError, Program};
pub use parse::{MAX_SCRIPT_LEN, ScriptError, parse};

pub(crate) use lower::{Env, Resolved, lower};

use crate::blackboard::{Blackboard, SlotId};
use crate::value::PortType;

struct Sandbox<'a> {
    bb: &'a mut Blackboard,
    enums: &'a [(&'a str, i64)],
}

impl Env for Sandbox<'_> {
    fn resolve(&mut self, name: &str, _root: bool, create: bool) -> Option<Resolved> {
        if let Some((_, v)) = self.enums.iter().find(|(n, _)| *n == name) {
            return Some(Resolved::Enum(*v));
        }
        match self.bb.slot_by_name(name) {
            Some(s) => Some(Resolved::Slot(s)),
            None if create => Some(Resolved::Slot(self.bb.define(name, PortType::Any, None))),
            None => None,
        }
    }

    fn slot_type(&self, slot: SlotId) -> PortType {
        self.bb.slot_type(slot)
    }
}

/// Parses, type-checks and compiles `code` against the keys of `bb` (a `:=` to a new key adds
/// it, untyped) and the enum values `enums`. Errors carry the byte offset of the offending
/// character.
pub fn compile(
    code: &str,
    bb: &mut Blackboard,
    enums: &[(&str, i64)],
) -> Result<Program, ScriptError> {
    let script = parse(code)?;
    let mut env = Sandbox { bb, enums };
    let l = lower(&script, Rc::from(code), &mut env);
    match l.errors.into_iter().next() {
        Some(e) => Err(e),
        None => Ok(l.program),
    }
}
