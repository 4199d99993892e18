//! Shared helpers for the engine's integration tests: a logging probe leaf and a runner that
//! renders each tick as the ascii view plus the probe's lifecycle calls.

#![allow(dead_code)]

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, Loader, PortSpec, PortType, Registry, Status, TickCtx, Tree,
    Value,
};

/// The user context of the tests: a log of leaf lifecycle calls.
pub type Log = Vec<String>;

/// A stateful leaf that logs `name.on_start` / `name.on_running` / `name.on_halted` into the
/// user context and returns its `statuses` one per call (the last repeats).
pub struct Probe {
    name: In<Rc<str>>,
    statuses: In<Rc<[Value]>>,
    calls: usize,
}

impl Probe {
    fn next(&mut self, ctx: &mut TickCtx<'_, Log>, what: &str) -> Status {
        let name = ctx.read(&self.name).unwrap_or_else(|_| "?".into());
        ctx.user().push(format!("{name}.{what}"));
        let list = ctx
            .read(&self.statuses)
            .unwrap_or_else(|_| Rc::from(Vec::new()));
        let i = self.calls.min(list.len().saturating_sub(1));
        self.calls += 1;
        match list.get(i) {
            Some(Value::Str(s)) => Status::from_name(s).unwrap_or(Status::Failure),
            _ => Status::Failure,
        }
    }
}

impl Leaf<Log> for Probe {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, Log>) -> Status {
        self.calls = 0;
        self.next(ctx, "on_start")
    }
    fn on_running(&mut self, ctx: &mut TickCtx<'_, Log>) -> Status {
        self.next(ctx, "on_running")
    }
    fn on_halted(&mut self, ctx: &mut TickCtx<'_, Log>) {
        let name = ctx.read(&self.name).unwrap_or_else(|_| "?".into());
        ctx.user().push(format!("{name}.on_halted"));
    }
}

/// A registry with the stateful `probe` leaf and the synchronous `sync_probe` leaf.
pub fn registry() -> Registry<Log> {
    let mut r = Registry::new();
    r.register(
        LeafSpec {
            name: "probe",
            doc: "logs its lifecycle calls and returns `statuses` one per call",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input("label", PortType::String, "label in the log"),
                PortSpec::input(
                    "statuses",
                    PortType::List,
                    "statuses returned per call; the last repeats",
                )
                .with_default(Value::List(Rc::from(vec![Value::Str("success".into())]))),
            ],
        },
        |p| {
            Ok(Box::new(Probe {
                name: p.input("label")?,
                statuses: p.input("statuses")?,
                calls: 0,
            }) as Box<dyn Leaf<Log>>)
        },
    )
    .expect("probe registers");
    r.register_sync(
        LeafSpec {
            name: "sync_probe",
            doc: "a synchronous leaf: logs `label.tick` on every call and returns `statuses` one per call",
            kind: LeafKind::Condition,
            ports: vec![
                PortSpec::input("label", PortType::String, "label in the log"),
                PortSpec::input(
                    "statuses",
                    PortType::List,
                    "statuses returned per call; the last repeats",
                )
                .with_default(Value::List(Rc::from(vec![Value::Str("success".into())]))),
            ],
        },
        |p| {
            let name: In<Rc<str>> = p.input("label")?;
            let statuses: In<Rc<[Value]>> = p.input("statuses")?;
            let mut calls = 0usize;
            Ok(move |ctx: &mut TickCtx<'_, Log>| {
                let label = ctx.read(&name).unwrap_or_else(|_| "?".into());
                ctx.user().push(format!("{label}.tick"));
                let list = ctx.read(&statuses).unwrap_or_else(|_| Rc::from(Vec::new()));
                let i = calls.min(list.len().saturating_sub(1));
                calls += 1;
                match list.get(i) {
                    Some(Value::Str(s)) => Status::from_name(s).unwrap_or(Status::Failure),
                    _ => Status::Failure,
                }
            })
        },
    )
    .expect("sync_probe registers");
    r
}

/// Loads `yaml` (panics with the diagnostics if it does not load: tests only).
pub fn load(reg: &Registry<Log>, yaml: &str) -> Tree<Log> {
    match Loader::new(reg).load_str(yaml, "test.yaml") {
        Ok(t) => t,
        Err(e) => panic!("tree did not load:\n{e}"),
    }
}

/// Ticks `yaml` `ticks` times at t = 0, 0.01, ... s (stopping early only if `stop_when_done`
/// and the root completes) and renders every tick: the ascii view, then the probe calls.
pub fn run(yaml: &str, ticks: usize) -> String {
    let reg = registry();
    let mut tree = load(&reg, yaml);
    let mut log = Log::new();
    let mut out = String::new();
    for k in 0..ticks {
        log.clear();
        tree.tick(k as f64 * 0.01, &mut log);
        out.push_str(&tree.ascii_tick());
        if !log.is_empty() {
            out.push_str(&format!("  calls: {}\n", log.join(", ")));
        }
    }
    out
}

/// Ticks `yaml` `ticks` times at t = 0, 0.01, ... s and returns one line per tick: the root's
/// result, then the lifecycle calls of that tick (`"running: a.on_start, b.tick"`).
pub fn ticks(yaml: &str, ticks: usize) -> Vec<String> {
    let reg = registry();
    let mut tree = load(&reg, yaml);
    ticks_of(&mut tree, ticks)
}

/// As [`ticks`], on a tree already loaded (ticking goes on from its current tick count).
pub fn ticks_of(tree: &mut Tree<Log>, ticks: usize) -> Vec<String> {
    let mut out = Vec::new();
    for _ in 0..ticks {
        let mut log = Log::new();
        let t = tree.tick_count() as f64 * 0.01;
        let s = tree.tick(t, &mut log);
        out.push(format!("{s}: {}", log.join(", ")));
    }
    out
}
