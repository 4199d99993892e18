//! Tree files: reading, `include:`, and the top-level keys (`main_tree`, `blackboard`, `trees`).

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use super::diag::{Diags, Loc};
use super::xml_dom;
use super::xml_in::XmlReader;
use super::yaml::{self, YKind, YNode};
use crate::names::closest;
use crate::registry::LeafSpec;

/// Files larger than this are refused (a mission tree is a few kB).
const MAX_FILE_BYTES: usize = 4 << 20;
/// Deepest include chain.
const MAX_INCLUDE_DEPTH: usize = 32;

/// A tree definition from some file.
#[derive(Debug)]
pub(crate) struct TreeDef {
    pub(crate) name: String,
    pub(crate) loc: Loc,
    pub(crate) file: Rc<str>,
    pub(crate) root: YNode,
}

/// Everything the top file and its includes define.
#[derive(Debug, Default)]
pub(crate) struct Library {
    pub(crate) trees: Vec<TreeDef>,
    pub(crate) main_tree: Option<(String, Loc)>,
    /// Initial values of the main tree's blackboard: key, value node, file.
    pub(crate) blackboard: Vec<(String, YNode, Rc<str>)>,
    /// Location of the top file's start (for file-level errors).
    pub(crate) top: Option<Loc>,
}

pub(crate) fn loc(file: &Rc<str>, n: &YNode) -> Loc {
    Loc {
        file: file.clone(),
        line: n.line,
        col: n.col,
    }
}

fn start(file: &Rc<str>) -> Loc {
    Loc {
        file: file.clone(),
        line: 1,
        col: 1,
    }
}

/// Line and column (1-based) of byte offset `at` in `bytes`.
fn line_col(bytes: &[u8], at: usize) -> (u32, u32) {
    let before = &bytes[..at.min(bytes.len())];
    let line = before.iter().filter(|b| **b == b'\n').count() as u32 + 1;
    let line_start = before
        .iter()
        .rposition(|b| *b == b'\n')
        .map_or(0, |p| p + 1);
    let col = String::from_utf8_lossy(&before[line_start..])
        .chars()
        .count() as u32
        + 1;
    (line, col)
}

const TOP_KEYS: [&str; 4] = ["include", "main_tree", "blackboard", "trees"];

pub(crate) struct Reader<'d> {
    pub(crate) diags: &'d mut Diags,
    pub(crate) lib: Library,
    seen: HashSet<PathBuf>,
    /// Registered leaves, for finding XML IDs and splitting XML list values.
    leaves: Vec<&'d LeafSpec>,
}

/// True if the file is BehaviorTree.CPP XML (by extension, or by its first character).
fn is_xml(file: &str, text: &str) -> bool {
    file.ends_with(".xml")
        || text
            .trim_start_matches('\u{feff}')
            .trim_start()
            .starts_with('<')
}

impl<'d> Reader<'d> {
    pub(crate) fn new(diags: &'d mut Diags, leaves: Vec<&'d LeafSpec>) -> Self {
        Reader {
            diags,
            lib: Library::default(),
            seen: HashSet::new(),
            leaves,
        }
    }

    /// Reads XML text into the located document the YAML path builds.
    fn xml(&mut self, text: &str, file: &Rc<str>, top: bool) -> Option<YNode> {
        let root = match xml_dom::parse(text) {
            Ok(r) => r,
            Err(e) => {
                let l = Loc {
                    file: file.clone(),
                    line: e.line.max(1),
                    col: e.col.max(1),
                };
                self.diags.err(&l, e.message, None);
                return None;
            }
        };
        XmlReader {
            diags: self.diags,
            file: file.clone(),
            leaves: &self.leaves,
        }
        .document(&root, top)
    }

    /// Reads a file from disk (and its includes).
    pub(crate) fn read_file(&mut self, path: &Path, from: Option<&Loc>, depth: usize) {
        let file: Rc<str> = Rc::from(path.display().to_string());
        let here = from.cloned().unwrap_or_else(|| start(&file));
        let canon = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        if !self.seen.insert(canon) {
            // Already read (a diamond of includes): its trees are in the library once.
            return;
        }
        let bytes = match std::fs::read(path) {
            Ok(b) => b,
            Err(e) => {
                self.diags.err(
                    &here,
                    format!("cannot read `{}`: {e}", path.display()),
                    None,
                );
                return;
            }
        };
        self.read_bytes(
            &bytes,
            file,
            path.parent().map(Path::to_path_buf),
            from.is_none(),
            depth,
        );
    }

    /// Reads one file's bytes; `dir` resolves its includes; `top` marks the file given to the
    /// loader (the only one that may set `main_tree` and `blackboard`).
    pub(crate) fn read_bytes(
        &mut self,
        bytes: &[u8],
        file: Rc<str>,
        dir: Option<PathBuf>,
        top: bool,
        depth: usize,
    ) {
        if top {
            self.lib.top = Some(start(&file));
        }
        if bytes.len() > MAX_FILE_BYTES {
            self.diags.err(
                &start(&file),
                format!(
                    "file is {} bytes; the limit is {MAX_FILE_BYTES}",
                    bytes.len()
                ),
                None,
            );
            return;
        }
        let text = match std::str::from_utf8(bytes) {
            Ok(t) => t,
            Err(e) => {
                let (line, col) = line_col(bytes, e.valid_up_to());
                let l = Loc {
                    file: file.clone(),
                    line,
                    col,
                };
                self.diags.err(
                    &l,
                    "file is not UTF-8 text (binary data?)",
                    Some("tree files are YAML text in UTF-8".into()),
                );
                return;
            }
        };
        if let Some(p) = text.find('\0') {
            let (line, col) = line_col(bytes, p);
            let l = Loc {
                file: file.clone(),
                line,
                col,
            };
            self.diags.err(
                &l,
                "file contains a NUL byte (binary data?)",
                Some("tree files are YAML text".into()),
            );
            return;
        }
        let parsed = if is_xml(&file, text) {
            match self.xml(text, &file, top) {
                Some(r) => Ok(Some(r)),
                None => return,
            }
        } else {
            yaml::parse(text)
        };
        let root = match parsed {
            Ok(Some(r)) => r,
            Ok(None) => {
                self.diags.err(
                    &start(&file),
                    "file is empty: no tree defined",
                    Some("start with `trees:` and a tree, see docs/tree-authoring.md".into()),
                );
                return;
            }
            Err(e) => {
                let l = Loc {
                    file: file.clone(),
                    line: e.line.max(1),
                    col: e.col.max(1),
                };
                self.diags
                    .err(&l, format!("invalid YAML: {}", e.message), None);
                return;
            }
        };
        let YKind::Map(entries) = &root.kind else {
            self.diags.err(
                &loc(&file, &root),
                format!(
                    "a tree file is a mapping (with `trees:`), found {}",
                    root.describe()
                ),
                None,
            );
            return;
        };
        let has_top_key = entries
            .iter()
            .any(|(k, _)| k.scalar().is_some_and(|s| TOP_KEYS.contains(&s)));
        if !has_top_key {
            // The whole document is one node: the main tree, named `main`.
            if top {
                self.lib.trees.push(TreeDef {
                    name: "main".into(),
                    loc: loc(&file, &root),
                    file: file.clone(),
                    root: root.clone(),
                });
            } else {
                self.diags.err(
                    &loc(&file, &root),
                    "an included file must define `trees:`",
                    None,
                );
            }
            return;
        }
        let mut seen_keys: Vec<&str> = Vec::new();
        for (k, v) in entries {
            let Some(key) = k.scalar() else {
                self.diags
                    .err(&loc(&file, k), "top-level keys are names", None);
                continue;
            };
            if seen_keys.contains(&key) {
                self.diags
                    .err(&loc(&file, k), format!("`{key}` appears twice"), None);
                continue;
            }
            seen_keys.push(key);
            match key {
                "include" => self.includes(v, &file, dir.as_deref(), depth),
                "main_tree" | "blackboard" if !top => {
                    self.diags.err(&loc(&file, k), format!("`{key}` may be set only in the file given to the loader, not in an included file"), None)
                }
                "main_tree" => match v.scalar() {
                    Some(s) if !v.is_null() => self.lib.main_tree = Some((s.to_string(), loc(&file, v))),
                    _ => self.diags.err(&loc(&file, v), format!("`main_tree` is a tree name, found {}", v.describe()), None),
                },
                "blackboard" => match &v.kind {
                    YKind::Map(m) => {
                        for (bk, bv) in m {
                            match bk.scalar() {
                                Some(name) => self.lib.blackboard.push((name.to_string(), bv.clone(), file.clone())),
                                None => self.diags.err(&loc(&file, bk), "blackboard keys are names", None),
                            }
                        }
                    }
                    _ if v.is_null() => {}
                    _ => self.diags.err(&loc(&file, v), format!("`blackboard` maps keys to initial values, found {}", v.describe()), None),
                },
                "trees" => self.trees(v, &file),
                other => {
                    let hint = closest(other, TOP_KEYS).map(|c| format!("did you mean `{c}`?"));
                    self.diags.err(&loc(&file, k), format!("unknown top-level key `{other}` (known: include, main_tree, blackboard, trees)"), hint);
                }
            }
        }
    }

    fn includes(&mut self, v: &YNode, file: &Rc<str>, dir: Option<&Path>, depth: usize) {
        let items: Vec<&YNode> = match &v.kind {
            YKind::Seq(s) => s.iter().collect(),
            YKind::Scalar { .. } if !v.is_null() => vec![v],
            _ => {
                self.diags.err(
                    &loc(file, v),
                    format!(
                        "`include` is a path or a list of paths, found {}",
                        v.describe()
                    ),
                    None,
                );
                return;
            }
        };
        for it in items {
            let here = loc(file, it);
            let Some(rel) = it.scalar().filter(|_| !it.is_null()) else {
                self.diags.err(
                    &here,
                    format!("an include is a path, found {}", it.describe()),
                    None,
                );
                continue;
            };
            if depth >= MAX_INCLUDE_DEPTH {
                self.diags.err(
                    &here,
                    format!(
                        "includes nested deeper than {MAX_INCLUDE_DEPTH} files (an include cycle?)"
                    ),
                    None,
                );
                continue;
            }
            let path = match dir {
                Some(d) => d.join(rel),
                None => PathBuf::from(rel),
            };
            let canon = std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone());
            if self.in_chain(&canon, file) {
                self.diags.err(
                    &here,
                    format!("include cycle: `{rel}` includes this file again"),
                    None,
                );
                continue;
            }
            self.read_file(&path, Some(&here), depth + 1);
        }
    }

    fn in_chain(&self, canon: &Path, file: &Rc<str>) -> bool {
        std::fs::canonicalize(&**file).is_ok_and(|f| f == canon)
    }

    fn trees(&mut self, v: &YNode, file: &Rc<str>) {
        let YKind::Map(m) = &v.kind else {
            self.diags.err(
                &loc(file, v),
                format!(
                    "`trees` maps tree names to root nodes, found {}",
                    v.describe()
                ),
                None,
            );
            return;
        };
        for (k, node) in m {
            let Some(name) = k.scalar().filter(|_| !k.is_null()) else {
                self.diags
                    .err(&loc(file, k), "tree names are strings", None);
                continue;
            };
            if let Some(prev) = self.lib.trees.iter().find(|t| t.name == name) {
                let msg = format!("tree `{name}` is already defined at {}", prev.loc);
                self.diags.err(
                    &loc(file, k),
                    msg,
                    Some("tree names are unique across a file and its includes".into()),
                );
                continue;
            }
            self.lib.trees.push(TreeDef {
                name: name.to_string(),
                loc: loc(file, k),
                file: file.clone(),
                root: node.clone(),
            });
        }
    }
}
