//! The built-in node types: their names, children counts, ports and docs.

use crate::ports::PortSpec;
use crate::value::{PortType, Value};

/// How many children a node type takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChildCount {
    /// A leaf.
    None,
    /// Exactly one (decorators).
    One,
    /// At least one.
    AtLeastOne,
    /// At least two (`try_catch`: the try children, then the catch child).
    AtLeastTwo,
    /// Two or three (`if_then_else`, `while_do_else`).
    TwoOrThree,
    /// One per case plus a default (`switch`).
    CasesPlusOne,
}

impl ChildCount {
    /// Human-readable form for docs and errors.
    pub fn describe(self) -> &'static str {
        match self {
            ChildCount::None => "no children",
            ChildCount::One => "exactly 1 child",
            ChildCount::AtLeastOne => "1 or more children",
            ChildCount::AtLeastTwo => "2 or more children",
            ChildCount::TwoOrThree => "2 or 3 children",
            ChildCount::CasesPlusOne => "one child per case, then a default child",
        }
    }
}

/// A built-in node type.
#[derive(Debug)]
pub struct BuiltinSpec {
    /// Name as written in YAML.
    pub name: &'static str,
    /// `control`, `decorator` or `leaf`.
    pub category: &'static str,
    /// Children count.
    pub children: ChildCount,
    /// Declared ports.
    pub ports: fn() -> Vec<PortSpec>,
    /// One-line documentation.
    pub doc: &'static str,
}

fn none() -> Vec<PortSpec> {
    Vec::new()
}
fn parallel() -> Vec<PortSpec> {
    vec![
        PortSpec::input(
            "success_count",
            PortType::Int,
            "children that must succeed; -1 = all, -2 = all but one, ...",
        )
        .with_default(Value::Int(-1)),
        PortSpec::input(
            "failure_count",
            PortType::Int,
            "children that must fail to fail; negative counts from all as above",
        )
        .with_default(Value::Int(1)),
    ]
}
fn switch() -> Vec<PortSpec> {
    vec![
        PortSpec::input(
            "variable",
            PortType::Any,
            "the value to switch on, usually \"{key}\"",
        ),
        PortSpec::input(
            "cases",
            PortType::List,
            "literal case values; child i runs when variable == cases[i]",
        ),
    ]
}
fn retry() -> Vec<PortSpec> {
    vec![PortSpec::input(
        "attempts",
        PortType::Int,
        "maximum number of attempts; -1 = forever",
    )]
}
fn repeat() -> Vec<PortSpec> {
    vec![PortSpec::input(
        "cycles",
        PortType::Int,
        "number of successful cycles; -1 = forever",
    )]
}
fn timeout() -> Vec<PortSpec> {
    vec![PortSpec::input(
        "seconds",
        PortType::Float,
        "sim-time budget, s (> 0); the child is halted when it runs out",
    )]
}
fn delay() -> Vec<PortSpec> {
    vec![PortSpec::input(
        "seconds",
        PortType::Float,
        "sim-time delay before the child is first ticked, s (>= 0)",
    )]
}
fn run_once() -> Vec<PortSpec> {
    vec![
        PortSpec::input(
            "then_skip",
            PortType::Bool,
            "after the first run: true = return skipped, false = repeat the first result",
        )
        .with_default(Value::Bool(true)),
    ]
}
fn scripted() -> Vec<PortSpec> {
    vec![PortSpec::input(
        "statuses",
        PortType::List,
        "statuses returned tick by tick (running|success|failure); the last repeats",
    )]
}
fn set() -> Vec<PortSpec> {
    vec![
        PortSpec::output("key", PortType::Any, "the key written, \"{key}\""),
        PortSpec::input(
            "value",
            PortType::Any,
            "a literal (its type is the key's type) or \"{other_key}\" to copy",
        ),
        PortSpec::input(
            "type",
            PortType::String,
            "force the literal's type: bool|int|float|string|vec3|pose|list",
        )
        .with_default(Value::Str("auto".into())),
    ]
}
fn check() -> Vec<PortSpec> {
    vec![
        PortSpec::input("key", PortType::Any, "the key compared, \"{key}\""),
        PortSpec::input(
            "op",
            PortType::Enum(&["==", "!=", "<", "<=", ">", ">="]),
            "comparison; ordering needs numbers",
        )
        .with_default(Value::Str("==".into())),
        PortSpec::input("value", PortType::Any, "literal to compare with"),
    ]
}
fn code() -> Vec<PortSpec> {
    vec![PortSpec::input(
        "code",
        PortType::String,
        "a script (`docs/tree-authoring.md`, \"Scripts and pre/post conditions\")",
    )]
}
fn precondition() -> Vec<PortSpec> {
    vec![
        PortSpec::input(
            "if",
            PortType::String,
            "a script: the condition to start the child",
        ),
        PortSpec::input(
            "else",
            PortType::Enum(&["failure", "success", "running", "skipped"]),
            "the status returned while the condition is false",
        )
        .with_default(Value::Str("failure".into())),
    ]
}
fn wait() -> Vec<PortSpec> {
    vec![PortSpec::input(
        "seconds",
        PortType::Float,
        "sim-time duration, s (>= 0)",
    )]
}

fn parallel_all() -> Vec<PortSpec> {
    vec![
        PortSpec::input(
            "max_failures",
            PortType::Int,
            "failed children that make it fail once all finished; negative counts from all (-1 = all)",
        )
        .with_default(Value::Int(1)),
    ]
}
fn try_catch() -> Vec<PortSpec> {
    vec![
        PortSpec::input(
            "catch_on_halt",
            PortType::Bool,
            "when halted while a try child runs, tick the catch child once (halting it if it runs)",
        )
        .with_default(Value::Bool(false)),
    ]
}
fn loop_ports(value: PortType, value_doc: &'static str) -> Vec<PortSpec> {
    vec![
        PortSpec::input(
            "queue",
            PortType::Any,
            "the values: a literal \"1;2;3\" or list [1, 2, 3], or \"{key}\" holding a list or such a string",
        ),
        PortSpec::input(
            "if_empty",
            PortType::Enum(&["success", "failure", "skipped"]),
            "returned when the queue is empty (also at the end of the loop)",
        )
        .with_default(Value::Str("success".into())),
        PortSpec::output("value", value, value_doc),
    ]
}
fn loop_int() -> Vec<PortSpec> {
    loop_ports(
        PortType::Int,
        "\"{key}\" receiving each value before the child runs",
    )
}
fn loop_double() -> Vec<PortSpec> {
    loop_ports(
        PortType::Float,
        "\"{key}\" receiving each value before the child runs",
    )
}
fn loop_bool() -> Vec<PortSpec> {
    loop_ports(
        PortType::Bool,
        "\"{key}\" receiving each value before the child runs",
    )
}
fn loop_string() -> Vec<PortSpec> {
    loop_ports(
        PortType::String,
        "\"{key}\" receiving each value before the child runs",
    )
}
fn unset() -> Vec<PortSpec> {
    vec![PortSpec::output(
        "key",
        PortType::Any,
        "the key removed, \"{key}\"",
    )]
}
fn entry() -> Vec<PortSpec> {
    vec![PortSpec::input(
        "entry",
        PortType::Any,
        "the key watched, \"{key}\"",
    )]
}

macro_rules! b {
    ($n:literal, $c:literal, $ch:ident, $p:ident, $d:literal) => {
        BuiltinSpec {
            name: $n,
            category: $c,
            children: ChildCount::$ch,
            ports: $p,
            doc: $d,
        }
    };
}

/// Every built-in node type, in documentation order.
pub static BUILTINS: &[BuiltinSpec] = &[
    b!(
        "sequence",
        "control",
        AtLeastOne,
        none,
        "Ticks children in order; resumes at a running child; fails (and restarts) on the first failure."
    ),
    b!(
        "sequence_with_memory",
        "control",
        AtLeastOne,
        none,
        "Like sequence, but after a failure the next run resumes at the failed child."
    ),
    b!(
        "async_sequence",
        "control",
        AtLeastOne,
        none,
        "Like sequence, but returns running after each child that succeeded at once, ticking the next one on the next tick."
    ),
    b!(
        "reactive_sequence",
        "control",
        AtLeastOne,
        none,
        "Ticks every child from the first on each tick; halts the running child when an earlier one fails."
    ),
    b!(
        "fallback",
        "control",
        AtLeastOne,
        none,
        "Ticks children in order until one succeeds; resumes at a running child."
    ),
    b!(
        "async_fallback",
        "control",
        AtLeastOne,
        none,
        "Like fallback, but returns running after each child that failed at once, ticking the next one on the next tick."
    ),
    b!(
        "reactive_fallback",
        "control",
        AtLeastOne,
        none,
        "Ticks children from the first on each tick; one succeeding halts the running child."
    ),
    b!(
        "parallel",
        "control",
        AtLeastOne,
        parallel,
        "Ticks all unfinished children each tick; succeeds/fails on the thresholds, halting the rest."
    ),
    b!(
        "parallel_all",
        "control",
        AtLeastOne,
        parallel_all,
        "Ticks all unfinished children each tick until every one finished; fails if `max_failures` of them failed."
    ),
    b!(
        "try_catch",
        "control",
        AtLeastTwo,
        try_catch,
        "Ticks the try children (all but the last) as a sequence; if one fails, runs the last (catch) child, then fails."
    ),
    b!(
        "if_then_else",
        "control",
        TwoOrThree,
        none,
        "if child 1 succeeds run child 2, else child 3 (or fail); the condition is not re-ticked while a branch runs."
    ),
    b!(
        "while_do_else",
        "control",
        TwoOrThree,
        none,
        "Re-ticks the condition every tick; runs child 2 while it succeeds, else child 3, halting the other."
    ),
    b!(
        "switch",
        "control",
        CasesPlusOne,
        switch,
        "Runs the child whose case equals `variable` (else the last child); halts the old branch on a change."
    ),
    b!(
        "inverter",
        "decorator",
        One,
        none,
        "Swaps success and failure."
    ),
    b!(
        "force_success",
        "decorator",
        One,
        none,
        "Returns success when the child finishes."
    ),
    b!(
        "force_failure",
        "decorator",
        One,
        none,
        "Returns failure when the child finishes."
    ),
    b!(
        "retry",
        "decorator",
        One,
        retry,
        "Re-runs a failing child up to `attempts` times, one attempt per tick."
    ),
    b!(
        "repeat",
        "decorator",
        One,
        repeat,
        "Runs a succeeding child `cycles` times, one cycle per tick; fails on its first failure."
    ),
    b!(
        "timeout",
        "decorator",
        One,
        timeout,
        "Fails and halts the child if it is still running after `seconds` of sim time."
    ),
    b!(
        "delay",
        "decorator",
        One,
        delay,
        "Returns running for `seconds` of sim time, then ticks the child."
    ),
    b!(
        "run_once",
        "decorator",
        One,
        run_once,
        "Runs the child to completion once; later runs skip it (or repeat its result)."
    ),
    b!(
        "loop_int",
        "decorator",
        One,
        loop_int,
        "Pops each int of `queue` into `value` and ticks the child; running until the queue is empty, fails if the child fails."
    ),
    b!(
        "loop_double",
        "decorator",
        One,
        loop_double,
        "loop_int over floats."
    ),
    b!(
        "loop_bool",
        "decorator",
        One,
        loop_bool,
        "loop_int over bools."
    ),
    b!(
        "loop_string",
        "decorator",
        One,
        loop_string,
        "loop_int over strings."
    ),
    b!(
        "skip_unless_updated",
        "decorator",
        One,
        entry,
        "Ticks the child only if `entry` was written since this node last looked; else skipped."
    ),
    b!(
        "wait_value_update",
        "decorator",
        One,
        entry,
        "Ticks the child only if `entry` was written since this node last looked; else running."
    ),
    b!(
        "precondition",
        "decorator",
        One,
        precondition,
        "Ticks the child if the `if` script holds (checked until the child starts), else returns `else`."
    ),
    b!(
        "keep_running_until_failure",
        "decorator",
        One,
        none,
        "Returns running while the child succeeds; failure when it fails."
    ),
    b!("always_success", "leaf", None, none, "Returns success."),
    b!("always_failure", "leaf", None, none, "Returns failure."),
    b!(
        "scripted",
        "leaf",
        None,
        scripted,
        "Returns the listed statuses tick by tick (dry runs and tests)."
    ),
    b!(
        "set",
        "leaf",
        None,
        set,
        "Writes `value` into `key`; succeeds."
    ),
    b!(
        "check",
        "leaf",
        None,
        check,
        "Succeeds if `key op value` holds, fails otherwise (or if the key is unset)."
    ),
    b!(
        "unset_blackboard",
        "leaf",
        None,
        unset,
        "Removes the value of `key` (it reads as unset again); succeeds."
    ),
    b!(
        "was_entry_updated",
        "leaf",
        None,
        entry,
        "Succeeds if `entry` was written since this node last looked, fails otherwise (or if unset)."
    ),
    b!(
        "script",
        "leaf",
        None,
        code,
        "Runs the `code` script (assignments to keys); succeeds, or fails if the script fails."
    ),
    b!(
        "script_condition",
        "leaf",
        None,
        code,
        "Succeeds if the `code` script is true, fails otherwise."
    ),
    b!(
        "wait",
        "leaf",
        None,
        wait,
        "Returns running until `seconds` of sim time have passed since it started."
    ),
];

/// The built-in named `name`.
pub fn find(name: &str) -> Option<&'static BuiltinSpec> {
    BUILTINS.iter().find(|b| b.name == name)
}
