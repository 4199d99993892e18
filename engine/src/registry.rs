//! The node registry: leaves registered by name with their ports, docs and a factory.

use std::fmt;

use crate::builtins::{self, BUILTINS};
use crate::leaf::{Leaf, TickCtx};
use crate::names::is_snake_case;
use crate::ports::{PortIndex, PortSpec};
use crate::status::Status;
use crate::value::PortType;

/// What kind of leaf a registered node is (for `--list-nodes` and DOT shapes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LeafKind {
    /// May return `Running` and be halted.
    Action,
    /// Returns `Success` or `Failure` at once.
    Condition,
}

/// The declaration of a registered leaf.
#[derive(Clone, Debug)]
pub struct LeafSpec {
    /// Node type name as written in YAML: snake_case, e.g. `probe_lift`.
    pub name: &'static str,
    /// One-line documentation.
    pub doc: &'static str,
    /// Action or condition.
    pub kind: LeafKind,
    /// Declared ports, in order.
    pub ports: Vec<PortSpec>,
}

/// Builds one leaf instance; receives the instance's ports to take typed handles from.
pub type LeafFactory<C> = Box<dyn Fn(&PortIndex<'_>) -> Result<Box<dyn Leaf<C>>, String>>;

/// Why a registration was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegistryError(pub String);

impl fmt::Display for RegistryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RegistryError {}

/// All leaf types a loader may instantiate, besides the built-ins.
pub struct Registry<C> {
    pub(crate) entries: Vec<(LeafSpec, LeafFactory<C>)>,
    /// Enum values scripts may name (BehaviorTree.CPP's `registerScriptingEnum`).
    pub(crate) enums: Vec<(String, i64)>,
}

impl<C> Default for Registry<C> {
    fn default() -> Self {
        Registry {
            entries: Vec::new(),
            enums: Vec::new(),
        }
    }
}

struct FnLeaf<F>(F);

impl<C, F: FnMut(&mut TickCtx<'_, C>) -> Status> Leaf<C> for FnLeaf<F> {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, C>) -> Status {
        (self.0)(ctx)
    }
    fn on_running(&mut self, ctx: &mut TickCtx<'_, C>) -> Status {
        (self.0)(ctx)
    }
    fn is_sync(&self) -> bool {
        true
    }
}

impl<C: 'static> Registry<C> {
    /// An empty registry (the built-ins are always available).
    pub fn new() -> Self {
        Self::default()
    }

    /// Registers a stateful leaf. The name must be snake_case, unique, and not a built-in;
    /// port names must be unique.
    pub fn register(
        &mut self,
        spec: LeafSpec,
        factory: impl Fn(&PortIndex<'_>) -> Result<Box<dyn Leaf<C>>, String> + 'static,
    ) -> Result<(), RegistryError> {
        if !is_snake_case(spec.name) {
            return Err(RegistryError(format!(
                "leaf name `{}` is not snake_case",
                spec.name
            )));
        }
        if builtins::find(spec.name).is_some()
            || matches!(spec.name, "subtree" | "state_machine" | "state")
        {
            return Err(RegistryError(format!(
                "leaf name `{}` is a built-in node",
                spec.name
            )));
        }
        if self.find(spec.name).is_some() {
            return Err(RegistryError(format!(
                "leaf `{}` is already registered",
                spec.name
            )));
        }
        for (i, p) in spec.ports.iter().enumerate() {
            if matches!(p.name, "name" | "child" | "children") || !is_snake_case(p.name) {
                return Err(RegistryError(format!(
                    "leaf `{}`: port name `{}` is reserved or not snake_case (`name`, `child`, `children` structure a node)",
                    spec.name, p.name
                )));
            }
            if spec.ports[..i].iter().any(|q| q.name == p.name) {
                return Err(RegistryError(format!(
                    "leaf `{}`: port `{}` declared twice",
                    spec.name, p.name
                )));
            }
            if matches!(p.default, crate::ports::PortDefault::Value(_))
                && p.dir != crate::ports::PortDir::In
            {
                return Err(RegistryError(format!(
                    "leaf `{}`: port `{}` is not an input and cannot have a literal default",
                    spec.name, p.name
                )));
            }
        }
        self.entries.push((spec, Box::new(factory)));
        Ok(())
    }

    /// Registers a synchronous leaf (a condition or an instant action): `make` builds, per
    /// instance, a closure called on every tick that returns `Success` or `Failure`. As
    /// BehaviorTree.CPP's `SyncActionNode` / `ConditionNode`, it runs every time it is ticked,
    /// even if it finished on an earlier tick and was not reset since.
    pub fn register_sync<F>(
        &mut self,
        spec: LeafSpec,
        make: impl Fn(&PortIndex<'_>) -> Result<F, String> + 'static,
    ) -> Result<(), RegistryError>
    where
        F: FnMut(&mut TickCtx<'_, C>) -> Status + 'static,
    {
        self.register(spec, move |ports| {
            Ok(Box::new(FnLeaf(make(ports)?)) as Box<dyn Leaf<C>>)
        })
    }

    /// Registers an enum value that scripts may name, e.g. `("RED", 1)` (BehaviorTree.CPP's
    /// `registerScriptingEnum`): in a script, the name is the int. Enum names are looked up
    /// before blackboard keys, so a key of the same name cannot be read by scripts.
    pub fn register_script_enum(&mut self, name: &str, value: i64) -> Result<(), RegistryError> {
        let ident = name.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !ident || name == "true" || name == "false" {
            return Err(RegistryError(format!(
                "script enum `{name}` is not a name (letters, digits and `_`, not `true`/`false`)"
            )));
        }
        match self.enums.iter().find(|(n, _)| n == name) {
            Some((_, v)) if *v != value => Err(RegistryError(format!(
                "script enum `{name}` is already registered as {v}"
            ))),
            Some(_) => Ok(()),
            None => {
                self.enums.push((name.to_string(), value));
                Ok(())
            }
        }
    }

    /// Registers several enum values (see [`Registry::register_script_enum`]).
    pub fn register_script_enums(&mut self, values: &[(&str, i64)]) -> Result<(), RegistryError> {
        values
            .iter()
            .try_for_each(|(n, v)| self.register_script_enum(n, *v))
    }

    /// The value of the script enum `name`, if registered.
    pub fn script_enum(&self, name: &str) -> Option<i64> {
        self.enums.iter().find(|(n, _)| n == name).map(|(_, v)| *v)
    }

    /// The spec of a registered leaf.
    pub fn find(&self, name: &str) -> Option<&LeafSpec> {
        self.entries.iter().map(|(s, _)| s).find(|s| s.name == name)
    }

    /// Restricts every registered leaf's string input port named `port` to `values`: the
    /// port's type becomes `enum(values)`, so a literal that is not one of them is a located
    /// load error with the closest value suggested (a name known only at run time, such as
    /// the strategies found in a directory). Returns how many ports were restricted.
    pub fn restrict_string_inputs(&mut self, port: &str, values: &'static [&'static str]) -> usize {
        let mut n = 0;
        for (spec, _) in &mut self.entries {
            for p in &mut spec.ports {
                if p.name == port
                    && p.dir == crate::ports::PortDir::In
                    && matches!(p.ty, PortType::String | PortType::Enum(_))
                {
                    p.ty = PortType::Enum(values);
                    n += 1;
                }
            }
        }
        n
    }

    pub(crate) fn index_of(&self, name: &str) -> Option<usize> {
        self.entries.iter().position(|(s, _)| s.name == name)
    }

    /// Registered leaf specs, in registration order.
    pub fn leaves(&self) -> impl Iterator<Item = &LeafSpec> {
        self.entries.iter().map(|(s, _)| s)
    }

    /// Every known node type name: built-ins, `subtree`, `state_machine`, then registered leaves.
    pub fn all_names(&self) -> Vec<&'static str> {
        let mut v: Vec<&'static str> = BUILTINS.iter().map(|b| b.name).collect();
        v.push("subtree");
        v.push("state_machine");
        v.extend(self.entries.iter().map(|(s, _)| s.name));
        v
    }

    /// The reference a tree author needs: every node with its children count, ports and docs.
    pub fn describe(&self) -> String {
        use std::fmt::Write;
        let mut out = String::new();
        let port_lines = |out: &mut String, ports: &[PortSpec]| {
            for p in ports {
                let def = match &p.default {
                    crate::ports::PortDefault::Required => "required".to_string(),
                    crate::ports::PortDefault::Value(v) => format!("default: {v}"),
                    crate::ports::PortDefault::Key(k) => format!("default: {{{k}}}"),
                };
                let _ = writeln!(
                    out,
                    "    {:<12} {:<5} {:<22} {:<16} {}",
                    p.name,
                    p.dir.name(),
                    p.ty.name(),
                    def,
                    p.doc
                );
            }
        };
        for cat in ["control", "decorator", "leaf"] {
            let _ = writeln!(out, "# built-in {cat}s");
            for b in BUILTINS.iter().filter(|b| b.category == cat) {
                let _ = writeln!(out, "{}  [{}]  {}", b.name, b.children.describe(), b.doc);
                port_lines(&mut out, &(b.ports)());
            }
            if cat == "decorator" {
                let _ = writeln!(
                    out,
                    "subtree  [no children]  Runs the tree named `tree` in its own blackboard scope."
                );
                let _ = writeln!(
                    out,
                    "    {:<12} {:<5} {:<22} {:<16} name of a tree in `trees:` (this file or an include)",
                    "tree", "in", "string", "required"
                );
                let _ = writeln!(
                    out,
                    "    {:<12} {:<5} {:<22} {:<16} remapping: inner key -> \"{{outer_key}}\", \"{{=}}\" (same name) or a literal",
                    "ports", "in", "map", "default: {}"
                );
                let _ = writeln!(
                    out,
                    "    {:<12} {:<5} {:<22} {:<16} true: keys not under `ports` (and not `_private`) are the parent's",
                    "_autoremap", "in", "bool", "default: false"
                );
                let _ = writeln!(
                    out,
                    "state_machine  [one child per state]  Runs the `initial` state's child, then follows `on:` transitions by outcome until one ends the machine (docs/tree-authoring.md, State machines)."
                );
                for (f, ty, def, doc) in [
                    (
                        "name",
                        "string",
                        "optional",
                        "optional name, in traces and errors",
                    ),
                    ("initial", "string", "required", "the state entered first"),
                    (
                        "states",
                        "map",
                        "required",
                        "state name -> {child: NODE, on: {OUTCOME: STATE|success|failure}, outcome: \"{key}\"}",
                    ),
                    (
                        "  child",
                        "node",
                        "required",
                        "the node the state runs (a subtree too)",
                    ),
                    (
                        "  on",
                        "map",
                        "required",
                        "outcome -> next state, or success|failure to end; `success` and `failure` are required",
                    ),
                    (
                        "  outcome",
                        "key",
                        "optional",
                        "\"{key}\" holding an outcome name when the child completes; used if `on` has it",
                    ),
                ] {
                    let _ = writeln!(out, "    {f:<12} {:<5} {ty:<22} {def:<16} {doc}", "in");
                }
            }
            let _ = writeln!(out);
        }
        if !self.entries.is_empty() {
            let _ = writeln!(out, "# registered leaves");
            for (s, _) in &self.entries {
                let kind = match s.kind {
                    LeafKind::Action => "action",
                    LeafKind::Condition => "condition",
                };
                let _ = writeln!(out, "{}  [{kind}]  {}", s.name, s.doc);
                port_lines(&mut out, &s.ports);
            }
        }
        out
    }
}
