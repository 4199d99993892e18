//! haul: the runner that wires a behaviour tree, the behaviour registry and the simulation.
