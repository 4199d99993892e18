//! From located YAML to a checked node description (one per tree definition): node types,
//! children counts, port names, literal types. Blackboard flow is checked later, per instance.

use std::rc::Rc;

use super::diag::{Diags, Loc};
use super::document::loc;
use super::literal::{KeyRef, infer, is_same_name, key_ref, key_ref_named, literal};
use super::scripts::{self, Attrs, ScriptSrc};
use super::yaml::{YKind, YNode};
use crate::builtins::{self, BuiltinSpec, ChildCount};
use crate::names::{closest, to_snake_case};
use crate::ports::{PortDefault, PortDir, PortSpec};
use crate::registry::Registry;
use crate::value::{PortType, Value};

/// A port's value in a definition.
#[derive(Clone, Debug)]
pub(crate) enum PortVal {
    Literal(Value),
    Ref(KeyRef),
}

/// One resolved port: its value, the type used for blackboard checks, and where it was written.
#[derive(Clone, Debug)]
pub(crate) struct DPort {
    pub(crate) val: PortVal,
    pub(crate) dir: PortDir,
    /// The type the node reads or writes through this port (for key-type checks).
    pub(crate) ty: PortType,
    pub(crate) loc: Loc,
}

/// What a definition node is.
#[derive(Clone, Debug)]
pub(crate) enum What {
    Builtin(&'static BuiltinSpec),
    Leaf(usize),
    SubTree {
        tree: String,
        tree_loc: Loc,
        remap: Vec<(String, PortVal, Loc)>,
        /// `_autoremap: true`.
        autoremap: bool,
    },
    /// A state machine (`load/fsm.rs`); its children are the states' children, in order.
    StateMachine(Rc<super::fsm::FsmDef>),
    /// Broken node: already reported; instantiated as a failing leaf only to keep checking.
    Invalid,
}

/// A checked node of a tree definition.
#[derive(Clone, Debug)]
pub(crate) struct DNode {
    pub(crate) type_name: Rc<str>,
    pub(crate) name: Option<Rc<str>>,
    pub(crate) loc: Loc,
    pub(crate) what: What,
    /// Ports in declaration order (registered leaves and built-ins).
    pub(crate) ports: Vec<DPort>,
    pub(crate) children: Vec<DNode>,
    /// The script of `script`, `script_condition` (`code`) and `precondition` (`if`).
    pub(crate) script: Option<ScriptSrc>,
    /// Pre/post-condition attributes, if any.
    pub(crate) attrs: Option<Box<Attrs>>,
}

pub(crate) struct Compiler<'a, C> {
    pub(crate) registry: &'a Registry<C>,
    pub(crate) diags: &'a mut Diags,
    pub(crate) file: Rc<str>,
}

const STRUCT_KEYS: [&str; 3] = ["name", "children", "child"];

impl<C: 'static> Compiler<'_, C> {
    pub(super) fn l(&self, n: &YNode) -> Loc {
        loc(&self.file, n)
    }

    fn invalid(&self, n: &YNode, ty: &str) -> DNode {
        DNode {
            type_name: Rc::from(ty),
            name: None,
            loc: self.l(n),
            what: What::Invalid,
            ports: vec![],
            children: vec![],
            script: None,
            attrs: None,
        }
    }

    fn unknown_type(&mut self, n: &YNode, ty: &str) {
        let names = self.registry.all_names();
        let hint = match closest(ty, names.iter().copied()) {
            Some(c) if to_snake_case(ty) == c => {
                Some(format!("did you mean `{c}`? node types are snake_case"))
            }
            Some(c) => Some(format!("did you mean `{c}`?")),
            None => Some("`bt-run --list-nodes` lists every node type".into()),
        };
        self.diags
            .err(&self.l(n), format!("unknown node type `{ty}`"), hint);
    }

    /// Compiles one node: `type`, `{type: body}`.
    pub(crate) fn node(&mut self, n: &YNode, depth: usize) -> DNode {
        let (ty_node, body): (&YNode, Option<&YNode>) = match &n.kind {
            YKind::Scalar { .. } if !n.is_null() => (n, None),
            YKind::Map(m) if m.len() == 1 => (&m[0].0, Some(&m[0].1)),
            YKind::Map(m) if !m.is_empty() => {
                let types: Vec<&str> = m
                    .iter()
                    .filter_map(|(k, _)| k.scalar())
                    .filter(|k| !STRUCT_KEYS.contains(k))
                    .collect();
                self.diags.err(
                    &self.l(n),
                    format!("a node is a mapping with exactly one key, its type; found {} keys ({})", m.len(), types.join(", ")),
                    Some("write `- sequence: {name: x, children: [...]}`: `name`, ports and children go inside".into()),
                );
                return self.invalid(n, "?");
            }
            _ => {
                self.diags.err(
                    &self.l(n),
                    format!(
                        "expected a node (`type` or `type: {{...}}`), found {}",
                        n.describe()
                    ),
                    None,
                );
                return self.invalid(n, "?");
            }
        };
        let Some(ty) = ty_node.scalar().filter(|_| !ty_node.is_null()) else {
            self.diags
                .err(&self.l(ty_node), "a node type is a name", None);
            return self.invalid(n, "?");
        };
        if ty == "subtree" {
            return self.subtree(n, ty_node, body);
        }
        if ty == "state_machine" {
            return self.state_machine(n, ty_node, body, depth);
        }
        let (what, specs, children_rule): (What, Vec<PortSpec>, ChildCount) =
            if let Some(b) = builtins::find(ty) {
                (What::Builtin(b), (b.ports)(), b.children)
            } else if let Some(i) = self.registry.index_of(ty) {
                (
                    What::Leaf(i),
                    self.registry.entries[i].0.ports.clone(),
                    ChildCount::None,
                )
            } else {
                self.unknown_type(ty_node, ty);
                return self.invalid(n, ty);
            };
        // Split the body into name, children and ports.
        let mut name = None;
        let mut attrs = None;
        let mut child_nodes: Vec<&YNode> = Vec::new();
        let mut port_nodes: Vec<(&str, &YNode, &YNode)> = Vec::new();
        match body.map(|b| &b.kind) {
            None => {}
            Some(_) if body.is_some_and(YNode::is_null) => {}
            Some(YKind::Seq(items)) => {
                child_nodes.extend(items.iter());
            }
            Some(YKind::Map(m)) => {
                let mut seen: Vec<&str> = Vec::new();
                for (k, v) in m {
                    let Some(key) = k.scalar() else {
                        self.diags.err(&self.l(k), "port names are strings", None);
                        continue;
                    };
                    if seen.contains(&key) {
                        self.diags
                            .err(&self.l(k), format!("`{key}` is given twice"), None);
                        continue;
                    }
                    seen.push(key);
                    match key {
                        "name" => match v.scalar().filter(|_| !v.is_null()) {
                            Some(s) if !s.contains('/') => name = Some(Rc::from(s)),
                            _ => self.diags.err(
                                &self.l(v),
                                format!("`name` is a string without `/`, found {}", v.describe()),
                                None,
                            ),
                        },
                        "children" => match &v.kind {
                            YKind::Seq(items) => child_nodes.extend(items.iter()),
                            _ => self.diags.err(
                                &self.l(v),
                                format!("`children` is a list of nodes, found {}", v.describe()),
                                None,
                            ),
                        },
                        "child" => {
                            child_nodes.push(v);
                        }
                        _ if scripts::attribute(self.diags, &self.file, &mut attrs, k, key, v) => {}
                        _ => port_nodes.push((key, k, v)),
                    }
                }
            }
            Some(YKind::Scalar { .. }) => {
                let b = body.unwrap_or(n);
                self.diags.err(&self.l(b), format!("the body of `{ty}` is a mapping of ports (or a list of children), found {}", b.describe()), None);
            }
        }
        // Children count.
        let nch = child_nodes.len();
        let ok = match children_rule {
            ChildCount::None => nch == 0,
            ChildCount::One => nch == 1,
            ChildCount::AtLeastOne => nch >= 1,
            ChildCount::AtLeastTwo => nch >= 2,
            ChildCount::TwoOrThree => nch == 2 || nch == 3,
            ChildCount::CasesPlusOne => nch >= 1,
        };
        if !ok {
            let hint = match children_rule {
                ChildCount::One => Some(format!(
                    "wrap several children in a sequence: `{ty}: {{child: {{sequence: [...]}}}}`"
                )),
                ChildCount::None => Some(format!("`{ty}` is a leaf")),
                ChildCount::AtLeastTwo => {
                    Some("the try children come first, the last child is the catch child".into())
                }
                _ => None,
            };
            self.diags.err(
                &self.l(n),
                format!("`{ty}` takes {}, found {nch}", children_rule.describe()),
                hint,
            );
        }
        let mut children = Vec::new();
        if depth >= super::yaml::MAX_DEPTH {
            self.diags.err(&self.l(n), "tree nested too deeply", None);
        } else {
            for c in child_nodes {
                children.push(self.node(c, depth + 1));
            }
        }
        let ports = self.ports(ty, n, &specs, &port_nodes);
        let mut d = DNode {
            type_name: Rc::from(ty),
            name,
            loc: self.l(n),
            what,
            ports,
            children,
            script: None,
            attrs,
        };
        self.builtin_rules(&mut d, &port_nodes);
        self.script_port(&mut d, &port_nodes);
        d
    }

    /// Resolves ports against their specs: unknown, missing, literal types, directions.
    fn ports(
        &mut self,
        ty: &str,
        n: &YNode,
        specs: &[PortSpec],
        given: &[(&str, &YNode, &YNode)],
    ) -> Vec<DPort> {
        for (key, k, _) in given {
            if !specs.iter().any(|s| s.name == *key) {
                let mut names: Vec<&str> = specs.iter().map(|s| s.name).collect();
                names.extend(STRUCT_KEYS);
                let hint = match closest(key, names.iter().copied()) {
                    Some(c) => Some(format!("did you mean `{c}`?")),
                    None if specs.is_empty() => Some(format!("`{ty}` has no ports")),
                    None => Some(format!(
                        "ports of `{ty}`: {}",
                        specs.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
                    )),
                };
                self.diags
                    .err(&self.l(k), format!("`{ty}` has no port `{key}`"), hint);
            }
        }
        let mut out = Vec::new();
        for s in specs {
            let given = given.iter().find(|(k, _, _)| *k == s.name);
            let (val, at) = match given {
                None => match &s.default {
                    PortDefault::Required => {
                        self.diags.err(
                            &self.l(n),
                            format!(
                                "`{ty}` needs port `{}` ({}: {})",
                                s.name,
                                s.ty.name(),
                                s.doc
                            ),
                            None,
                        );
                        continue;
                    }
                    PortDefault::Value(v) => (PortVal::Literal(v.clone()), self.l(n)),
                    PortDefault::Key(k) => (
                        PortVal::Ref(KeyRef {
                            key: k.to_string(),
                            root: false,
                        }),
                        self.l(n),
                    ),
                },
                Some((_, _, v)) => {
                    let at = self.l(v);
                    match key_ref(v) {
                        Err(e) => {
                            self.diags.err(&at, e, None);
                            continue;
                        }
                        Ok(Some(r)) => (PortVal::Ref(r), at),
                        Ok(None) if s.dir != PortDir::In => {
                            self.diags.err(
                                &at,
                                format!("port `{}` of `{ty}` is an {} port: it takes a blackboard key, found {}", s.name, s.dir.name(), v.describe()),
                                Some(format!("write `{}: \"{{some_key}}\"`", s.name)),
                            );
                            continue;
                        }
                        Ok(None) => match literal(v, s.ty) {
                            Ok(x) => (PortVal::Literal(x), at),
                            Err(e) => {
                                self.diags.err(
                                    &at,
                                    format!("port `{}` of `{ty}`: {e}", s.name),
                                    None,
                                );
                                continue;
                            }
                        },
                    }
                }
            };
            out.push(DPort {
                val,
                dir: s.dir,
                ty: s.ty,
                loc: at,
            });
        }
        out
    }

    fn subtree(&mut self, n: &YNode, ty_node: &YNode, body: Option<&YNode>) -> DNode {
        let Some(YNode {
            kind: YKind::Map(m),
            ..
        }) = body
        else {
            self.diags.err(
                &self.l(ty_node),
                "`subtree` needs `tree: NAME` (and optionally `ports:`, `name:`)",
                None,
            );
            return self.invalid(n, "subtree");
        };
        let mut tree = None;
        let mut name = None;
        let mut attrs = None;
        let mut remap = Vec::new();
        let mut autoremap = false;
        for (k, v) in m {
            match k.scalar() {
                Some("_autoremap") => match v.as_bool() {
                    Some(b) => autoremap = b,
                    None => self.diags.err(
                        &self.l(v),
                        format!("`_autoremap` is true or false, found {}", v.describe()),
                        Some("`_autoremap: true` maps every key of the subtree not under `ports:` to the parent's key of the same name".into()),
                    ),
                },
                Some("tree") => match v.scalar().filter(|_| !v.is_null()) {
                    Some(t) => tree = Some((t.to_string(), self.l(v))),
                    None => self.diags.err(
                        &self.l(v),
                        format!("`tree` is a tree name, found {}", v.describe()),
                        None,
                    ),
                },
                Some("name") => name = v.scalar().map(Rc::from),
                Some("ports") => match &v.kind {
                    YKind::Map(pm) => {
                        for (pk, pv) in pm {
                            let Some(inner) = pk.scalar() else {
                                self.diags
                                    .err(&self.l(pk), "remapped ports are key names", None);
                                continue;
                            };
                            let val = if is_same_name(pv) {
                                // `{=}`: the parent's key of the same name.
                                match key_ref_named(inner) {
                                    Ok(r) => PortVal::Ref(r),
                                    Err(e) => {
                                        self.diags.err(&self.l(pk), e, None);
                                        continue;
                                    }
                                }
                            } else {
                                match key_ref(pv) {
                                Err(e) => {
                                    self.diags.err(&self.l(pv), e, None);
                                    continue;
                                }
                                Ok(Some(r)) => PortVal::Ref(r),
                                Ok(None) => match infer(pv) {
                                    Ok(x) => PortVal::Literal(x),
                                    Err(e) => {
                                        self.diags.err(
                                            &self.l(pv),
                                            format!("subtree port `{inner}`: {e}"),
                                            None,
                                        );
                                        continue;
                                    }
                                },
                                }
                            };
                            remap.push((inner.to_string(), val, self.l(pk)));
                        }
                    }
                    _ if v.is_null() => {}
                    _ => self.diags.err(
                        &self.l(v),
                        format!(
                            "`ports` maps subtree keys to \"{{key}}\" or literals, found {}",
                            v.describe()
                        ),
                        None,
                    ),
                },
                // A misspelt `_autoremap` is reported as a subtree field, not as an attribute.
                Some(other)
                    if !is_autoremap_typo(other)
                        && scripts::attribute(self.diags, &self.file, &mut attrs, k, other, v) => {}
                Some(other) => {
                    let hint = closest(other, ["tree", "name", "ports", "_autoremap"])
                        .map(|c| format!("did you mean `{c}`?"));
                    self.diags.err(
                        &self.l(k),
                        format!("`subtree` has no field `{other}` (fields: tree, name, ports, _autoremap)"),
                        hint.or(Some("remapped keys go under `ports:`".into())),
                    );
                }
                None => self.diags.err(&self.l(k), "subtree fields are names", None),
            }
        }
        let Some((tree, tree_loc)) = tree else {
            self.diags
                .err(&self.l(ty_node), "`subtree` needs `tree: NAME`", None);
            return self.invalid(n, "subtree");
        };
        DNode {
            type_name: Rc::from("subtree"),
            name,
            loc: self.l(n),
            what: What::SubTree {
                tree,
                tree_loc,
                remap,
                autoremap,
            },
            ports: vec![],
            children: vec![],
            script: None,
            attrs,
        }
    }
}

impl<C: 'static> Compiler<'_, C> {
    /// Parses the script port of `script`, `script_condition` (`code`) and `precondition`
    /// (`if`): a literal written in the tree.
    fn script_port(&mut self, d: &mut DNode, given: &[(&str, &YNode, &YNode)]) {
        let What::Builtin(b) = d.what else { return };
        let port = match b.name {
            "script" | "script_condition" => "code",
            "precondition" => "if",
            _ => return,
        };
        let Some((_, _, v)) = given.iter().find(|(k, _, _)| *k == port) else {
            d.what = What::Invalid;
            return;
        };
        if matches!(key_ref(v), Ok(Some(_))) {
            self.diags.err(
                &self.l(v),
                format!(
                    "`{port}` of `{}` is a script written in the tree, not a `{{key}}`",
                    b.name
                ),
                Some("scripts read keys by name: `code: \"x > 3\"`".into()),
            );
            d.what = What::Invalid;
            return;
        }
        match scripts::parse_scalar(
            self.diags,
            &self.file,
            v,
            &format!("`{port}` of `{}`", b.name),
        ) {
            Some(s) => d.script = Some(s),
            None => d.what = What::Invalid,
        }
    }
}

/// `_name` closer to `_autoremap` than to any attribute (`_autoremp`, `_autoRemap`).
fn is_autoremap_typo(key: &str) -> bool {
    key.starts_with('_')
        && key != "_autoremap"
        && closest(key, scripts::ATTRIBUTES.into_iter().chain(["_autoremap"])) == Some("_autoremap")
}
