//! Strategy proving operations (being written).
