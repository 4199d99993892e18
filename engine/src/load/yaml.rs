//! A located YAML layer: the document as a tree of nodes that each remember line and column.
//!
//! Built from `saphyr-parser`'s event stream (each event carries a span). Anchors and aliases are
//! expanded, within a node budget that stops "billion laughs" documents; nesting is limited so
//! that later recursive walks cannot overflow the stack.

use std::collections::HashMap;

use saphyr_parser::{Event, Parser, ScalarStyle};

/// Deepest nesting accepted (a behaviour tree 100 levels deep is already unreadable).
pub(crate) const MAX_DEPTH: usize = 200;
/// Most YAML nodes accepted in one file, aliases expanded.
pub(crate) const MAX_NODES: usize = 200_000;

/// `quote` of a scalar read from an XML attribute: its position is the attribute's name and
/// entities may have been replaced, so script offsets do not map to columns (errors point at
/// the attribute).
pub(crate) const XML_QUOTE: u8 = b'<';

/// What a YAML node is.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum YKind {
    /// A scalar; `plain` is false for quoted and block scalars (which are always strings).
    /// `quote` is `'` or `"` for a quoted scalar, [`XML_QUOTE`] for an XML attribute value,
    /// else 0 (scripts map offsets to columns).
    Scalar {
        text: String,
        plain: bool,
        quote: u8,
    },
    /// A sequence.
    Seq(Vec<YNode>),
    /// A mapping, in document order (duplicates kept for the walker to report).
    Map(Vec<(YNode, YNode)>),
}

/// A YAML node with its position (1-based line and column).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct YNode {
    pub(crate) kind: YKind,
    pub(crate) line: u32,
    pub(crate) col: u32,
}

/// A parse failure at a position.
#[derive(Debug)]
pub(crate) struct YamlError {
    pub(crate) line: u32,
    pub(crate) col: u32,
    pub(crate) message: String,
}

enum Frame {
    Seq(Vec<YNode>, u32, u32, usize),
    Map(Vec<(YNode, YNode)>, Option<YNode>, u32, u32, usize),
}

fn count(n: &YNode) -> usize {
    match &n.kind {
        YKind::Scalar { .. } => 1,
        YKind::Seq(v) => 1 + v.iter().map(count).sum::<usize>(),
        YKind::Map(v) => 1 + v.iter().map(|(k, v)| count(k) + count(v)).sum::<usize>(),
    }
}

/// Parses one YAML document. `Ok(None)` for an empty document (or only comments).
pub(crate) fn parse(text: &str) -> Result<Option<YNode>, YamlError> {
    let mut parser = Parser::new_from_str(text);
    let mut stack: Vec<Frame> = Vec::new();
    let mut anchors: HashMap<usize, YNode> = HashMap::new();
    let mut root: Option<YNode> = None;
    let mut docs = 0;
    let mut total = 0usize;
    let err = |line: u32, col: u32, m: String| YamlError {
        line,
        col,
        message: m,
    };
    while let Some(ev) = parser.next_event() {
        let (ev, span) = ev.map_err(|e| {
            err(
                e.marker().line() as u32,
                e.marker().col() as u32 + 1,
                e.info().to_string(),
            )
        })?;
        let (line, col) = (span.start.line() as u32, span.start.col() as u32 + 1);
        let done: Option<(YNode, usize)> = match ev {
            Event::StreamStart | Event::StreamEnd | Event::Nothing | Event::DocumentEnd => None,
            Event::DocumentStart(_) => {
                docs += 1;
                if docs > 1 {
                    return Err(err(
                        line,
                        col,
                        "a tree file holds one YAML document; found a second `---`".into(),
                    ));
                }
                None
            }
            Event::Alias(id) => {
                let n = anchors
                    .get(&id)
                    .cloned()
                    .ok_or_else(|| err(line, col, "alias to an unknown anchor".into()))?;
                total += count(&n);
                Some((YNode { line, col, ..n }, 0))
            }
            Event::Scalar(s, style, anchor, tag) => {
                let tagged_str = tag.as_ref().is_some_and(|t| t.suffix == "str");
                let plain = style == ScalarStyle::Plain && !tagged_str;
                total += 1;
                Some((
                    YNode {
                        kind: YKind::Scalar {
                            text: s.into_owned(),
                            plain,
                            quote: match style {
                                ScalarStyle::SingleQuoted => b'\'',
                                ScalarStyle::DoubleQuoted => b'"',
                                _ => 0,
                            },
                        },
                        line,
                        col,
                    },
                    anchor,
                ))
            }
            Event::SequenceStart(anchor, _) => {
                stack.push(Frame::Seq(Vec::new(), line, col, anchor));
                None
            }
            Event::MappingStart(anchor, _) => {
                stack.push(Frame::Map(Vec::new(), None, line, col, anchor));
                None
            }
            Event::SequenceEnd | Event::MappingEnd => match stack.pop() {
                Some(Frame::Seq(v, l, c, a)) => Some((
                    YNode {
                        kind: YKind::Seq(v),
                        line: l,
                        col: c,
                    },
                    a,
                )),
                Some(Frame::Map(v, _, l, c, a)) => Some((
                    YNode {
                        kind: YKind::Map(v),
                        line: l,
                        col: c,
                    },
                    a,
                )),
                None => return Err(err(line, col, "unbalanced YAML structure".into())),
            },
        };
        if stack.len() > MAX_DEPTH {
            return Err(err(
                line,
                col,
                format!("nesting deeper than {MAX_DEPTH} levels"),
            ));
        }
        if total > MAX_NODES {
            return Err(err(
                line,
                col,
                format!("more than {MAX_NODES} YAML nodes (after expanding aliases)"),
            ));
        }
        if let Some((node, anchor)) = done {
            if anchor != 0 {
                anchors.insert(anchor, node.clone());
            }
            match stack.last_mut() {
                None => root = Some(node),
                Some(Frame::Seq(v, ..)) => v.push(node),
                Some(Frame::Map(v, pending, ..)) => match pending.take() {
                    None => *pending = Some(node),
                    Some(k) => v.push((k, node)),
                },
            }
        }
    }
    Ok(root.filter(|r| !r.is_null()))
}

impl YNode {
    /// The scalar text, for scalars.
    pub(crate) fn scalar(&self) -> Option<&str> {
        match &self.kind {
            YKind::Scalar { text, .. } => Some(text),
            _ => None,
        }
    }

    fn plain(&self) -> Option<&str> {
        match &self.kind {
            YKind::Scalar {
                text, plain: true, ..
            } => Some(text),
            _ => None,
        }
    }

    /// YAML 1.2 core-schema null.
    pub(crate) fn is_null(&self) -> bool {
        matches!(self.plain(), Some("" | "~" | "null" | "Null" | "NULL"))
    }

    /// YAML 1.2 core-schema bool.
    pub(crate) fn as_bool(&self) -> Option<bool> {
        match self.plain()? {
            "true" | "True" | "TRUE" => Some(true),
            "false" | "False" | "FALSE" => Some(false),
            _ => None,
        }
    }

    /// YAML 1.2 core-schema int: `Some(Ok)` in range, `Some(Err)` if it looks like an int but
    /// does not fit 64 bits.
    pub(crate) fn as_int(&self) -> Option<Result<i64, String>> {
        let t = self.plain()?;
        let (neg, body) = match t.strip_prefix('-') {
            Some(b) => (true, b),
            None => (false, t.strip_prefix('+').unwrap_or(t)),
        };
        let (radix, digits) = if let Some(h) = body.strip_prefix("0x") {
            (16, h)
        } else if let Some(o) = body.strip_prefix("0o") {
            (8, o)
        } else {
            (10, body)
        };
        if digits.is_empty() || !digits.chars().all(|c| c.is_digit(radix)) {
            return None;
        }
        let s = if neg {
            format!("-{digits}")
        } else {
            digits.to_string()
        };
        Some(
            i64::from_str_radix(&s, radix)
                .map_err(|_| format!("integer `{t}` does not fit in 64 bits")),
        )
    }

    /// YAML 1.2 core-schema float (ints excluded), possibly infinite or NaN.
    pub(crate) fn as_float(&self) -> Option<f64> {
        let t = self.plain()?;
        match t {
            ".inf" | ".Inf" | ".INF" | "+.inf" | "+.Inf" | "+.INF" => return Some(f64::INFINITY),
            "-.inf" | "-.Inf" | "-.INF" => return Some(f64::NEG_INFINITY),
            ".nan" | ".NaN" | ".NAN" => return Some(f64::NAN),
            _ => {}
        }
        let ok = t
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '-' | '+' | '.' | 'e' | 'E'))
            && t.chars().any(|c| c.is_ascii_digit());
        if !ok || self.as_int().is_some() {
            return None;
        }
        t.parse::<f64>().ok()
    }

    /// Short description for errors (`a mapping`, `the string "x"`, ...).
    pub(crate) fn describe(&self) -> String {
        match &self.kind {
            YKind::Scalar { text, .. } if self.is_null() => {
                let _ = text;
                "nothing (null)".into()
            }
            YKind::Scalar { text, .. } => {
                let short: String = text.chars().take(40).collect();
                let more = if text.chars().count() > 40 { "..." } else { "" };
                format!("`{short}{more}`")
            }
            YKind::Seq(_) => "a list".into(),
            YKind::Map(_) => "a mapping".into(),
        }
    }
}
