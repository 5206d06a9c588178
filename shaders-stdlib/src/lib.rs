//! The shading-language runtime and standard library (being written).
