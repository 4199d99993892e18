//! Strategies as data (being written).
