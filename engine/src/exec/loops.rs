//! The loop decorators over a queue (BehaviorTree.CPP v4 `LoopNode<T>`: `loop_int`,
//! `loop_double`, `loop_bool`, `loop_string`) and the conversion of a queue value.
//!
//! A queue is a list of values of the loop's type, written as a list (`[1, 2, 3]`) or, as in
//! BehaviorTree.CPP, a string of `;`-separated values (`"1;2;3"`). A queue read from the
//! blackboard is copied when the loop starts (BehaviorTree.CPP's `std::vector` case): the
//! blackboard value is not consumed.

use std::rc::Rc;

use crate::status::Status;
use crate::tree::{Kind, Tree};
use crate::value::{PortType, Value};

/// One element as the loop's type (ints are accepted as floats, strings are parsed).
fn element(v: &Value, elem: PortType) -> Result<Value, String> {
    let bad = || format!("`{v}` is not of type {}", elem.name());
    match (v, elem) {
        (Value::Str(s), PortType::String) => Ok(Value::Str(s.clone())),
        (Value::Str(s), _) => parse(s, elem),
        (Value::Int(_), PortType::Int) | (Value::Bool(_), PortType::Bool) => Ok(v.clone()),
        (Value::Int(i), PortType::Float) => Ok(Value::Float(*i as f64)),
        (Value::Float(_), PortType::Float) => Ok(v.clone()),
        _ => Err(bad()),
    }
}

/// Parses one `;`-separated part as the loop's type.
fn parse(part: &str, elem: PortType) -> Result<Value, String> {
    let t = part.trim();
    let bad = || format!("`{part}` is not of type {}", elem.name());
    match elem {
        PortType::Int => t.parse::<i64>().map(Value::Int).map_err(|_| bad()),
        PortType::Float => match t.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Value::Float(x)),
            _ => Err(bad()),
        },
        PortType::Bool => match t {
            "true" | "True" | "TRUE" | "1" => Ok(Value::Bool(true)),
            "false" | "False" | "FALSE" | "0" => Ok(Value::Bool(false)),
            _ => Err(bad()),
        },
        _ => Ok(Value::Str(Rc::from(part))),
    }
}

/// The queue a value stands for: a list, a `;`-separated string, or a single value (a vec3,
/// which is how a literal list of three numbers is typed, is a queue of three floats).
pub(crate) fn queue_of(v: &Value, elem: PortType) -> Result<Rc<[Value]>, String> {
    match v {
        Value::List(l) => l.iter().map(|e| element(e, elem)).collect(),
        Value::Vec3(x) => x.iter().map(|e| element(&Value::Float(*e), elem)).collect(),
        Value::Str(s) if s.is_empty() => Ok(Rc::from(Vec::new())),
        Value::Str(s) => s.split(';').map(|p| parse(p, elem)).collect(),
        other => Ok(Rc::from(vec![element(other, elem)?])),
    }
}

impl<C> Tree<C> {
    /// `LoopNode::tick`: when the child is not running, the next value is popped into
    /// `value` and the child ticked; an empty queue returns `if_empty`. The node returns
    /// running after each child success (even the last: the next tick finds the queue empty)
    /// and fails when the child fails. State: `flag` = child running, `n` = next position.
    pub(super) fn tick_loop(&mut self, id: usize, user: &mut C) -> Status {
        let node = &mut self.nodes[id];
        let idle = node.status == Status::Idle;
        if idle {
            node.flag = false;
            node.n = 0;
        }
        let Kind::Loop {
            queue,
            value,
            elem,
            if_empty,
            current,
        } = &mut node.kind
        else {
            return Status::Failure;
        };
        let (value, elem, if_empty) = (*value, *elem, *if_empty);
        if idle {
            *current = match queue {
                crate::ports::Binding::Literal(Value::List(l)) => Some(l.clone()),
                _ => None,
            };
        }
        let mut popped = None;
        if !self.nodes[id].flag {
            let Kind::Loop { queue, current, .. } = &mut self.nodes[id].kind else {
                return Status::Failure;
            };
            if current.is_none()
                && let crate::ports::Binding::Slot(s) = queue
                && let Some(v) = self.bb.get(*s)
            {
                match queue_of(v, elem) {
                    Ok(q) => *current = Some(q),
                    Err(e) => {
                        self.warn_node(id, &format!("queue: {e}"));
                        return Status::Failure;
                    }
                }
            }
            let next = self.nodes[id].n as usize;
            if let Kind::Loop {
                current: Some(q), ..
            } = &self.nodes[id].kind
                && let Some(v) = q.get(next)
            {
                popped = Some(v.clone());
            }
        }
        match popped {
            Some(v) => {
                self.nodes[id].n += 1;
                if !self.write_slot(id, value, v) {
                    return Status::Failure;
                }
            }
            None if !self.nodes[id].flag => return if_empty,
            None => {}
        }
        let c = self.child(id, 0);
        let s = self.tick_node(c, user);
        self.nodes[id].flag = s == Status::Running;
        if s.is_completed() {
            self.halt_node(c, user);
        }
        if s == Status::Failure {
            Status::Failure
        } else {
            Status::Running
        }
    }
}
