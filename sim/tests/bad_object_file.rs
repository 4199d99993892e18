//! A bad object file gets an error naming the file, line and column; nothing panics.

use std::path::Path;

use haul_sim::SimError;
use haul_sim::objects::{load_catalog_object, parse_object};

const GOOD: &str = "name: t\ndescription: \"t\"\nexpected_strategy: lift\nkinematic:\n  pose: { xyz: [0.4, 0, 0], rpy: [0, 0, 0] }\n  boxes:\n    - { size: [0.3, 0.3, 0.3], center: [0, 0, 0.15] }\n  grasp_points:\n    - { name: mid, left: [0, 0.15, 0.15], right: [0, -0.15, 0.15] }\nphysical:\n  mass_kg: 1.0\n  com_offset_m: [0, 0, 0]\n  floor_friction: 0.5\n";

fn located(text: &str) -> (usize, usize, String) {
    match parse_object(text, Path::new("objects/bad.yaml")) {
        Err(SimError::ObjectFile {
            path,
            line: Some(l),
            column: Some(c),
            message,
        }) => {
            assert_eq!(path, Path::new("objects/bad.yaml"));
            let shown = SimError::ObjectFile {
                path,
                line: Some(l),
                column: Some(c),
                message: message.clone(),
            }
            .to_string();
            assert!(
                shown.starts_with(&format!("objects/bad.yaml:{l}:{c}: ")),
                "{shown}"
            );
            (l, c, message)
        }
        other => panic!("expected a located error, got {other:?}"),
    }
}

#[test]
fn good_text_parses() {
    let spec = parse_object(GOOD, Path::new("good.yaml")).expect("good file");
    assert_eq!(spec.physical.mass_kg, 1.0);
}

#[test]
fn syntax_type_unknown_key_and_value_errors_are_located() {
    // YAML syntax: an unclosed flow sequence on line 11.
    let (l, _, _) = located(&GOOD.replace("mass_kg: 1.0", "mass_kg: [1.0"));
    assert!(l >= 11, "line {l}");
    // Wrong type on line 11.
    let (l, _, m) = located(&GOOD.replace("mass_kg: 1.0", "mass_kg: heavy"));
    assert_eq!(l, 11, "{m}");
    // Unknown key on line 12.
    let (l, _, m) = located(&GOOD.replace("  com_offset_m", "  com_ofset_m"));
    assert_eq!(l, 12, "{m}");
    // Unknown strategy on line 3.
    let (l, _, _) = located(&GOOD.replace("expected_strategy: lift", "expected_strategy: throw"));
    assert_eq!(l, 3);
    // A value out of range, found by validation: negative mass, line 11 column 3.
    let (l, c, m) = located(&GOOD.replace("mass_kg: 1.0", "mass_kg: -2.0"));
    assert_eq!((l, c), (11, 3), "{m}");
    assert!(m.contains("mass_kg"), "{m}");
    let (l, _, _) = located(&GOOD.replace("floor_friction: 0.5", "floor_friction: -1"));
    assert_eq!(l, 13);
}

#[test]
fn unknown_or_unsafe_catalog_names_are_refused() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../objects");
    for name in ["no_such_thing", "../robots/hrp2/hrp2", ""] {
        match load_catalog_object(&dir, name) {
            Err(SimError::UnknownObject { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
}
