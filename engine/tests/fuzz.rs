//! The loader never panics: arbitrary bytes, arbitrary YAML-ish text built from tree
//! vocabulary, and mutations of a valid tree all either load or return located errors. Trees
//! that load are also ticked a few times (the engine must not panic on them either).

mod common;

use haul_engine::Loader;
use proptest::prelude::*;

fn check(bytes: &[u8]) {
    let reg = common::registry();
    match Loader::new(&reg).load_bytes(bytes, "fuzz.yaml") {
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
