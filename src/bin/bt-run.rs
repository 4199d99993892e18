//! `bt-run`: runs a haul mission tree.
fn main() {}
