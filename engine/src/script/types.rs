//! Static types of script expressions and the typing rules of each operator.
//!
//! BehaviorTree.CPP types scripts at run time (every number is a double, booleans are 1 and 0);
//! this engine knows every blackboard key's type at load, so it rejects at load what
//! BehaviorTree.CPP would throw on when the script runs, and a few mixes it would convert
//! silently (a string compared with a number, a bool used as a number): see
//! `docs/tree-authoring.md`, "Scripts and pre/post conditions".

use super::ast::{AssignOp, BinOp, CmpOp, UnOp};
use crate::value::PortType;

/// The static type of an expression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Ty {
    Bool,
    Int,
    Float,
    Str,
    Vec3,
    Pose,
    List,
    /// Unknown at load (a key whose type no node declares): checked when the script runs.
    Any,
}

impl Ty {
    pub(crate) fn of_port(t: PortType) -> Ty {
        match t {
            PortType::Bool => Ty::Bool,
            PortType::Int => Ty::Int,
            PortType::Float => Ty::Float,
            PortType::String | PortType::Enum(_) => Ty::Str,
            PortType::Vec3 => Ty::Vec3,
            PortType::Pose => Ty::Pose,
            PortType::List => Ty::List,
            PortType::Any => Ty::Any,
        }
    }

    pub(crate) fn port(self) -> PortType {
        match self {
            Ty::Bool => PortType::Bool,
            Ty::Int => PortType::Int,
            Ty::Float => PortType::Float,
            Ty::Str => PortType::String,
            Ty::Vec3 => PortType::Vec3,
            Ty::Pose => PortType::Pose,
            Ty::List => PortType::List,
            Ty::Any => PortType::Any,
        }
    }

    pub(crate) fn name(self) -> &'static str {
        match self {
            Ty::Bool => "bool",
            Ty::Int => "int",
            Ty::Float => "float",
            Ty::Str => "string",
            Ty::Vec3 => "vec3",
            Ty::Pose => "pose",
            Ty::List => "list",
            Ty::Any => "value of unknown type",
        }
    }

    /// The name with its article (`an int`).
    pub(crate) fn a(self) -> &'static str {
        match self {
            Ty::Bool => "a bool",
            Ty::Int => "an int",
            Ty::Float => "a float",
            Ty::Str => "a string",
            Ty::Vec3 => "a vec3",
            Ty::Pose => "a pose",
            Ty::List => "a list",
            Ty::Any => "a value of unknown type",
        }
    }

    fn num(self) -> bool {
        matches!(self, Ty::Int | Ty::Float | Ty::Any)
    }

    /// Usable as a condition: bools and numbers (non-zero is true), as BehaviorTree.CPP's
    /// `cast<bool>()`.
    pub(crate) fn truthy(self) -> bool {
        matches!(self, Ty::Bool | Ty::Int | Ty::Float | Ty::Any)
    }
}

pub(crate) fn unary(op: UnOp, t: Ty) -> Result<Ty, String> {
    match (op, t) {
        (_, Ty::Any) => Ok(if op == UnOp::Not { Ty::Bool } else { Ty::Any }),
        (UnOp::Neg, Ty::Int | Ty::Float) => Ok(t),
        (UnOp::Compl, Ty::Int) => Ok(Ty::Int),
        (UnOp::Not, t) if t.truthy() => Ok(Ty::Bool),
        (UnOp::Neg, _) => Err(format!("`-` negates a number, not {}", t.a())),
        (UnOp::Compl, _) => Err(format!("`~` complements an int, not {}", t.a())),
        (UnOp::Not, _) => Err(format!("`!` negates a bool or a number, not {}", t.a())),
    }
}

pub(crate) fn binary(op: BinOp, l: Ty, r: Ty) -> Result<Ty, String> {
    use Ty::*;
    let bad = || {
        Err(format!(
            "`{}` cannot combine {} and {}",
            op.text(),
            l.a(),
            r.a()
        ))
    };
    match op {
        BinOp::Add | BinOp::Sub | BinOp::Mul => match (l, r) {
            (Int, Int) => Ok(Int),
            (Str, Str) | (Str, Any) | (Any, Str) if op == BinOp::Add => Ok(Str),
            (a, b) if a.num() && b.num() => Ok(if a == Any || b == Any { Any } else { Float }),
            _ => bad(),
        },
        BinOp::Div => match (l, r) {
            (a, b) if a.num() && b.num() => Ok(Float),
            _ => bad(),
        },
        BinOp::Concat => match (l, r) {
            (Str, Str | Int | Float | Any) | (Int | Float | Any, Str) => Ok(Str),
            (Any, Any | Int | Float) | (Int | Float, Any) => Ok(Str),
            _ => bad(),
        },
        BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor => match (l, r) {
            (Int | Any, Int | Any) => Ok(Int),
            _ => Err(format!(
                "`{}` needs two ints, found {} and {}",
                op.text(),
                l.a(),
                r.a()
            )),
        },
        BinOp::And | BinOp::Or => {
            if l.truthy() && r.truthy() {
                Ok(Bool)
            } else {
                Err(format!(
                    "`{}` needs bools (or numbers), found {} and {}",
                    op.text(),
                    l.a(),
                    r.a()
                ))
            }
        }
    }
}

pub(crate) fn compare(op: CmpOp, l: Ty, r: Ty) -> Result<(), String> {
    use Ty::*;
    let ordering = !matches!(op, CmpOp::Eq | CmpOp::Ne);
    let ok = match (l, r) {
        (Any, _) | (_, Any) => true,
        (a, b) if a.num() && b.num() => true,
        (Str, Str) => true,
        (Bool, Bool) | (Vec3, Vec3) | (Pose, Pose) | (List, List) => !ordering,
        _ => false,
    };
    if ok {
        Ok(())
    } else if l == r {
        Err(format!("`{}` does not order {}s", op.text(), l.name()))
    } else {
        Err(format!(
            "`{}` cannot compare {} with {}",
            op.text(),
            l.a(),
            r.a()
        ))
    }
}

pub(crate) fn ternary(t: Ty, e: Ty) -> Result<Ty, String> {
    match (t, e) {
        (a, b) if a == b => Ok(a),
        (Ty::Any, _) | (_, Ty::Any) => Ok(Ty::Any),
        (Ty::Int | Ty::Float, Ty::Int | Ty::Float) => Ok(Ty::Float),
        _ => Err(format!(
            "the branches of `?:` are {} and {}; they must have one type",
            t.a(),
            e.a()
        )),
    }
}

/// The value stored by `key op= value` into a key of type `key`; `Err` explains a refusal.
pub(crate) fn assign(op: AssignOp, key: Ty, v: Ty, name: &str) -> Result<Ty, String> {
    let stored = match op {
        AssignOp::Create | AssignOp::Existing => v,
        AssignOp::Add => binary(BinOp::Add, key, v)?,
        AssignOp::Sub => binary(BinOp::Sub, key, v)?,
        AssignOp::Mul => binary(BinOp::Mul, key, v)?,
        AssignOp::Div => binary(BinOp::Div, key, v)?,
    };
    if key == Ty::Any || stored == Ty::Any || key.port().accepts(&stored.port()) {
        Ok(if key == Ty::Any { stored } else { key })
    } else {
        Err(format!(
            "`{name}` holds {}; `{}` would store {} in it",
            key.a(),
            op.text(),
            stored.a()
        ))
    }
}
