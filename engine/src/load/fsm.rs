//! Compiling a `state_machine` node: named states, each with one child node, transitions keyed
//! on the child's outcome, an `initial` state and the terminal outcomes `success` / `failure`.
//! Every structural mistake (unknown or unreachable state, missing transition, ...) is reported
//! where it is written. The semantics are in `exec/state_machine.rs` and
//! `docs/tree-authoring.md` ("State machines").

use std::rc::Rc;

use super::compile::{Compiler, DNode, DPort, PortVal, What};
use super::diag::Loc;
use super::literal::key_ref;
use super::scripts;
use super::yaml::{YKind, YNode};
use crate::names::closest;
use crate::ports::PortDir;
use crate::value::PortType;

/// The outcomes a state's child always has (its completed status).
pub(crate) const STATUS_OUTCOMES: [&str; 2] = ["success", "failure"];
const FSM_KEYS: [&str; 3] = ["name", "initial", "states"];
const STATE_KEYS: [&str; 3] = ["child", "on", "outcome"];

/// Where a transition goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Target {
    /// Enter the state with this index (declaration order).
    State(usize),
    /// End the machine with success.
    Success,
    /// End the machine with failure.
    Failure,
}

/// One checked state.
#[derive(Clone, Debug)]
pub(crate) struct StateDef {
    pub(crate) name: Rc<str>,
    pub(crate) loc: Loc,
    /// The `{key}` whose string value names the outcome when the child completes.
    pub(crate) outcome: Option<DPort>,
    /// Transitions: outcome -> target, in the written order (`success` and `failure` included).
    pub(crate) on: Vec<(Rc<str>, Target)>,
}

/// A checked state machine; its states' children are the `DNode`'s children, in order.
#[derive(Clone, Debug)]
pub(crate) struct FsmDef {
    pub(crate) initial: usize,
    pub(crate) states: Vec<StateDef>,
}

/// A state as written, before targets are resolved.
struct RawState<'y> {
    name: Rc<str>,
    key: &'y YNode,
    outcome: Option<DPort>,
    on: Vec<(&'y str, &'y YNode, &'y YNode)>,
}

impl<C: 'static> Compiler<'_, C> {
    /// Compiles `state_machine: {name, initial, states}`.
    pub(crate) fn state_machine(
        &mut self,
        n: &YNode,
        ty_node: &YNode,
        body: Option<&YNode>,
        depth: usize,
    ) -> DNode {
        let mut d = DNode {
            type_name: Rc::from("state_machine"),
            name: None,
            loc: self.l(n),
            what: What::Invalid,
            ports: vec![],
            children: vec![],
            script: None,
            attrs: None,
        };
        let Some(YNode {
            kind: YKind::Map(m),
            ..
        }) = body
        else {
            self.diags.err(
                &self.l(ty_node),
                "`state_machine` needs `initial: STATE` and `states: {STATE: {child: NODE, on: {success: ..., failure: ...}}}`",
                Some("see docs/tree-authoring.md, State machines".into()),
            );
            return d;
        };
        let mut ok = true;
        let mut initial: Option<&YNode> = None;
        let mut states_node: Option<&YNode> = None;
        for (k, v) in m {
            match k.scalar() {
                Some("name") => match v.scalar().filter(|s| !v.is_null() && !s.contains('/')) {
                    Some(s) => d.name = Some(Rc::from(s)),
                    None => {
                        ok = false;
                        self.diags.err(
                            &self.l(v),
                            format!("`name` is a string without `/`, found {}", v.describe()),
                            None,
                        );
                    }
                },
                Some("initial") => initial = Some(v),
                Some("states") => states_node = Some(v),
                // Pre/post-condition attributes (`_skipIf`, ...), as on any node.
                Some(other)
                    if scripts::attribute(self.diags, &self.file, &mut d.attrs, k, other, v) => {}
                Some(other) => {
                    ok = false;
                    let hint = closest(other, FSM_KEYS).map(|c| format!("did you mean `{c}`?"));
                    self.diags.err(
                        &self.l(k),
                        format!(
                            "`state_machine` has no field `{other}` (fields: name, initial, states)"
                        ),
                        hint.or(Some("transitions go under each state's `on:`".into())),
                    );
                }
                None => {
                    ok = false;
                    self.diags
                        .err(&self.l(k), "state_machine fields are names", None);
                }
            }
        }
        let raw = match states_node {
            None => {
                self.diags.err(
                    &self.l(ty_node),
                    "`state_machine` needs `states:`, a mapping of state names to states",
                    None,
                );
                return d;
            }
            Some(s) => self.raw_states(s, depth, &mut d.children, &mut ok),
        };
        if raw.is_empty() {
            return d;
        }
        let names: Vec<&str> = raw.iter().map(|s| &*s.name).collect();
        let initial = match initial {
            None => {
                self.diags.err(
                    &self.l(ty_node),
                    "`state_machine` needs `initial:`, the state it starts in",
                    Some(format!("add `initial: {}`", names[0])),
                );
                None
            }
            Some(v) => match v.scalar().filter(|_| !v.is_null()) {
                Some(s) => match names.iter().position(|x| *x == s) {
                    Some(i) => Some(i),
                    None => {
                        let hint = closest(s, names.iter().copied())
                            .map(|c| format!("did you mean `{c}`?"))
                            .or(Some(format!("states: {}", names.join(", "))));
                        self.diags.err(
                            &self.l(v),
                            format!("initial state `{s}` is not a state of this machine"),
                            hint,
                        );
                        None
                    }
                },
                None => {
                    self.diags.err(
                        &self.l(v),
                        format!("`initial` is a state name, found {}", v.describe()),
                        None,
                    );
                    None
                }
            },
        };
        let mut states = Vec::new();
        for r in &raw {
            states.push(self.resolve_state(r, &names, &mut ok));
        }
        let Some(initial) = initial else { return d };
        // Reachability from the initial state.
        let mut seen = vec![false; states.len()];
        let mut stack = vec![initial];
        while let Some(i) = stack.pop() {
            if std::mem::replace(&mut seen[i], true) {
                continue;
            }
            for (_, t) in &states[i].on {
                if let Target::State(j) = t {
                    stack.push(*j);
                }
            }
        }
        for (i, s) in states.iter().enumerate() {
            if !seen[i] {
                ok = false;
                self.diags.err(
                    &s.loc,
                    format!(
                        "state `{}` is unreachable: no transition from `initial` (`{}`) leads to it",
                        s.name, names[initial]
                    ),
                    Some("remove it, or name it as the target of a transition".into()),
                );
            }
        }
        if ok && d.children.len() == states.len() {
            d.what = What::StateMachine(Rc::new(FsmDef { initial, states }));
        }
        d
    }

    /// Reads `states:`; compiles each state's child into `children` (one per state, in order).
    fn raw_states<'y>(
        &mut self,
        v: &'y YNode,
        depth: usize,
        children: &mut Vec<DNode>,
        ok: &mut bool,
    ) -> Vec<RawState<'y>> {
        let YKind::Map(m) = &v.kind else {
            self.diags.err(
                &self.l(v),
                format!(
                    "`states` maps state names to `{{child: NODE, on: {{...}}}}`, found {}",
                    v.describe()
                ),
                None,
            );
            return vec![];
        };
        if m.is_empty() {
            self.diags.err(
                &self.l(v),
                "`states` is empty: a machine has 1 or more states",
                None,
            );
            return vec![];
        }
        let mut out: Vec<RawState<'y>> = Vec::new();
        for (k, body) in m {
            let Some(name) = k.scalar().filter(|_| !k.is_null()) else {
                self.diags.err(&self.l(k), "state names are strings", None);
                *ok = false;
                continue;
            };
            if STATUS_OUTCOMES.contains(&name) || name.contains('/') || name.is_empty() {
                self.diags.err(
                    &self.l(k),
                    format!("`{name}` cannot name a state"),
                    Some("`success` and `failure` are the machine's own outcomes; state names have no `/`".into()),
                );
                *ok = false;
                continue;
            }
            if out.iter().any(|s| &*s.name == name) {
                self.diags
                    .err(&self.l(k), format!("state `{name}` is defined twice"), None);
                *ok = false;
                continue;
            }
            let YKind::Map(fields) = &body.kind else {
                self.diags.err(
                    &self.l(body),
                    format!(
                        "state `{name}` is a mapping `{{child: NODE, on: {{...}}}}`, found {}",
                        body.describe()
                    ),
                    None,
                );
                *ok = false;
                continue;
            };
            let mut child = None;
            let mut on = Vec::new();
            let mut outcome = None;
            let mut has_on = false;
            for (fk, fv) in fields {
                match fk.scalar() {
                    Some("child") => child = Some(fv),
                    Some("on") => {
                        has_on = true;
                        match &fv.kind {
                            YKind::Map(tm) => {
                                for (ok_node, tv) in tm {
                                    match ok_node.scalar().filter(|_| !ok_node.is_null()) {
                                        Some(o) if on.iter().any(|(x, _, _)| *x == o) => {
                                            self.diags.err(
                                                &self.l(ok_node),
                                                format!("outcome `{o}` is given twice"),
                                                None,
                                            );
                                            *ok = false;
                                        }
                                        Some(o) => on.push((o, ok_node, tv)),
                                        None => {
                                            self.diags.err(
                                                &self.l(ok_node),
                                                "outcomes are names",
                                                None,
                                            );
                                            *ok = false;
                                        }
                                    }
                                }
                            }
                            _ => {
                                self.diags.err(
                                    &self.l(fv),
                                    format!(
                                        "`on` maps outcomes to states (or success|failure), found {}",
                                        fv.describe()
                                    ),
                                    None,
                                );
                                *ok = false;
                            }
                        }
                    }
                    Some("outcome") => match key_ref(fv) {
                        Ok(Some(r)) => {
                            outcome = Some(DPort {
                                val: PortVal::Ref(r),
                                dir: PortDir::In,
                                ty: PortType::String,
                                loc: self.l(fv),
                            })
                        }
                        Ok(None) => {
                            self.diags.err(
                                &self.l(fv),
                                format!(
                                    "`outcome` is a blackboard key, \"{{key}}\", found {}",
                                    fv.describe()
                                ),
                                Some("the child writes the outcome's name into that key".into()),
                            );
                            *ok = false;
                        }
                        Err(e) => {
                            self.diags.err(&self.l(fv), e, None);
                            *ok = false;
                        }
                    },
                    Some(other) => {
                        let hint =
                            closest(other, STATE_KEYS).map(|c| format!("did you mean `{c}`?"));
                        self.diags.err(
                            &self.l(fk),
                            format!("a state has no field `{other}` (fields: child, on, outcome)"),
                            hint,
                        );
                        *ok = false;
                    }
                    None => {
                        self.diags.err(&self.l(fk), "state fields are names", None);
                        *ok = false;
                    }
                }
            }
            let Some(child) = child else {
                self.diags.err(
                    &self.l(k),
                    format!("state `{name}` needs `child:`, the node it runs"),
                    Some("a subtree runs as `child: {subtree: {tree: NAME}}`".into()),
                );
                *ok = false;
                continue;
            };
            if !has_on {
                self.diags.err(
                    &self.l(k),
                    format!("state `{name}` needs `on:`, its transitions"),
                    Some("e.g. `on: {success: next_state, failure: failure}`".into()),
                );
                *ok = false;
            }
            if depth >= super::yaml::MAX_DEPTH {
                self.diags
                    .err(&self.l(child), "tree nested too deeply", None);
                *ok = false;
                continue;
            }
            children.push(self.node(child, depth + 1));
            out.push(RawState {
                name: Rc::from(name),
                key: k,
                outcome,
                on,
            });
        }
        if out.len() != children.len() {
            *ok = false;
        }
        out
    }

    /// Resolves one state's transitions against the state names and checks them.
    fn resolve_state(&mut self, r: &RawState<'_>, names: &[&str], ok: &mut bool) -> StateDef {
        let mut on = Vec::new();
        for (o, onode, tv) in &r.on {
            if !STATUS_OUTCOMES.contains(o) && r.outcome.is_none() {
                self.diags.err(
                    &self.l(onode),
                    format!("outcome `{o}` of state `{}` can never happen: without `outcome:` a state's outcomes are success and failure", r.name),
                    Some(format!("add `outcome: \"{{key}}\"` to state `{}`: its child writes the outcome's name there", r.name)),
                );
                *ok = false;
                continue;
            }
            let Some(t) = tv.scalar().filter(|_| !tv.is_null()) else {
                self.diags.err(
                    &self.l(tv),
                    format!(
                        "a transition goes to a state name or success|failure, found {}",
                        tv.describe()
                    ),
                    None,
                );
                *ok = false;
                continue;
            };
            let target = match t {
                "success" => Target::Success,
                "failure" => Target::Failure,
                s => match names.iter().position(|x| *x == s) {
                    Some(i) => Target::State(i),
                    None => {
                        let cands = names.iter().copied().chain(STATUS_OUTCOMES);
                        let hint = closest(s, cands)
                            .map(|c| format!("did you mean `{c}`?"))
                            .or(Some(format!(
                                "states: {}; or end the machine with success|failure",
                                names.join(", ")
                            )));
                        self.diags.err(
                            &self.l(tv),
                            format!(
                                "state `{}` goes to `{s}` on `{o}`, but there is no state `{s}`",
                                r.name
                            ),
                            hint,
                        );
                        *ok = false;
                        continue;
                    }
                },
            };
            on.push((Rc::from(*o), target));
        }
        for must in STATUS_OUTCOMES {
            if !r.on.iter().any(|(o, _, _)| *o == must) {
                self.diags.err(
                    &self.l(r.key),
                    format!("state `{}` has no transition for `{must}`", r.name),
                    Some(format!(
                        "every state says where `success` and `failure` go: add `{must}: STATE` (or `{must}: {must}` to end the machine)"
                    )),
                );
                *ok = false;
            }
        }
        if r.outcome.is_some() && r.on.iter().all(|(o, _, _)| STATUS_OUTCOMES.contains(o)) {
            self.diags.err(
                &self.l(r.key),
                format!(
                    "state `{}` reads `outcome:` but `on:` names no outcome besides success and failure",
                    r.name
                ),
                Some("add the outcome names the child writes, or remove `outcome:`".into()),
            );
            *ok = false;
        }
        StateDef {
            name: r.name.clone(),
            loc: self.l(r.key),
            outcome: r.outcome.clone(),
            on,
        }
    }
}
