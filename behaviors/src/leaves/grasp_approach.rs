//! The guarded approach of `grasp`: a hand whose gripper has not caught its grasp point moves
//! on towards the other hand (the two palms face each other across the object) at a constant
//! speed until it catches, feels the face, or has gone its allowance. A hand that feels the
//! face without catching then searches along it: it slides along the face, horizontally, to one
//! side and the other of where it touched, and stops as soon as it catches.
//!
//! Why the approach: `reach` puts each grasp frame `standoff_m` (8 mm) out from its grasp point
//! and the gripper catches within 1 cm of it, so a belief or a base estimate off by more than
//! 2 mm along the face normal missed (measured: the cupboard's re-grasp after its probes had the
//! right hand 8.2 mm out in one run, just over 10 mm in a run 20 ms apart in tick phase). A
//! robot's gripper closes on contact, not on a pose; so does this one.
//!
//! Why the search: a hand on the face sits 5-9 mm out from its grasp point (the inward-turned
//! palm meets the face with its corner), which leaves about 6 mm of the capture radius for a
//! belief that is off *along* the face, and the approach (across the face) cannot take that up.
//! Measured with ZMP feedback on: after Fig. 16's scripted push the paper carton stood 7-9 mm
//! further along x than believed, and both hands, on the face 7.5 mm out, missed by 11-12 mm.

use nalgebra::{Isometry3, Vector3};

use crate::control::controller::Controller;
use crate::robot_io::Side;

/// Approach speed, m/s: slow enough that the contact guard stops a hand within 0.1 mm of the
/// 10 ms tick at which it first feels the face.
pub const APPROACH_SPEED_M_S: f64 = 0.01;

/// A hand that pushes on the face with more than this along its approach stops, N (the wrist
/// sensor's reading is the object's push on the hand, so the test is `-f . dir`).
pub const CONTACT_FORCE_N: f64 = 8.0;

/// How far the search slides a hand to each side of where it touched the face, m: the 1 cm
/// capture radius, with 2 mm to spare.
pub const SEARCH_AMPLITUDE_M: f64 = 0.012;

/// The search's speed along the face, m/s (the approach's).
pub const SEARCH_SPEED_M_S: f64 = APPROACH_SPEED_M_S;

/// The longest search, s: out to one side, across to the other, back to the middle.
pub const SEARCH_S: f64 = 4.0 * SEARCH_AMPLITUDE_M / SEARCH_SPEED_M_S;

/// A hand sliding along the face.
#[derive(Clone, Debug)]
struct Search {
    /// The hand's command when it touched.
    origin: Isometry3<f64>,
    /// Unit direction along the face, horizontal, world.
    tangent: Vector3<f64>,
    /// The leg under way: 0 out to +A, 1 across to −A, 2 back to 0.
    leg: usize,
}

impl Search {
    /// The offsets along `tangent` at the end of each leg, and the legs' lengths, in units of
    /// [`SEARCH_AMPLITUDE_M`].
    const LEGS: [(f64, f64); 3] = [(1.0, 1.0), (-1.0, 2.0), (0.0, 1.0)];

    /// Commands leg `self.leg`; false once the legs are over or the controller refuses the
    /// move (out of reach): the hand then stays where it is and the grasp times out as before.
    fn command(&self, c: &mut Controller, side: Side) -> bool {
        let Some(&(to, length)) = Self::LEGS.get(self.leg) else {
            return false;
        };
        let mut goal = self.origin;
        goal.translation.vector += self.tangent * (to * SEARCH_AMPLITUDE_M);
        c.move_hand(side, goal, length * SEARCH_AMPLITUDE_M / SEARCH_SPEED_M_S)
            .is_ok()
    }
}

/// One grasp's guarded approach.
#[derive(Clone, Debug)]
pub struct GraspApproach {
    /// Each approaching hand's unit direction (world, horizontal); `None` once it stopped.
    dir: [Option<Vector3<f64>>; 2],
    /// Each hand's search along the face, once it touched without catching.
    search: [Option<Search>; 2],
}

impl GraspApproach {
    /// Starts moving the hands that do not hold (`holding`, `[left, right]`) up to
    /// `allowance_m` on towards the other hand, horizontally. Returns the approach and its
    /// duration, s (a search after it takes up to [`SEARCH_S`] more).
    pub fn start(
        c: &mut Controller,
        holding: [bool; 2],
        allowance_m: f64,
    ) -> Result<(Self, f64), String> {
        let duration_s = allowance_m / APPROACH_SPEED_M_S;
        let mut dir = [None, None];
        if allowance_m <= 0.0 {
            return Ok((
                GraspApproach {
                    dir,
                    search: [None, None],
                },
                0.0,
            ));
        }
        let cmd = c.state().hand_command;
        for s in Side::BOTH {
            let i = s.index();
            if holding[i] {
                continue;
            }
            let mut d = cmd[1 - i].translation.vector - cmd[i].translation.vector;
            d.z = 0.0;
            let Some(n) = d.try_normalize(1e-6) else {
                continue;
            };
            let mut to = cmd[i];
            to.translation.vector += n * allowance_m;
            c.move_hand(s, to, duration_s)
                .map_err(|e| format!("approach: {e}"))?;
            dir[i] = Some(n);
        }
        Ok((
            GraspApproach {
                dir,
                search: [None, None],
            },
            duration_s,
        ))
    }

    /// Stops every hand that has caught; a hand that feels the face without catching stops
    /// and starts its search along the face. Returns the sides still moving.
    pub fn update(&mut self, c: &mut Controller, holding: [bool; 2]) -> [bool; 2] {
        for s in Side::BOTH {
            let i = s.index();
            if let Some(search) = &mut self.search[i] {
                if holding[i] {
                    c.hold_hand(s);
                    self.search[i] = None;
                } else if c.hand_settled(s) {
                    search.leg += 1;
                    if !search.command(c, s) {
                        self.search[i] = None;
                    }
                }
                continue;
            }
            let Some(n) = self.dir[i] else { continue };
            let push_n = -c.state().hand_wrench[i].force.dot(&n);
            if holding[i] || push_n > CONTACT_FORCE_N {
                c.hold_hand(s);
                self.dir[i] = None;
                if !holding[i] {
                    let search = Search {
                        origin: c.state().hand_command[i],
                        tangent: Vector3::z().cross(&n),
                        leg: 0,
                    };
                    if search.command(c, s) {
                        self.search[i] = Some(search);
                    }
                }
            }
        }
        [0, 1].map(|i| self.dir[i].is_some() || self.search[i].is_some())
    }
}
