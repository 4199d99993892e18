//! Collision groups. Robot self-pairs never collide (the split multibodies are welded, so the
//! multibody self-contact flag no longer covers pairs across welds; see issue 5), and a hand
//! that holds the object stops touching it: the grasp spring carries the load instead.

use rapier3d_f64::prelude::{Group, InteractionGroups, InteractionTestMode};

/// Robot links other than the hands.
pub(crate) const ROBOT: Group = Group::GROUP_1;
/// The floor.
pub(crate) const FLOOR: Group = Group::GROUP_2;
/// The carried object.
pub(crate) const OBJECT: Group = Group::GROUP_3;
/// Obstacles a test puts in the way.
pub(crate) const OBSTACLE: Group = Group::GROUP_4;
/// The hand links, `[left, right]`.
pub(crate) const HANDS: [Group; 2] = [Group::GROUP_5, Group::GROUP_6];

fn groups(memberships: Group, filter: Group) -> InteractionGroups {
    InteractionGroups::new(memberships, filter, InteractionTestMode::And)
}

/// Groups of a robot link collider (not a hand).
pub(crate) fn robot() -> InteractionGroups {
    groups(ROBOT, FLOOR | OBJECT | OBSTACLE)
}

/// Groups of a hand collider of side `side` (0 left, 1 right).
pub(crate) fn hand(side: usize) -> InteractionGroups {
    groups(HANDS[side], FLOOR | OBJECT | OBSTACLE)
}

/// Groups of the floor.
pub(crate) fn floor() -> InteractionGroups {
    groups(FLOOR, ROBOT | OBJECT | HANDS[0] | HANDS[1] | OBSTACLE)
}

/// Groups of an obstacle.
pub(crate) fn obstacle() -> InteractionGroups {
    groups(OBSTACLE, ROBOT | OBJECT | HANDS[0] | HANDS[1] | FLOOR)
}

/// Groups of the object while `held[side]` says which hands hold it.
pub(crate) fn object(held: [bool; 2]) -> InteractionGroups {
    let mut filter = ROBOT | FLOOR | OBSTACLE;
    for (side, h) in held.iter().enumerate() {
        if !h {
            filter |= HANDS[side];
        }
    }
    groups(OBJECT, filter)
}
