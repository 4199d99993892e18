//! BehaviorTree.CPP v4 XML out: every checked tree definition as a `<BehaviorTree>`, built-ins
//! in their XML spelling (`xml_names.rs`, seconds written as milliseconds), registered leaves
//! by CamelCase ID, and a `TreeNodesModel` declaring the haul leaves and haul-only nodes used
//! (ports with direction, type, default and doc) so that Groot2 can open the file.

use std::collections::BTreeSet;
use std::fmt::Write;

use quick_xml::escape::escape;

use super::compile::{DNode, PortVal, What};
use super::fsm::{FsmDef, Target};
use super::scripts::ATTRIBUTES;
use super::xml_names::{Conv, by_haul, camel, type_name};
use crate::builtins;
use crate::ports::{PortDefault, PortDir, PortSpec};
use crate::registry::{LeafKind, Registry};
use crate::value::Value;

/// A literal as BehaviorTree.CPP text: lists, vec3 and poses `;`-separated.
pub(crate) fn value_text(v: &Value) -> String {
    match v {
        Value::Bool(b) => b.to_string(),
        Value::Int(i) => i.to_string(),
        Value::Float(x) => format!("{x:?}"),
        Value::Str(s) => s.to_string(),
        Value::Vec3(a) => format!("{:?};{:?};{:?}", a[0], a[1], a[2]),
        Value::Pose(p) => {
            let a: Vec<String> = p
                .xyz_m
                .iter()
                .chain(&p.rpy_rad)
                .map(|x| format!("{x:?}"))
                .collect();
            a.join(";")
        }
        Value::List(l) => l.iter().map(value_text).collect::<Vec<_>>().join(";"),
    }
}

fn port_text(p: &PortVal) -> String {
    match p {
        PortVal::Literal(v) => value_text(v),
        PortVal::Ref(r) if r.root => format!("{{@{}}}", r.key),
        PortVal::Ref(r) => format!("{{{}}}", r.key),
    }
}

/// A key named without braces (`{@k}` is `@k`); a literal as its text.
fn key_name(p: &PortVal) -> String {
    match p {
        PortVal::Ref(r) if r.root => format!("@{}", r.key),
        PortVal::Ref(r) => r.key.clone(),
        PortVal::Literal(v) => value_text(v),
    }
}

/// A status in BehaviorTree.CPP's spelling (`SUCCESS`); a `{key}` as is.
fn status(p: &PortVal) -> String {
    match p {
        PortVal::Literal(v) => value_text(v).to_ascii_uppercase(),
        r => port_text(r),
    }
}

fn msec(v: &PortVal) -> String {
    match v {
        PortVal::Literal(x) => {
            let ms = x.as_f64().unwrap_or(0.0) * 1000.0;
            if ms.fract().abs() < 1e-9 && ms.abs() < 1e15 {
                format!("{}", ms.round() as i64)
            } else {
                format!("{ms:?}")
            }
        }
        r => port_text(r),
    }
}

/// Whether a `set` literal would be read back as another type without `type=`.
fn needs_type(v: &Value) -> Option<&'static str> {
    match v {
        Value::Bool(_) | Value::Int(_) | Value::Float(_) => None,
        Value::Str(s) => {
            let plain = s.parse::<f64>().is_err()
                && !matches!(&**s, "true" | "false" | "" | "~" | "null")
                && !s.contains(';');
            (!plain).then_some("string")
        }
        Value::Vec3(_) => Some("vec3"),
        Value::Pose(_) => Some("pose"),
        Value::List(_) => Some("list"),
    }
}

fn attr(out: &mut String, name: &str, value: &str) {
    let _ = write!(out, " {name}=\"{}\"", escape(value));
}

struct Writer<'a, C> {
    registry: &'a Registry<C>,
    out: String,
    leaves: BTreeSet<usize>,
    haul_nodes: BTreeSet<&'static str>,
}

impl<C: 'static> Writer<'_, C> {
    fn open(&mut self, depth: usize, tag: &str, d: Option<&DNode>) {
        let _ = write!(self.out, "{}<{tag}", "  ".repeat(depth));
        if let Some(n) = d.and_then(|d| d.name.as_deref()) {
            attr(&mut self.out, "name", n);
        }
        if let Some(d) = d {
            self.attributes(d);
        }
    }

    /// Pre/post-condition attributes (`_skipIf`, ...): BehaviorTree.CPP's names are haul's.
    fn attributes(&mut self, d: &DNode) {
        if let Some(a) = &d.attrs {
            for (name, src) in ATTRIBUTES.iter().zip(a.iter()) {
                if let Some(src) = src {
                    attr(&mut self.out, name, &src.src);
                }
            }
        }
    }

    fn close(&mut self, depth: usize, tag: &str, kids: &[DNode]) {
        if kids.is_empty() {
            self.out.push_str("/>\n");
            return;
        }
        self.out.push_str(">\n");
        for k in kids {
            self.node(k, depth + 1);
        }
        let _ = writeln!(self.out, "{}</{tag}>", "  ".repeat(depth));
    }

    fn node(&mut self, d: &DNode, depth: usize) {
        match &d.what {
            What::Builtin(b) if b.name == "switch" => {
                let n = d.children.len().saturating_sub(1);
                let tag = format!("Switch{n}");
                if !(2..=6).contains(&n) {
                    self.haul_nodes.insert("Switch");
                }
                self.open(depth, &tag, Some(d));
                attr(&mut self.out, "variable", &port_text(&d.ports[0].val));
                if let PortVal::Literal(Value::List(l)) = &d.ports[1].val {
                    for (i, c) in l.iter().enumerate() {
                        attr(&mut self.out, &format!("case_{}", i + 1), &value_text(c));
                    }
                }
                self.close(depth, &tag, &d.children);
            }
            What::Builtin(b) => {
                let Some(x) = by_haul(b.name) else {
                    // A built-in without a table entry: CamelCase, ports by their own names
                    // (the reader maps it back the same way).
                    let tag = camel(b.name);
                    self.open(depth, &tag, Some(d));
                    for (s, p) in (b.ports)().iter().zip(&d.ports) {
                        attr(&mut self.out, s.name, &port_text(&p.val));
                    }
                    self.close(depth, &tag, &d.children);
                    return;
                };
                if x.haul_model.is_some() {
                    self.haul_nodes.insert(x.xml);
                }
                self.open(depth, x.xml, Some(d));
                let specs = (b.ports)();
                for (xa, port, conv) in x.attrs {
                    let Some(i) = specs.iter().position(|s| s.name == *port) else {
                        continue;
                    };
                    let Some(p) = d.ports.get(i) else { continue };
                    let text = match conv {
                        Conv::Msec => msec(&p.val),
                        Conv::KeyName => key_name(&p.val),
                        Conv::Status => status(&p.val),
                        Conv::Same | Conv::Key | Conv::List => port_text(&p.val),
                    };
                    if b.name == "set" && *port == "type" {
                        let forced = match (&d.ports[1].val, &p.val) {
                            (PortVal::Literal(v), _) => needs_type(v).map(str::to_string),
                            (PortVal::Ref(_), PortVal::Literal(Value::Str(t)))
                                if &**t != "auto" =>
                            {
                                Some(t.to_string())
                            }
                            _ => None,
                        };
                        if let Some(t) = forced {
                            attr(&mut self.out, xa, &t);
                        }
                        continue;
                    }
                    attr(&mut self.out, xa, &text);
                }
                self.close(depth, x.xml, &d.children);
            }
            What::Leaf(i) => {
                self.leaves.insert(*i);
                let spec = &self.registry.entries[*i].0;
                let tag = camel(spec.name);
                self.open(depth, &tag, Some(d));
                for (s, p) in spec.ports.iter().zip(&d.ports) {
                    let is_default = match (&s.default, &p.val) {
                        (PortDefault::Value(v), PortVal::Literal(x)) => v == x,
                        (PortDefault::Key(k), PortVal::Ref(r)) => *k == r.key && !r.root,
                        _ => false,
                    };
                    if !is_default {
                        attr(&mut self.out, s.name, &port_text(&p.val));
                    }
                }
                self.close(depth, &tag, &[]);
            }
            What::SubTree {
                tree,
                remap,
                autoremap,
                ..
            } => {
                self.open(depth, "SubTree", None);
                attr(&mut self.out, "ID", tree);
                if let Some(n) = &d.name {
                    attr(&mut self.out, "name", n);
                }
                for (k, v, _) in remap {
                    attr(&mut self.out, k, &port_text(v));
                }
                if *autoremap {
                    attr(&mut self.out, "_autoremap", "true");
                }
                self.attributes(d);
                self.out.push_str("/>\n");
            }
            What::StateMachine(f) => self.fsm(d, f, depth),
            What::Invalid => {}
        }
    }

    fn fsm(&mut self, d: &DNode, f: &FsmDef, depth: usize) {
        self.haul_nodes.insert("StateMachine");
        self.haul_nodes.insert("State");
        self.open(depth, "StateMachine", Some(d));
        attr(&mut self.out, "initial", &f.states[f.initial].name);
        self.out.push_str(">\n");
        for (s, child) in f.states.iter().zip(&d.children) {
            let _ = write!(self.out, "{}<State", "  ".repeat(depth + 1));
            attr(&mut self.out, "name", &s.name);
            if let Some(o) = &s.outcome {
                attr(&mut self.out, "outcome", &port_text(&o.val));
            }
            for (o, t) in &s.on {
                let to = match t {
                    Target::State(j) => &*f.states[*j].name,
                    Target::Success => "success",
                    Target::Failure => "failure",
                };
                attr(&mut self.out, &format!("on_{o}"), to);
            }
            self.out.push_str(">\n");
            self.node(child, depth + 2);
            let _ = writeln!(self.out, "{}</State>", "  ".repeat(depth + 1));
        }
        let _ = writeln!(self.out, "{}</StateMachine>", "  ".repeat(depth));
    }

    fn port_model(&mut self, s: &PortSpec, xml_name: &str) {
        let tag = match s.dir {
            PortDir::In => "input_port",
            PortDir::Out => "output_port",
            PortDir::InOut => "inout_port",
        };
        let _ = write!(self.out, "      <{tag}");
        attr(&mut self.out, "name", xml_name);
        if let Some(t) = type_name(s.ty) {
            attr(&mut self.out, "type", t);
        }
        match &s.default {
            PortDefault::Required => {}
            PortDefault::Value(v) => attr(&mut self.out, "default", &value_text(v)),
            PortDefault::Key(k) => attr(&mut self.out, "default", &format!("{{{k}}}")),
        }
        let _ = writeln!(self.out, ">{}</{tag}>", escape(s.doc));
    }

    fn models(&mut self) {
        self.out.push_str("  <TreeNodesModel>\n");
        let leaves: Vec<usize> = self.leaves.iter().copied().collect();
        for i in leaves {
            let spec = self.registry.entries[i].0.clone();
            let kind = match spec.kind {
                LeafKind::Action => "Action",
                LeafKind::Condition => "Condition",
            };
            let _ = write!(self.out, "    <{kind}");
            attr(&mut self.out, "ID", &camel(spec.name));
            self.out.push_str(">\n");
            for p in &spec.ports {
                self.port_model(p, p.name);
            }
            let _ = writeln!(self.out, "    </{kind}>");
        }
        let haul: Vec<&'static str> = self.haul_nodes.iter().copied().collect();
        for h in haul {
            let (kind, ports): (&str, Vec<(PortSpec, &str)>) = match h {
                "StateMachine" => (
                    "Control",
                    vec![(
                        PortSpec::input(
                            "initial",
                            crate::value::PortType::String,
                            "the state entered first (haul state machine)",
                        ),
                        "initial",
                    )],
                ),
                "State" => (
                    "Decorator",
                    vec![
                        (
                            PortSpec::input(
                                "outcome",
                                crate::value::PortType::String,
                                "key holding the outcome name (haul)",
                            ),
                            "outcome",
                        ),
                        (
                            PortSpec::input(
                                "on_success",
                                crate::value::PortType::String,
                                "next state or success|failure",
                            ),
                            "on_success",
                        ),
                        (
                            PortSpec::input(
                                "on_failure",
                                crate::value::PortType::String,
                                "next state or success|failure",
                            ),
                            "on_failure",
                        ),
                    ],
                ),
                "Switch" => ("Control", vec![]),
                other => match by_haul_xml(other) {
                    Some((b, x)) => {
                        let specs = (b.ports)();
                        let ports = x
                            .attrs
                            .iter()
                            .filter_map(|(xa, p, _)| {
                                specs
                                    .iter()
                                    .find(|s| s.name == *p)
                                    .map(|s| (s.clone(), *xa))
                            })
                            .collect();
                        (x.haul_model.unwrap_or("Action"), ports)
                    }
                    None => continue,
                },
            };
            let _ = write!(self.out, "    <{kind}");
            attr(&mut self.out, "ID", h);
            self.out.push_str(">\n");
            for (s, n) in &ports {
                self.port_model(s, n);
            }
            let _ = writeln!(self.out, "    </{kind}>");
        }
        self.out.push_str("  </TreeNodesModel>\n");
    }
}

fn by_haul_xml(
    xml: &str,
) -> Option<(
    &'static builtins::BuiltinSpec,
    &'static super::xml_names::XmlBuiltin,
)> {
    let x = super::xml_names::by_xml(xml)?;
    Some((builtins::find(x.haul)?, x))
}

/// The XML document of `trees` (in definition order), running `main`, with the main tree's
/// initial blackboard values as `bb.KEY` attributes of its `<BehaviorTree>`.
pub(crate) fn write<C: 'static>(
    registry: &Registry<C>,
    trees: &[(&str, &DNode)],
    main: &str,
    initial: &[(String, Value)],
) -> String {
    let mut w = Writer {
        registry,
        out: String::new(),
        leaves: BTreeSet::new(),
        haul_nodes: BTreeSet::new(),
    };
    w.out
        .push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\"");
    attr(&mut w.out, "main_tree_to_execute", main);
    w.out.push_str(">\n");
    for (name, d) in trees {
        w.out.push_str("  <BehaviorTree");
        attr(&mut w.out, "ID", name);
        if *name == main {
            for (k, v) in initial {
                attr(&mut w.out, &format!("bb.{k}"), &value_text(v));
            }
        }
        w.out.push_str(">\n");
        w.node(d, 2);
        w.out.push_str("  </BehaviorTree>\n");
    }
    w.models();
    w.out.push_str("</root>\n");
    w.out
}
