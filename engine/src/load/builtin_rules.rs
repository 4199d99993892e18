//! Checks that only some built-ins need (thresholds, counts, durations, statuses) and the
//! types `set` and `check` give their keys, applied after a built-in's ports are resolved.

use super::compile::{Compiler, DNode, DPort, PortVal, What};
use super::diag::{Diags, Loc};
use super::literal::literal;
use super::yaml::YNode;
use crate::ports::PortSpec;
use crate::status::Status;
use crate::value::{PortType, Value};
use std::rc::Rc;

impl<C: 'static> Compiler<'_, C> {
    fn port<'p>(d: &'p DNode, name: &str, specs: &[PortSpec]) -> Option<&'p DPort> {
        let i = specs.iter().position(|s| s.name == name)?;
        // Ports that failed are missing from `d.ports`; match by order of the remaining ones.
        if d.ports.len() == specs.len() {
            d.ports.get(i)
        } else {
            None
        }
    }

    /// The loops: a literal queue is parsed to the loop's type now; `if_empty` is a literal.
    fn loop_rules(&mut self, d: &mut DNode, specs: &[PortSpec]) -> bool {
        let elem = match d.ports.get(2) {
            Some(p) => p.ty,
            None => return false,
        };
        let mut ok = true;
        match Self::port(d, "if_empty", specs).map(|p| (&p.val, p.loc.clone())) {
            Some((PortVal::Literal(_), _)) => {}
            Some((PortVal::Ref(_), at)) => {
                self.diags.err(
                    &at,
                    "`if_empty` is a literal: success, failure or skipped",
                    None,
                );
                ok = false;
            }
            None => ok = false,
        }
        if let PortVal::Literal(v) = &d.ports[0].val {
            match crate::exec::queue_of(v, elem) {
                Ok(q) => d.ports[0].val = PortVal::Literal(Value::List(q)),
                Err(e) => {
                    let ty: &str = &d.type_name;
                    self.diags.err(
                        &d.ports[0].loc,
                        format!("`queue` of `{ty}`: {e}"),
                        Some(format!(
                            "a queue of {}s: a list like [a, b] or a string like \"a;b\"",
                            elem.name()
                        )),
                    );
                    ok = false;
                }
            }
        }
        ok
    }

    /// Checks that only some built-ins need: thresholds, counts, durations, statuses, and the
    /// types `set` / `check` give their keys.
    pub(super) fn builtin_rules(&mut self, d: &mut DNode, given: &[(&str, &YNode, &YNode)]) {
        let What::Builtin(b) = d.what else { return };
        let specs = (b.ports)();
        if d.ports.len() != specs.len() {
            d.what = What::Invalid;
            return;
        }
        let nch = d.children.len() as i64;
        let lit = |d: &DNode, name: &str| {
            Self::port(d, name, &specs).and_then(|p| match &p.val {
                PortVal::Literal(v) => Some((v.clone(), p.loc.clone())),
                PortVal::Ref(_) => None,
            })
        };
        let bad = |diags: &mut Diags, at: &Loc, m: String| {
            diags.err(at, m, None);
            false
        };
        let ok = match b.name {
            "parallel" => {
                let mut ok = true;
                for port in ["success_count", "failure_count"] {
                    match lit(d, port) {
                        Some((Value::Int(t), at)) if t == 0 || t > nch || t < -nch => {
                            ok = bad(
                                self.diags,
                                &at,
                                format!("parallel `{port}` is {t} but it has {nch} children"),
                            );
                        }
                        Some(_) => {}
                        None => {
                            ok = bad(
                                self.diags,
                                &d.loc,
                                format!("parallel `{port}` must be a literal int"),
                            )
                        }
                    }
                }
                ok
            }
            "parallel_all" => match lit(d, "max_failures") {
                Some((Value::Int(t), at)) if t == 0 || t > nch || t < -nch => bad(
                    self.diags,
                    &at,
                    format!(
                        "parallel_all `max_failures` is {t} but it has {nch} children: {}",
                        if t == 0 {
                            "0 would always fail"
                        } else {
                            "it could never fail"
                        }
                    ),
                ),
                Some(_) => true,
                None => bad(
                    self.diags,
                    &d.loc,
                    "parallel_all `max_failures` must be a literal int".into(),
                ),
            },
            "try_catch" => match lit(d, "catch_on_halt") {
                Some(_) => true,
                None => bad(
                    self.diags,
                    &d.loc,
                    "try_catch `catch_on_halt` must be a literal bool".into(),
                ),
            },
            "loop_int" | "loop_double" | "loop_bool" | "loop_string" => self.loop_rules(d, &specs),
            "was_entry_updated" | "skip_unless_updated" | "wait_value_update" => {
                match Self::port(d, "entry", &specs) {
                    Some(p) if matches!(p.val, PortVal::Literal(_)) => bad(
                        self.diags,
                        &p.loc.clone(),
                        format!(
                            "`{}` watches a blackboard entry: `entry` is a key, found a literal",
                            b.name
                        ),
                    ),
                    _ => true,
                }
            }
            "retry" | "repeat" => {
                let port = if b.name == "retry" {
                    "attempts"
                } else {
                    "cycles"
                };
                match lit(d, port) {
                    Some((Value::Int(t), at)) if t < -1 => bad(
                        self.diags,
                        &at,
                        format!("`{port}` is {t}; use a count >= 0, or -1 for forever"),
                    ),
                    _ => true,
                }
            }
            "timeout" | "delay" | "wait" => match lit(d, "seconds") {
                Some((v, at)) => {
                    let s = v.as_f64().unwrap_or(f64::NAN);
                    if b.name == "timeout" && s <= 0.0 {
                        bad(
                            self.diags,
                            &at,
                            format!("timeout `seconds` is {s}; it must be > 0"),
                        )
                    } else if s < 0.0 {
                        bad(
                            self.diags,
                            &at,
                            format!("`seconds` is {s}; it must be >= 0"),
                        )
                    } else {
                        true
                    }
                }
                None => true,
            },
            "scripted" => match lit(d, "statuses") {
                Some((Value::List(l), at)) => {
                    let mut ok = !l.is_empty();
                    if l.is_empty() {
                        self.diags.err(
                            &at,
                            "`statuses` is empty; list at least one of running|success|failure",
                            None,
                        );
                    }
                    for v in l.iter() {
                        let s = match v {
                            Value::Str(s) => Status::from_name(s),
                            _ => None,
                        };
                        if !matches!(s, Some(Status::Running | Status::Success | Status::Failure)) {
                            ok = bad(
                                self.diags,
                                &at,
                                format!("`{v}` in `statuses` is not running|success|failure"),
                            );
                        }
                    }
                    ok
                }
                _ => bad(
                    self.diags,
                    &d.loc,
                    "`statuses` must be a literal list".into(),
                ),
            },
            "switch" => match lit(d, "cases") {
                Some((Value::List(l), at)) if l.len() as i64 + 1 != nch => bad(
                    self.diags,
                    &at,
                    format!(
                        "switch has {} cases, so it takes {} children (one per case, then the default), found {nch}",
                        l.len(),
                        l.len() + 1
                    ),
                ),
                Some(_) => true,
                None => bad(
                    self.diags,
                    &d.loc,
                    "switch `cases` must be a literal list".into(),
                ),
            },
            "set" => {
                let forced = match lit(d, "type") {
                    Some((Value::Str(s), _)) if &*s == "auto" => None,
                    Some((Value::Str(s), at)) => match PortType::from_name(&s) {
                        Some(t) => Some(t),
                        None => {
                            self.diags.err(
                                &at,
                                format!(
                                    "`{s}` is not a type (bool|int|float|string|vec3|pose|list)"
                                ),
                                None,
                            );
                            d.what = What::Invalid;
                            return;
                        }
                    },
                    _ => None,
                };
                let ty = match (&d.ports[1].val, forced) {
                    (PortVal::Ref(_), Some(t)) => t,
                    (PortVal::Ref(_), None) => PortType::Any,
                    (PortVal::Literal(_), Some(t)) => {
                        let raw = given
                            .iter()
                            .find(|(k, _, _)| *k == "value")
                            .map(|(_, _, v)| *v);
                        match raw.map(|r| literal(r, t)) {
                            Some(Ok(v)) => {
                                d.ports[1].val = PortVal::Literal(v);
                                t
                            }
                            Some(Err(e)) => {
                                self.diags.err(
                                    &d.ports[1].loc,
                                    format!("port `value` of `set`: {e}"),
                                    None,
                                );
                                d.what = What::Invalid;
                                return;
                            }
                            None => t,
                        }
                    }
                    (PortVal::Literal(v), None) => v.port_type(),
                };
                d.ports[0].ty = ty;
                if let PortVal::Ref(_) = d.ports[1].val {
                    d.ports[1].ty = ty;
                }
                true
            }
            "check" => {
                let ty = match &d.ports[2].val {
                    PortVal::Literal(v) if v.as_f64().is_some() => PortType::Float,
                    PortVal::Literal(v) => v.port_type(),
                    PortVal::Ref(_) => {
                        self.diags
                            .err(&d.ports[2].loc, "check `value` is a literal", None);
                        d.what = What::Invalid;
                        return;
                    }
                };
                let op = match &d.ports[1].val {
                    PortVal::Literal(Value::Str(s)) => s.clone(),
                    _ => Rc::from("=="),
                };
                if !matches!(&*op, "==" | "!=") && ty != PortType::Float {
                    self.diags.err(
                        &d.ports[1].loc,
                        format!("`{op}` compares numbers; the value is a {}", ty.name()),
                        None,
                    );
                    d.what = What::Invalid;
                    return;
                }
                d.ports[0].ty = ty;
                true
            }
            _ => true,
        };
        if !ok {
            d.what = What::Invalid;
        }
    }
}
