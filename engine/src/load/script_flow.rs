//! Scripts at instantiation: names resolved through the node's scope (pass 1: the script's
//! reads and writes join the blackboard-flow checks), then, once every key's type is known,
//! typed and compiled (pass 2).

use super::diag::{Diags, Loc};
use super::scripts::ScriptSrc;
use crate::blackboard::{Blackboard, SlotId};
use crate::script::{AssignOp, Env, Program, Resolved, lower};
use crate::value::{PortType, Value};

/// A script resolved by pass 1, waiting for pass 2.
pub(crate) struct Pending {
    pub(crate) src: ScriptSrc,
    /// What resolved each name, in order of resolution (replayed by pass 2).
    pub(crate) names: Vec<Resolved>,
    /// True if the script's value is used as a condition.
    pub(crate) cond: bool,
    /// Names the script in messages (`` `_skipIf` ``, `` `code` of `script` ``).
    pub(crate) what: String,
    /// Where each of its writes sits in the flow checks: `(slot, index in the slot's writers)`.
    pub(crate) writers: Vec<(SlotId, usize)>,
}

/// The facts pass 1 found in one script.
pub(crate) struct Facts {
    pub(crate) reads: Vec<(SlotId, Loc)>,
    /// `(slot, type stored, where, literal stored)`.
    pub(crate) writes: Vec<(SlotId, PortType, Loc, Option<Value>)>,
    /// Writes with `=` or `op=`, which need the key to exist: `(slot, where, operator)`.
    pub(crate) existing: Vec<(SlotId, Loc, &'static str)>,
}

/// Pass 1's view of names: enums, then keys of the scope (created on first use).
pub(crate) struct Pass1<'f> {
    pub(crate) resolve: &'f mut dyn FnMut(&str, bool) -> Resolved,
    pub(crate) names: Vec<Resolved>,
}

impl Env for Pass1<'_> {
    fn resolve(&mut self, name: &str, root: bool, _create: bool) -> Option<Resolved> {
        let r = (self.resolve)(name, root);
        self.names.push(r);
        Some(r)
    }
    fn slot_type(&self, _slot: SlotId) -> PortType {
        PortType::Any
    }
}

/// Runs pass 1 on `src`: the resolved names and the flow facts.
pub(crate) fn pass1(
    src: &ScriptSrc,
    resolve: &mut dyn FnMut(&str, bool) -> Resolved,
) -> (Vec<Resolved>, Facts) {
    let mut env = Pass1 {
        resolve,
        names: Vec::new(),
    };
    let l = lower(&src.ast, src.src.clone(), &mut env);
    let facts = Facts {
        reads: l
            .reads
            .iter()
            .map(|(s, sp)| (*s, src.at(sp.0 as usize)))
            .collect(),
        writes: l
            .writes
            .iter()
            .map(|w| (w.slot, w.ty, src.at(w.span.0 as usize), w.lit.clone()))
            .collect(),
        existing: l
            .writes
            .iter()
            .filter(|w| w.op != AssignOp::Create)
            .map(|w| (w.slot, src.at(w.span.0 as usize), w.op.text()))
            .collect(),
    };
    (env.names, facts)
}

struct Replay<'a> {
    names: &'a [Resolved],
    next: usize,
    types: &'a dyn Fn(SlotId) -> PortType,
}

impl Env for Replay<'_> {
    fn resolve(&mut self, _name: &str, _root: bool, _create: bool) -> Option<Resolved> {
        let r = self.names.get(self.next).copied();
        self.next += 1;
        r
    }
    fn slot_type(&self, slot: SlotId) -> PortType {
        (self.types)(slot)
    }
}

/// The types `p` stores, write by write (in pass 1's order), when keys have the types `types`:
/// used to infer the type of keys that only scripts write (`k := n * 2`).
pub(crate) fn stored_types(p: &Pending, types: &dyn Fn(SlotId) -> PortType) -> Vec<PortType> {
    let mut env = Replay {
        names: &p.names,
        next: 0,
        types,
    };
    lower(&p.src.ast, p.src.src.clone(), &mut env)
        .writes
        .iter()
        .map(|w| w.ty)
        .collect()
}

/// Pass 2: types and compiles `p` against the final key types; reports errors to `diags`.
pub(crate) fn pass2(p: &Pending, bb: &Blackboard, diags: &mut Diags) -> Option<Program> {
    let types = |s: SlotId| bb.slot_type(s);
    let mut env = Replay {
        names: &p.names,
        next: 0,
        types: &types,
    };
    let l = lower(&p.src.ast, p.src.src.clone(), &mut env);
    let mut ok = l.errors.is_empty();
    for e in &l.errors {
        diags.err(
            &p.src.at(e.offset),
            format!("{}: {}", p.what, e.message),
            None,
        );
    }
    if ok && p.cond && !l.ty.truthy() {
        ok = false;
        diags.err(
            &p.src.loc,
            format!(
                "{}: a condition is a bool (or a number), but this script's value is {}",
                p.what,
                l.ty.a()
            ),
            Some("compare it: `x == 'text'`".into()),
        );
    }
    ok.then_some(l.program)
}
