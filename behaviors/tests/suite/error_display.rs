//! Controller errors reach the user as sentences: their `Display` has no Rust debug dump
//! (`IkReport { feet: [(8.42e-8, ...`) but millimetres and degrees.

use haul_behaviors::control::controller::ControlError;
use haul_behaviors::control::whole_body_ik::{IkError, IkReport};
use haul_behaviors::robot_io::Side;

fn report() -> IkReport {
    IkReport {
        feet: [(8.42e-8, 1.0e-7), (2.0e-4, 0.0)],
        hands: [Some((0.0123, 0.021)), None],
        com_m: 0.0004,
        chest_tilt_rad: 0.05,
        clamped_joints: 2,
        velocity_scale: 1.0,
        ..IkReport::default()
    }
}

#[test]
fn an_unreachable_target_reads_as_a_sentence() {
    let e = IkError::Unreachable {
        report: Box::new(report()),
    };
    let s = e.to_string();
    assert_eq!(
        s,
        "whole-body IK: the targets are out of reach: the left hand is 12.3 mm and 1.2 deg from \
         its target; the feet are 0.0 mm and 0.0 deg (left) and 0.2 mm and 0.0 deg (right) off, \
         the centre of mass 0.4 mm; the chest tilts 2.9 deg; 2 joint(s) at a limit"
    );
    let c = ControlError::OutOfReach {
        side: Side::Left,
        detail: e.to_string(),
    };
    let s = c.to_string();
    assert!(
        s.starts_with("the left hand cannot reach the requested pose (whole-body IK"),
        "{s}"
    );
    for dump in ["IkReport", "Some(", "[(", "{ "] {
        assert!(!s.contains(dump), "`{dump}` in {s}");
    }
}
