//! The syntax tree of a script, as parsed: every node keeps the byte span of its source text
//! so that load-time errors can point at the offending character.

use std::fmt;
use std::rc::Rc;

/// Byte range `start..end` in the script's source.
pub type Span = (u32, u32);

/// A literal value.
#[derive(Clone, Debug, PartialEq)]
pub enum Lit {
    /// `true` / `false`.
    Bool(bool),
    /// A decimal or `0x` hexadecimal integer.
    Int(i64),
    /// A real (`3.14`, `3e2`).
    Float(f64),
    /// A single-quoted string (no escapes, as BehaviorTree.CPP).
    Str(Rc<str>),
}

/// Prefix operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    /// `-x`.
    Neg,
    /// `~x` (bitwise complement of an int).
    Compl,
    /// `!x`.
    Not,
}

/// Binary (non-comparison) operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `+` (numbers, or two strings).
    Add,
    /// `-`.
    Sub,
    /// `*`.
    Mul,
    /// `/` (always a real division).
    Div,
    /// `..` string concatenation.
    Concat,
    /// `&`.
    BitAnd,
    /// `|`.
    BitOr,
    /// `^`.
    BitXor,
    /// `&&`.
    And,
    /// `||`.
    Or,
}

/// Comparison operators (chainable: `a < b < c`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CmpOp {
    /// `==`.
    Eq,
    /// `!=`.
    Ne,
    /// `<`.
    Lt,
    /// `<=`.
    Le,
    /// `>`.
    Gt,
    /// `>=`.
    Ge,
}

/// Assignment operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AssignOp {
    /// `:=` creates the key if needed.
    Create,
    /// `=` assigns a key that must exist.
    Existing,
    /// `+=`.
    Add,
    /// `-=`.
    Sub,
    /// `*=`.
    Mul,
    /// `/=`.
    Div,
}

/// An expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A literal.
    Lit(Lit, Span),
    /// A blackboard key (`@key` for the main tree's scope) or a registered enum name.
    Name {
        /// The key, without `@`.
        name: Rc<str>,
        /// True for `@key`.
        root: bool,
        /// Where.
        span: Span,
    },
    /// A prefix operator.
    Unary(UnOp, Box<Expr>, Span),
    /// A binary operator; the span is the operator's.
    Binary(BinOp, Box<Expr>, Box<Expr>, Span),
    /// A chain of comparisons `e0 op1 e1 op2 e2 ...`; each span is its operator's.
    Cmp(Box<Expr>, Vec<(CmpOp, Span, Expr)>),
    /// `c ? t : e`; the span is the `?`'s.
    Ternary(Box<Expr>, Box<Expr>, Box<Expr>, Span),
    /// `target op value`; the span is the operator's.
    Assign(AssignOp, Box<Expr>, Box<Expr>, Span),
}

impl Expr {
    /// The span of the whole expression's first token (for error locations).
    pub fn span(&self) -> Span {
        match self {
            Expr::Lit(_, s) | Expr::Name { span: s, .. } => *s,
            Expr::Unary(_, _, s) => *s,
            Expr::Binary(_, l, _, _) | Expr::Assign(_, l, _, _) | Expr::Ternary(l, _, _, _) => {
                l.span()
            }
            Expr::Cmp(l, _) => l.span(),
        }
    }
}

/// A parsed script: one or more statements; its value is the last statement's.
#[derive(Clone, Debug, PartialEq)]
pub struct Script {
    /// The statements in order.
    pub stmts: Vec<Expr>,
}

impl UnOp {
    fn text(self) -> &'static str {
        match self {
            UnOp::Neg => "-",
            UnOp::Compl => "~",
            UnOp::Not => "!",
        }
    }
}

impl BinOp {
    /// The operator as written.
    pub fn text(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Concat => "..",
            BinOp::BitAnd => "&",
            BinOp::BitOr => "|",
            BinOp::BitXor => "^",
            BinOp::And => "&&",
            BinOp::Or => "||",
        }
    }
}

impl CmpOp {
    /// The operator as written.
    pub fn text(self) -> &'static str {
        match self {
            CmpOp::Eq => "==",
            CmpOp::Ne => "!=",
            CmpOp::Lt => "<",
            CmpOp::Le => "<=",
            CmpOp::Gt => ">",
            CmpOp::Ge => ">=",
        }
    }
}

impl AssignOp {
    /// The operator as written.
    pub fn text(self) -> &'static str {
        match self {
            AssignOp::Create => ":=",
            AssignOp::Existing => "=",
            AssignOp::Add => "+=",
            AssignOp::Sub => "-=",
            AssignOp::Mul => "*=",
            AssignOp::Div => "/=",
        }
    }
}

/// Fully parenthesised form: parsing it again gives the same tree (used by tests to show
/// precedence and by the fuzzer to check round trips).
impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Expr::Lit(Lit::Bool(b), _) => write!(f, "{b}"),
            Expr::Lit(Lit::Int(i), _) if *i < 0 => write!(f, "({i})"),
            Expr::Lit(Lit::Int(i), _) => write!(f, "{i}"),
            Expr::Lit(Lit::Float(x), _) if *x < 0.0 => write!(f, "({x:?})"),
            Expr::Lit(Lit::Float(x), _) => write!(f, "{x:?}"),
            Expr::Lit(Lit::Str(s), _) => write!(f, "'{s}'"),
            Expr::Name { name, root, .. } => write!(f, "{}{name}", if *root { "@" } else { "" }),
            Expr::Unary(op, e, _) => write!(f, "({}{e})", op.text()),
            Expr::Binary(op, l, r, _) => write!(f, "({l} {} {r})", op.text()),
            Expr::Cmp(first, rest) => {
                write!(f, "({first}")?;
                for (op, _, e) in rest {
                    write!(f, " {} {e}", op.text())?;
                }
                f.write_str(")")
            }
            Expr::Ternary(c, t, e, _) => write!(f, "({c} ? {t} : {e})"),
            Expr::Assign(op, l, r, _) => write!(f, "({l} {} {r})", op.text()),
        }
    }
}

impl fmt::Display for Script {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, s) in self.stmts.iter().enumerate() {
            if i > 0 {
                f.write_str("; ")?;
            }
            write!(f, "{s}")?;
        }
        Ok(())
    }
}
