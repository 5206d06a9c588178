//! `cellnoise`: one pseudo-random value per integer lattice cell, in `[0, 1)`.
//!
//! The cell `i = floor(p)` gets `(h1 * 256 + h2) / 65536` with `h1` the
//! gradient-noise hash of `i` and `h2` the hash of `i` on a shifted lattice
//! ([`CELL_SHIFT`]): 65536 levels, constant on each half-open cell
//! `[i, i + 1)^D`, so it jumps at integer coordinates. Over a range the
//! enclosure is the hull of the values of the cells the range touches (the
//! exact range of the function), or `[0, CELL_MAX]` past
//! [`MAX_CELLS`](super::cell::MAX_CELLS) cells.

use super::perlin::Lattice;

/// The shift of the second hash.
pub const CELL_SHIFT: i64 = 131;

/// The largest cell value, `65535 / 65536`.
pub const CELL_MAX: f64 = 65535.0 / 65536.0;

/// The cell noise value of the cell with integer corner `i` (exact in f32).
#[inline]
pub fn cell_value<const D: usize>(i: &[i64; D]) -> f64 {
    let w = Lattice::<D>::PLAIN.cell(i);
    let h1 = Lattice::<D>::corner_hash(&w, 0);
    let w2 = Lattice::<D>::shifted([CELL_SHIFT; D]).cell(i);
    let h2 = Lattice::<D>::corner_hash(&w2, 0);
    ((h1 * 256 + h2) as f64) / 65536.0
}
