//! Literals: YAML values parsed as a port's type, or typed by inference (`set`, `check`,
//! initial blackboard values), and `{key}` references.

use std::rc::Rc;

use super::yaml::{YKind, YNode};
use crate::names::closest_value;
use crate::value::{PortType, Pose, Value};

/// A `{key}` reference: `root` is true for `{@key}` (the main tree's scope).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct KeyRef {
    pub(crate) key: String,
    pub(crate) root: bool,
}

fn valid_key(k: &str) -> bool {
    !k.is_empty()
        && k.len() <= 128
        && k.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
        && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// True for the remap shorthand `{=}` (quoted, or unquoted: a one-entry mapping `= : null`).
pub(crate) fn is_same_name(node: &YNode) -> bool {
    match &node.kind {
        YKind::Scalar { text, .. } => {
            let t = text.trim();
            t.strip_prefix('{')
                .and_then(|r| r.strip_suffix('}'))
                .is_some_and(|i| i.trim() == "=")
        }
        YKind::Map(m) => m.len() == 1 && m[0].1.is_null() && m[0].0.scalar() == Some("="),
        _ => false,
    }
}

/// The reference `{=}` stands for in the subtree port `port`: the key of the same name.
pub(crate) fn key_ref_named(port: &str) -> Result<KeyRef, String> {
    if valid_key(port) {
        Ok(KeyRef {
            key: port.to_string(),
            root: false,
        })
    } else {
        Err(format!(
            "`{{=}}` remaps `{port}` to the parent key of the same name, but `{port}` is not a valid blackboard key (letters, digits and `_`, not starting with a digit)"
        ))
    }
}

/// Reads `"{key}"` / `"{@key}"`, or the unquoted `{key}` (which YAML parses as a one-entry
/// mapping with a null value). `Ok(None)` if the node is not a reference at all.
pub(crate) fn key_ref(node: &YNode) -> Result<Option<KeyRef>, String> {
    if is_same_name(node) {
        return Err(
            "`{=}` (the key named like the port) is only for subtree `ports:`; write \"{key}\" here"
                .into(),
        );
    }
    let inner = match &node.kind {
        YKind::Scalar { text, .. } => {
            let t = text.trim();
            match t.strip_prefix('{').and_then(|r| r.strip_suffix('}')) {
                Some(i) => i.trim().to_string(),
                None => return Ok(None),
            }
        }
        YKind::Map(m) if m.len() == 1 && m[0].1.is_null() => match m[0].0.scalar() {
            Some(k) if valid_key(k.trim_start_matches('@')) => k.to_string(),
            _ => return Ok(None),
        },
        _ => return Ok(None),
    };
    let (root, key) = match inner.strip_prefix('@') {
        Some(k) => (true, k.to_string()),
        None => (false, inner),
    };
    if !valid_key(&key) {
        return Err(format!(
            "`{{{key}}}` is not a valid blackboard key (letters, digits and `_`, not starting with a digit)"
        ));
    }
    Ok(Some(KeyRef { key, root }))
}

fn finite(x: f64, what: &YNode) -> Result<f64, String> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!(
            "{} is not a finite number (NaN and infinities are refused)",
            what.describe()
        ))
    }
}

fn number(n: &YNode) -> Result<f64, String> {
    if let Some(i) = n.as_int() {
        return i.map(|i| i as f64);
    }
    match n.as_float() {
        Some(x) => finite(x, n),
        None => Err(format!("expected a number, found {}", n.describe())),
    }
}

fn vec3(n: &YNode) -> Result<[f64; 3], String> {
    match &n.kind {
        YKind::Seq(v) if v.len() == 3 => Ok([number(&v[0])?, number(&v[1])?, number(&v[2])?]),
        YKind::Seq(v) => Err(format!(
            "expected 3 numbers [x, y, z], found a list of {}",
            v.len()
        )),
        _ => Err(format!(
            "expected 3 numbers [x, y, z], found {}",
            n.describe()
        )),
    }
}

fn pose(n: &YNode) -> Result<Pose, String> {
    let YKind::Map(m) = &n.kind else {
        return Err(format!(
            "expected a pose {{xyz: [x, y, z], rpy: [roll, pitch, yaw]}}, found {}",
            n.describe()
        ));
    };
    let mut p = Pose::default();
    let mut has_xyz = false;
    for (k, v) in m {
        match k.scalar() {
            Some("xyz") => {
                p.xyz_m = vec3(v)?;
                has_xyz = true;
            }
            Some("rpy") => p.rpy_rad = vec3(v)?,
            other => {
                return Err(format!(
                    "a pose has keys `xyz` (m) and `rpy` (rad), not `{}`",
                    other.unwrap_or("?")
                ));
            }
        }
    }
    if !has_xyz {
        return Err("a pose needs `xyz: [x, y, z]` (m); `rpy` defaults to [0, 0, 0]".into());
    }
    Ok(p)
}

/// Parses `n` as a value of type `ty`.
pub(crate) fn literal(n: &YNode, ty: PortType) -> Result<Value, String> {
    match ty {
        PortType::Any => infer(n),
        PortType::Bool => n
            .as_bool()
            .map(Value::Bool)
            .ok_or_else(|| format!("expected a bool (true or false), found {}", n.describe())),
        PortType::Int => match n.as_int() {
            Some(r) => r.map(Value::Int),
            None if n.as_float().is_some() => {
                Err(format!("expected an int, found the float {}", n.describe()))
            }
            None => Err(format!("expected an int, found {}", n.describe())),
        },
        PortType::Float => number(n).map(Value::Float),
        PortType::String => match &n.kind {
            YKind::Scalar { text, .. } if !n.is_null() => Ok(Value::Str(Rc::from(text.as_str()))),
            _ => Err(format!("expected a string, found {}", n.describe())),
        },
        PortType::Enum(vars) => match n.scalar() {
            Some(s) if vars.contains(&s) => Ok(Value::Str(Rc::from(s))),
            Some(s) => {
                let mut m = format!("`{s}` is not one of {}", vars.join("|"));
                if let Some(c) = closest_value(s, vars.iter().copied()) {
                    m.push_str(&format!(" (did you mean `{c}`?)"));
                }
                Err(m)
            }
            None => Err(format!(
                "expected one of {}, found {}",
                vars.join("|"),
                n.describe()
            )),
        },
        PortType::Vec3 => vec3(n).map(Value::Vec3),
        PortType::Pose => pose(n).map(Value::Pose),
        PortType::List => match &n.kind {
            YKind::Seq(v) => v
                .iter()
                .map(infer)
                .collect::<Result<Vec<_>, _>>()
                .map(|v| Value::List(v.into())),
            _ => Err(format!("expected a list, found {}", n.describe())),
        },
    }
}

/// Infers a literal's type: bool, int, float, string; a list of 3 numbers is a vec3, any other
/// list a list; a mapping with `xyz` (and `rpy`) a pose.
pub(crate) fn infer(n: &YNode) -> Result<Value, String> {
    match &n.kind {
        YKind::Scalar { text, plain, .. } => {
            if n.is_null() {
                return Err("expected a value, found nothing (null)".into());
            }
            if let Some(b) = n.as_bool() {
                return Ok(Value::Bool(b));
            }
            if let Some(i) = n.as_int() {
                return i.map(Value::Int);
            }
            if let Some(x) = n.as_float() {
                return finite(x, n).map(Value::Float);
            }
            let _ = plain;
            Ok(Value::Str(Rc::from(text.as_str())))
        }
        YKind::Seq(v)
            if v.len() == 3
                && v.iter()
                    .all(|e| e.as_int().is_some() || e.as_float().is_some()) =>
        {
            vec3(n).map(Value::Vec3)
        }
        YKind::Seq(v) => v
            .iter()
            .map(infer)
            .collect::<Result<Vec<_>, _>>()
            .map(|v| Value::List(v.into())),
        YKind::Map(_) => pose(n).map(Value::Pose),
    }
}
