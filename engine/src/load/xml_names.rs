//! The BehaviorTree.CPP v4 XML vocabulary and how it maps onto haul's: element names,
//! attribute names and units (BehaviorTree.CPP counts milliseconds, haul seconds of sim time).
//! Shared by the XML reader and writer so that the mapping is one table (documented in
//! `docs/tree-authoring.md`, "BehaviorTree.CPP XML").

use crate::value::PortType;

/// How an attribute's value converts to the haul port's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Conv {
    /// The same text.
    Same,
    /// Milliseconds in XML, seconds in haul.
    Msec,
    /// A blackboard key, braces optional in XML (`output_key="done"` is `{done}`).
    Key,
    /// A `;`-separated list in XML (BehaviorTree.CPP's convention), a list in haul.
    List,
    /// A key named without braces in BehaviorTree.CPP (`UnsetBlackboard key="done"`): braces
    /// optional on input, written bare.
    KeyName,
    /// A status: upper case in BehaviorTree.CPP (`SUCCESS`), lower case in haul.
    Status,
}

/// One built-in node in both spellings.
#[derive(Debug)]
pub(crate) struct XmlBuiltin {
    /// The XML element name.
    pub(crate) xml: &'static str,
    /// The haul node type.
    pub(crate) haul: &'static str,
    /// XML attribute, haul port, conversion.
    pub(crate) attrs: &'static [(&'static str, &'static str, Conv)],
    /// The `TreeNodesModel` category, for nodes BehaviorTree.CPP does not have (`None` for its
    /// own built-ins, which need no model).
    pub(crate) haul_model: Option<&'static str>,
}

macro_rules! x {
    ($x:literal, $h:literal) => {
        XmlBuiltin { xml: $x, haul: $h, attrs: &[], haul_model: None }
    };
    ($x:literal, $h:literal, [$(($a:literal, $p:literal, $c:ident)),*]) => {
        XmlBuiltin { xml: $x, haul: $h, attrs: &[$(($a, $p, Conv::$c)),*], haul_model: None }
    };
    ($x:literal, $h:literal, [$(($a:literal, $p:literal, $c:ident)),*], $m:literal) => {
        XmlBuiltin { xml: $x, haul: $h, attrs: &[$(($a, $p, Conv::$c)),*], haul_model: Some($m) }
    };
}

/// Every built-in with an XML spelling (`switch` is `Switch2`..`Switch6`, handled apart;
/// `subtree` and `state_machine` too).
pub(crate) static XML_BUILTINS: &[XmlBuiltin] = &[
    x!("Sequence", "sequence"),
    x!("SequenceWithMemory", "sequence_with_memory"),
    x!("ReactiveSequence", "reactive_sequence"),
    x!("Fallback", "fallback"),
    x!("ReactiveFallback", "reactive_fallback"),
    x!(
        "Parallel",
        "parallel",
        [
            ("success_count", "success_count", Same),
            ("failure_count", "failure_count", Same)
        ]
    ),
    x!("AsyncSequence", "async_sequence"),
    x!("AsyncFallback", "async_fallback"),
    x!(
        "ParallelAll",
        "parallel_all",
        [("max_failures", "max_failures", Same)]
    ),
    x!(
        "TryCatch",
        "try_catch",
        [("catch_on_halt", "catch_on_halt", Same)]
    ),
    x!("IfThenElse", "if_then_else"),
    x!("WhileDoElse", "while_do_else"),
    x!("Inverter", "inverter"),
    x!("ForceSuccess", "force_success"),
    x!("ForceFailure", "force_failure"),
    x!(
        "RetryUntilSuccessful",
        "retry",
        [("num_attempts", "attempts", Same)]
    ),
    x!("Repeat", "repeat", [("num_cycles", "cycles", Same)]),
    x!("Timeout", "timeout", [("msec", "seconds", Msec)]),
    x!("Delay", "delay", [("delay_msec", "seconds", Msec)]),
    x!("RunOnce", "run_once", [("then_skip", "then_skip", Same)]),
    x!(
        "LoopInt",
        "loop_int",
        [
            ("queue", "queue", Same),
            ("if_empty", "if_empty", Status),
            ("value", "value", Same)
        ]
    ),
    x!(
        "LoopDouble",
        "loop_double",
        [
            ("queue", "queue", Same),
            ("if_empty", "if_empty", Status),
            ("value", "value", Same)
        ]
    ),
    x!(
        "LoopBool",
        "loop_bool",
        [
            ("queue", "queue", Same),
            ("if_empty", "if_empty", Status),
            ("value", "value", Same)
        ]
    ),
    x!(
        "LoopString",
        "loop_string",
        [
            ("queue", "queue", Same),
            ("if_empty", "if_empty", Status),
            ("value", "value", Same)
        ]
    ),
    x!(
        "SkipUnlessUpdated",
        "skip_unless_updated",
        [("entry", "entry", Key)]
    ),
    x!(
        "WaitValueUpdate",
        "wait_value_update",
        [("entry", "entry", Key)]
    ),
    x!(
        "Precondition",
        "precondition",
        [("if", "if", Same), ("else", "else", Status)]
    ),
    x!("KeepRunningUntilFailure", "keep_running_until_failure"),
    x!("AlwaysSuccess", "always_success"),
    x!("AlwaysFailure", "always_failure"),
    x!("Sleep", "wait", [("msec", "seconds", Msec)]),
    x!(
        "SetBlackboard",
        "set",
        [
            ("output_key", "key", Key),
            ("value", "value", Same),
            ("type", "type", Same)
        ]
    ),
    x!(
        "UnsetBlackboard",
        "unset_blackboard",
        [("key", "key", KeyName)]
    ),
    x!(
        "WasEntryUpdated",
        "was_entry_updated",
        [("entry", "entry", Key)]
    ),
    x!("Script", "script", [("code", "code", Same)]),
    x!(
        "ScriptCondition",
        "script_condition",
        [("code", "code", Same)]
    ),
    x!(
        "Check",
        "check",
        [
            ("key", "key", Same),
            ("op", "op", Same),
            ("value", "value", Same)
        ],
        "Condition"
    ),
    x!(
        "Scripted",
        "scripted",
        [("statuses", "statuses", List)],
        "Action"
    ),
];

/// Old BehaviorTree.CPP names still accepted on input.
pub(crate) const ALIASES: [(&str, &str); 1] = [("SequenceStar", "SequenceWithMemory")];

/// The built-in spelled `xml` in XML.
pub(crate) fn by_xml(xml: &str) -> Option<&'static XmlBuiltin> {
    let xml = ALIASES
        .iter()
        .find(|(old, _)| *old == xml)
        .map_or(xml, |(_, new)| new);
    XML_BUILTINS.iter().find(|b| b.xml == xml)
}

/// The built-in named `haul` in YAML.
pub(crate) fn by_haul(haul: &str) -> Option<&'static XmlBuiltin> {
    XML_BUILTINS.iter().find(|b| b.haul == haul)
}

/// `probe_lift` -> `ProbeLift`: the XML ID of a registered leaf (BehaviorTree.CPP's
/// convention). The reader maps IDs back through the registry, so the mapping is reversible
/// even for names like `check_3d`.
pub(crate) fn camel(snake: &str) -> String {
    let mut out = String::with_capacity(snake.len());
    let mut up = true;
    for c in snake.chars() {
        if c == '_' {
            up = true;
        } else if up {
            out.extend(c.to_uppercase());
            up = false;
        } else {
            out.push(c);
        }
    }
    out
}

/// The C++-style type name written in a `TreeNodesModel` (`None`: any type).
pub(crate) fn type_name(t: PortType) -> Option<&'static str> {
    Some(match t {
        PortType::Bool => "bool",
        PortType::Int => "int",
        PortType::Float => "double",
        PortType::String | PortType::Enum(_) => "std::string",
        PortType::Vec3 => "haul::Vec3",
        PortType::Pose => "haul::Pose",
        PortType::List => "haul::List",
        PortType::Any => return None,
    })
}

/// Whether a model's `type` attribute agrees with a port of type `t`.
pub(crate) fn type_matches(written: &str, t: PortType) -> bool {
    let w = written.trim();
    match t {
        PortType::Any => true,
        PortType::Int => matches!(w, "int" | "long" | "int64_t" | "int32_t" | "unsigned int"),
        PortType::Float => matches!(w, "double" | "float"),
        PortType::String | PortType::Enum(_) => matches!(w, "std::string" | "string"),
        _ => type_name(t) == Some(w),
    }
}
