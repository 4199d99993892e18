//! The nodes that watch a blackboard entry's write count (BehaviorTree.CPP v4
//! `EntryUpdatedAction` and `EntryUpdatedDecorator`): `was_entry_updated`,
//! `skip_unless_updated` and `wait_value_update`. Each remembers, in `n`, the count it saw last
//! (0 before its first look, so an entry written once before reads as updated).

use crate::status::Status;
use crate::tree::{Kind, Tree};

impl<C> Tree<C> {
    /// `EntryUpdatedAction`: success if the entry's write count changed since the last look;
    /// failure if not, or if the entry is unset.
    pub(super) fn tick_was_entry_updated(&mut self, id: usize) -> Status {
        let Kind::WasEntryUpdated { entry } = self.nodes[id].kind else {
            return Status::Failure;
        };
        if self.bb.get(entry).is_none() {
            return Status::Failure;
        }
        let current = self.bb.sequence_id(entry) as i64;
        let previous = std::mem::replace(&mut self.nodes[id].n, current);
        if previous != current {
            Status::Success
        } else {
            Status::Failure
        }
    }

    /// `EntryUpdatedDecorator`: a child still running is ticked again; otherwise the child is
    /// ticked only if the entry was written since the last look, else the node returns
    /// `if_not_updated`. As in BehaviorTree.CPP, a finished child is not reset (`flag` = the
    /// child is still running).
    pub(super) fn tick_entry_updated(&mut self, id: usize, user: &mut C) -> Status {
        let Kind::EntryUpdated {
            entry,
            if_not_updated,
        } = self.nodes[id].kind
        else {
            return Status::Failure;
        };
        if !self.nodes[id].flag {
            if self.bb.get(entry).is_none() {
                return if_not_updated;
            }
            let current = self.bb.sequence_id(entry) as i64;
            let previous = std::mem::replace(&mut self.nodes[id].n, current);
            if previous == current {
                return if_not_updated;
            }
        }
        let c = self.child(id, 0);
        let s = self.tick_node(c, user);
        self.nodes[id].flag = s == Status::Running;
        s
    }
}
