//! BehaviorTree.CPP v4 XML in: the located element tree (`xml_dom.rs`) becomes the same
//! located document the YAML loader reads (`yaml.rs`'s `YNode`), so every later check and
//! every `file:line:column` error is shared. Element and attribute names, units and lists are
//! mapped by `xml_names.rs`; registered leaves are found by their CamelCase ID.

use std::rc::Rc;

use super::diag::{Diags, Loc};
use super::xml_dom::{XAttr, XElem};
use super::xml_names::{self, Conv, XML_BUILTINS, by_xml, camel};
use super::yaml::YNode;
use crate::builtins;
use crate::names::{closest, to_snake_case};
use crate::registry::LeafSpec;
use crate::value::PortType;

/// Attributes BehaviorTree.CPP's editors write that carry no meaning for a run.
const IGNORED: [&str; 2] = ["_uid", "_fullpath"];
const ROOT_CHILDREN: [&str; 3] = ["include", "BehaviorTree", "TreeNodesModel"];
pub(super) const MODEL_KINDS: [&str; 5] =
    ["Action", "Condition", "Control", "Decorator", "SubTree"];

use super::xml_values::{at, inferred, is_ref, map, pose, sc, seq, split};

pub(crate) struct XmlReader<'a> {
    pub(crate) diags: &'a mut Diags,
    pub(crate) file: Rc<str>,
    pub(crate) leaves: &'a [&'a LeafSpec],
}

impl XmlReader<'_> {
    pub(super) fn err(&mut self, line: u32, col: u32, m: impl Into<String>, hint: Option<String>) {
        let l = Loc {
            file: self.file.clone(),
            line,
            col,
        };
        self.diags.err(&l, m, hint);
    }

    pub(super) fn leaf(&self, xml: &str) -> Option<&LeafSpec> {
        self.leaves.iter().copied().find(|s| camel(s.name) == xml)
    }

    pub(super) fn known_names(&self) -> Vec<String> {
        let mut v: Vec<String> = XML_BUILTINS.iter().map(|b| b.xml.to_string()).collect();
        v.extend(
            ["SubTree", "StateMachine", "Switch2", "Switch3"]
                .iter()
                .map(|s| s.to_string()),
        );
        v.extend(self.leaves.iter().map(|s| camel(s.name)));
        v
    }

    /// The document: `{include, main_tree, blackboard, trees}` from `<root>`.
    pub(crate) fn document(&mut self, root: &XElem, top: bool) -> Option<YNode> {
        if root.name != "root" {
            self.err(
                root.line,
                root.col,
                format!(
                    "a BehaviorTree.CPP file starts with <root BTCPP_format=\"4\">, found <{}>",
                    root.name
                ),
                None,
            );
            return None;
        }
        match root.attr("BTCPP_format") {
            None => {
                self.err(
                    root.line,
                    root.col,
                    "<root> has no BTCPP_format: only BehaviorTree.CPP v4 XML is read",
                    Some("add BTCPP_format=\"4\" if the file is v4 XML".into()),
                );
                return None;
            }
            Some(a) if a.value.trim() != "4" => {
                self.err(
                    a.line,
                    a.col,
                    format!(
                        "BTCPP_format=\"{}\": only BehaviorTree.CPP v4 XML is read",
                        a.value
                    ),
                    Some("convert v3 files with BehaviorTree.CPP's convert_v3_to_v4.py".into()),
                );
                return None;
            }
            Some(_) => {}
        }
        let (l, c) = (root.line, root.col);
        let mut out = Vec::new();
        for a in &root.attrs {
            match a.name.as_str() {
                "BTCPP_format" => {}
                "main_tree_to_execute" if top => out.push((sc("main_tree", a.line, a.col), at(a))),
                "main_tree_to_execute" => {}
                other => self.err(
                    a.line,
                    a.col,
                    format!("<root> has no attribute `{other}` (known: BTCPP_format, main_tree_to_execute)"),
                    None,
                ),
            }
        }
        let mut includes = Vec::new();
        let mut trees = Vec::new();
        let mut blackboard = Vec::new();
        let n_trees = root
            .children
            .iter()
            .filter(|e| e.name == "BehaviorTree")
            .count();
        let mut models = 0;
        for e in &root.children {
            match e.name.as_str() {
                "include" => match e.attr("path") {
                    Some(p) => includes.push(at(p)),
                    None => self.err(e.line, e.col, "<include> needs `path`", None),
                },
                "TreeNodesModel" => {
                    models += 1;
                    if models > 1 {
                        self.err(e.line, e.col, "only one <TreeNodesModel> is allowed", None);
                    }
                    self.model(e);
                }
                "BehaviorTree" => {
                    let id = match e.attr("ID") {
                        Some(a) => at(a),
                        None if n_trees == 1 => sc("main", e.line, e.col),
                        None => {
                            self.err(
                                e.line,
                                e.col,
                                "<BehaviorTree> needs an ID when a file has several",
                                None,
                            );
                            continue;
                        }
                    };
                    for a in &e.attrs {
                        if let Some(k) = a.name.strip_prefix("bb.") {
                            if !top {
                                self.err(a.line, a.col, format!("`{}`: initial blackboard values may be set only in the file given to the loader, not in an included file", a.name), None);
                            }
                            blackboard.push((sc(k, a.line, a.col), inferred(a)));
                        } else if a.name != "ID" && !IGNORED.contains(&a.name.as_str()) {
                            self.err(
                                a.line,
                                a.col,
                                format!("<BehaviorTree> has no attribute `{}`", a.name),
                                Some(
                                    "initial blackboard values are written `bb.KEY=\"value\"`"
                                        .into(),
                                ),
                            );
                        }
                    }
                    if e.children.len() != 1 {
                        self.err(
                            e.line,
                            e.col,
                            format!(
                                "<BehaviorTree> holds exactly one root node, found {}",
                                e.children.len()
                            ),
                            Some("wrap several nodes in a <Sequence>".into()),
                        );
                        continue;
                    }
                    if let Some(n) = self.node(&e.children[0]) {
                        trees.push((id, n));
                    }
                }
                other => {
                    let hint =
                        closest(other, ROOT_CHILDREN).map(|c| format!("did you mean <{c}>?"));
                    self.err(
                        e.line,
                        e.col,
                        format!("unknown element <{other}> in <root> (known: include, BehaviorTree, TreeNodesModel)"),
                        hint,
                    );
                }
            }
        }
        if !includes.is_empty() {
            out.push((sc("include", l, c), seq(includes, l, c)));
        }
        if !blackboard.is_empty() && top {
            out.push((sc("blackboard", l, c), map(blackboard, l, c)));
        }
        out.push((sc("trees", l, c), map(trees, l, c)));
        Some(map(out, l, c))
    }

    fn name_entry(&mut self, e: &XElem, out: &mut Vec<(YNode, YNode)>) {
        if let Some(a) = e.attr("name") {
            out.push((sc("name", a.line, a.col), at(a)));
        }
    }

    fn children(&mut self, e: &XElem, out: &mut Vec<(YNode, YNode)>) {
        if e.children.is_empty() {
            return;
        }
        // A child already reported stands in as `always_failure`, so that the parent's
        // children count is not reported as well.
        let kids: Vec<YNode> = e
            .children
            .iter()
            .map(|c| {
                self.node(c)
                    .unwrap_or_else(|| sc("always_failure", c.line, c.col))
            })
            .collect();
        out.push((sc("children", e.line, e.col), seq(kids, e.line, e.col)));
    }

    fn wrap(ty: &str, body: Vec<(YNode, YNode)>, e: &XElem) -> YNode {
        map(
            vec![(sc(ty, e.line, e.col), map(body, e.line, e.col))],
            e.line,
            e.col,
        )
    }

    /// One element as a YAML-shaped node `{type: {name, ports..., children}}`.
    pub(crate) fn node(&mut self, e: &XElem) -> Option<YNode> {
        let name = e.name.as_str();
        if MODEL_KINDS[..4].contains(&name) {
            // <Action ID="ProbeLift" .../>: the explicit form.
            let Some(id) = e.attr("ID") else {
                self.err(e.line, e.col, format!("<{name}> needs an ID"), None);
                return None;
            };
            let mut inner = e.clone();
            inner.name = id.value.clone();
            inner.attrs.retain(|a| a.name != "ID");
            return self.node(&inner);
        }
        match name {
            "SubTree" => return self.subtree(e),
            "StateMachine" => return self.state_machine(e),
            _ => {}
        }
        if let Some(n) = name
            .strip_prefix("Switch")
            .and_then(|n| n.parse::<usize>().ok())
        {
            return self.switch(e, n);
        }
        let mut body = Vec::new();
        self.name_entry(e, &mut body);
        let ty: String;
        if let Some(b) = by_xml(name) {
            ty = b.haul.to_string();
            for a in &e.attrs {
                if a.name == "name" || IGNORED.contains(&a.name.as_str()) {
                    continue;
                }
                match b.attrs.iter().find(|(x, _, _)| *x == a.name) {
                    Some((_, port, conv)) => {
                        // A value already reported stands in as 1 (no second "needs port").
                        let v = self
                            .convert(a, *conv, name)
                            .unwrap_or_else(|| sc("1", a.line, a.col));
                        body.push((sc(port, a.line, a.col), v));
                    }
                    None if a.name.starts_with('_') => {
                        body.push((sc(&a.name, a.line, a.col), at(a)))
                    }
                    None => {
                        let hint = match closest(&a.name, b.attrs.iter().map(|(x, _, _)| *x)) {
                            Some(c) => Some(format!("did you mean `{c}`?")),
                            None if b.attrs.is_empty() => Some(format!("<{name}> has no ports")),
                            None => Some(format!(
                                "attributes of <{name}>: {}",
                                b.attrs
                                    .iter()
                                    .map(|(x, _, _)| *x)
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )),
                        };
                        self.err(
                            a.line,
                            a.col,
                            format!("<{name}> has no attribute `{}`", a.name),
                            hint,
                        );
                    }
                }
            }
            if b.haul == "set" {
                // A typed `set` splits lists like a port of that type.
                let forced = e.attr("type").map(|a| a.value.clone());
                if let (Some(t), Some(v)) = (forced, e.attr("value"))
                    && matches!(t.as_str(), "list" | "vec3" | "pose")
                    && !is_ref(&v.value)
                {
                    let conv = if t == "pose" { pose(v) } else { split(v) };
                    if let Some(slot) = body.iter_mut().find(|(k, _)| k.scalar() == Some("value")) {
                        slot.1 = conv;
                    }
                }
            }
        } else if let Some(spec) = self.leaf(name) {
            ty = spec.name.to_string();
            let ports: Vec<(&str, PortType)> = spec.ports.iter().map(|p| (p.name, p.ty)).collect();
            for a in &e.attrs {
                if a.name == "name" || IGNORED.contains(&a.name.as_str()) {
                    continue;
                }
                let ty = ports.iter().find(|(p, _)| *p == a.name).map(|(_, t)| *t);
                let v = match ty {
                    _ if is_ref(&a.value) => at(a),
                    Some(PortType::List | PortType::Vec3) => split(a),
                    Some(PortType::Pose) => pose(a),
                    _ => at(a),
                };
                body.push((sc(&a.name, a.line, a.col), v));
            }
        } else if let Some(b) = builtins::find(&to_snake_case(name)).filter(|b| by_xml_haul(b.name))
        {
            // A built-in without a table entry (added later): same attribute names.
            ty = b.name.to_string();
            for a in &e.attrs {
                if a.name != "name" && !IGNORED.contains(&a.name.as_str()) {
                    body.push((sc(&a.name, a.line, a.col), at(a)));
                }
            }
        } else {
            let names = self.known_names();
            let hint = match closest(name, names.iter().map(String::as_str)) {
                Some(c) => Some(format!("did you mean <{c}>?")),
                None => Some("`bt-run --list-nodes` lists every node (CamelCase in XML)".into()),
            };
            self.err(e.line, e.col, format!("unknown node <{name}>"), hint);
            return None;
        }
        self.children(e, &mut body);
        Some(Self::wrap(&ty, body, e))
    }

    fn convert(&mut self, a: &XAttr, conv: Conv, elem: &str) -> Option<YNode> {
        match conv {
            Conv::Same => Some(at(a)),
            Conv::Key if is_ref(&a.value) => Some(at(a)),
            Conv::Key => Some(sc(&format!("{{{}}}", a.value.trim()), a.line, a.col)),
            Conv::List if is_ref(&a.value) => Some(at(a)),
            Conv::List => Some(split(a)),
            Conv::KeyName if is_ref(&a.value) => Some(at(a)),
            Conv::KeyName => Some(sc(&format!("{{{}}}", a.value.trim()), a.line, a.col)),
            Conv::Status if is_ref(&a.value) => Some(at(a)),
            // BehaviorTree.CPP's `SUCCESS` is haul's `success`; anything else is kept for the
            // port's own check to report as written.
            Conv::Status => {
                let v = a.value.trim();
                let lower = v.to_ascii_lowercase();
                let known = matches!(
                    lower.as_str(),
                    "success" | "failure" | "running" | "skipped"
                );
                Some(sc(if known { &lower } else { v }, a.line, a.col))
            }
            Conv::Msec if is_ref(&a.value) => {
                self.err(
                    a.line,
                    a.col,
                    format!("`{}` of <{elem}> from a blackboard key: haul reads seconds, BehaviorTree.CPP milliseconds, so a key cannot be converted", a.name),
                    Some("write the milliseconds as a literal, or write the tree in YAML with `seconds: \"{key}\"`".into()),
                );
                None
            }
            Conv::Msec => match a.value.trim().parse::<f64>() {
                Ok(ms) if ms.is_finite() => Some(sc(&format!("{:?}", ms / 1000.0), a.line, a.col)),
                _ => {
                    self.err(
                        a.line,
                        a.col,
                        format!(
                            "`{}` of <{elem}> is milliseconds, found `{}`",
                            a.name, a.value
                        ),
                        None,
                    );
                    None
                }
            },
        }
    }

    fn switch(&mut self, e: &XElem, n: usize) -> Option<YNode> {
        let mut body = Vec::new();
        self.name_entry(e, &mut body);
        let mut cases: Vec<Option<YNode>> = vec![None; n];
        for a in &e.attrs {
            let case = a
                .name
                .strip_prefix("case_")
                .and_then(|i| i.parse::<usize>().ok());
            match (a.name.as_str(), case) {
                ("name", _) => {}
                (x, _) if IGNORED.contains(&x) => {}
                ("variable", _) => body.push((sc("variable", a.line, a.col), at(a))),
                (k, _) if k.starts_with('_') => body.push((sc(k, a.line, a.col), at(a))),
                (_, Some(i)) if (1..=n).contains(&i) => cases[i - 1] = Some(at(a)),
                _ => self.err(
                    a.line,
                    a.col,
                    format!(
                        "<{}> has no attribute `{}` (known: variable, case_1..case_{n})",
                        e.name, a.name
                    ),
                    None,
                ),
            }
        }
        let mut list = Vec::new();
        for (i, c) in cases.into_iter().enumerate() {
            match c {
                Some(c) => list.push(c),
                None => {
                    self.err(
                        e.line,
                        e.col,
                        format!("<{}> needs `case_{}`", e.name, i + 1),
                        None,
                    );
                    return None;
                }
            }
        }
        body.push((sc("cases", e.line, e.col), seq(list, e.line, e.col)));
        self.children(e, &mut body);
        Some(Self::wrap("switch", body, e))
    }

    fn subtree(&mut self, e: &XElem) -> Option<YNode> {
        let Some(id) = e.attr("ID") else {
            self.err(
                e.line,
                e.col,
                "<SubTree> needs the ID of the tree it runs",
                None,
            );
            return None;
        };
        if let Some(c) = e.children.first() {
            self.err(
                c.line,
                c.col,
                "<SubTree> has no children: its tree is the <BehaviorTree> named by its ID",
                None,
            );
        }
        let mut body = vec![(sc("tree", id.line, id.col), at(id))];
        self.name_entry(e, &mut body);
        let mut ports = Vec::new();
        for a in &e.attrs {
            match a.name.as_str() {
                "ID" | "name" => {}
                x if IGNORED.contains(&x) => {}
                // Pre/post-condition attributes (`_skipIf`, ...): the same keys in YAML.
                k if super::scripts::ATTRIBUTES.contains(&k) => {
                    body.push((sc(k, a.line, a.col), at(a)))
                }
                "_autoremap" => match a.value.trim() {
                    "true" | "1" => {
                        body.push((sc("_autoremap", a.line, a.col), sc("true", a.line, a.col)))
                    }
                    "false" | "0" => {}
                    v => self.err(
                        a.line,
                        a.col,
                        format!("`_autoremap` is true or false, found `{v}`"),
                        None,
                    ),
                },
                k => {
                    let mut a2 = a.clone();
                    if a2.value.trim() == "{=}" {
                        a2.value = format!("{{{k}}}");
                    }
                    ports.push((sc(k, a.line, a.col), inferred(&a2)));
                }
            }
        }
        if !ports.is_empty() {
            body.push((sc("ports", e.line, e.col), map(ports, e.line, e.col)));
        }
        Some(Self::wrap("subtree", body, e))
    }

    /// `<StateMachine initial=".."><State name=".." on_success=".." on_failure=".."
    /// [outcome="{key}"] [on_OUTCOME=".."]>child</State>...</StateMachine>` (haul's own).
    fn state_machine(&mut self, e: &XElem) -> Option<YNode> {
        let mut body = Vec::new();
        self.name_entry(e, &mut body);
        for a in &e.attrs {
            match a.name.as_str() {
                "name" => {}
                "initial" => body.push((sc("initial", a.line, a.col), at(a))),
                x if IGNORED.contains(&x) => {}
                // Pre/post-condition attributes, as on any node.
                k if k.starts_with('_') => body.push((sc(k, a.line, a.col), at(a))),
                other => self.err(
                    a.line,
                    a.col,
                    format!("<StateMachine> has no attribute `{other}` (known: name, initial)"),
                    None,
                ),
            }
        }
        let mut states = Vec::new();
        for s in &e.children {
            if s.name != "State" {
                self.err(
                    s.line,
                    s.col,
                    format!(
                        "a <StateMachine> holds <State> elements, found <{}>",
                        s.name
                    ),
                    None,
                );
                continue;
            }
            let Some(sn) = s.attr("name") else {
                self.err(s.line, s.col, "<State> needs a name", None);
                continue;
            };
            let mut fields = Vec::new();
            let mut on = Vec::new();
            for a in &s.attrs {
                match a.name.as_str() {
                    "name" => {}
                    "outcome" => fields.push((sc("outcome", a.line, a.col), at(a))),
                    x if IGNORED.contains(&x) => {}
                    x => match x.strip_prefix("on_") {
                        Some(o) if !o.is_empty() => on.push((sc(o, a.line, a.col), at(a))),
                        _ => self.err(a.line, a.col, format!("<State> has no attribute `{x}` (known: name, outcome, on_success, on_failure, on_OUTCOME)"), None),
                    },
                }
            }
            if !on.is_empty() {
                fields.push((sc("on", s.line, s.col), map(on, s.line, s.col)));
            }
            match s.children.as_slice() {
                [c] => {
                    if let Some(n) = self.node(c) {
                        fields.push((sc("child", c.line, c.col), n));
                    }
                }
                kids => self.err(
                    s.line,
                    s.col,
                    format!("<State> holds exactly one node, found {}", kids.len()),
                    Some("wrap several nodes in a <Sequence>".into()),
                ),
            }
            states.push((at(sn), map(fields, s.line, s.col)));
        }
        body.push((sc("states", e.line, e.col), map(states, e.line, e.col)));
        Some(Self::wrap("state_machine", body, e))
    }
}

/// True for haul's own controls that a `TreeNodesModel` may declare.
pub(super) fn is_haul_control(id: &str) -> bool {
    matches!(id, "StateMachine" | "State")
        || id
            .strip_prefix("Switch")
            .is_some_and(|n| n.parse::<usize>().is_ok())
}

/// True if the built-in named `haul` has no entry in the XML table (so the generic mapping
/// applies to it).
fn by_xml_haul(haul: &str) -> bool {
    xml_names::by_haul(haul).is_none() && !matches!(haul, "switch")
}
