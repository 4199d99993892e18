//! The evaluator's scalar path: operations whose value is statically a bool or a number are
//! evaluated on a 16-byte [`Num`] instead of a whole [`Value`], with the general path's rules
//! (`eval.rs`): ints are checked, reals compare within the float epsilon, bools only `==`/`!=`.

use super::ast::{BinOp, CmpOp, UnOp};
use super::eval::{EvalError, Op, Program, W, cmp_holds};
use crate::blackboard::Blackboard;
use crate::value::Value;

/// A bool or number, evaluated without moving whole [`Value`]s around.
#[derive(Clone, Copy, Debug)]
pub(super) enum Num {
    B(bool),
    I(i64),
    F(f64),
}

impl Num {
    #[inline]
    pub(super) fn of(v: &Value) -> Result<Num, EvalError> {
        match v {
            Value::Bool(b) => Ok(Num::B(*b)),
            Value::Int(i) => Ok(Num::I(*i)),
            Value::Float(x) => Ok(Num::F(*x)),
            _ => Err(EvalError::Types("expected a bool or a number")),
        }
    }

    #[inline]
    pub(super) fn value(self) -> Value {
        match self {
            Num::B(b) => Value::Bool(b),
            Num::I(i) => Value::Int(i),
            Num::F(x) => Value::Float(x),
        }
    }

    #[inline]
    pub(super) fn truthy(self) -> bool {
        match self {
            Num::B(b) => b,
            Num::I(i) => i != 0,
            Num::F(x) => x != 0.0,
        }
    }

    #[inline]
    fn f(self) -> Result<f64, EvalError> {
        match self {
            Num::I(i) => Ok(i as f64),
            Num::F(x) => Ok(x),
            Num::B(_) => Err(EvalError::Types("arithmetic needs numbers")),
        }
    }

    #[inline]
    fn i(self) -> Result<i64, EvalError> {
        match self {
            Num::I(i) => Ok(i),
            _ => Err(EvalError::Types("bitwise operators need ints")),
        }
    }
}

/// [`cmp_holds`] on scalars (same rules: ints exactly, reals within epsilon, bools `==`/`!=`).
#[inline]
fn num_cmp(op: CmpOp, l: Num, r: Num) -> Result<bool, EvalError> {
    match (l, r) {
        (Num::I(a), Num::I(b)) => cmp_holds(op, &Value::Int(a), &Value::Int(b)),
        (Num::B(a), Num::B(b)) => match op {
            CmpOp::Eq => Ok(a == b),
            CmpOp::Ne => Ok(a != b),
            _ => Err(EvalError::Types("only numbers and strings are ordered")),
        },
        (Num::B(_), _) | (_, Num::B(_)) => {
            Err(EvalError::Types("cannot compare values of different types"))
        }
        (a, b) => cmp_holds(op, &Value::Float(a.f()?), &Value::Float(b.f()?)),
    }
}

/// [`binary`] on scalars.
#[inline]
fn num_bin(op: BinOp, l: Num, r: Num) -> Result<Num, EvalError> {
    match op {
        BinOp::Add | BinOp::Sub | BinOp::Mul => match (l, r) {
            (Num::I(a), Num::I(b)) => {
                let v = match op {
                    BinOp::Add => a.checked_add(b),
                    BinOp::Sub => a.checked_sub(b),
                    _ => a.checked_mul(b),
                };
                v.map(Num::I).ok_or(EvalError::Overflow)
            }
            _ => {
                let (a, b) = (l.f()?, r.f()?);
                let x = match op {
                    BinOp::Add => a + b,
                    BinOp::Sub => a - b,
                    _ => a * b,
                };
                if x.is_finite() {
                    Ok(Num::F(x))
                } else {
                    Err(EvalError::Overflow)
                }
            }
        },
        BinOp::Div => {
            let (a, b) = (l.f()?, r.f()?);
            if b == 0.0 {
                return Err(EvalError::DivZero);
            }
            let x = a / b;
            if x.is_finite() {
                Ok(Num::F(x))
            } else {
                Err(EvalError::Overflow)
            }
        }
        BinOp::BitAnd => Ok(Num::I(l.i()? & r.i()?)),
        BinOp::BitOr => Ok(Num::I(l.i()? | r.i()?)),
        BinOp::BitXor => Ok(Num::I(l.i()? ^ r.i()?)),
        BinOp::And => Ok(Num::B(l.truthy() && r.truthy())),
        BinOp::Or => Ok(Num::B(l.truthy() || r.truthy())),
        BinOp::Concat => Err(EvalError::Types("`..` joins strings (and numbers)")),
    }
}

impl Program {
    /// Operand `i` as a scalar: by the scalar path if it is statically one, else by value.
    #[inline]
    pub(super) fn num(&self, i: u32, bb: &mut Blackboard, w: &mut W<'_>) -> Result<Num, EvalError> {
        if self.scalar[i as usize] {
            self.scalar_op(i, bb, w)
        } else {
            Num::of(&self.op(i, bb, w)?)
        }
    }

    /// Evaluates an operation whose value is statically a bool or a number.
    pub(super) fn scalar_op(
        &self,
        i: u32,
        bb: &mut Blackboard,
        w: &mut W<'_>,
    ) -> Result<Num, EvalError> {
        match &self.ops[i as usize] {
            Op::Const(v) => Num::of(v),
            Op::Load(s) => Num::of(bb.get(*s).ok_or(EvalError::Unset(*s))?),
            Op::Unary(op, e) => {
                let v = self.num(*e, bb, w)?;
                match (op, v) {
                    (UnOp::Neg, Num::I(i)) => {
                        i.checked_neg().map(Num::I).ok_or(EvalError::Overflow)
                    }
                    (UnOp::Neg, Num::F(x)) => Ok(Num::F(-x)),
                    (UnOp::Neg, Num::B(_)) => Err(EvalError::Types("`-` negates a number")),
                    (UnOp::Compl, v) => Ok(Num::I(!v.i()?)),
                    (UnOp::Not, v) => Ok(Num::B(!v.truthy())),
                }
            }
            Op::Bin(op, l, r) => {
                let l = self.num(*l, bb, w)?;
                let r = self.num(*r, bb, w)?;
                num_bin(*op, l, r)
            }
            Op::Cmp(op, l, r) if self.scalar[*l as usize] && self.scalar[*r as usize] => {
                let l = self.scalar_op(*l, bb, w)?;
                let r = self.scalar_op(*r, bb, w)?;
                num_cmp(*op, l, r).map(Num::B)
            }
            Op::CmpSlotConst(op, s, c) => {
                let v = bb.get(*s).ok_or(EvalError::Unset(*s))?;
                cmp_holds(*op, v, c).map(Num::B)
            }
            Op::Select(c, t, e) => {
                if self.num(*c, bb, w)?.truthy() {
                    self.num(*t, bb, w)
                } else {
                    self.num(*e, bb, w)
                }
            }
            _ => Num::of(&self.value_op(i, bb, w)?),
        }
    }
}
