//! Instantiating a `state_machine`: one `state` node per state, each with its child.

use super::Instantiator;
use crate::exec::{Next, StateRow};
use crate::load::compile::DNode;
use crate::load::fsm::{FsmDef, STATUS_OUTCOMES, Target};
use crate::tree::{Kind, Node, NodeMeta};
use std::rc::Rc;

impl<C: 'static> Instantiator<'_, C> {
    /// The states of a machine: one `state` node per state (path `.../machine/STATE`), each
    /// with its child below it; returns the machine's kind.
    pub(super) fn build_fsm(
        &mut self,
        id: u32,
        d: &DNode,
        f: &FsmDef,
        scope: usize,
        path: &str,
        depth: u32,
    ) -> Kind {
        let to_next = |t: Target| match t {
            Target::State(i) => Next::State(i as u32),
            Target::Success => Next::Success,
            Target::Failure => Next::Failure,
        };
        let mut rows = Vec::with_capacity(f.states.len());
        for (st, child) in f.states.iter().zip(&d.children) {
            let sid = self.nodes.len() as u32;
            let spath: Rc<str> = Rc::from(format!("{path}/{}", st.name));
            self.nodes.push(Node::new(Kind::State));
            self.children.push(Vec::new());
            self.meta.push(NodeMeta {
                type_name: Rc::from("state"),
                name: Some(st.name.clone()),
                path: spath.clone(),
                depth: depth + 1,
                loc: st.loc.clone(),
                tree_name: None,
            });
            self.children[id as usize].push(sid);
            let seg = child
                .name
                .clone()
                .unwrap_or_else(|| child.type_name.clone());
            let cid = self.build(child, scope, Rc::from(format!("{spath}/{seg}")), depth + 2);
            self.children[sid as usize].push(cid);
            let outcome = st.outcome.as_ref().map(|p| self.bind(scope, p, None));
            let find = |o: &str| {
                st.on
                    .iter()
                    .find(|(n, _)| &**n == o)
                    .map_or(Next::Failure, |(_, t)| to_next(*t))
            };
            rows.push(StateRow {
                on_success: find("success"),
                on_failure: find("failure"),
                outcome,
                named: st
                    .on
                    .iter()
                    .filter(|(n, _)| !STATUS_OUTCOMES.contains(&&**n))
                    .map(|(n, t)| (n.clone(), to_next(*t)))
                    .collect(),
            });
        }
        Kind::StateMachine {
            rows: rows.into_boxed_slice(),
            initial: f.initial as u32,
        }
    }
}
