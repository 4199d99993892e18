//! A located XML element tree, read with `quick-xml`: every element and attribute keeps the
//! line and column (1-based, columns in characters) where it starts, so that XML trees get the
//! same `file:line:column` errors as YAML ones. Nesting is bounded like the YAML layer's.

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use super::yaml::MAX_DEPTH;

/// Most elements accepted in one file.
const MAX_ELEMENTS: usize = 200_000;

/// One attribute: name, unescaped value, position of its name.
#[derive(Clone, Debug)]
pub(crate) struct XAttr {
    pub(crate) name: String,
    pub(crate) value: String,
    pub(crate) line: u32,
    pub(crate) col: u32,
}

/// One element with its attributes and child elements (text is dropped: BehaviorTree.CPP
/// trees carry everything in attributes; port docs in a `TreeNodesModel` are not needed).
#[derive(Clone, Debug)]
pub(crate) struct XElem {
    pub(crate) name: String,
    pub(crate) attrs: Vec<XAttr>,
    pub(crate) children: Vec<XElem>,
    pub(crate) line: u32,
    pub(crate) col: u32,
}

impl XElem {
    /// The attribute named `name`.
    pub(crate) fn attr(&self, name: &str) -> Option<&XAttr> {
        self.attrs.iter().find(|a| a.name == name)
    }
}

/// A parse failure at a position.
#[derive(Debug)]
pub(crate) struct XmlError {
    pub(crate) line: u32,
    pub(crate) col: u32,
    pub(crate) message: String,
}

/// Byte offsets to line:column.
struct Lines<'t> {
    text: &'t str,
    starts: Vec<usize>,
}

impl<'t> Lines<'t> {
    fn new(text: &'t str) -> Self {
        let mut starts = vec![0];
        starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Lines { text, starts }
    }

    fn at(&self, offset: usize) -> (u32, u32) {
        let offset = offset.min(self.text.len());
        let line = self.starts.partition_point(|s| *s <= offset) - 1;
        let start = self.starts[line];
        let col = self
            .text
            .get(start..offset)
            .map_or(offset - start, |s| s.chars().count());
        (line as u32 + 1, col as u32 + 1)
    }
}

fn elem(text: &str, lines: &Lines<'_>, e: &BytesStart<'_>, at: usize) -> Result<XElem, XmlError> {
    let (line, col) = lines.at(at);
    let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let mut attrs: Vec<XAttr> = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| XmlError {
            line,
            col,
            message: format!("bad attribute in <{name}>: {err}"),
        })?;
        let key = a.key.as_ref();
        // The key is a slice of the input: its address gives its offset.
        let off = (key.as_ptr() as usize).wrapping_sub(text.as_ptr() as usize);
        let (al, ac) = if off <= text.len() {
            lines.at(off)
        } else {
            (line, col)
        };
        let an = String::from_utf8_lossy(key).into_owned();
        let value = a.unescape_value().map_err(|err| XmlError {
            line: al,
            col: ac,
            message: format!("bad value of attribute `{an}`: {err}"),
        })?;
        if attrs.iter().any(|x| x.name == an) {
            return Err(XmlError {
                line: al,
                col: ac,
                message: format!("attribute `{an}` is given twice"),
            });
        }
        attrs.push(XAttr {
            name: an,
            value: value.into_owned(),
            line: al,
            col: ac,
        });
    }
    Ok(XElem {
        name,
        attrs,
        children: vec![],
        line,
        col,
    })
}

/// Parses `text` into its root element.
pub(crate) fn parse(text: &str) -> Result<XElem, XmlError> {
    let lines = Lines::new(text);
    let mut r = Reader::from_str(text);
    r.config_mut().trim_text(true);
    let mut stack: Vec<XElem> = Vec::new();
    let mut root: Option<XElem> = None;
    let mut count = 0usize;
    loop {
        let at = r.buffer_position() as usize;
        let ev = r.read_event().map_err(|e| {
            let (line, col) = lines.at(r.error_position() as usize);
            XmlError {
                line,
                col,
                message: format!("invalid XML: {e}"),
            }
        })?;
        // Skipped whitespace comes before the event: it starts at the next `<`.
        let at = text
            .get(at..)
            .and_then(|t| t.find('<'))
            .map_or(at, |i| at + i);
        let (line, col) = lines.at(at);
        let err = |m: String| XmlError {
            line,
            col,
            message: m,
        };
        let done = match ev {
            Event::Start(e) => {
                stack.push(elem(text, &lines, &e, at)?);
                None
            }
            Event::Empty(e) => Some(elem(text, &lines, &e, at)?),
            Event::End(_) => stack.pop(),
            Event::Text(t) => {
                if stack.is_empty() && !<[u8]>::iter(&t).all(u8::is_ascii_whitespace) {
                    return Err(err("text outside the root element".into()));
                }
                None
            }
            Event::Eof => break,
            _ => None,
        };
        if stack.len() > MAX_DEPTH {
            return Err(err(format!("nesting deeper than {MAX_DEPTH} elements")));
        }
        if let Some(e) = done {
            count += 1;
            if count > MAX_ELEMENTS {
                return Err(err(format!("more than {MAX_ELEMENTS} XML elements")));
            }
            match stack.last_mut() {
                Some(p) => p.children.push(e),
                None if root.is_none() => root = Some(e),
                None => return Err(err("a second root element: an XML file has one".into())),
            }
        }
    }
    if let Some(open) = stack.last() {
        return Err(XmlError {
            line: open.line,
            col: open.col,
            message: format!("<{}> is never closed", open.name),
        });
    }
    root.ok_or(XmlError {
        line: 1,
        col: 1,
        message: "no XML element: the file is empty".into(),
    })
}
