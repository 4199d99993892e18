//! The robot's own model, from its URDF: kinematics, Jacobians, centre of mass.
