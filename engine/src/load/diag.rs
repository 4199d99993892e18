//! Load-time diagnostics: every error carries file:line:column and, where one helps, a hint.

use std::fmt;
use std::rc::Rc;

/// A position in a tree file (line and column are 1-based).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Loc {
    /// File path as given to the loader (or as resolved from an `include:`).
    pub file: Rc<str>,
    /// Line, from 1.
    pub line: u32,
    /// Column in characters, from 1.
    pub col: u32,
}

impl fmt::Display for Loc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.col)
    }
}

/// One load error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Where.
    pub loc: Loc,
    /// What is wrong.
    pub message: String,
    /// How to fix it, when the loader can tell.
    pub hint: Option<String>,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: error: {}", self.loc, self.message)?;
        if let Some(h) = &self.hint {
            write!(f, "\n  hint: {h}")?;
        }
        Ok(())
    }
}

/// Every error found in a tree file and its includes, sorted by location.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoadError {
    /// The errors; never empty.
    pub diagnostics: Vec<Diagnostic>,
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.diagnostics.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{d}")?;
        }
        let n = self.diagnostics.len();
        write!(
            f,
            "\n{n} error{} found; the tree was not run",
            if n == 1 { "" } else { "s" }
        )
    }
}

impl std::error::Error for LoadError {}

/// Collects diagnostics during a load.
#[derive(Debug, Default)]
pub(crate) struct Diags {
    pub(crate) list: Vec<Diagnostic>,
}

impl Diags {
    pub(crate) fn err(&mut self, loc: &Loc, message: impl Into<String>, hint: Option<String>) {
        let d = Diagnostic {
            loc: loc.clone(),
            message: message.into(),
            hint,
        };
        if !self.list.contains(&d) {
            self.list.push(d);
        }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    pub(crate) fn into_error(mut self) -> LoadError {
        self.list.sort_by(|a, b| a.loc.cmp(&b.loc));
        LoadError {
            diagnostics: self.list,
        }
    }
}
