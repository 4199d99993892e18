//! Typed ports of registered leaves, the user context, typed and traced blackboard writes,
//! the registry's naming rules, and name hints across spellings.

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, Loader, Out, PortSpec, PortType, Registry, Status, TickCtx,
    TraceEvent, Value,
};

/// User context of these tests: a pretend controller with a force reading.
struct Ctl {
    force_n: f64,
    halted: u32,
}

/// Reads `scale` (float), multiplies the controller's force and writes `[f, 0, 0]` to `out`.
struct Scale {
    scale: In<f64>,
    out: Out<[f64; 3]>,
}

impl Leaf<Ctl> for Scale {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, Ctl>) -> Status {
        let Ok(k) = ctx.read(&self.scale) else {
            return Status::Failure;
        };
        let f = ctx.user().force_n * k;
        match ctx.write(&self.out, [f, 0.0, 0.0]) {
            Ok(()) => Status::Running,
            Err(_) => Status::Failure,
        }
    }
    fn on_running(&mut self, _ctx: &mut TickCtx<'_, Ctl>) -> Status {
        Status::Success
    }
    fn on_halted(&mut self, ctx: &mut TickCtx<'_, Ctl>) {
        ctx.user().halted += 1;
    }
}

fn registry() -> Registry<Ctl> {
    let mut r = Registry::new();
    r.register(
        LeafSpec {
            name: "scale_force",
            doc: "writes force * scale as a vec3",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input("scale", PortType::Float, "factor").with_default(Value::Float(1.0)),
                PortSpec::output("out", PortType::Vec3, "scaled force, N"),
            ],
        },
        |p| {
            Ok(Box::new(Scale {
                scale: p.input("scale")?,
                out: p.output("out")?,
            }) as Box<dyn Leaf<Ctl>>)
        },
    )
    .expect("registers");
    r.register_sync(
        LeafSpec {
            name: "is_heavy",
            doc: "force above 100 N",
            kind: LeafKind::Condition,
            ports: vec![],
        },
        |_| {
            Ok(|ctx: &mut TickCtx<'_, Ctl>| {
                if ctx.user().force_n > 100.0 {
                    Status::Success
                } else {
                    Status::Failure
                }
            })
        },
    )
    .expect("registers");
    r
}

#[test]
fn leaves_read_typed_ports_use_the_user_context_and_writes_are_traced() {
    let reg = registry();
    let yaml = r#"
blackboard: {k: 2}
trees:
  Main:
    sequence:
      - is_heavy
      - scale_force: {scale: "{k}", out: "{f}"}
      - check: {key: "{f}", value: [300.0, 0, 0]}
"#;
    let mut t = Loader::new(&reg).load_str(yaml, "t.yaml").expect("loads");
    t.set_tracing(true);
    let mut ctl = Ctl {
        force_n: 150.0,
        halted: 0,
    };
    assert_eq!(t.tick(0.0, &mut ctl), Status::Running);
    // k is an int widened to float: 150 N * 2 = 300 N.
    assert_eq!(
        t.blackboard().get_by_name("f"),
        Some(&Value::Vec3([300.0, 0.0, 0.0]))
    );
    let ev = t.take_events();
    let writes: Vec<_> = ev
        .iter()
        .filter(|e| matches!(e, TraceEvent::Write { .. }))
        .collect();
    assert_eq!(writes.len(), 1);
    let j = t.event_json(writes[0]);
    assert_eq!(j["key"], "f");
    assert_eq!(j["value"], serde_json::json!([300.0, 0.0, 0.0]));
    assert_eq!(j["tick"], 1);
    assert_eq!(t.tick(0.01, &mut ctl), Status::Success);
    ctl.force_n = 10.0;
    assert_eq!(t.tick(0.02, &mut ctl), Status::Failure);
    assert_eq!(ctl.halted, 0);
}

#[test]
fn a_running_registered_leaf_is_halted_once_with_the_user_context() {
    let reg = registry();
    let mut t = Loader::new(&reg)
        .load_str("scale_force: {out: \"{f}\"}", "t.yaml")
        .expect("loads");
    let mut ctl = Ctl {
        force_n: 1.0,
        halted: 0,
    };
    assert_eq!(t.tick(0.0, &mut ctl), Status::Running);
    t.halt(&mut ctl);
    t.halt(&mut ctl);
    assert_eq!(ctl.halted, 1);
}

#[test]
fn registered_leaf_port_errors_are_located() {
    let reg = registry();
    let yaml = "sequence:\n  - scale_force: {scale: heavy, out: \"{f}\", gain: 2}\n  - scale_force: {scale: 1.0}\n";
    let e = Loader::new(&reg)
        .load_str(yaml, "t.yaml")
        .expect_err("bad ports");
    let text = e.to_string();
    insta::assert_snapshot!(text, @r"
    t.yaml:2:26: error: port `scale` of `scale_force`: expected a number, found `heavy`
    t.yaml:2:45: error: `scale_force` has no port `gain`
      hint: ports of `scale_force`: scale, out
    t.yaml:3:5: error: `scale_force` needs port `out` (vec3: scaled force, N)
    3 errors found; the tree was not run
    ");
}

#[test]
fn key_read_as_another_type_than_a_leaf_writes_is_an_error() {
    let reg = registry();
    let yaml = "sequence:\n  - scale_force: {out: \"{f}\"}\n  - wait: {seconds: \"{f}\"}\n";
    let e = Loader::new(&reg)
        .load_str(yaml, "t.yaml")
        .expect_err("type clash");
    assert_eq!(e.diagnostics.len(), 1);
    assert_eq!(
        (e.diagnostics[0].loc.line, e.diagnostics[0].loc.col),
        (3, 21)
    );
    assert!(
        e.diagnostics[0]
            .message
            .contains("read as float here but written as vec3"),
        "{}",
        e
    );
}

#[test]
fn registry_refuses_bad_names_reserved_ports_and_duplicates() {
    let mut r: Registry<()> = Registry::new();
    let spec = |name: &'static str, port: &'static str| LeafSpec {
        name,
        doc: "",
        kind: LeafKind::Condition,
        ports: vec![PortSpec::input(port, PortType::Bool, "")],
    };
    let ok = |_: &haul_engine::PortIndex<'_>| Ok(|_: &mut TickCtx<'_, ()>| Status::Success);
    assert!(r.register_sync(spec("ProbeLift", "x"), ok).is_err());
    assert!(r.register_sync(spec("sequence", "x"), ok).is_err());
    assert!(r.register_sync(spec("probe_lift", "name"), ok).is_err());
    assert!(r.register_sync(spec("probe_lift", "x"), ok).is_ok());
    assert!(r.register_sync(spec("probe_lift", "x"), ok).is_err());
}

#[test]
fn a_factory_asking_for_the_wrong_port_type_fails_the_load_with_a_location() {
    let mut r: Registry<()> = Registry::new();
    r.register_sync(
        LeafSpec {
            name: "wants_int",
            doc: "",
            kind: LeafKind::Condition,
            ports: vec![PortSpec::input("n", PortType::String, "")],
        },
        |p| {
            let n: In<i64> = p.input("n")?;
            let _ = n;
            Ok(|_: &mut TickCtx<'_, ()>| Status::Success)
        },
    )
    .expect("registers");
    let e = Loader::new(&r)
        .load_str("wants_int: {n: x}", "t.yaml")
        .expect_err("factory error");
    assert!(
        e.to_string()
            .starts_with("t.yaml:1:1: error: leaf `wants_int` could not be built: port `n`"),
        "{e}"
    );
}

#[test]
fn closest_name_hint_works_across_spellings() {
    let names = ["reactive_sequence", "probe_lift", "wait"];
    assert_eq!(
        haul_engine::closest("ReactiveSequence", names),
        Some("reactive_sequence")
    );
    assert_eq!(
        haul_engine::closest("reactive_sequense", names),
        Some("reactive_sequence")
    );
    assert_eq!(haul_engine::closest("ProbeLift", names), Some("probe_lift"));
    assert_eq!(haul_engine::closest("zzz", names), None);
}

#[test]
fn pose_list_and_vec3_literals_are_typed() {
    let reg: Registry<()> = Registry::new();
    let yaml = r#"
blackboard:
  target: {xyz: [0.5, 0, 0.8], rpy: [0, 0, 1.5707963267948966]}
trees:
  Main:
    sequence:
      - check: {key: "{target}", value: {xyz: [0.5, 0, 0.8], rpy: [0, 0, 1.5707963267948966]}}
      - set: {key: "{xs}", type: list, value: [1, 2]}
      - check: {key: "{xs}", value: [1, 2]}
"#;
    let mut t = Loader::new(&reg).load_str(yaml, "t.yaml").expect("loads");
    assert_eq!(t.tick(0.0, &mut ()), Status::Success);
    match t.blackboard().get_by_name("target") {
        Some(Value::Pose(p)) => assert_eq!(p.xyz_m, [0.5, 0.0, 0.8]),
        other => panic!("not a pose: {other:?}"),
    }
    // Three numbers are a vec3: comparing them with a key set as a list is a type error.
    let clash = yaml
        .replace("value: [1, 2]}", "value: [1, 2, 3]}")
        .replace("value: [1, 2]", "value: [1, 2, 3]");
    let e = Loader::new(&reg)
        .load_str(&clash, "t.yaml")
        .expect_err("vec3 vs list");
    assert!(
        e.to_string()
            .contains("`xs` is read as vec3 here but written as list"),
        "{e}"
    );
}

#[test]
fn list_nodes_shows_every_port_default() {
    let r = registry();
    let text = r.describe();
    let line = |node: &str, port: &str| -> String {
        let start = text
            .find(&format!("\n{node}  ["))
            .unwrap_or_else(|| panic!("{node} listed"));
        text[start + 1..]
            .lines()
            .skip(1)
            .take_while(|l| l.starts_with("    "))
            .find(|l| l.trim_start().starts_with(port))
            .unwrap_or_else(|| panic!("{node}.{port} listed"))
            .to_string()
    };
    assert!(line("parallel", "failure_count").contains("default: 1"));
    assert!(line("parallel_all", "max_failures").contains("default: 1"));
    assert!(line("try_catch", "catch_on_halt").contains("default: false"));
    assert!(line("loop_int", "if_empty").contains("default: success"));
    assert!(line("loop_int", "queue").contains("required"));
    assert!(line("subtree", "_autoremap").contains("default: false"));
    assert!(line("scale_force", "scale").contains("default: 1"));
}
