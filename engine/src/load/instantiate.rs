//! From checked definitions to a runnable [`Tree`]: subtree instances expanded, every `{key}`
//! resolved to a blackboard slot through its scope, and the blackboard flow checked (types
//! agree between writers and readers; nothing is read that nobody writes).

use std::collections::{HashMap, HashSet};
use std::rc::Rc;

use super::compile::{DNode, DPort, PortVal, What};
use super::diag::{Diags, Loc};
use super::literal::KeyRef;
use super::script_flow::{Pending, pass1, pass2, stored_types};
use super::scripts::{ATTRIBUTES, FIRST_POST, ScriptSrc};
use crate::blackboard::{Blackboard, SlotId};
use crate::leaf::Leaf;
use crate::names::closest;
use crate::ports::{Binding, PortDir, PortIndex};
use crate::registry::Registry;
use crate::script::Resolved;
use crate::status::Status;
use crate::trace::TraceBuffer;
use crate::tree::{Conds, Kind, NO_CONDS, Node, NodeMeta, Tree};
use crate::value::{PortType, Value};

mod builtin_kind;
mod fsm_states;

/// Most nodes in one instantiated tree (subtrees expanded).
pub(crate) const MAX_NODES: usize = 100_000;
/// Deepest instantiated tree (ticking recurses once per level).
pub(crate) const MAX_TREE_DEPTH: u32 = 400;

#[derive(Default)]
struct Usage {
    writers: Vec<(PortType, Loc, Option<Value>)>,
    readers: Vec<(PortType, Loc)>,
}

struct Scope {
    prefix: String,
    keys: HashMap<String, SlotId>,
    used: HashSet<String>,
    /// `_autoremap: true`: keys not remapped (and not starting with `_`) are the parent
    /// scope's keys of the same name.
    autoremap_to: Option<usize>,
}

pub(crate) struct Instantiator<'a, C> {
    pub(crate) registry: &'a Registry<C>,
    pub(crate) defs: &'a HashMap<String, DNode>,
    pub(crate) diags: &'a mut Diags,
    nodes: Vec<Node>,
    meta: Vec<NodeMeta>,
    children: Vec<Vec<u32>>,
    leaves: Vec<Box<dyn Leaf<C>>>,
    leaf_bindings: Vec<Box<[Binding]>>,
    bb: Blackboard,
    usage: Vec<Usage>,
    scopes: Vec<Scope>,
    too_big: bool,
    /// Scripts after pass 1, in program-index order.
    pending: Vec<Pending>,
    /// Script writes with `=` / `op=`: the key must be created by something else.
    existing: Vec<(SlotId, Loc, &'static str)>,
    conds: Vec<Conds>,
}

impl<'a, C: 'static> Instantiator<'a, C> {
    pub(crate) fn new(
        registry: &'a Registry<C>,
        defs: &'a HashMap<String, DNode>,
        diags: &'a mut Diags,
    ) -> Self {
        Instantiator {
            registry,
            defs,
            diags,
            nodes: vec![],
            meta: vec![],
            children: vec![],
            leaves: vec![],
            leaf_bindings: vec![],
            bb: Blackboard::default(),
            usage: vec![],
            scopes: vec![Scope {
                prefix: String::new(),
                keys: HashMap::new(),
                used: HashSet::new(),
                autoremap_to: None,
            }],
            too_big: false,
            pending: vec![],
            existing: vec![],
            conds: vec![],
        }
    }

    /// Pass 1 of a script of a node in `scope`: its names resolved, its reads and writes added
    /// to the flow checks. Returns its program index.
    fn script(&mut self, scope: usize, src: &ScriptSrc, cond: bool, what: String) -> u32 {
        let registry = self.registry;
        let (names, facts) = pass1(src, &mut |name, root| match registry.script_enum(name) {
            Some(v) => Resolved::Enum(v),
            None => Resolved::Slot(self.slot(if root { 0 } else { scope }, name)),
        });
        for (s, at) in facts.reads {
            self.usage[s.0 as usize].readers.push((PortType::Any, at));
        }
        let mut writers = Vec::with_capacity(facts.writes.len());
        for (s, ty, at, lit) in facts.writes {
            let w = &mut self.usage[s.0 as usize].writers;
            writers.push((s, w.len()));
            w.push((ty, at, lit));
        }
        self.existing.extend(facts.existing);
        self.pending.push(Pending {
            src: src.clone(),
            names,
            cond,
            what,
            writers,
        });
        (self.pending.len() - 1) as u32
    }

    fn slot(&mut self, scope: usize, key: &str) -> SlotId {
        self.scopes[scope].used.insert(key.to_string());
        if let Some(s) = self.scopes[scope].keys.get(key) {
            return *s;
        }
        // BehaviorTree.CPP's auto-remapping skips private keys (`_name`).
        if let Some(parent) = self.scopes[scope].autoremap_to
            && !key.starts_with('_')
        {
            let s = self.slot(parent, key);
            self.scopes[scope].keys.insert(key.to_string(), s);
            return s;
        }
        self.local_slot(scope, key)
    }

    /// A new slot private to `scope` (never auto-remapped).
    fn local_slot(&mut self, scope: usize, key: &str) -> SlotId {
        self.scopes[scope].used.insert(key.to_string());
        let prefix = &self.scopes[scope].prefix;
        let name: Rc<str> = if prefix.is_empty() {
            Rc::from(key)
        } else {
            Rc::from(format!("{prefix}/{key}"))
        };
        let s = self.bb.add_slot(name, PortType::Any, None);
        self.usage.push(Usage::default());
        self.scopes[scope].keys.insert(key.to_string(), s);
        s
    }

    fn resolve(&mut self, scope: usize, r: &KeyRef) -> SlotId {
        self.slot(if r.root { 0 } else { scope }, &r.key)
    }

    /// Sets the main tree's initial blackboard values.
    pub(crate) fn initial(&mut self, key: &str, v: Value, at: Loc) {
        let s = self.slot(0, key);
        self.scopes[0].used.remove(key);
        self.usage[s.0 as usize]
            .writers
            .push((v.port_type(), at, Some(v.clone())));
        self.bb.set_initial(s, v);
    }

    fn bind(&mut self, scope: usize, p: &DPort, literal_written: Option<&Value>) -> Binding {
        match &p.val {
            PortVal::Literal(v) => Binding::Literal(v.clone()),
            PortVal::Ref(r) => {
                let s = self.resolve(scope, r);
                let u = &mut self.usage[s.0 as usize];
                if matches!(p.dir, PortDir::In | PortDir::InOut) {
                    u.readers.push((p.ty, p.loc.clone()));
                }
                if matches!(p.dir, PortDir::Out | PortDir::InOut) {
                    u.writers
                        .push((p.ty, p.loc.clone(), literal_written.cloned()));
                }
                Binding::Slot(s)
            }
        }
    }

    /// Instantiates `d` in `scope`; returns its node index.
    pub(crate) fn build(&mut self, d: &DNode, scope: usize, path: Rc<str>, depth: u32) -> u32 {
        let id = self.nodes.len() as u32;
        self.nodes.push(Node::new(Kind::AlwaysFailure));
        self.children.push(Vec::new());
        self.meta.push(NodeMeta {
            type_name: d.type_name.clone(),
            name: d.name.clone(),
            path: path.clone(),
            depth,
            loc: d.loc.clone(),
            tree_name: None,
        });
        if self.nodes.len() > MAX_NODES {
            if !self.too_big {
                self.too_big = true;
                self.diags.err(
                    &d.loc,
                    format!("the tree has more than {MAX_NODES} nodes once subtrees are expanded"),
                    None,
                );
            }
            return id;
        }
        if depth > MAX_TREE_DEPTH {
            self.diags.err(
                &d.loc,
                format!(
                    "the tree is deeper than {MAX_TREE_DEPTH} levels once subtrees are expanded"
                ),
                None,
            );
            return id;
        }
        let kind = match &d.what {
            What::Invalid => Kind::AlwaysFailure,
            What::StateMachine(_) => Kind::AlwaysFailure,
            What::SubTree {
                tree,
                remap,
                autoremap,
                ..
            } => {
                let Some(def) = self.defs.get(tree) else {
                    return id;
                };
                self.meta[id as usize].tree_name = Some(Rc::from(tree.as_ref()));
                let inner = self.scopes.len();
                self.scopes.push(Scope {
                    prefix: path.to_string(),
                    keys: HashMap::new(),
                    used: HashSet::new(),
                    autoremap_to: autoremap.then_some(scope),
                });
                for (k, v, at) in remap {
                    match v {
                        PortVal::Ref(r) => {
                            let s = self.resolve(scope, r);
                            self.scopes[inner].keys.insert(k.clone(), s);
                        }
                        PortVal::Literal(x) => {
                            let s = self.local_slot(inner, k);
                            self.scopes[inner].used.remove(k);
                            self.usage[s.0 as usize].writers.push((
                                x.port_type(),
                                at.clone(),
                                Some(x.clone()),
                            ));
                            self.bb.set_initial(s, x.clone());
                        }
                    }
                }
                let seg = def.name.clone().unwrap_or_else(|| def.type_name.clone());
                let child = self.build(def, inner, Rc::from(format!("{path}/{seg}")), depth + 1);
                self.children[id as usize].push(child);
                for (k, _, at) in remap {
                    if !self.scopes[inner].used.contains(k) {
                        let used: Vec<String> = self.scopes[inner].used.iter().cloned().collect();
                        let hint = closest(k, used.iter().map(String::as_str))
                            .map(|c| format!("did you mean `{c}`?"));
                        self.diags.err(at, format!("subtree `{tree}` has no port `{k}`: no node in it uses the key `{{{k}}}`"), hint);
                    }
                }
                Kind::SubTree
            }
            What::Builtin(b) => {
                let written = if b.name == "set" {
                    match &d.ports.get(1).map(|p| &p.val) {
                        Some(PortVal::Literal(v)) => Some(v.clone()),
                        _ => None,
                    }
                } else {
                    None
                };
                let binds: Vec<Binding> = d
                    .ports
                    .iter()
                    .map(|p| self.bind(scope, p, written.as_ref()))
                    .collect();
                self.builtin_kind(b.name, d, binds, scope)
            }
            What::Leaf(i) => {
                let (spec, factory) = &self.registry.entries[*i];
                if d.ports.len() != spec.ports.len() {
                    // A port was refused (reported already): bind the others anyway, so that
                    // the keys this node writes do not also read as never written.
                    for p in &d.ports {
                        self.bind(scope, p, None);
                    }
                    Kind::AlwaysFailure
                } else {
                    let binds: Vec<Binding> =
                        d.ports.iter().map(|p| self.bind(scope, p, None)).collect();
                    match factory(&PortIndex {
                        node_type: spec.name,
                        specs: &spec.ports,
                    }) {
                        Ok(leaf) => {
                            let sync = leaf.is_sync();
                            self.leaves.push(leaf);
                            self.leaf_bindings.push(binds.into_boxed_slice());
                            Kind::Leaf {
                                index: (self.leaves.len() - 1) as u32,
                                sync,
                            }
                        }
                        Err(e) => {
                            self.diags.err(
                                &d.loc,
                                format!("leaf `{}` could not be built: {e}", spec.name),
                                None,
                            );
                            Kind::AlwaysFailure
                        }
                    }
                }
            }
        };
        if let (Some(attrs), false) = (&d.attrs, matches!(d.what, What::Invalid)) {
            let mut c = [NO_CONDS; 8];
            for (i, a) in attrs.iter().enumerate() {
                if let Some(src) = a {
                    c[i] = self.script(scope, src, i < FIRST_POST, format!("`{}`", ATTRIBUTES[i]));
                }
            }
            self.conds.push(Conds(c));
            self.nodes[id as usize].conds = (self.conds.len() - 1) as u32;
        }
        let n = &mut self.nodes[id as usize];
        n.kind = kind;
        if matches!(
            n.kind,
            Kind::Switch { .. } | Kind::ReactiveSequence | Kind::ReactiveFallback
        ) {
            n.cursor = -1;
        }
        if let What::StateMachine(f) = &d.what {
            let kind = self.build_fsm(id, d, f, scope, &path, depth);
            let n = &mut self.nodes[id as usize];
            n.kind = kind;
            n.cursor = -1;
            return id;
        }
        // Children, with unique path segments among siblings.
        let segs: Vec<Rc<str>> = d
            .children
            .iter()
            .map(|c| c.name.clone().unwrap_or_else(|| c.type_name.clone()))
            .collect();
        for (i, c) in d.children.iter().enumerate() {
            let seg = if segs.iter().filter(|s| **s == segs[i]).count() > 1 {
                format!("{}[{i}]", segs[i])
            } else {
                segs[i].to_string()
            };
            let cid = self.build(c, scope, Rc::from(format!("{path}/{seg}")), depth + 1);
            self.children[id as usize].push(cid);
        }
        id
    }

    /// Types what scripts store from the types of what they read, until nothing changes: a
    /// key written only by scripts (`k := n * 2`) gets the type they store.
    fn infer_script_writes(&mut self) {
        for _round in 0..8 {
            let provisional: Vec<PortType> = self
                .usage
                .iter()
                .map(|u| {
                    u.writers
                        .iter()
                        .map(|w| w.0)
                        .find(|t| *t != PortType::Any)
                        .unwrap_or(PortType::Any)
                })
                .collect();
            let types = |s: SlotId| {
                provisional
                    .get(s.0 as usize)
                    .copied()
                    .unwrap_or(PortType::Any)
            };
            let mut changed = false;
            for p in &self.pending {
                let stored = stored_types(p, &types);
                for ((slot, i), ty) in p.writers.iter().zip(stored) {
                    let w = &mut self.usage[slot.0 as usize].writers[*i];
                    if w.0 == PortType::Any && ty != PortType::Any {
                        w.0 = ty;
                        changed = true;
                    }
                }
            }
            if !changed {
                break;
            }
        }
    }

    /// Checks the blackboard flow and, if nothing was reported, returns the tree.
    pub(crate) fn finish(mut self) -> Option<Tree<C>> {
        self.infer_script_writes();
        for (i, u) in self.usage.iter().enumerate() {
            let slot = SlotId(i as u32);
            let name = self.bb.name(slot).to_string();
            let typed: Vec<&(PortType, Loc, Option<Value>)> =
                u.writers.iter().filter(|w| w.0 != PortType::Any).collect();
            if let Some(first) = typed.first() {
                for w in &typed[1..] {
                    if !(first.0.accepts(&w.0) && w.0.accepts(&first.0)) {
                        self.diags.err(
                            &w.1,
                            format!(
                                "blackboard key `{name}` is written as {} here but as {} at {}",
                                w.0.name(),
                                first.0.name(),
                                first.1
                            ),
                            Some("one key holds one type; write `1.0` for a float".into()),
                        );
                    }
                }
            }
            for r in &u.readers {
                for w in &typed {
                    if !r.0.accepts(&w.0) {
                        self.diags.err(&r.1, format!("blackboard key `{name}` is read as {} here but written as {} at {}", r.0.name(), w.0.name(), w.1), None);
                    } else if let (PortType::Enum(vars), Some(Value::Str(s))) = (r.0, &w.2)
                        && !vars.contains(&&**s)
                    {
                        {
                            self.diags.err(
                                &w.1,
                                format!(
                                    "`{s}` is written to `{name}`, which is read as {} at {}",
                                    r.0.name(),
                                    r.1
                                ),
                                crate::names::closest_value(s, vars.iter().copied())
                                    .map(|c| format!("did you mean `{c}`?")),
                            );
                        }
                    }
                }
            }
            if u.writers.is_empty()
                && let Some(r) = u.readers.first()
            {
                {
                    self.diags.err(
                        &r.1,
                        format!("blackboard key `{name}` is read here but no node writes it and no initial value sets it"),
                        Some("write it with `set` or an output port, give it a value under `blackboard:`, or remap it into the subtree".into()),
                    );
                }
            }
            let ty = typed
                .first()
                .map(|w| w.0)
                .or_else(|| u.readers.iter().map(|r| r.0).find(|t| *t != PortType::Any))
                .unwrap_or(PortType::Any);
            // Enum readers constrain what may be stored.
            let ty = match (
                ty,
                u.readers.iter().find(|r| matches!(r.0, PortType::Enum(_))),
            ) {
                (PortType::String, Some(r)) => r.0,
                _ => ty,
            };
            self.bb.set_type(slot, ty);
        }
        for (slot, at, op) in &self.existing {
            let by_existing = self.existing.iter().filter(|e| e.0 == *slot).count();
            if self.usage[slot.0 as usize].writers.len() <= by_existing {
                let name = self.bb.name(*slot).to_string();
                self.diags.err(
                    at,
                    format!("`{op}` assigns the existing key `{name}`, but nothing creates it"),
                    Some(format!("create it with `{name} := ...`, an output port or an initial value under `blackboard:`")),
                );
            }
        }
        let mut scripts = Vec::with_capacity(self.pending.len());
        for p in &self.pending {
            if let Some(prog) = pass2(p, &self.bb, self.diags) {
                scripts.push(prog);
            }
        }
        if !self.diags.is_empty() {
            return None;
        }
        let mut child_ids = Vec::new();
        for (i, ch) in self.children.iter().enumerate() {
            self.nodes[i].first = child_ids.len() as u32;
            self.nodes[i].count = ch.len() as u32;
            child_ids.extend_from_slice(ch);
        }
        let n = self.nodes.len();
        Some(Tree {
            nodes: self.nodes,
            child_ids,
            meta: self.meta,
            leaves: self.leaves,
            leaf_bindings: self.leaf_bindings,
            scripts,
            conds: self.conds,
            bb: self.bb,
            trace: TraceBuffer::default(),
            visited: vec![0; n],
            halted: vec![0; n],
            returned: vec![Status::Idle; n],
            tick_no: 0,
            now_s: 0.0,
        })
    }
}
