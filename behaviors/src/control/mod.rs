//! Physics-free controller services, one per file, each named for what it computes.
