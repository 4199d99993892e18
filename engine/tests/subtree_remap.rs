//! Subtree remapping shortcuts of BehaviorTree.CPP v4: `_autoremap: true` and `{=}`.

mod common;

use common::{load, registry};
use haul_engine::{Loader, Status, Value};

/// `src/blackboard.cpp` (`enableAutoRemapping`, used by `src/xml_parsing.cpp` for
/// `_autoremap="true"`): keys the subtree does not remap are the parent's keys of the same
/// name, except private keys starting with `_`, which stay in the instance's scope.
#[test]
fn autoremap_shares_every_key_but_private_ones_with_the_parent() {
    let reg = registry();
    let mut tree = load(
        &reg,
        r#"
main_tree: Main
trees:
  Main:
    sequence:
      - set: {key: "{x}", value: 1}
      - subtree: {tree: Sub, _autoremap: true, ports: {z: 7}}
      - check: {key: "{y}", value: 2}
  Sub:
    sequence:
      - check: {key: "{x}", value: 1}
      - check: {key: "{z}", value: 7}
      - set: {key: "{y}", value: 2}
      - set: {key: "{_p}", value: 3}
"#,
    );
    assert_eq!(tree.tick(0.0, &mut common::Log::new()), Status::Success);
    let bb = tree.blackboard();
    assert_eq!(bb.get_by_name("y"), Some(&Value::Int(2)));
    assert_eq!(bb.get_by_name("_p"), None);
    assert_eq!(
        bb.get_by_name("Main/sequence/subtree/_p"),
        Some(&Value::Int(3))
    );
    // A literal remap stays the instance's own key.
    assert_eq!(bb.get_by_name("z"), None);
    assert_eq!(
        bb.get_by_name("Main/sequence/subtree/z"),
        Some(&Value::Int(7))
    );
}

/// Without `_autoremap` (BehaviorTree.CPP's default) the same subtree's keys are private, so
/// reading `{x}` inside it is an error: nobody writes the instance's own `x`.
#[test]
fn without_autoremap_subtree_keys_are_private() {
    let reg = registry();
    let err = Loader::new(&reg)
        .load_str(
            r#"
main_tree: Main
trees:
  Main:
    sequence:
      - set: {key: "{x}", value: 1}
      - subtree: {tree: Sub}
  Sub:
    check: {key: "{x}", value: 1}
"#,
            "t.yaml",
        )
        .expect_err("x is private to the subtree");
    assert!(
        err.to_string()
            .contains("`Main/sequence/subtree/x` is read here")
    );
}

/// `src/xml_parsing.cpp`: a port remapped to `{=}` is the parent key named like the port
/// (quoted or unquoted in YAML).
#[test]
fn same_name_remap_maps_a_port_to_the_parent_key_of_its_name() {
    let reg = registry();
    for form in ["\"{=}\"", "{=}"] {
        let mut tree = load(
            &reg,
            &format!(
                r#"
main_tree: Main
trees:
  Main:
    sequence:
      - subtree: {{tree: Sub, ports: {{goal: {form}}}}}
      - check: {{key: "{{goal}}", value: 4}}
  Sub:
    set: {{key: "{{goal}}", value: 4}}
"#
            ),
        );
        assert_eq!(
            tree.tick(0.0, &mut common::Log::new()),
            Status::Success,
            "{form}"
        );
        assert_eq!(tree.blackboard().get_by_name("goal"), Some(&Value::Int(4)));
    }
}
