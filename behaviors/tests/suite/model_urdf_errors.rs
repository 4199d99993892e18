//! A bad URDF is an error that names the source and the offending element, never a panic.

use haul_behaviors::model::{ModelError, RobotModel};

fn invalid_message(text: &str) -> String {
    match RobotModel::from_urdf_str(text) {
        Err(ModelError::InvalidUrdf { source, message }) => {
            assert_eq!(source, "<string>");
            message
        }
        other => panic!("expected InvalidUrdf, got {other:?}"),
    }
}

const LINK: &str = r#"<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>"#;

fn robot(body: &str) -> String {
    format!(r#"<robot name="r">{body}</robot>"#)
}

fn link(name: &str) -> String {
    format!(r#"<link name="{name}">{LINK}</link>"#)
}

fn joint(name: &str, kind: &str, parent: &str, child: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>
           <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#
    )
}

#[test]
fn unparsable_text_and_missing_files_name_their_source() {
    assert!(matches!(
        RobotModel::from_urdf_str("<robot><link"),
        Err(ModelError::Parse { ref source, .. }) if source == "<string>"
    ));
    let err = RobotModel::from_urdf_file("/nonexistent/dir/robot.urdf").unwrap_err();
    assert!(
        err.to_string().contains("/nonexistent/dir/robot.urdf"),
        "{err}"
    );
}

#[test]
fn unknown_link_is_named() {
    let msg = invalid_message(&robot(&format!(
        "{}{}",
        link("a"),
        joint("j", "revolute", "a", "ghost")
    )));
    assert!(msg.contains("ghost") && msg.contains('j'), "{msg}");
}

#[test]
fn two_roots_are_rejected() {
    let msg = invalid_message(&robot(&format!("{}{}", link("a"), link("b"))));
    assert!(
        msg.contains("root") && msg.contains('a') && msg.contains('b'),
        "{msg}"
    );
}

#[test]
fn two_parents_are_rejected() {
    let body = format!(
        "{}{}{}{}{}",
        link("a"),
        link("b"),
        link("c"),
        joint("j1", "revolute", "a", "c"),
        joint("j2", "revolute", "b", "c")
    );
    let msg = invalid_message(&robot(&body));
    assert!(
        msg.contains("two parent joints") && msg.contains("j1") && msg.contains("j2"),
        "{msg}"
    );
}

#[test]
fn a_cycle_is_rejected() {
    // root r, and a loop b -> c -> b detached from it: b and c are nobody's root.
    let body = format!(
        "{}{}{}{}{}",
        link("r"),
        link("b"),
        link("c"),
        joint("j1", "revolute", "b", "c"),
        joint("j2", "revolute", "c", "b")
    );
    let msg = invalid_message(&robot(&body));
    assert!(msg.contains("cycle"), "{msg}");
}

#[test]
fn unsupported_joint_types_and_zero_axes_are_rejected() {
    let msg = invalid_message(&robot(&format!(
        "{}{}{}",
        link("a"),
        link("b"),
        joint("f", "floating", "a", "b")
    )));
    assert!(msg.contains("Floating") && msg.contains('f'), "{msg}");
    let zero_axis = robot(&format!(
        r#"{}{}<joint name="z" type="revolute"><parent link="a"/><child link="b"/>
        <axis xyz="0 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#,
        link("a"),
        link("b")
    ));
    let msg = invalid_message(&zero_axis);
    assert!(msg.contains("zero axis") && msg.contains('z'), "{msg}");
}
