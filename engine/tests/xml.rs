//! BehaviorTree.CPP v4 XML: reading (built-ins in their XML spelling, milliseconds, Switch,
//! SubTree remapping and `_autoremap`, leaves by CamelCase ID, `TreeNodesModel` checked against
//! the registry), writing, and the round trip YAML -> XML -> tree == YAML -> tree on every tree
//! of `trees/` that runs without the simulator.

mod common;

use std::path::{Path, PathBuf};

use common::{Log, registry};
use haul_engine::{Loader, Status};
use insta::assert_snapshot;

fn trees_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../trees")
}

fn run_to_end(t: &mut haul_engine::Tree<Log>) -> (Status, usize) {
    let mut log = Log::new();
    for k in 0..1000 {
        let s = t.tick(k as f64 * 0.01, &mut log);
        if s != Status::Running {
            return (s, k);
        }
    }
    (Status::Running, 1000)
}

const XML: &str = r#"<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main" bb.mode="b">
    <Sequence name="all">
      <Sleep msec="20"/>
      <Switch2 variable="{mode}" case_1="a" case_2="b">
        <AlwaysFailure/>
        <SubTree ID="Sub" label="{mode}" _autoremap="true"/>
        <AlwaysFailure/>
      </Switch2>
      <Timeout msec="500">
        <RetryUntilSuccessful num_attempts="2">
          <Action ID="Probe" label="x" statuses="running;success"/>
        </RetryUntilSuccessful>
      </Timeout>
      <Check key="{done}" value="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence>
      <Probe label="{label}"/>
      <SetBlackboard output_key="done" value="true"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Probe">
      <input_port name="label" type="std::string">label in the log</input_port>
      <input_port name="statuses" type="haul::List" default="success"/>
    </Action>
  </TreeNodesModel>
</root>
"#;

#[test]
fn bt_cpp_xml_loads_with_units_switch_autoremap_and_camel_case_leaves() {
    let reg = registry();
    let mut t = Loader::new(&reg).load_str(XML, "t.xml").expect("loads");
    // Sleep 20 ms = 2 ticks, then the subtree (autoremapped: `done` is Main's), then the probe
    // runs 2 ticks inside the 0.5 s timeout.
    let (s, k) = run_to_end(&mut t);
    assert_eq!(s, Status::Success);
    assert_eq!(k, 3);
    assert!(t.blackboard().get_by_name("done").is_some());
    assert_snapshot!("xml_in_outline", t.outline());
}

#[test]
fn the_same_tree_in_yaml_and_xml_gives_the_same_structure() {
    let yaml = r#"
main_tree: Main
blackboard: {mode: b}
trees:
  Main:
    sequence:
      name: all
      children:
        - wait: {seconds: 0.02}
        - switch:
            variable: "{mode}"
            cases: [a, b]
            children: [always_failure, {subtree: {tree: Sub, _autoremap: true, ports: {label: "{mode}"}}}, always_failure]
        - timeout:
            seconds: 0.5
            child: {retry: {attempts: 2, child: {probe: {label: x, statuses: [running, success]}}}}
        - check: {key: "{done}", value: true}
  Sub:
    sequence:
      - probe: {label: "{label}"}
      - set: {key: "{done}", value: true}
"#;
    let reg = registry();
    let a = Loader::new(&reg).load_str(yaml, "t.yaml").expect("yaml");
    let b = Loader::new(&reg).load_str(XML, "t.xml").expect("xml");
    assert_eq!(a.structure(), b.structure());
}

#[test]
fn xml_out_declares_leaves_and_haul_nodes_in_the_tree_nodes_model() {
    let reg = registry();
    let path = trees_dir().join("examples/fsm.yaml");
    let xml = Loader::new(&reg).file_to_xml(&path).expect("xml");
    assert!(xml.contains("<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">"));
    assert!(xml.contains("<Sleep msec=\"20\"/>"), "{xml}");
    assert!(xml.contains("<Condition ID=\"Check\">"), "{xml}");
    assert!(xml.contains("<Control ID=\"StateMachine\">"), "{xml}");
    assert_snapshot!("xml_out_fsm", xml);
}

/// Every tree file under `trees/` whose nodes are all built-ins (or the test `probe`): the
/// robot trees need the simulator's registry and are round-tripped by the root package's
/// `tests/suite/xml_roundtrip.rs`.
fn builtin_only_trees() -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![trees_dir()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("dir") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "yaml") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

#[test]
fn yaml_to_xml_to_tree_equals_yaml_to_tree_for_every_builtin_tree() {
    let reg = registry();
    let loader = Loader::new(&reg);
    let mut checked = Vec::new();
    for p in builtin_only_trees() {
        let Ok(a) = loader.load_file(&p) else {
            continue; // robot leaves or a library without a main tree
        };
        let xml = loader.file_to_xml(&p).expect("a tree that loads converts");
        let b = match loader.load_str(&xml, "roundtrip.xml") {
            Ok(b) => b,
            Err(e) => panic!("{}: the XML does not load back:\n{e}\n{xml}", p.display()),
        };
        assert_eq!(a.structure(), b.structure(), "{}", p.display());
        // And the XML written from the XML is the same text.
        let again = loader.str_to_xml(&xml, "roundtrip.xml").expect("xml again");
        assert_eq!(xml, again, "{}", p.display());
        checked.push(p.file_name().unwrap().to_string_lossy().to_string());
    }
    for must in [
        "hello.yaml",
        "fsm.yaml",
        "bench_100.yaml",
        "loops.yaml",
        "scripts.yaml",
    ] {
        assert!(
            checked.iter().any(|c| c == must),
            "{must} not round-tripped: {checked:?}"
        );
    }
}

#[test]
fn the_hello_xml_example_runs_like_hello_yaml() {
    let reg = registry();
    let loader = Loader::new(&reg);
    let mut a = loader
        .load_file(&trees_dir().join("examples/hello.yaml"))
        .expect("yaml");
    let mut b = loader
        .load_file(&trees_dir().join("examples/hello.xml"))
        .expect("xml");
    assert_eq!(run_to_end(&mut a), run_to_end(&mut b));
    assert_eq!(
        a.blackboard().get_by_name("strategy"),
        b.blackboard().get_by_name("strategy")
    );
}

#[test]
fn xml_includes_yaml_and_errors_in_the_included_file_keep_their_location() {
    let dir = std::env::temp_dir().join(format!("haul-xml-inc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("lib.yaml"),
        "trees:\n  Lib:\n    sequence: [{probe: {label: lib}}, {set: {key: \"{@done}\", value: true}}]\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("main.xml"),
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n  <include path=\"lib.yaml\"/>\n  <BehaviorTree ID=\"Main\">\n    <SubTree ID=\"Lib\"/>\n  </BehaviorTree>\n</root>\n",
    )
    .unwrap();
    let reg = registry();
    let mut t = Loader::new(&reg)
        .load_file(&dir.join("main.xml"))
        .expect("xml with a yaml include loads");
    assert_eq!(run_to_end(&mut t).0, Status::Success);
    std::fs::write(
        dir.join("lib.yaml"),
        "trees:\n  Lib:\n    wiat: {seconds: 1}\n",
    )
    .unwrap();
    let e = Loader::new(&reg)
        .load_file(&dir.join("main.xml"))
        .expect_err("broken include");
    assert!(
        e.to_string()
            .contains("lib.yaml:3:5: error: unknown node type `wiat`"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Scripts, pre/post-condition attributes, loops and the newer BehaviorTree.CPP nodes in both
/// spellings: YAML -> XML -> tree is YAML -> tree (script sources and attributes included in
/// `Tree::structure`), XML -> XML is the same text, and the XML uses BehaviorTree.CPP's names.
const NEW_NODES: &str = r#"
main_tree: Main
blackboard: {battery: 0.9, tries: 0, done: false, sum: 0}
trees:
  Main:
    sequence:
      name: all
      _onSuccess: "done := true"
      children:
        - script: {code: "target := 1.5; speed := battery > 0.5 ? 0.4 : 0.2"}
        - retry:
            attempts: 5
            child: {sequence: [{script: {code: "tries += 1"}}, {script_condition: {code: "tries >= 3"}}]}
        - precondition:
            if: "speed > 0.3 && target < 2"
            else: skipped
            child: {wait: {seconds: 0.02, _post: "battery -= 0.1"}}
        - always_failure: {_skipIf: "battery > 0.5"}
        - loop_int:
            queue: [1, 2, 3, 4]
            value: "{i}"
            if_empty: failure
            _while: "sum < 100"
            child: {script: {code: "sum += i"}}
        - loop_string: {queue: "a;b", value: "{s}", child: {always_success: {_failureIf: "s == 'x'"}}}
        - async_sequence: [always_success, {async_fallback: [always_failure, always_success]}]
        - parallel_all: {max_failures: 2, children: [always_success, always_failure]}
        - try_catch: {catch_on_halt: true, children: [always_success, always_success]}
        - skip_unless_updated: {entry: "{sum}", child: {was_entry_updated: {entry: "{sum}"}}}
        - unset_blackboard: {key: "{s}", _onFailure: "tries := 0", _onHalted: "tries := -1"}
        - subtree: {tree: Sub, _autoremap: true, _successIf: "done"}
        - force_success: {child: {wait_value_update: {entry: "{done}", child: always_success}}}
  Sub:
    script: {code: "x := tries"}
"#;

#[test]
fn scripts_attributes_loops_and_new_nodes_round_trip_through_xml() {
    let reg = registry();
    let loader = Loader::new(&reg);
    let a = loader.load_str(NEW_NODES, "t.yaml").expect("yaml");
    let xml = loader.str_to_xml(NEW_NODES, "t.yaml").expect("xml");
    let b = match loader.load_str(&xml, "roundtrip.xml") {
        Ok(b) => b,
        Err(e) => panic!("the XML does not load back:\n{e}\n{xml}"),
    };
    assert_eq!(a.structure(), b.structure(), "{xml}");
    assert!(a.structure().contains("_skipIf=\"battery > 0.5\""));
    assert_eq!(
        xml,
        loader.str_to_xml(&xml, "roundtrip.xml").expect("xml again")
    );
    for x in [
        r#"<Sequence name="all" _onSuccess="done := true">"#,
        r#"<Script code="target := 1.5; speed := battery &gt; 0.5 ? 0.4 : 0.2"/>"#,
        r#"<ScriptCondition code="tries &gt;= 3"/>"#,
        r#"<Precondition if="speed &gt; 0.3 &amp;&amp; target &lt; 2" else="SKIPPED">"#,
        r#"<Sleep _post="battery -= 0.1" msec="20"/>"#,
        r#"<AlwaysFailure _skipIf="battery &gt; 0.5"/>"#,
        r#"<LoopInt _while="sum &lt; 100" queue="1;2;3;4" if_empty="FAILURE" value="{i}">"#,
        r#"<LoopString queue="a;b" if_empty="SUCCESS" value="{s}">"#,
        r#"<AlwaysSuccess _failureIf="s == &apos;x&apos;"/>"#,
        "<AsyncSequence>",
        "<AsyncFallback>",
        r#"<ParallelAll max_failures="2">"#,
        r#"<TryCatch catch_on_halt="true">"#,
        r#"<SkipUnlessUpdated entry="{sum}">"#,
        r#"<WasEntryUpdated entry="{sum}"/>"#,
        r#"<UnsetBlackboard _onHalted="tries := -1" _onFailure="tries := 0" key="s"/>"#,
        r#"<SubTree ID="Sub" _autoremap="true" _successIf="done"/>"#,
        r#"<WaitValueUpdate entry="{done}">"#,
    ] {
        assert!(xml.contains(x), "{x} not in\n{xml}");
    }
}

#[test]
fn bt_cpp_spellings_of_statuses_and_unbraced_keys_are_read() {
    let xml = r#"<root BTCPP_format="4">
  <BehaviorTree ID="Main" bb.k="1">
    <Sequence _while="k == 1">
      <Precondition if="k &gt; 0" else="SUCCESS"><LoopDouble queue="0.5;1.5" value="{x}" if_empty="SKIPPED"><AlwaysSuccess/></LoopDouble></Precondition>
      <UnsetBlackboard key="k" _post="y := 2"/>
    </Sequence>
  </BehaviorTree>
</root>"#;
    let yaml = r#"
blackboard: {k: 1}
trees:
  Main:
    sequence:
      _while: "k == 1"
      children:
        - precondition: {if: "k > 0", else: success, child: {loop_double: {queue: [0.5, 1.5], value: "{x}", if_empty: skipped, child: always_success}}}
        - unset_blackboard: {key: "{k}", _post: "y := 2"}
"#;
    let reg = registry();
    let loader = Loader::new(&reg);
    let a = loader.load_str(yaml, "t.yaml").expect("yaml");
    let b = loader.load_str(xml, "t.xml").expect("xml");
    assert_eq!(a.structure(), b.structure());
}
