//! Scripts in tree files: the `code` / `if` ports of the script nodes and the pre/post
//! condition attributes (`_skipIf`, ...). Each is parsed when its definition is compiled, so a
//! syntax error is reported even in a tree that is never instantiated; it is typed and compiled
//! per instance, once the blackboard's types are known (`instantiate.rs`).

use std::rc::Rc;

use super::diag::{Diags, Loc};
use super::yaml::{YKind, YNode};
use crate::names::closest;
use crate::script::{self, Script};

/// The attributes, in BehaviorTree.CPP's order: pre-conditions (`PreCond`: `_failureIf`,
/// `_successIf`, `_skipIf`, `_while`) then post-conditions (`PostCond`: `_onHalted`,
/// `_onFailure`, `_onSuccess`, `_post`).
pub(crate) const ATTRIBUTES: [&str; 8] = [
    "_failureIf",
    "_successIf",
    "_skipIf",
    "_while",
    "_onHalted",
    "_onFailure",
    "_onSuccess",
    "_post",
];

/// Index in [`ATTRIBUTES`] of the first post-condition.
pub(crate) const FIRST_POST: usize = 4;

/// A parsed script with where its text sits in the file.
#[derive(Clone, Debug)]
pub(crate) struct ScriptSrc {
    pub(crate) ast: Rc<Script>,
    pub(crate) src: Rc<str>,
    /// The YAML scalar.
    pub(crate) loc: Loc,
    /// Column of the script's first character, when the scalar is on one line and offsets map
    /// to columns; otherwise errors point at the scalar.
    first_col: Option<u32>,
    /// Single-quoted scalar: each `'` of the script is written `''`.
    doubled_quotes: bool,
}

impl ScriptSrc {
    /// The location of byte `offset` of the script.
    pub(crate) fn at(&self, offset: usize) -> Loc {
        match self.first_col {
            Some(c) => {
                let before = self.src.get(..offset.min(self.src.len())).unwrap_or("");
                let mut chars = before.chars().count();
                if self.doubled_quotes {
                    chars += before.matches('\'').count();
                }
                Loc {
                    col: c + chars as u32,
                    ..self.loc.clone()
                }
            }
            None => self.loc.clone(),
        }
    }
}

/// Parses the script held by scalar `v` (`what` names it in messages); reports a located
/// error and returns `None` if it is not a script.
pub(crate) fn parse_scalar(
    diags: &mut Diags,
    file: &Rc<str>,
    v: &YNode,
    what: &str,
) -> Option<ScriptSrc> {
    let loc = Loc {
        file: file.clone(),
        line: v.line,
        col: v.col,
    };
    let (text, quote) = match &v.kind {
        YKind::Scalar { text, quote, .. } if !v.is_null() => (text, *quote),
        _ => {
            diags.err(
                &loc,
                format!("{what} is a script (a string), found {}", v.describe()),
                Some("write it as a quoted string: 'x > 3'".into()),
            );
            return None;
        }
    };
    let one_line = !text.contains('\n');
    // A quoted scalar starts after its quote; a double-quoted one with `\\` escapes does not
    // map offsets to columns.
    let first_col = match quote {
        _ if !one_line => None,
        super::yaml::XML_QUOTE => None,
        0 => Some(v.col),
        b'"' if text.contains('\\') => None,
        _ => Some(v.col + 1),
    };
    let mut s = ScriptSrc {
        ast: Rc::new(Script { stmts: vec![] }),
        src: Rc::from(text.as_str()),
        loc,
        first_col,
        doubled_quotes: quote == b'\'',
    };
    match script::parse(text) {
        Ok(ast) => {
            s.ast = Rc::new(ast);
            Some(s)
        }
        Err(e) => {
            diags.err(&s.at(e.offset), format!("{what}: {}", e.message), None);
            None
        }
    }
}

/// The attributes of one node, indexed as [`ATTRIBUTES`].
pub(crate) type Attrs = [Option<ScriptSrc>; 8];

/// If `key` is an attribute (it starts with `_`), parses it into `attrs` and returns true;
/// an unknown `_name` is reported with the closest attribute.
pub(crate) fn attribute(
    diags: &mut Diags,
    file: &Rc<str>,
    attrs: &mut Option<Box<Attrs>>,
    k: &YNode,
    key: &str,
    v: &YNode,
) -> bool {
    if !key.starts_with('_') {
        return false;
    }
    let Some(i) = ATTRIBUTES.iter().position(|a| *a == key) else {
        let hint = closest(key, ATTRIBUTES)
            .map(|c| format!("did you mean `{c}`? attributes are camelCase, as BehaviorTree.CPP's"))
            .or_else(|| Some(format!("attributes: {}", ATTRIBUTES.join(", "))));
        diags.err(
            &Loc {
                file: file.clone(),
                line: k.line,
                col: k.col,
            },
            format!("`{key}` is not a node attribute"),
            hint,
        );
        return true;
    };
    if let Some(s) = parse_scalar(diags, file, v, &format!("`{key}`")) {
        attrs.get_or_insert_with(Default::default)[i] = Some(s);
    }
    true
}
