//! Port declarations, their resolved bindings, and typed port handles for leaves.

use std::marker::PhantomData;
use std::rc::Rc;

use crate::blackboard::SlotId;
use crate::value::{PortType, Pose, Value};

/// Direction of a port, as BehaviorTree.CPP's `InputPort` / `OutputPort` / `BidirectionalPort`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PortDir {
    /// Read by the node: a literal or a `{key}` reference.
    In,
    /// Written by the node: must be a `{key}` reference.
    Out,
    /// Read and written: must be a `{key}` reference.
    InOut,
}

impl PortDir {
    /// `in`, `out` or `inout`.
    pub fn name(self) -> &'static str {
        match self {
            PortDir::In => "in",
            PortDir::Out => "out",
            PortDir::InOut => "inout",
        }
    }
}

/// What a port is bound to when the tree does not mention it.
#[derive(Clone, Debug, PartialEq)]
pub enum PortDefault {
    /// The port is required.
    Required,
    /// A literal value (in ports only).
    Value(Value),
    /// A blackboard key in the node's scope, e.g. `strategy` for `{strategy}`.
    Key(&'static str),
}

/// One declared port of a node type.
#[derive(Clone, Debug, PartialEq)]
pub struct PortSpec {
    /// Port name, snake_case.
    pub name: &'static str,
    /// Direction.
    pub dir: PortDir,
    /// Type of the value read or written.
    pub ty: PortType,
    /// Binding used when the tree omits the port.
    pub default: PortDefault,
    /// One-line documentation shown by `bt-run --list-nodes`.
    pub doc: &'static str,
}

impl PortSpec {
    /// A required input port.
    pub fn input(name: &'static str, ty: PortType, doc: &'static str) -> Self {
        PortSpec {
            name,
            dir: PortDir::In,
            ty,
            default: PortDefault::Required,
            doc,
        }
    }
    /// A required output port.
    pub fn output(name: &'static str, ty: PortType, doc: &'static str) -> Self {
        PortSpec {
            name,
            dir: PortDir::Out,
            ty,
            default: PortDefault::Required,
            doc,
        }
    }
    /// A required in/out port.
    pub fn inout(name: &'static str, ty: PortType, doc: &'static str) -> Self {
        PortSpec {
            name,
            dir: PortDir::InOut,
            ty,
            default: PortDefault::Required,
            doc,
        }
    }
    /// The same port with a literal default (makes it optional).
    pub fn with_default(mut self, v: Value) -> Self {
        self.default = PortDefault::Value(v);
        self
    }
    /// The same port with a default blackboard key (makes it optional).
    pub fn with_default_key(mut self, key: &'static str) -> Self {
        self.default = PortDefault::Key(key);
        self
    }
}

/// What a port resolved to at load time.
#[derive(Clone, Debug, PartialEq)]
pub enum Binding {
    /// A literal, already parsed to the port's type.
    Literal(Value),
    /// A blackboard slot (the `{key}` resolved through subtree remapping).
    Slot(SlotId),
}

/// Rust types a port can be read as. Reading never allocates.
pub trait FromValue: Sized {
    /// The port type this Rust type corresponds to.
    const TYPE: PortType;
    /// Converts, or `None` if the value has another type.
    fn from_value(v: &Value) -> Option<Self>;
}

/// Rust types a port can be written from.
pub trait IntoValue {
    /// The port type this Rust type corresponds to.
    const TYPE: PortType;
    /// Converts into a blackboard value.
    fn into_value(self) -> Value;
}

macro_rules! value_conv {
    ($t:ty, $pt:expr, $var:ident, $from:expr, $into:expr) => {
        impl FromValue for $t {
            const TYPE: PortType = $pt;
            fn from_value(v: &Value) -> Option<Self> {
                #[allow(clippy::redundant_closure_call)]
                ($from)(v)
            }
        }
        impl IntoValue for $t {
            const TYPE: PortType = $pt;
            fn into_value(self) -> Value {
                #[allow(clippy::redundant_closure_call)]
                ($into)(self)
            }
        }
    };
}

value_conv!(
    bool,
    PortType::Bool,
    Bool,
    |v: &Value| match v {
        Value::Bool(b) => Some(*b),
        _ => None,
    },
    Value::Bool
);
value_conv!(
    i64,
    PortType::Int,
    Int,
    |v: &Value| match v {
        Value::Int(i) => Some(*i),
        _ => None,
    },
    Value::Int
);
value_conv!(
    f64,
    PortType::Float,
    Float,
    |v: &Value| v.as_f64(),
    Value::Float
);
value_conv!(
    Rc<str>,
    PortType::String,
    Str,
    |v: &Value| match v {
        Value::Str(s) => Some(s.clone()),
        _ => None,
    },
    Value::Str
);
value_conv!(
    [f64; 3],
    PortType::Vec3,
    Vec3,
    |v: &Value| match v {
        Value::Vec3(x) => Some(*x),
        _ => None,
    },
    Value::Vec3
);
value_conv!(
    Pose,
    PortType::Pose,
    Pose,
    |v: &Value| match v {
        Value::Pose(p) => Some(*p),
        _ => None,
    },
    Value::Pose
);
value_conv!(
    Rc<[Value]>,
    PortType::List,
    List,
    |v: &Value| match v {
        Value::List(l) => Some(l.clone()),
        _ => None,
    },
    Value::List
);

impl FromValue for Value {
    const TYPE: PortType = PortType::Any;
    fn from_value(v: &Value) -> Option<Self> {
        Some(v.clone())
    }
}

impl IntoValue for Value {
    const TYPE: PortType = PortType::Any;
    fn into_value(self) -> Value {
        self
    }
}

/// A typed handle to an input (or in/out) port, obtained once by name when a leaf is built
/// ([`crate::PortIndex::input`]); reading through it at tick time costs an index, no lookup.
#[derive(Debug)]
pub struct In<T> {
    pub(crate) index: usize,
    _t: PhantomData<fn() -> T>,
}

/// A typed handle to an output (or in/out) port; see [`In`].
#[derive(Debug)]
pub struct Out<T> {
    pub(crate) index: usize,
    _t: PhantomData<fn(T)>,
}

impl<T> In<T> {
    pub(crate) fn new(index: usize) -> Self {
        In {
            index,
            _t: PhantomData,
        }
    }
}

impl<T> Out<T> {
    pub(crate) fn new(index: usize) -> Self {
        Out {
            index,
            _t: PhantomData,
        }
    }
}

impl<T> Clone for In<T> {
    fn clone(&self) -> Self {
        In::new(self.index)
    }
}
impl<T> Clone for Out<T> {
    fn clone(&self) -> Self {
        Out::new(self.index)
    }
}

/// The ports of one leaf instance, by name, handed to its factory at load time.
#[derive(Debug)]
pub struct PortIndex<'a> {
    pub(crate) node_type: &'a str,
    pub(crate) specs: &'a [PortSpec],
}

impl PortIndex<'_> {
    fn find(&self, name: &str, want_in: bool, ty: PortType) -> Result<usize, String> {
        let (i, spec) = self
            .specs
            .iter()
            .enumerate()
            .find(|(_, s)| s.name == name)
            .ok_or_else(|| format!("node type `{}` declares no port `{name}`", self.node_type))?;
        let dir_ok = match spec.dir {
            PortDir::In => want_in,
            PortDir::Out => !want_in,
            PortDir::InOut => true,
        };
        if !dir_ok {
            return Err(format!(
                "port `{name}` of `{}` is declared `{}`",
                self.node_type,
                spec.dir.name()
            ));
        }
        let same = ty == PortType::Any
            || spec.ty == ty
            || matches!((spec.ty, ty), (PortType::Enum(_), PortType::String))
            || (want_in && ty.accepts(&spec.ty) && !matches!(spec.ty, PortType::Any));
        if !same {
            return Err(format!(
                "port `{name}` of `{}` is declared {} but the leaf handles it as {}",
                self.node_type,
                spec.ty.name(),
                ty.name()
            ));
        }
        Ok(i)
    }

    /// A typed handle to input (or in/out) port `name`; errors if undeclared or of another type.
    pub fn input<T: FromValue>(&self, name: &str) -> Result<In<T>, String> {
        self.find(name, true, T::TYPE).map(In::new)
    }

    /// A typed handle to output (or in/out) port `name`; errors if undeclared or of another type.
    pub fn output<T: IntoValue>(&self, name: &str) -> Result<Out<T>, String> {
        self.find(name, false, T::TYPE).map(Out::new)
    }
}
