//! Node statuses, as in BehaviorTree.CPP v4 (`NodeStatus`).

use std::fmt;

/// The status of a node: what its last tick returned, or `Idle` between runs.
///
/// `tick` returns one of `Running`, `Success`, `Failure` or `Skipped`; `Idle` is the state of a
/// node that has not been ticked since it was last reset or halted. `Skipped` is returned by
/// `run_once` (with `then_skip: true`, as BehaviorTree.CPP's `RunOnce`), `skip_unless_updated`,
/// a loop with `if_empty: skipped`, and controls all of whose children skipped; the controls
/// treat it as BehaviorTree.CPP v4 does (a sequence moves past it, a parallel counts it
/// separately). As in BehaviorTree.CPP, a node that returns `Skipped` keeps its status (it
/// is never stored as a node's status).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Status {
    /// Not ticked since the last reset or halt.
    Idle,
    /// Still working; tick again.
    Running,
    /// Finished and succeeded.
    Success,
    /// Finished and failed.
    Failure,
    /// Declined to run (see the type doc).
    Skipped,
}

impl Status {
    /// Lower-case name as written in trees and traces (`"success"`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Status::Idle => "idle",
            Status::Running => "running",
            Status::Success => "success",
            Status::Failure => "failure",
            Status::Skipped => "skipped",
        }
    }

    /// Parses a lower-case name (as written by [`Status::name`]).
    pub fn from_name(s: &str) -> Option<Status> {
        Some(match s {
            "idle" => Status::Idle,
            "running" => Status::Running,
            "success" => Status::Success,
            "failure" => Status::Failure,
            "skipped" => Status::Skipped,
            _ => return None,
        })
    }

    /// True for `Success` and `Failure` (BehaviorTree.CPP's `isStatusCompleted`).
    pub fn is_completed(self) -> bool {
        matches!(self, Status::Success | Status::Failure)
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
