//! haul-engine: a generic behaviour-tree engine with BehaviorTree.CPP v4 semantics.
//!
//! It knows nothing of robots: trees are YAML data, leaves declare typed ports, and time is the
//! simulation time the runner passes in.
