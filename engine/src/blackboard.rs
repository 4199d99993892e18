//! The blackboard: typed slots resolved at load time.
//!
//! Every `{key}` of every scope (main tree and each subtree instance) is resolved to a
//! [`SlotId`] when the tree is built; remapped subtree ports share their parent's slot. Ticks index
//! slots directly: no string lookup happens while a tree runs.
//!
//! Each slot also counts its writes (BehaviorTree.CPP's `Entry::sequence_id`): an initial value
//! counts as the first write. `was_entry_updated`, `skip_unless_updated` and `wait_value_update`
//! compare it with the count they saw last.

use std::rc::Rc;

use crate::value::{PortType, Value};

/// Index of a blackboard slot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SlotId(pub u32);

/// The values of one tree instance, with each slot's scoped name and declared type.
#[derive(Clone, Debug, Default)]
pub struct Blackboard {
    values: Vec<Option<Value>>,
    names: Vec<Rc<str>>,
    types: Vec<PortType>,
    /// Writes so far, per slot (never reset, not even by `unset`).
    seq: Vec<u64>,
}

impl Blackboard {
    /// Adds a slot; `name` is scoped (`key` in the main tree, `path/of/subtree/key` inside a
    /// subtree instance).
    pub(crate) fn add_slot(&mut self, name: Rc<str>, ty: PortType, init: Option<Value>) -> SlotId {
        self.seq.push(u64::from(init.is_some()));
        self.values.push(init);
        self.names.push(name);
        self.types.push(ty);
        SlotId((self.values.len() - 1) as u32)
    }

    /// Adds a key of type `ty`, optionally with a value (for free-standing blackboards, such as
    /// those [`crate::script::compile`] runs on); trees build their own.
    pub fn define(&mut self, name: &str, ty: PortType, init: Option<Value>) -> SlotId {
        self.add_slot(Rc::from(name), ty, init)
    }

    pub(crate) fn set_type(&mut self, slot: SlotId, ty: PortType) {
        self.types[slot.0 as usize] = ty;
    }

    pub(crate) fn set_initial(&mut self, slot: SlotId, v: Value) {
        let i = slot.0 as usize;
        if self.values[i].is_none() {
            self.seq[i] += 1;
        }
        self.values[i] = Some(v);
    }

    /// How many times a slot has been written (its initial value counts as one write); `0` for
    /// a slot never written. Unsetting a slot does not reset it.
    pub fn sequence_id(&self, slot: SlotId) -> u64 {
        self.seq.get(slot.0 as usize).copied().unwrap_or(0)
    }

    /// Removes a slot's value (BehaviorTree.CPP `Blackboard::unset`).
    pub(crate) fn unset(&mut self, slot: SlotId) {
        if let Some(v) = self.values.get_mut(slot.0 as usize) {
            *v = None;
        }
    }

    /// Number of slots.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True if there are no slots.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The value in a slot, if it has been written.
    pub fn get(&self, slot: SlotId) -> Option<&Value> {
        self.values.get(slot.0 as usize).and_then(Option::as_ref)
    }

    /// Scoped name of a slot.
    pub fn name(&self, slot: SlotId) -> &str {
        self.names.get(slot.0 as usize).map_or("?", |n| n)
    }

    pub(crate) fn name_rc(&self, slot: SlotId) -> Rc<str> {
        self.names[slot.0 as usize].clone()
    }

    /// Declared type of a slot.
    pub fn slot_type(&self, slot: SlotId) -> PortType {
        self.types[slot.0 as usize]
    }

    /// Looks a slot up by scoped name (for runners and tests; never used while ticking).
    pub fn slot_by_name(&self, name: &str) -> Option<SlotId> {
        self.names
            .iter()
            .position(|n| &**n == name)
            .map(|i| SlotId(i as u32))
    }

    /// The value of the main-tree key `name`, if that key exists and was written.
    pub fn get_by_name(&self, name: &str) -> Option<&Value> {
        self.slot_by_name(name).and_then(|s| self.get(s))
    }

    /// Stores a value after checking it against the slot's type (errors name the key).
    pub(crate) fn store(&mut self, slot: SlotId, v: Value) -> Result<(), String> {
        let i = slot.0 as usize;
        if !self.types[i].admits(&v) {
            return Err(format!(
                "blackboard key `{}` is {} but a {} was written",
                self.names[i],
                self.types[i].name(),
                v.port_type().name()
            ));
        }
        self.values[i] = Some(v);
        self.seq[i] += 1;
        Ok(())
    }

    /// The main tree's own keys that hold a value, as `(name, value)` in creation order: the
    /// keys a run's results live in (`bt-run --json`'s `blackboard`). Keys private to a subtree
    /// instance (scoped `path/of/subtree/key`) are left out; a subtree port remapped to a main
    /// key shares that key's slot, so its writes are here. A key never written (or unset) is
    /// absent.
    pub fn main_entries(&self) -> impl Iterator<Item = (&str, &Value)> {
        self.entries()
            .filter(|(n, _)| !n.contains('/'))
            .filter_map(|(n, v)| v.map(|v| (n, v)))
    }

    /// All slots as `(name, value)`, in creation order (for summaries and tests).
    pub fn entries(&self) -> impl Iterator<Item = (&str, Option<&Value>)> {
        self.names
            .iter()
            .zip(&self.values)
            .map(|(n, v)| (&**n, v.as_ref()))
    }
}
