//! The run-time [`Kind`] of each built-in node, from its compiled definition and bindings.

use super::Instantiator;
use crate::load::compile::DNode;
use crate::ports::Binding;
use crate::status::Status;
use crate::tree::{CmpOp, Kind};
use crate::value::{PortType, Value};

impl<C: 'static> Instantiator<'_, C> {
    pub(super) fn builtin_kind(
        &mut self,
        name: &str,
        d: &DNode,
        b: Vec<Binding>,
        scope: usize,
    ) -> Kind {
        let lit = |i: usize| match b.get(i) {
            Some(Binding::Literal(v)) => Some(v.clone()),
            _ => None,
        };
        let int = |i: usize| match lit(i) {
            Some(Value::Int(x)) => x,
            _ => 0,
        };
        let at = |i: usize| b.get(i).cloned().unwrap_or(Binding::Literal(Value::Int(0)));
        match name {
            "sequence" => Kind::Sequence,
            "sequence_with_memory" => Kind::SequenceWithMemory,
            "async_sequence" => Kind::AsyncSequence,
            "async_fallback" => Kind::AsyncFallback,
            "parallel_all" => Kind::ParallelAll {
                max_failures: int(0),
            },
            "try_catch" => Kind::TryCatch {
                catch_on_halt: matches!(lit(0), Some(Value::Bool(true))),
            },
            "loop_int" | "loop_double" | "loop_bool" | "loop_string" => {
                let elem = match name {
                    "loop_int" => PortType::Int,
                    "loop_double" => PortType::Float,
                    "loop_bool" => PortType::Bool,
                    _ => PortType::String,
                };
                let if_empty = match lit(1) {
                    Some(Value::Str(s)) => Status::from_name(&s).unwrap_or(Status::Success),
                    _ => Status::Success,
                };
                match at(2) {
                    Binding::Slot(value) => Kind::Loop {
                        queue: at(0),
                        value,
                        elem,
                        if_empty,
                        current: None,
                    },
                    Binding::Literal(_) => Kind::AlwaysFailure,
                }
            }
            "unset_blackboard" => match at(0) {
                Binding::Slot(key) => Kind::Unset { key },
                Binding::Literal(_) => Kind::AlwaysFailure,
            },
            "was_entry_updated" => match at(0) {
                Binding::Slot(entry) => Kind::WasEntryUpdated { entry },
                Binding::Literal(_) => Kind::AlwaysFailure,
            },
            "skip_unless_updated" | "wait_value_update" => match at(0) {
                Binding::Slot(entry) => Kind::EntryUpdated {
                    entry,
                    if_not_updated: if name == "skip_unless_updated" {
                        Status::Skipped
                    } else {
                        Status::Running
                    },
                },
                Binding::Literal(_) => Kind::AlwaysFailure,
            },
            "reactive_sequence" => Kind::ReactiveSequence,
            "fallback" => Kind::Fallback,
            "reactive_fallback" => Kind::ReactiveFallback,
            "parallel" => Kind::Parallel {
                success: int(0),
                failure: int(1),
            },
            "if_then_else" => Kind::IfThenElse,
            "while_do_else" => Kind::WhileDoElse,
            "switch" => {
                let cases: Box<[Value]> = match lit(1) {
                    Some(Value::List(l)) => l.iter().cloned().collect(),
                    _ => Box::new([]),
                };
                Kind::Switch { var: at(0), cases }
            }
            "inverter" => Kind::Inverter,
            "force_success" => Kind::ForceSuccess,
            "force_failure" => Kind::ForceFailure,
            "retry" => Kind::Retry { attempts: at(0) },
            "repeat" => Kind::Repeat { cycles: at(0) },
            "timeout" => Kind::Timeout { seconds: at(0) },
            "delay" => Kind::Delay { seconds: at(0) },
            "run_once" => match lit(0) {
                Some(Value::Bool(then_skip)) => Kind::RunOnce { then_skip },
                _ => {
                    self.diags
                        .err(&d.loc, "run_once `then_skip` must be a literal bool", None);
                    Kind::AlwaysFailure
                }
            },
            "keep_running_until_failure" => Kind::KeepRunningUntilFailure,
            "always_success" => Kind::AlwaysSuccess,
            "always_failure" => Kind::AlwaysFailure,
            "scripted" => {
                let statuses: Box<[Status]> = match lit(0) {
                    Some(Value::List(l)) => l
                        .iter()
                        .filter_map(|v| match v {
                            Value::Str(s) => Status::from_name(s),
                            _ => None,
                        })
                        .collect(),
                    _ => Box::new([]),
                };
                Kind::Scripted { statuses }
            }
            "set" => match at(0) {
                Binding::Slot(key) => Kind::Set { key, value: at(1) },
                Binding::Literal(_) => Kind::AlwaysFailure,
            },
            "check" => {
                let op = match lit(1) {
                    Some(Value::Str(s)) => match &*s {
                        "!=" => CmpOp::Ne,
                        "<" => CmpOp::Lt,
                        "<=" => CmpOp::Le,
                        ">" => CmpOp::Gt,
                        ">=" => CmpOp::Ge,
                        _ => CmpOp::Eq,
                    },
                    _ => CmpOp::Eq,
                };
                Kind::Check {
                    key: at(0),
                    op,
                    value: lit(2).unwrap_or(Value::Bool(false)),
                }
            }
            "wait" => Kind::Wait { seconds: at(0) },
            "script" | "script_condition" | "precondition" => {
                let Some(src) = &d.script else {
                    return Kind::AlwaysFailure;
                };
                let port = if name == "precondition" { "if" } else { "code" };
                let prog = self.script(
                    scope,
                    src,
                    name != "script",
                    format!("`{port}` of `{name}`"),
                );
                match name {
                    "script" => Kind::Script { prog },
                    "script_condition" => Kind::ScriptCondition { prog },
                    _ => Kind::Precondition {
                        prog,
                        otherwise: match lit(1) {
                            Some(Value::Str(s)) => Status::from_name(&s).unwrap_or(Status::Failure),
                            _ => Status::Failure,
                        },
                    },
                }
            }
            _ => Kind::AlwaysFailure,
        }
    }
}
