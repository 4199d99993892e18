//! From a parsed script to a [`Program`]: names resolved to enum values or blackboard slots,
//! every operator type-checked, and the script's reads and writes listed for the loader's
//! blackboard-flow checks.

use std::rc::Rc;

use super::ast::{AssignOp, Expr, Lit, Script, Span};
use super::eval::{Op, Program};
use super::parse::ScriptError;
use super::types::{self, Ty};
use crate::blackboard::SlotId;
use crate::value::{PortType, Value};

/// What a name in a script stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Resolved {
    /// A registered enum value (enums are looked up first, as BehaviorTree.CPP).
    Enum(i64),
    /// A blackboard slot.
    Slot(SlotId),
}

/// The names a script can see.
pub(crate) trait Env {
    /// Resolves `name` (`root` for `@name`); `create` is true for the target of `:=`.
    fn resolve(&mut self, name: &str, root: bool, create: bool) -> Option<Resolved>;
    /// The declared type of a slot (`Any` when not known yet).
    fn slot_type(&self, slot: SlotId) -> PortType;
}

/// One write of a script.
#[derive(Clone, Debug)]
pub(crate) struct Write {
    pub(crate) slot: SlotId,
    pub(crate) span: Span,
    pub(crate) op: AssignOp,
    /// The type stored (`Any` if unknown).
    pub(crate) ty: PortType,
    /// The literal stored, when the value is one.
    pub(crate) lit: Option<Value>,
}

/// A lowered script: the program (if it type-checks), its facts, and its errors.
#[derive(Debug)]
pub(crate) struct Lowered {
    pub(crate) program: Program,
    pub(crate) reads: Vec<(SlotId, Span)>,
    pub(crate) writes: Vec<Write>,
    /// Type of the script's value (its last statement).
    pub(crate) ty: Ty,
    pub(crate) errors: Vec<ScriptError>,
}

struct Lower<'e> {
    env: &'e mut dyn Env,
    ops: Vec<Op>,
    scalar: Vec<bool>,
    reads: Vec<(SlotId, Span)>,
    writes: Vec<Write>,
    errors: Vec<ScriptError>,
}

impl Lower<'_> {
    fn push(&mut self, op: Op) -> u32 {
        self.ops.push(op);
        self.scalar.push(false);
        (self.ops.len() - 1) as u32
    }

    fn error(&mut self, span: Span, message: String) -> Ty {
        self.errors.push(ScriptError {
            offset: span.0 as usize,
            message,
        });
        Ty::Any
    }

    /// Lowers `e` and records whether its value is statically a bool or a number (such
    /// operations run on the evaluator's scalar path).
    fn expr(&mut self, e: &Expr) -> (u32, Ty) {
        let (i, t) = self.expr_op(e);
        if let Some(s) = self.scalar.get_mut(i as usize) {
            *s = matches!(t, Ty::Bool | Ty::Int | Ty::Float) && self.errors.is_empty();
        }
        (i, t)
    }

    fn expr_op(&mut self, e: &Expr) -> (u32, Ty) {
        match e {
            Expr::Lit(l, _) => {
                let (v, t) = match l {
                    Lit::Bool(b) => (Value::Bool(*b), Ty::Bool),
                    Lit::Int(i) => (Value::Int(*i), Ty::Int),
                    Lit::Float(x) => (Value::Float(*x), Ty::Float),
                    Lit::Str(s) => (Value::Str(s.clone()), Ty::Str),
                };
                (self.push(Op::Const(v)), t)
            }
            Expr::Name { name, root, span } => match self.env.resolve(name, *root, false) {
                Some(Resolved::Enum(v)) => (self.push(Op::Const(Value::Int(v))), Ty::Int),
                Some(Resolved::Slot(s)) => {
                    self.reads.push((s, *span));
                    let t = Ty::of_port(self.env.slot_type(s));
                    (self.push(Op::Load(s)), t)
                }
                None => {
                    let t = self.error(*span, format!("unknown name `{name}`"));
                    (self.push(Op::Const(Value::Bool(false))), t)
                }
            },
            Expr::Unary(op, x, span) => {
                let (i, t) = self.expr(x);
                let t = types::unary(*op, t).unwrap_or_else(|m| self.error(*span, m));
                (self.push(Op::Unary(*op, i)), t)
            }
            Expr::Binary(op, l, r, span) => {
                let (a, lt) = self.expr(l);
                let (b, rt) = self.expr(r);
                let t = types::binary(*op, lt, rt).unwrap_or_else(|m| self.error(*span, m));
                (self.push(Op::Bin(*op, a, b)), t)
            }
            Expr::Cmp(first, rest) => {
                if let ([(op, span, Expr::Lit(lit, _))], Expr::Name { .. }) =
                    (rest.as_slice(), &**first)
                {
                    let (a, lt) = self.expr(first);
                    if let Op::Load(s) = self.ops[a as usize] {
                        let (v, rt) = match lit {
                            Lit::Bool(b) => (Value::Bool(*b), Ty::Bool),
                            Lit::Int(i) => (Value::Int(*i), Ty::Int),
                            Lit::Float(x) => (Value::Float(*x), Ty::Float),
                            Lit::Str(s) => (Value::Str(s.clone()), Ty::Str),
                        };
                        if let Err(m) = types::compare(*op, lt, rt) {
                            self.error(*span, m);
                        }
                        return (self.push(Op::CmpSlotConst(*op, s, v)), Ty::Bool);
                    }
                    // An enum name: fall through to the general form.
                    let (b, rt) = self.expr(&rest[0].2);
                    if let Err(m) = types::compare(*op, lt, rt) {
                        self.error(*span, m);
                    }
                    return (self.push(Op::Cmp(*op, a, b)), Ty::Bool);
                }
                let (mut prev, mut pt) = self.expr(first);
                let first_i = prev;
                let mut chain = Vec::with_capacity(rest.len());
                for (op, span, e) in rest {
                    let (i, t) = self.expr(e);
                    if let Err(m) = types::compare(*op, pt, t) {
                        self.error(*span, m);
                    }
                    chain.push((*op, i));
                    (prev, pt) = (i, t);
                }
                let _ = prev;
                let op = if chain.len() == 1 {
                    Op::Cmp(chain[0].0, first_i, chain[0].1)
                } else {
                    Op::Chain(first_i, chain.into_boxed_slice())
                };
                (self.push(op), Ty::Bool)
            }
            Expr::Ternary(c, t, e, span) => {
                let (ci, ct) = self.expr(c);
                if !ct.truthy() {
                    self.error(
                        *span,
                        format!(
                            "the condition of `?:` is {}; it must be a bool or a number",
                            ct.a()
                        ),
                    );
                }
                let (ti, tt) = self.expr(t);
                let (ei, et) = self.expr(e);
                let ty = types::ternary(tt, et).unwrap_or_else(|m| self.error(*span, m));
                (self.push(Op::Select(ci, ti, ei)), ty)
            }
            Expr::Assign(op, target, value, span) => {
                let (vi, vt) = self.expr(value);
                let Expr::Name {
                    name,
                    root,
                    span: tspan,
                } = &**target
                else {
                    let t = self.error(
                        target.span(),
                        format!("the left of `{}` must be a blackboard key", op.text()),
                    );
                    return (vi, t);
                };
                let create = *op == AssignOp::Create;
                match self.env.resolve(name, *root, create) {
                    Some(Resolved::Slot(s)) => {
                        if !matches!(op, AssignOp::Create | AssignOp::Existing) {
                            self.reads.push((s, *tspan));
                        }
                        let kt = Ty::of_port(self.env.slot_type(s));
                        let stored = types::assign(*op, kt, vt, name)
                            .unwrap_or_else(|m| self.error(*span, m));
                        let lit = match (&**value, op) {
                            (Expr::Lit(Lit::Str(x), _), AssignOp::Create | AssignOp::Existing) => {
                                Some(Value::Str(x.clone()))
                            }
                            _ => None,
                        };
                        self.writes.push(Write {
                            slot: s,
                            span: *tspan,
                            op: *op,
                            ty: stored.port(),
                            lit,
                        });
                        (self.push(Op::Assign(*op, s, vi)), stored)
                    }
                    Some(Resolved::Enum(_)) => {
                        let t = self.error(
                            *tspan,
                            format!("`{name}` is an enum value, not a blackboard key"),
                        );
                        (vi, t)
                    }
                    None => {
                        let t = self.error(*tspan, format!("unknown blackboard key `{name}`"));
                        (vi, t)
                    }
                }
            }
        }
    }
}

/// Lowers `script` (whose source is `src`) against `env`.
pub(crate) fn lower(script: &Script, src: Rc<str>, env: &mut dyn Env) -> Lowered {
    let mut l = Lower {
        env,
        ops: Vec::new(),
        scalar: Vec::new(),
        reads: Vec::new(),
        writes: Vec::new(),
        errors: Vec::new(),
    };
    let mut stmts = Vec::with_capacity(script.stmts.len());
    let mut ty = Ty::Any;
    for s in &script.stmts {
        let (i, t) = l.expr(s);
        stmts.push(i);
        ty = t;
    }
    Lowered {
        program: Program {
            ops: l.ops.into_boxed_slice(),
            scalar: l.scalar.into_boxed_slice(),
            stmts: stmts.into_boxed_slice(),
            src,
        },
        reads: l.reads,
        writes: l.writes,
        ty,
        errors: l.errors,
    }
}
