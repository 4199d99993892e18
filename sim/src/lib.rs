//! haul-sim: a rapier world with an HRP-2-like humanoid, its sensors and the objects it carries.
//!
//! Object physical parameters (mass, centre of mass, friction) live only in this crate.
