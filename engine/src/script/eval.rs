//! Compiled scripts: a flat array of operations over resolved blackboard slots, evaluated
//! without allocation (except to build a concatenated string). Operations whose value is
//! statically a bool or a number run on a scalar path (a 16-byte `Num` instead of a whole
//! `Value`); the others, and operands of unknown type, on the general one, with the same rules.
//!
//! Semantics follow BehaviorTree.CPP's `operators.hpp`: both sides of `&&` / `||` are
//! evaluated (no short circuit), comparisons chain, `==` between reals allows the float
//! epsilon, `/` is a real division. Ints stay ints through `+ - *` (checked: an overflow is
//! an error, not a wrap).

use std::rc::Rc;

use super::ast::{AssignOp, BinOp, CmpOp, UnOp};
use super::scalar::Num;
use crate::blackboard::{Blackboard, SlotId};
use crate::value::{PortType, Value};

/// One operation; operands are indices of earlier operations.
#[derive(Clone, Debug)]
pub(crate) enum Op {
    Const(Value),
    Load(SlotId),
    Unary(UnOp, u32),
    Bin(BinOp, u32, u32),
    Cmp(CmpOp, u32, u32),
    /// `key op literal`: the common condition, without copying the key's value.
    CmpSlotConst(CmpOp, SlotId, Value),
    Chain(u32, Box<[(CmpOp, u32)]>),
    Select(u32, u32, u32),
    Assign(AssignOp, SlotId, u32),
}

/// Why a script failed while it ran.
#[derive(Clone, Debug, PartialEq)]
pub enum EvalError {
    /// A key was read before anything wrote it.
    Unset(SlotId),
    /// Operand types that the load-time check could not rule out (keys of unknown type).
    Types(&'static str),
    /// `/` or `/=` by zero.
    DivZero,
    /// An int operation overflowed.
    Overflow,
    /// The store into a key was refused (its type).
    Store(String),
}

impl EvalError {
    /// The message, naming keys through `bb`.
    pub fn message(&self, bb: &Blackboard) -> String {
        match self {
            EvalError::Unset(s) => format!(
                "blackboard key `{}` is read before it is written",
                bb.name(*s)
            ),
            EvalError::Types(m) => (*m).to_string(),
            EvalError::DivZero => "division by zero".into(),
            EvalError::Overflow => "int overflow".into(),
            EvalError::Store(m) => m.clone(),
        }
    }
}

/// A compiled script: its operations and the roots of its statements.
#[derive(Clone, Debug)]
pub struct Program {
    pub(crate) ops: Box<[Op]>,
    /// Per operation: its value is statically a bool, int or float (the scalar path applies).
    pub(crate) scalar: Box<[bool]>,
    pub(crate) stmts: Box<[u32]>,
    /// The source, for messages.
    pub(crate) src: Rc<str>,
}

type R = Result<Value, EvalError>;

/// BehaviorTree.CPP's `IsSame` for doubles: equal within the float epsilon.
const EQ_EPS: f64 = f32::EPSILON as f64;

pub(crate) fn truthy(v: &Value) -> Result<bool, EvalError> {
    match v {
        Value::Bool(b) => Ok(*b),
        Value::Int(i) => Ok(*i != 0),
        Value::Float(x) => Ok(*x != 0.0),
        _ => Err(EvalError::Types("a condition is a bool or a number")),
    }
}

pub(super) fn cmp_holds(op: CmpOp, l: &Value, r: &Value) -> Result<bool, EvalError> {
    use std::cmp::Ordering;
    let ord = |o: Ordering| match op {
        CmpOp::Eq => o == Ordering::Equal,
        CmpOp::Ne => o != Ordering::Equal,
        CmpOp::Lt => o == Ordering::Less,
        CmpOp::Le => o != Ordering::Greater,
        CmpOp::Gt => o == Ordering::Greater,
        CmpOp::Ge => o != Ordering::Less,
    };
    match (l, r) {
        (Value::Int(a), Value::Int(b)) => Ok(ord(a.cmp(b))),
        (Value::Str(a), Value::Str(b)) => Ok(ord(a.as_ref().cmp(b.as_ref()))),
        _ => match (l.as_f64(), r.as_f64()) {
            (Some(a), Some(b)) => Ok(match op {
                CmpOp::Eq => (a - b).abs() <= EQ_EPS,
                CmpOp::Ne => (a - b).abs() > EQ_EPS,
                CmpOp::Lt => a < b,
                CmpOp::Le => a <= b,
                CmpOp::Gt => a > b,
                CmpOp::Ge => a >= b,
            }),
            _ if std::mem::discriminant(l) == std::mem::discriminant(r) => match op {
                CmpOp::Eq => Ok(l == r),
                CmpOp::Ne => Ok(l != r),
                _ => Err(EvalError::Types("only numbers and strings are ordered")),
            },
            _ => Err(EvalError::Types("cannot compare values of different types")),
        },
    }
}

fn num(v: &Value) -> Result<f64, EvalError> {
    v.as_f64()
        .ok_or(EvalError::Types("arithmetic needs numbers"))
}

fn int(v: &Value) -> Result<i64, EvalError> {
    match v {
        Value::Int(i) => Ok(*i),
        _ => Err(EvalError::Types("bitwise operators need ints")),
    }
}

fn float(x: f64) -> R {
    if x.is_finite() {
        Ok(Value::Float(x))
    } else {
        Err(EvalError::Overflow)
    }
}

fn concat_piece(v: &Value, out: &mut String) -> Result<(), EvalError> {
    use std::fmt::Write;
    match v {
        Value::Str(s) => out.push_str(s),
        Value::Int(i) => {
            let _ = write!(out, "{i}");
        }
        Value::Float(x) => {
            let _ = write!(out, "{x}");
        }
        _ => return Err(EvalError::Types("`..` joins strings and numbers")),
    }
    Ok(())
}

pub(crate) fn binary(op: BinOp, l: &Value, r: &Value) -> R {
    use Value::{Int, Str};
    match op {
        BinOp::Add | BinOp::Sub | BinOp::Mul => match (l, r) {
            (Int(a), Int(b)) => {
                let v = match op {
                    BinOp::Add => a.checked_add(*b),
                    BinOp::Sub => a.checked_sub(*b),
                    _ => a.checked_mul(*b),
                };
                v.map(Int).ok_or(EvalError::Overflow)
            }
            (Str(a), Str(b)) if op == BinOp::Add => {
                let mut s = String::with_capacity(a.len() + b.len());
                s.push_str(a);
                s.push_str(b);
                Ok(Str(Rc::from(s)))
            }
            _ => {
                let (a, b) = (num(l)?, num(r)?);
                float(match op {
                    BinOp::Add => a + b,
                    BinOp::Sub => a - b,
                    _ => a * b,
                })
            }
        },
        BinOp::Div => {
            let (a, b) = (num(l)?, num(r)?);
            if b == 0.0 {
                return Err(EvalError::DivZero);
            }
            float(a / b)
        }
        BinOp::Concat => {
            if !matches!(l, Str(_)) && !matches!(r, Str(_)) {
                return Err(EvalError::Types("`..` joins strings (and numbers)"));
            }
            let mut s = String::new();
            concat_piece(l, &mut s)?;
            concat_piece(r, &mut s)?;
            Ok(Str(Rc::from(s)))
        }
        BinOp::BitAnd => Ok(Int(int(l)? & int(r)?)),
        BinOp::BitOr => Ok(Int(int(l)? | int(r)?)),
        BinOp::BitXor => Ok(Int(int(l)? ^ int(r)?)),
        BinOp::And => Ok(Value::Bool(truthy(l)? && truthy(r)?)),
        BinOp::Or => Ok(Value::Bool(truthy(l)? || truthy(r)?)),
    }
}

pub(super) type W<'w> = dyn FnMut(SlotId, &Value, &Blackboard) + 'w;

impl Program {
    /// The script's source text.
    pub fn source(&self) -> &str {
        &self.src
    }

    /// Runs the script on `bb`; `on_write` sees every value stored (for traces). Returns the
    /// value of the last statement.
    #[inline]
    pub(crate) fn run_with(
        &self,
        bb: &mut Blackboard,
        on_write: &mut dyn FnMut(SlotId, &Value, &Blackboard),
    ) -> R {
        let mut last = Value::Bool(false);
        for &s in self.stmts.iter() {
            last = self.op(s, bb, on_write)?;
        }
        Ok(last)
    }

    /// Runs the script and reads its value as a condition (bools, and numbers as non-zero).
    #[inline]
    pub(crate) fn test_with(
        &self,
        bb: &mut Blackboard,
        on_write: &mut dyn FnMut(SlotId, &Value, &Blackboard),
    ) -> Result<bool, EvalError> {
        if let [root] = *self.stmts
            && let Op::CmpSlotConst(op, slot, c) = &self.ops[root as usize]
        {
            let v = bb.get(*slot).ok_or(EvalError::Unset(*slot))?;
            return cmp_holds(*op, v, c);
        }
        let (last, init) = self
            .stmts
            .split_last()
            .ok_or(EvalError::Types("empty script"))?;
        for &s in init {
            self.op(s, bb, on_write)?;
        }
        Ok(self.num(*last, bb, on_write)?.truthy())
    }

    /// Runs the script on `bb` (writes are not traced) and returns its value.
    pub fn eval(&self, bb: &mut Blackboard) -> Result<Value, EvalError> {
        self.run_with(bb, &mut |_, _, _| {})
    }

    /// Runs the script on `bb` and reads its value as a condition.
    pub fn eval_bool(&self, bb: &mut Blackboard) -> Result<bool, EvalError> {
        self.test_with(bb, &mut |_, _, _| {})
    }

    /// Evaluates operation `i` (by the scalar path when its value is statically a scalar).
    #[inline]
    pub(super) fn op(&self, i: u32, bb: &mut Blackboard, w: &mut W<'_>) -> R {
        if self.scalar[i as usize] && !matches!(self.ops[i as usize], Op::Assign(..)) {
            self.scalar_op(i, bb, w).map(Num::value)
        } else {
            self.value_op(i, bb, w)
        }
    }

    /// Evaluates operation `i` on whole values.
    pub(super) fn value_op(&self, i: u32, bb: &mut Blackboard, w: &mut W<'_>) -> R {
        match &self.ops[i as usize] {
            Op::Const(v) => Ok(v.clone()),
            Op::Load(s) => bb.get(*s).cloned().ok_or(EvalError::Unset(*s)),
            Op::Unary(op, e) => {
                let v = self.op(*e, bb, w)?;
                match (op, &v) {
                    (UnOp::Neg, Value::Int(i)) => {
                        i.checked_neg().map(Value::Int).ok_or(EvalError::Overflow)
                    }
                    (UnOp::Neg, Value::Float(x)) => Ok(Value::Float(-x)),
                    (UnOp::Neg, _) => Err(EvalError::Types("`-` negates a number")),
                    (UnOp::Compl, v) => Ok(Value::Int(!int(v)?)),
                    (UnOp::Not, v) => Ok(Value::Bool(!truthy(v)?)),
                }
            }
            Op::Bin(op, l, r) => {
                let l = self.op(*l, bb, w)?;
                let r = self.op(*r, bb, w)?;
                binary(*op, &l, &r)
            }
            Op::Cmp(op, l, r) => {
                let l = self.op(*l, bb, w)?;
                let r = self.op(*r, bb, w)?;
                cmp_holds(*op, &l, &r).map(Value::Bool)
            }
            Op::CmpSlotConst(op, s, c) => {
                let v = bb.get(*s).ok_or(EvalError::Unset(*s))?;
                cmp_holds(*op, v, c).map(Value::Bool)
            }
            Op::Chain(first, rest) => {
                let mut l = self.op(*first, bb, w)?;
                for (op, e) in rest.iter() {
                    let r = self.op(*e, bb, w)?;
                    if !cmp_holds(*op, &l, &r)? {
                        return Ok(Value::Bool(false));
                    }
                    l = r;
                }
                Ok(Value::Bool(true))
            }
            Op::Select(c, t, e) => {
                let c = self.op(*c, bb, w)?;
                if truthy(&c)? {
                    self.op(*t, bb, w)
                } else {
                    self.op(*e, bb, w)
                }
            }
            Op::Assign(op, s, e) => {
                let v = self.op(*e, bb, w)?;
                let v = match op {
                    AssignOp::Create | AssignOp::Existing => v,
                    _ => {
                        let cur = bb.get(*s).ok_or(EvalError::Unset(*s))?;
                        let bop = match op {
                            AssignOp::Add => BinOp::Add,
                            AssignOp::Sub => BinOp::Sub,
                            AssignOp::Mul => BinOp::Mul,
                            _ => BinOp::Div,
                        };
                        binary(bop, cur, &v)?
                    }
                };
                // A float key stores an int as a float.
                let v = match (bb.slot_type(*s), v) {
                    (PortType::Float, Value::Int(i)) => Value::Float(i as f64),
                    (_, v) => v,
                };
                w(*s, &v, bb);
                bb.store(*s, v.clone()).map_err(EvalError::Store)?;
                Ok(v)
            }
        }
    }
}
