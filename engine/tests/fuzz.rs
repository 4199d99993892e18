//! The loader never panics: arbitrary bytes, arbitrary YAML-ish text built from tree
//! vocabulary, and mutations of a valid tree all either load or return located errors. Trees
//! that load are also ticked a few times (the engine must not panic on them either).

mod common;

use haul_engine::Loader;
use proptest::prelude::*;

fn check(bytes: &[u8]) {
    check_as(bytes, "fuzz.yaml");
}

/// Loads `bytes` labelled `name` (`.xml` selects the BehaviorTree.CPP reader).
fn check_as(bytes: &[u8], name: &str) {
    let reg = common::registry();
    match Loader::new(&reg).load_bytes(bytes, name) {
        Ok(mut tree) => {
            let mut log = common::Log::new();
            for k in 0..5 {
                tree.tick(k as f64 * 0.01, &mut log);
            }
            tree.halt(&mut log);
        }
        Err(e) => {
            assert!(!e.diagnostics.is_empty());
            for d in &e.diagnostics {
                assert!(d.loc.line >= 1 && d.loc.col >= 1, "unlocated: {d}");
            }
        }
    }
}

const VALID: &str = r#"
main_tree: Main
blackboard: {n: 1, mode: lift}
trees:
  Main:
    reactive_sequence:
      name: root
      children:
        - check: {key: "{n}", op: ">=", value: 1}
        - switch:
            variable: "{mode}"
            cases: [lift]
            children: [{subtree: {tree: Sub, ports: {x: "{n}"}}}, always_failure]
  Sub:
    parallel:
      success_count: 1
      children:
        - retry: {attempts: 2, child: {scripted: {statuses: [running, failure]}}}
        - timeout: {seconds: 0.02, child: {wait: {seconds: "{x}"}}}
"#;

fn token() -> impl Strategy<Value = &'static str> {
    prop::sample::select(vec![
        "trees:",
        "main_tree:",
        "include:",
        "blackboard:",
        "Main:",
        "  ",
        "\n",
        "- ",
        "{",
        "}",
        "[",
        "]",
        ",",
        ": ",
        "sequence",
        "reactive_sequence",
        "parallel",
        "switch",
        "retry",
        "subtree",
        "tree: Main",
        "child:",
        "children:",
        "always_success",
        "wait",
        "seconds: ",
        ".nan",
        "1e999",
        "-1",
        "0",
        "\"{k}\"",
        "{k}",
        "&a ",
        "*a",
        "!!str ",
        "set:",
        "key: ",
        "value: ",
        "check:",
        "op: \"<\"",
        "scripted:",
        "statuses: [running]",
        "'",
        "\"",
        "#",
        "---",
        "\t",
        "\u{0}",
        "é",
        "cases: [a]",
        "variable: ",
        "attempts: 3",
    ])
}

const VALID_XML: &str = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main" bb.n="1" bb.mode="lift">
    <ReactiveSequence name="root">
      <Check key="{n}" op="&gt;=" value="1"/>
      <Switch2 variable="{mode}" case_1="lift" case_2="push">
        <SubTree ID="Sub" x="{n}"/>
        <StateMachine initial="a">
          <State name="a" on_success="success" on_failure="failure"><AlwaysSuccess/></State>
        </StateMachine>
        <AlwaysFailure/>
      </Switch2>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Parallel success_count="1">
      <RetryUntilSuccessful num_attempts="2"><Scripted statuses="running;failure"/></RetryUntilSuccessful>
      <Timeout msec="20"><Sleep msec="10"/></Timeout>
      <Check key="{x}" value="1"/>
      <Probe label="seed"/>
    </Parallel>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Probe"><input_port name="label" type="std::string"/></Action>
  </TreeNodesModel>
</root>
"#;

fn xml_token() -> impl Strategy<Value = &'static str> {
    prop::sample::select(vec![
        "<",
        ">",
        "/>",
        "</",
        "<root",
        "</root>",
        " BTCPP_format=\"4\"",
        " BTCPP_format=\"3\"",
        "<BehaviorTree",
        "</BehaviorTree>",
        " ID=\"Main\"",
        " ID=\"Sub\"",
        "<Sequence>",
        "</Sequence>",
        "<SubTree",
        " _autoremap=\"true\"",
        "<Switch3",
        " case_1=\"a\"",
        "<StateMachine",
        "<State",
        " name=\"a\"",
        " on_success=\"a\"",
        " initial=\"a\"",
        " msec=\"{k}\"",
        " msec=\"-5\"",
        "<Sleep",
        "<Timeout",
        "<Probe",
        " label=\"x\"",
        "<TreeNodesModel>",
        "<Action",
        "<input_port",
        "&amp;",
        "&bogus;",
        "<!--",
        "-->",
        "<![CDATA[",
        "]]>",
        "<?xml version=\"1.0\"?>",
        "\"",
        "'",
        "=",
        " ",
        "\n",
        "\u{0}",
        "é",
        " bb.k=\"1;2;3\"",
        "{=}",
        "<include path=\"nowhere.xml\"/>",
        "<Script",
        " code=\"x := 1\"",
        " code=\"x &gt;\"",
        " _skipIf=\"k == 1\"",
        " _while=\"true\"",
        " _onHalted=\"k = 2\"",
        " _bogusIf=\"1\"",
        "<LoopInt",
        " queue=\"1;2\"",
        " if_empty=\"FAILURE\"",
        " value=\"{v}\"",
        "<Precondition",
        " if=\"k &lt; 3\"",
        " else=\"SKIPPED\"",
        "<UnsetBlackboard",
        " key=\"k\"",
        "<TryCatch",
        "<ParallelAll",
    ])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        check(&bytes);
    }

    #[test]
    fn arbitrary_tree_vocabulary_never_panics(tokens in prop::collection::vec(token(), 0..60)) {
        check(tokens.concat().as_bytes());
    }

    #[test]
    fn mutated_valid_tree_never_panics(at in 0usize..VALID.len(), cut in 0usize..12, insert in token()) {
        let mut s = VALID.as_bytes().to_vec();
        let end = (at + cut).min(s.len());
        s.splice(at..end, insert.bytes());
        check(&s);
    }

    #[test]
    fn arbitrary_bytes_as_xml_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        check_as(&bytes, "fuzz.xml");
    }

    #[test]
    fn arbitrary_xml_vocabulary_never_panics(tokens in prop::collection::vec(xml_token(), 0..60)) {
        check_as(tokens.concat().as_bytes(), "fuzz.xml");
    }

    #[test]
    fn mutated_valid_xml_never_panics(at in 0usize..VALID_XML.len(), cut in 0usize..12, insert in xml_token()) {
        let mut s = VALID_XML.as_bytes().to_vec();
        let end = (at + cut).min(s.len());
        s.splice(at..end, insert.bytes());
        check_as(&s, "fuzz.xml");
    }
}

#[test]
fn the_unmutated_xml_fuzz_seed_loads_and_runs() {
    let reg = common::registry();
    let mut t = Loader::new(&reg)
        .load_str(VALID_XML, "seed.xml")
        .expect("xml seed loads");
    let mut log = common::Log::new();
    assert_eq!(t.tick(0.0, &mut log), haul_engine::Status::Success);
}

#[test]
fn the_unmutated_fuzz_seed_loads_and_runs() {
    let reg = common::registry();
    let mut t = Loader::new(&reg)
        .load_str(VALID, "seed.yaml")
        .expect("seed loads");
    let mut log = common::Log::new();
    assert_eq!(t.tick(0.0, &mut log), haul_engine::Status::Running);
}

// ---- The script parser (issue 16): BehaviorTree.CPP's `fuzzing/script_fuzzer.cpp` feeds
// arbitrary text to `ParseScript`; here arbitrary text and script-token soups never panic the
// parser, the type checker or the evaluator, and generated expressions evaluate to the value
// computed independently, and survive a print/parse round trip.

mod scripts {
    use haul_engine::script;
    use haul_engine::{Blackboard, PortType, Value};
    use proptest::prelude::*;

    fn bb() -> Blackboard {
        let mut bb = Blackboard::default();
        bb.define("a", PortType::Int, Some(Value::Int(7)));
        bb.define("f", PortType::Float, Some(Value::Float(0.5)));
        bb.define("s", PortType::String, Some(Value::Str("x".into())));
        bb.define("b", PortType::Bool, Some(Value::Bool(true)));
        bb.define("u", PortType::Any, None);
        bb
    }

    fn run(code: &str) {
        let mut b = bb();
        if let Ok(p) = script::compile(code, &mut b, &[("RED", 1)]) {
            let _ = p.eval(&mut b);
            let _ = p.eval_bool(&mut b);
        }
        if let Ok(ast) = script::parse(code) {
            let printed = ast.to_string();
            let again = script::parse(&printed).expect("a printed script parses");
            assert_eq!(again.to_string(), printed);
        }
    }

    fn token() -> impl Strategy<Value = &'static str> {
        prop::sample::select(vec![
            "a",
            "f",
            "s",
            "b",
            "u",
            "RED",
            "@a",
            "@",
            "new",
            " ",
            ";",
            "(",
            ")",
            "1",
            "0x1F",
            "2.5",
            "1e3",
            "3foo",
            "'t'",
            "'",
            "true",
            "false",
            "+",
            "-",
            "*",
            "/",
            "..",
            "&",
            "|",
            "^",
            "~",
            "!",
            "&&",
            "||",
            "==",
            "!=",
            "<",
            "<=",
            ">",
            ">=",
            "?",
            ":",
            ":=",
            "=",
            "+=",
            "-=",
            "*=",
            "/=",
            ".",
            "é",
            "\n",
            "9223372036854775807",
        ])
    }

    /// An int expression, fully parenthesised, with its value.
    fn int_expr() -> impl Strategy<Value = (String, i64)> {
        let leaf = prop_oneof![
            (0i64..50).prop_map(|v| (v.to_string(), v)),
            Just(("a".to_string(), 7)),
        ];
        leaf.prop_recursive(3, 16, 2, |inner| {
            prop_oneof![
                (inner.clone(), inner.clone())
                    .prop_map(|((x, a), (y, b))| (format!("({x} + {y})"), a + b)),
                (inner.clone(), inner.clone())
                    .prop_map(|((x, a), (y, b))| (format!("({x}-{y})"), a - b)),
                (inner.clone(), inner.clone())
                    .prop_map(|((x, a), (y, b))| (format!("({x} * {y})"), a * b)),
                inner.clone().prop_map(|(x, a)| (format!("(-{x})"), -a)),
                (inner.clone(), inner.clone(), inner.clone(), inner.clone()).prop_map(
                    |((p, a), (q, b), (x, c), (y, d))| (
                        format!("({p} < {q} ? {x} : {y})"),
                        if a < b { c } else { d }
                    )
                ),
                (inner.clone(), inner)
                    .prop_map(|((x, a), (y, b))| (format!("({x} & {y} | 1)"), (a & b) | 1)),
            ]
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

        #[test]
        fn arbitrary_text_never_panics_the_script_parser(code in ".{0,120}") {
            run(&code);
        }

        #[test]
        fn script_token_soup_never_panics(tokens in prop::collection::vec(token(), 0..40)) {
            run(&tokens.concat());
        }

        #[test]
        fn generated_expressions_evaluate_and_round_trip((code, value) in int_expr(), (c2, v2) in int_expr()) {
            let mut b = bb();
            let p = script::compile(&code, &mut b, &[]).expect("compiles");
            prop_assert_eq!(p.eval(&mut b), Ok(Value::Int(value)));
            // Comparison and logic over two generated expressions.
            let both = format!("x := {code} <= {c2} && !({code} == {c2}) || {c2} > 100; x");
            let p = script::compile(&both, &mut b, &[]).expect("compiles");
            let expect = value < v2 || v2 > 100;
            prop_assert_eq!(p.eval(&mut b), Ok(Value::Bool(expect)));
            // Printed fully parenthesised, it parses to the same tree and gives the same value.
            let printed = script::parse(&both).expect("parses").to_string();
            prop_assert_eq!(script::parse(&printed).expect("reparses").to_string(), printed.clone());
            let p = script::compile(&printed, &mut b, &[]).expect("compiles");
            prop_assert_eq!(p.eval(&mut b), Ok(Value::Bool(expect)));
        }
    }
}

const VALID_SCRIPTS: &str = r#"
blackboard: {n: 1, msg: hi}
trees:
  Main:
    sequence:
      _onSuccess: "n += 1"
      children:
        - script: {code: "k := n * 2; msg = msg .. k"}
        - precondition: {if: "k > 1 && msg != ''", else: skipped, child: {always_success: {_while: "n < 5"}}}
        - script_condition: {code: "k == 2 ? true : n > 0", _skipIf: "n > 3", _post: "n -= 1"}
"#;

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn mutated_script_tree_never_panics(at in 0usize..VALID_SCRIPTS.len(), cut in 0usize..8, insert in prop::sample::select(vec!["", "(", ")", "'", "\"", ":=", "=", "+", "?", ":", "_skipif", "_while", "{n}", "@n", "3foo", "\n", "&&"])) {
        let mut s = VALID_SCRIPTS.as_bytes().to_vec();
        let end = (at + cut).min(s.len());
        s.splice(at..end, insert.bytes());
        check(&s);
    }
}

#[test]
fn the_unmutated_script_seed_loads_and_runs() {
    let reg = common::registry();
    let mut t = Loader::new(&reg)
        .load_str(VALID_SCRIPTS, "seed.yaml")
        .unwrap_or_else(|e| panic!("{e}"));
    let mut log = common::Log::new();
    assert_eq!(t.tick(0.0, &mut log), haul_engine::Status::Success);
    assert_eq!(
        t.blackboard().get_by_name("msg"),
        Some(&haul_engine::Value::Str("hi2".into()))
    );
}
