//! The `shader!` proc macro (being written).
