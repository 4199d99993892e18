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
    // A value out of range, found by validation: negative mass, at the value (line 11
    // column 12).
    let (l, c, m) = located(&GOOD.replace("mass_kg: 1.0", "mass_kg: -2.0"));
    assert_eq!((l, c), (11, 12), "{m}");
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

/// The location comes from the parse, not from a text search: a comment that mentions
/// `mass_kg:` above the field does not attract the error.
#[test]
fn a_comment_naming_the_field_does_not_attract_the_error() {
    let text = GOOD
        .replace(
            "name: t\n",
            "# mass_kg: is in kg (this comment must not be blamed)\nname: t\n",
        )
        .replace("mass_kg: 1.0", "mass_kg: -2.0");
    let (l, c, m) = located(&text);
    assert_eq!((l, c), (12, 12), "{m}");
}

/// A bad entry of a list is pointed at: the second grasp pair, the second box.
#[test]
fn errors_point_at_the_bad_list_entry() {
    let text = GOOD.replace(
        "    - { name: mid, left: [0, 0.15, 0.15], right: [0, -0.15, 0.15] }\n",
        "    - { name: mid, left: [0, 0.15, 0.15], right: [0, -0.15, 0.15] }\n    - { name: off, left: [0, 0.15, 0.2], right: [0, -0.1, 0.2] }\n",
    );
    let (l, c, m) = located(&text);
    assert_eq!(l, 10, "{m}");
    assert_eq!(
        c,
        text.lines()
            .nth(9)
            .expect("line 10")
            .find("[0, -0.1")
            .expect("col")
            + 1
    );
    assert!(
        m.contains("grasp point `off`") && m.contains("not on a face"),
        "{m}"
    );
    let text = GOOD.replace(
        "    - { size: [0.3, 0.3, 0.3], center: [0, 0, 0.15] }\n",
        "    - { size: [0.3, 0.3, 0.3], center: [0, 0, 0.15] }\n    - { size: [0.3, -1, 0.3], center: [0, 0, 0.45] }\n",
    );
    let (l, c, m) = located(&text);
    assert_eq!((l, c), (8, 7), "{m}");
    assert!(m.contains("box 1"), "{m}");
}

/// A grasp point in the air (or inside the box) is a load error.
#[test]
fn a_grasp_point_off_every_face_is_an_error() {
    let (l, _, m) = located(&GOOD.replace("left: [0, 0.15, 0.15]", "left: [0, 0.25, 0.15]"));
    assert_eq!(l, 9, "{m}");
    assert!(
        m.contains("`mid`: left") && m.contains("not on a face"),
        "{m}"
    );
    let (_, _, m) = located(&GOOD.replace("left: [0, 0.15, 0.15]", "left: [0, 0.05, 0.15]"));
    assert!(m.contains("not on a face"), "{m}");
}

/// Every value error is reported at once, each with the file name and its own location.
#[test]
fn all_value_errors_are_reported_at_once() {
    let text = GOOD
        .replace("mass_kg: 1.0", "mass_kg: -2.0")
        .replace("floor_friction: 0.5", "floor_friction: -1")
        .replace("right: [0, -0.15, 0.15]", "right: [0, -0.15, 0.9]");
    let err = parse_object(&text, Path::new("objects/bad.yaml")).expect_err("three errors");
    let SimError::Several(errors) = &err else {
        panic!("expected several errors, got {err:?}");
    };
    assert_eq!(errors.len(), 3, "{err}");
    let shown = err.to_string();
    let lines: Vec<&str> = shown.lines().collect();
    assert_eq!(lines.len(), 3, "{shown}");
    for (line, want) in lines.iter().zip([
        "objects/bad.yaml:11:",
        "objects/bad.yaml:13:",
        "objects/bad.yaml:9:",
    ]) {
        assert!(line.starts_with(want), "{line} (want {want})");
    }
}

/// Every catalog object and every test object loads: their grasp points are on faces.
#[test]
fn every_shipped_object_file_loads() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for dir in ["objects", "tests/objects"] {
        for e in std::fs::read_dir(root.join(dir)).expect("dir") {
            let p = e.expect("entry").path();
            if p.extension().is_some_and(|x| x == "yaml") {
                haul_sim::objects::load_object_file(&p).unwrap_or_else(|e| panic!("{e}"));
            }
        }
    }
}
