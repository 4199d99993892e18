//! The script parser (winnow): BehaviorTree.CPP v4's grammar and binding powers
//! (`src/script_parser.cpp`, `src/script_tokenizer.cpp`).
//!
//! Tokens are recognised with winnow's combinators; expressions are parsed by precedence
//! climbing over the same binding powers as BehaviorTree.CPP's Pratt parser, so `!a == b` is
//! `(!a) == b`, comparisons chain, `?:` nests to the right, and an assignment takes the rest of
//! the statement as its value.

use std::rc::Rc;

use winnow::Parser as _;
use winnow::combinator::{alt, opt};
use winnow::error::{ContextError, ErrMode, ModalResult, ParserError};
use winnow::stream::{LocatingSlice, Location, Stream};
use winnow::token::{literal, one_of, take_while};

use super::ast::{AssignOp, BinOp, CmpOp, Expr, Lit, Script, Span, UnOp};

/// A syntax or type error in a script, at a byte offset of its source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScriptError {
    /// Byte offset of the offending character in the script's source.
    pub offset: usize,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for ScriptError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "at byte {}: {}", self.offset, self.message)
    }
}

impl std::error::Error for ScriptError {}

type In<'a> = LocatingSlice<&'a str>;
type PResult<T> = Result<T, ScriptError>;

/// Longest script accepted, bytes (scripts are one-liners; this bounds parse time).
pub const MAX_SCRIPT_LEN: usize = 4096;
/// Deepest nesting of parentheses and operators (the parser recurses once per level).
const MAX_NESTING: u32 = 64;

const ASSIGN_BP: u8 = 2;
const TERNARY_BP: u8 = 4;
const CMP_BP: u8 = 10;
const PREFIX_BP: u8 = 20;

#[derive(Clone, Copy, Debug)]
enum Infix {
    Assign(AssignOp),
    Question,
    Bin(BinOp),
    Cmp(CmpOp),
}

impl Infix {
    /// Left binding power, as BehaviorTree.CPP's `leftBP`.
    fn bp(self) -> u8 {
        match self {
            Infix::Assign(_) => ASSIGN_BP,
            Infix::Question => TERNARY_BP,
            Infix::Bin(BinOp::Or) => 6,
            Infix::Bin(BinOp::And) => 8,
            Infix::Cmp(_) => CMP_BP,
            Infix::Bin(BinOp::BitOr | BinOp::BitXor) => 12,
            Infix::Bin(BinOp::BitAnd) => 14,
            Infix::Bin(BinOp::Add | BinOp::Sub | BinOp::Concat) => 16,
            Infix::Bin(BinOp::Mul | BinOp::Div) => 18,
        }
    }
}

fn ws(i: &mut In<'_>) -> ModalResult<()> {
    take_while(0.., [' ', '\t', '\n', '\r'])
        .void()
        .parse_next(i)
}

fn is_ident_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_' || c == '@'
}

fn is_ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Infix operator tokens, two-character ones first.
const INFIX: [(&str, Infix); 23] = {
    use AssignOp as A;
    [
        ("==", Infix::Cmp(CmpOp::Eq)),
        ("!=", Infix::Cmp(CmpOp::Ne)),
        ("<=", Infix::Cmp(CmpOp::Le)),
        (">=", Infix::Cmp(CmpOp::Ge)),
        (":=", Infix::Assign(A::Create)),
        ("+=", Infix::Assign(A::Add)),
        ("-=", Infix::Assign(A::Sub)),
        ("*=", Infix::Assign(A::Mul)),
        ("/=", Infix::Assign(A::Div)),
        ("&&", Infix::Bin(BinOp::And)),
        ("||", Infix::Bin(BinOp::Or)),
        ("..", Infix::Bin(BinOp::Concat)),
        ("<", Infix::Cmp(CmpOp::Lt)),
        (">", Infix::Cmp(CmpOp::Gt)),
        ("=", Infix::Assign(A::Existing)),
        ("+", Infix::Bin(BinOp::Add)),
        ("-", Infix::Bin(BinOp::Sub)),
        ("*", Infix::Bin(BinOp::Mul)),
        ("/", Infix::Bin(BinOp::Div)),
        ("&", Infix::Bin(BinOp::BitAnd)),
        ("|", Infix::Bin(BinOp::BitOr)),
        ("^", Infix::Bin(BinOp::BitXor)),
        ("?", Infix::Question),
    ]
};

fn infix(i: &mut In<'_>) -> ModalResult<Infix> {
    for (text, op) in INFIX {
        if literal::<_, _, ErrMode<ContextError>>(text)
            .parse_next(i)
            .is_ok()
        {
            return Ok(op);
        }
    }
    Err(ParserError::from_input(i))
}

fn prefix_op(i: &mut In<'_>) -> ModalResult<UnOp> {
    alt((
        one_of('-').value(UnOp::Neg),
        one_of('~').value(UnOp::Compl),
        one_of('!').value(UnOp::Not),
    ))
    .parse_next(i)
}

/// Consumes a number token: `0x` hex, or digits with optional fraction and exponent; returns
/// whether it is a real. The fraction is not taken when the dot starts `..` (so `65..'x'` is a
/// concatenation).
fn number_token(i: &mut In<'_>) -> ModalResult<bool> {
    let digits = |c: char| c.is_ascii_digit();
    let hex = opt((
        one_of('0'),
        one_of(['x', 'X']),
        take_while(0.., |c: char| c.is_ascii_hexdigit()),
    ))
    .parse_next(i)?;
    if hex.is_some() {
        return Ok(false);
    }
    take_while(1.., digits).void().parse_next(i)?;
    let frac = opt((one_of('.'), take_while(1.., digits))).parse_next(i)?;
    let exp = opt((
        one_of(['e', 'E']),
        opt(one_of(['+', '-'])),
        take_while(1.., digits),
    ))
    .parse_next(i)?;
    Ok(frac.is_some() || exp.is_some())
}

struct Parser<'s> {
    src: &'s str,
    depth: u32,
}

fn err(offset: usize, message: impl Into<String>) -> ScriptError {
    ScriptError {
        offset,
        message: message.into(),
    }
}

impl<'s> Parser<'s> {
    fn pos(i: &In<'_>) -> usize {
        i.current_token_start()
    }

    fn skip_ws(i: &mut In<'_>) {
        let _ = ws(i);
    }

    fn peek_char(i: &In<'_>) -> Option<char> {
        i.as_ref().chars().next()
    }

    /// The rest of the token at `at` (at most 24 characters), for messages.
    fn token_at(&self, at: usize) -> &'s str {
        let rest = self.src.get(at..).unwrap_or("");
        let end = rest
            .char_indices()
            .take(25)
            .find(|(k, c)| *k > 0 && (c.is_whitespace() || "();".contains(*c)))
            .map_or_else(
                || rest.char_indices().nth(24).map_or(rest.len(), |(k, _)| k),
                |(k, _)| k,
            );
        &rest[..end]
    }

    fn script(&mut self, i: &mut In<'s>) -> PResult<Script> {
        let mut stmts = Vec::new();
        Self::skip_ws(i);
        let mut separated = true;
        let mut last_start = 0;
        while !i.as_ref().is_empty() {
            let at = Self::pos(i);
            match self.expr(i, 0) {
                Ok(e) => {
                    stmts.push(e);
                    last_start = at;
                }
                // Not an operand right after a statement: an operator this language lacks.
                Err(e) if !separated && e.offset == at => {
                    return Err(err(
                        at,
                        format!(
                            "unexpected {} after `{}`",
                            self.found(at),
                            self.src.get(last_start..at).unwrap_or("").trim_end()
                        ),
                    ));
                }
                Err(e) => return Err(e),
            }
            Self::skip_ws(i);
            // Optional semicolons between statements, as BehaviorTree.CPP's `parseAll`.
            separated = false;
            while Self::peek_char(i) == Some(';') {
                let _ = one_of::<_, _, ContextError>(';').parse_next(i);
                Self::skip_ws(i);
                separated = true;
            }
        }
        if stmts.is_empty() {
            return Err(err(0, "the script is empty"));
        }
        Ok(Script { stmts })
    }

    fn expr(&mut self, i: &mut In<'s>, min_bp: u8) -> PResult<Expr> {
        self.depth += 1;
        if self.depth > MAX_NESTING {
            return Err(err(Self::pos(i), "the expression is nested too deeply"));
        }
        let r = self.expr_inner(i, min_bp);
        self.depth -= 1;
        r
    }

    fn expr_inner(&mut self, i: &mut In<'s>, min_bp: u8) -> PResult<Expr> {
        let mut left = self.prefix(i)?;
        loop {
            Self::skip_ws(i);
            let at = Self::pos(i);
            let cp = i.checkpoint();
            let Ok(op) = infix(i) else { break };
            let span: Span = (at as u32, Self::pos(i) as u32);
            if op.bp() < min_bp {
                i.reset(&cp);
                break;
            }
            match op {
                Infix::Assign(a) => {
                    let rhs = self.expr(i, 0)?;
                    left = Expr::Assign(a, Box::new(left), Box::new(rhs), span);
                    break;
                }
                Infix::Question => {
                    let then = self.expr(i, 0)?;
                    Self::skip_ws(i);
                    let at = Self::pos(i);
                    // `:` alone (not `:=`) separates the branches.
                    let colon: ModalResult<char> = one_of(':').parse_next(i);
                    if colon.is_err() || Self::peek_char(i) == Some('=') {
                        return Err(err(
                            at,
                            format!(
                                "expected `:` of the `?:` started at byte {}, found {}",
                                span.0,
                                self.found(at)
                            ),
                        ));
                    }
                    let other = self.expr(i, TERNARY_BP)?;
                    left = Expr::Ternary(Box::new(left), Box::new(then), Box::new(other), span);
                    break;
                }
                Infix::Cmp(first) => {
                    let mut rest = Vec::new();
                    let mut op = first;
                    let mut span = span;
                    loop {
                        let rhs = self.expr(i, CMP_BP + 1)?;
                        rest.push((op, span, rhs));
                        Self::skip_ws(i);
                        let at = Self::pos(i);
                        let cp = i.checkpoint();
                        match infix(i) {
                            Ok(Infix::Cmp(next)) => {
                                op = next;
                                span = (at as u32, Self::pos(i) as u32);
                            }
                            _ => {
                                i.reset(&cp);
                                break;
                            }
                        }
                    }
                    left = Expr::Cmp(Box::new(left), rest);
                }
                Infix::Bin(b) => {
                    let rhs = self.expr(i, op.bp() + 1)?;
                    left = Expr::Binary(b, Box::new(left), Box::new(rhs), span);
                }
            }
        }
        Ok(left)
    }

    fn found(&self, at: usize) -> String {
        if at >= self.src.len() {
            "the end of the script".into()
        } else {
            format!("`{}`", self.token_at(at))
        }
    }

    fn prefix(&mut self, i: &mut In<'s>) -> PResult<Expr> {
        Self::skip_ws(i);
        let at = Self::pos(i);
        let cp = i.checkpoint();
        if let Ok(op) = prefix_op(i) {
            // `-=` and `!=` are operators, not a prefix followed by `=`.
            if Self::peek_char(i) == Some('=') {
                i.reset(&cp);
                return Err(err(
                    at,
                    format!("expected an operand, found {}", self.found(at)),
                ));
            }
            let e = self.expr(i, PREFIX_BP)?;
            return Ok(Expr::Unary(op, Box::new(e), (at as u32, at as u32 + 1)));
        }
        match Self::peek_char(i) {
            None => Err(err(at, "expected an operand, found the end of the script")),
            Some('(') => {
                let _ = one_of::<_, _, ContextError>('(').parse_next(i);
                let e = self.expr(i, 0)?;
                Self::skip_ws(i);
                let close = Self::pos(i);
                if one_of::<_, _, ContextError>(')').parse_next(i).is_err() {
                    return Err(err(
                        close,
                        format!(
                            "expected `)` to close the `(` at byte {at}, found {}",
                            self.found(close)
                        ),
                    ));
                }
                Ok(e)
            }
            Some('\'') => {
                let s: ModalResult<&str> = (
                    one_of('\''),
                    take_while(0.., |c: char| c != '\''),
                    one_of('\''),
                )
                    .map(|(_, s, _): (char, &str, char)| s)
                    .parse_next(i);
                match s {
                    Ok(s) => Ok(Expr::Lit(
                        Lit::Str(Rc::from(s)),
                        (at as u32, Self::pos(i) as u32),
                    )),
                    Err(_) => Err(err(at, "unterminated string: a `'` has no closing `'`")),
                }
            }
            Some(c) if c.is_ascii_digit() => self.number(i, at),
            Some(c) if is_ident_start(c) => {
                let name: ModalResult<&str> =
                    (one_of(is_ident_start), take_while(0.., is_ident_char))
                        .take()
                        .parse_next(i);
                let name = name.map_err(|_| err(at, "expected a name"))?;
                let span = (at as u32, Self::pos(i) as u32);
                Ok(match name {
                    "true" => Expr::Lit(Lit::Bool(true), span),
                    "false" => Expr::Lit(Lit::Bool(false), span),
                    _ => {
                        let (root, key) = match name.strip_prefix('@') {
                            Some(k) => (true, k),
                            None => (false, name),
                        };
                        if key.is_empty() || key.starts_with(|c: char| c.is_ascii_digit()) {
                            return Err(err(at, "`@` is followed by a key name (`@key`)"));
                        }
                        Expr::Name {
                            name: Rc::from(key),
                            root,
                            span,
                        }
                    }
                })
            }
            Some(_) => Err(err(
                at,
                format!("expected an operand, found {}", self.found(at)),
            )),
        }
    }

    fn number(&mut self, i: &mut In<'s>, at: usize) -> PResult<Expr> {
        let parsed = number_token.parse_next(i);
        let end = Self::pos(i);
        let text = &self.src[at..end];
        let bad = |p: &Self| err(at, format!("invalid number `{}`", p.token_at(at)));
        let Ok(real) = parsed else {
            return Err(bad(self));
        };
        // A number may not run into a name or end with a lone dot (`3foo`, `65.`, `0x1g`).
        let rest = &self.src[end..];
        let lone_dot = rest.starts_with('.') && !rest.starts_with("..");
        if lone_dot || rest.starts_with(is_ident_char) || rest.starts_with('@') {
            return Err(bad(self));
        }
        let span = (at as u32, end as u32);
        if let Some(h) = text.strip_prefix("0x").or_else(|| text.strip_prefix("0X")) {
            if h.is_empty() {
                return Err(bad(self));
            }
            return i64::from_str_radix(h, 16)
                .map(|v| Expr::Lit(Lit::Int(v), span))
                .map_err(|_| err(at, format!("integer `{text}` is out of range")));
        }
        if real {
            match text.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(Expr::Lit(Lit::Float(x), span)),
                _ => Err(err(at, format!("number `{text}` is out of range"))),
            }
        } else {
            text.parse::<i64>()
                .map(|v| Expr::Lit(Lit::Int(v), span))
                .map_err(|_| err(at, format!("integer `{text}` is out of range")))
        }
    }
}

/// Parses a script: statements separated by `;` (BehaviorTree.CPP's `ParseScript`).
pub fn parse(src: &str) -> Result<Script, ScriptError> {
    if src.len() > MAX_SCRIPT_LEN {
        return Err(err(
            MAX_SCRIPT_LEN,
            format!("the script is longer than {MAX_SCRIPT_LEN} bytes"),
        ));
    }
    let mut p = Parser { src, depth: 0 };
    let mut i = LocatingSlice::new(src);
    p.script(&mut i)
}
