//! Human-readable views of a tree: the per-tick ascii view (as py_trees' `ascii_tree` with
//! visited nodes) used by snapshot tests, and Graphviz DOT.

use std::fmt::Write;

use crate::status::Status;
use crate::tree::{Kind, Tree};

/// One node of a loaded tree, for viewers that draw it (`bt-run --replay`): its trace path,
/// type, name, depth and children, in pre-order (the node index of trace events).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NodeInfo {
    /// Trace path (`Main/carry/probe`), as in the trace's `node` field.
    pub path: String,
    /// Node type (`sequence`, `grasp`, `subtree`, ...).
    pub type_name: String,
    /// The node's `name`, if it has one.
    pub name: Option<String>,
    /// For a `subtree` node, the name of the tree it expands.
    pub tree_name: Option<String>,
    /// Depth below the root (0).
    pub depth: u32,
    /// Indices of its children, in order.
    pub children: Vec<u32>,
    /// `subtree`, `state_machine`, `state`, `control` (2+ children or any control node),
    /// `decorator` (one child) or `leaf`.
    pub kind: &'static str,
}

fn mark(s: Status) -> &'static str {
    match s {
        Status::Idle => "-",
        Status::Running => "*",
        Status::Success => "+",
        Status::Failure => "x",
        Status::Skipped => "~",
    }
}

impl<C> Tree<C> {
    /// Every node's [`NodeInfo`], in pre-order (index = node index).
    pub fn node_infos(&self) -> Vec<NodeInfo> {
        self.meta
            .iter()
            .zip(&self.nodes)
            .map(|(m, n)| NodeInfo {
                path: m.path.to_string(),
                type_name: m.type_name.to_string(),
                name: m.name.as_ref().map(|x| x.to_string()),
                tree_name: m.tree_name.as_ref().map(|x| x.to_string()),
                depth: m.depth,
                children: (0..n.count as usize)
                    .map(|k| self.child_ids[n.first as usize + k])
                    .collect(),
                kind: match n.kind {
                    Kind::SubTree => "subtree",
                    Kind::StateMachine { .. } => "state_machine",
                    Kind::State => "state",
                    _ if n.count > 1 => "control",
                    _ if n.count == 1 => "decorator",
                    _ => "leaf",
                },
            })
            .collect()
    }

    /// The last tick as an indented tree of the nodes it visited or halted, one per line:
    /// `[*] type "name"` with what the node returned (`*` running, `+` success, `x` failure,
    /// `~` skipped), and `(halted)` after a node that was running and was halted during the tick
    /// (`[-]` if it was halted without being ticked).
    pub fn ascii_tick(&self) -> String {
        let mut out = format!(
            "tick {} @ {:.3} s: {}\n",
            self.tick_no,
            self.now_s,
            self.root_status()
        );
        for (i, m) in self.meta.iter().enumerate() {
            let visited = self.visited[i] == self.tick_no;
            let halted = self.halted[i] == self.tick_no && self.tick_no > 0;
            if !visited && !halted {
                continue;
            }
            let s = if visited {
                self.returned[i]
            } else {
                self.nodes[i].status
            };
            let _ = write!(
                out,
                "{}[{}] {}",
                "  ".repeat(m.depth as usize + 1),
                mark(s),
                m.type_name
            );
            if let Some(n) = &m.name {
                let _ = write!(out, " \"{n}\"");
            }
            if halted {
                out.push_str(" (halted)");
            }
            out.push('\n');
        }
        out
    }

    /// The whole tree as an indented outline with current statuses (for `--dot`'s text twin and
    /// debugging).
    pub fn outline(&self) -> String {
        let mut out = String::new();
        for (i, m) in self.meta.iter().enumerate() {
            let _ = write!(
                out,
                "{}[{}] {}",
                "  ".repeat(m.depth as usize),
                mark(self.nodes[i].status),
                m.type_name
            );
            if let Some(n) = &m.name {
                let _ = write!(out, " \"{n}\"");
            }
            out.push('\n');
        }
        out
    }

    /// The tree as Graphviz DOT: controls are boxes, decorators diamonds-ish (hexagons),
    /// leaves ellipses, subtrees folders; labels show type, name and literal parameters.
    pub fn to_dot(&self) -> String {
        let mut out = String::from("digraph tree {\n  node [fontname=\"Helvetica\"];\n");
        for (i, m) in self.meta.iter().enumerate() {
            let shape = match self.nodes[i].kind {
                Kind::SubTree => "folder",
                Kind::StateMachine { .. } => "component",
                Kind::State => "box, style=rounded",
                _ if self.nodes[i].count > 1 => "box",
                _ if self.nodes[i].count == 1 => "hexagon",
                _ => "ellipse",
            };
            let mut label = m.type_name.to_string();
            if let Some(t) = &m.tree_name {
                label.push_str(&format!(" {t}"));
            }
            if let Some(n) = &m.name {
                label.push_str(&format!("\\n{n}"));
            }
            let label = label.replace('"', "\\\"");
            let _ = writeln!(out, "  n{i} [label=\"{label}\", shape={shape}];");
        }
        for (i, n) in self.nodes.iter().enumerate() {
            for k in 0..n.count as usize {
                let _ = writeln!(out, "  n{i} -> n{};", self.child_ids[n.first as usize + k]);
            }
        }
        self.dot_transitions(&mut out);
        out.push_str("}\n");
        out
    }

    /// State-machine transitions as dashed edges between state nodes, labelled by outcome;
    /// `success` / `failure` endings go to one terminal node per machine and outcome.
    fn dot_transitions(&self, out: &mut String) {
        use crate::exec::Next;
        for (i, n) in self.nodes.iter().enumerate() {
            let Kind::StateMachine { rows, .. } = &n.kind else {
                continue;
            };
            for end in ["success", "failure"] {
                let _ = writeln!(
                    out,
                    "  n{i}_{end} [label=\"{end}\", shape=doublecircle, fontsize=10];"
                );
            }
            for (k, row) in rows.iter().enumerate() {
                let from = self.child(i, k);
                let mut edges: Vec<(&str, Next)> =
                    vec![("success", row.on_success), ("failure", row.on_failure)];
                edges.extend(row.named.iter().map(|(o, t)| (&**o, *t)));
                for (label, t) in edges {
                    let to = match t {
                        Next::State(j) => format!("n{}", self.child(i, j as usize)),
                        Next::Success => format!("n{i}_success"),
                        Next::Failure => format!("n{i}_failure"),
                    };
                    let label = label.replace('"', "\\\"");
                    let _ = writeln!(
                        out,
                        "  n{from} -> {to} [style=dashed, label=\"{label}\", constraint=false];"
                    );
                }
            }
        }
    }

    /// A canonical dump of the tree's structure and parameters (not its source locations):
    /// each node's path, type, name and load-time parameters, each leaf's port bindings, and
    /// every blackboard slot with its type and initial value. Two loads of the same tree, from
    /// YAML or from XML, give the same dump.
    pub fn structure(&self) -> String {
        let mut out = String::new();
        for (i, m) in self.meta.iter().enumerate() {
            let n = &self.nodes[i];
            let _ = write!(
                out,
                "{} {} {:?} children={}",
                m.path, m.type_name, m.name, n.count
            );
            match &n.kind {
                Kind::Leaf { index, .. } => {
                    let _ = write!(out, " ports={:?}", self.leaf_bindings[*index as usize]);
                }
                k => {
                    let _ = write!(out, " {k:?}");
                }
            }
            if let Kind::Script { prog }
            | Kind::ScriptCondition { prog }
            | Kind::Precondition { prog, .. } = &n.kind
            {
                let _ = write!(out, " script={:?}", self.scripts[*prog as usize].src);
            }
            if n.conds != crate::tree::NO_CONDS {
                let c = &self.conds[n.conds as usize].0;
                for (name, prog) in crate::load::scripts::ATTRIBUTES.iter().zip(c) {
                    if *prog != crate::tree::NO_CONDS {
                        let _ = write!(out, " {name}={:?}", self.scripts[*prog as usize].src);
                    }
                }
            }
            out.push('\n');
        }
        for i in 0..self.bb.len() {
            let s = crate::blackboard::SlotId(i as u32);
            let _ = writeln!(
                out,
                "slot {} {} {:?}",
                self.bb.name(s),
                self.bb.slot_type(s).name(),
                self.bb.get(s)
            );
        }
        out
    }

    /// Source location of node `index` (file:line:column of its YAML).
    pub fn node_loc(&self, index: u32) -> Option<String> {
        self.meta.get(index as usize).map(|m| m.loc.to_string())
    }
}
