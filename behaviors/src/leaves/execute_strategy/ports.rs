//! `execute_strategy`'s ports: its declaration and how an instance binds them.

use haul_engine::{Leaf, LeafKind, LeafSpec, PortIndex, PortSpec, PortType, Value};

use super::ExecuteStrategy;
use crate::leaves::context::MissionContext;

impl ExecuteStrategy {
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "execute_strategy",
            doc: "Fig. 12: object motion r(t) (eq. 1) -> hand poses -> whole-body IK, estimator (eq. 29) on; fails on motion error or hand separation.",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input("strategy", PortType::String, "strategy name")
                    .with_default_key("strategy"),
                PortSpec::input("grasp", PortType::String, "grasp pair in use")
                    .with_default_key("grasp"),
                PortSpec::input(
                    "estimator",
                    PortType::Bool,
                    "target-force estimator of eq. (29) on (off: impedance against a zero target, as paper Table III's comparison)",
                )
                .with_default(Value::Bool(true)),
                PortSpec::output(
                    "failure",
                    PortType::String,
                    "why it failed: motion_error, hand_separation, out_of_reach (the next cycle is beyond the arms' reach, without the strategy's until_out_of_reach) or refused; none after success",
                )
                .with_default_key("exec_failure"),
                PortSpec::inout(
                    "cycles_done",
                    PortType::Int,
                    "cycles already done: read at the start (unset: 0) to resume after a re-grasp, written as each cycle ends, 0 again once the strategy completes",
                )
                .with_default_key("cycles_done"),
                PortSpec::inout(
                    "start_heading_rad",
                    PortType::Float,
                    "the object's believed heading when the strategy started, rad: written at a start, read on a resume (cycles_done > 0), so that keep_heading takes back the heading lost since the first start, not since the resume",
                )
                .with_default_key("strategy_start_heading"),
                PortSpec::input(
                    "goal",
                    PortType::String,
                    "where the object's frame origin should end: \"X,Y\" in the world, m; empty: no goal (the strategy works at arm's reach: its walk steps are left out and `until_goal` runs the cycles as written)",
                )
                .with_default(Value::Str("".into())),
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(ExecuteStrategy {
            strategy: p.input("strategy")?,
            grasp: p.input("grasp")?,
            estimator: p.input("estimator")?,
            cycles_done_in: p.input("cycles_done")?,
            cycles_done_out: p.output("cycles_done")?,
            heading_in: p.input("start_heading_rad")?,
            heading_out: p.output("start_heading_rad")?,
            goal: p.input("goal")?,
            failure_out: p.output("failure")?,
            run: None,
        }))
    }
}
