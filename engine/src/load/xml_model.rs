//! Checking a BehaviorTree.CPP `<TreeNodesModel>` against the registry and the built-ins:
//! every declared node must exist, and every declared port must exist with the same direction
//! and a matching type.

use super::xml_dom::XElem;
use super::xml_in::{MODEL_KINDS, XmlReader, is_haul_control};
use super::xml_names::{self, by_xml, type_matches};
use crate::names::closest;
use crate::ports::PortDir;

impl XmlReader<'_> {
    /// Checks a `TreeNodesModel` against the registry and the built-ins.
    pub(super) fn model(&mut self, m: &XElem) {
        for e in &m.children {
            if !MODEL_KINDS.contains(&e.name.as_str()) {
                self.err(
                    e.line,
                    e.col,
                    format!("unknown element <{}> in <TreeNodesModel> (known: Action, Condition, Control, Decorator, SubTree)", e.name),
                    None,
                );
                continue;
            }
            let Some(id) = e.attr("ID") else {
                self.err(
                    e.line,
                    e.col,
                    format!("<{}> in <TreeNodesModel> needs an ID", e.name),
                    None,
                );
                continue;
            };
            if e.name == "SubTree" || by_xml(&id.value).is_some() || is_haul_control(&id.value) {
                continue;
            }
            let Some(spec) = self.leaf(&id.value) else {
                let names = self.known_names();
                let hint = closest(&id.value, names.iter().map(String::as_str))
                    .map(|c| format!("did you mean `{c}`?"));
                self.err(
                    id.line,
                    id.col,
                    format!(
                        "<TreeNodesModel> declares `{}`, which is not a registered node",
                        id.value
                    ),
                    hint.or(Some(
                        "`bt-run --list-nodes` lists the registered leaves (CamelCase in XML)"
                            .into(),
                    )),
                );
                continue;
            };
            let spec = spec.clone();
            for p in &e.children {
                let dir = match p.name.as_str() {
                    "input_port" => PortDir::In,
                    "output_port" => PortDir::Out,
                    "inout_port" => PortDir::InOut,
                    "MetadataFields" => continue,
                    other => {
                        self.err(p.line, p.col, format!("unknown element <{other}> in a node model (known: input_port, output_port, inout_port)"), None);
                        continue;
                    }
                };
                let Some(name) = p.attr("name") else {
                    self.err(p.line, p.col, format!("<{}> needs a name", p.name), None);
                    continue;
                };
                let Some(ps) = spec.ports.iter().find(|s| s.name == name.value) else {
                    let hint = closest(&name.value, spec.ports.iter().map(|s| s.name))
                        .map(|c| format!("did you mean `{c}`?"));
                    self.err(
                        name.line,
                        name.col,
                        format!(
                            "the model of `{}` declares port `{}`, which `{}` does not have",
                            id.value, name.value, spec.name
                        ),
                        hint,
                    );
                    continue;
                };
                if ps.dir != dir {
                    self.err(
                        p.line,
                        p.col,
                        format!(
                            "port `{}` of `{}` is declared {} in the model but is an {} port",
                            ps.name,
                            id.value,
                            p.name,
                            ps.dir.name()
                        ),
                        None,
                    );
                }
                if let Some(t) = p.attr("type")
                    && !type_matches(&t.value, ps.ty)
                {
                    self.err(
                        t.line,
                        t.col,
                        format!(
                            "port `{}` of `{}` has type `{}` in the model but is {}",
                            ps.name,
                            id.value,
                            t.value,
                            ps.ty.name()
                        ),
                        xml_names::type_name(ps.ty).map(|n| format!("write type=\"{n}\"")),
                    );
                }
            }
        }
    }
}
