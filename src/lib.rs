//! affine-shaders: procedural shaders evaluated on points, intervals and affine forms (being written).
pub use affine_core;
