//! Loading trees from YAML: files and includes, node checks, subtree recursion (petgraph),
//! instantiation and blackboard-flow checks. All errors are collected and returned together.
//!
//! Positions come from a located YAML layer over `saphyr-parser`'s event stream (see
//! `yaml.rs`): every node keeps its line and column, so every semantic error is located.

mod builtin_rules;
pub(crate) mod compile;
pub mod diag;
pub(crate) mod document;
pub(crate) mod fsm;
pub(crate) mod instantiate;
pub(crate) mod literal;
pub(crate) mod script_flow;
pub(crate) mod scripts;
pub(crate) mod xml_dom;
pub(crate) mod xml_in;
mod xml_model;
pub(crate) mod xml_names;
pub(crate) mod xml_out;
mod xml_values;
pub(crate) mod yaml;

use std::collections::{HashMap, VecDeque};
use std::path::Path;
use std::rc::Rc;

use petgraph::graph::{DiGraph, NodeIndex};

use compile::{Compiler, DNode, What};
use diag::{Diags, LoadError, Loc};
use document::{Library, Reader};
use instantiate::Instantiator;
use literal::infer;

use crate::names::closest;
use crate::registry::Registry;
use crate::tree::Tree;

/// Loads trees against a registry of leaves.
#[derive(Debug)]
pub struct Loader<'r, C> {
    registry: &'r Registry<C>,
}

impl<C> std::fmt::Debug for Registry<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list()
            .entries(self.entries.iter().map(|(l, _)| l.name))
            .finish()
    }
}

impl<'r, C: 'static> Loader<'r, C> {
    /// A loader for trees built from the built-ins and `registry`'s leaves.
    pub fn new(registry: &'r Registry<C>) -> Self {
        Loader { registry }
    }

    /// Loads, checks and instantiates the main tree of the file at `path` (YAML, or
    /// BehaviorTree.CPP v4 XML when the file ends in `.xml` or starts with `<`).
    pub fn load_file(&self, path: &Path) -> Result<Tree<C>, LoadError> {
        self.file(path, false).map(|(t, _)| t)
    }

    /// Loads and checks the file at `path` like [`Loader::load_file`], and returns its trees
    /// as BehaviorTree.CPP v4 XML (with a `TreeNodesModel` of the haul nodes it uses).
    pub fn file_to_xml(&self, path: &Path) -> Result<String, LoadError> {
        self.file(path, true).map(|(_, x)| x.unwrap_or_default())
    }

    /// Like [`Loader::file_to_xml`], for text labelled `file_name`.
    pub fn str_to_xml(&self, text: &str, file_name: &str) -> Result<String, LoadError> {
        self.bytes(text.as_bytes(), file_name, true)
            .map(|(_, x)| x.unwrap_or_default())
    }

    fn file(&self, path: &Path, xml: bool) -> Result<(Tree<C>, Option<String>), LoadError> {
        let mut diags = Diags::default();
        let lib = {
            let mut r = Reader::new(&mut diags, self.registry.leaves().collect());
            r.read_file(path, None, 0);
            r.lib
        };
        self.finish(lib, diags, &Rc::from(path.display().to_string()), xml)
    }

    /// Loads from text; `file_name` labels locations, and `include:` paths resolve relative to
    /// its directory.
    pub fn load_str(&self, text: &str, file_name: &str) -> Result<Tree<C>, LoadError> {
        self.load_bytes(text.as_bytes(), file_name)
    }

    /// Like [`Loader::load_str`], for bytes that may not be UTF-8.
    pub fn load_bytes(&self, bytes: &[u8], file_name: &str) -> Result<Tree<C>, LoadError> {
        self.bytes(bytes, file_name, false).map(|(t, _)| t)
    }

    fn bytes(
        &self,
        bytes: &[u8],
        file_name: &str,
        xml: bool,
    ) -> Result<(Tree<C>, Option<String>), LoadError> {
        let mut diags = Diags::default();
        let file: Rc<str> = Rc::from(file_name);
        let lib = {
            let mut r = Reader::new(&mut diags, self.registry.leaves().collect());
            let dir = Path::new(file_name).parent().map(Path::to_path_buf);
            r.read_bytes(bytes, file.clone(), dir, true, 0);
            r.lib
        };
        self.finish(lib, diags, &file, xml)
    }

    fn finish(
        &self,
        lib: Library,
        mut diags: Diags,
        file: &Rc<str>,
        xml: bool,
    ) -> Result<(Tree<C>, Option<String>), LoadError> {
        let top = lib.top.clone().unwrap_or(Loc {
            file: file.clone(),
            line: 1,
            col: 1,
        });
        // Compile every definition, reachable or not.
        let mut defs: HashMap<String, DNode> = HashMap::new();
        let mut order: Vec<(String, Loc)> = Vec::new();
        for t in &lib.trees {
            let mut c = Compiler {
                registry: self.registry,
                diags: &mut diags,
                file: t.file.clone(),
            };
            let d = c.node(&t.root, 0);
            order.push((t.name.clone(), t.loc.clone()));
            defs.insert(t.name.clone(), d);
        }
        let recursive = self.check_subtrees(&defs, &order, &mut diags);
        let main = match &lib.main_tree {
            Some((name, at)) => {
                if !defs.contains_key(name) {
                    let hint = closest(name, order.iter().map(|(n, _)| n.as_str()))
                        .map(|c| format!("did you mean `{c}`?"));
                    diags.err(at, format!("main_tree `{name}` is not defined"), hint);
                    None
                } else {
                    Some(name.clone())
                }
            }
            None if order.len() == 1 => Some(order[0].0.clone()),
            None if order.is_empty() => {
                if diags.is_empty() {
                    diags.err(
                        &top,
                        "no tree is defined",
                        Some("add `trees: {Main: ...}`".into()),
                    );
                }
                None
            }
            None => {
                let names: Vec<&str> = order.iter().map(|(n, _)| n.as_str()).collect();
                diags.err(
                    &top,
                    format!(
                        "{} trees are defined but no `main_tree` says which to run",
                        names.len()
                    ),
                    Some(format!("add `main_tree: {}`", names[0])),
                );
                None
            }
        };
        let mut initial: Vec<(String, crate::value::Value)> = Vec::new();
        let tree = match &main {
            Some(name) if !recursive => {
                let mut inst = Instantiator::new(self.registry, &defs, &mut diags);
                for (k, v, f) in &lib.blackboard {
                    let at = document::loc(f, v);
                    match infer(v) {
                        Ok(x) => {
                            initial.push((k.clone(), x.clone()));
                            inst.initial(k, x, at)
                        }
                        Err(e) => inst
                            .diags
                            .err(&at, format!("initial value of `{k}`: {e}"), None),
                    }
                }
                let root = &defs[name];
                let seg = root.name.clone().unwrap_or_else(|| root.type_name.clone());
                inst.build(root, 0, Rc::from(format!("{name}/{seg}")), 0);
                inst.finish()
            }
            _ => None,
        };
        match tree {
            Some(t) if diags.is_empty() => {
                let text = xml.then(|| {
                    let trees: Vec<(&str, &DNode)> =
                        order.iter().map(|(n, _)| (n.as_str(), &defs[n])).collect();
                    xml_out::write(
                        self.registry,
                        &trees,
                        main.as_deref().unwrap_or_default(),
                        &initial,
                    )
                });
                Ok((t, text))
            }
            _ => {
                if diags.is_empty() {
                    diags.err(&top, "the tree could not be built", None);
                }
                Err(diags.into_error())
            }
        }
    }

    /// Unknown subtree names, and recursion (strongly connected components of the
    /// tree -> subtree graph). Returns true if there is recursion.
    fn check_subtrees(
        &self,
        defs: &HashMap<String, DNode>,
        order: &[(String, Loc)],
        diags: &mut Diags,
    ) -> bool {
        let mut g: DiGraph<&str, Loc> = DiGraph::new();
        let idx: HashMap<&str, NodeIndex> = order
            .iter()
            .map(|(n, _)| (n.as_str(), g.add_node(n.as_str())))
            .collect();
        fn walk<'d>(d: &'d DNode, out: &mut Vec<(&'d str, &'d Loc)>) {
            if let What::SubTree { tree, tree_loc, .. } = &d.what {
                out.push((tree, tree_loc));
            }
            for c in &d.children {
                walk(c, out);
            }
        }
        for (name, _) in order {
            let mut refs = Vec::new();
            walk(&defs[name], &mut refs);
            for (t, at) in refs {
                match idx.get(t) {
                    Some(&to) => {
                        g.add_edge(idx[name.as_str()], to, at.clone());
                    }
                    None => {
                        let hint = closest(t, order.iter().map(|(n, _)| n.as_str()))
                            .map(|c| format!("did you mean `{c}`?"));
                        diags.err(
                            at,
                            format!("subtree `{t}` is not defined"),
                            hint.or(Some(
                                "define it under `trees:` here or in an included file".into(),
                            )),
                        );
                    }
                }
            }
        }
        let mut recursive = false;
        for scc in petgraph::algo::tarjan_scc(&g) {
            let cyclic = scc.len() > 1 || g.find_edge(scc[0], scc[0]).is_some();
            if !cyclic {
                continue;
            }
            recursive = true;
            for e in g.edge_indices() {
                let (a, b) = g.edge_endpoints(e).expect("edge exists");
                if !(scc.contains(&a) && scc.contains(&b)) {
                    continue;
                }
                // Shortest way back from b to a, for the message.
                let mut prev: HashMap<NodeIndex, NodeIndex> = HashMap::new();
                let mut q = VecDeque::from([b]);
                while let Some(x) = q.pop_front() {
                    if x == a {
                        break;
                    }
                    for y in g.neighbors(x) {
                        if scc.contains(&y) && y != b && !prev.contains_key(&y) {
                            prev.insert(y, x);
                            q.push_back(y);
                        }
                    }
                }
                let mut path = vec![a];
                let mut cur = a;
                while cur != b {
                    match prev.get(&cur) {
                        Some(p) => {
                            path.push(*p);
                            cur = *p;
                        }
                        None => break,
                    }
                }
                path.push(a);
                path.reverse();
                let chain: Vec<String> = path.iter().map(|i| format!("`{}`", g[*i])).collect();
                diags.err(
                    &g[e],
                    format!("subtree recursion: {}", chain.join(" -> ")),
                    Some(
                        "a tree may not contain itself, directly or through other subtrees".into(),
                    ),
                );
            }
        }
        recursive
    }
}
