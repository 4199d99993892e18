//! The object catalog: one YAML file per object in `objects/`.

pub mod catalog;
mod locate;
pub mod spec;

pub use catalog::{
    catalog_names, catalog_path, load_catalog_object, load_object_file, parse_object,
};
pub use spec::{GraspPair, ObjectBox, ObjectKinematics, ObjectPhysics, ObjectSpec, Strategy};
