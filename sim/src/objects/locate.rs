//! Where things are in an object file: the file parsed once more with `saphyr-parser`, whose
//! events carry spans, into a tree of located nodes, so that an error found by validation
//! points at the value (or list entry) it is about, not at the first text that looks like it.

use saphyr_parser::{Event, Parser};

/// A node of the located tree: its 1-based line and column and what it holds.
#[derive(Clone, Debug)]
pub(crate) struct Located {
    pub(crate) line: usize,
    pub(crate) column: usize,
    kind: Kind,
}

#[derive(Clone, Debug)]
enum Kind {
    Scalar(String),
    Seq(Vec<Located>),
    Map(Vec<(String, Located)>),
}

enum Frame {
    Seq(Vec<Located>, usize, usize),
    Map(Vec<(String, Located)>, Option<String>, usize, usize),
}

/// Parses `text`; `None` if it is not valid YAML (serde reports that error, located).
pub(crate) fn parse(text: &str) -> Option<Located> {
    let mut parser = Parser::new_from_str(text);
    let mut stack: Vec<Frame> = Vec::new();
    let mut root = None;
    while let Some(ev) = parser.next_event() {
        let (ev, span) = ev.ok()?;
        let (line, column) = (span.start.line(), span.start.col() + 1);
        let done = match ev {
            Event::Scalar(s, ..) => Some(Located {
                line,
                column,
                kind: Kind::Scalar(s.into_owned()),
            }),
            // An alias stands for a node defined elsewhere; it is located where it is used.
            Event::Alias(_) => Some(Located {
                line,
                column,
                kind: Kind::Scalar(String::new()),
            }),
            Event::SequenceStart(..) => {
                stack.push(Frame::Seq(Vec::new(), line, column));
                None
            }
            Event::MappingStart(..) => {
                stack.push(Frame::Map(Vec::new(), None, line, column));
                None
            }
            Event::SequenceEnd | Event::MappingEnd => match stack.pop()? {
                Frame::Seq(v, line, column) => Some(Located {
                    line,
                    column,
                    kind: Kind::Seq(v),
                }),
                Frame::Map(v, _, line, column) => Some(Located {
                    line,
                    column,
                    kind: Kind::Map(v),
                }),
            },
            _ => None,
        };
        if let Some(node) = done {
            match stack.last_mut() {
                None => root = Some(node),
                Some(Frame::Seq(v, ..)) => v.push(node),
                Some(Frame::Map(v, pending, ..)) => match pending.take() {
                    None => match node.kind {
                        Kind::Scalar(k) => *pending = Some(k),
                        _ => *pending = Some(String::new()),
                    },
                    Some(k) => v.push((k, node)),
                },
            }
        }
    }
    root
}

impl Located {
    /// The node at `path` (`physical.mass_kg`, `kinematic.grasp_points.1.left`: keys and list
    /// indices separated by dots), or the deepest node of the path that exists.
    pub(crate) fn find(&self, path: &str) -> &Located {
        let mut at = self;
        for seg in path.split('.').filter(|s| !s.is_empty()) {
            let next = match &at.kind {
                Kind::Map(entries) => entries.iter().find(|(k, _)| k == seg).map(|(_, v)| v),
                Kind::Seq(items) => seg.parse::<usize>().ok().and_then(|i| items.get(i)),
                Kind::Scalar(_) => None,
            };
            match next {
                Some(n) => at = n,
                None => break,
            }
        }
        at
    }
}
