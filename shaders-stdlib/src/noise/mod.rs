//! Noise (being assembled).
pub mod bound;
pub mod perlin;
pub mod rig;
