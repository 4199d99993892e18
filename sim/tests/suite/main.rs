//! The package's integration tests, one module per file, in one test binary: the test harness
//! then spreads every test over the cores (one binary per file ran the files one after another),
//! and the binary is linked once. Run one file's tests with `--test suite NAME::`.

mod bad_object_file;
mod catalog;
mod common;
mod determinism;
mod floor_friction_readout;
mod grasp_and_disturbances;
mod lu_solve_bit_exact;
mod multibody_dynamics_equivalence;
mod standing;
mod urdf_model;
mod wrist_sensors;
