//! Where `bt-run` finds its data and how it reads it: the data root (a directory holding
//! `robots/` and `objects/`, found from the tree file, `HAUL_ROOT` or `--root`), the strategy
//! files (every error names its file) and the object catalog (names, "did you mean").

pub mod objects;
pub mod root;
pub mod strategies;

pub use objects::{ObjectChoice, list_objects, resolve_object};
pub use root::{DataRoot, RootSource, find_data_root, is_data_root};
pub use strategies::{LoadedStrategies, list_strategies, load_strategies};
