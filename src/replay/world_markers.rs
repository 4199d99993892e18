//! Timeline markers from the robot's side of the run: the controller's motion and separation
//! events and the mission record's notes (failures and their reasons, strategy starts).

use haul_behaviors::control::motion_error::MotionEvent;
use haul_behaviors::robot_io::Side;
use serde_json::Value;

use super::trace::marker;

fn side(s: Side) -> &'static str {
    match s {
        Side::Left => "left",
        Side::Right => "right",
    }
}

/// `motion` markers for the controller's events and `note` markers for the notes.
pub fn world_markers(events: &[MotionEvent], notes: &[(f64, String)]) -> Vec<Value> {
    let mut out: Vec<Value> = events
        .iter()
        .map(|e| match *e {
            MotionEvent::MotionError {
                time_s,
                position_error_m,
                angle_error_rad,
            } => marker(
                time_s,
                "motion",
                format!(
                    "motion error: {:.0} mm, {:.3} rad off the target motion",
                    position_error_m * 1000.0,
                    angle_error_rad
                ),
            ),
            MotionEvent::MotionRecovered { time_s } => {
                marker(time_s, "motion", "motion back within the thresholds")
            }
            MotionEvent::HandSeparated {
                time_s,
                side: s,
                force_n,
            } => marker(
                time_s,
                "motion",
                format!("{} hand separated ({force_n:.0} N)", side(s)),
            ),
            MotionEvent::HandContact {
                time_s,
                side: s,
                force_n,
            } => marker(
                time_s,
                "motion",
                format!("{} hand in contact again ({force_n:.0} N)", side(s)),
            ),
        })
        .collect();
    out.extend(notes.iter().map(|(t, s)| marker(*t, "note", s.clone())));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_event_and_note_is_a_marker() {
        let m = world_markers(
            &[
                MotionEvent::MotionRecovered { time_s: 1.0 },
                MotionEvent::HandSeparated {
                    time_s: 2.0,
                    side: Side::Left,
                    force_n: 3.0,
                },
            ],
            &[(0.5, "hello".into())],
        );
        assert_eq!(m.len(), 3);
        assert_eq!(m[1]["label"], "left hand separated (3 N)");
        assert_eq!(m[2]["kind"], "note");
    }
}
