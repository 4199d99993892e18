//! Blackboard values and their types.

use std::fmt;
use std::rc::Rc;

/// A pose: position (m) plus orientation as roll, pitch, yaw (rad).
///
/// The rotation is `R = Rz(yaw) * Ry(pitch) * Rx(roll)` (fixed axes x, then y, then z), the
/// convention of ROS `tf` and URDF `rpy`. Frames follow `behaviors/src/robot_io.rs`; the engine
/// itself never interprets a pose.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Pose {
    /// Position x, y, z in metres.
    pub xyz_m: [f64; 3],
    /// Roll, pitch, yaw in radians.
    pub rpy_rad: [f64; 3],
}

/// A blackboard value. Cloning never allocates: strings and lists are reference counted.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A boolean.
    Bool(bool),
    /// A 64-bit signed integer.
    Int(i64),
    /// A finite 64-bit float.
    Float(f64),
    /// A string (also the value of a string enum).
    Str(Rc<str>),
    /// A 3-vector, written `[x, y, z]`.
    Vec3([f64; 3]),
    /// A pose, written `{xyz: [x, y, z], rpy: [roll, pitch, yaw]}`.
    Pose(Pose),
    /// A list of values of any types.
    List(Rc<[Value]>),
}

impl Value {
    /// The natural type of this value (strings report [`PortType::String`]).
    pub fn port_type(&self) -> PortType {
        match self {
            Value::Bool(_) => PortType::Bool,
            Value::Int(_) => PortType::Int,
            Value::Float(_) => PortType::Float,
            Value::Str(_) => PortType::String,
            Value::Vec3(_) => PortType::Vec3,
            Value::Pose(_) => PortType::Pose,
            Value::List(_) => PortType::List,
        }
    }

    /// Equality used by `check` and `switch`: numbers compare numerically across int and float,
    /// everything else structurally.
    pub fn loose_eq(&self, other: &Value) -> bool {
        match (self, other) {
            (Value::Int(a), Value::Float(b)) | (Value::Float(b), Value::Int(a)) => {
                (*a as f64) == *b
            }
            _ => self == other,
        }
    }

    /// The value as f64 when it is a number.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Int(i) => Some(*i as f64),
            Value::Float(x) => Some(*x),
            _ => None,
        }
    }

    /// The value as JSON (poses as `{"xyz": [..], "rpy": [..]}`).
    pub fn to_json(&self) -> serde_json::Value {
        use serde_json::{Value as J, json};
        match self {
            Value::Bool(b) => J::Bool(*b),
            Value::Int(i) => json!(i),
            Value::Float(x) => json!(x),
            Value::Str(s) => J::String(s.to_string()),
            Value::Vec3(v) => json!(v),
            Value::Pose(p) => json!({"xyz": p.xyz_m, "rpy": p.rpy_rad}),
            Value::List(l) => J::Array(l.iter().map(Value::to_json).collect()),
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Bool(b) => write!(f, "{b}"),
            Value::Int(i) => write!(f, "{i}"),
            Value::Float(x) => write!(f, "{x:?}"),
            Value::Str(s) => write!(f, "{s}"),
            Value::Vec3(v) => write!(f, "[{:?}, {:?}, {:?}]", v[0], v[1], v[2]),
            Value::Pose(p) => write!(
                f,
                "{{xyz: [{:?}, {:?}, {:?}], rpy: [{:?}, {:?}, {:?}]}}",
                p.xyz_m[0], p.xyz_m[1], p.xyz_m[2], p.rpy_rad[0], p.rpy_rad[1], p.rpy_rad[2]
            ),
            Value::List(l) => {
                f.write_str("[")?;
                for (i, v) in l.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{v}")?;
                }
                f.write_str("]")
            }
        }
    }
}

/// The declared type of a port or blackboard key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PortType {
    /// `true` / `false`.
    Bool,
    /// A 64-bit signed integer.
    Int,
    /// A finite float; an int literal or int key is accepted (widened).
    Float,
    /// Any string.
    String,
    /// `[x, y, z]`.
    Vec3,
    /// `{xyz: [..], rpy: [..]}` (see [`Pose`]).
    Pose,
    /// A list of values of any types.
    List,
    /// A string restricted to the listed values.
    Enum(&'static [&'static str]),
    /// Any value (used by `set`, `check` and `switch`, whose type comes from their other ports).
    Any,
}

impl PortType {
    /// Name as printed in docs and errors (`enum(lift|push|pivot)` for enums).
    pub fn name(&self) -> String {
        match self {
            PortType::Bool => "bool".into(),
            PortType::Int => "int".into(),
            PortType::Float => "float".into(),
            PortType::String => "string".into(),
            PortType::Vec3 => "vec3".into(),
            PortType::Pose => "pose".into(),
            PortType::List => "list".into(),
            PortType::Enum(v) => format!("enum({})", v.join("|")),
            PortType::Any => "any".into(),
        }
    }

    /// Parses a type name as written in a tree's `type:` field (`bool`, `int`, `float`,
    /// `string`, `vec3`, `pose`, `list`). Enums cannot be declared in YAML.
    pub fn from_name(s: &str) -> Option<PortType> {
        Some(match s {
            "bool" => PortType::Bool,
            "int" => PortType::Int,
            "float" => PortType::Float,
            "string" => PortType::String,
            "vec3" => PortType::Vec3,
            "pose" => PortType::Pose,
            "list" => PortType::List,
            _ => return None,
        })
    }

    /// Whether a reader of type `self` accepts what a writer of type `writer` stores:
    /// equal types, `any`, int into float (widening), and strings with enums either way
    /// (enum membership of literals is checked separately).
    pub fn accepts(&self, writer: &PortType) -> bool {
        use PortType::*;
        match (self, writer) {
            (Any, _) | (_, Any) => true,
            (Float, Int) => true,
            (String | Enum(_), String | Enum(_)) => true,
            (a, b) => a == b,
        }
    }

    /// Whether a value satisfies this type (enum membership included).
    pub fn admits(&self, v: &Value) -> bool {
        match (self, v) {
            (PortType::Any, _) => true,
            (PortType::Enum(vars), Value::Str(s)) => vars.contains(&&**s),
            (PortType::Float, Value::Int(_)) => true,
            (t, v) => *t == v.port_type(),
        }
    }
}
